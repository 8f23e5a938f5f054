// The newlib system calls a hosted program needs on the emulated board, for
// examples/01_controller_step linked unchanged (issue 27 item 6): printf and
// fprintf write to the semihosting console (port_mps2.cpp), exit and abort end
// the run with a status, and malloc (printf's buffers, the example's counting
// operator new) takes memory from a fixed 16 KB arena here, so the image still
// needs no heap region in the linker script (mps2.ld) and a runaway allocation
// fails with ENOMEM instead of growing into the stack. wmr_fw does not link
// this file: it uses no stdio and no heap, and links without one.
#include <sys/stat.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "port.hpp"

#undef errno
extern "C" int errno;

namespace {
constexpr std::size_t kArenaBytes = 16 * 1024;
alignas(8) unsigned char g_arena[kArenaBytes];
std::size_t g_used = 0;
}  // namespace

extern "C" {

void* _sbrk(std::ptrdiff_t increment) {
  const std::ptrdiff_t used = static_cast<std::ptrdiff_t>(g_used);
  if (increment < -used || increment > static_cast<std::ptrdiff_t>(kArenaBytes) - used) {
    errno = ENOMEM;
    return reinterpret_cast<void*>(-1);
  }
  void* previous = g_arena + g_used;
  g_used = static_cast<std::size_t>(used + increment);
  return previous;
}

int _write(int fd, const char* buf, int n) {
  if (fd != 1 && fd != 2) {
    errno = EBADF;
    return -1;
  }
  if (n > 0) fw::write(buf, static_cast<std::size_t>(n));
  return n;
}

// The console is the only file: descriptors 0 (no input: end of file), 1 and 2.
int _read(int fd, char*, int) {
  if (fd != 0) {
    errno = EBADF;
    return -1;
  }
  return 0;
}
int _close(int) {  // the console stays open
  errno = EBADF;
  return -1;
}
int _lseek(int fd, int, int) {
  errno = fd >= 0 && fd <= 2 ? ESPIPE : EBADF;  // a console does not seek
  return -1;
}
int _isatty(int fd) {
  if (fd >= 0 && fd <= 2) return 1;
  errno = EBADF;
  return 0;
}
int _fstat(int fd, struct stat* st) {
  if (fd < 0 || fd > 2) {
    errno = EBADF;
    return -1;
  }
  st->st_mode = S_IFCHR;  // a character device: newlib buffers by line
  return 0;
}
int _getpid() { return 1; }
int _kill(int, int) {
  errno = EINVAL;
  return -1;
}
[[noreturn]] void _exit(int code) { fw::exit(code); }

// main's return goes through the C library's exit (startup_mps2.cpp): the
// streams are flushed and atexit handlers run before the status reaches the host.
[[noreturn]] void fw_return_from_main(int status) { std::exit(status); }

}  // extern "C"
