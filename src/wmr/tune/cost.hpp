// wmr_tune's cost: one function of a batch's summary rows, its weights fixed
// before any tuning (docs/TUNING.md gives the reasons). Run i contributes
//
//   ok:     c_i = ln(s_i / theta_i + 1e-4) + 0.2 ln(rms_i / theta_i + 1e-4)
//                 + 0.5 min(E_i / (tau_lim^2 T), 1) + 0.5 min(TV_i / (100 tau_lim), 1)
//   not ok: c_i = 20 + ln(1 + min(s_i / theta_i, 1000))   (s_i unknown: 1000)
//
// with s_i the steady error (mean |e| over the last 5 s), rms_i the RMS error
// over the run, theta_i the run's ok threshold (2% of what the target covers
// in 5 s: a scale common to every robot and path), E_i the energy (integral of
// tau^T tau), T the duration, TV_i the total variation of tau after the first
// second per second (chattering), and tau_lim the robot's default torque limit
// (robot_limits.hpp; the same for every controller, whatever its --tau-max).
// The cost J is the mean of c_i over the runs. The logarithms make J a
// geometric mean: halving every steady error lowers J by ln 2 whatever the
// errors' size, so a 0.3 mm path weighs as much as a 30 mm one. An ok run
// costs at most about 3; a run that is not ok (lost, diverged, tipped,
// infeasible, refused) at least 20: one failure outweighs any improvement of
// the others.
#pragma once

#include <cstdint>
#include <vector>

#include "wmr/tools/batch.hpp"

namespace wmr {
namespace tune {

namespace cost_weights {
inline constexpr double kFloor = 1e-4;       ///< inside the logarithms: 0.01% of the threshold
inline constexpr double kRms = 0.2;          ///< the RMS error's (the transient's) weight
inline constexpr double kEnergy = 0.5;       ///< the mean squared torque's, relative to the limit's
inline constexpr double kChatter = 0.5;      ///< the torque's variation's
inline constexpr double kChatterRate = 100;  ///< 1/s: a variation of one limit per 10 ms counts fully
inline constexpr double kFailure = 20;       ///< a run that is not ok
inline constexpr double kCapRatio = 1000;    ///< s_i / theta_i capped in a failure's cost
}  // namespace cost_weights

/// The cost of one run (c_i above).
double run_cost(const batch::Row& row);

/// What an evaluation's runs gave: the cost J and the figures a log shows.
struct Summary {
  double cost = 0;  ///< J: the mean of run_cost
  std::uint64_t runs = 0, ok = 0;
  double median_steady = 0;   ///< m (over every run; a failure without one counts as +inf)
  double p95_steady = 0;      ///< m, the 95th percentile (nearest rank)
  double peak_torque = 0;     ///< N m, the largest |tau_i| of any run
  double mean_energy = 0;     ///< N^2 m^2 s
  double mean_variation = 0;  ///< N m/s, the mean torque variation
};

Summary summarise(const std::vector<batch::Row>& rows);

/// The p-quantile (nearest rank: the ceil(p n)-th smallest) of `x` (p in (0, 1]); NaN if empty.
double nearest_rank(std::vector<double> x, double p);

}  // namespace tune
}  // namespace wmr
