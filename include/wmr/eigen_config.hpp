// Eigen's assertions, routed to a hook of the library's own so that a build
// without NDEBUG (a Debug build) links on a board without a heap or an OS.
//
// Eigen checks sizes and indices with eigen_assert, which by default is the C
// library's assert(): on newlib that pulls in __assert_func, fiprintf and, with
// them, malloc (_sbrk), abort's _exit and kill, about 7 KB and a heap a
// heap-less board does not have. Every core header includes this one before
// Eigen, so, unless you decide otherwise:
//
//   - built with NDEBUG: nothing changes (Eigen's asserts are off);
//   - on an operating system (Linux, macOS, Windows, any hosted POSIX): Eigen's
//     own assert (a message and abort), as without this header;
//   - on bare metal (no operating system's macro): a failed assert calls
//     WMR_ASSERT_FAILED(expr, file, line), by default __builtin_trap(): one
//     undefined instruction, a HardFault the board's handler reports; nothing
//     from the C library is linked.
//
// To choose: define WMR_ASSERT_FAILED(expr, file, line) (a [[noreturn]] call of
// yours, e.g. to log the line and reset) before including any wmr header, or
// define eigen_assert yourself (Eigen's own mechanism; it then wins), or define
// WMR_EIGEN_PLAIN_ASSERT to keep Eigen's assert() on bare metal too;
// WMR_EIGEN_ASSERT_HOOK=1 routes them on an operating system as well (the
// library's test does), WMR_EIGEN_ASSERT_HOOK=0 never. Include a
// wmr header before any Eigen header in a translation unit, or this header
// first: Eigen reads eigen_assert when it is first included.
#ifndef WMR_EIGEN_CONFIG_HPP
#define WMR_EIGEN_CONFIG_HPP

#if !defined(WMR_EIGEN_ASSERT_HOOK) && !defined(__linux__) && !defined(__APPLE__) && !defined(_WIN32) && \
    !defined(__unix__)
#define WMR_EIGEN_ASSERT_HOOK 1  // bare metal
#endif
#if !defined(NDEBUG) && !defined(eigen_assert) && !defined(WMR_EIGEN_PLAIN_ASSERT) && \
    defined(WMR_EIGEN_ASSERT_HOOK) && WMR_EIGEN_ASSERT_HOOK
#ifndef WMR_ASSERT_FAILED
#define WMR_ASSERT_FAILED(expr, file, line) __builtin_trap()
#endif
#define eigen_assert(x) \
  (static_cast<bool>(x) ? static_cast<void>(0) : static_cast<void>(WMR_ASSERT_FAILED(#x, __FILE__, __LINE__)))
#define WMR_EIGEN_ASSERT_HOOKED 1  ///< Eigen's asserts go to WMR_ASSERT_FAILED (tests read this)
#endif

#endif  // WMR_EIGEN_CONFIG_HPP
