// wmr-asmc -- temporary-file cleanup on signals (see cleanup.hpp).

#include "wmr/io/cleanup.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <mutex>
#include <new>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace wmr::io {

// ---------------------------------------------------------------------------
// Signal cleanup registry
//
// No fixed number of slots, and still nothing for the handler but lock-free
// atomic loads and compare-exchanges, unlink(2), sigaction(2) and raise(3)
// (all async-signal-safe): the slots live in chunks of doubling size (chunk k
// holds 16 << k slots), allocated outside signal context, under a mutex, by
// register_temp_file() and published through an atomic pointer; a chunk never
// moves and is never freed, so the handler can walk every published chunk at
// any moment. 27 chunks hold 2^31 slots. Slot states: free -> claimed (path
// being copied) -> active -> free (unregistered) or removed (the handler took
// it: then it stays removed, so the handler's read of its path never races
// with a new owner's write).
// ---------------------------------------------------------------------------

namespace {

static_assert(ATOMIC_INT_LOCK_FREE == 2, "need lock-free atomic<int> for the signal handler");

constexpr int kChunks = 27;
constexpr int kFirstChunkSlots = 16;
constexpr std::size_t kSlotPathMax = 4096;  // PATH_MAX on Linux
enum SlotState : int { kFree = 0, kClaimed = 1, kActive = 2, kRemoved = 3 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kSlotPathMax];
};

std::atomic<Slot*> g_chunk[kChunks];  // static storage: all null
std::mutex g_grow;                    // serialises allocating a chunk (never taken by the handler)
std::atomic<int> g_interrupted{0};

constexpr int chunk_slots(int k) { return kFirstChunkSlots << k; }
constexpr int chunk_first(int k) { return kFirstChunkSlots * ((1 << k) - 1); }  // index of chunk k's slot 0

Slot* slot_at(int index) noexcept {
  if (index < 0) return nullptr;
  for (int k = 0; k < kChunks; ++k) {
    if (index < chunk_first(k) + chunk_slots(k)) {
      Slot* c = g_chunk[k].load(std::memory_order_acquire);
      return c ? &c[index - chunk_first(k)] : nullptr;
    }
  }
  return nullptr;
}

void remove_all_temp_files() noexcept {
  for (int k = 0; k < kChunks; ++k) {
    Slot* c = g_chunk[k].load(std::memory_order_acquire);
    if (c == nullptr) break;  // chunks are published in order
    for (int i = 0; i < chunk_slots(k); ++i) {
      int expected = kActive;
      if (c[i].state.compare_exchange_strong(expected, kRemoved, std::memory_order_acq_rel)) ::unlink(c[i].path);
    }
  }
}

// The signals whose default action ends the process (SIGKILL and SIGSTOP
// cannot be caught; SIGSEGV & co. are bugs, left to their default).
constexpr int kTerminating[] = {SIGHUP,  SIGINT,  SIGQUIT, SIGTERM,   SIGUSR1, SIGUSR2,
                                SIGALRM, SIGPIPE, SIGXFSZ, SIGVTALRM, SIGPROF, SIGXCPU};

// Threads between "about to create a temporary" and "registered it" (or
// given up): the terminating handler waits for them, so that a file a worker
// thread creates while another thread handles the signal is not left behind
// (issue 26 E: --jobs 100 and SIGHUP left temporaries). Once g_dying is set no
// new temporary is begun.
std::atomic<int> g_creating{0};
std::atomic<int> g_dying{0};

void cleanup_signal_handler(int sig, siginfo_t* info, void*) {
  const int saved_errno = errno;
  // SIGXFSZ that the kernel raised for our own write beyond `ulimit -f`: that
  // write fails with EFBIG, and the program reports it and stops (its
  // temporary removed by the normal path). Sent by someone else: terminate.
  if (sig == SIGXFSZ && info != nullptr && info->si_code == SI_USER && info->si_pid == ::getpid()) {
    errno = saved_errno;
    return;
  }
  if (sig == SIGINT && g_interrupted.exchange(1) == 0) {
    remove_all_temp_files();
    errno = saved_errno;
    return;  // first SIGINT: let the application stop cleanly
  }
  // Terminating: no temporary begun from now on; the ones being created are
  // waited for (at most 0.5 s: a creation is one mkostemp and a copy), then
  // everything registered is removed.
  g_dying.store(1, std::memory_order_seq_cst);
  remove_all_temp_files();
  for (int i = 0; i < 500 && g_creating.load(std::memory_order_seq_cst) > 0; ++i) {
    struct timespec ms = {0, 1000000};
    ::nanosleep(&ms, nullptr);  // async-signal-safe
  }
  remove_all_temp_files();
  // Any other, or a second SIGINT: terminate with the default action, so the
  // exit status says the signal. It is blocked while we are in the handler,
  // so it is delivered as soon as the handler returns.
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = SIG_DFL;
  sigemptyset(&sa.sa_mask);
  ::sigaction(sig, &sa, nullptr);
  ::raise(sig);
  errno = saved_errno;
}

}  // namespace

