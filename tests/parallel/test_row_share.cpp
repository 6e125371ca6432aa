// Rows computed once and shared (parallel::RowShare) on 2 real MPI ranks: the exchanged batch
// equals the columns of a matrix every rank can build in full (the analytic reference
// m(i, j) = 1000 i + j), for needed columns that differ by rank, ragged and tiny batches.
#include <gtest/gtest.h>

#include <vector>

#include "parallel/row_share.hpp"

using namespace graceloop;
using namespace graceloop::parallel;

namespace {

double value(long i, long j) { return 1000.0 * static_cast<double>(i) + static_cast<double>(j); }

/// The share of rows [lo, hi) of a batch starting at row `first`, all `width` columns.
Eigen::MatrixXd share_of(long first, int lo, int hi, int width) {
  Eigen::MatrixXd m(hi - lo, width);
  for (int j = 0; j < width; ++j)
    for (int i = lo; i < hi; ++i) m(i - lo, j) = value(first + i, j);
  return m;
}

}  // namespace

// Guards: every rank gets exactly its own columns of every row of the batch, as one chunk per
// rank in row order, whoever computed them; batches of 1 (one rank has no rows) and of odd
// length; a receiver of all columns (rank 0 sends unpacked) and of a subset; the count of
// values received from the other rank.
TEST(RowShare, EachRankReceivesItsColumnsOfEveryRow) {
  auto world = Comm::world();
  ASSERT_EQ(world.size(), 2);
  const int width = 9;
  const std::vector<int> needed = world.rank() == 0 ? std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8} : std::vector<int>{1, 3, 8};
  RowShare rows(world, needed, width);
  EXPECT_EQ(rows.needed(), needed);
  double expected_received = 0;
  long first = 0;
  for (int count : {7, 1, 10, 2}) {
    const auto [lo, hi] = rows.share(count);
    EXPECT_EQ(lo, world.rank() == 0 ? 0 : count / 2);
    EXPECT_EQ(hi, world.rank() == 0 ? count / 2 : count);
    const Eigen::MatrixXd mine = share_of(first, lo, hi, width);  // outlives the chunks (one of them is mine)
    const auto& chunks = rows.exchange(mine, count);
    ASSERT_EQ(chunks.size(), 2u);
    for (int q = 0; q < 2; ++q) {
      const Eigen::MatrixXd& chunk = *chunks[static_cast<std::size_t>(q)];
      const auto [q_lo, q_hi] = rows.share(count, q);
      ASSERT_EQ(chunk.rows(), q_hi - q_lo);
      ASSERT_EQ(chunk.cols(), static_cast<Eigen::Index>(needed.size()));
      for (std::size_t j = 0; j < needed.size(); ++j)
        for (int i = q_lo; i < q_hi; ++i)
          EXPECT_EQ(chunk(i - q_lo, static_cast<Eigen::Index>(j)), value(first + i, needed[j])) << i << " " << j;
    }
    expected_received += static_cast<double>(count - (hi - lo)) * static_cast<double>(needed.size());
    first += count;
  }
  EXPECT_EQ(rows.received_values(), expected_received);
}

// Guards: a broken precondition names the check (columns not ascending, a share of the wrong
// shape) instead of exchanging garbage.
TEST(RowShare, BadArgumentsAreNamed) {
  auto world = Comm::world();
  EXPECT_THROW(RowShare(world, {3, 1}, 5), Error);
  RowShare rows(world, {0, 1}, 2);
  try {
    rows.exchange(Eigen::MatrixXd::Zero(5, 2), 4);  // a share of 2 rows expected
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wrong shape"), std::string::npos) << e.what();
  }
}
