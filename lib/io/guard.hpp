// Guards of an output before any work: the path can be written (parent writable, not a
// directory, a name short enough for the side files graceloop and MPI-IO add), the disk has
// room for what a command estimates it will write (and the node the memory), and no other
// process writes the same output at the same time (a lock file naming its holder).
// docs/faults.md lists the limits.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/signal_cleanup.hpp"

namespace graceloop::io {

/// Longest output file name graceloop accepts [characters]: NAME_MAX (255) less room for the
/// suffixes of its side files (.tmp, .ckpt.tmp, .rows, .lock) and of MPI-IO's shared-file
/// pointers.
inline constexpr std::size_t max_output_name = 200;

/// InputError naming `option` unless `path` can be created as a file: not an existing
/// directory, a name of at most max_output_name characters, and an existing or creatable
/// parent that this process may write into.
void check_output_file(const std::filesystem::path& path, const std::string& option);
/// The same for a directory that will hold outputs (it may exist).
void check_output_directory(const std::filesystem::path& path, const std::string& option);

/// InputError unless the file system that will hold `path` has `bytes` (+5 %) available;
/// `what` says what needs the room (e.g. "the noise series: 3.2e9 samples").
void require_free_space(const std::filesystem::path& path, double bytes, const std::string& what);

/// The physical memory of this node [bytes] (0 when unknown).
double physical_memory_bytes();

/// Human-readable size ("2.50 GB").
std::string bytes_text(double bytes);

/// An exclusive lock on `file` (created if absent; flock, so that it ends with the process,
/// even after kill -9) that records its holder (pid, host, time, what). A second process gets
/// an InputError naming the holder. The lock file is removed when the lock is released, and
/// when SIGTERM or SIGINT ends the process (io/signal_cleanup.hpp).
class Lock {
 public:
  Lock() = default;
  Lock(const std::filesystem::path& file, const std::string& purpose);
  Lock(Lock&& o) noexcept;
  Lock& operator=(Lock&& o) noexcept;
  Lock(const Lock&) = delete;
  Lock& operator=(const Lock&) = delete;
  ~Lock();
  bool held() const { return fd_ >= 0; }
  const std::filesystem::path& file() const { return file_; }

 private:
  void release();
  std::filesystem::path file_;
  int fd_ = -1;
  RemovedOnSignal removal_;
};

/// One output of a command: a file, or a folder that will hold its files.
struct Output {
  std::filesystem::path path;
  bool folder = false;
};

/// InputError (naming `option`) unless the outputs can be written (check_output_file or
/// check_output_directory), none of them is one of `inputs` (the same file by path, or through
/// a link by inode), and no two outputs are one. Checks
/// only; nothing is created.
void check_outputs(const std::vector<Output>& outputs, const std::vector<std::filesystem::path>& inputs,
                   const std::string& option);

/// What one command writes, claimed before any work and held while it works, as the stages
/// hold theirs: check_outputs, then each output's folder created and each output locked
/// (NAME.lock for a file, FOLDER/.lock for a folder; Lock above). On MPI runs the rank that
/// writes claims (rank 0 for collective files), inside parallel::collective.
class OutputClaim {
 public:
  OutputClaim() = default;
  OutputClaim(const std::vector<Output>& outputs, const std::vector<std::filesystem::path>& inputs,
              const std::string& option, const std::string& purpose);

 private:
  std::vector<Lock> locks_;
};

}  // namespace graceloop::io
