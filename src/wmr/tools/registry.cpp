// The registry (registry.hpp): one entry per controller and per plant, and
// what scenario.hpp declares that the entries decide (Scenario::traction_on,
// simulate), so that the scenario's own file knows nothing of the registry.
//
// Adding a controller: its header in include/wmr/ (a config with from_robot(),
// tracking, tau_max, dt, traction and optionally K; the law with init, reset,
// step), its #include here and one line in controllers():
//   entry<BaselineMaker<MyLawConfig, MyLaw>>("my-law", "one line of help", traits({"gain-k"}, false, false)),
// A law that needs more of the scenario gets a maker of its own (AsmcMaker,
// FlIMaker). Nothing else in the tools names controllers.
#include "wmr/tools/registry.hpp"

#include <algorithm>

#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "wmr/asmc.hpp"
#include "wmr/backstepping.hpp"
#include "wmr/boundary_layer_smc.hpp"
#include "wmr/feedback_linearization.hpp"
#include "wmr/feedback_linearization_integral.hpp"
#include "wmr/pure_pursuit.hpp"
#include "wmr/robot_limits.hpp"
#include "wmr/tools/scenario_loop.hpp"

namespace wmr {
namespace tools {
namespace {

// ---- what every controller takes from a scenario -----------------------------

/// The tracking output (Lambda, the zeta-dot source) of eq. (19)-(21).
template <class Scalar>
void fill_tracking(const Scenario& s, TrackingConfig<Scalar>& t) {
  t.Lambda << Scalar(s.Lambda[0]), Scalar(s.Lambda[1]);
  t.zeta_dot_source = s.zeta_dot;
}

/// Traction and tipping control from the robot's geometry (traction.hpp), when the scenario has it on.
template <class Scalar>
TractionConfig<Scalar> traction_config(const Scenario& s) {
  if (!s.traction_on()) return TractionConfig<Scalar>{};
  return TractionConfig<Scalar>::from_robot(s.robot.equivalent_drive().cast<Scalar>(), Scalar(s.dt));
}

/// The torque limit in force (Scenario::torque_limit) and, by default with
/// known motors, their torque-speed line (motor.hpp).
template <class Config>
void set_torque_limit(const Scenario& s, Config& c) {
  using Scalar = decltype(c.tau_max);
  c.tau_max = Scalar(s.torque_limit());
  if (s.follows_motor_line()) c.motor = MotorLimits<double>{s.motor_stall_torque, s.motor_no_load_speed}.cast<Scalar>();
}

/// A controller's config from the scenario: the robot (its nominal model with
/// Mhat = ratio M), the look-ahead C, Lambda, the torque limit, the period and traction.
template <class Config, class Scalar>
Config baseline_config(const Scenario& s) {
  Config c = Config::from_robot(s.robot.equivalent_drive().cast<Scalar>(), Scalar(s.C), Scalar(s.mhat_ratio));
  fill_tracking(s, c.tracking);
  set_torque_limit(s, c);
  c.dt = Scalar(s.dt);
  c.traction = traction_config<Scalar>(s);
  return c;
}

template <class Scalar>
Vector2<Scalar> gain_K(const Scenario& s) {
  return Vector2<Scalar>(Scalar(s.K[0]), Scalar(s.K[1]));
}

/// The ASMC's config from the scenario (the makers' and asmc_config()'s).
template <class Scalar>
AsmcConfig<Scalar> asmc_config_of(const Scenario& s, bool supervisor, bool wavelets) {
  AsmcConfig<Scalar> c =
      AsmcConfig<Scalar>::from_robot(s.robot.equivalent_drive().cast<Scalar>(), Scalar(s.C), Scalar(s.mhat_ratio));
  fill_tracking(s, c.tracking);
  c.K = gain_K<Scalar>(s);
  c.Gamma = Scalar(s.Gamma);
  c.sigma = Scalar(s.sigma);
  // The integral surface where the controller's traits say it reads --gain-ki (asmc, asmc-linear); auto: 0.
  if (controller_traits(s.controller).reads("gain-ki") && !std::isnan(s.gain_ki)) c.K_I.setConstant(Scalar(s.gain_ki));
  c.dt = Scalar(s.dt);
  c.init = s.init;
  c.seed = s.seed;
  set_torque_limit(s, c);
  c.recovery.enabled = supervisor;
  c.wavelets = wavelets;
  c.traction = traction_config<Scalar>(s);
  for (int i = 0; i < 4; ++i) c.input_scale[i] = Scalar(s.input_scale[i]);
  return c;
}

// ---- the makers: a controller built from a scenario, handed to `run` ---------

/// asmc, asmc-paper, asmc-linear: the paper's law (eq. 29-30), with or without
/// the any-start supervisor and the wavelet layer; N_v product nodes; the
/// integral surface's K_I from --gain-ki where the traits read it (not asmc-paper).
template <bool kSupervisor, bool kWavelets>
struct AsmcMaker {
  template <class Scalar, int PN, class Run>
  static Result<ScenarioResult> make(const Scenario& s, Run&& run) {
    return run(Asmc<Scalar, PN>(asmc_config_of<Scalar>(s, kSupervisor, kWavelets)));
  }
  template <class Scalar, class Run>
  static Result<ScenarioResult> with(const Scenario& s, Run&& run) {
    switch (s.product_nodes) {  // kSupportedProductNodes (options::validate refuses any other)
      case 2: return make<Scalar, 2>(s, run);
      case 4: return make<Scalar, 4>(s, run);
      case 8: return make<Scalar, 8>(s, run);
      case 16: return make<Scalar, 16>(s, run);
      default: return make<Scalar, 1>(s, run);
    }
  }
};

template <class Config, class = void>
struct has_K : std::false_type {};
template <class Config>
struct has_K<Config, std::void_t<decltype(std::declval<Config&>().K)>> : std::true_type {};

/// A law's own gains from their option rows (options.cpp; issue 23): none by default.
template <class Config>
void own_gains(const Scenario&, Config&) {}
template <class Scalar>
void own_gains(const Scenario& s, BacksteppingConfig<Scalar>& c) {
  c.k_x = Scalar(s.kanayama_kx);
  c.k_y = Scalar(s.kanayama_ky);
  c.k_theta = Scalar(s.kanayama_ktheta);
  c.K_p.setConstant(Scalar(s.wheel_kp));
  c.K_i.setConstant(Scalar(s.wheel_ki));
}
template <class Scalar>
void own_gains(const Scenario& s, PurePursuitConfig<Scalar>& c) {
  c.k_v = Scalar(s.pursuit_kv);
  c.k_b = Scalar(s.pursuit_kb);
  c.K_p.setConstant(Scalar(s.wheel_kp));
  c.K_i.setConstant(Scalar(s.wheel_ki));
}
template <class Scalar>
void own_gains(const Scenario& s, BoundaryLayerSmcConfig<Scalar>& c) {
  c.eta.setConstant(Scalar(s.smc_eta));
  c.phi.setConstant(Scalar(s.smc_phi));
}

/// A controller whose config takes what baseline_config() gives, K (--gain-k)
/// when it has one, and its own gains (own_gains): fl, smc, backstepping,
/// pure-pursuit, and a new simple law.
template <template <class> class Config, template <class, class...> class Law>
struct BaselineMaker {
  template <class Scalar, class Run>
  static Result<ScenarioResult> with(const Scenario& s, Run&& run) {
    auto c = baseline_config<Config<Scalar>, Scalar>(s);
    if constexpr (has_K<Config<Scalar>>::value) c.K = gain_K<Scalar>(s);
    own_gains(s, c);
    return run(Law<Scalar>(c));
  }
};

struct FlIMaker {  // FL with integral action (feedback_linearization_integral.hpp)
  template <class Scalar, class Run>
  static Result<ScenarioResult> with(const Scenario& s, Run&& run) {
    auto c = baseline_config<FeedbackLinearizationIntegralConfig<Scalar>, Scalar>(s);
    const Vector2<Scalar> K = gain_K<Scalar>(s);
    c.K = K;
    // --gain-ki auto: poles -K/3, -2K/3 of s (the paper's K = 6 gives K_I = 8).
    if (std::isnan(s.gain_ki))
      c.K_I = K.cwiseProduct(K) * Scalar(2.0 / 9.0);
    else
      c.K_I.setConstant(Scalar(s.gain_ki));
    return run(FeedbackLinearizationIntegral<Scalar>(c));
  }
};

/// One closed-loop run with Maker's controller in Scalar arithmetic, or the
/// error its init() returned (controller_shell.hpp: callers must read it).
template <class Maker, class Scalar>
Result<ScenarioResult> run_with(const Scenario& s, io::CsvWriter* csv, RowSink* rows, StopFn stop) {
  return Maker::template with<Scalar>(s, [&](const auto& controller) -> Result<ScenarioResult> {
    if (const ConfigError e = controller.init_status(); e != ConfigError::None)
      return Error("--controller " + s.controller + ": " + to_string(e));
    return loop::run_loop<Scalar>(s, controller, csv, rows, stop);
  });
}

template <class Maker>
ControllerEntry entry(const char* name, const char* help, ControllerTraits t) {
  return {name, help, t, &run_with<Maker, double>, t.float_capable ? &run_with<Maker, float> : nullptr};
}

ControllerTraits traits(std::vector<const char*> gains, bool estimates_f, bool has_networks, bool paper_law = false,
                        bool uses_gain_k = true) {
  ControllerTraits t;
  t.gains = std::move(gains);
  t.estimates_f = estimates_f;
  t.has_networks = has_networks;
  t.paper_law = paper_law;
  t.uses_gain_k = uses_gain_k;
  return t;
}

/// Traits with the controller's own defaults (ControllerTraits::defaults).
ControllerTraits with_defaults(ControllerTraits t, std::vector<std::pair<const char*, const char*>> defaults) {
  t.defaults = std::move(defaults);
  return t;
}

PlantTraits plant(bool friction_slip, bool double_only, bool loads, bool pitch, bool needs_I_W, bool timestep) {
  PlantTraits t;
  t.friction_slip = friction_slip;
  t.double_only = double_only;
  t.reports_loads = loads;
  t.reports_pitch = pitch;
  t.needs_I_W = needs_I_W;
  t.timestep = timestep;
  return t;
}

}  // namespace

// ---- the registrations ---------------------------------------------------------

const std::vector<ControllerEntry>& controllers() {
  // The options wmr_tune tunes by default for each (its gains: option rows with a tuning range),
  // and its own defaults: its settings tuned for the Table 1 robot by scripts/contest.sh (the
  // same budget and training set for every controller; docs/CONTEST.md, which prints them as
  // build/contest-data/registry-defaults.txt). asmc-paper keeps the paper's.
  static const std::vector<const char*> asmc_gains = {"gain-k", "lambda", "gamma", "sigma", "input-scale"};
  // asmc's integral surface (--gain-ki, docs/MODEL.md 18): read, but tuned only when named.
  const auto with_integral = [](ControllerTraits t) {
    t.opt_in_gains = {"gain-ki"};
    return t;
  };
  static const std::vector<ControllerEntry> c = {
      // name, help, traits (gains, estimates f, networks, the paper's law alone, uses --gain-k), defaults
      entry<AsmcMaker<true, true>>(
          "asmc", "the paper's ASMC (eq. 29-30, two SRWNNs) with the any-start supervisor",
          with_defaults(with_integral(traits(asmc_gains, true, true)), {{"gain-k", "30.454986200512025"},
                                                                        {"lambda", "6.233078919289323"},
                                                                        {"gamma", "2.603039608383813"},
                                                                        {"sigma", "1.8522941748112174"},
                                                                        {"input-scale", "3.9322907279305026"}})),
      entry<BaselineMaker<FeedbackLinearizationConfig, FeedbackLinearization>>(
          "fl", "feedback linearisation on the nominal model, the same poles and supervisor",
          with_defaults(traits({"gain-k", "lambda"}, false, false),
                        {{"gain-k", "534.9911069408694"}, {"lambda", "8.872688294880772"}})),
      entry<AsmcMaker<false, true>>("asmc-paper", "the paper's law alone: no supervisor, no traction control",
                                    traits(asmc_gains, true, true, true)),
      entry<AsmcMaker<true, false>>(
          "asmc-linear", "asmc without the wavelet layer (the ablation)",
          with_defaults(with_integral(traits(asmc_gains, true, true)), {{"gain-k", "30.817085110851046"},
                                                                        {"lambda", "5.935342218562091"},
                                                                        {"gamma", "1.7575880789493288"},
                                                                        {"sigma", "1.0336041587265643"},
                                                                        {"input-scale", "4.838821524200725"}})),
      entry<FlIMaker>(
          "fl-i", "feedback linearisation with integral action (K_I = 2/9 K^2 unless --gain-ki)",
          with_defaults(
              traits({"gain-k", "lambda", "gain-ki"}, false, false),
              {{"gain-k", "31.518825522654804"}, {"lambda", "6.765141567349392"}, {"gain-ki", "2174.1024010333917"}})),
      entry<BaselineMaker<BacksteppingConfig, Backstepping>>(
          "backstepping", "Kanayama kinematic law with a PI wheel-speed loop",
          with_defaults(traits({"kanayama-kx", "kanayama-ky", "kanayama-ktheta", "wheel-kp", "wheel-ki"}, false, false,
                               false, false),
                        {{"kanayama-kx", "145.59954984958065"},
                         {"kanayama-ky", "131.02660738036823"},
                         {"kanayama-ktheta", "59.99999999999997"},
                         {"wheel-kp", "1.2529178012147089"},
                         {"wheel-ki", "30.758814235924643"}})),
      entry<BaselineMaker<BoundaryLayerSmcConfig, BoundaryLayerSmc>>(
          "smc", "boundary-layer sliding mode on the nominal model, no networks",
          with_defaults(traits({"gain-k", "lambda", "smc-eta", "smc-phi"}, false, false),
                        {{"gain-k", "600.0"},
                         {"lambda", "9.176088639506906"},
                         {"smc-eta", "100.0"},
                         {"smc-phi", "0.12109906976012612"}})),
      entry<BaselineMaker<PurePursuitConfig, PurePursuit>>(
          "pure-pursuit", "pure pursuit of the target with a PI wheel-speed loop",
          with_defaults(traits({"pursuit-kv", "pursuit-kb", "wheel-kp", "wheel-ki"}, false, false, false, false),
                        {{"wheel-kp", "22.77967669787776"},
                         {"wheel-ki", "3353.8260794472785"},
                         {"pursuit-kv", "3.6463695136801437"},
                         {"pursuit-kb", "4.837865180168624"}})),
  };
  return c;
}

const std::vector<PlantEntry>& plants() {
  static const std::vector<PlantEntry> p = {
      // name, help, traits (friction slip, double only, loads, pitch, needs I_W, own timestep), built, missing
      {"paper", "the paper's analytic plant with its prescribed slip (simulator.hpp)",
       plant(false, false, false, false, false, false), true, ""},
      {"friction", "the friction-limited analytic plant: slip from each wheel's friction (docs/MODEL.md 13)",
       plant(true, true, true, false, true, false), true, ""},
      {"mujoco", "the robot in MuJoCo: slip from the floor's friction (docs/MUJOCO.md)",
       plant(true, true, true, true, false, true), have_mujoco(),
       have_mujoco() ? "" : "this build has no MuJoCo (install libmujoco-dev libqhull-dev and configure again)"},
  };
  return p;
}

namespace {
constexpr const char* kNetworkOptions[] = {"gamma", "sigma", "product-nodes", "input-scale", "init", "seed"};
}  // namespace

bool ControllerTraits::reads(std::string_view option) const noexcept {
  if (option == "gain-k") return uses_gain_k;
  for (const char* n : kNetworkOptions)
    if (option == n && has_networks) return true;
  for (const auto* list : {&gains, &opt_in_gains})
    for (const char* g : *list)
      if (option == g) return true;
  for (const std::string& o : law_options())
    if (option == o) return false;  // another law's
  return true;
}

const std::vector<std::string>& law_options() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v = {"gain-k"};
    const auto add = [&v](std::string_view o) {
      if (o != "lambda" && std::find(v.begin(), v.end(), o) == v.end()) v.emplace_back(o);
    };
    for (const char* n : kNetworkOptions) add(n);
    for (const ControllerEntry& c : controllers())
      for (const auto* list : {&c.traits.gains, &c.traits.opt_in_gains})
        for (const char* g : *list) add(g);
    return v;
  }();
  return all;
}

