#include "parallel/blacs.hpp"

#include <cmath>

extern "C" {
int Csys2blacs_handle(MPI_Comm comm);
void Cblacs_gridinit(int* context, const char* order, int nprow, int npcol);
void Cblacs_gridinfo(int context, int* nprow, int* npcol, int* myrow, int* mycol);
void Cblacs_gridexit(int context);
void Cfree_blacs_system_handle(int handle);
int numroc_(const int* n, const int* nb, const int* iproc, const int* isrcproc, const int* nprocs);
}

namespace graceloop::parallel {

BlacsGrid::BlacsGrid(const Comm& comm, int nprow, int npcol) {
  GRACELOOP_REQUIRE(nprow > 0 && npcol > 0 && nprow * npcol == comm.size(),
                    "grid " + std::to_string(nprow) + "x" + std::to_string(npcol) + " does not match " +
                        std::to_string(comm.size()) + " processes");
  int handle = Csys2blacs_handle(comm.raw());
  context_ = handle;
  Cblacs_gridinit(&context_, "Row", nprow, npcol);
  Cfree_blacs_system_handle(handle);
  Cblacs_gridinfo(context_, &nprow_, &npcol_, &myrow_, &mycol_);
  GRACELOOP_REQUIRE(myrow_ >= 0 && mycol_ >= 0, "this process is not part of the BLACS grid");
}

std::pair<int, int> squarest_shape(int p) {
  GRACELOOP_REQUIRE(p > 0, "a grid needs at least one process");
  int r = static_cast<int>(std::sqrt(static_cast<double>(p)));
  while (r > 1 && p % r != 0) --r;
  return {r, p / r};
}

BlacsGrid BlacsGrid::squarest(const Comm& comm) {
  const auto [r, c] = squarest_shape(comm.size());
  return BlacsGrid(comm, r, c);
}

BlacsGrid::~BlacsGrid() {
  if (context_ >= 0) Cblacs_gridexit(context_);
}

int numroc(int n, int nb, int iproc, int nprocs) {
  int zero = 0;
  return numroc_(&n, &nb, &iproc, &zero, &nprocs);
}

}  // namespace graceloop::parallel
