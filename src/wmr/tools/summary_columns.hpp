// wmr_batch's summary (and Python's result mapping): the one table of its
// metric columns, in their order, each with its name, unit, meaning, how its
// field is written and the getter that takes it from a scenario's result.
// Between `tag` and `status` the summary holds one column per component of
// every batch axis and of `robot`, which the option table describes and
// writes (batch.cpp). The summary's header and rows, Python's keys (those of
// the numeric columns) and docs/CSV.md (tests/docs/gen_reference.cpp) all
// come from this table.
//
// Adding a metric: its number in ScenarioResult or TrackingMetrics where the
// run computes it, and one row at the end of kSummaryColumns.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "wmr/io/csv_writer.hpp"
#include "wmr/tools/columns.hpp"
#include "wmr/tools/scenario.hpp"

namespace wmr {
namespace tools {

/// What one summary row is made from: the scenario, its result and the batch's bookkeeping.
struct SummaryInput {
  const Scenario& scenario;
  const ScenarioResult& result;
  std::uint64_t index = 0;  ///< the scenario's index in the plan
  std::string_view tag;     ///< the --tag text
  bool refused = false;     ///< the front end refused the scenario: nothing ran
  std::string_view error;   ///< why it was refused
};

/// How a summary column's field is written.
enum class SummaryCell {
  Metric,  ///< a number, or empty where it does not exist (NaN: a diverged run, a run shorter than the window)
  Real,    ///< a number, always written
  Count,   ///< a whole number (counts, and the fault flags' bits)
  Text,    ///< text
};

/// One summary column: its description and its getter (num for numbers, text for text).
struct SummaryColumn {
  const char* name;
  const char* unit;
  const char* description;
  SummaryCell cell;
  double (*num)(const SummaryInput&) noexcept;
  std::string_view (*text)(const SummaryInput&) noexcept;

