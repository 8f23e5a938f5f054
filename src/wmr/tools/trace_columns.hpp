// wmr_sim's trace (and Python's arrays): the one table of its columns, in
// their order, each with its name, unit, meaning, how its field is written
// and the getter that takes its number from a step's StepRecord. The CSV's
// header and rows (RowValues below), Python's arrays and their size check,
// the row reserve and docs/CSV.md (tests/docs/gen_reference.cpp) all come
// from this table.
//
// Adding a column: one row at the end of TraceTable::kColumns (the first 25
// columns of the paper's run never change: the golden test), and its number
// in StepRecord (closed_loop.hpp) if the record does not hold it yet.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "wmr/closed_loop.hpp"
#include "wmr/io/csv_writer.hpp"
#include "wmr/metrics.hpp"
#include "wmr/tools/columns.hpp"

namespace wmr {
namespace tools {

/// How a trace column's field is written.
enum class TraceCell {
  Real,        ///< the number, in the run's scalar
  TrueF,       ///< the number where eq. (23) applies (the paper's plant), else empty (Python: NaN)
  EmptyIfNaN,  ///< the number, or empty where it is NaN (a plant without it; Python: NaN)
  Flags,       ///< a whole number of bits (Python: an int64 array)
};

/// One trace column: its description and its getter. The getter returns a
/// double (every float is one, and the fault flags' 32 bits are exactly one);
/// the row writes it in the run's scalar.
template <class Scalar>
struct TraceColumn {
  const char* name;
  const char* unit;
  const char* description;
  TraceCell cell;
  double (*get)(const StepRecord<Scalar>&) noexcept;

  constexpr ColumnDoc doc() const noexcept { return {name, unit, description}; }
};

/// [along, cross] of the step's world-frame error against the target's velocity: metrics.hpp's
/// track_components, the projection the summary's steady_along and steady_cross average.
template <class Scalar>
Vector2<double> track_components(const StepRecord<Scalar>& r) noexcept {
  return wmr::track_components<Scalar>(r.ref.p - r.p_P, r.ref.pd);
}

/// The trace's columns: one row per logged step at t_k = k dt, the state
/// before the step and the torque computed at t_k.
template <class Scalar>
struct TraceTable {
  using R = StepRecord<Scalar>;
  static constexpr TraceColumn<Scalar> kColumns[] = {
      {"t", "s", "time t_k = k dt, from the integer step count", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.t; }},
      {"x_D", "m", "target D, x", TraceCell::Real, [](const R& r) noexcept -> double { return r.ref.p[0]; }},
      {"y_D", "m", "target D, y", TraceCell::Real, [](const R& r) noexcept -> double { return r.ref.p[1]; }},
      {"x_P", "m", "tracked point P = M + C [cos theta, sin theta], x", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.p_P[0]; }},
      {"y_P", "m", "tracked point P, y", TraceCell::Real, [](const R& r) noexcept -> double { return r.p_P[1]; }},
      {"x_M", "m", "axle midpoint M, x", TraceCell::Real, [](const R& r) noexcept -> double { return r.x[state::kX]; }},
      {"y_M", "m", "axle midpoint M, y", TraceCell::Real, [](const R& r) noexcept -> double { return r.x[state::kY]; }},
      {"theta", "rad", "heading of the platform", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.x[state::kTheta]; }},
      {"e1", "m", "tracking error e = zeta - [C; 0] in the body frame, eq. (18), first component; |e| = |p_D - p_P|",
       TraceCell::Real, [](const R& r) noexcept -> double { return r.e[0]; }},
      {"e2", "m", "tracking error, second component", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.e[1]; }},
      {"s1", "m/s", "sliding vector s = e' + Lambda e, eq. (18), first component", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.s[0]; }},
      {"s2", "m/s", "sliding vector, second component", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.s[1]; }},
      {"tau_R", "N m", "right wheel torque the controller asks for, held over [t_k, t_k+1)", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.control.tau[0]; }},
      {"tau_L", "N m", "left wheel torque the controller asks for, held over [t_k, t_k+1)", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.control.tau[1]; }},
      {"phidot_R", "rad/s", "right wheel rate", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.x[state::kPhidotR]; }},
      {"phidot_L", "rad/s", "left wheel rate", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.x[state::kPhidotL]; }},
      {"gamma_R", "m", "right wheel's longitudinal slip coordinate, integrated from 0", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.x[state::kGammaR]; }},
      {"gamma_L", "m", "left wheel's longitudinal slip coordinate, integrated from 0", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.x[state::kGammaL]; }},
      {"eta", "m", "lateral slip coordinate, integrated from 0", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.x[state::kEta]; }},
      {"fhat1", "m/s^2",
       "the networks' estimate of f(x), eq. (23), first component (0 for a controller without networks)",
       TraceCell::Real, [](const R& r) noexcept -> double { return r.control.fhat[0]; }},
      {"fhat2", "m/s^2", "the networks' estimate of f(x), second component", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.control.fhat[1]; }},
      {"f1", "m/s^2",
       "the true f(x) of eq. (23), which the simulation knows, first component (0 for a controller that does not "
       "estimate f; empty on --plant friction and --plant mujoco, where eq. (23) does not apply)",
       TraceCell::TrueF, [](const R& r) noexcept -> double { return r.f[0]; }},
      {"f2", "m/s^2", "the true f(x), second component (as f1)", TraceCell::TrueF,
       [](const R& r) noexcept -> double { return r.f[1]; }},
      {"w_norm", "1", "norm of all weights of both networks (0 without networks)", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.weight_norm; }},
      {"status", "-",
       "the controller's fault flags at this step, an integer of bits (0 = none; bits in include/wmr/status.hpp)",
       TraceCell::Flags, [](const R& r) noexcept -> double { return r.control.status.flags; }},
      {"tau_R_wheel", "N m",
       "the torque the right wheel got at t_k: the drive motor's envelope of tau_R at the wheel rate of t_k "
       "(include/wmr/motor.hpp), less the bearing friction (include/wmr/bearing_friction.hpp); equal to tau_R "
       "without either",
       TraceCell::Real, [](const R& r) noexcept -> double { return r.tau_wheel[0]; }},
      {"tau_L_wheel", "N m", "the torque the left wheel got at t_k (as tau_R_wheel)", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.tau_wheel[1]; }},
      {"slip_rate_R", "m/s",
       "right wheel's longitudinal slip speed gammadot_R at t_k: the prescribed profile's on --plant paper, the "
       "plant's ground-minus-rim speed on --plant friction and --plant mujoco",
       TraceCell::Real, [](const R& r) noexcept -> double { return r.slip_rate[0]; }},
      {"slip_rate_L", "m/s", "left wheel's longitudinal slip speed gammadot_L at t_k (as slip_rate_R)", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.slip_rate[1]; }},
      {"slip_rate_lat", "m/s", "lateral slip speed etadot at t_k (as slip_rate_R)", TraceCell::Real,
       [](const R& r) noexcept -> double { return r.slip_rate[2]; }},
      {"load_R", "N",
       "normal load on the right wheel at t_k under tau_R, tau_L on --plant friction (docs/MODEL.md 13); on --plant "
       "mujoco MuJoCo's normal contact force, the mean over the control period that ended at t_k (empty at t = 0); "
       "empty on the paper's plant",
       TraceCell::EmptyIfNaN, [](const R& r) noexcept -> double { return r.normal_load[0]; }},
      {"load_L", "N", "normal load on the left wheel (as load_R)", TraceCell::EmptyIfNaN,
       [](const R& r) noexcept -> double { return r.normal_load[1]; }},
      {"load_caster", "N", "normal load on the caster(s) (as load_R)", TraceCell::EmptyIfNaN,
       [](const R& r) noexcept -> double { return r.normal_load[2]; }},
      {"skid_rate", "m/s",
       "the largest lateral sliding speed of a drive wheel's contact at t_k, max_j |etadot + x_j theta'| over the "
       "wheels (x_j ahead of M): the skid of a skid-steer robot's turn (docs/MODEL.md 17); |slip_rate_lat| with one "
       "wheel a side",
       TraceCell::Real, [](const R& r) noexcept -> double { return r.skid; }},
      {"e_along", "m",
       "along-track error at t_k: p_D - p_P along the target's velocity, positive when the robot lags behind (the "
       "summary's steady_along is the mean of its magnitude); empty while the target is at rest",
       TraceCell::EmptyIfNaN, [](const R& r) noexcept -> double { return track_components(r)[0]; }},
      {"e_cross", "m",
       "cross-track error at t_k: p_D - p_P across the target's velocity (its component 90 degrees left of it), "
       "positive when the robot is right of the path; empty while the target is at rest",
       TraceCell::EmptyIfNaN, [](const R& r) noexcept -> double { return track_components(r)[1]; }},
  };
  static constexpr std::size_t kCount = sizeof(kColumns) / sizeof(kColumns[0]);
};

