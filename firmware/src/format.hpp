// Tiny line formatter: no printf, no locale, no heap. Floating-point values are
// printed in scientific notation with 9 significant digits (enough to tell any
// two floats apart), by the same double arithmetic on the M4F (libgcc's
// soft-float, IEEE correctly rounded) and on the host, so equal floats print
// as equal text on both.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fw {

class Line {
 public:
  Line& str(const char* s) noexcept;
  Line& u(std::uint64_t v) noexcept;
  Line& i(std::int64_t v) noexcept;
  Line& hex(std::uint32_t v) noexcept;  ///< 0x%08x
  Line& sci(double v) noexcept;         ///< d.dddddddde+XX, nan, inf, -inf
  Line& sp() noexcept { return ch(' '); }
  Line& ch(char c) noexcept;
  /// Append '\n' and write the line to the console; the line is then empty.
  void emit() noexcept;

 private:
  static constexpr std::size_t kCap = 240;
  char buf_[kCap + 2];
  std::size_t n_ = 0;
};

}  // namespace fw
