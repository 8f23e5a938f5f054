// The firmware's board layer: console output, exit, the instruction counter
// and the stack probe. Two implementations with the same interface:
//   port_mps2.cpp  the emulated Cortex-M4F (QEMU mps2-an386): semihosting
//                  console and exit, SysTick as instruction counter
//   port_host.cpp  a native host build of the same application (stdout,
//                  no counter, no stack probe), for the host-vs-QEMU check.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fw {

/// Write n bytes to the console (semihosting SYS_WRITE0 on the target).
void write(const char* s, std::size_t n) noexcept;
/// Leave the program with an exit status (semihosting SYS_EXIT_EXTENDED).
[[noreturn]] void exit(int code) noexcept;
/// Called once before main's loop: starts the counter where there is one.
void board_init() noexcept;
/// Name of the platform, printed in the banner.
const char* platform_name() noexcept;

/// True on the emulated M4F: counter_now() reads SysTick.
bool has_counter() noexcept;

#if defined(FW_TARGET_MPS2)
/// SysTick current value (24-bit, counts down on the core clock).
inline std::uint32_t counter_now() noexcept {
  std::uint32_t v = *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);
  asm volatile("" ::: "memory");
  return v;
}
/// Lowest address of the stack region and the current stack pointer.
extern "C" std::uint32_t __stack_limit[];
inline std::uintptr_t stack_pointer() noexcept {
  std::uintptr_t sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}
#else
inline std::uint32_t counter_now() noexcept { return 0; }
inline std::uintptr_t stack_pointer() noexcept { return 0; }
#endif

/// Elapsed SysTick ticks from `start` to `end` (down-counter, 24-bit wrap).
inline std::uint32_t ticks_between(std::uint32_t start, std::uint32_t end) noexcept {
  return (start - end) & 0xFFFFFFu;
}

/// Under `qemu -icount shift=10` one instruction takes 2^10 ns of virtual time
/// and SysTick runs on the 25 MHz core clock (40 ns a tick): 1024/40 = 25.6
/// ticks per instruction. Rounded to the nearest whole instruction.
inline std::uint32_t ticks_to_instructions(std::uint32_t ticks) noexcept {
  return (ticks * 5u + 64u) / 128u;  // ticks * 40 / 1024, rounded
}

/// Fill the free stack below the current stack pointer with a pattern (the
/// caller's frame and everything above it are untouched). Inline on purpose:
/// it runs in the caller's frame.
constexpr std::uint32_t kStackPaint = 0xC5AC5AC5u;
#if defined(FW_TARGET_MPS2)
inline __attribute__((always_inline)) void stack_paint() noexcept {
  volatile std::uint32_t* p = __stack_limit;
  volatile std::uint32_t* const top = reinterpret_cast<volatile std::uint32_t*>(stack_pointer() & ~std::uintptr_t(3));
  while (p < top) *p++ = kStackPaint;
}
/// Lowest stack address written since stack_paint() (scan up from the limit).
inline std::uintptr_t stack_lowest_written() noexcept {
  const volatile std::uint32_t* p = __stack_limit;
  while (*p == kStackPaint) ++p;
  return reinterpret_cast<std::uintptr_t>(p);
}
#else
inline void stack_paint() noexcept {}
inline std::uintptr_t stack_lowest_written() noexcept { return 0; }
#endif

}  // namespace fw