const ControllerEntry* find_controller(std::string_view name) {
  for (const ControllerEntry& e : controllers())
    if (name == e.name) return &e;
  return nullptr;
}

const PlantEntry* find_plant(std::string_view name) {
  for (const PlantEntry& e : plants())
    if (name == e.name) return &e;
  return nullptr;
}

const ControllerTraits& controller_traits(std::string_view name) {
  static const ControllerTraits none{};
  const ControllerEntry* e = find_controller(name);
  return e ? e->traits : none;
}

const PlantTraits& plant_traits(std::string_view name) {
  static const PlantTraits none{};
  const PlantEntry* e = find_plant(name);
  return e ? e->traits : none;
}

std::vector<const char*> controller_names() {
  std::vector<const char*> n;
  for (const ControllerEntry& e : controllers()) n.push_back(e.name);
  return n;
}

std::vector<const char*> plant_names() {
  std::vector<const char*> n;
  for (const PlantEntry& e : plants()) n.push_back(e.name);
  return n;
}

}  // namespace tools

// ---- what scenario.hpp declares and the registry decides ----------------------

AsmcConfig<double> tools::asmc_config(const Scenario& s) {
  return tools::asmc_config_of<double>(s, !tools::controller_traits(s.controller).paper_law,
                                       s.controller != "asmc-linear");
}

