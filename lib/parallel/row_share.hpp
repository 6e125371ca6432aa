// Rows computed once and shared: the rows of a batch (e.g. of a design matrix) are split
// into contiguous shares over the processes of a communicator; each process computes its
// share in full width and receives from every other process that process's share restricted
// to the columns it needs itself. The batch comes back as P chunks in row order (chunk q: the
// rows process q computed), so nothing is reassembled: a consumer that works through rows in
// order (a time-recursive filter, a rank-k update) takes the chunks one after the other.
// Row work per process falls as 1/P; the values each process receives are
// (P-1)/P x rows x needed columns (point-to-point, contiguous buffers: a sender packs only
// for a receiver that needs a subset of the columns).
//
// The shares are rows [count q / P, count (q+1) / P) for process q: fixed by count and P, so
// a row's values do not depend on who computes it.
#pragma once

#include <Eigen/Core>

#include <utility>
#include <vector>

#include "parallel/mpi.hpp"

namespace graceloop::parallel {

class RowShare {
 public:
  /// `needed`: the columns (ascending, in [0, width)) this process needs. Collective over comm.
  RowShare(const Comm& comm, std::vector<int> needed, int width);

  /// The rows [first, last) of a batch of `count` rows that process q computes.
  std::pair<int, int> share(int count, int q) const;
  std::pair<int, int> share(int count) const { return share(count, comm_.rank()); }

  /// `mine`: this process's share of a batch of `count` rows, all `width` columns
  /// (column-major; any width when the share is empty). Returns the batch as P chunks in row
  /// order, chunk q being process q's rows of the needed columns (rows x needed().size(),
  /// column-major); valid until the next call (chunk rank() is `mine` itself when every
  /// column is needed). Collective.
  const std::vector<const Eigen::MatrixXd*>& exchange(const Eigen::MatrixXd& mine, int count);

  const std::vector<int>& needed() const { return needed_by_[static_cast<std::size_t>(comm_.rank())]; }
  /// Values received from other processes so far (x 8 B: the bytes moved).
  double received_values() const { return received_; }

 private:
  const Comm& comm_;
  int width_;
  std::vector<std::vector<int>> needed_by_;  // every process's needed columns, by rank
  std::vector<bool> all_by_;                 // needed_by_[q] is every column
  std::vector<Eigen::MatrixXd> in_, out_;    // received chunks and packed sends, by rank
  std::vector<const Eigen::MatrixXd*> chunks_;
  double received_ = 0;
};

}  // namespace graceloop::parallel
