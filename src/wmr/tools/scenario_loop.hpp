// The closed-loop run of a scenario (internal to wmr::tools: not installed):
// the plants a scenario names, made from it, and the loop that steps one
// controller on one plant, logs its rows and measures its metrics. The
// registry (registry.cpp) instantiates run_loop once per registered
// controller and scalar type; run_loop picks the plant of s.plant from the
// plant list at the end of this file.
#pragma once

#ifdef __linux__
#include <sched.h>
#endif

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>

#include "wmr/closed_loop.hpp"
#include "wmr/delay_compensation.hpp"
#include "wmr/friction_plant.hpp"
#include "wmr/io/csv_writer.hpp"
#include "wmr/motor.hpp"
#include "wmr/robot_limits.hpp"
#include "wmr/simulator.hpp"
#include "wmr/tools/path_file.hpp"
#include "wmr/tools/waypoints.hpp"
#include "wmr/tools/row_pipeline.hpp"
#include "wmr/tools/row_sink.hpp"
#include "wmr/tools/scenario.hpp"
#include "wmr/tools/sensors.hpp"
#include "wmr/tools/shared_exogenous.hpp"
#include "wmr/tools/trace_columns.hpp"
#ifdef WMR_HAVE_MUJOCO
#include "wmr/mujoco/mujoco_plant.hpp"
#endif

