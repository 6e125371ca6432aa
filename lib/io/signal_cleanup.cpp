#include "io/signal_cleanup.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

#include "core/error.hpp"

namespace graceloop::io {

namespace {

constexpr std::size_t path_bytes = 4096;  // PATH_MAX on Linux, with its NUL
enum SlotState : int { free_slot = 0, being_written = 1, registered = 2 };
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the slot states without locks");

struct Slot {
  std::atomic<int> state{free_slot};
  char path[path_bytes] = {};
};

/// The registry (see the header): the only state the handler uses. Zero-initialised storage,
/// so that its pages cost nothing until used.
Slot registry[max_removed_on_signal];

extern "C" void remove_registered_and_end(int signal_number) {
  for (Slot& s : registry)
    if (s.state.load(std::memory_order_acquire) == registered) ::unlink(s.path);
  // SA_RESETHAND has restored the default action: the signal ends the process (at once, or
  // when the handler returns, as the signal is blocked during it).
  ::raise(signal_number);
}

}  // namespace

void remove_registered_files_on_signals() {
  for (int signal_number : {SIGTERM, SIGINT}) {
    struct sigaction old {};
    ::sigaction(signal_number, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;
    struct sigaction sa {};
    sa.sa_handler = remove_registered_and_end;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGTERM);  // one handler at a time
    sigaddset(&sa.sa_mask, SIGINT);
    sa.sa_flags = SA_RESETHAND;
    ::sigaction(signal_number, &sa, nullptr);
  }
}

RemovedOnSignal::RemovedOnSignal(const std::filesystem::path& path) {
  const std::string& text = path.native();
  GRACELOOP_REQUIRE(text.size() < path_bytes, "path of " + std::to_string(text.size()) + " bytes: " + text.substr(0, 60));
  for (std::size_t i = 0; i < max_removed_on_signal; ++i) {
    int expected = free_slot;
    if (!registry[i].state.compare_exchange_strong(expected, being_written, std::memory_order_acq_rel)) continue;
    std::memcpy(registry[i].path, text.c_str(), text.size() + 1);
    registry[i].state.store(registered, std::memory_order_release);
    slot_ = static_cast<long>(i);
    return;
  }
  GRACELOOP_REQUIRE(false, "more than " + std::to_string(max_removed_on_signal) + " files to remove on a signal");
}

RemovedOnSignal::RemovedOnSignal(RemovedOnSignal&& o) noexcept : slot_(o.slot_) { o.slot_ = -1; }

RemovedOnSignal& RemovedOnSignal::operator=(RemovedOnSignal&& o) noexcept {
  if (this != &o) {
    release();
    slot_ = o.slot_;
    o.slot_ = -1;
  }
  return *this;
}

RemovedOnSignal::~RemovedOnSignal() { release(); }

void RemovedOnSignal::release() {
  if (slot_ < 0) return;
  registry[slot_].state.store(free_slot, std::memory_order_release);
  slot_ = -1;
}

}  // namespace graceloop::io
