// Startup code for the Cortex-M of the MPS2 boards (an386 M4F, an500 M7, an385
// M3; the M0+ build uses it too): the vector table, the reset handler (FPU on
// where there is one, .data copied from flash, .bss zeroed, static
// constructors run, then main) and fault handlers that report over
// semihosting and exit with a failure status.
#include <cstdint>

#include "port.hpp"

extern "C" {
// Provided by the linker script.
extern std::uint32_t __data_load[], __data_start[], __data_end[];
extern std::uint32_t __bss_start[], __bss_end[];
extern std::uint32_t __stack_top[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

// C++ may not call ::main; the application's main is reached by its symbol.
int application_main() __asm__("main");
[[noreturn]] void fw_return_from_main(int status);
void Reset_Handler();
void Fault_Handler();
void Default_Handler();
}

namespace {
void fault_exit(const char* what) noexcept {
  fw::write(what, __builtin_strlen(what));
  fw::exit(100);
}
}  // namespace

// Armv7-M/Armv7E-M (M3, M4, M7) have the configurable fault status registers,
// divide-by-zero trapping and separate fault handlers; Armv6-M (M0+) has none.
#if defined(__ARM_ARCH_7M__) || defined(__ARM_ARCH_7EM__)
#define FW_ARMV7M 1
#else
#define FW_ARMV7M 0
#endif

extern "C" void Fault_Handler() {
#if !FW_ARMV7M
  fault_exit("FAULT: HardFault\n");
#else
  // CFSR and HFSR tell which fault; printed raw for a post-mortem.
  const std::uint32_t cfsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED28u);
  const std::uint32_t hfsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED2Cu);
  char msg[] = "FAULT: CFSR=0x00000000 HFSR=0x00000000\n";
  static const char hex[] = "0123456789abcdef";
  for (int k = 0; k < 8; ++k) {
    msg[14 + k] = hex[(cfsr >> (28 - 4 * k)) & 0xFu];
    msg[30 + k] = hex[(hfsr >> (28 - 4 * k)) & 0xFu];
  }
  fault_exit(msg);
#endif
}

extern "C" void Default_Handler() { fault_exit("FAULT: unexpected interrupt\n"); }

// What main's return value becomes: the exit status, straight to the host (no C
// library in the image: wmr_fw). A program linked with newlib's stdio
// (newlib_mps2.cpp) overrides it with the C library's exit(), which flushes the
// streams and runs atexit handlers and static destructors first.
extern "C" __attribute__((weak, noreturn)) void fw_return_from_main(int status) { fw::exit(status); }

extern "C" __attribute__((noreturn)) void Reset_Handler() {
#if defined(__ARM_FP)
  // Enable CP10/CP11 (the FPU) before any floating-point instruction runs.
  volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  cpacr = cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
#endif
#if FW_ARMV7M
  // Trap integer divide by zero as UsageFault (unaligned accesses stay allowed:
  // GCC uses them on Armv7-M).
  volatile std::uint32_t& ccr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED14u);
  ccr = ccr | (1u << 4);
  // Separate handlers for MemManage, BusFault and UsageFault.
  volatile std::uint32_t& shcsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED24u);
  shcsr = shcsr | (7u << 16);
#endif

  for (std::uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0;
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) (*f)();

  fw_return_from_main(application_main());
}

// The vector table (initial SP, then 15 system exceptions; the board's 32
// external interrupts all go to the default handler). Armv6-M has no
// MemManage, BusFault, UsageFault or DebugMonitor: those slots are unused there.
using Vector = void (*)();
extern "C" __attribute__((section(".isr_vector"), used)) const Vector __isr_vector[16 + 32] = {
    reinterpret_cast<Vector>(__stack_top),
    Reset_Handler,
    Default_Handler,  // NMI
    Fault_Handler,    // HardFault
    Fault_Handler,    // MemManage
    Fault_Handler,    // BusFault
    Fault_Handler,    // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    Default_Handler,  // SVCall
    Default_Handler,  // DebugMonitor
    nullptr,
    Default_Handler,  // PendSV
    Default_Handler,  // SysTick
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
};