namespace wmr {
namespace tools {
namespace loop {

/// The scenario's disturbance torque tau_d (eq. 13).
template <class Scalar>
Disturbance<Scalar> make_disturbance(const Scenario& s) {
  Disturbance<Scalar> dist = Disturbance<Scalar>::none();
  if (s.disturbance != DisturbanceKind::None) {
    double k = s.disturbance_scale;
    if (s.disturbance == DisturbanceKind::PerKg) {  // the same push per kg, for the robot's size (m r)
      const RobotParameters<double> t1 = RobotParameters<double>::table1();
      const RobotParameters<double> p = s.robot.equivalent_drive();
      k *= (p.m_G + 2 * p.m_W) * p.r / ((t1.m_G + 2 * t1.m_W) * t1.r);
    }
    dist = Disturbance<Scalar>::paper();
    if (k != 1.0) dist = dist.scaled(Scalar(k));  // k = 1: the paper's tau_d untouched (bit for bit)
  }
  return dist;
}

template <class Scalar>
StateVector<Scalar> start_state(const Scenario& s) {
  StateVector<Scalar> x0 = StateVector<Scalar>::Zero();
  x0[state::kX] = Scalar(s.start[0]);
  x0[state::kY] = Scalar(s.start[1]);
  x0[state::kTheta] = Scalar(s.start[2]);
  return x0;
}

/// The scenario's robot, slips, tau_d and drive motors, simulated at its control period
/// from its start pose (the plant of plant_concept.hpp; it configures its own
/// RK4 stage caching).
template <class Scalar>
SlippingSimulator<Scalar> make_plant(const Scenario& s) {
  SlipProfile<Scalar> slip =
      s.slip ? SlipProfile<Scalar>::paper().scaled(Scalar(s.slip_scale)) : SlipProfile<Scalar>::none();
  // The drive motors (infinity: none, the paper's robot, bit for bit as without).
  const MotorLimits<Scalar> motor = MotorLimits<double>{s.motor.stall_torque, s.motor.no_load_speed}.cast<Scalar>();
  return SlippingSimulator<Scalar>(SlippingWmr<Scalar>(s.robot.equivalent_drive().cast<Scalar>(), slip,
                                                       make_disturbance<Scalar>(s), motor, s.bearing().cast<Scalar>()),
                                   Scalar(s.dt), start_state<Scalar>(s));
}

/// The scenario's robot on the friction-limited plant (friction_plant.hpp):
/// no prescribed slip, the floor's friction with its low-friction band, the
/// same tau_d and motors.
inline Result<FrictionPlant<double>> make_friction_plant(const Scenario& s) {
  FrictionPlantConfig<double> c;
  c.robot = s.robot;
  c.floor.floor_friction = s.floor.floor_friction;
  c.floor.patch_friction = s.floor.patch_friction;
  if (Error e = patch_band(s, c.floor.patch_x0, c.floor.patch_x1)) return e;
  c.dt = s.dt;
  c.disturbance = make_disturbance<double>(s);
  c.motor = MotorLimits<double>{s.motor.stall_torque, s.motor.no_load_speed};
  c.bearing = s.bearing();
  c.integrator = s.friction_integrator;
  c.substeps = static_cast<int>(s.friction_substeps);
  if (const ConfigError e = c.check(); e != ConfigError::None)
    return Error(std::string("--plant friction: ") + to_string(e));
  return FrictionPlant<double>(c, start_state<double>(s));
}

#ifdef WMR_HAVE_MUJOCO
/// The scenario's robot in MuJoCo (docs/MUJOCO.md): no prescribed slip, the
/// floor's friction with its low-friction band, the same tau_d and motors.
inline Result<mujoco::MujocoPlant> make_mujoco_plant(const Scenario& s) {
  mujoco::MujocoPlant::Config c;
  c.world.robot = s.robot;
  c.world.floor_friction = s.floor.floor_friction;
  c.world.patch_friction = s.floor.patch_friction;
  if (Error e = patch_band(s, c.world.patch_x0, c.world.patch_x1)) return e;
  c.world.timestep = s.mujoco_timestep;
  c.dt = s.dt;
  c.disturbance = make_disturbance<double>(s);
  c.motor = MotorLimits<double>{s.motor.stall_torque, s.motor.no_load_speed};
  c.bearing = s.bearing();
  return mujoco::MujocoPlant::create(c, start_state<double>(s));
}
#endif

/// True when the plant reports the platform's pitch (a double pitch() const
/// noexcept, as the MuJoCo plant does): detected like plant_concept.hpp's
/// optional methods.
template <class P, class = void>
struct has_pitch : std::false_type {};
template <class P>
struct has_pitch<P, std::void_t<decltype(std::declval<const P&>().pitch())>>
    : std::integral_constant<bool, std::is_convertible<decltype(std::declval<const P&>().pitch()),
                                                       double>::value&& noexcept(std::declval<const P&>().pitch())> {};

/// CPUs this process may run on (its affinity mask on Linux: `taskset -c 0`
/// gives 1), else what the standard library reports.
inline unsigned usable_cpus() noexcept {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return static_cast<unsigned>(CPU_COUNT(&set));
#endif
  return std::thread::hardware_concurrency();
}

/// Scenarios running in this process now: the CSV helper thread is used only
/// by a run that has the process to itself (batch runs already fill the cores).
inline std::atomic<int> g_active_runs{0};

struct ActiveRun {
  ActiveRun() noexcept { g_active_runs.fetch_add(1, std::memory_order_relaxed); }
  ~ActiveRun() { g_active_runs.fetch_sub(1, std::memory_order_relaxed); }
  ActiveRun(const ActiveRun&) = delete;
  ActiveRun& operator=(const ActiveRun&) = delete;
};

/// The target's mean speed over [0, duration] (m/s): |p_D'| at the middles of
/// at most 4096 equal intervals (the size in the ok threshold, metrics.hpp).
template <class Scalar>
double mean_target_speed(const Trajectory<Scalar>& traj, double duration) noexcept {
  constexpr int kSamples = 4096;
  double sum = 0;
  for (int j = 0; j < kSamples; ++j) {
    const TrajectoryPoint<Scalar> q = traj(Scalar((j + 0.5) * duration / kSamples));
    sum += std::hypot(static_cast<double>(q.pd[0]), static_cast<double>(q.pd[1]));
  }
  return sum / kSamples;
}

/// What the physics says of a run (issue 22; docs/USAGE.md "Metrics and
/// outcomes"): tipped when the friction plant's support failed, when the
/// platform pitched past the robot's static tip-over angle (robot_limits.hpp)
/// or when every ground contact was lost for more than kAirborneLimit in all
/// (MuJoCo); infeasible when, after the first second, a wheel turned faster than
/// its motors' no-load speed (by more than kSpeedSlack) or the controller asked more than their stall
/// torque (motors known only: unknown motors are said, not judged). The first
/// second is left out: it is the start's transient, where the plant's motor
/// model clips what the controller asks and the robot merely starts slower.
struct Judge {
  static constexpr double kAirborneLimit = 0.1;  ///< s of every contact at zero, in all
  static constexpr double kSlack = 1e-9;         ///< relative: a torque at the stall torque is within it
  /// Relative: a wheel held at its no-load speed by the motor's envelope is
  /// pushed a little past it by the RK4 step, the slip and the other wheel
  /// through the platform (docs/MODEL.md "Actuators": measured below 0.4%).
  static constexpr double kSpeedSlack = 0.02;
  explicit Judge(const Scenario& s)
      : motors(motors_of(s) == Motors::Known),
        stall(s.motor.stall_torque),
        no_load(s.motor.no_load_speed),
        tip(tip_over_angles(s.robot.equivalent_drive())) {}
  template <class Scalar>
  void command(double t, const ControlVector<Scalar>& tau) {
    if (!motors || t < 1.0 || !infeasible.empty()) return;
    const double a = std::max(std::fabs(static_cast<double>(tau[0])), std::fabs(static_cast<double>(tau[1])));
    if (a > stall * (1 + kSlack))
      infeasible = "asked " + options_number(a) + " N m at t = " + options_number(t) + " s, above the motors' " +
                   options_number(stall) + " N m stall torque";
  }
  void wheels(double t, double right, double left) {
    if (!motors || t < 1.0 || !infeasible.empty()) return;
    const double w = std::max(std::fabs(right), std::fabs(left));
    if (w > no_load * (1 + kSpeedSlack))
      infeasible = "a wheel at " + options_number(w) + " rad/s at t = " + options_number(t) + " s, above the motors' " +
                   options_number(no_load) + " rad/s no-load speed";
  }
  void pitch(double p) noexcept {
    nose_up = std::max(nose_up, p);
    nose_down = std::max(nose_down, -p);
  }
  Outcome outcome(Outcome from_error, ScenarioResult& res) const {
    if (support_failed) return Outcome::Tipped;  // res.failure names it
    if (from_error == Outcome::Diverged) return from_error;
    constexpr double kDeg = 57.29577951308232;
    if (nose_up > tip.nose_up) {
      res.failure = "pitched " + options_number(nose_up * kDeg) + " deg nose-up, past the robot's " +
                    options_number(tip.nose_up * kDeg) + " deg tip-over angle";
      return Outcome::Tipped;
    }
    if (nose_down > tip.nose_down) {
      res.failure = "pitched " + options_number(nose_down * kDeg) + " deg nose-down, past the robot's " +
                    options_number(tip.nose_down * kDeg) + " deg tip-over angle";
      return Outcome::Tipped;
    }
    if (std::isfinite(res.airborne_time) && res.airborne_time > kAirborneLimit) {
      res.failure = "every ground contact lost for " + options_number(res.airborne_time) + " s in all (more than " +
                    options_number(kAirborneLimit) + " s)";
      return Outcome::Tipped;
    }
    if (!infeasible.empty()) {
      res.failure = infeasible;
      return Outcome::Infeasible;
    }
    return from_error;
  }
  static std::string options_number(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", x);
    return b;
  }

