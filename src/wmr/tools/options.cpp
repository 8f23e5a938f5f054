// The scenario option table (see options.hpp). The ranges are physical
// sanity bounds, generous enough for every study here and tight enough that a
// value which would make the model meaningless (a gain of 1e308, a torque
// limit of 1e-300) is refused with the option's name instead of diverging at
// the first step; docs/CLI.md lists them (generated from this table).
#include "wmr/tools/options.hpp"

#include "wmr/io/number_read.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <system_error>
#include <utility>

#include "wmr/tools/declared_fields.hpp"
#include "wmr/tools/registry.hpp"
#include "wmr/tools/sensors.hpp"
#include "wmr/tools/sim_cli.hpp"
#include "wmr/tracking.hpp"

namespace wmr {
namespace options {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxArity = static_cast<int>(std::tuple_size<decltype(Value::num)>::value);  ///< numbers a Value holds

Value num1(double x) {
  Value v;
  v.num[0] = x;
  v.n = 1;
  return v;
}
Value text(const char* t) {
  Value v;
  v.text = t;
  return v;
}
Value vec2(const Vector2<double>& x) {
  Value v = num1(x[0]);
  v.num[1] = x[1];
  v.n = 2;
  return v;
}
/// Component i of a value (one component given: it sets all).
double comp(const Value& v, int i) { return v.n > i ? v.num[static_cast<std::size_t>(i)] : v.num[0]; }

std::vector<long long> product_nodes_allowed() {
  std::vector<long long> a;
  for (int p : kSupportedProductNodes) a.push_back(p);
  return a;
}

const double kZeta1Floor = TrackingConfig<double>{}.zeta1_floor;

/// --controller's help: each registered controller's name and line (registry.cpp).
const char* controller_help() {
  static const std::string h = [] {
    std::string t = "the controller: ";
    const std::vector<tools::ControllerEntry>& c = tools::controllers();
    for (std::size_t i = 0; i < c.size(); ++i)
      t += std::string(i ? (i + 1 == c.size() ? " or " : ", ") : "") + c[i].name + " (" + c[i].help + ")";
    return t;
  }();
  return h.c_str();
}

/// A law gain's value in its slot of Scenario::gains (one setter and getter per slot: the rows hold plain functions).
/// A vector gain's components from one value (all alike) or one each.
template <std::size_t Slot>
void set_law_gain(Scenario& s, const Value& v) {
  const int n = tools::law_gains()[Slot].size;
  for (int k = 0; k < n; ++k) s.gains.value[Slot][k] = comp(v, k);
}
template <std::size_t Slot>
Value get_law_gain(const Scenario& s) {
  Value v = num1(s.gains.value[Slot][0]);
  v.n = tools::law_gains()[Slot].size;
  for (int k = 1; k < v.n; ++k) v.num[static_cast<std::size_t>(k)] = s.gains.value[Slot][k];
  return v;
}
template <std::size_t... I>
constexpr auto law_gain_setters(std::index_sequence<I...>) {
  return std::array<void (*)(Scenario&, const Value&), sizeof...(I)>{&set_law_gain<I>...};
}
template <std::size_t... I>
constexpr auto law_gain_getters(std::index_sequence<I...>) {
  return std::array<Value (*)(const Scenario&), sizeof...(I)>{&get_law_gain<I>...};
}

/// The law gains whose rows keep the place they had when each was a hand-written row (0.9):
/// the table's order is the summary's columns and a random sample's draws
/// (tests/tools/test_registry.cpp checks each is still declared). These between
/// --gain-ki and --path-speed; the paper's (kPaperGainsInPlace) among the first rows.
constexpr const char* kLawGainsInPlace[] = {"kanayama-kx", "kanayama-ky", "kanayama-ktheta", "wheel-kp",  "wheel-ki",
                                            "smc-eta",     "smc-phi",     "pursuit-kv",      "pursuit-kb"};
constexpr const char* kPaperGainsInPlace[] = {"gain-k", "lambda", "gamma", "sigma", "input-scale"};

bool placed_by_hand(std::string_view name) {
  const auto in = [name](const auto& list) {
    return std::find_if(std::begin(list), std::end(list), [name](const char* n) { return name == n; }) !=
           std::end(list);
  };
  return in(kLawGainsInPlace) || in(kPaperGainsInPlace);
}

/// The option row of the law gain `name` (tools::law_gains()): from its declaration (field.hpp).
Option law_gain_row(const char* name) {
  static constexpr auto kSet = law_gain_setters(std::make_index_sequence<LawGains::kMax>{});
  static constexpr auto kGet = law_gain_getters(std::make_index_sequence<LawGains::kMax>{});
  const int found = tools::law_gain_slot(name);
  if (found < 0) {  // a gain of kLawGainsInPlace no law declares any more: a programming error every test meets
    std::fprintf(stderr, "wmr: no registered law declares the gain %s (options.cpp, kLawGainsInPlace)\n", name);
    std::abort();
  }
  const std::size_t slot = static_cast<std::size_t>(found);
  const tools::LawGain& g = tools::law_gains()[slot];
  Option o{g.spec.name,
           g.spec.metavar,
           g.help.c_str(),
           Kind::Real,
           g.size,
           {},
           {g.spec.lo, g.spec.hi, g.spec.lo_open, false, g.spec.inf_means != nullptr},
           {},
           true,
           kSet[slot],
           kGet[slot]};
  o.tune = {g.spec.typical_lo, g.spec.typical_hi, g.spec.typical_log};
  return o;
}

/// "friction, mujoco: ": the plants whose slip comes from friction (the registry's
/// traits), which read the floor's options.
std::string friction_plants() {
  std::string u;
  for (const tools::PlantEntry& p : tools::plants())
    if (p.traits.friction_slip) u += (u.empty() ? "" : ", ") + std::string(p.name);
  return u + ": ";
}

/// A component's declared field I (visit_fields, field.hpp) of the Scenario member `Member`
/// (one setter and getter per field: the rows hold plain functions).
template <class Config, Config Scenario::*Member, std::size_t I>
void set_component_field(Scenario& s, const Value& v) {
  std::size_t i = 0;
  Config::visit_fields(s.*Member, [&](auto& field, const FieldSpec& spec) {
    if (i++ != I) return;
    double x[kMaxArity] = {};
    for (int k = 0; k < spec.arity && k < kMaxArity; ++k) x[k] = comp(v, k);
    assign_declared(field, spec, x);
  });
}
template <class Config, Config Scenario::*Member, std::size_t I>
Value get_component_field(const Scenario& s) {
  std::size_t i = 0;
  Value x = num1(0);
  Config::visit_fields(s.*Member, [&](const auto& field, const FieldSpec& spec) {
    if (i++ != I) return;
    x.n = spec.arity;
    for (int k = 0; k < spec.arity && k < kMaxArity; ++k) x.num[static_cast<std::size_t>(k)] = field_value(field, k);
  });
  return x;
}

/// The option row of a component's declared field I, from its declaration (field.hpp):
/// name, metavar, help with unit, range and note, the range, the tuning interval; the
/// default is what Scenario{} holds (the component's own).
template <class Config, Config Scenario::*Member, std::size_t I>
Option component_row(const std::string& users = "") {
  static std::string help;  // one call per row (make_table, once)
  const Config defaults{};
  Option o{};
  std::size_t i = 0;
  Config::visit_fields(defaults, [&](const auto&, const FieldSpec& spec) {
    if (i++ != I) return;
    if (spec.arity > kMaxArity) {  // a programming error every test meets
      std::fprintf(stderr, "wmr: the field %s takes %d numbers, more than an option holds\n", spec.name, spec.arity);
      std::abort();
    }
    help = tools::declared_help(users, spec, spec.arity);
    o = Option{spec.name,
               spec.metavar,
               help.c_str(),
               spec.integer ? Kind::Count : Kind::Real,
               spec.arity,
               {},
               {spec.lo, spec.hi, spec.lo_open, false, spec.inf_means != nullptr},
               {},
               true,
               &set_component_field<Config, Member, I>,
               &get_component_field<Config, Member, I>};
    o.tune = {spec.typical_lo, spec.typical_hi, spec.typical_log};
  });
  if (!o.name) {  // fewer fields than I: a programming error every test meets
    std::fprintf(stderr, "wmr: a component declares no field %zu (options.cpp, component_row)\n", I);
    std::abort();
  }
  return o;
}

std::vector<Option> rows_before_law_gains() {
  // name, metavar, help, kind, arity, choices, range {lo, hi, lo_open, hi_open, inf_ok}, allowed, batch axis, set, get
  return {
      {"traj",
       "NAME",
       "target trajectory: line (Example 1), circle (Example 2), figure8, or file:PATH.csv (columns t,x,y: "
       "a natural cubic spline through the samples)",
       Kind::Choice,
       1,
       {"line", "circle", "figure8"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) {
         if (v.text.rfind("file:", 0) == 0) {
           s.trajectory = TrajectoryKind::Spline;
           s.traj_file = v.text.substr(5);
           return;
         }
         s.trajectory = v.text == "line"      ? TrajectoryKind::Line
                        : v.text == "figure8" ? TrajectoryKind::FigureEight
                                              : TrajectoryKind::Circle;
       },
       [](const Scenario& s) {
         return s.trajectory == TrajectoryKind::Spline ? text(("file:" + s.traj_file).c_str())
                                                       : text(to_string(s.trajectory));
       },
       "file:"},
      {"controller",
       "NAME",
       controller_help(),
       Kind::Choice,
       1,
       tools::controller_names(),
       {},
       {},
       true,
       [](Scenario& s, const Value& v) { s.controller = v.text; },  // one of the choices: check() ran
       [](const Scenario& s) { return text(s.controller.c_str()); }},
      {"slip",
       "NAME",
       "wheel slip profile: paper (Section 4) or none",
       Kind::Choice,
       1,
       {"paper", "none"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) {
         s.slip = v.text == "paper";
         s.slip_given = true;
       },
       [](const Scenario& s) {
         // The MuJoCo plant has no prescribed slip: written as none unless given.
         const bool on = s.slip && (!tools::plant_traits(s.plant).friction_slip || s.slip_given);
         return text(on ? "paper" : "none");
       }},
      {"slip-scale",
       "S",
       "multiply the slip profile by S (0 to 100)",
       Kind::Real,
       1,
       {},
       {0, 100},
       {},
       true,
       [](Scenario& s, const Value& v) { s.slip_scale = v.num[0]; },
       [](const Scenario& s) { return num1(s.slip_scale); }},
      {"disturbance",
       "NAME",
       "disturbance torque: paper ([3+sin(0.5t), 2.5+cos(0.4t)] N m), none, or per-kg (the paper's as the push it "
       "gives "
       "Table 1's robot: times m r / (m r of Table 1))",
       Kind::Choice,
       1,
       {"paper", "none", "per-kg"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) {
         s.disturbance = v.text == "none"     ? DisturbanceKind::None
                         : v.text == "per-kg" ? DisturbanceKind::PerKg
                                              : DisturbanceKind::Paper;
       },
       [](const Scenario& s) {
         return text(s.disturbance == DisturbanceKind::None    ? "none"
                     : s.disturbance == DisturbanceKind::PerKg ? "per-kg"
                                                               : "paper");
       }},
      {"mhat-ratio",
       "R",
       "the controller's mass matrix estimate Mhat = R M (0.01 <= R <= 100: the model within a factor 100 of "
       "the robot; below, the controller asks next to no torque)",
       Kind::Real,
       1,
       {},
       {0.01, 100},
       {},
       true,
       [](Scenario& s, const Value& v) { s.mhat_ratio = v.num[0]; },
       [](const Scenario& s) { return num1(s.mhat_ratio); }},
      {"init",
       "NAME",
       "initial SRWNN weights: zero-output or paper (every weight U[0,1]; known to diverge)",
       Kind::Choice,
       1,
       {"zero-output", "paper"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) { s.init = v.text == "paper" ? WeightInit::Paper : WeightInit::ZeroOutput; },
       [](const Scenario& s) { return text(s.init == WeightInit::Paper ? "paper" : "zero-output"); }},
      {"zeta-dot",
       "NAME",
       "zeta_dot from the measured pose rate (pose-rate) or from encoders only",
       Kind::Choice,
       1,
       {"pose-rate", "encoders"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) {
         s.zeta_dot = v.text == "encoders" ? ZetaDotSource::Encoders : ZetaDotSource::PoseRate;
       },
       [](const Scenario& s) { return text(s.zeta_dot == ZetaDotSource::Encoders ? "encoders" : "pose-rate"); }},
      law_gain_row("gain-k"),  // the paper's gains: declared (tracking.hpp, asmc.hpp), generated in place
      law_gain_row("lambda"),
      law_gain_row("gamma"),
      law_gain_row("sigma"),
      {"product-nodes",
       "N",
       "SRWNN product nodes N_v",
       Kind::Count,
       1,
       {},
       {1, 16},
       product_nodes_allowed(),
       true,
       [](Scenario& s, const Value& v) { s.product_nodes = static_cast<int>(v.num[0]); },
       [](const Scenario& s) { return num1(s.product_nodes); }},
      law_gain_row("input-scale"),
      {"tau-max",
       "N_M",
       "torque limit |tau_i| <= tau-max of the controller, with anti-windup (N m, 1e-3 to 1e6, inf: none, or "
       "auto: the robot's, the least of the motors' stall torque, what a wheel carries at mu 0.8 and each wheel's "
       "share of the tipping limit, under the motors' torque-speed line where they are known; none for asmc-paper: "
       "docs/MODEL.md 14)",
       Kind::Real,
       1,
       {},
       {1e-3, 1e6, false, false, true, true},
       {},
       true,
       [](Scenario& s, const Value& v) { s.tau_max = v.num[0]; },
       [](const Scenario& s) { return num1(s.tau_max); }},
      {"lookahead",
       "C",
       "distance C of the tracked point P ahead of the axle (m; above the 0.05 m floor of |zeta1|, at most 100)",
       Kind::Real,
       1,
       {},
       {kZeta1Floor, 100, true},
       {},
       true,
       [](Scenario& s, const Value& v) { s.C = v.num[0]; },
       [](const Scenario& s) { return num1(s.C); }},
      {"duration",
       "SECONDS",
       "simulated time (s, at most 1e7)",
       Kind::Real,
       1,
       {},
       {0, 1e7, true},
       {},
       true,
       [](Scenario& s, const Value& v) { s.duration = v.num[0]; },
       [](const Scenario& s) { return num1(s.duration); }},
      {"scalar",
       "NAME",
       "arithmetic of the core: double or float",
       Kind::Choice,
       1,
       {"double", "float"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) { s.scalar = v.text == "float" ? ScalarKind::Float : ScalarKind::Double; },
       [](const Scenario& s) { return text(s.scalar == ScalarKind::Float ? "float" : "double"); }},
      {"seed",
       "SEED",
       "seed of the initial weights (0 to 2^64-1)",
       Kind::Seed,
       1,
       {},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) { s.seed = v.seed; },
       [](const Scenario& s) {
         Value v;
         v.seed = s.seed;
         return v;
       }},
      {"log-every",
       "N",
       "write one CSV row every N control steps (1 to 1e9)",
       Kind::Count,
       1,
       {},
       {1, 1e9},
       {},
       false,
       [](Scenario& s, const Value& v) { s.log_every = static_cast<long long>(v.num[0]); },
       [](const Scenario& s) { return num1(static_cast<double>(s.log_every)); }},
      {"robot",
       "URDF",
       "robot description (URDF), or - for standard input (xacro robot.urdf.xacro | wmr_sim --robot -; a pipe, "
       "FIFO or <(...) too, read once, at most 16 MiB); default: the project's data/wmr.urdf (Table 1); "
       "wmr_batch: a list, one axis over robots (each scenario fitted to its robot)",
       Kind::Path,
       1,
       {},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) { s.robot_file = v.text; },
       [](const Scenario& s) {
         Value v;
         v.text = s.robot_file;
         return v;
       }},
      // Rows below were added after the first release: appended, so that they
      // never move a sample's draws or an old plan's scenario indices.
      // The path's parameters: declared by TrajectoryParams (trajectory.hpp).
      component_row<TrajectoryParams<double>, &Scenario::traj, 0>(),
      component_row<TrajectoryParams<double>, &Scenario::traj, 1>(),
      component_row<TrajectoryParams<double>, &Scenario::traj, 2>(),
      component_row<TrajectoryParams<double>, &Scenario::traj, 3>(),
      component_row<TrajectoryParams<double>, &Scenario::traj, 4>(),
      component_row<TrajectoryParams<double>, &Scenario::traj, 5>(),
      component_row<TrajectoryParams<double>, &Scenario::traj, 6>(),
      component_row<TrajectoryParams<double>, &Scenario::traj, 7>(),
      component_row<TrajectoryParams<double>, &Scenario::traj, 8>(),
      component_row<TrajectoryParams<double>, &Scenario::traj, 9>(),
      {"start-x",
       "X",
       "the robot's start position x_M (m)",
       Kind::Real,
       1,
       {},
       {-1e4, 1e4},
       {},
       true,
       [](Scenario& s, const Value& v) { s.start[0] = v.num[0]; },
       [](const Scenario& s) { return num1(s.start[0]); }},
      {"start-y",
       "Y",
       "the robot's start position y_M (m)",
       Kind::Real,
       1,
       {},
       {-1e4, 1e4},
       {},
       true,
       [](Scenario& s, const Value& v) { s.start[1] = v.num[0]; },
       [](const Scenario& s) { return num1(s.start[1]); }},
      {"start-theta",
       "THETA",
       "the robot's start heading (rad, -1000 to 1000)",
       Kind::Real,
       1,
       {},
       {-1e3, 1e3},
       {},
       true,
       [](Scenario& s, const Value& v) { s.start[2] = v.num[0]; },
       [](const Scenario& s) { return num1(s.start[2]); }},
      {"wheel-radius",
       "R",
       "the wheel radius r (m, at most 10), for a URDF whose wheels are meshes; 0: the URDF's",
       Kind::Real,
       1,
       {},
       {0, 10},
       {},
       false,
       [](Scenario& s, const Value& v) { s.wheel_radius = v.num[0]; },
       [](const Scenario& s) { return num1(s.wheel_radius); }},
      // The drive motors: declared by MotorLimits (motor.hpp).
      component_row<MotorLimits<double>, &Scenario::motor, 0>(),
      component_row<MotorLimits<double>, &Scenario::motor, 1>(),
      {"fit-robot",
       "MODE",
       "auto: a robot other than Table 1's gets the paper's scenario scaled to its size, speed and motors "
       "(docs/USAGE.md, \"Any robot\"); off: the paper's scenario unscaled",
       Kind::Choice,
       1,
       {"auto", "off"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) { s.fit_robot = v.text == "off" ? FitRobot::Off : FitRobot::Auto; },
       [](const Scenario& s) { return text(s.fit_robot == FitRobot::Off ? "off" : "auto"); }},
      {"settle-threshold",
       "M",
       "a run is ok (settled) when |e| stays below M times --traj-scale from at least 5 s before the end on "
       "(m, 1e-6 to 1e3), or auto: 2% of the path's size, the distance the target covers in 5 s at its mean speed "
       "(at least 5 mm; docs/USAGE.md, \"Metrics and outcomes\")",
       Kind::Real,
       1,
       {},
       {1e-6, 1e3, false, false, false, true},
       {},
       true,
       [](Scenario& s, const Value& v) { s.settle_threshold = v.num[0]; },
       [](const Scenario& s) { return num1(s.settle_threshold); }},
      {"disturbance-scale",
       "K",
       "the disturbance torque times K (0 to 1000)",
       Kind::Real,
       1,
       {},
       {0, 1e3},
       {},
       true,
       [](Scenario& s, const Value& v) { s.disturbance_scale = v.num[0]; },
       [](const Scenario& s) { return num1(s.disturbance_scale); }},
      // Sensors as a robot has them (src/wmr/tools/sensors.hpp); every default
      // is the exact sensor of the paper's simulation, bit for bit.
      // The sensors: declared by SensorNoise (sensor_noise.hpp).
      component_row<tools::SensorNoise, &Scenario::sensors, 0>(),
      component_row<tools::SensorNoise, &Scenario::sensors, 1>(),
      {"pose-rate",
       "NAME",
       "the controller's pose rate: measured (the plant's exact rate, plus --rate-noise), estimated (the "
       "library's PoseRateEstimator on the sensed pose, the encoders' rate as its known input) or pose-only (the "
       "estimator on the pose alone)",
       Kind::Choice,
       1,
       {"measured", "estimated", "pose-only"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) {
         s.pose_rate = v.text == "estimated"   ? PoseRateSource::Estimated
                       : v.text == "pose-only" ? PoseRateSource::EstimatedPoseOnly
                                               : PoseRateSource::Measured;
       },
       [](const Scenario& s) {
         return text(s.pose_rate == PoseRateSource::Estimated           ? "estimated"
                     : s.pose_rate == PoseRateSource::EstimatedPoseOnly ? "pose-only"
                                                                        : "measured");
       }},
      component_row<tools::SensorNoise, &Scenario::sensors, 2>(),
      component_row<tools::SensorNoise, &Scenario::sensors, 3>(),
      {"actuation-delay",
       "N",
       "actuation delay: a torque acts N control periods after the controller sends it (0 to 1000; zero torque "
       "before the first arrives)",
       Kind::Count,
       1,
       {},
       {0, static_cast<double>(tools::kMaxDelay)},
       {},
       true,
       [](Scenario& s, const Value& v) { s.actuation_delay = static_cast<long long>(v.num[0]); },
       [](const Scenario& s) { return num1(static_cast<double>(s.actuation_delay)); }},
      {"delay-compensation",
       "MODE",
       "predict the state over --delay and --actuation-delay with the nominal model and the torques sent "
       "(include/wmr/delay_compensation.hpp, docs/MODEL.md 15): auto (on when a delay is set), on or off",
       Kind::Choice,
       1,
       {"auto", "on", "off"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) {
         s.delay_compensation = v.text == "on"    ? DelayCompensationMode::On
                                : v.text == "off" ? DelayCompensationMode::Off
                                                  : DelayCompensationMode::Auto;
       },
       [](const Scenario& s) {
         return text(s.delay_compensation == DelayCompensationMode::On    ? "on"
                     : s.delay_compensation == DelayCompensationMode::Off ? "off"
                                                                          : "auto");
       }},
      {"noise-seed",
       "SEED",
       "seed of the sensor noise, independent of --seed (0 to 2^64-1)",
       Kind::Seed,
       1,
       {},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) { s.noise_seed = v.seed; },
       [](const Scenario& s) {
         Value v;
         v.seed = s.noise_seed;
         return v;
       }},
      {"dt",
       "SECONDS",
       "control period: the controller's step and the plant's RK4 step (s, 1e-4 to 0.05)",
       Kind::Real,
       1,
       {},
       {1e-4, 0.05},
       {},
       true,
       [](Scenario& s, const Value& v) { s.dt = v.num[0]; },
       [](const Scenario& s) { return num1(s.dt); }},
      component_row<PoseRateEstimatorConfig<double>, &Scenario::pose_rate_estimator, 0>(),
      // The plant (docs/MUJOCO.md).
      {"plant",
       "NAME",
       "the plant: paper (the analytic model with the prescribed slip of --slip), friction (the analytic robot "
       "with friction-limited wheels and normal loads: slip grows with torque, it can rear up) or mujoco (the robot "
       "in MuJoCo, only in a build with MuJoCo); on friction and mujoco the wheels slip where the floor's friction "
       "cannot carry the traction, and --slip and --slip-scale do not apply",
       Kind::Choice,
       1,
       tools::plant_names(),
       {},
       {},
       true,
       [](Scenario& s, const Value& v) { s.plant = v.text; },  // one of the choices: check() ran
       [](const Scenario& s) { return text(s.plant.c_str()); }},
      {"traction",
       "MODE",
       "traction and tipping control in every controller but asmc-paper (docs/MODEL.md 13): on, off, or auto (on "
       "with --plant friction or mujoco, off on the paper's plant, which has neither friction limits nor normal "
       "loads)",
       Kind::Choice,
       1,
       {"auto", "on", "off"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) {
         s.traction = v.text == "on" ? TractionMode::On : v.text == "off" ? TractionMode::Off : TractionMode::Auto;
       },
       [](const Scenario& s) {
         return text(s.traction == TractionMode::On ? "on" : s.traction == TractionMode::Off ? "off" : "auto");
       }},
      component_row<FrictionFloor<double>, &Scenario::floor, 0>(friction_plants()),
      component_row<FrictionFloor<double>, &Scenario::floor, 1>(friction_plants()),
      {"patch-x",
       "X0 X1",
       "friction, mujoco: the low-friction band x in [X0, X1] across the path (m, -1e4 to 1e4); inf: the target's x at "
       "10 s "
       "and 12 s (at least 0.2 m wide); X0 = X1: no patch",
       Kind::Real,
       2,
       {},
       {-1e4, 1e4, false, false, true},
       {},
       true,
       [](Scenario& s, const Value& v) {
         s.patch_x[0] = comp(v, 0);
         s.patch_x[1] = comp(v, 1);
       },
       [](const Scenario& s) { return vec2(Vector2<double>(s.patch_x[0], s.patch_x[1])); }},
      {"mujoco-timestep",
       "SECONDS",
       "mujoco: MuJoCo's own (semi-implicit Euler) step, round(dt / SECONDS) of them per control period (s, 1e-5 "
       "to 0.01, at most --dt)",
       Kind::Real,
       1,
       {},
       {1e-5, 0.01},
       {},
       true,
       [](Scenario& s, const Value& v) { s.mujoco_timestep = v.num[0]; },
       [](const Scenario& s) { return num1(s.mujoco_timestep); }},
      // Where the platform rests besides its wheels (RobotParameters::caster_front,
      // caster_back; docs/URDF.md "Casters"): the robot's own value is the default.
      {"caster-front",
       "X",
       "the foremost caster's ground contact ahead of the axle midpoint M (m, 0 to 100; 0: none); default: the "
       "URDF's casters (Table 1: 0.45); the MuJoCo plant puts a ball there",
       Kind::Real,
       1,
       {},
       {0, 100},
       {},
       true,
       [](Scenario& s, const Value& v) { s.robot.caster_front = v.num[0]; },
       [](const Scenario& s) { return num1(s.robot.caster_front); }},
      {"caster-back",
       "X",
       "the rearmost caster's ground contact behind M, as a negative x (m, -100 to 0; 0: none); default: the "
       "URDF's casters (Table 1: 0)",
       Kind::Real,
       1,
       {},
       {-100, 0},
       {},
       true,
       [](Scenario& s, const Value& v) { s.robot.caster_back = v.num[0]; },
       [](const Scenario& s) { return num1(s.robot.caster_back); }},
      {"preset",
       "NAME",
       "the settings every option not given starts from: default, or paper (the paper's Section 4 set-up; "
       "with --traj circle its Example 2 exactly; today the defaults are the paper's too). The path, the robot "
       "and its properties (casters, wheel radius, motors) and --log-every are never set by a preset",
       Kind::Choice,
       1,
       {"default", "paper"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) { s.preset = v.text == "paper" ? Preset::Paper : Preset::Default; },
       [](const Scenario& s) { return text(s.preset == Preset::Paper ? "paper" : "default"); }},
      // Each baseline's own gains (issue 23): a row each, so that wmr_tune tunes
      // every controller through this table; the defaults are the laws' own.
      {"gain-ki",
       "KI",
       "the integral gain K_I of both wheels (1/s^2, 0 to 1e6): fl-i's (auto: 2/9 K^2, the poles -K/3 and -2K/3); "
       "asmc's and asmc-linear's integral sliding surface (auto: 0, the paper's eq. 29; docs/MODEL.md 18)",
       Kind::Real,
       1,
       {},
       {0, 1e6, false, false, false, true},
       {},
       true,
       [](Scenario& s, const Value& v) { s.gain_ki = v.num[0]; },
       [](const Scenario& s) { return num1(s.gain_ki); },
       nullptr,
       {0.008, 8000, true}},
      // Then the law gains the controllers' configs declare (field.hpp, registry.cpp's
      // law_gains()), generated: kLawGainsInPlace here, any other at the end of the table.
  };
}

