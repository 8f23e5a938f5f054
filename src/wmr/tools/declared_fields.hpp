// What the tools do with a field a core config declares (include/wmr/field.hpp):
// say it in --help (setting and reading it: field.hpp's assign_field, field_value). Shared by
// the registry's law gains (registry.cpp) and the option table's component
// rows (options.cpp).
#pragma once

#include <charconv>
#include <string>

#include "wmr/field.hpp"

namespace wmr {
namespace tools {

/// A range's bound as --help writes it: shortest round trip, a power of ten from 1000 up as "1e3", "1e6" ("-1e4"), down
/// from 0.001 as "1e-3".
inline std::string bound_text(double x) {
  if (x < 0) return "-" + bound_text(-x);
  double p = 1000;
  for (int k = 3; k <= 22; ++k, p *= 10)
    if (x == p) return "1e" + std::to_string(k);
  // 1e-3 .. 1e-9: each the double nearest its literal (what the declaration wrote).
  static constexpr double kSmall[] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9};
  for (int k = 0; k < 7; ++k)
    if (x == kSmall[k]) return "1e-" + std::to_string(k + 3);
  char b[32];
  const std::to_chars_result r = std::to_chars(b, b + sizeof b, x);
  return std::string(b, r.ptr);
}

/// The help of a declared field as --help shows it: `users` (who reads it, "backstepping,
/// pure-pursuit: "; may be empty), what it is, its unit and range, and its note:
/// "smc: the switching gain eta (m/s^2, 0 to 1e6)"; a dimensionless one without the unit;
/// a field of `size` numbers says that one value sets them all.
inline std::string declared_help(const std::string& users, const FieldSpec& f, int size = 1) {
  std::string h = users + f.help + " (" + (*f.unit ? std::string(f.unit) + ", " : std::string()) +
                  (f.lo_open ? bound_text(f.lo) + " < " + f.symbol + " <= " + bound_text(f.hi)
                             : bound_text(f.lo) + " to " + bound_text(f.hi)) +
                  (f.inf_means ? std::string(", or inf: ") + f.inf_means : std::string()) + ")";
  if (size == 2) h += "; one value sets both";
  if (size > 2) h += "; one value sets all";
  if (f.note) h += std::string(": ") + f.note;
  return h;
}

}  // namespace tools
}  // namespace wmr
