// A config field that describes itself (issue 21, item 1): what a tool needs
// to know of a gain to read it from a flag, a scenario file or a Python
// keyword, check it, document it and tune it. A law's config declares its own
// gains once, beside their defaults:
//
//   template <class Self, class Visit>
//   static void visit_gains(Self& c, Visit&& visit) {
//     visit(c.k_v, FieldSpec{"pursuit-kv", "KV", "k", "1/s", "the speed correction k_v on d_x - C",
//                            0, 1e6, true, 0.1, 20, true});
//   }
//
// `Self` is the config or a const config; a field is a Scalar (an integer for a
// count), a column vector (Vector2<Scalar>: one value per wheel; one value given
// sets all) or a plain array. A component that is not a law
// (the bearing friction, the pose-rate estimator) declares its fields the same
// way in a static visit_fields; the tools hold it whole in their Scenario. The default is the field's
// initialiser: a tool reads it from a default-constructed config, so it is
// written once, here in the core. The tools layer (src/wmr/tools/registry.cpp)
// turns every registered controller's declarations into option rows; the core
// only declares (no allocation, no static object, nothing at run time);
// assign_field and field_value below set and read a declared field.
#pragma once

#include <cstddef>
#include <limits>
#include <type_traits>

#include "wmr/types.hpp"

namespace wmr {

struct FieldSpec {
  const char* name;     ///< the tools' spelling: flag --name, TOML key, Python keyword (with '_'), summary column
  const char* metavar;  ///< the value's name in --help ("KV")
  const char* symbol;   ///< the value's symbol in the range text ("0 < k <= 1e6")
  const char* unit;     ///< "1/s", "m/s^2"
  const char* help;     ///< what it is, without the controllers' names, the unit or the range (added by the tools)
  double lo, hi;        ///< the values accepted: (lo, hi] when lo_open, else [lo, hi]
  bool lo_open;
  double typical_lo, typical_hi;  ///< where good values lie: wmr_tune's default search interval (lo = hi: not tuned)
  bool typical_log;               ///< searched on a log scale
  const char* note = nullptr;     ///< said after the range in --help ("an unmodelled dynamics ..."), if any
  /// The numbers the option takes: 1 (a Scalar, or a vector set alike: "one value for both
  /// wheels"), or the vector's size (K1 K2: one each, or one for all).
  int arity = 1;
  const char* inf_means = nullptr;  ///< +infinity is accepted too, meaning this ("no motor model"); null: it is not
  bool integer = false;             ///< a count (encoder counts, a delay in periods): whole numbers only
};

/// A declared field's count of numbers: 1 for a Scalar, N for a column vector
/// (Vector2: one per wheel; the ASMC's input scales: 4).
template <class Scalar>
constexpr int field_size(const Scalar&) noexcept {
  return 1;
}
template <class Scalar, int N>
constexpr int field_size(const Eigen::Matrix<Scalar, N, 1>&) noexcept {
  return N;
}

template <class Scalar, std::size_t N>
constexpr int field_size(const Scalar (&)[N]) noexcept {
  return static_cast<int>(N);
}

/// A declared field from one value: a Scalar, or a vector set alike in every component.
template <class Scalar>
void assign_field(Scalar& f, double v) noexcept {
  if constexpr (std::is_integral<Scalar>::value) {  // a count: saturated, never an undefined conversion
    constexpr double lo = static_cast<double>(std::numeric_limits<Scalar>::min());
    constexpr double hi = static_cast<double>(std::numeric_limits<Scalar>::max());
    f = !(v == v) ? Scalar(0)
        : v <= lo ? std::numeric_limits<Scalar>::min()
        : v >= hi ? std::numeric_limits<Scalar>::max()
                  : static_cast<Scalar>(v);
  } else {
    f = Scalar(v);
  }
}
template <class Scalar, int N>
void assign_field(Eigen::Matrix<Scalar, N, 1>& f, double v) noexcept {
  f.setConstant(Scalar(v));
}
template <class Scalar, std::size_t N>
void assign_field(Scalar (&f)[N], double v) noexcept {
  for (Scalar& x : f) x = Scalar(v);
}
/// ... or from field_size(f) values, one a component.
template <class Scalar>
void assign_field(Scalar& f, const double* v) noexcept {
  f = Scalar(v[0]);
}
template <class Scalar, int N>
void assign_field(Eigen::Matrix<Scalar, N, 1>& f, const double* v) noexcept {
  for (int i = 0; i < N; ++i) f[i] = Scalar(v[i]);
}
template <class Scalar, std::size_t N>
void assign_field(Scalar (&f)[N], const double* v) noexcept {
  for (std::size_t i = 0; i < N; ++i) f[i] = Scalar(v[i]);
}
/// A declared field from the option's values: `v` holds spec.arity numbers (1: every component alike).
template <class Field>
void assign_declared(Field& f, const FieldSpec& spec, const double* v) noexcept {
  if (spec.arity == 1)
    assign_field(f, v[0]);
  else
    assign_field(f, v);
}
/// Its component k as a number (0: a Scalar's value, a vector's first).
template <class Scalar>
double field_value(const Scalar& f, int k = 0) noexcept {
  (void)k;
  return static_cast<double>(f);
}
template <class Scalar, int N>
double field_value(const Eigen::Matrix<Scalar, N, 1>& f, int k = 0) noexcept {
  return static_cast<double>(f[k]);
}
template <class Scalar, std::size_t N>
double field_value(const Scalar (&f)[N], int k = 0) noexcept {
  return static_cast<double>(f[k]);
}

}  // namespace wmr
