// gtest main for tests run under mpiexec: every rank runs every test; rank 0 prints the
// usual report, the other ranks only their failures (with the rank), so that a failure seen
// on one rank alone is not hidden.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "parallel/mpi.hpp"

namespace {

/// Prints each failed assertion of this rank with the rank and the test's name.
class RankFailurePrinter : public ::testing::EmptyTestEventListener {
 public:
  explicit RankFailurePrinter(int rank) : rank_(rank) {}
  // The test's name is taken at its start: gtest holds its lock while it reports a result.
  void OnTestStart(const ::testing::TestInfo& test) override {
    name_ = std::string(test.test_suite_name()) + "." + test.name();
  }
  void OnTestPartResult(const ::testing::TestPartResult& r) override {
    if (!r.failed()) return;
    std::fprintf(stderr, "[rank %d] %s: %s:%d: failure\n%s\n", rank_, name_.c_str(), r.file_name() ? r.file_name() : "?",
                 r.line_number(), r.message());
  }

 private:
  int rank_;
  std::string name_;
};

}  // namespace

int main(int argc, char** argv) {
  graceloop::parallel::Environment env(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  auto world = graceloop::parallel::Comm::world();
  if (world.rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new RankFailurePrinter(world.rank()));
  }
  int rc = RUN_ALL_TESTS();
  // A test failing on any rank fails the run on every rank.
  int worst = 0;
  MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return worst;
}
