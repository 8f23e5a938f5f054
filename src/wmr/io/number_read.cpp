// See number_read.hpp.
#include "wmr/io/number_read.hpp"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace wmr::io {
namespace {

/// The exponent's sign of a decimal number's text (for an out-of-range value:
/// underflow when negative). A value such as 0.000...1 without an exponent
/// cannot be long enough to underflow (the caller bounds the length).
bool negative_exponent(std::string_view s) {
  const std::size_t e = s.find_first_of("eE");
  return e != std::string_view::npos && e + 1 < s.size() && s[e + 1] == '-';
}

std::string quoted(std::string_view s) {
  constexpr std::size_t kShown = 40;
  return "'" + std::string(s.substr(0, kShown)) + (s.size() > kShown ? "...'" : "'");
}

}  // namespace

NumberText read_double(std::string_view s, double& v) noexcept {
  bool negative = false;
  std::string_view body = s;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  if (body == "inf" || body == "infinity" || body == "Inf") {
    v = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return NumberText::Ok;
  }
  // A sign after the sign, hexadecimal, blanks: not numbers as people write them.
  if (body.empty() || body.size() > 400 || body.front() == '+' || body.front() == '-') return NumberText::NotANumber;
  if (body.size() > 1 && body[0] == '0' && (body[1] == 'x' || body[1] == 'X')) return NumberText::NotANumber;
  double x = 0;
  const auto r = std::from_chars(body.data(), body.data() + body.size(), x, std::chars_format::general);
  if (r.ptr != body.data() + body.size()) return NumberText::NotANumber;
  if (r.ec == std::errc::result_out_of_range)
    return negative_exponent(body) ? NumberText::Underflow : NumberText::Overflow;
  if (r.ec != std::errc()) return NumberText::NotANumber;
  if (x != 0 && std::fabs(x) < DBL_MIN) return NumberText::Subnormal;
  v = negative ? -x : x;
  return NumberText::Ok;
}

std::string number_problem(NumberText r, std::string_view s) {
  switch (r) {
    case NumberText::Ok: return {};
    case NumberText::NotANumber: return quoted(s) + " is not a number";
    case NumberText::Overflow: return quoted(s) + " overflows (the largest double is 1.8e308): write inf for infinity";
    case NumberText::Underflow:
      return quoted(s) + " underflows to 0 (the smallest double is 2.2e-308): write 0 for zero";
    case NumberText::Subnormal:
      return quoted(s) + " is subnormal (nonzero and below 2.2e-308 in magnitude): no quantity this small " +
             "means anything here; write 0 for zero";
  }
  return {};
}

}  // namespace wmr::io
