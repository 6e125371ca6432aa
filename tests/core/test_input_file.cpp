// The input check of every reader (core/input_file.hpp): kinds that are no regular file are
// named (a FIFO without blocking: the check is stat, never open), sizes above the limit refused.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/inertia.hpp"
#include "core/input_file.hpp"

using namespace graceloop;
namespace fs = std::filesystem;

namespace {

std::string problem_of(const fs::path& p, std::uintmax_t limit) {
  try {
    require_regular_input(p, "a test file", limit);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, p.string());
    return e.what();
  }
  return "";
}

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("graceloop-input-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

// Guards finding 1 of issue 22: a FIFO as eop_file blocked in open() and /dev/zero as the
// gravity file read forever; both are refused at once, naming the kind.
TEST(InputFile, NamesKindsThatAreNoRegularFile) {
  const fs::path d = scratch();
  const fs::path fifo = d / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(problem_of(fifo, 100).find("FIFO"), std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  EXPECT_NE(problem_of("/dev/zero", 100).find("character device"), std::string::npos);
  EXPECT_NE(problem_of(d, 100).find("is a directory"), std::string::npos);
  EXPECT_NE(problem_of(d / "none", 100).find("not found"), std::string::npos);
  fs::remove_all(d);
}

// Guards the size limit: refused above it (naming both sizes), accepted at it.
TEST(InputFile, RefusesFilesAboveTheLimitOfTheirKind) {
  const fs::path d = scratch(), f = d / "ten.txt";
  std::ofstream(f) << "0123456789";
  EXPECT_EQ(problem_of(f, 10), "");
  EXPECT_NE(problem_of(f, 9).find("is 10 bytes; at most 9 bytes are accepted for a test file"), std::string::npos);
  fs::remove_all(d);
}

// Guards the one inertia check of shapes and scenarios: the scenario's {1, 1, 100} of issue 22
// (triangle inequality), a tensor that is not positive definite, a NaN, and a real one
// (Leipner et al.'s standard shape) accepted.
TEST(Inertia, RefusesTensorsNoBodyHas) {
  Eigen::Matrix3d I = Eigen::Vector3d(1, 1, 100).asDiagonal();
  EXPECT_NE(inertia_problem(I).value_or("").find("triangle inequality"), std::string::npos);
  I = Eigen::Vector3d(1, -1, 1).asDiagonal();
  EXPECT_NE(inertia_problem(I).value_or("").find("positive"), std::string::npos);
  I(0, 0) = std::nan("");
  EXPECT_TRUE(inertia_problem(I));
  I << 110.49, -1.02, 0.35, -1.02, 580.67, 0.04, 0.35, 0.04, 649.69;
  EXPECT_FALSE(inertia_problem(I));
  I = Eigen::Vector3d(1, 1, 2).asDiagonal();  // a flat plate: the bound itself is a body
  EXPECT_FALSE(inertia_problem(I));
}
