#include "parallel/scalapack.hpp"

#include <string>

// ScaLAPACK (Fortran interface), ScaLAPACK Users' Guide, chapter 3 and the routine headers.
extern "C" {
void pdpotrf_(const char* uplo, const int* n, double* a, const int* ia, const int* ja, const int* desca, int* info);
void pdtrtrs_(const char* uplo, const char* trans, const char* diag, const int* n, const int* nrhs, const double* a,
              const int* ia, const int* ja, const int* desca, double* b, const int* ib, const int* jb, const int* descb,
              int* info);
void pdpotrs_(const char* uplo, const int* n, const int* nrhs, const double* a, const int* ia, const int* ja,
              const int* desca, double* b, const int* ib, const int* jb, const int* descb, int* info);
void pdpotri_(const char* uplo, const int* n, double* a, const int* ia, const int* ja, const int* desca, int* info);
}

namespace graceloop::parallel {

namespace {
constexpr int one = 1;
}

CholeskyResult cholesky(BlockCyclicMatrix<Structure::symmetric_upper>&& n) {
  GRACELOOP_REQUIRE(n.rows() == n.cols(), "Cholesky needs a square matrix");
  Layout layout = n.layout();
  std::vector<double> local = std::move(n).release();
  auto desc = layout.descriptor();
  int info = 0;
  pdpotrf_("U", &layout.rows, local.data(), &one, &one, desc.data(), &info);
  GRACELOOP_REQUIRE(info >= 0, "PDPOTRF: illegal argument " + std::to_string(-info));
  CholeskyResult result;
  result.failing_minor = info;
  if (info == 0) result.factor.emplace(layout, std::move(local));
  return result;
}

namespace {

/// Checks that b matches the factor, then runs `routine(n, nrhs, a, desca, b, descb, info)` (a
/// ScaLAPACK solve with the factor) on b's local storage; b is consumed and returned as X.
template <class Routine>
BlockCyclicMatrix<Structure::general> solve_with_factor(const BlockCyclicMatrix<Structure::upper_triangular>& factor,
                                                        BlockCyclicMatrix<Structure::general>&& b, const char* name,
                                                        Routine routine) {
  const Layout& fl = factor.layout();
  Layout bl = b.layout();
  GRACELOOP_REQUIRE(bl.rows == fl.rows && bl.nb == fl.nb && bl.context == fl.context,
                    "right-hand side does not match the factor's rows, block size or grid");
  std::vector<double> local = std::move(b).release();
  auto da = fl.descriptor();
  auto db = bl.descriptor();
  int info = 0;
  routine(&fl.rows, &bl.cols, factor.data(), da.data(), local.data(), db.data(), &info);
  // INFO > 0 (PDTRTRS: a zero diagonal entry of R) is impossible for a successful PDPOTRF.
  GRACELOOP_REQUIRE(info == 0, std::string(name) + (info < 0 ? ": illegal argument " + std::to_string(-info)
                                                             : " failed with INFO = " + std::to_string(info)));
  return BlockCyclicMatrix<Structure::general>(bl, std::move(local));
}

}  // namespace

BlockCyclicMatrix<Structure::general> solve(const BlockCyclicMatrix<Structure::upper_triangular>& factor,
                                            BlockCyclicMatrix<Structure::general>&& b) {
  return solve_with_factor(factor, std::move(b), "PDPOTRS",
                           [](const int* n, const int* nrhs, const double* a, const int* da, double* x, const int* dx,
                              int* info) { pdpotrs_("U", n, nrhs, a, &one, &one, da, x, &one, &one, dx, info); });
}

BlockCyclicMatrix<Structure::general> triangular_solve(const BlockCyclicMatrix<Structure::upper_triangular>& factor,
                                                       BlockCyclicMatrix<Structure::general>&& b) {
  return solve_with_factor(factor, std::move(b), "PDTRTRS",
                           [](const int* n, const int* nrhs, const double* a, const int* da, double* x, const int* dx,
                              int* info) { pdtrtrs_("U", "N", "N", n, nrhs, a, &one, &one, da, x, &one, &one, dx, info); });
}

BlockCyclicMatrix<Structure::symmetric_upper> inverse(BlockCyclicMatrix<Structure::upper_triangular>&& factor) {
  Layout layout = factor.layout();
  std::vector<double> local = std::move(factor).release();
  auto desc = layout.descriptor();
  int info = 0;
  pdpotri_("U", &layout.rows, local.data(), &one, &one, desc.data(), &info);
  // INFO > 0 would mean a zero diagonal entry of R, impossible for a successful PDPOTRF.
  GRACELOOP_REQUIRE(info == 0, "PDPOTRI failed with INFO = " + std::to_string(info));
  return BlockCyclicMatrix<Structure::symmetric_upper>(layout, std::move(local));
}

std::vector<double> diagonal_local(const Layout& layout, const double* local, const Comm& comm) {
  GRACELOOP_REQUIRE(layout.rows == layout.cols, "diagonal of a non-square matrix");
  std::vector<double> d(static_cast<std::size_t>(layout.rows), 0.0);
  for (int g = 0; g < layout.rows; ++g)
    if (layout.owns_row(g) && layout.owns_col(g))
      d[static_cast<std::size_t>(g)] =
          local[static_cast<std::size_t>(layout.local_col(g)) * static_cast<std::size_t>(layout.lld()) +
                static_cast<std::size_t>(layout.local_row(g))];
  comm.sum_in_place(d);
  return d;
}

}  // namespace graceloop::parallel
