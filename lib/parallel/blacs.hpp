// A BLACS process grid over an MPI communicator (ScaLAPACK's process layout).
//
// The grid is nprow x npcol with row-major rank order; it is released with the object.
// numroc() gives the number of rows or columns of a block-cyclic matrix a process owns.
#pragma once

#include <utility>

#include "parallel/mpi.hpp"

namespace graceloop::parallel {

class BlacsGrid {
 public:
  /// A grid of nprow x npcol processes of `comm` (nprow*npcol must equal comm.size()).
  BlacsGrid(const Comm& comm, int nprow, int npcol);
  /// The most nearly square grid with nprow <= npcol for comm.size() processes.
  static BlacsGrid squarest(const Comm& comm);
  ~BlacsGrid();
  BlacsGrid(const BlacsGrid&) = delete;
  BlacsGrid& operator=(const BlacsGrid&) = delete;

  int context() const { return context_; }
  int nprow() const { return nprow_; }
  int npcol() const { return npcol_; }
  int myrow() const { return myrow_; }
  int mycol() const { return mycol_; }

 private:
  int context_ = -1;
  int nprow_ = 1, npcol_ = 1, myrow_ = 0, mycol_ = 0;
};

/// The grid shape squarest() takes for p processes: the most nearly square nprow x npcol with
/// nprow <= npcol (nprow the largest divisor of p not above sqrt(p)).
std::pair<int, int> squarest_shape(int p);

/// ScaLAPACK NUMROC: how many of n rows/columns, in blocks of nb distributed cyclically
/// over nprocs processes starting at process 0, process iproc owns.
int numroc(int n, int nb, int iproc, int nprocs);

}  // namespace graceloop::parallel
