// A dense matrix distributed 2-D block-cyclically over a BLACS grid (ScaLAPACK layout),
// whose structure is part of its type (GROOPS / SLATE style):
//
//   BlockCyclicMatrix<Structure::general>           all entries meaningful
//   BlockCyclicMatrix<Structure::symmetric_upper>   symmetric, only the upper triangle is
//                                                   stored and meaningful (e.g. normal equations)
//   BlockCyclicMatrix<Structure::upper_triangular>  the Cholesky factor R of N = R^T R
//
// Square blocks nb x nb; block (I,J) lives on process (I mod nprow, J mod npcol); the local
// part is column-major with leading dimension lld = max(1, local_rows). The operations that
// change the structure (Cholesky factorisation, inversion) live in parallel/scalapack.hpp and
// consume their argument, so a factor can never be mistaken for the matrix it came from.
//
// The grid must outlive the matrices made on it.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "parallel/blacs.hpp"

namespace graceloop::parallel {

enum class Structure { general, symmetric_upper, upper_triangular };

/// The distribution of one matrix over one grid (plain values: copyable).
struct Layout {
  int context = -1;           ///< BLACS context
  int nprow = 1, npcol = 1;   ///< grid shape
  int myrow = 0, mycol = 0;   ///< this process in the grid
  int rows = 0, cols = 0;     ///< global size
  int nb = 1;                 ///< block size (rows and columns)
  int local_rows = 0, local_cols = 0;

  static Layout make(const BlacsGrid& grid, int rows, int cols, int nb);
  int lld() const { return local_rows > 0 ? local_rows : 1; }
  /// Global row of local row lr (ScaLAPACK INDXL2G).
  int global_row(int lr) const { return ((lr / nb) * nprow + myrow) * nb + lr % nb; }
  int global_col(int lc) const { return ((lc / nb) * npcol + mycol) * nb + lc % nb; }
  bool owns_row(int gi) const { return (gi / nb) % nprow == myrow; }
  bool owns_col(int gj) const { return (gj / nb) % npcol == mycol; }
  /// Local index of an owned global row/column (ScaLAPACK INDXG2L).
  int local_row(int gi) const { return (gi / (nb * nprow)) * nb + gi % nb; }
  int local_col(int gj) const { return (gj / (nb * npcol)) * nb + gj % nb; }
  /// Number of local rows with global index < gi (the local rows of a prefix).
  int local_rows_before(int gi) const;
  /// The ScaLAPACK array descriptor (DESCINIT).
  std::array<int, 9> descriptor() const;
  /// Global rows of this process's local rows, in local order.
  std::vector<int> global_rows() const;
  std::vector<int> global_cols() const;
};

/// Asks the kernel to back [p, p + bytes) with transparent huge pages (madvise
/// MADV_HUGEPAGE on the whole 4 KiB pages inside), to be called before the first touch. For
/// large matrices this cuts the page faults of the first touch (2 MiB instead of 4 KiB per
/// fault) and the TLB misses of column-strided BLAS access. Only advice: without THP support
/// nothing changes.
void advise_huge_pages(void* p, std::size_t bytes);

/// n zeros in storage advised for huge pages (advise_huge_pages before the zeros are written).
std::vector<double> zeroed_storage(std::size_t n);

/// m.resize(rows, cols) (content undefined, as Eigen's), new storage advised for huge pages
/// before anything touches it: for the large work matrices reused between batches.
inline void resize_advised(Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols) {
  const double* before = m.data();
  m.resize(rows, cols);
  if (m.data() != before && m.size() > 0) advise_huge_pages(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double));
}

/// The columns `which` of m into `into` (a work matrix reused between batches, advised for
/// huge pages when it grows).
void pick_columns(const Eigen::MatrixXd& m, const std::vector<int>& which, Eigen::MatrixXd& into);

/// True when which == 0, 1, ..., which.size() - 1 (the picked columns are m's own leading ones).
bool is_prefix(const std::vector<int>& which);

template <Structure S>
class BlockCyclicMatrix {
 public:
  /// A zero matrix rows x cols in nb x nb blocks on grid.
  BlockCyclicMatrix(const BlacsGrid& grid, int rows, int cols, int nb)
      : BlockCyclicMatrix(Layout::make(grid, rows, cols, nb)) {}
  explicit BlockCyclicMatrix(const Layout& layout)
      : layout_(layout),
        local_(zeroed_storage(static_cast<std::size_t>(layout.lld()) * static_cast<std::size_t>(layout.local_cols))) {}
  /// Takes over local storage whose content has structure S (used by the structure-changing
  /// operations of scalapack.hpp).
  BlockCyclicMatrix(const Layout& layout, std::vector<double>&& local) : layout_(layout), local_(std::move(local)) {
    GRACELOOP_REQUIRE(local_.size() == static_cast<std::size_t>(layout.lld()) * static_cast<std::size_t>(layout.local_cols),
                      "local storage does not match the layout");
  }

  static constexpr Structure structure = S;
  const Layout& layout() const { return layout_; }
  int rows() const { return layout_.rows; }
  int cols() const { return layout_.cols; }
  /// Local part, column-major, leading dimension layout().lld().
  double* data() { return local_.data(); }
  const double* data() const { return local_.data(); }
  Eigen::Map<Eigen::MatrixXd> local() { return {local_.data(), layout_.lld(), layout_.local_cols}; }
  Eigen::Map<const Eigen::MatrixXd> local() const { return {local_.data(), layout_.lld(), layout_.local_cols}; }
  /// Releases the local storage (for a structure change).
  std::vector<double> release() && { return std::move(local_); }

  /// The whole matrix on every process of comm (for small matrices: vectors, tests). For
  /// symmetric_upper the lower triangle is filled from the upper one; for upper_triangular
  /// the strict lower triangle is zero.
  Eigen::MatrixXd gather(const Comm& comm) const;

 private:
  Layout layout_;
  std::vector<double> local_;
};

/// A general matrix (or vector, cols = 1) from a full matrix held on every process.
BlockCyclicMatrix<Structure::general> distribute(const BlacsGrid& grid, const Eigen::MatrixXd& full, int nb);

/// Gathers any local storage by layout into a full matrix on every process (sum-reduce).
Eigen::MatrixXd gather_local(const Layout& layout, const double* local, const Comm& comm);

template <Structure S>
Eigen::MatrixXd BlockCyclicMatrix<S>::gather(const Comm& comm) const {
  Eigen::MatrixXd full = gather_local(layout_, local_.data(), comm);
  if constexpr (S == Structure::symmetric_upper) {
    full.template triangularView<Eigen::StrictlyLower>() = full.transpose().template triangularView<Eigen::StrictlyLower>();
  } else if constexpr (S == Structure::upper_triangular) {
    full.template triangularView<Eigen::StrictlyLower>().setZero();
  }
  return full;
}

}  // namespace graceloop::parallel
