// Files that SIGTERM and SIGINT must not leave behind (io/signal_cleanup.hpp): a process
// holding an output's lock, a temporary HDF5 file and a temporary text file is ended by the
// signal itself (so that its exit status is 128 + signal) with all three removed, while a
// file whose registration was released stays and an inherited SIG_IGN stays in force.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <fstream>

#include "io/guard.hpp"
#include "io/hdf5.hpp"
#include "io/signal_cleanup.hpp"
#include "testing/testing.hpp"

using namespace graceloop;
namespace fs = std::filesystem;

namespace {

/// In the death-test child: takes the lock, opens a writer and a registered text file, keeps
/// one released registration, and raises `signal_number`.
void hold_files_and_raise(const fs::path& dir, int signal_number) {
  io::remove_registered_files_on_signals();
  const io::Lock lock(dir / "out.h5.lock", "test");
  io::Writer writer(dir / "out.h5", io::make_provenance("test", ""));
  std::ofstream(dir / "notes.txt.tmp") << "partial";
  const io::RemovedOnSignal text(dir / "notes.txt.tmp");
  std::ofstream(dir / "kept.rows") << "resume state";
  io::RemovedOnSignal kept(dir / "kept.rows");
  kept.release();
  std::raise(signal_number);
  std::exit(0);  // not reached: the signal ends the process
}

/// The registered files are gone; the released one is there (which also shows that the child
/// wrote into this folder, so that the checks above it can fail).
void expect_removed(const fs::path& dir) {
  EXPECT_FALSE(fs::exists(dir / "out.h5.lock"));
  EXPECT_FALSE(fs::exists(dir / "out.h5.tmp"));
  EXPECT_FALSE(fs::exists(dir / "out.h5"));
  EXPECT_FALSE(fs::exists(dir / "notes.txt.tmp"));
  EXPECT_TRUE(fs::exists(dir / "kept.rows")) << "a released path is not removed";
}

}  // namespace

TEST(SignalCleanupDeathTest, SigtermRemovesLockAndTemporaryFiles) {
  const fs::path dir = test::temp_dir("signal_term");
  EXPECT_EXIT(hold_files_and_raise(dir, SIGTERM), testing::KilledBySignal(SIGTERM), "");
  expect_removed(dir);
}

TEST(SignalCleanupDeathTest, SigintRemovesLockAndTemporaryFiles) {
  const fs::path dir = test::temp_dir("signal_int");
  EXPECT_EXIT(hold_files_and_raise(dir, SIGINT), testing::KilledBySignal(SIGINT), "");
  expect_removed(dir);
}

TEST(SignalCleanupDeathTest, InheritedIgnoreStaysInForce) {
  const fs::path dir = test::temp_dir("signal_ignored");
  EXPECT_EXIT(
      {
        std::signal(SIGINT, SIG_IGN);
        io::remove_registered_files_on_signals();
        const io::Lock lock(dir / "x.lock", "test");
        std::raise(SIGINT);
        std::exit(fs::exists(dir / "x.lock") ? 0 : 1);
      },
      testing::ExitedWithCode(0), "");
}