/// The columns' descriptions (the same for every scalar): docs/CSV.md, csv_columns().
inline constexpr const auto& kTraceColumns = TraceTable<double>::kColumns;
inline constexpr std::size_t kTraceColumnCount = TraceTable<double>::kCount;

/// The numbers of one CSV row, taken from a step record by the table's getters.
/// kTrueF false: f1, f2 are empty fields (a plant where eq. (23) does not apply).
template <class Scalar, bool kTrueF = true>
struct RowValues {
  using Table = TraceTable<Scalar>;
  static constexpr bool kLogsTrueF = kTrueF;
  static constexpr std::size_t kCount = Table::kCount;
  /// A reserve for one formatted row: every field at most 24 characters and its separator.
  static constexpr std::size_t kMaxBytes = kCount * 25;
  double v[kCount];

  void set(const StepRecord<Scalar>& r) noexcept { set_each(r, std::make_index_sequence<kCount>{}); }

  void write(io::CsvWriter& csv) const {
    for (std::size_t i = 0; i < kCount; ++i) {
      const Scalar x = static_cast<Scalar>(v[i]);  // the run's scalar (a float widened comes back exact)
      switch (Table::kColumns[i].cell) {
        case TraceCell::Real: csv.field(x); break;
        case TraceCell::TrueF:
          if (kTrueF)
            csv.field(x);
          else
            csv.text("");  // n/a on this plant
          break;
        case TraceCell::EmptyIfNaN:
          if (std::isnan(x))
            csv.text("");  // a plant without this number (the paper's has no normal loads)
          else
            csv.field(x);
          break;
        case TraceCell::Flags: csv.field(static_cast<long long>(v[i])); break;
      }
    }
    csv.end_row();
  }

 private:
  template <std::size_t... I>
  void set_each(const StepRecord<Scalar>& r, std::index_sequence<I...>) noexcept {
    ((v[I] = Table::kColumns[I].get(r)), ...);  // constant getters: inlined
  }
};

}  // namespace tools
}  // namespace wmr
