// Board layer of the emulated Cortex-M (QEMU mps2-an386 Cortex-M4F, mps2-an500
// Cortex-M7, mps2-an385 Cortex-M3; the Cortex-M0+ image is built only): Arm
// semihosting for the console and the exit status, SysTick as the instruction
// counter.
//
// Semihosting: r0 = operation, r1 = parameter, `bkpt 0xab` (Thumb). QEMU
// serves it with -semihosting; on real hardware without a debugger attached
// the breakpoint would stop the core, so a production build would drop it.
#include <cstdint>

#include "port.hpp"

namespace fw {
namespace {

constexpr std::uint32_t kSysWriteC = 0x03;           // write one character (a NUL too)
constexpr std::uint32_t kSysWrite0 = 0x04;           // write a NUL-terminated string
constexpr std::uint32_t kSysExitExtended = 0x20;     // exit with a status (semihosting v2)
constexpr std::uint32_t kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit

inline std::uint32_t semihost(std::uint32_t op, const void* arg) noexcept {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

// SysTick (Armv7-M system control space).
volatile std::uint32_t& syst_csr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
volatile std::uint32_t& syst_rvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);
volatile std::uint32_t& syst_cvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);

}  // namespace

void write(const char* s, std::size_t n) noexcept {
  // SYS_WRITE0 needs a NUL-terminated string: send in NUL-terminated chunks of
  // up to 64 characters; a NUL byte itself goes out with SYS_WRITEC.
  char chunk[65];
  while (n > 0) {
    if (*s == '\0') {
      semihost(kSysWriteC, s);
      ++s;
      --n;
      continue;
    }
    std::size_t k = 0;
    while (k < n && k < 64 && s[k] != '\0') {
      chunk[k] = s[k];
      ++k;
    }
    chunk[k] = '\0';
    semihost(kSysWrite0, chunk);
    s += k;
    n -= k;
  }
}

void exit(int code) noexcept {
  const std::uint32_t block[2] = {kApplicationExit, static_cast<std::uint32_t>(code)};
  semihost(kSysExitExtended, block);
  for (;;) asm volatile("wfi");
}

void board_init() noexcept {
  // SysTick free-running over its full 24-bit range on the processor clock
  // (CLKSOURCE = 1), no interrupt.
  syst_csr = 0;
  syst_rvr = 0xFFFFFFu;
  syst_cvr = 0;  // any write clears the counter; it reloads on the next tick
  syst_csr = (1u << 2) | (1u << 0);
}

#ifndef FW_PLATFORM_NAME
#define FW_PLATFORM_NAME "Cortex-M (QEMU mps2)"
#endif
const char* platform_name() noexcept { return FW_PLATFORM_NAME; }
bool has_counter() noexcept { return true; }

}  // namespace fw
