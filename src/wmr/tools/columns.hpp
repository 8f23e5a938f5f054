// What each column of the tools' CSV files means: one table for wmr_sim's
// trace (the columns of csv_columns() in scenario.hpp, in their order) and
// one for wmr_batch's summary (its columns other than the scenario options',
// which the option table describes: batch::summary_columns() in batch.hpp).
// docs/CSV.md is generated from these tables (tests/docs/gen_reference.cpp)
// and tests/tools/test_columns.cpp checks that they name exactly the columns the
// tools write, so the document cannot drift from the files.
//
// Adding a column: its name where the tool writes it, and one row here.
#pragma once

#include <cstddef>

namespace wmr {
namespace tools {

/// One column: its name in the CSV header, its unit ("1" for a dimensionless
/// number, "count" for a whole number of things, "-" for text or flags) and
/// what it holds.
struct ColumnDoc {
  const char* name;
  const char* unit;
  const char* description;
};

/// wmr_sim's trace (and Python's arrays): one row per logged step at
/// t_k = k dt, the state before the step and the torque computed at t_k.
inline constexpr ColumnDoc kTraceColumns[] = {
    {"t", "s", "time t_k = k dt, from the integer step count"},
    {"x_D", "m", "target D, x"},
    {"y_D", "m", "target D, y"},
    {"x_P", "m", "tracked point P = M + C [cos theta, sin theta], x"},
    {"y_P", "m", "tracked point P, y"},
    {"x_M", "m", "axle midpoint M, x"},
    {"y_M", "m", "axle midpoint M, y"},
    {"theta", "rad", "heading of the platform"},
    {"e1", "m", "tracking error e = zeta - [C; 0] in the body frame, eq. (18), first component; |e| = |p_D - p_P|"},
    {"e2", "m", "tracking error, second component"},
    {"s1", "m/s", "sliding vector s = e' + Lambda e, eq. (18), first component"},
    {"s2", "m/s", "sliding vector, second component"},
    {"tau_R", "N m", "right wheel torque the controller asks for, held over [t_k, t_k+1)"},
    {"tau_L", "N m", "left wheel torque the controller asks for, held over [t_k, t_k+1)"},
    {"phidot_R", "rad/s", "right wheel rate"},
    {"phidot_L", "rad/s", "left wheel rate"},
    {"gamma_R", "m", "right wheel's longitudinal slip coordinate, integrated from 0"},
    {"gamma_L", "m", "left wheel's longitudinal slip coordinate, integrated from 0"},
    {"eta", "m", "lateral slip coordinate, integrated from 0"},
    {"fhat1", "m/s^2",
     "the networks' estimate of f(x), eq. (23), first component (0 for a controller without networks)"},
    {"fhat2", "m/s^2", "the networks' estimate of f(x), second component"},
    {"f1", "m/s^2",
     "the true f(x) of eq. (23), which the simulation knows, first component (0 for a controller that does not "
     "estimate f; empty on --plant friction and --plant mujoco, where eq. (23) does not apply)"},
    {"f2", "m/s^2", "the true f(x), second component (as f1)"},
    {"w_norm", "1", "norm of all weights of both networks (0 without networks)"},
    {"status", "-",
     "the controller's fault flags at this step, an integer of bits (0 = none; bits in include/wmr/status.hpp)"},
    {"tau_R_wheel", "N m",
     "the torque the right wheel got at t_k: the drive motor's envelope of tau_R at the wheel rate of t_k "
     "(include/wmr/motor.hpp), less the bearing friction (include/wmr/bearing_friction.hpp); equal to tau_R "
     "without either"},
    {"tau_L_wheel", "N m", "the torque the left wheel got at t_k (as tau_R_wheel)"},
    {"slip_rate_R", "m/s",
     "right wheel's longitudinal slip speed gammadot_R at t_k: the prescribed profile's on --plant paper, the "
     "plant's ground-minus-rim speed on --plant friction and --plant mujoco"},
    {"slip_rate_L", "m/s", "left wheel's longitudinal slip speed gammadot_L at t_k (as slip_rate_R)"},
    {"slip_rate_lat", "m/s", "lateral slip speed etadot at t_k (as slip_rate_R)"},
    {"load_R", "N",
     "normal load on the right wheel at t_k under tau_R, tau_L on --plant friction (docs/MODEL.md 13); on --plant "
     "mujoco MuJoCo's normal contact force, the mean over the control period that ended at t_k (empty at t = 0); "
     "empty on the paper's plant"},
    {"load_L", "N", "normal load on the left wheel (as load_R)"},
    {"load_caster", "N", "normal load on the caster(s) (as load_R)"},
    {"skid_rate", "m/s",
     "the largest lateral sliding speed of a drive wheel's contact at t_k, max_j |etadot + x_j theta'| over the "
     "wheels (x_j ahead of M): the skid of a skid-steer robot's turn (docs/MODEL.md 17); |slip_rate_lat| with one "
     "wheel a side"},
};

/// wmr_batch's summary, one row per scenario: these columns and, between
/// `tag` and `status`, one column per component of every batch axis and of
/// `robot` (the option table's names, '-' as '_': gain_k1, gain_k2).
/// Metrics that do not exist (a diverged run; a run shorter than the window)
/// are empty fields, never 0.
inline constexpr ColumnDoc kSummaryColumns[] = {
    {"index", "count", "the scenario's index in the plan (0-based; a shard's rows keep their index)"},
    {"tag", "-", "the --tag text (empty by default)"},
    {"status", "-",
     "the outcome: ok, lost, too-short, tipped, infeasible, diverged, interrupted or refused (docs/USAGE.md, "
     "\"Metrics and outcomes\")"},
    {"settle_time", "s",
     "from then on |e| stays below --settle-threshold; empty unless the run settled at least 5 s before the end"},
    {"diverged_at", "s", "when the state left its bounds; empty unless the run diverged"},
    {"steps", "count", "control steps run"},
    {"rms_error", "m", "sqrt of the mean |e|^2 over the whole run"},
    {"steady_error", "m", "the steady error: mean |e| over the last 5 s (the whole run if shorter)"},
    {"max_error_after", "m", "max |e| after the transient (after 5 s)"},
    {"max_torque", "N m", "max |tau_i| over the run"},
    {"max_torque_after", "N m", "max |tau_i| after the first second"},
    {"max_wheel_speed", "rad/s", "max |phidot_i| over the run"},
    {"energy", "N^2 m^2 s", "the control energy, the integral of tau^T tau dt"},
    {"faults_seen", "-", "OR of every step's fault flags (bits in include/wmr/status.hpp)"},
    {"fault_steps", "count", "steps with a degraded status (input or output faults, weight resets)"},
    {"max_weight_norm", "1", "the largest norm of all network weights over the run"},
    {"final_weight_norm", "1", "the norm of all network weights at the end"},
    {"max_slip_after_1s", "m/s", "the largest |slip speed| of the two wheels over t >= 1 s"},
    {"mean_slip_after_1s", "m/s", "the mean |slip speed| of the two wheels over t >= 1 s"},
    {"max_abs_torque", "N m", "the largest |tau_i| over the run"},
    {"min_normal_load", "N",
     "the least normal load (of 10 ms means over t >= 1 s; the wheels', and the caster's unless the robot has "
     "casters both ahead and behind); empty where the plant has none"},
    {"max_abs_pitch", "rad", "the largest |pitch| of the platform over the run; empty where the plant is planar"},
    {"failure", "-",
     "why the run is tipped (a support failure, which stops it; a pitch past the tip-over angle; every contact "
     "lost) or infeasible (a wheel or a torque past the motors'), why a scenario was refused, else empty"},
    {"motors", "-",
     "what is known of the drive motors: known (stall torque and no-load speed), unknown (no motor figures: the "
     "run is not judged against a motor's), placeholder (Gazebo's 100 N m, 100 rad/s: unknown too)"},
    {"steady_along", "m",
     "mean |along-track error| over the steady error's window: p_D - p_P along the target's velocity (a lag)"},
    {"steady_cross", "m", "mean |cross-track error| over the same window: p_D - p_P across the target's velocity"},
    {"ok_threshold", "m",
     "|e| below this counts as settled: --settle-threshold times --traj-scale, or by default 2% of the distance "
     "the target covers in 5 s at its mean speed (at least 5 mm)"},
    {"torque_limit", "N m",
     "the controller's |tau_i| limit in force: --tau-max, or by default the robot's (docs/MODEL.md 14); inf: none"},
    {"saturated_time", "s", "time with the torque limit clamping the controller's torque"},
    {"airborne_time", "s", "time with every ground contact at zero (MuJoCo); empty where the plant is planar"},
    {"torque_variation", "N m/s",
     "chattering: the total variation of tau after the first second per second, sum |tau_k - tau_k-1| (both wheels) "
     "/ (t_end - 1 s); empty for a run under 1 s"},
};

inline constexpr std::size_t kTraceColumnCount = sizeof(kTraceColumns) / sizeof(kTraceColumns[0]);
inline constexpr std::size_t kSummaryColumnCount = sizeof(kSummaryColumns) / sizeof(kSummaryColumns[0]);

}  // namespace tools
}  // namespace wmr