std::vector<Option> rows_after_law_gains() {
  return {
      {"path-speed",
       "V",
       "a waypoint path's (--traj file: with x, y and no t) top speed (m/s, 0 < V <= 50, or auto: half the "
       "robot's top speed r times the motors' no-load speed where they are known, else 0.5; "
       "src/wmr/tools/waypoints.hpp)",
       Kind::Real,
       1,
       {},
       {0, 50, true, false, false, true},
       {},
       true,
       [](Scenario& s, const Value& v) { s.path_speed = v.num[0]; },
       [](const Scenario& s) { return num1(s.path_speed); }},
      {"path-accel",
       "A",
       "a waypoint path's largest acceleration, tangential and lateral each (m/s^2, 0 < A <= 100, or auto: 0.5)",
       Kind::Real,
       1,
       {},
       {0, 100, true, false, false, true},
       {},
       true,
       [](Scenario& s, const Value& v) { s.path_accel = v.num[0]; },
       [](const Scenario& s) { return num1(s.path_accel); }},
      // The drive wheels by name (ros2_control's right_wheel_names / left_wheel_names):
      // both or neither; without them the URDF's lateral-axis joints are grouped by side.
      {"right-wheels",
       "J1 [J2 ...]",
       "the URDF joints of the right (-y) drive wheels, 1 to 4 (wmr_batch: J1/J2; TOML: an array), instead of "
       "grouping the lateral-axis joints by the sign of their y; give --left-wheels too; default: grouped",
       Kind::Names,
       4,
       {},
       {},
       {},
       false,
       [](Scenario& s, const Value& v) { s.right_wheels = v.text; },
       [](const Scenario& s) { return text(s.right_wheels.c_str()); }},
      {"left-wheels",
       "J1 [J2 ...]",
       "the URDF joints of the left (+y) drive wheels, 1 to 4, as --right-wheels",
       Kind::Names,
       4,
       {},
       {},
       {},
       false,
       [](Scenario& s, const Value& v) { s.left_wheels = v.text; },
       [](const Scenario& s) { return text(s.left_wheels.c_str()); }},
      {"icr-factor",
       "CHI",
       "a skid-steer robot's ICR expansion factor chi: its equivalent differential drive has the half track "
       "chi b (1 to 100, e.g. measured; or auto: from the wheel layout on a Coulomb floor, docs/MODEL.md 17)",
       Kind::Real,
       1,
       {},
       {1, 100, false, false, false, true},
       {},
       true,
       [](Scenario& s, const Value& v) { s.robot.icr_factor = std::isnan(v.num[0]) ? 0.0 : v.num[0]; },
       [](const Scenario& s) { return num1(s.robot.icr_factor == 0 ? Scenario::kAuto : s.robot.icr_factor); }},
      component_row<BearingFriction<double>, &Scenario::bearing_friction, 0>(),
      component_row<BearingFriction<double>, &Scenario::bearing_friction, 1>(),
      // The friction plant's integrator (docs/MODEL.md 13.1), for convergence studies:
      // the defaults are what every run uses.
      {"friction-integrator",
       "METHOD",
       "friction: how a control period is integrated: auto (RK4 where at most 4 substeps keep it stable, else "
       "ROS2, the linearly implicit Rosenbrock-W method), rk4 or ros2 (docs/MODEL.md 13.1)",
       Kind::Choice,
       1,
       {"auto", "rk4", "ros2"},
       {},
       {},
       true,
       [](Scenario& s, const Value& v) {
         s.friction_integrator = v.text == "rk4"    ? FrictionIntegrator::Rk4
                                 : v.text == "ros2" ? FrictionIntegrator::Ros2
                                                    : FrictionIntegrator::Auto;
       },
       [](const Scenario& s) {
         return text(s.friction_integrator == FrictionIntegrator::Rk4    ? "rk4"
                     : s.friction_integrator == FrictionIntegrator::Ros2 ? "ros2"
                                                                         : "auto");
       }},
      {"friction-substeps",
       "N",
       "friction: the integrator's substeps per control period (1 to 65536; 0: the method's own, RK4's for its "
       "stability or ROS2's 4 a millisecond); RK4 with fewer than its stability needs diverges",
       Kind::Count,
       1,
       {},
       {0, static_cast<double>(FrictionPlantConfig<double>::kMaxGivenSubsteps)},
       {},
       true,
       [](Scenario& s, const Value& v) { s.friction_substeps = static_cast<long long>(v.num[0]); },
       [](const Scenario& s) { return num1(static_cast<double>(s.friction_substeps)); }},
  };
}