bool begin_temp_creation() noexcept {
  g_creating.fetch_add(1, std::memory_order_seq_cst);
  if (g_dying.load(std::memory_order_seq_cst) == 0) return true;
  g_creating.fetch_sub(1, std::memory_order_seq_cst);
  return false;
}

void end_temp_creation() noexcept { g_creating.fetch_sub(1, std::memory_order_seq_cst); }

int register_temp_file(const std::string& path) noexcept {
  if (path.size() >= kSlotPathMax) return -1;
  for (int k = 0; k < kChunks; ++k) {
    Slot* c = g_chunk[k].load(std::memory_order_acquire);
    if (c == nullptr) {
      try {
        std::lock_guard<std::mutex> lock(g_grow);
        c = g_chunk[k].load(std::memory_order_acquire);
        if (c == nullptr) {
          c = new (std::nothrow) Slot[static_cast<std::size_t>(chunk_slots(k))];
          if (c == nullptr) return -1;  // no memory: the file just has no signal cleanup
          g_chunk[k].store(c, std::memory_order_release);
        }
      } catch (...) {
        return -1;
      }
    }
    for (int i = 0; i < chunk_slots(k); ++i) {
      int expected = kFree;
      if (c[i].state.compare_exchange_strong(expected, kClaimed, std::memory_order_acq_rel)) {
        std::memcpy(c[i].path, path.c_str(), path.size() + 1);
        c[i].state.store(kActive, std::memory_order_release);
        return chunk_first(k) + i;
      }
    }
  }
  return -1;
}

void unregister_temp_file(int slot) noexcept {
  if (Slot* s = slot_at(slot)) {
    int expected = kActive;  // a removed slot stays removed (see above)
    s->state.compare_exchange_strong(expected, kFree, std::memory_order_acq_rel);
  }
}

bool temp_file_removed_by_signal(int slot) noexcept {
  const Slot* s = slot_at(slot);
  return s != nullptr && s->state.load(std::memory_order_acquire) == kRemoved;
}

int registered_temp_files() noexcept {
  int n = 0;
  for (int k = 0; k < kChunks; ++k) {
    Slot* c = g_chunk[k].load(std::memory_order_acquire);
    if (c == nullptr) break;
    for (int i = 0; i < chunk_slots(k); ++i) n += c[i].state.load(std::memory_order_acquire) == kActive;
  }
  return n;
}

void install_cleanup_on_signals() noexcept {
  for (int sig : kTerminating) {
    struct sigaction old;
    if (::sigaction(sig, nullptr, &old) == 0 && !(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_IGN)
      continue;  // keep signals ignored (nohup, background jobs, SIGPIPE ignored by the parent)
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = cleanup_signal_handler;
    sigfillset(&sa.sa_mask);  // no nesting of our handler with other signals
    sa.sa_flags = SA_RESTART | SA_SIGINFO;
    ::sigaction(sig, &sa, nullptr);
  }
}

namespace {
bool g_stdout_closed = false;
}  // namespace

bool stdout_was_closed() noexcept { return g_stdout_closed; }

bool stdout_delivered(std::string& reason) noexcept {
  const bool earlier = std::ferror(stdout) != 0;  // a write before this flush failed: its errno is gone
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  if (flushed && !earlier) return true;
  const int e = errno;
  try {
    reason = g_stdout_closed ? "standard output is closed"
             : !flushed && e ? std::string("write failed: ") + std::strerror(e)
                             : std::string("write failed (a full device or a closed pipe)");
  } catch (...) {
  }
  return false;
}

bool open_standard_fds() noexcept {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    // A closed stdout gets /dev/full, not /dev/null: whatever is printed on
    // it then fails visibly (stdout_delivered), instead of vanishing.
    if (fd == 1) {
      g_stdout_closed = true;
      const int got = ::open("/dev/full", O_WRONLY);
      if (got == 1) continue;
      if (got >= 0) ::close(got);
    }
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
