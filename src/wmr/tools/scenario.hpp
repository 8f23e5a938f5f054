// A scenario: one fixed-step closed-loop simulation as wmr_sim runs it (robot,
// trajectory, controller and its gains, slips, disturbance), with its CSV
// output and summary metrics. Compiled once here for both scalar types and the
// supported numbers of product nodes, shared by the apps.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "wmr/io/error.hpp"
#include "wmr/tools/sensor_noise.hpp"
#include "wmr/bearing_friction.hpp"
#include "wmr/backstepping.hpp"
#include "wmr/boundary_layer_smc.hpp"
#include "wmr/friction_plant.hpp"
#include "wmr/metrics.hpp"
#include "wmr/paper_values.hpp"
#include "wmr/pose_rate_estimator.hpp"
#include "wmr/pure_pursuit.hpp"
#include "wmr/robot_limits.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/srwnn.hpp"
#include "wmr/tracking.hpp"
#include "wmr/trajectory.hpp"

namespace wmr {
namespace io {
class CsvWriter;
}
namespace tools {
class RowSink;
}

/// The disturbance torque tau_d: the paper's, none, or the paper's as a
/// disturbing acceleration (per kg): tau_d (m r) / (m r of Table 1), so it
/// pushes a 1 kg robot as hard, for its size, as it pushes the paper's 10 kg.
enum class DisturbanceKind { Paper, None, PerKg };
enum class ScalarKind { Double, Float };
/// --fit-robot: auto scales the paper's scenario (path, disturbance, gains) to a
/// robot other than Table 1's (src/wmr/tools/fit_robot.hpp); off keeps it unscaled.
enum class FitRobot { Auto, Off };
/// --pose-rate: where the controller's pose rate comes from (src/wmr/tools/sensors.hpp):
/// the plant's exact rate (plus --rate-noise), or the library's PoseRateEstimator
/// on the sensed (noisy, quantised, delayed) pose, with the encoders' rate as its
/// known input (complementary) or from the pose alone.
enum class PoseRateSource { Measured, Estimated, EstimatedPoseOnly };
/// --traction: traction and tipping control in every controller (traction.hpp):
/// auto = on where the plant's slip comes from friction (friction, mujoco), off on the
/// paper's plant (no loads, prescribed slip: the paper's law, bit for bit).
enum class TractionMode { Auto, On, Off };
/// --preset: the settings every option the user did not give starts from
/// (src/wmr/tools/prepare.hpp): default (Scenario{}) or paper (the paper's
/// Section 4 settings, tools::paper_settings(); today the same values).
enum class Preset { Default, Paper };
/// --delay-compensation: the library's delay compensator (delay_compensation.hpp):
/// auto = on when --delay or --actuation-delay is set.
enum class DelayCompensationMode { Auto, On, Off };

/// The values of every registered law's own gains (the fields their configs
/// declare: visit_gains, field.hpp), one slot each in the order of
/// tools::law_gains() (registry.hpp), which names the slots and holds the defaults.
struct LawGains {
  static constexpr int kMax = 24;   ///< slots
  static constexpr int kWidth = 4;  ///< numbers a slot holds (a vector gain's components)
  double value[kMax][kWidth] = {};
};
namespace tools {
/// Every slot at its law's default (registry.cpp).
LawGains default_law_gains();
}  // namespace tools

struct Scenario {
  /// The value "auto" of an option that allows it (--tau-max, --settle-threshold):
  /// worked out from the rest of the scenario where it is used.
  static constexpr double kAuto = std::numeric_limits<double>::quiet_NaN();
  TrajectoryKind trajectory = TrajectoryKind::Circle;
  TrajectoryParams<double> traj{};  ///< each shape's parameters, --traj-scale, --traj-rate
  std::string traj_file;            ///< --traj file:PATH (trajectory == Spline)
  /// A waypoint path's limits (--path-speed, --path-accel; waypoints.hpp); kAuto: path_limits().
  double path_speed = kAuto, path_accel = kAuto;
  /// --controller: a name of the controller registry (registry.hpp: asmc, fl, asmc-paper,
  /// asmc-linear, fl-i, backstepping, smc, ...).
  std::string controller = "asmc";
  ScalarKind scalar = ScalarKind::Double;
  double duration = paper::kDuration;                                 ///< s
  double dt = paper::kDt;                                             ///< control period = RK4 step (s)
  RobotParameters<double> robot = RobotParameters<double>::table1();  ///< loaded from robot_file by the apps
  std::string robot_file;   ///< URDF the robot came from; empty: the project's data/wmr.urdf
  double wheel_radius = 0;  ///< > 0: the wheel radius instead of the URDF's (mesh wheels); 0: the URDF's
  /// The drive wheels' URDF joints by name, joined by '/' (--right-wheels,
  /// --left-wheels); empty: the loader groups them by side.
  std::string right_wheels, left_wheels;
  double C = paper::kC;  ///< look-ahead of P (m)
  bool slip = true;      ///< the "paper" slip profile
  double slip_scale = 1.0;
  DisturbanceKind disturbance = DisturbanceKind::Paper;
  double disturbance_scale = 1.0;         ///< tau_d times this
  double mhat_ratio = paper::kMhatRatio;  ///< Mhat = ratio M
  WeightInit init = WeightInit::ZeroOutput;
  std::uint64_t seed = 1;
  // The paper's gains K, Lambda, Gamma, sigma and the input scales are law gains (gain(), below).
  int product_nodes = paper::kProductNodes;  ///< one of kSupportedProductNodes
  /// The controller's |tau_i| limit (N m); kAuto: the robot's default, torque_limit().
  double tau_max = kAuto;
  ZetaDotSource zeta_dot = ZetaDotSource::PoseRate;
  long long log_every = 1;      ///< CSV row every N control steps
  double start[3] = {0, 0, 0};  ///< the robot's start pose x_M, y_M (m), theta (rad); the paper's: 0
  /// The drive motors (the plant's actuators, not the controller's limit):
  /// available torque from stall_torque at rest falling linearly to 0 at
  /// no_load_speed; infinity: no motor model (the paper's robot).
  /// Its declared fields (visit_fields) are options: --motor-stall-torque (N m at the wheel),
  /// --motor-no-load-speed (rad/s at the wheel).
  MotorLimits<double> motor{};
  /// The wheels' bearing friction (bearing_friction.hpp): unmodelled by every controller (issue 23, item 4).
  /// Its declared fields (visit_fields) are options: --bearing-viscous, --bearing-coulomb.
  BearingFriction<double> bearing_friction{};
  const BearingFriction<double>& bearing() const noexcept { return bearing_friction; }
  FitRobot fit_robot = FitRobot::Auto;
  /// m at path scale 1: settled when |e| stays below this times --traj-scale;
  /// kAuto: kOkFraction of the path's size (metrics.hpp: ok_threshold).
  double settle_threshold = kAuto;
  // Sensors as a robot has them (src/wmr/tools/sensors.hpp); the defaults are
  // the exact sensors of the paper's simulation, bit for bit.
  /// The sensors' noise, resolution and delay (sensor_noise.hpp): its declared fields (visit_fields)
  /// are options, --pose-noise, --rate-noise, --encoder-counts, --delay.
  tools::SensorNoise sensors{};
  PoseRateSource pose_rate = PoseRateSource::Measured;
  long long actuation_delay = 0;  ///< a torque acts this many control periods after it is sent
  DelayCompensationMode delay_compensation = DelayCompensationMode::Auto;  ///< --delay-compensation
  std::uint64_t noise_seed = 1;  ///< seed of the sensor noise (independent of `seed`)
  /// The pose-rate estimator (--pose-rate estimated): its declared field (visit_fields) is an option,
  /// --pose-rate-bandwidth; dt, r and b are the run's and the robot's (sensors.cpp).
  PoseRateEstimatorConfig<double> pose_rate_estimator{};
  // The plant (docs/MUJOCO.md). The MuJoCo plant has no prescribed slip: --slip
  // and --slip-scale are refused with it when given (slip_given).
  /// --plant: a name of the plant registry (registry.hpp): paper (the analytic plant with its
  /// prescribed slip, simulator.hpp), friction (friction_plant.hpp) or mujoco (src/wmr/mujoco).
  std::string plant = "paper";
  bool slip_given = false;  ///< --slip was set by a flag, a scenario file or a batch axis
  /// The floor's and the low-friction band's sliding friction (friction_plant.hpp; defaults
  /// robot_limits.hpp's): its declared fields (visit_fields) are options, --floor-friction and
  /// --patch-friction. The band's place is patch_x (patch_band()), slip_scale and g the plant's.
  FrictionFloor<double> floor{};
  double patch_x[2] = {
      std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity()};  ///< the band x in [X0, X1]; inf: per trajectory; X0 == X1: none
  double mujoco_timestep = 2e-4;                 ///< MuJoCo's own step inside a control period (s)
  /// --friction-integrator, --friction-substeps: the friction plant's integrator and its substeps per
  /// control period (0: the method's own); the defaults are the core's (friction_plant.hpp).
  FrictionIntegrator friction_integrator = FrictionPlantConfig<double>{}.integrator;
  long long friction_substeps = FrictionPlantConfig<double>{}.substeps;
  TractionMode traction = TractionMode::Auto;  ///< --traction
  Preset preset = Preset::Default;             ///< --preset (applied by tools::finish)
  // Each baseline's own gains (issue 23: every registered controller is tuned
  // by wmr_tune through the option table): --gain-ki here; the rest are the
  // fields the laws' configs declare (visit_gains, field.hpp), their defaults
  // the configs' own, held by slot (tools::law_gains(), registry.hpp).
  double gain_ki = kAuto;  ///< K_I (1/s^2); kAuto: fl-i 2/9 K^2 (the poles -K/3, -2K/3), asmc 0
  LawGains gains = tools::default_law_gains();
  /// The law gain named `name` (--gain-k, --lambda, --kanayama-kx, ...), its component k
  /// (K's second wheel: gain("gain-k", 1)); NaN if no registered law declares it.
  double gain(std::string_view name, int k = 0) const noexcept;
  /// Every component of the gain `name` set to `value`; no effect if no law declares it.
  void set_gain(std::string_view name, double value) noexcept;
  /// Its component k alone (0 <= k < its size).
  void set_gain(std::string_view name, int k, double value) noexcept;
  /// True when the controller runs traction control in this scenario: never
  /// for the paper's law alone (asmc-paper: unchanged everywhere, whatever
  /// --traction says); auto: on where the plant's slip comes from friction
  /// (the registry's traits: defined in registry.cpp).
  bool traction_on() const noexcept;
  /// The controller's torque limit in force (N m): --tau-max as given; for
  /// auto, the robot's default (robot_limits.hpp: the least of the motors' stall
  /// torque, what a wheel carries at mu 0.8 and each wheel's share of the
  /// tipping limit) for every controller but the paper's law alone (asmc-paper:
  /// inf, the paper's). Defined in registry.cpp (the controllers' traits).
  double torque_limit() const noexcept;
  /// A waypoint path's limits in force (waypoints.hpp): --path-speed, or auto:
  /// half the robot's top speed (wheel radius x motor no-load speed) where the
  /// motors are known, else 0.5 m/s; --path-accel, or auto: 0.5 m/s^2.
  double path_speed_limit() const noexcept;
  double path_accel_limit() const noexcept;
  /// Why: which bound set torque_limit() ("--tau-max" when given, "the paper's law: none" ...).
  std::string torque_limit_reason() const;
  /// True when the controller also follows the motors' torque-speed line
  /// (motor.hpp): --tau-max auto, motors known, not the paper's law alone.
  bool follows_motor_line() const noexcept;
  /// True when the controller runs behind the delay compensator: on, or auto with a delay set.
  bool delay_compensated() const noexcept {
    return delay_compensation == DelayCompensationMode::On ||
           (delay_compensation == DelayCompensationMode::Auto && (sensors.delay > 0 || actuation_delay > 0));
  }
};

/// The low-friction band [X0, X1] of a MuJoCo scenario: --patch-x, or by
/// default the target's x at t = 10 s and 12 s (sorted, at least 0.2 m
/// wide): a band the path crosses about 10 s in, like the paper's slippery
/// interval. X0 == X1: no patch. A user's path is read (load_path_cached):
/// its loader's error if it cannot be.
Error patch_band(const Scenario& s, double& x0, double& x1);

/// True when this build has the MuJoCo plant (WMR_HAVE_MUJOCO).
bool have_mujoco() noexcept;

/// Supported numbers of SRWNN product nodes (template instances compiled here).
inline constexpr int kSupportedProductNodes[] = {1, 2, 4, 8, 16};

// Checks: wmr::options::validate (options.hpp), from the option table.

struct ScenarioResult {
  TrackingMetrics metrics{};
  std::int64_t steps = 0;                     ///< control steps run
  Outcome outcome = Outcome::Lost;            ///< ok / lost / diverged / interrupted (metrics.hpp)
  bool diverged = false;                      ///< state non-finite or |e| > 1e3 m or |v| > 1e4 rad/s
  double diverged_at = TrackingMetrics::kNa;  ///< s; n/a unless diverged
  double max_wheel_speed = 0;                 ///< max |phidot_i| over the run (rad/s)
  bool interrupted = false;                   ///< the stop flag was raised
  std::uint32_t faults_seen = 0;              ///< OR of every step's fault flags
  std::int64_t fault_steps = 0;               ///< steps with a degraded status (input/output faults, weight resets)
  double max_weight_norm = 0;
  double final_weight_norm = 0;
  /// Why the run is tipped or infeasible (a support failure of the friction
  /// plant, which also stops it: diverged; a pitch past the tip-over angle; every
  /// contact lost; a wheel past its motor), or empty.
  std::string failure;
  // Traction (issue 16's table): over t >= 1 s, the largest and the mean
  // |slip speed| of the two wheels (m/s); over the run, the largest |tau_i|
  // (N m) and the smallest normal load (N; n/a where the plant has none): of 10 ms
  // means over t >= 1 s, of the wheels, and of the caster unless the robot has
  // casters both ahead and behind.
  double max_slip_after_1s = 0;
  double mean_slip_after_1s = 0;
  double max_abs_torque = 0;
  double min_normal_load = TrackingMetrics::kNa;
  /// The largest |pitch| of the platform over the run (rad; n/a where the
  /// plant has no pitch: the paper's and the friction plant are planar).
  double max_abs_pitch = TrackingMetrics::kNa;
  // Issue 22: how the run was judged and what it asked of the robot.
  double ok_threshold = TrackingMetrics::kNa;  ///< m: |e| below this counts as settled (metrics.hpp)
  double torque_limit = TrackingMetrics::kNa;  ///< N m: the controller's |tau_i| limit (Scenario::torque_limit)
  double saturated_time = 0;                   ///< s: time with the torque limit clamping (Fault::TorqueLimited)
  /// s: time with every ground contact at zero (n/a where the plant has no 3-D contacts: MuJoCo only).
  double airborne_time = TrackingMetrics::kNa;
};

/// The CSV columns, in order (README, "The CSV"). After the wheel torques, the
/// slip speeds (m/s): the plant's [gammadot_R, gammadot_L, etadot] at t_k;
/// last, the normal loads (N) of plants that have them (empty otherwise).
const std::vector<std::string>& csv_columns();

namespace tools {
/// What is known of the robot's drive motors (the note every front end gives,
/// issue 22): known (a stall torque and a no-load speed), unknown (no motor
/// figures: the paper's Table 1, a URDF without <limit effort velocity>), or
/// placeholder (effort 100 N m and velocity 100 rad/s both: Gazebo's
/// placeholder, found in real URDFs, not a motor's figures). A run of a robot
/// whose motors are not known cannot be judged against them: said, never silent.
enum class Motors { Known, Unknown, Placeholder };
Motors motors_of(const Scenario& s) noexcept;
/// "known", "unknown", "placeholder": the summary's `motors` column, Python's result["motors"].
const char* to_string(Motors m) noexcept;
}  // namespace tools

/// Polled once per control step; returning true stops the run.
using StopFn = bool (*)();

/// Run the scenario with its registered controller on its plant (registry.cpp). `csv` (may be null) gets the header and
/// one row every log_every steps; `stop` (may be null) is polled every step. The result, or why the run could not be
/// made: a user's path (TrajectoryKind::Spline, read through load_path_cached, path_file.hpp) that cannot be read, a
/// controller or plant config its init()/check() refuses, a plant this build or this arithmetic lacks, MuJoCo's
/// compile error, or no memory. Nothing is thrown: check the scenario first (options::validate, prepare.hpp) as the
/// apps do, and this fails only where they would have refused it.
Result<ScenarioResult> simulate(const Scenario& s, io::CsvWriter* csv, StopFn stop = nullptr);
/// The same run with every logged row's numbers handed to `rows` (row_sink.hpp)
/// instead of formatted: the values the CSV would hold, bit for bit.
Result<ScenarioResult> simulate(const Scenario& s, tools::RowSink& rows, StopFn stop = nullptr);

/// simulate(...).value(), throwing std::runtime_error with its error (the tools' one
/// convention is Result: CHANGELOG, deprecated in 0.8).
[[deprecated("use wmr::simulate (returns a Result; this throws)")]] ScenarioResult run_scenario(const Scenario& s,
                                                                                                io::CsvWriter* csv,
                                                                                                StopFn stop = nullptr);
[[deprecated("use wmr::simulate (returns a Result; this throws)")]] ScenarioResult run_scenario(const Scenario& s,
                                                                                                tools::RowSink& rows,
                                                                                                StopFn stop = nullptr);

const char* to_string(TrajectoryKind k);

}  // namespace wmr