std::vector<Option> make_table() {
  std::vector<Option> t = rows_before_law_gains();
  for (const char* name : kLawGainsInPlace) t.push_back(law_gain_row(name));
  for (Option& o : rows_after_law_gains()) t.push_back(std::move(o));
  // A law gain declared since: appended, as every new row is (a random sample draws one number
  // per row in table order, so an earlier plan's draws never move).
  for (const tools::LawGain& g : tools::law_gains())
    if (!placed_by_hand(g.spec.name)) t.push_back(law_gain_row(g.spec.name));
  return t;
}

}  // namespace

std::string number_text(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (std::isnan(x)) return "nan";
  char b[64];
  const auto r = std::to_chars(b, b + sizeof b, x);
  return std::string(b, r.ptr);
}

namespace {

std::string shortest(double x) { return number_text(x); }

std::string join(const std::vector<const char*>& c) {
  std::string out;
  for (const char* x : c) {
    if (!out.empty()) out += ", ";
    out += x;
  }
  return out;
}

/// A real number as people write it (io/number_read.hpp: decimal or exponent
/// notation, inf; no hexadecimal, no trailing text, no subnormal).
io::NumberText parse_real(std::string_view s, double& v) {
  if (s.size() > 64) return io::NumberText::NotANumber;
  return io::read_double(s, v);
}

bool parse_u64(std::string_view s, std::uint64_t& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string range_text(const Range& r, Kind k) {
  auto g = [](double x) { return shortest(x); };
  std::string out;
  if (k == Kind::Count) {
    out = "a whole number from " + g(r.lo) + " to " + g(r.hi);
  } else if (r.lo == 0 && r.lo_open) {
    out = "positive and at most " + g(r.hi);
  } else if (r.lo == 0) {
    out = "a number from 0 to " + g(r.hi);
  } else {
    out = std::string("in ") + (r.lo_open ? "(" : "[") + g(r.lo) + ", " + g(r.hi) + (r.hi_open ? ")" : "]");
  }
  if (r.inf_ok) out += ", or inf";
  if (r.auto_ok) out += ", or auto";
  return out;
}

bool in_range(const Range& r, double x) {
  if (std::isnan(x)) return false;
  if (std::isinf(x)) return r.inf_ok && x > 0;
  if (r.lo_open ? !(x > r.lo) : !(x >= r.lo)) return false;
  if (r.hi_open ? !(x < r.hi) : !(x <= r.hi)) return false;
  return true;
}

}  // namespace

const std::vector<Option>& table() {
  static const std::vector<Option> t = make_table();
  return t;
}

const Option* find(std::string_view name) {
  for (const Option& o : table())
    if (name == o.name) return &o;
  return nullptr;
}

Error check(const Option& o, const Value& v) {
  switch (o.kind) {
    case Kind::Choice:
      for (const char* c : o.choices)
        if (v.text == c) return {};
      if (o.prefix && v.text.rfind(o.prefix, 0) == 0) {
        if (v.text.size() == std::string(o.prefix).size()) return Error("'" + v.text + "' names no file");
        return {};
      }
      return Error("'" + v.text + "' is not one of " + join(o.choices) +
                   (o.prefix ? std::string(", ") + o.prefix + "PATH" : ""));
    case Kind::Path:
      if (v.text.empty()) return Error("empty file name");
      if (v.text.find('\0') != std::string::npos) return Error("a file name with a NUL byte");
      return {};
    case Kind::Seed: return {};
    case Kind::Names: return {};  // parse_raw checks every name
    case Kind::Real:
    case Kind::Count:
      if (v.n != 1 && v.n != o.arity) {
        return Error(o.arity == 1 ? "takes one value, got " + std::to_string(v.n)
                                  : "takes 1 or " + std::to_string(o.arity) + " values, got " + std::to_string(v.n));
      }
      if (is_auto(o, v)) return {};
      for (int i = 0; i < v.n; ++i) {
        const double x = v.num[static_cast<std::size_t>(i)];
        if (o.kind == Kind::Count && !o.allowed.empty()) {
          bool ok = false;
          std::string list;
          for (long long a : o.allowed) {
            ok = ok || static_cast<double>(a) == x;
            list += (list.empty() ? "" : ", ") + std::to_string(a);
          }
          if (!ok) return Error("must be one of " + list + ", got " + shortest(x));
        } else if (!in_range(o.range, x) || (o.kind == Kind::Count && std::floor(x) != x)) {
          return Error("must be " + range_text(o.range, o.kind) + ", got " + shortest(x));
        }
      }
      return {};
  }
  return {};
}

namespace {
Result<Value> parse_raw(const Option& o, const std::vector<std::string>& components);
}  // namespace

Result<Value> parse(const Option& o, const std::vector<std::string>& components) {
  Result<Value> r = parse_raw(o, components);
  if (r.ok()) return r;
  // One printable line whatever the value quoted (a TOML string may hold a newline).
  return Error(printable(r.error().message(), 1000));
}

namespace {
Result<Value> parse_raw(const Option& o, const std::vector<std::string>& components) {
  Value v;
  const std::size_t n = components.size();
  if (n == 0) return Error("needs a value");
  if (o.kind == Kind::Names) {
    if (static_cast<int>(n) > o.arity)
      return Error("takes 1 to " + std::to_string(o.arity) + " names, got " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& name = components[i];
      if (name.empty()) return Error("an empty name");
      if (name.size() > 256) return Error("a name longer than 256 characters");
      for (const char ch : name) {
        const unsigned char u = static_cast<unsigned char>(ch);
        if (u <= 0x20 || u == 0x7f || ch == '/' || ch == ',')
          return Error("'" + name + "' is not a joint name (no space, control character, '/' or ',')");
      }
      for (std::size_t k = 0; k < i; ++k)
        if (components[k] == name) return Error("'" + name + "' is named twice");
      v.text += (i ? "/" : "") + name;
    }
    return v;
  }
  if (o.kind != Kind::Real && o.kind != Kind::Count && n != 1)
    return Error("takes one value, got " + std::to_string(n));
  if (n != 1 && static_cast<int>(n) != o.arity)
    return Error(o.arity == 1 ? "takes one value, got " + std::to_string(n)
                              : "takes 1 or " + std::to_string(o.arity) + " values, got " + std::to_string(n));
  switch (o.kind) {
    case Kind::Choice:
    case Kind::Path: v.text = components[0]; break;
    case Kind::Names: break;  // above
    case Kind::Seed:
      if (!parse_u64(components[0], v.seed))
        return Error("'" + components[0] + "' is not a whole number from 0 to 18446744073709551615");
      break;
    case Kind::Real:
    case Kind::Count:
      for (std::size_t i = 0; i < n; ++i) {
        double x = 0;
        if (o.kind == Kind::Count) {
          std::uint64_t u = 0;
          if (!parse_u64(components[i], u) || u > (1ULL << 53))
            return Error("'" + components[i] + "' is not a whole number (decimal)");
          x = static_cast<double>(u);
        } else if (o.range.auto_ok && n == 1 && components[i] == "auto") {
          x = Scenario::kAuto;
        } else if (const io::NumberText r = parse_real(components[i], x); r != io::NumberText::Ok) {
          return Error(io::number_problem(r, components[i]));
        } else if (std::isnan(x) && o.range.auto_ok) {  // NaN holds "auto": a written "nan" is not it
          return Error("must be " + range_text(o.range, o.kind) + ", got nan");
        }
        v.num[i] = x;
      }
      v.n = static_cast<int>(n);
      break;
  }
  if (Error e = check(o, v)) return e;
  return v;
}

}  // namespace

std::string format(const Option& o, const Value& v, char sep) {
  switch (o.kind) {
    case Kind::Choice:
    case Kind::Path: return v.text;
    case Kind::Names: {
      std::string out = v.text;
      for (char& ch : out)
        if (ch == '/') ch = sep;
      return out;
    }
    case Kind::Seed: return std::to_string(v.seed);
    case Kind::Real:
    case Kind::Count: {
      if (is_auto(o, v)) return "auto";
      std::string out;
      for (int i = 0; i < v.n; ++i) {
        if (i) out += sep;
        out += shortest(v.num[static_cast<std::size_t>(i)]);
      }
      return out;
    }
  }
  return {};
}

bool is_auto(const Option& o, const Value& v) noexcept {
  return o.kind == Kind::Real && o.range.auto_ok && v.n == 1 && std::isnan(v.num[0]);
}

std::string help_text(const Option& o) {
  std::string h = o.help;
  if (!o.allowed.empty()) {
    h += " (one of";
    for (std::size_t i = 0; i < o.allowed.size(); ++i) h += (i ? ", " : " ") + std::to_string(o.allowed[i]);
    h += ")";
  }
  return h;
}

std::string default_text(const Option& o) { return format(o, o.get(Scenario{})); }

std::vector<std::string> columns(const Option& o) {
  std::string base = o.name;
  for (char& c : base)
    if (c == '-') c = '_';
  if (o.arity == 1) return {base};
  std::vector<std::string> out;
  for (int i = 1; i <= o.arity; ++i) out.push_back(base + std::to_string(i));
  return out;
}

Error validate(const Scenario& s) {
  for (const Option& o : table()) {
    if (o.kind == Kind::Path && s.robot_file.empty()) continue;  // the default robot
    if (Error e = check(o, o.get(s))) return e.prefixed(std::string("--") + o.name);
  }
  // Between options, and what the library needs that no flag sets.
  if (!std::isfinite(s.dt) || s.dt <= 0 || s.dt > 0.1) return Error("dt must be in (0, 0.1] s");
  if (s.duration / s.dt > 1e10) return Error("--duration is too long (more than 1e10 control steps)");
  if (std::llround(s.duration / s.dt) < 1) return Error("--duration is shorter than one control step (--dt)");
  if (s.pose_rate != PoseRateSource::Measured && s.pose_rate_estimator.bandwidth * s.dt > 1)
    return Error("--pose-rate-bandwidth times --dt must be at most 1, got " +
                 number_text(s.pose_rate_estimator.bandwidth) + " rad/s at " + number_text(s.dt) + " s");
  if (s.robot.skid_steer()) {
    if (s.robot.caster_front != 0 || s.robot.caster_back != 0)
      return Error(std::string(s.robot.caster_front != 0 ? "--caster-front" : "--caster-back") +
                   ": a skid-steer robot rests on its drive wheels and has no caster (give 0 or omit it)");
  } else if (s.robot.icr_factor != 0) {
    return Error("--icr-factor applies to a skid-steer robot (more than one drive wheel per side) only");
  }
  if (!s.robot.valid()) return Error("robot parameters must be finite with positive masses, radius and separation");
  if (std::isinf(s.patch_x[0]) != std::isinf(s.patch_x[1]))
    return Error("--patch-x takes two positions or inf (the trajectory's default band), got " +
                 number_text(s.patch_x[0]) + " " + number_text(s.patch_x[1]));
  if (s.patch_x[0] > s.patch_x[1] && std::isfinite(s.patch_x[0]))
    return Error("--patch-x X0 X1 needs X0 <= X1, got " + number_text(s.patch_x[0]) + " " + number_text(s.patch_x[1]));
  const tools::PlantEntry* pe = tools::find_plant(s.plant);
  const tools::ControllerEntry* ce = tools::find_controller(s.controller);
  if (!pe || !ce) return Error("--plant / --controller: not a registered name");  // check() above refuses first
  const std::string plant = "--plant " + s.plant;
  if (!pe->available) return Error(plant + ": " + pe->missing);
  if (pe->traits.double_only && s.scalar == ScalarKind::Float)
    return Error(plant + " runs in double only: --scalar float is refused");
  if (!ce->traits.float_capable && s.scalar == ScalarKind::Float)
    return Error("--controller " + s.controller + " runs in double only: --scalar float is refused");
  if (pe->traits.friction_slip) {  // the plants where the slip comes from friction
    if (s.slip_given && s.slip)
      return Error("--slip paper is the analytic plant's prescribed slip and does not apply with " + plant +
                   " (the slip comes from --floor-friction and --patch-friction)");
    if (s.slip_scale != 1.0)
      return Error("--slip-scale scales the analytic plant's prescribed slip and does not apply with " + plant);
    if (s.robot.skid_steer() && !s.robot.statically_stable())
      return Error(plant + ": the robot's centre of mass G (a = " + number_text(s.robot.a) +
                   " m) is not between its rear and front drive wheels (x = " + number_text(s.robot.rear_wheel_x()) +
                   " and " + number_text(s.robot.front_wheel_x()) + " m)");
    if (!s.robot.statically_stable())
      return Error(plant + ": the robot's centre of mass G (a = " + number_text(s.robot.a) +
                   " m) is not inside its support: casters at --caster-front " + number_text(s.robot.caster_front) +
                   " and --caster-back " + number_text(s.robot.caster_back) +
                   " m (0: none); G must lie between the axle and a caster on its side");
  }
  if (pe->traits.needs_I_W && !(s.robot.I_W > 0))
    return Error(plant + " needs a wheel spin inertia I_W > 0 (the robot's is " + number_text(s.robot.I_W) +
                 " kg m^2): without it a wheel has no slip dynamics");
  // Bearing friction (docs/MODEL.md 19): its steepest slope, C_V + C_C / coulomb_speed at phidot = 0, gives a
  // wheel mode of time constant I / slope, which the plant's fixed step must resolve (at least 5 control
  // periods); I is the wheel's own spin inertia on a plant whose wheels spin apart from the chassis, else the
  // least eigenvalue of the reduced mass matrix M of eq. (13).
  const double slope =
      s.bearing_friction.viscous + s.bearing_friction.coulomb / BearingFriction<double>{}.coulomb_speed;
  if (slope > 0) {
    const Matrix2<double> M = ReducedDynamics<double>::from(s.robot.equivalent_drive()).M();
    const double m_least = 0.5 * (M(0, 0) + M(1, 1)) - std::hypot(0.5 * (M(0, 0) - M(1, 1)), M(0, 1));
    const double inertia = pe->traits.needs_I_W ? s.robot.I_W : m_least;
    const double most = inertia / (5 * s.dt);
    const auto g4 = [](double x) {  // 4 significant digits, never a decimal comma
      char b[32];
      const std::to_chars_result r = std::to_chars(b, b + sizeof b, x, std::chars_format::general, 4);
      return std::string(b, r.ptr);
    };
    if (!(slope <= most))
      return Error("bearing friction (--bearing-viscous " + number_text(s.bearing_friction.viscous) +
                   ", --bearing-coulomb " + number_text(s.bearing_friction.coulomb) +
                   "): its slope at rest, C_V + C_C / 0.1 rad/s = " + g4(slope) + " N m s/rad, exceeds " + g4(most) +
                   " N m s/rad, the wheel's inertia (" + g4(inertia) +
                   " kg m^2) over 5 control periods: the plant's step cannot resolve so stiff a friction (give less "
                   "friction or a smaller --dt)");
  }
  if (pe->traits.timestep) {
    if (s.mujoco_timestep > s.dt * (1 + 1e-12))
      return Error("--mujoco-timestep must be at most --dt, got " + number_text(s.mujoco_timestep) + " s at " +
                   number_text(s.dt) + " s");
  }
  return {};
}

}  // namespace options
}  // namespace wmr
