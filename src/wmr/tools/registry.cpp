// The registry (registry.hpp): one entry per controller and per plant, and
// what scenario.hpp declares that the entries decide (Scenario::traction_on,
// simulate), so that the scenario's own file knows nothing of the registry.
//
// Adding a controller: its header in include/wmr/ (a config with from_robot(),
// tracking, tau_max, dt, traction, and its gains (K among them, where it has one) declared in
// a static visit_gains (field.hpp); the law with init, reset, step), its
// #include here and one line in controllers():
//   entry<BaselineMaker<MyLawConfig, MyLaw>>("my-law", "one line of help", traits({"gain-k"}, false, false)),
// Its declared gains become option rows (options.cpp), Scenario slots and the
// config's values here (own_gains), with no line of their own anywhere.
// A law that needs more of the scenario gets a maker of its own (AsmcMaker,
// FlIMaker). Nothing else in the tools names controllers.
#include "wmr/tools/registry.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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
#include "wmr/tools/declared_fields.hpp"
#include "wmr/tools/scenario_loop.hpp"

namespace wmr {
namespace tools {
namespace {

// ---- what every controller takes from a scenario -----------------------------

/// The values of the law gain `name` in the scenario: its slot (every declared name has one).
const double* gain_values(const Scenario& s, const char* name) {
  const int i = law_gain_slot(name);
  if (i < 0) {  // law_gains() holds every declared name: a programming error every test meets
    std::fprintf(stderr, "wmr: the declared gain %s has no slot (registry.cpp)\n", name);
    std::abort();
  }
  return s.gains.value[i];
}

/// The tracking output of eq. (19)-(21): its declared fields (Lambda) and the zeta-dot source.
template <class Scalar>
void fill_tracking(const Scenario& s, TrackingConfig<Scalar>& t) {
  TrackingConfig<Scalar>::visit_fields(
      t, [&s](auto& field, const FieldSpec& spec) { assign_declared(field, spec, gain_values(s, spec.name)); });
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
  if (s.follows_motor_line()) c.motor = MotorLimits<double>{s.motor.stall_torque, s.motor.no_load_speed}.cast<Scalar>();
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

struct NoVisit {
  template <class Field>
  void operator()(Field&, const FieldSpec&) const {}
};
/// The config declares gains of its own (a static visit_gains, field.hpp).
template <class Config, class = void>
struct has_gains : std::false_type {};
template <class Config>
struct has_gains<Config, std::void_t<decltype(Config::visit_gains(std::declval<Config&>(), NoVisit{}))>>
    : std::true_type {};

/// A law's own gains from the scenario (their option rows are the declarations: options.cpp).
template <class Config>
void own_gains(const Scenario& s, Config& c) {
  if constexpr (has_gains<Config>::value)
    Config::visit_gains(
        c, [&s](auto& field, const FieldSpec& spec) { assign_declared(field, spec, gain_values(s, spec.name)); });
}

/// A declared field with its default, each component (at most LawGains::kWidth).
template <class Field>
DeclaredGain declared_gain(const FieldSpec& spec, const Field& field) {
  DeclaredGain d{spec, field_value(field), spec.arity, {}};
  if (d.size > LawGains::kWidth ||
      (d.size != 1 && d.size != field_size(field))) {  // a programming error every test meets
    std::fprintf(stderr, "wmr: the gain %s takes %d numbers: not 1 or its field's, or more than LawGains::kWidth\n",
                 spec.name, d.size);
    std::abort();
  }
  for (int k = 0; k < d.size; ++k) d.defaults[static_cast<std::size_t>(k)] = field_value(field, k);
  return d;
}

/// The gains Config declares, with the defaults of a default-constructed double config.
template <class Config>
std::vector<DeclaredGain> declared_gains() {
  std::vector<DeclaredGain> d;
  if constexpr (has_gains<Config>::value) {
    const Config c{};
    Config::visit_gains(c, [&d](const auto& field, const FieldSpec& spec) { d.push_back(declared_gain(spec, field)); });
  }
  return d;
}

/// The ASMC's config from the scenario (the makers' and asmc_config()'s).
template <class Scalar>
AsmcConfig<Scalar> asmc_config_of(const Scenario& s, bool supervisor, bool wavelets) {
  AsmcConfig<Scalar> c =
      AsmcConfig<Scalar>::from_robot(s.robot.equivalent_drive().cast<Scalar>(), Scalar(s.C), Scalar(s.mhat_ratio));
  fill_tracking(s, c.tracking);
  own_gains(s, c);  // K, Gamma, sigma, the input scales
  // The integral surface where the controller's traits say it reads --gain-ki (asmc, asmc-linear); auto: 0.
  if (controller_traits(s.controller).reads("gain-ki") && !std::isnan(s.gain_ki)) c.K_I.setConstant(Scalar(s.gain_ki));
  c.dt = Scalar(s.dt);
  c.init = s.init;
  c.seed = s.seed;
  set_torque_limit(s, c);
  c.recovery.enabled = supervisor;
  c.wavelets = wavelets;
  c.traction = traction_config<Scalar>(s);
  return c;
}

// ---- the makers: a controller built from a scenario, handed to `run` ---------

/// asmc, asmc-paper, asmc-linear: the paper's law (eq. 29-30), with or without
/// the any-start supervisor and the wavelet layer; N_v product nodes; the
/// integral surface's K_I from --gain-ki where the traits read it (not asmc-paper).
template <bool kSupervisor, bool kWavelets>
struct AsmcMaker {
  static std::vector<DeclaredGain> declared() { return declared_gains<AsmcConfig<double>>(); }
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

/// A controller whose config takes what baseline_config() gives and its
/// declared gains (own_gains, K among them where it has one): fl, smc,
/// backstepping, pure-pursuit, and a new simple law.
template <template <class> class Config, template <class, class...> class Law>
struct BaselineMaker {
  template <class Scalar, class Run>
  static Result<ScenarioResult> with(const Scenario& s, Run&& run) {
    auto c = baseline_config<Config<Scalar>, Scalar>(s);
    own_gains(s, c);
    return run(Law<Scalar>(c));
  }
  static std::vector<DeclaredGain> declared() { return declared_gains<Config<double>>(); }
};

struct FlIMaker {  // FL with integral action (feedback_linearization_integral.hpp)
  static std::vector<DeclaredGain> declared() { return declared_gains<FeedbackLinearizationIntegralConfig<double>>(); }
  template <class Scalar, class Run>
  static Result<ScenarioResult> with(const Scenario& s, Run&& run) {
    auto c = baseline_config<FeedbackLinearizationIntegralConfig<Scalar>, Scalar>(s);
    own_gains(s, c);  // K
    const Vector2<Scalar> K = c.K;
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

/// A registration: the traits' gains list gets the declared gains after the shared ones it names.
template <class Maker>
ControllerEntry entry(const char* name, const char* help, ControllerTraits t) {
  std::vector<DeclaredGain> d = Maker::declared();
  for (const DeclaredGain& g : d)
    if (std::find_if(t.gains.begin(), t.gains.end(),
                     [&g](const char* n) { return std::string_view(n) == g.spec.name; }) == t.gains.end())
      t.gains.push_back(g.spec.name);
  return {name, help, t, &run_with<Maker, double>, t.float_capable ? &run_with<Maker, float> : nullptr, std::move(d)};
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
          with_defaults(traits({}, false, false, false, false), {{"kanayama-kx", "145.59954984958065"},
                                                                 {"kanayama-ky", "131.02660738036823"},
                                                                 {"kanayama-ktheta", "59.99999999999997"},
                                                                 {"wheel-kp", "1.2529178012147089"},
                                                                 {"wheel-ki", "30.758814235924643"}})),
      entry<BaselineMaker<BoundaryLayerSmcConfig, BoundaryLayerSmc>>(
          "smc", "boundary-layer sliding mode on the nominal model, no networks",
          with_defaults(traits({"gain-k", "lambda"}, false, false), {{"gain-k", "600.0"},
                                                                     {"lambda", "9.176088639506906"},
                                                                     {"smc-eta", "100.0"},
                                                                     {"smc-phi", "0.12109906976012612"}})),
      entry<BaselineMaker<PurePursuitConfig, PurePursuit>>(
          "pure-pursuit", "pure pursuit of the target with a PI wheel-speed loop",
          with_defaults(traits({}, false, false, false, false), {{"wheel-kp", "22.77967669787776"},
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

namespace {
bool same_spec(const FieldSpec& a, const FieldSpec& b) {
  const auto eq = [](const char* x, const char* y) { return std::string_view(x) == std::string_view(y); };
  return eq(a.name, b.name) && eq(a.metavar, b.metavar) && eq(a.symbol, b.symbol) && eq(a.unit, b.unit) &&
         eq(a.help, b.help) && (a.note == nullptr) == (b.note == nullptr) && (!a.note || eq(a.note, b.note)) &&
         a.lo == b.lo && a.hi == b.hi && a.lo_open == b.lo_open && a.typical_lo == b.typical_lo &&
         a.typical_hi == b.typical_hi && a.typical_log == b.typical_log && a.arity == b.arity;
}
}  // namespace

const std::vector<LawGain>& law_gains() {
  static const std::vector<LawGain> all = [] {
    std::vector<LawGain> v;
    // The tracking output's fields first: every controller has one (no names in their help).
    const TrackingConfig<double> tracking{};
    TrackingConfig<double>::visit_fields(tracking, [&v](const auto& field, const FieldSpec& spec) {
      const DeclaredGain d = declared_gain(spec, field);
      v.push_back({d.spec, d.default_value, d.size, d.defaults, {}, {}});
    });
    const std::size_t shared = v.size();
    for (const ControllerEntry& c : controllers())
      for (const DeclaredGain& d : c.declared) {
        auto it = std::find_if(v.begin(), v.end(),
                               [&d](const LawGain& g) { return std::string_view(g.spec.name) == d.spec.name; });
        if (it == v.end()) {
          v.push_back({d.spec, d.default_value, d.size, d.defaults, {}, {}});
          it = v.end() - 1;
        } else if (static_cast<std::size_t>(it - v.begin()) < shared || !same_spec(it->spec, d.spec) ||
                   it->size != d.size || it->defaults != d.defaults) {
          // Two laws declare one name differently: a programming error, which every test run meets here.
          std::fprintf(stderr, "wmr: the law gain %s is declared differently by %s\n", d.spec.name, c.name);
          std::abort();
        }
        it->controllers.push_back(c.name);
      }
    if (v.size() > static_cast<std::size_t>(LawGains::kMax)) {
      std::fprintf(stderr, "wmr: %zu law gains, more than LawGains::kMax (scenario.hpp)\n", v.size());
      std::abort();
    }
    for (LawGain& g : v) {
      std::string users;
      for (std::size_t i = 0; i < g.controllers.size(); ++i) users += std::string(i ? ", " : "") + g.controllers[i];
      g.help = declared_help(users.empty() ? users : users + ": ", g.spec, g.size);
    }
    return v;
  }();
  return all;
}

int law_gain_slot(std::string_view name) noexcept {
  const std::vector<LawGain>& g = law_gains();
  for (std::size_t i = 0; i < g.size(); ++i)
    if (name == g[i].spec.name) return static_cast<int>(i);
  return -1;
}

LawGains default_law_gains() {
  LawGains d;
  const std::vector<LawGain>& g = law_gains();
  for (std::size_t i = 0; i < g.size(); ++i)
    for (int k = 0; k < LawGains::kWidth; ++k) d.value[i][k] = g[i].defaults[static_cast<std::size_t>(k)];
  return d;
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
                                    ? MotorLimits<double>{s.motor.stall_torque, s.motor.no_load_speed}
                                    : MotorLimits<double>::none();
  return default_torque_limit(s.robot.equivalent_drive(), m);
}
}  // namespace

double Scenario::gain(std::string_view name, int k) const noexcept {
  const int i = tools::law_gain_slot(name);
  if (i < 0 || k < 0 || k >= tools::law_gains()[static_cast<std::size_t>(i)].size)
    return std::numeric_limits<double>::quiet_NaN();
  return gains.value[i][k];
}

void Scenario::set_gain(std::string_view name, double value) noexcept {
  const int i = tools::law_gain_slot(name);
  if (i < 0) return;
  for (int k = 0; k < tools::law_gains()[static_cast<std::size_t>(i)].size; ++k) gains.value[i][k] = value;
}

void Scenario::set_gain(std::string_view name, int k, double value) noexcept {
  const int i = tools::law_gain_slot(name);
  if (i >= 0 && k >= 0 && k < tools::law_gains()[static_cast<std::size_t>(i)].size) gains.value[i][k] = value;
}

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