SlippingSimulator<double> tools::paper_plant(const Scenario& s) { return tools::loop::make_plant<double>(s); }

namespace {
/// The robot's default limit (robot_limits.hpp) with its motors where they are known.
TorqueLimit<double> robot_torque_limit(const Scenario& s) noexcept {
  const MotorLimits<double> m = tools::motors_of(s) == tools::Motors::Known
                                    ? MotorLimits<double>{s.motor_stall_torque, s.motor_no_load_speed}
                                    : MotorLimits<double>::none();
  return default_torque_limit(s.robot.equivalent_drive(), m);
}
}  // namespace

double Scenario::torque_limit() const noexcept {
  if (!std::isnan(tau_max)) return tau_max;  // given
  if (tools::controller_traits(controller).paper_law) return std::numeric_limits<double>::infinity();
  return robot_torque_limit(*this).value;
}

std::string Scenario::torque_limit_reason() const {
  if (!std::isnan(tau_max)) return "--tau-max";
  if (tools::controller_traits(controller).paper_law) return "none: the paper's law alone";
  std::string r = to_string(robot_torque_limit(*this).source);
  if (follows_motor_line()) r += ", under the motors' torque-speed line";
  return r;
}

bool Scenario::follows_motor_line() const noexcept {
  return std::isnan(tau_max) && !tools::controller_traits(controller).paper_law &&
         tools::motors_of(*this) == tools::Motors::Known;
}

