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

int _read(int, char*, int) { return 0; }  // no console input: end of file
int _close(int) { return -1; }
int _lseek(int, int, int) { return 0; }
int _isatty(int fd) { return fd >= 0 && fd <= 2 ? 1 : 0; }
int _fstat(int, struct stat* st) {
  st->st_mode = S_IFCHR;  // a character device: newlib buffers by line
  return 0;
}
int _getpid() { return 1; }
int _kill(int, int) {
  errno = EINVAL;
  return -1;
}
[[noreturn]] void _exit(int code) { fw::exit(code); }

}  // extern "C"
