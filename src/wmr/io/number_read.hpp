// wmr-asmc -- numbers read from text, the same way for every input: the command
// line, scenario and plan TOML, batch lists, path CSVs and the tuner's log.
//
// Accepted: decimal or exponent notation with an optional sign ("0.15",
// "-2e-3", "+4"), "inf" / "infinity" / "Inf" with an optional sign, "nan" (the
// caller's range refuses it where it means nothing). Refused, each with its own
// reason: hexadecimal and trailing text, a value that overflows a double
// (1e400: write inf), one that underflows to zero (1e-400: write 0), and a
// subnormal value (below 2.2e-308 in magnitude and not 0): no physical
// quantity, gain or time is that small, and arithmetic on it is both slow and
// inexact, so accepting it would run a controller or plant that does nothing
// (issue 26 B: --mhat-ratio 1e-320 gave torques of 1e-318 N m).
#pragma once

#include <string>
#include <string_view>

namespace wmr::io {

enum class NumberText { Ok, NotANumber, Overflow, Underflow, Subnormal };

/// Reads all of `s` (no surrounding blanks) into `v`; `v` is set only on Ok.
NumberText read_double(std::string_view s, double& v) noexcept;

/// Why `s` was refused, for an error line: "'1e-400' underflows to 0 (the
/// smallest double is 2.2e-308): write 0 for zero". Empty for Ok.
std::string number_problem(NumberText r, std::string_view s);

}  // namespace wmr::io
