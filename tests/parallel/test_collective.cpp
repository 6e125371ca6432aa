// Collective error handling and the BLACS grid on 2 real MPI ranks.
#include <gtest/gtest.h>

#include <vector>

#include "parallel/blacs.hpp"
#include "parallel/mpi.hpp"

using namespace graceloop;
using namespace graceloop::parallel;

TEST(Collective, ErrorOnOneRankReachesAll) {
  auto world = Comm::world();
  ASSERT_EQ(world.size(), 2);
  try {
    collective(world, [&] {
      if (world.rank() == 1) throw InputError({"x.yaml", 3, "k"}, "bad value");
    });
    FAIL() << "no CollectiveError on rank " << world.rank();
  } catch (const CollectiveError& e) {
    EXPECT_EQ(e.failing_rank(), 1);
    EXPECT_NE(std::string(e.what()).find("x.yaml:3: key 'k': bad value"), std::string::npos) << e.what();
  }
}

TEST(Collective, LowestFailingRankWins) {
  auto world = Comm::world();
  try {
    collective(world, [&] { throw Error("failure on " + std::to_string(world.rank())); });
    FAIL();
  } catch (const CollectiveError& e) {
    EXPECT_EQ(e.failing_rank(), 0);
    EXPECT_NE(std::string(e.what()).find("failure on 0"), std::string::npos);
  }
}

// Guards: without an error the work runs exactly once on every rank, its effects are kept,
// and nothing is thrown (a collective that skipped, repeated or lost the work fails here).
TEST(Collective, NoErrorRunsTheWorkOnceOnEveryRank) {
  auto world = Comm::world();
  int runs = 0;
  std::vector<int> result;
  EXPECT_NO_THROW(collective(world, [&] {
    ++runs;
    result.push_back(world.rank());
  }));
  EXPECT_EQ(runs, 1);
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0], world.rank());
  EXPECT_DOUBLE_EQ(world.sum(static_cast<double>(runs)), static_cast<double>(world.size()));
}

TEST(Mpi, ErrorsCarryMpiErrorString) {
  auto world = Comm::world();
  int v = 0;
  try {
    GRACELOOP_MPI(MPI_Bcast(&v, 1, MPI_INT, 99, world.raw()));  // root 99 does not exist
    FAIL();
  } catch (const MpiError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("MPI_Bcast"), std::string::npos) << m;
    EXPECT_NE(m.find("MPI_ERR_ROOT"), std::string::npos) << m;
  }
}

TEST(Blacs, GridAndNumroc) {
  auto world = Comm::world();
  BlacsGrid grid = BlacsGrid::squarest(world);
  EXPECT_EQ(grid.nprow(), 1);
  EXPECT_EQ(grid.npcol(), 2);
  EXPECT_EQ(grid.mycol(), world.rank());
  // 10 columns in blocks of 3 over 2 processes: process 0 owns blocks 0 and 2 (6 columns),
  // process 1 owns block 1 and the last column (4).
  EXPECT_EQ(numroc(10, 3, 0, 2), 6);
  EXPECT_EQ(numroc(10, 3, 1, 2), 4);
}
