#include "parallel/block_cyclic.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <string>

namespace graceloop::parallel {

void advise_huge_pages(void* p, std::size_t bytes) {
  constexpr std::uintptr_t page = 4096;
  const auto lo = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const auto hi = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);  // advice: failure changes nothing
}

std::vector<double> zeroed_storage(std::size_t n) {
  std::vector<double> v;
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(double));
  v.resize(n, 0.0);  // within the capacity: no reallocation
  return v;
}

void pick_columns(const Eigen::MatrixXd& m, const std::vector<int>& which, Eigen::MatrixXd& into) {
  resize_advised(into, m.rows(), static_cast<Eigen::Index>(which.size()));
  for (std::size_t j = 0; j < which.size(); ++j) into.col(static_cast<Eigen::Index>(j)) = m.col(which[j]);
}

bool is_prefix(const std::vector<int>& which) {
  for (std::size_t j = 0; j < which.size(); ++j)
    if (which[j] != static_cast<int>(j)) return false;
  return true;
}

Layout Layout::make(const BlacsGrid& grid, int rows, int cols, int nb) {
  GRACELOOP_REQUIRE(rows >= 0 && cols >= 0, "matrix size must not be negative");
  GRACELOOP_REQUIRE(nb > 0, "block size must be positive, got " + std::to_string(nb));
  Layout l;
  l.context = grid.context();
  l.nprow = grid.nprow();
  l.npcol = grid.npcol();
  l.myrow = grid.myrow();
  l.mycol = grid.mycol();
  l.rows = rows;
  l.cols = cols;
  l.nb = nb;
  l.local_rows = numroc(rows, nb, l.myrow, l.nprow);
  l.local_cols = numroc(cols, nb, l.mycol, l.npcol);
  return l;
}

int Layout::local_rows_before(int gi) const {
  int block = gi / nb, rest = gi % nb;
  int full = block > myrow ? (block - myrow + nprow - 1) / nprow : 0;
  return full * nb + (block % nprow == myrow ? rest : 0);
}

std::array<int, 9> Layout::descriptor() const {
  // DESC = (DTYPE=1, CTXT, M, N, MB, NB, RSRC, CSRC, LLD): ScaLAPACK Users' Guide, sec. 4.3.3.
  return {1, context, rows, cols, nb, nb, 0, 0, lld()};
}

std::vector<int> Layout::global_rows() const {
  std::vector<int> g(static_cast<std::size_t>(local_rows));
  for (int i = 0; i < local_rows; ++i) g[static_cast<std::size_t>(i)] = global_row(i);
  return g;
}

std::vector<int> Layout::global_cols() const {
  std::vector<int> g(static_cast<std::size_t>(local_cols));
  for (int j = 0; j < local_cols; ++j) g[static_cast<std::size_t>(j)] = global_col(j);
  return g;
}

Eigen::MatrixXd gather_local(const Layout& layout, const double* local, const Comm& comm) {
  std::vector<double> full(static_cast<std::size_t>(layout.rows) * static_cast<std::size_t>(layout.cols), 0.0);
  for (int lc = 0; lc < layout.local_cols; ++lc) {
    std::size_t gj = static_cast<std::size_t>(layout.global_col(lc));
    for (int lr = 0; lr < layout.local_rows; ++lr)
      full[gj * static_cast<std::size_t>(layout.rows) + static_cast<std::size_t>(layout.global_row(lr))] =
          local[static_cast<std::size_t>(lc) * static_cast<std::size_t>(layout.lld()) + static_cast<std::size_t>(lr)];
  }
  comm.sum_in_place(full);
  return Eigen::Map<Eigen::MatrixXd>(full.data(), layout.rows, layout.cols);
}

BlockCyclicMatrix<Structure::general> distribute(const BlacsGrid& grid, const Eigen::MatrixXd& full, int nb) {
  BlockCyclicMatrix<Structure::general> m(grid, static_cast<int>(full.rows()), static_cast<int>(full.cols()), nb);
  const Layout& l = m.layout();
  auto loc = m.local();
  for (int lc = 0; lc < l.local_cols; ++lc)
    for (int lr = 0; lr < l.local_rows; ++lr) loc(lr, lc) = full(l.global_row(lr), l.global_col(lc));
  return m;
}

}  // namespace graceloop::parallel