bool Scenario::traction_on() const noexcept {
  if (tools::controller_traits(controller).paper_law) return false;
  return traction == TractionMode::On || (traction == TractionMode::Auto && tools::plant_traits(plant).friction_slip);
}

namespace {

/// The run of the registered controller in the scenario's arithmetic, caught at
/// the boundary: a third-party or standard exception (no memory, no thread)
/// becomes the Error, so no exception leaves simulate().
Result<ScenarioResult> run_registered(const Scenario& s, io::CsvWriter* csv, tools::RowSink* rows, StopFn stop) {
  try {
    const tools::ControllerEntry* c = tools::find_controller(s.controller);
    if (!c) return Error("--controller " + s.controller + ": no such controller");
    const tools::RunFn f = s.scalar == ScalarKind::Float ? c->run_float : c->run_double;
    if (!f) return Error("--controller " + s.controller + " runs in double only");
    const tools::loop::ActiveRun active;
    return f(s, csv, rows, stop);
  } catch (const std::bad_alloc&) {
    return Error("out of memory");
  } catch (const std::exception& e) {
    return Error(std::string("the run failed: ") + e.what());
  } catch (...) {
    return Error("the run failed (unknown exception)");
  }
}

ScenarioResult value_or_throw(Result<ScenarioResult> r) {
  if (!r.ok()) throw std::runtime_error(r.error().message());
  return std::move(r).value();
}

}  // namespace

Result<ScenarioResult> simulate(const Scenario& s, io::CsvWriter* csv, StopFn stop) {
  return run_registered(s, csv, nullptr, stop);
}

Result<ScenarioResult> simulate(const Scenario& s, tools::RowSink& sink, StopFn stop) {
  return run_registered(s, nullptr, &sink, stop);
}

ScenarioResult run_scenario(const Scenario& s, io::CsvWriter* csv, StopFn stop) {
  return value_or_throw(simulate(s, csv, stop));
}

ScenarioResult run_scenario(const Scenario& s, tools::RowSink& sink, StopFn stop) {
  return value_or_throw(simulate(s, sink, stop));
}

}  // namespace wmr
