#include "parallel/gram.hpp"

#include <algorithm>

// BLAS (Fortran interface, reference BLAS argument order).
extern "C" {
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha, const double* a,
            const int* lda, const double* beta, double* c, const int* ldc);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc);
}

namespace graceloop::parallel {

namespace {
constexpr double one = 1.0;
}

void add_gram(BlockCyclicMatrix<Structure::symmetric_upper>& n, const double* a_rows, const double* a_cols, int k,
              int panel_cols, double alpha) {
  const Layout& l = n.layout();
  if (k == 0 || l.local_cols == 0) return;
  const int lld = l.lld();
  auto column = [&](const double* a, int c) { return a + static_cast<std::size_t>(c) * static_cast<std::size_t>(k); };
  auto at = [&](int lr, int lc) { return n.data() + static_cast<std::size_t>(lc) * static_cast<std::size_t>(lld) + static_cast<std::size_t>(lr); };
  if (l.nprow == 1 && l.npcol == 1) {
    dsyrk_("U", "T", &l.local_cols, &k, &alpha, a_cols, &k, &one, n.data(), &lld);
    return;
  }
  const int panel = std::max(1, panel_cols / l.nb) * l.nb;
  for (int p0 = 0; p0 < l.local_cols; p0 += panel) {
    int pc = std::min(panel, l.local_cols - p0);
    int common = l.local_rows_before(l.global_col(p0));  // owned rows above the panel's first diagonal block
    if (common > 0) dgemm_("T", "N", &common, &pc, &k, &alpha, a_rows, &k, column(a_cols, p0), &k, &one, at(0, p0), &lld);
    for (int lc0 = p0; lc0 < p0 + pc; lc0 += l.nb) {
      int nc = std::min(l.nb, l.local_cols - lc0);
      int gcol0 = l.global_col(lc0);
      int extra = l.local_rows_before(gcol0) - common;  // owned rows between the prefix and this block's diagonal
      if (extra > 0)
        dgemm_("T", "N", &extra, &nc, &k, &alpha, column(a_rows, common), &k, column(a_cols, lc0), &k, &one, at(common, lc0),
               &lld);
      if (l.owns_row(gcol0)) dsyrk_("U", "T", &nc, &k, &alpha, column(a_cols, lc0), &k, &one, at(l.local_row(gcol0), lc0), &lld);
    }
  }
}

void add_cross(BlockCyclicMatrix<Structure::general>& w, const double* a_rows, const double* l, int k, double alpha) {
  const Layout& lw = w.layout();
  GRACELOOP_REQUIRE(lw.cols <= lw.nb, "add_cross: the right-hand sides must fit in one column block");
  if (k == 0 || lw.local_cols == 0 || lw.local_rows == 0) return;
  const int lld = lw.lld();
  dgemm_("T", "N", &lw.local_rows, &lw.local_cols, &k, &alpha, a_rows, &k, l, &k, &one, w.data(), &lld);
}

double gram_flops(double n, double k) { return k * n * (n + 1.0); }

}  // namespace graceloop::parallel
