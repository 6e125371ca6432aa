// Files that SIGTERM or SIGINT must not leave behind (lock files, temporary outputs): they
// are registered here while they exist, and the handlers, installed once by main, remove every
// registered path and then end the process by the same signal, so that its exit status is that
// of a process killed by it (128 + signal in a shell: 143 for SIGTERM, 130 for SIGINT).
//
// The registry is graceloop's one mutable global, because a signal handler can reach nothing
// else: a fixed table of path slots, each with a lock-free atomic state, which the handler
// reads without locks or allocation and acts on with async-signal-safe calls only (unlink(2),
// raise(3)). Files that a resumed run needs (an orbit's .rows and .ckpt) are not registered.
#pragma once

#include <cstddef>
#include <filesystem>

namespace graceloop::io {

/// Most paths registered at once (one lock per scenario of a campaign's rank, plus a few
/// temporary files).
inline constexpr std::size_t max_removed_on_signal = 1024;

/// Installs the SIGTERM and SIGINT handlers (call from main before any command runs). A
/// signal that the process inherited as ignored stays ignored.
void remove_registered_files_on_signals();

/// A path removed if SIGTERM or SIGINT ends the process while this object holds it.
class RemovedOnSignal {
 public:
  RemovedOnSignal() = default;
  /// Registers `path` (PreconditionError when more than max_removed_on_signal are held or the
  /// path has 4096 bytes or more).
  explicit RemovedOnSignal(const std::filesystem::path& path);
  RemovedOnSignal(RemovedOnSignal&& o) noexcept;
  RemovedOnSignal& operator=(RemovedOnSignal&& o) noexcept;
  RemovedOnSignal(const RemovedOnSignal&) = delete;
  RemovedOnSignal& operator=(const RemovedOnSignal&) = delete;
  ~RemovedOnSignal();
  /// The path is no longer removed on a signal.
  void release();

 private:
  long slot_ = -1;
};

}  // namespace graceloop::io