  bool motors;
  double stall, no_load;
  TipOverAngles<double> tip;
  double nose_up = 0, nose_down = 0;
  bool support_failed = false;
  std::int64_t saturated_steps = 0, airborne_steps = 0;
  std::string infeasible;
};

template <class Scalar, class Controller, class Plant, class Row>
Result<ScenarioResult> run_loop_on(const Scenario& s, const Controller& controller, const Plant& plant,
                                   io::CsvWriter* csv, tools::RowSink* rows, StopFn stop) {
  // A user's path: its spline in this arithmetic, alive for the whole run.
  std::unique_ptr<SplinePath<Scalar>> spline;
  Trajectory<Scalar> traj = Trajectory<Scalar>::of(s.trajectory, s.traj.cast<Scalar>());
  if (s.trajectory == TrajectoryKind::Spline) {
    const Result<std::shared_ptr<const PathSamples>> samples =
        load_timed_path(s.traj_file, s.path_speed_limit(), s.path_accel_limit());
    if (!samples.ok()) return samples.error();
    spline = std::make_unique<SplinePath<Scalar>>(*samples.value());
    traj = Trajectory<Scalar>::spline(spline->view(), s.traj.cast<Scalar>());
  }
  ClosedLoop<Scalar, Controller, Plant> loop(plant, controller, traj);
  // The true f of eq. (23) is only logged (where it applies): it is computed on the steps that make a row.
  const bool logging = (csv != nullptr || rows != nullptr) && Row::kLogsTrueF;
  // Sensors as a robot has them (sensors.hpp), only when an option asks for
  // them: the exact sensors take the loop's own step, bit for bit as before.
  std::unique_ptr<tools::SensorModel<Scalar>> sensors;
  if (const tools::SensorConfig sc = tools::sensor_config(s); !sc.exact())
    sensors = std::make_unique<tools::SensorModel<Scalar>>(sc);
  // Delays a robot has (sensors.hpp: --delay; ClosedLoop: --actuation-delay) and the compensator.
  if (s.actuation_delay > 0) loop.set_actuation_delay(static_cast<int>(s.actuation_delay));
  std::unique_ptr<DelayCompensator<Scalar>> comp;
  if (s.delay_compensated()) {
    DelayCompensationConfig<Scalar> dc;
    dc.measurement_delay = s.sensors.delay;
    dc.actuation_delay = static_cast<int>(s.actuation_delay);
    dc.dt = Scalar(s.dt);
    dc.robot = s.robot.equivalent_drive().cast<Scalar>();
    dc.mhat_ratio = Scalar(s.mhat_ratio);
    // The disturbance observer differentiates the measured wheel rates: 20 rad/s with exact ones,
    // 3 rad/s where encoders quantise them or noise is added (docs/MODEL.md 15: at 20 rad/s 4096
    // counts and 1 mm of pose noise made the compensated line 43 mm, against 7.5 mm at 3 rad/s).
    const bool noisy = s.sensors.encoder_counts > 0 || s.sensors.pose_sigma[0] > 0 || s.sensors.pose_sigma[1] > 0 ||
                       s.sensors.rate_sigma[0] > 0 || s.sensors.rate_sigma[1] > 0;
    if (noisy) dc.disturbance_bandwidth = Scalar(3);
    comp = std::make_unique<DelayCompensator<Scalar>>();
    if (const ConfigError e = comp->init(dc); e != ConfigError::None)
      return Error(std::string("--delay-compensation: ") + to_string(e));
    if (!comp->active()) comp.reset();  // nothing to compensate: the loop as without
  }
  const std::int64_t n = std::llround(s.duration / s.dt);
  ScenarioResult res;
  // The ok threshold: --settle-threshold M times the path's scale, or by
  // default kOkFraction of the path's size (metrics.hpp).
  res.ok_threshold = std::isnan(s.settle_threshold) ? ok_threshold(mean_target_speed(traj, s.duration))
                                                    : s.settle_threshold * s.traj.scale;
  res.torque_limit = s.torque_limit();
  MetricsAccumulator acc(s.dt, s.duration, res.ok_threshold);
  // What the physics says of the run (outcomes tipped and infeasible).
  Judge judge(s);
  if (csv) csv->header(csv_columns());
  // Rows are formatted on a helper thread when that pays (see RowPipeline),
  // else right here; the CSV bytes are the same either way.
  std::unique_ptr<tools::RowPipeline<Row>> pipeline;
  const bool alone = g_active_runs.load(std::memory_order_relaxed) == 1 && usable_cpus() >= 2;
  if (csv && tools::RowPipeline<Row>::worthwhile((n + s.log_every - 1) / s.log_every, alone)) {
    try {
      pipeline = std::make_unique<tools::RowPipeline<Row>>(*csv);
    } catch (const std::exception&) {  // no thread (or memory) to be had: format in the loop
      pipeline.reset();
    }
  }
  Row row;
  double slip_sum = 0;
  std::int64_t slip_n = 0;
  Eigen::Vector3d load_sum = Eigen::Vector3d::Zero();
  std::int64_t load_n = 0;
  const std::int64_t load_block = std::max<std::int64_t>(1, std::llround(0.01 / s.dt));
  const RobotParameters<double> drive = s.robot.equivalent_drive();  // a skid-steer robot: front and rear wheels
  const bool both_sides = drive.caster_front > 0 && drive.caster_back < 0;
  for (std::int64_t k = 0; k < n; ++k) {
    if (stop && stop()) {
      res.interrupted = true;
      break;
    }
    loop.set_log_true_f(logging && k % s.log_every == 0);
    const StepRecord<Scalar>* rp;
    if (comp) {  // the sensors, then the compensator's prediction; its target ahead by the actuation delay
      rp = &loop.step(
          [&](std::int64_t kk, Measurement<Scalar>& m) noexcept {
            if (sensors) (*sensors)(kk, m);
            comp->predict(m);
          },
          [&](std::int64_t, TrajectoryPoint<Scalar>& ref) noexcept { comp->ahead(ref); });
      comp->sent(rp->control.tau);
    } else {
      rp = sensors ? &loop.step([&](std::int64_t kk, Measurement<Scalar>& m) noexcept { (*sensors)(kk, m); })
                   : &loop.step();
    }
    const StepRecord<Scalar>& r = *rp;
    acc.add(r.t, r.e, r.control.tau, Vector2<Scalar>(r.ref.p - r.p_P), r.ref.pd);
    if (r.control.status.has(Fault::TorqueLimited)) ++judge.saturated_steps;
    judge.command(static_cast<double>(r.t), r.control.tau);
    res.max_abs_torque = std::max(res.max_abs_torque, static_cast<double>(r.control.tau.cwiseAbs().maxCoeff()));
    if (r.t >= Scalar(1)) {
      const double sr = std::fabs(static_cast<double>(r.slip_rate[0])),
                   sl = std::fabs(static_cast<double>(r.slip_rate[1]));
      res.max_slip_after_1s = std::max({res.max_slip_after_1s, sr, sl});
      slip_sum += 0.5 * (sr + sl);
      ++slip_n;
    }
    if constexpr (has_pitch<Plant>::value) {  // a 3-D plant: every contact at zero is the robot in the air
      if (r.normal_load.allFinite() && r.normal_load.maxCoeff() <= Scalar(0)) ++judge.airborne_steps;
    }
    if constexpr (has_normal_loads_v<Plant>) {
      // The least of 10 ms means after the first second (MuJoCo's contacts settle at the start and
      // their forces jump within a period; the friction plant's loads are smooth), of the wheels, and of the caster
      // where it is the only support on its side: with casters ahead and behind, a caster load
      // through zero is the hand-over from one to the other. NaN: not measured yet (MuJoCo, k = 0).
      if (r.normal_load.allFinite() && r.t >= Scalar(1)) {  // after the start, as the slip speeds
        load_sum += r.normal_load.template cast<double>();
        if (++load_n == load_block) {
          const Eigen::Vector3d mean = load_sum / double(load_n);
          const double lo = both_sides ? mean.head<2>().minCoeff() : mean.minCoeff();
          if (!(res.min_normal_load <= lo)) res.min_normal_load = lo;  // the first, then the least
          load_sum.setZero();
          load_n = 0;
        }
      }
    }
    res.faults_seen |= r.control.status.flags;
    if (r.control.status.degraded()) ++res.fault_steps;
    const double wn = static_cast<double>(r.weight_norm);
    if (wn > res.max_weight_norm) res.max_weight_norm = wn;
    res.final_weight_norm = wn;
    if (rows && k % s.log_every == 0) {  // the numbers of the CSV row, unformatted (row_sink.hpp)
      row.set(r);
      rows->row(row);
    }
    if (csv && k % s.log_every == 0) {
      if (pipeline) {
        pipeline->add(r);
      } else {
        row.set(r);
        row.write(*csv);
      }
    }
    ++res.steps;
    const StateVector<Scalar>& xn = loop.state();
    bool blown = !xn.allFinite() || !(r.e.norm() < Scalar(1e3)) || !(std::fabs(xn[state::kPhidotR]) < Scalar(1e4)) ||
                 !(std::fabs(xn[state::kPhidotL]) < Scalar(1e4));
    if constexpr (has_support_failure_v<Plant>) {
      if (loop.plant().failure() != SupportFailure::None) {  // the robot no longer stands: it tipped
        res.failure = to_string(loop.plant().failure());
        judge.support_failed = true;
        blown = true;
      }
    }
    if constexpr (has_pitch<Plant>::value) {  // the pitch at t_{k+1}, after the step
      const double signed_pitch = static_cast<double>(loop.plant().pitch());
      const double p = std::fabs(signed_pitch);
      if (!(res.max_abs_pitch >= p)) res.max_abs_pitch = p;  // the first, then the largest
      judge.pitch(signed_pitch);
    }
    judge.wheels(static_cast<double>(loop.time()), static_cast<double>(xn[state::kPhidotR]),
                 static_cast<double>(xn[state::kPhidotL]));
    if (blown) {
      res.diverged = true;
      res.diverged_at = static_cast<double>(loop.time());
      break;
    }
    res.max_wheel_speed =
        std::max(res.max_wheel_speed,
                 static_cast<double>(std::max(std::fabs(xn[state::kPhidotR]), std::fabs(xn[state::kPhidotL]))));
  }
  if (pipeline) pipeline->finish();  // every row is in the writer before we return
  res.mean_slip_after_1s = slip_n > 0 ? slip_sum / double(slip_n) : TrackingMetrics::kNa;
  if (slip_n == 0) res.max_slip_after_1s = TrackingMetrics::kNa;
  res.metrics = acc.result(res.diverged);
  res.saturated_time = static_cast<double>(judge.saturated_steps) * s.dt;
  if constexpr (has_pitch<Plant>::value) res.airborne_time = static_cast<double>(judge.airborne_steps) * s.dt;
  res.outcome = res.interrupted ? Outcome::Interrupted : judge.outcome(acc.outcome(res.diverged), res);
  return res;
}

// ---- the plants: one descriptor each, and the list run_loop picks from -------
// A descriptor names the plant (its --plant choice, as in registry.cpp's
// entry), makes it from a scenario, and gives the row type its loop logs
// (RowValues<Scalar, false>: no true f, which only the paper's plant has).

struct PaperPlantType {  // the paper's analytic plant with its prescribed slip (simulator.hpp)
  static constexpr const char* kName = "paper";
  template <class Scalar>
  static constexpr bool runs() {
    return true;
  }
  template <class Scalar>
  using Plant = SlippingSimulator<Scalar>;
  template <class Scalar>
  using Row = tools::RowValues<Scalar>;
  template <class Scalar>
  static Result<Plant<Scalar>> make(const Scenario& s) {
    SlippingSimulator<Scalar> plant = make_plant<Scalar>(s);
    // A batch's runs share the slips' and tau_d's phases (shared_exogenous.hpp): the same bits.
    if (SharedExogenous* share = SharedExogenous::current()) share->attach(plant, std::llround(s.duration / s.dt));
    return plant;
  }
};

struct FrictionPlantType {  // the friction-limited analytic plant (friction_plant.hpp), double only
  static constexpr const char* kName = "friction";
  template <class Scalar>
  static constexpr bool runs() {
    return std::is_same<Scalar, double>::value;
  }
  template <class Scalar>
  using Plant = FrictionPlant<double>;
  template <class Scalar>
  using Row = tools::RowValues<double, false>;
  template <class Scalar>
  static Result<Plant<Scalar>> make(const Scenario& s) {
    return make_friction_plant(s);
  }
};

#ifdef WMR_HAVE_MUJOCO
struct MujocoPlantType {  // the robot in MuJoCo (src/wmr/mujoco, docs/MUJOCO.md), double only
  static constexpr const char* kName = "mujoco";
  template <class Scalar>
  static constexpr bool runs() {
    return std::is_same<Scalar, double>::value;
  }
  template <class Scalar>
  using Plant = mujoco::MujocoPlant;
  template <class Scalar>
  using Row = tools::RowValues<double, false>;
  template <class Scalar>
  static Result<Plant<Scalar>> make(const Scenario& s) {
    return make_mujoco_plant(s);
  }
};
#endif

template <class... P>
struct PlantList {};

/// The plants this build can run (registry.cpp lists every plant, with those left out).
using Plants = PlantList<PaperPlantType, FrictionPlantType
#ifdef WMR_HAVE_MUJOCO
                         ,
                         MujocoPlantType
#endif
                         >;

template <class Scalar, class Controller, class P, class... Rest>
Result<ScenarioResult> run_on(const Scenario& s, const Controller& controller, io::CsvWriter* csv, tools::RowSink* rows,
                              StopFn stop, PlantList<P, Rest...>) {
  if (s.plant == P::kName) {
    if constexpr (P::template runs<Scalar>()) {
      const Result<typename P::template Plant<Scalar>> plant = P::template make<Scalar>(s);
      if (!plant.ok()) return plant.error();
      return run_loop_on<Scalar, Controller, typename P::template Plant<Scalar>, typename P::template Row<Scalar>>(
          s, controller, plant.value(), csv, rows, stop);
    } else {
      return Error(std::string("--plant ") + P::kName + " runs in double only");
    }
  }
  if constexpr (sizeof...(Rest) > 0)
    return run_on<Scalar>(s, controller, csv, rows, stop, PlantList<Rest...>{});
  else
    return Error("--plant " + s.plant + ": not in this build");
}

/// The loop of `controller` on the scenario's plant (s.plant), or why it cannot run.
template <class Scalar, class Controller>
Result<ScenarioResult> run_loop(const Scenario& s, const Controller& controller, io::CsvWriter* csv,
                                tools::RowSink* rows, StopFn stop) {
  return run_on<Scalar>(s, controller, csv, rows, stop, Plants{});
}

}  // namespace loop
}  // namespace tools
}  // namespace wmr