  constexpr ColumnDoc doc() const noexcept { return {name, unit, description}; }
  constexpr bool numeric() const noexcept { return cell != SummaryCell::Text; }
};

/// The summary's columns other than the scenario options', in order; the
/// options' columns come after the first kSummaryOptionsAfter of them.
struct SummaryTable {
  using In = SummaryInput;
  static constexpr SummaryColumn kColumns[] = {
      {"index", "count", "the scenario's index in the plan (0-based; a shard's rows keep their index)",
       SummaryCell::Count, [](const In& in) noexcept -> double { return static_cast<double>(in.index); }, nullptr},
      {"tag", "-", "the --tag text (empty by default)", SummaryCell::Text, nullptr,
       [](const In& in) noexcept -> std::string_view { return in.tag; }},
      {"status", "-",
       "the outcome: ok, lost, too-short, tipped, infeasible, diverged, interrupted or refused (docs/USAGE.md, "
       "\"Metrics and outcomes\")",
       SummaryCell::Text, nullptr,
       [](const In& in) noexcept -> std::string_view {
         return in.refused ? std::string_view("refused") : to_string(in.result.outcome);
       }},
      {"settle_time", "s",
       "from then on |e| stays below --settle-threshold; empty unless the run settled at least 5 s before the end",
       SummaryCell::Metric, [](const In& in) noexcept -> double { return in.result.metrics.settle_time; }, nullptr},
      {"diverged_at", "s", "when the state left its bounds; empty unless the run diverged", SummaryCell::Metric,
       [](const In& in) noexcept -> double { return in.result.diverged_at; }, nullptr},
      {"steps", "count", "control steps run", SummaryCell::Count,
       [](const In& in) noexcept -> double { return static_cast<double>(in.result.steps); }, nullptr},
      {"rms_error", "m", "sqrt of the mean |e|^2 over the whole run", SummaryCell::Metric,
       [](const In& in) noexcept -> double { return in.result.metrics.rms_error; }, nullptr},
      {"steady_error", "m", "the steady error: mean |e| over the last 5 s (the whole run if shorter)",
       SummaryCell::Metric, [](const In& in) noexcept -> double { return in.result.metrics.steady_error; }, nullptr},
      {"max_error_after", "m", "max |e| after the transient (after 5 s)", SummaryCell::Metric,
       [](const In& in) noexcept -> double { return in.result.metrics.max_error_after; }, nullptr},
      {"max_torque", "N m", "max |tau_i| over the run", SummaryCell::Metric,
       [](const In& in) noexcept -> double { return in.result.metrics.max_torque; }, nullptr},
      {"max_torque_after", "N m", "max |tau_i| after the first second", SummaryCell::Metric,
       [](const In& in) noexcept -> double { return in.result.metrics.max_torque_after; }, nullptr},
      {"max_wheel_speed", "rad/s", "max |phidot_i| over the run", SummaryCell::Metric,
       [](const In& in) noexcept -> double { return in.result.max_wheel_speed; }, nullptr},
      {"energy", "N^2 m^2 s", "the control energy, the integral of tau^T tau dt", SummaryCell::Metric,
       [](const In& in) noexcept -> double { return in.result.metrics.energy; }, nullptr},
      {"faults_seen", "-", "OR of every step's fault flags (bits in include/wmr/status.hpp)", SummaryCell::Count,
       [](const In& in) noexcept -> double { return in.result.faults_seen; }, nullptr},
      {"fault_steps", "count", "steps with a degraded status (input or output faults, weight resets)",
       SummaryCell::Count, [](const In& in) noexcept -> double { return static_cast<double>(in.result.fault_steps); },
       nullptr},
      {"max_weight_norm", "1", "the largest norm of all network weights over the run", SummaryCell::Real,
       [](const In& in) noexcept -> double { return in.result.max_weight_norm; }, nullptr},
      {"final_weight_norm", "1", "the norm of all network weights at the end", SummaryCell::Real,
       [](const In& in) noexcept -> double { return in.result.final_weight_norm; }, nullptr},
      {"max_slip_after_1s", "m/s", "the largest |slip speed| of the two wheels over t >= 1 s", SummaryCell::Metric,
       [](const In& in) noexcept -> double { return in.result.max_slip_after_1s; }, nullptr},
      {"mean_slip_after_1s", "m/s", "the mean |slip speed| of the two wheels over t >= 1 s", SummaryCell::Metric,
       [](const In& in) noexcept -> double { return in.result.mean_slip_after_1s; }, nullptr},
      {"max_abs_torque", "N m", "the largest |tau_i| over the run", SummaryCell::Real,
       [](const In& in) noexcept -> double { return in.result.max_abs_torque; }, nullptr},
      {"min_normal_load", "N",
       "the least normal load (of 10 ms means over t >= 1 s; the wheels', and the caster's unless the robot has "
       "casters both ahead and behind); empty where the plant has none",
       SummaryCell::Metric, [](const In& in) noexcept -> double { return in.result.min_normal_load; }, nullptr},
      {"max_abs_pitch", "rad", "the largest |pitch| of the platform over the run; empty where the plant is planar",
       SummaryCell::Metric, [](const In& in) noexcept -> double { return in.result.max_abs_pitch; }, nullptr},
      {"failure", "-",
       "why the run is tipped (a support failure, which stops it; a pitch past the tip-over angle; every contact "
       "lost) or infeasible (a wheel or a torque past the motors'), why a scenario was refused, else empty",
       SummaryCell::Text, nullptr,
       [](const In& in) noexcept -> std::string_view {
         return in.refused ? in.error : std::string_view(in.result.failure);
       }},
      {"motors", "-",
       "what is known of the drive motors: known (stall torque and no-load speed), unknown (no motor figures: the "
       "run is not judged against a motor's), placeholder (Gazebo's 100 N m, 100 rad/s: unknown too)",
       SummaryCell::Text, nullptr,
       [](const In& in) noexcept -> std::string_view { return to_string(motors_of(in.scenario)); }},
      {"steady_along", "m",
       "mean |along-track error| over the steady error's window: p_D - p_P along the target's velocity (a lag)",
       SummaryCell::Metric, [](const In& in) noexcept -> double { return in.result.metrics.steady_along; }, nullptr},
      {"steady_cross", "m", "mean |cross-track error| over the same window: p_D - p_P across the target's velocity",
       SummaryCell::Metric, [](const In& in) noexcept -> double { return in.result.metrics.steady_cross; }, nullptr},
      {"ok_threshold", "m",
       "|e| below this counts as settled: --settle-threshold times --traj-scale, or by default 2% of the distance "
       "the target covers in 5 s at its mean speed (at least 5 mm)",
       SummaryCell::Metric, [](const In& in) noexcept -> double { return in.result.ok_threshold; }, nullptr},
      {"torque_limit", "N m",
       "the controller's |tau_i| limit in force: --tau-max, or by default the robot's (docs/MODEL.md 14); inf: none",
       SummaryCell::Metric, [](const In& in) noexcept -> double { return in.result.torque_limit; }, nullptr},
      {"saturated_time", "s", "time with the torque limit clamping the controller's torque", SummaryCell::Real,
       [](const In& in) noexcept -> double { return in.result.saturated_time; }, nullptr},
      {"airborne_time", "s", "time with every ground contact at zero (MuJoCo); empty where the plant is planar",
       SummaryCell::Metric, [](const In& in) noexcept -> double { return in.result.airborne_time; }, nullptr},
      {"torque_variation", "N m/s",
       "chattering: the total variation of tau after the first second per second, sum |tau_k - tau_k-1| (both wheels) "
       "/ (t_end - 1 s); empty for a run under 1 s",
       SummaryCell::Metric, [](const In& in) noexcept -> double { return in.result.metrics.torque_variation; },
       nullptr},
  };
};

inline constexpr const auto& kSummaryColumns = SummaryTable::kColumns;
inline constexpr std::size_t kSummaryColumnCount = sizeof(kSummaryColumns) / sizeof(kSummaryColumns[0]);
/// The scenario options' columns come after `index` and `tag`.
inline constexpr std::size_t kSummaryOptionsAfter = 2;

/// The fields of columns [first, last) of kSummaryColumns for one summary row.
inline void write_summary_fields(io::CsvWriter& csv, const SummaryInput& in, std::size_t first, std::size_t last) {
  for (std::size_t i = first; i < last && i < kSummaryColumnCount; ++i) {
    const SummaryColumn& c = kSummaryColumns[i];
    switch (c.cell) {
      case SummaryCell::Metric: {
        const double v = c.num(in);
        if (std::isnan(v))
          csv.text("");  // a metric that does not exist is an empty field, never 0
        else
          csv.field(v);
        break;
      }
      case SummaryCell::Real: csv.field(c.num(in)); break;
      case SummaryCell::Count: csv.field(static_cast<long long>(c.num(in))); break;
      case SummaryCell::Text: csv.text(c.text(in)); break;
    }
  }
}

}  // namespace tools
}  // namespace wmr
