#include "parallel/row_share.hpp"

#include <numeric>

#include "parallel/block_cyclic.hpp"

namespace graceloop::parallel {

namespace {

bool all_columns(const std::vector<int>& needed, int width) {
  return static_cast<int>(needed.size()) == width && is_prefix(needed);
}

}  // namespace

RowShare::RowShare(const Comm& comm, std::vector<int> needed, int width) : comm_(comm), width_(width) {
  for (std::size_t j = 0; j < needed.size(); ++j)
    GRACELOOP_REQUIRE(needed[j] >= 0 && needed[j] < width && (j == 0 || needed[j] > needed[j - 1]),
                      "RowShare: the needed columns must be ascending and inside the width");
  const int p = comm.size();
  int mine = static_cast<int>(needed.size());
  std::vector<int> counts(static_cast<std::size_t>(p)), displacements(static_cast<std::size_t>(p));
  GRACELOOP_MPI(MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm.raw()));
  std::exclusive_scan(counts.begin(), counts.end(), displacements.begin(), 0);
  std::vector<int> all(static_cast<std::size_t>(displacements.back() + counts.back()));
  GRACELOOP_MPI(MPI_Allgatherv(needed.data(), mine, MPI_INT, all.data(), counts.data(), displacements.data(), MPI_INT,
                               comm.raw()));
  for (int q = 0; q < p; ++q) {
    auto b = all.begin() + displacements[static_cast<std::size_t>(q)];
    needed_by_.emplace_back(b, b + counts[static_cast<std::size_t>(q)]);
    all_by_.push_back(all_columns(needed_by_.back(), width));
  }
  in_.resize(static_cast<std::size_t>(p));
  out_.resize(static_cast<std::size_t>(p));
  chunks_.resize(static_cast<std::size_t>(p));
}

std::pair<int, int> RowShare::share(int count, int q) const {
  const long p = comm_.size();
  return {static_cast<int>(count * static_cast<long>(q) / p), static_cast<int>(count * (static_cast<long>(q) + 1) / p)};
}

const std::vector<const Eigen::MatrixXd*>& RowShare::exchange(const Eigen::MatrixXd& mine, int count) {
  const int p = comm_.size(), me = comm_.rank();
  const auto [lo, hi] = share(count);
  GRACELOOP_REQUIRE(mine.rows() == hi - lo && (mine.cols() == width_ || hi == lo),
                    "RowShare::exchange: this process's share has the wrong shape");
  const auto ume = static_cast<std::size_t>(me);
  const std::vector<int>& cols = needed();
  std::vector<MPI_Request> requests;
  requests.reserve(2 * static_cast<std::size_t>(p));
  for (int q = 0; q < p; ++q) {  // receives first, then sends
    if (q == me) continue;
    const auto uq = static_cast<std::size_t>(q);
    const auto [q_lo, q_hi] = share(count, q);
    resize_advised(in_[uq], q_hi - q_lo, static_cast<Eigen::Index>(cols.size()));
    chunks_[uq] = &in_[uq];
    if (in_[uq].size() == 0) continue;
    requests.emplace_back();
    GRACELOOP_MPI(MPI_Irecv(in_[uq].data(), static_cast<int>(in_[uq].size()), MPI_DOUBLE, q, 0, comm_.raw(), &requests.back()));
    received_ += static_cast<double>(in_[uq].size());
  }
  for (int q = 0; q < p; ++q) {
    const auto uq = static_cast<std::size_t>(q);
    if (q == me || hi == lo || needed_by_[uq].empty()) continue;
    const Eigen::MatrixXd* send = &mine;
    if (!all_by_[uq]) {
      pick_columns(mine, needed_by_[uq], out_[uq]);
      send = &out_[uq];
    }
    requests.emplace_back();
    GRACELOOP_MPI(MPI_Isend(send->data(), static_cast<int>(send->size()), MPI_DOUBLE, q, 0, comm_.raw(), &requests.back()));
  }
  if (hi == lo) {
    resize_advised(out_[ume], 0, static_cast<Eigen::Index>(cols.size()));
    chunks_[ume] = &out_[ume];
  } else if (all_by_[ume]) {
    chunks_[ume] = &mine;
  } else {
    pick_columns(mine, cols, out_[ume]);
    chunks_[ume] = &out_[ume];
  }
  GRACELOOP_MPI(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE));
  return chunks_;
}

}  // namespace graceloop::parallel
