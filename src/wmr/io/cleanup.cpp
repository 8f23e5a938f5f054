// wmr-asmc -- temporary-file cleanup on signals (see cleanup.hpp).

#include "wmr/io/cleanup.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstddef>
#include <cstring>
#include <initializer_list>

#include <fcntl.h>
#include <unistd.h>

namespace wmr::io {

// ---------------------------------------------------------------------------
// Signal cleanup registry
//
// Fixed-size, statically allocated: the handler only does lock-free atomic
// operations, unlink(2), sigaction(2) and raise(3), all async-signal-safe.
// Slot states: free -> claimed (path being copied) -> active -> (removed by
// the handler) -> free.
// ---------------------------------------------------------------------------

namespace {

static_assert(ATOMIC_INT_LOCK_FREE == 2, "need lock-free atomic<int> for the signal handler");

constexpr int kSlots = 32;
constexpr std::size_t kSlotPathMax = 4096;  // PATH_MAX on Linux
enum SlotState : int { kFree = 0, kClaimed = 1, kActive = 2, kRemoved = 3 };

std::atomic<int> g_slot_state[kSlots];  // static storage: zero == kFree
char g_slot_path[kSlots][kSlotPathMax];
std::atomic<int> g_interrupted{0};

void cleanup_signal_handler(int sig) {
  const int saved_errno = errno;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kActive;
    if (g_slot_state[i].compare_exchange_strong(expected, kRemoved, std::memory_order_acq_rel))
      ::unlink(g_slot_path[i]);
  }
  if (sig == SIGINT && g_interrupted.exchange(1) == 0) {
    errno = saved_errno;
    return;  // first SIGINT: let the application stop cleanly
  }
  // SIGTERM, or a second SIGINT: terminate with the default action.  The
  // signal is blocked while we are in the handler, so it is delivered as
  // soon as the handler returns.
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = SIG_DFL;
  sigemptyset(&sa.sa_mask);
  ::sigaction(sig, &sa, nullptr);
  ::raise(sig);
  errno = saved_errno;
}

}  // namespace

int register_temp_file(const std::string& path) noexcept {
  if (path.size() >= kSlotPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (g_slot_state[i].compare_exchange_strong(expected, kClaimed, std::memory_order_acq_rel)) {
      std::memcpy(g_slot_path[i], path.c_str(), path.size() + 1);
      g_slot_state[i].store(kActive, std::memory_order_release);
      return i;
    }
  }
  return -1;  // registry full: output still works, just no signal cleanup
}

void unregister_temp_file(int slot) noexcept {
  if (slot >= 0) g_slot_state[slot].store(kFree, std::memory_order_release);
}

bool temp_file_removed_by_signal(int slot) noexcept {
  return slot >= 0 && g_slot_state[slot].load(std::memory_order_acquire) == kRemoved;
}

void install_cleanup_on_signals() noexcept {
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction old;
    if (::sigaction(sig, nullptr, &old) == 0 && !(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_IGN)
      continue;  // keep signals ignored (nohup, background jobs)
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = cleanup_signal_handler;
    sigfillset(&sa.sa_mask);  // no nesting of our handler with other signals
    sa.sa_flags = SA_RESTART;
    ::sigaction(sig, &sa, nullptr);
  }
}

bool open_standard_fds() noexcept {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    // The lowest free descriptor is `fd` (the ones below it are open by now).
    const int got = ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
    if (got < 0) return false;
    if (got != fd) {
      if (::dup2(got, fd) < 0) return false;
      ::close(got);
    }
  }
  return true;
}

bool interrupted() noexcept { return g_interrupted.load(std::memory_order_relaxed) != 0; }

void clear_interrupted() noexcept { g_interrupted.store(0, std::memory_order_relaxed); }

}  // namespace wmr::io
