#include "wmr/tools/scenario.hpp"

#include "wmr/tools/row_pipeline.hpp"
#include "wmr/tools/row_sink.hpp"
#include "wmr/tools/trace_rows.hpp"

#ifdef __linux__
#include <sched.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "wmr/asmc.hpp"
#include "wmr/closed_loop.hpp"
#include "wmr/backstepping.hpp"
#include "wmr/boundary_layer_smc.hpp"
#include "wmr/feedback_linearization.hpp"
#include "wmr/feedback_linearization_integral.hpp"
#include "wmr/friction_plant.hpp"
#include "wmr/io/csv_writer.hpp"
#include "wmr/motor.hpp"
#include "wmr/tools/path_file.hpp"
#include "wmr/tools/sensors.hpp"
#include "wmr/simulator.hpp"
#ifdef WMR_HAVE_MUJOCO
#include "wmr/mujoco/mujoco_plant.hpp"
#endif

namespace wmr {
namespace {

/// The scenario's disturbance torque tau_d (eq. 13).
template <class Scalar>
Disturbance<Scalar> make_disturbance(const Scenario& s) {
  Disturbance<Scalar> dist = Disturbance<Scalar>::none();
  if (s.disturbance != DisturbanceKind::None) {
    double k = s.disturbance_scale;
    if (s.disturbance == DisturbanceKind::PerKg) {  // the same push per kg, for the robot's size (m r)
      const RobotParameters<double> t1 = RobotParameters<double>::table1();
      k *= (s.robot.m_G + 2 * s.robot.m_W) * s.robot.r / ((t1.m_G + 2 * t1.m_W) * t1.r);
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
  const MotorLimits<Scalar> motor = MotorLimits<double>{s.motor_stall_torque, s.motor_no_load_speed}.cast<Scalar>();
  return SlippingSimulator<Scalar>(
      SlippingWmr<Scalar>(s.robot.cast<Scalar>(), slip, make_disturbance<Scalar>(s), motor), Scalar(s.dt),
      start_state<Scalar>(s));
}

/// The scenario's robot on the friction-limited plant (friction_plant.hpp):
/// no prescribed slip, the floor's friction with its low-friction band, the
/// same tau_d and motors.
FrictionPlant<double> make_friction_plant(const Scenario& s) {
  FrictionPlantConfig<double> c;
  c.robot = s.robot;
  c.floor.floor_friction = s.floor_friction;
  c.floor.patch_friction = s.patch_friction;
  patch_band(s, c.floor.patch_x0, c.floor.patch_x1);
  c.dt = s.dt;
  c.disturbance = make_disturbance<double>(s);
  c.motor = MotorLimits<double>{s.motor_stall_torque, s.motor_no_load_speed};
  if (const ConfigError e = c.check(); e != ConfigError::None)
    throw std::runtime_error(std::string("--plant friction: ") + to_string(e));
  return FrictionPlant<double>(c, start_state<double>(s));
}

#ifdef WMR_HAVE_MUJOCO
/// The scenario's robot in MuJoCo (docs/MUJOCO.md): no prescribed slip, the
/// floor's friction with its low-friction band, the same tau_d and motors.
mujoco::MujocoPlant make_mujoco_plant(const Scenario& s) {
  mujoco::MujocoPlant::Config c;
  c.world.robot = s.robot;
  c.world.floor_friction = s.floor_friction;
  c.world.patch_friction = s.patch_friction;
  patch_band(s, c.world.patch_x0, c.world.patch_x1);
  c.world.timestep = s.mujoco_timestep;
  c.dt = s.dt;
  c.disturbance = make_disturbance<double>(s);
  c.motor = MotorLimits<double>{s.motor_stall_torque, s.motor_no_load_speed};
  return mujoco::MujocoPlant(c, start_state<double>(s));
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

template <class Scalar>
void fill_tracking(const Scenario& s, TrackingConfig<Scalar>& t) {
  t.Lambda << Scalar(s.Lambda[0]), Scalar(s.Lambda[1]);
  t.zeta_dot_source = s.zeta_dot;
}

/// Traction and tipping control from the robot's geometry (traction.hpp), when the scenario has it on.
template <class Scalar>
TractionConfig<Scalar> traction_config(const Scenario& s) {
  if (!s.traction_on()) return TractionConfig<Scalar>{};
  return TractionConfig<Scalar>::from_robot(s.robot.cast<Scalar>(), Scalar(s.dt));
}

/// CPUs this process may run on (its affinity mask on Linux: `taskset -c 0`
/// gives 1), else what the standard library reports.
unsigned usable_cpus() noexcept {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return static_cast<unsigned>(CPU_COUNT(&set));
#endif
  return std::thread::hardware_concurrency();
}

/// Scenarios running in this process now: the CSV helper thread is used only
/// by a run that has the process to itself (batch runs already fill the cores).
std::atomic<int> g_active_runs{0};

struct ActiveRun {
  ActiveRun() noexcept { g_active_runs.fetch_add(1, std::memory_order_relaxed); }
  ~ActiveRun() { g_active_runs.fetch_sub(1, std::memory_order_relaxed); }
  ActiveRun(const ActiveRun&) = delete;
  ActiveRun& operator=(const ActiveRun&) = delete;
};

template <class Scalar, class Controller, class Plant, class Row>
ScenarioResult run_loop_on(const Scenario& s, const Controller& controller, const Plant& plant, io::CsvWriter* csv,
                           tools::RowSink* rows, StopFn stop) {
  // A user's path: its spline in this arithmetic, alive for the whole run.
  std::unique_ptr<SplinePath<Scalar>> spline;
  Trajectory<Scalar> traj = Trajectory<Scalar>::of(s.trajectory, s.traj.cast<Scalar>());
  if (s.trajectory == TrajectoryKind::Spline) {
    const Result<std::shared_ptr<const PathSamples>> samples = load_path_cached(s.traj_file);
    if (!samples.ok()) throw std::runtime_error(samples.error().message());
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
  const std::int64_t n = std::llround(s.duration / s.dt);
  MetricsAccumulator acc(s.dt, s.duration, s.settle_threshold * s.traj.scale);
  ScenarioResult res;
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
  const bool both_sides = s.robot.caster_front > 0 && s.robot.caster_back < 0;
  for (std::int64_t k = 0; k < n; ++k) {
    if (stop && stop()) {
      res.interrupted = true;
      break;
    }
    loop.set_log_true_f(logging && k % s.log_every == 0);
    const StepRecord<Scalar>& r =
        sensors ? loop.step([&](std::int64_t kk, Measurement<Scalar>& m) noexcept { (*sensors)(kk, m); }) : loop.step();
    acc.add(r.t, r.e, r.control.tau);
    res.max_abs_torque = std::max(res.max_abs_torque, static_cast<double>(r.control.tau.cwiseAbs().maxCoeff()));
    if (r.t >= Scalar(1)) {
      const double sr = std::fabs(static_cast<double>(r.slip_rate[0])),
                   sl = std::fabs(static_cast<double>(r.slip_rate[1]));
      res.max_slip_after_1s = std::max({res.max_slip_after_1s, sr, sl});
      slip_sum += 0.5 * (sr + sl);
      ++slip_n;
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
        blown = true;
      }
    }
    if constexpr (has_pitch<Plant>::value) {  // the pitch at t_{k+1}, after the step
      const double p = std::fabs(static_cast<double>(loop.plant().pitch()));
      if (!(res.max_abs_pitch >= p)) res.max_abs_pitch = p;  // the first, then the largest
    }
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
  res.outcome = res.interrupted ? Outcome::Interrupted : acc.outcome(res.diverged);
  return res;
}

/// The loop on the scenario's plant: the paper's (any scalar) or MuJoCo's (double).
template <class Scalar, class Controller>
ScenarioResult run_loop(const Scenario& s, const Controller& controller, io::CsvWriter* csv, tools::RowSink* rows,
                        StopFn stop) {
  if constexpr (std::is_same<Scalar, double>::value) {
    if (s.plant == PlantKind::Friction)
      return run_loop_on<double, Controller, FrictionPlant<double>, tools::RowValues<double, false>>(
          s, controller, make_friction_plant(s), csv, rows, stop);
#ifdef WMR_HAVE_MUJOCO
    if (s.plant == PlantKind::Mujoco)
      return run_loop_on<double, Controller, mujoco::MujocoPlant, tools::RowValues<double, false>>(
          s, controller, make_mujoco_plant(s), csv, rows, stop);
#endif
  }
  if (s.plant == PlantKind::Mujoco) throw std::runtime_error("--plant mujoco: this build has no MuJoCo");
  if (s.plant != PlantKind::Paper) throw std::runtime_error("--plant friction runs in double only");
  return run_loop_on<Scalar, Controller, SlippingSimulator<Scalar>, tools::RowValues<Scalar>>(
      s, controller, make_plant<Scalar>(s), csv, rows, stop);
}

template <class Scalar, int PN>
ScenarioResult run_asmc(const Scenario& s, io::CsvWriter* csv, tools::RowSink* rows, StopFn stop) {
  AsmcConfig<Scalar> c = AsmcConfig<Scalar>::from_robot(s.robot.cast<Scalar>(), Scalar(s.C), Scalar(s.mhat_ratio));
  fill_tracking(s, c.tracking);
  c.K << Scalar(s.K[0]), Scalar(s.K[1]);
  c.Gamma = Scalar(s.Gamma);
  c.sigma = Scalar(s.sigma);
  c.dt = Scalar(s.dt);
  c.init = s.init;
  c.seed = s.seed;
  c.tau_max = Scalar(s.tau_max);
  c.recovery.enabled = s.controller != ControllerKind::AsmcPaper;
  c.wavelets = s.controller != ControllerKind::AsmcLinear;
  c.traction = traction_config<Scalar>(s);
  for (int i = 0; i < 4; ++i) c.input_scale[i] = Scalar(s.input_scale[i]);
  return run_loop<Scalar>(s, Asmc<Scalar, PN>(c), csv, rows, stop);
}

template <class Scalar>
ScenarioResult run_scalar(const Scenario& s, io::CsvWriter* csv, tools::RowSink* rows, StopFn stop) {
  const Vector2<Scalar> K(Scalar(s.K[0]), Scalar(s.K[1]));
  // What every baseline takes from the scenario: robot, look-ahead, Mhat, Lambda, torque limit, period.
  auto base = [&s](auto tag) {
    auto c = decltype(tag)::from_robot(s.robot.cast<Scalar>(), Scalar(s.C), Scalar(s.mhat_ratio));
    fill_tracking(s, c.tracking);
    c.tau_max = Scalar(s.tau_max);
    c.dt = Scalar(s.dt);
    c.traction = traction_config<Scalar>(s);
    return c;
  };
  switch (s.controller) {
    case ControllerKind::FeedbackLinearization: {
      auto c = base(FeedbackLinearizationConfig<Scalar>{});
      c.K = K;
      return run_loop<Scalar>(s, FeedbackLinearization<Scalar>(c), csv, rows, stop);
    }
    case ControllerKind::FeedbackLinearizationIntegral: {
      auto c = base(FeedbackLinearizationIntegralConfig<Scalar>{});
      c.K = K;
      c.K_I = K.cwiseProduct(K) * Scalar(2.0 / 9.0);  // poles -K/3, -2K/3 of s: the paper's K = 6 gives K_I = 8
      return run_loop<Scalar>(s, FeedbackLinearizationIntegral<Scalar>(c), csv, rows, stop);
    }
    case ControllerKind::BoundaryLayerSmc: {
      auto c = base(BoundaryLayerSmcConfig<Scalar>{});
      c.K = K;
      return run_loop<Scalar>(s, BoundaryLayerSmc<Scalar>(c), csv, rows, stop);
    }
    case ControllerKind::Backstepping:  // Kanayama gains and the wheel loop are its own (backstepping.hpp): no K
      return run_loop<Scalar>(s, Backstepping<Scalar>(base(BacksteppingConfig<Scalar>{})), csv, rows, stop);
    case ControllerKind::Asmc:
    case ControllerKind::AsmcPaper:
    case ControllerKind::AsmcLinear: break;
  }
  switch (s.product_nodes) {
    case 2: return run_asmc<Scalar, 2>(s, csv, rows, stop);
    case 4: return run_asmc<Scalar, 4>(s, csv, rows, stop);
    case 8: return run_asmc<Scalar, 8>(s, csv, rows, stop);
    case 16: return run_asmc<Scalar, 16>(s, csv, rows, stop);
    default: return run_asmc<Scalar, 1>(s, csv, rows, stop);
  }
}

}  // namespace

const char* to_string(TrajectoryKind k) {
  switch (k) {
    case TrajectoryKind::Line: return "line";
    case TrajectoryKind::Circle: return "circle";
    case TrajectoryKind::FigureEight: return "figure8";
    case TrajectoryKind::Spline: return "file";
  }
  return "?";
}

namespace {
struct ControllerName {
  ControllerKind kind;
  const char* name;
};
constexpr ControllerName kControllerNames[] = {
    {ControllerKind::Asmc, "asmc"},
    {ControllerKind::FeedbackLinearization, "fl"},
    {ControllerKind::AsmcPaper, "asmc-paper"},
    {ControllerKind::AsmcLinear, "asmc-linear"},
    {ControllerKind::FeedbackLinearizationIntegral, "fl-i"},
    {ControllerKind::Backstepping, "backstepping"},
    {ControllerKind::BoundaryLayerSmc, "smc"},
};
}  // namespace

const char* to_string(ControllerKind k) {
  for (const ControllerName& c : kControllerNames)
    if (c.kind == k) return c.name;
  return "?";
}

bool controller_from_string(const std::string& name, ControllerKind& k) {
  for (const ControllerName& c : kControllerNames)
    if (name == c.name) {
      k = c.kind;
      return true;
    }
  return false;
}

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> cols = {
      "t",      "x_D",         "y_D",         "x_P",         "y_P",         "x_M",
      "y_M",    "theta",       "e1",          "e2",          "s1",          "s2",
      "tau_R",  "tau_L",       "phidot_R",    "phidot_L",    "gamma_R",     "gamma_L",
      "eta",    "fhat1",       "fhat2",       "f1",          "f2",          "w_norm",
      "status", "tau_R_wheel", "tau_L_wheel", "slip_rate_R", "slip_rate_L", "slip_rate_lat",
      "load_R", "load_L",      "load_caster"};
  return cols;
}

bool have_mujoco() noexcept {
#ifdef WMR_HAVE_MUJOCO
  return true;
#else
  return false;
#endif
}

void patch_band(const Scenario& s, double& x0, double& x1) {
  if (std::isfinite(s.patch_x[0]) && std::isfinite(s.patch_x[1])) {
    x0 = s.patch_x[0];
    x1 = s.patch_x[1];
    return;
  }
  std::unique_ptr<SplinePath<double>> spline;
  Trajectory<double> traj = Trajectory<double>::of(s.trajectory, s.traj);
  if (s.trajectory == TrajectoryKind::Spline) {
    const Result<std::shared_ptr<const PathSamples>> samples = load_path_cached(s.traj_file);
    if (!samples.ok()) throw std::runtime_error(samples.error().message());
    spline = std::make_unique<SplinePath<double>>(*samples.value());
    traj = Trajectory<double>::spline(spline->view(), s.traj);
  }
  const double a = traj(10.0).p[0], b = traj(12.0).p[0];
  x0 = std::min(a, b);
  x1 = std::max(a, b);
  if (x1 - x0 < 0.2) {
    const double mid = 0.5 * (x0 + x1);
    x0 = mid - 0.1;
    x1 = mid + 0.1;
  }
}

ScenarioResult run_scenario(const Scenario& s, io::CsvWriter* csv, StopFn stop) {
  const ActiveRun active;
  tools::RowSink* const rows = nullptr;
  return s.scalar == ScalarKind::Float ? run_scalar<float>(s, csv, rows, stop) : run_scalar<double>(s, csv, rows, stop);
}

ScenarioResult run_scenario(const Scenario& s, tools::RowSink& sink, StopFn stop) {
  const ActiveRun active;
  io::CsvWriter* const csv = nullptr;
  tools::RowSink* const rows = &sink;
  return s.scalar == ScalarKind::Float ? run_scalar<float>(s, csv, rows, stop) : run_scalar<double>(s, csv, rows, stop);
}

}  // namespace wmr
