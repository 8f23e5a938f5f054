#include "wmr/tune/cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wmr/robot_limits.hpp"
#include "wmr/tools/prepare.hpp"

namespace wmr {
namespace tune {

namespace {

/// The robot's default torque limit (the same scale for every controller).
double torque_scale(const Scenario& s) {
  const MotorLimits<double> m = tools::motors_of(s) == tools::Motors::Known
                                    ? MotorLimits<double>{s.motor.stall_torque, s.motor.no_load_speed}
                                    : MotorLimits<double>::none();
  const double t = default_torque_limit(s.robot, m).value;
  return std::isfinite(t) && t > 0 ? t : 1.0;
}

bool is_ok(const batch::Row& row) { return !row.refused && row.result.outcome == Outcome::Ok; }

}  // namespace

double run_cost(const batch::Row& row) {
  using namespace cost_weights;
  const TrackingMetrics& m = row.result.metrics;
  const double theta = row.result.ok_threshold > 0 ? row.result.ok_threshold : 1.0;
  const double ratio = m.steady_error / theta;
  if (!is_ok(row)) return kFailure + std::log1p(std::isfinite(ratio) ? std::min(ratio, kCapRatio) : kCapRatio);
  const double tau = torque_scale(row.scenario);
  const double T = row.scenario.duration;
  const double effort = std::isfinite(m.energy) ? std::min(m.energy / (tau * tau * T), 1.0) : 1.0;
  const double chatter =
      std::isfinite(m.torque_variation) ? std::min(m.torque_variation / (kChatterRate * tau), 1.0) : 0.0;
  return std::log(ratio + kFloor) + kRms * std::log(m.rms_error / theta + kFloor) + kEnergy * effort +
         kChatter * chatter;
}

double nearest_rank(std::vector<double> x, double p) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(x.begin(), x.end());
  const double k = std::ceil(p * static_cast<double>(x.size()));
  const std::size_t i = k < 1 ? 0 : std::min(x.size() - 1, static_cast<std::size_t>(k) - 1);
  return x[i];
}

Summary summarise(const std::vector<batch::Row>& rows) {
  Summary s;
  std::vector<double> steady;
  double sum = 0, energy = 0, variation = 0;
  std::uint64_t n_energy = 0, n_variation = 0;
  for (const batch::Row& r : rows) {
    ++s.runs;
    sum += run_cost(r);
    if (is_ok(r)) ++s.ok;
    const TrackingMetrics& m = r.result.metrics;
    steady.push_back(std::isfinite(m.steady_error) ? m.steady_error : std::numeric_limits<double>::infinity());
    if (!r.refused) s.peak_torque = std::max(s.peak_torque, r.result.max_abs_torque);
    if (std::isfinite(m.energy)) {
      energy += m.energy;
      ++n_energy;
    }
    if (std::isfinite(m.torque_variation)) {
      variation += m.torque_variation;
      ++n_variation;
    }
  }
  if (s.runs == 0) return s;
  s.cost = sum / static_cast<double>(s.runs);
  s.median_steady = nearest_rank(steady, 0.5);
  s.p95_steady = nearest_rank(steady, 0.95);
  s.mean_energy = n_energy ? energy / static_cast<double>(n_energy) : 0;
  s.mean_variation = n_variation ? variation / static_cast<double>(n_variation) : 0;
  return s;
}

}  // namespace tune
}  // namespace wmr
