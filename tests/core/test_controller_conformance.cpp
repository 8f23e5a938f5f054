// Conformance of every controller and every core plant to the contracts of
// status.hpp, config_error.hpp, controller_concept.hpp and plant_concept.hpp
// (issue 21, items 3 and 8). One templated suite, so that a property holds for
// all of them or fails by name:
//  (a) the torque is finite for any input (NaN, +-inf, huge fields in the
//      Measurement and the TrajectoryPoint, on the first step and after good
//      ones) and for any configuration: one check() accepts (tau_max = inf,
//      tiny, huge) and one it refuses (tau_max = NaN, 0, -1, ...), which init()
//      reports as a ConfigError;
//  (b) |tau_i| <= tau_max on every step of a closed loop with a finite tau_max;
//  (c) each ConfigError a configuration can trigger comes back from init() and
//      init_status();
//  (d) reset() reruns bit for bit (and so do a fresh controller and init() again);
//  (f) check_controller<C, Scalar>() holds.
// (e), no allocation in step / reset / init, is test_no_alloc.cpp's (its
// counting allocator replaces the global operator new of its binary).
// The plant part: determinism, reset() reruns bit for bit, and the
// measure/advance/time contract of plant_concept.hpp, for SlippingSimulator
// (the paper's plant) and FrictionPlant.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "sim_helpers.hpp"

using namespace wmr_test;

namespace {

// ---- the controllers under test ---------------------------------------------
// Each case: the controller type C, its configuration as the paper / wmr_sim
// build it (scenario.cpp), and the law's own gain that check() refuses at 0.

template <class S>
struct AsmcCase {
  static std::string name() { return std::string("Asmc ") + (sizeof(S) == 4 ? "float" : "double"); }
  using Scalar = S;
  using C = Asmc<S>;
  static typename C::Config config() { return paper::asmc_config<S>(); }
  static void zero_gain(typename C::Config& c) { c.K[0] = S(0); }
  static constexpr bool kTraction = true;  ///< traction control compiled in
};
template <class S>
struct AsmcNoTractionCase : AsmcCase<S> {
  static std::string name() { return std::string("Asmc NoTractionControl ") + (sizeof(S) == 4 ? "float" : "double"); }
  using C = Asmc<S, 1, NoTractionControl<S>>;
  static constexpr bool kTraction = false;
};
template <class S>
struct AsmcFourNodesCase : AsmcCase<S> {
  static std::string name() { return std::string("Asmc 4 product nodes ") + (sizeof(S) == 4 ? "float" : "double"); }
  using C = Asmc<S, 4>;
};
template <class S>
struct AsmcLinearCase : AsmcCase<S> {  // --controller asmc-linear
  static std::string name() { return std::string("Asmc asmc-linear ") + (sizeof(S) == 4 ? "float" : "double"); }
  static typename Asmc<S>::Config config() {
    typename Asmc<S>::Config c = paper::asmc_config<S>();
    c.wavelets = false;
    return c;
  }
};
template <class S>
struct AsmcPaperCase : AsmcCase<S> {  // --controller asmc-paper
  static std::string name() { return std::string("Asmc asmc-paper ") + (sizeof(S) == 4 ? "float" : "double"); }
  static typename Asmc<S>::Config config() {
    typename Asmc<S>::Config c = paper::asmc_config<S>();
    c.recovery.enabled = false;
    return c;
  }
};
template <class S>
struct FlCase {
  static std::string name() { return std::string("FeedbackLinearization ") + (sizeof(S) == 4 ? "float" : "double"); }
  using Scalar = S;
  using C = FeedbackLinearization<S>;
  static typename C::Config config() {
    typename C::Config c = paper::feedback_linearization_config<S>();
    c.dt = S(paper::kDt);
    return c;
  }
  static void zero_gain(typename C::Config& c) { c.K[1] = S(0); }
  static constexpr bool kTraction = true;
};
template <class S>
struct FlNoTractionCase : FlCase<S> {
  static std::string name() {
    return std::string("FeedbackLinearization NoTractionControl ") + (sizeof(S) == 4 ? "float" : "double");
  }
  static constexpr bool kTraction = false;
  using C = FeedbackLinearization<S, NoTractionControl<S>>;
};
template <class S>
struct FliCase {
  static std::string name() {
    return std::string("FeedbackLinearizationIntegral ") + (sizeof(S) == 4 ? "float" : "double");
  }
  using Scalar = S;
  using C = FeedbackLinearizationIntegral<S>;
  static typename C::Config config() { return paper::feedback_linearization_integral_config<S>(); }
  static void zero_gain(typename C::Config& c) { c.K[0] = S(0); }
  static constexpr bool kTraction = true;
};
template <class S>
struct BacksteppingCase {
  static std::string name() { return std::string("Backstepping ") + (sizeof(S) == 4 ? "float" : "double"); }
  using Scalar = S;
  using C = Backstepping<S>;
  static typename C::Config config() { return paper::backstepping_config<S>(); }
  static void zero_gain(typename C::Config& c) { c.k_y = S(0); }
  static constexpr bool kTraction = true;
};
template <class S>
struct SmcCase {
  static std::string name() { return std::string("BoundaryLayerSmc ") + (sizeof(S) == 4 ? "float" : "double"); }
  using Scalar = S;
  using C = BoundaryLayerSmc<S>;
  static typename C::Config config() {
    typename C::Config c = paper::boundary_layer_smc_config<S>();
    c.dt = S(paper::kDt);
    return c;
  }
  static void zero_gain(typename C::Config& c) { c.K[0] = S(0); }
  static constexpr bool kTraction = true;
};

template <class S>
struct PurePursuitCase {
  static std::string name() { return std::string("PurePursuit ") + (sizeof(S) == 4 ? "float" : "double"); }
  using Scalar = S;
  using C = PurePursuit<S>;
  static typename C::Config config() {
    typename C::Config c = C::Config::from_robot(paper::robot<S>(), S(paper::kC), S(paper::kMhatRatio));
    c.tracking.Lambda << S(paper::kLambda), S(paper::kLambda);
    c.dt = S(paper::kDt);
    return c;
  }
  static void zero_gain(typename C::Config& c) { c.k_v = S(0); }
  static constexpr bool kTraction = true;
};
template <class S>
struct PurePursuitNoTractionCase : PurePursuitCase<S> {
  static std::string name() {
    return std::string("PurePursuit NoTractionControl ") + (sizeof(S) == 4 ? "float" : "double");
  }
  static constexpr bool kTraction = false;
  using C = PurePursuit<S, NoTractionControl<S>>;
};

#if __has_include("wmr/controller_shell.hpp")
// With the shared shell (controller_shell.hpp) every controller compiles traction out.
template <class S>
struct FliNoTractionCase : FliCase<S> {
  static std::string name() {
    return std::string("FeedbackLinearizationIntegral NoTractionControl ") + (sizeof(S) == 4 ? "float" : "double");
  }
  static constexpr bool kTraction = false;
  using C = FeedbackLinearizationIntegral<S, NoTractionControl<S>>;
};
template <class S>
struct BacksteppingNoTractionCase : BacksteppingCase<S> {
  static std::string name() {
    return std::string("Backstepping NoTractionControl ") + (sizeof(S) == 4 ? "float" : "double");
  }
  static constexpr bool kTraction = false;
  using C = Backstepping<S, NoTractionControl<S>>;
};
template <class S>
struct SmcNoTractionCase : SmcCase<S> {
  static std::string name() {
    return std::string("BoundaryLayerSmc NoTractionControl ") + (sizeof(S) == 4 ? "float" : "double");
  }
  static constexpr bool kTraction = false;
  using C = BoundaryLayerSmc<S, NoTractionControl<S>>;
};
#define WMR_SHELL_CASES(S) , FliNoTractionCase<S>, BacksteppingNoTractionCase<S>, SmcNoTractionCase<S>
#else
#define WMR_SHELL_CASES(S)
#endif

#define WMR_CASES(S)                                                                                        \
  AsmcCase<S>, AsmcNoTractionCase<S>, AsmcFourNodesCase<S>, AsmcLinearCase<S>, AsmcPaperCase<S>, FlCase<S>, \
      FlNoTractionCase<S>, FliCase<S>, BacksteppingCase<S>, SmcCase<S>, PurePursuitCase<S>,                 \
      PurePursuitNoTractionCase<S> WMR_SHELL_CASES(S)

using Cases = std::tuple<WMR_CASES(float), WMR_CASES(double)>;

// ---- helpers -----------------------------------------------------------------

template <class C, class = void>
struct has_recovery : std::false_type {};
template <class C>
struct has_recovery<C, std::void_t<decltype(std::declval<C&>().recovery)>> : std::true_type {};

template <class S>
bool finite(const ControlVector<S>& tau) {
  return std::isfinite(tau[0]) && std::isfinite(tau[1]);
}

template <class S, int N>
bool same_bits(const Eigen::Matrix<S, N, 1>& a, const Eigen::Matrix<S, N, 1>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(S) * N) == 0;
}

template <class S>
bool same_bits(const Measurement<S>& a, const Measurement<S>& b) {
  return same_bits(a.pose, b.pose) && same_bits(a.pose_rate, b.pose_rate) &&
         same_bits(Vector2<S>(a.wheel_rates), Vector2<S>(b.wheel_rates));
}

/// The values a broken sensor or planner may deliver.
template <class S>
std::vector<S> poison_values() {
  const S inf = std::numeric_limits<S>::infinity();
  return {std::numeric_limits<S>::quiet_NaN(), inf,     -inf,    std::numeric_limits<S>::max(),
          -std::numeric_limits<S>::max(),      S(1e30), S(-1e30)};
}

constexpr int kFields = 16;  // 3 pose, 3 pose rate, 2 wheel rates, 2 heading cache, 2 p, 2 pd, 2 pdd

/// Field `f` of (m, ref) set to v.
template <class S>
void poison(int f, S v, Measurement<S>& m, TrajectoryPoint<S>& ref) {
  if (f < 3)
    m.pose[f] = v;
  else if (f < 6)
    m.pose_rate[f - 3] = v;
  else if (f < 8)
    m.wheel_rates[f - 6] = v;
  else if (f < 10)
    m.heading_cs[f - 8] = v;  // the producer's cached (cos, sin), used while heading_of == pose[2]
  else if (f < 12)
    ref.p[f - 10] = v;
  else if (f < 14)
    ref.pd[f - 12] = v;
  else
    ref.pdd[f - 14] = v;
}

/// A closed loop on the paper's plant (paper.hpp) and one of its targets.
template <class Case>
struct Rig {
  using S = typename Case::Scalar;
  using C = typename Case::C;
  SlippingSimulator<S> plant = paper::plant<S>();
  Trajectory<S> traj = Trajectory<S>::circle();
  StateVector<S> x0 = StateVector<S>::Zero();

  /// One step; returns the controller's output (out) and status.
  StepStatus step(C& c, ControlOutput<S>& out, int poison_field = -1, S v = S(0)) {
    Measurement<S> m = plant.measure();
    TrajectoryPoint<S> ref = traj(plant.time());
    if (poison_field >= 0) poison(poison_field, v, m, ref);
    const StepStatus st = c.step(m, ref, out);
    // The plant only gets what a real drive could take.
    ControlVector<S> tau = out.tau;
    for (int i = 0; i < 2; ++i)
      if (!(std::fabs(tau[i]) <= S(1e4))) tau[i] = S(0);
    plant.advance(tau);
    return st;
  }
  void reset() { plant.reset(x0); }
};

/// Configuration variants every property runs over: the paper's, a finite
/// tau_max, and (where compiled in) traction control on.
template <class Case>
std::vector<typename Case::C::Config> variants() {
  using S = typename Case::Scalar;
  std::vector<typename Case::C::Config> v;
  v.push_back(Case::config());
  typename Case::C::Config limited = Case::config();
  limited.tau_max = S(8);
  v.push_back(limited);
  typename Case::C::Config tc = Case::config();
  tc.traction = TractionConfig<S>::from_robot(paper::robot<S>(), S(paper::kDt));
  tc.tau_max = S(30);
  // NoTractionControl refuses it (BadTraction): still a variant for (a), not for (b) / (d).
  v.push_back(tc);
  return v;
}

}  // namespace

// ---- (f) the interface ---------------------------------------------------------

TEMPLATE_LIST_TEST_CASE("conformance: check_controller holds, step and reset are noexcept", "[conformance]", Cases) {
  INFO(TestType::name());
  using S = typename TestType::Scalar;
  using C = typename TestType::C;
  STATIC_REQUIRE(check_controller<C, S>());
  STATIC_REQUIRE(is_controller_v<C, S>);
  STATIC_REQUIRE(noexcept(std::declval<C&>().init(std::declval<const typename C::Config&>())));
  STATIC_REQUIRE(
      std::is_same<decltype(std::declval<C&>().init(std::declval<const typename C::Config&>())), ConfigError>::value);
  STATIC_REQUIRE(std::is_same<decltype(std::declval<const C&>().init_status()), ConfigError>::value);
  STATIC_REQUIRE(std::is_same<decltype(std::declval<const C&>().config()), const typename C::Config&>::value);
  CHECK(TestType::config().check() == ConfigError::None);
  C c(TestType::config());
  CHECK(c.init_status() == ConfigError::None);
}

// ---- (a) finite torque for any input ------------------------------------------

TEMPLATE_LIST_TEST_CASE("conformance: a finite torque for any input, from the first step and after good steps",
                        "[conformance]", Cases) {
  INFO(TestType::name());
  using S = typename TestType::Scalar;
  using C = typename TestType::C;
  const std::vector<S> values = poison_values<S>();
  int cfg_index = 0;
  for (const typename C::Config& cfg : variants<TestType>()) {
    ++cfg_index;
    // A warmed-up controller and plant after 300 good steps (learning, integrators, supervisor running).
    Rig<TestType> warm_rig;
    C warm(cfg);
    ControlOutput<S> out;
    for (int k = 0; k < 300; ++k) warm_rig.step(warm, out);
    REQUIRE(finite(out.tau));
    int bad = 0;
    for (int start = 0; start < 2; ++start) {
      for (int f = 0; f < kFields; ++f) {
        for (S v : values) {
          Rig<TestType> rig = start ? warm_rig : Rig<TestType>{};
          C c = start ? warm : C(cfg);
          ControlOutput<S> o;
          const StepStatus st = rig.step(c, o, f, v);
          bool ok = finite(o.tau) && o.status.flags == st.flags;
          // The poisoned step passed; the next good ones stay finite too.
          for (int k = 0; k < 40 && ok; ++k) {
            rig.step(c, o);
            ok = finite(o.tau);
          }
          if (!ok) {
            ++bad;
            if (bad <= 5) {
              INFO("config variant " << cfg_index << (start ? ", after 300 good steps" : ", first step") << ": field "
                                     << f << " = " << v << " gives tau " << o.tau.transpose());
              CHECK(ok);
            }
          }
        }
      }
    }
    INFO("config variant " << cfg_index << ": " << bad << " poisoned inputs gave a non-finite torque");
    CHECK(bad == 0);
  }
}

TEMPLATE_LIST_TEST_CASE("conformance: a finite torque for any tau_max, refused ones reported by init()",
                        "[conformance][config]", Cases) {
  INFO(TestType::name());
  using S = typename TestType::Scalar;
  using C = typename TestType::C;
  const S inf = std::numeric_limits<S>::infinity();
  struct Limit {
    S value;
    ConfigError expected;
  };
  const Limit limits[] = {
      {std::numeric_limits<S>::quiet_NaN(), ConfigError::NonFinite},
      {S(0), ConfigError::NonPositiveBound},
      {S(-1), ConfigError::NonPositiveBound},
      {-inf, ConfigError::NonPositiveBound},
      {std::numeric_limits<S>::denorm_min(), ConfigError::None},
      {S(1e-30), ConfigError::None},
      {S(0.5), ConfigError::None},
      {std::numeric_limits<S>::max(), ConfigError::None},
      {inf, ConfigError::None},
  };
  for (const Limit& l : limits) {
    typename C::Config cfg = TestType::config();
    cfg.tau_max = l.value;
    INFO("tau_max = " << l.value);
    CHECK(cfg.check() == l.expected);
    C c;
    CHECK(c.init(cfg) == l.expected);
    CHECK(c.init_status() == l.expected);
    Rig<TestType> rig;
    ControlOutput<S> out;
    bool all_finite_tau = true, within = true;
    for (int k = 0; k < 400; ++k) {
      // Poison now and then, from the very first step.
      const int f = (k % 50 == 0) ? (k / 50) % kFields : -1;
      rig.step(c, out, f, std::numeric_limits<S>::quiet_NaN());
      all_finite_tau = all_finite_tau && finite(out.tau);
      if (l.expected == ConfigError::None) within = within && out.tau.cwiseAbs().maxCoeff() <= l.value;
    }
    CHECK(all_finite_tau);
    CHECK(within);
  }
}

// ---- (c) init() returns each ConfigError a configuration can trigger ---------------

TEMPLATE_LIST_TEST_CASE("conformance: init() returns the configuration's error, steps stay finite",
                        "[conformance][config]", Cases) {
  INFO(TestType::name());
  using S = typename TestType::Scalar;
  using C = typename TestType::C;
  using Config = typename C::Config;
  struct Mutation {
    const char* what;
    ConfigError expected;
    void (*apply)(Config&);
  };
  std::vector<Mutation> m = {
      {"tau_max NaN", ConfigError::NonFinite, [](Config& c) { c.tau_max = std::numeric_limits<S>::quiet_NaN(); }},
      {"tau_max 0", ConfigError::NonPositiveBound, [](Config& c) { c.tau_max = S(0); }},
      {"motor stall NaN", ConfigError::NonFinite,
       [](Config& c) { c.motor.stall_torque = std::numeric_limits<S>::quiet_NaN(); }},
      {"motor stall -1", ConfigError::NonPositiveBound, [](Config& c) { c.motor.stall_torque = S(-1); }},
      {"motor no-load 0", ConfigError::NonPositiveBound,
       [](Config& c) {
         c.motor = MotorLimits<S>{S(3), S(0)};
       }},
      {"dt NaN", ConfigError::NonFinite, [](Config& c) { c.dt = std::numeric_limits<S>::quiet_NaN(); }},
      {"dt inf", ConfigError::NonFinite, [](Config& c) { c.dt = std::numeric_limits<S>::infinity(); }},
      {"dt 0", ConfigError::NonPositiveDt, [](Config& c) { c.dt = S(0); }},
      {"dt -1", ConfigError::NonPositiveDt, [](Config& c) { c.dt = S(-1); }},
      {"Mhat NaN", ConfigError::NonFinite, [](Config& c) { c.M_hat(0, 1) = std::numeric_limits<S>::quiet_NaN(); }},
      {"Mhat inf", ConfigError::NonFinite, [](Config& c) { c.M_hat(1, 1) = std::numeric_limits<S>::infinity(); }},
      {"Mhat singular", ConfigError::SingularMhat, [](Config& c) { c.M_hat.setZero(); }},
      {"Mhat rank 1", ConfigError::SingularMhat, [](Config& c) { c.M_hat.setConstant(S(2)); }},
      {"law gain 0", ConfigError::NonPositiveGain, [](Config& c) { TestType::zero_gain(c); }},
      {"tracking r NaN", ConfigError::NonFinite, [](Config& c) { c.tracking.r = std::numeric_limits<S>::quiet_NaN(); }},
      {"tracking b 0", ConfigError::NonPositiveLength, [](Config& c) { c.tracking.b = S(0); }},
      {"tracking Lambda 0", ConfigError::NonPositiveGain, [](Config& c) { c.tracking.Lambda[1] = S(0); }},
      {"tracking C below the floor", ConfigError::LookaheadBelowFloor, [](Config& c) { c.tracking.C = S(0.01); }},
      {"tracking zeta1 floor 0", ConfigError::NonPositiveBound, [](Config& c) { c.tracking.zeta1_floor = S(0); }},
      {"traction slip_off > slip_on", ConfigError::BadTraction,
       [](Config& c) {
         c.traction = TractionConfig<S>::from_robot(paper::robot<S>(), S(paper::kDt));
         c.traction.slip_off = S(1);
       }},
      {"traction bandwidth NaN", ConfigError::NonFinite,
       [](Config& c) {
         c.traction = TractionConfig<S>::from_robot(paper::robot<S>(), S(paper::kDt));
         c.traction.bandwidth = std::numeric_limits<S>::quiet_NaN();
       }},
      {"traction wheel_torque_max NaN", ConfigError::NonFinite,
       [](Config& c) {
         c.traction = TractionConfig<S>::from_robot(paper::robot<S>(), S(paper::kDt));
         c.traction.wheel_torque_max = std::numeric_limits<S>::quiet_NaN();
       }},
  };
  if constexpr (has_recovery<Config>::value) {
    m.push_back(
        {"recovery cone above 1", ConfigError::BadRecoveryDomain, [](Config& c) { c.recovery.cos_bearing_in = S(2); }});
    m.push_back({"recovery ramp NaN", ConfigError::NonFinite,
                 [](Config& c) { c.recovery.ramp_time = std::numeric_limits<S>::quiet_NaN(); }});
  }
  for (const Mutation& mu : m) {
    Config cfg = TestType::config();
    mu.apply(cfg);
    INFO(mu.what << ": expected " << to_string(mu.expected));
    CHECK(cfg.check() == mu.expected);
    C c;
    CHECK(c.init_status() == ConfigError::NotInitialised);
    CHECK(c.init(cfg) == mu.expected);
    CHECK(c.init_status() == mu.expected);
    CHECK(C(cfg).init_status() == mu.expected);
    // A refused configuration still steps finitely, on good and on poisoned input.
    Rig<TestType> rig;
    ControlOutput<S> out;
    bool ok = true;
    for (int k = 0; k < 300; ++k) {
      const int f = (k % 37 == 5) ? (k / 37) % kFields : -1;
      rig.step(c, out, f, (k / 37) % 2 ? std::numeric_limits<S>::max() : std::numeric_limits<S>::quiet_NaN());
      ok = ok && finite(out.tau);
    }
    CHECK(ok);
  }
  // A traction-enabled configuration is refused by a controller with traction compiled out.
  Config tc = TestType::config();
  tc.traction = TractionConfig<S>::from_robot(paper::robot<S>(), S(paper::kDt));
  CHECK(tc.check() == ConfigError::None);
  C c;
  CHECK(c.init(tc) == (TestType::kTraction ? ConfigError::None : ConfigError::BadTraction));
  // Never initialised: reported, and steps finitely.
  C fresh;
  CHECK(fresh.init_status() == ConfigError::NotInitialised);
  Rig<TestType> rig;
  ControlOutput<S> out;
  bool ok = true;
  for (int k = 0; k < 100; ++k) {
    rig.step(fresh, out);
    ok = ok && finite(out.tau);
  }
  CHECK(ok);
}

// ---- (b) tau_max honoured -------------------------------------------------------

TEMPLATE_LIST_TEST_CASE("conformance: |tau_i| <= tau_max on every step of a closed loop", "[conformance]", Cases) {
  INFO(TestType::name());
  using S = typename TestType::Scalar;
  using C = typename TestType::C;
  struct Scene {
    const char* what;
    TrajectoryKind traj;
    S theta0;  // the robot's start heading: pi puts the target behind it (the supervisor's recovery law)
    bool traction;
  };
  const Scene scenes[] = {{"circle", TrajectoryKind::Circle, S(0), false},
                          {"line", TrajectoryKind::Line, S(0), false},
                          {"figure-eight, target behind", TrajectoryKind::FigureEight, S(3), false},
                          {"circle, traction on", TrajectoryKind::Circle, S(0), true}};
  for (const Scene& sc : scenes)
    for (S limit : {S(0.5), S(5), S(20)}) {
      typename C::Config cfg = TestType::config();
      cfg.tau_max = limit;
      if (sc.traction) cfg.traction = TractionConfig<S>::from_robot(paper::robot<S>(), S(paper::kDt));
      C c;
      const ConfigError e = c.init(cfg);
      if (e == ConfigError::BadTraction) continue;  // traction compiled out
      REQUIRE(e == ConfigError::None);
      Rig<TestType> rig;
      rig.traj = Trajectory<S>::of(sc.traj);
      rig.x0[state::kTheta] = sc.theta0;
      rig.reset();
      ControlOutput<S> out;
      int over = 0;
      bool limited = false;
      S worst = 0;
      for (int k = 0; k < 3000; ++k) {
        const StepStatus st = rig.step(c, out);
        const S a = out.tau.cwiseAbs().maxCoeff();
        if (!(a <= limit)) ++over;
        if (a > worst) worst = a;
        limited = limited || st.has(Fault::TorqueLimited);
      }
      INFO(sc.what << ", tau_max " << limit << ": " << over << " steps over the limit, max |tau| " << worst);
      CHECK(over == 0);
      // The limit did act (the paper's loop asks for more at the start; traction's own
      // a-priori bound, 1.5 m g r, is below 20 N m).
      if (!sc.traction || limit < S(10)) CHECK(limited);
    }
}

TEMPLATE_LIST_TEST_CASE("conformance: the torque follows the motors' torque-speed line at the measured wheel rates",
                        "[conformance]", Cases) {
  INFO(TestType::name());
  using S = typename TestType::Scalar;
  using C = typename TestType::C;
  // A 3 N m, 12 rad/s motor (the paper's path asks up to about 8 rad/s): the line binds at the start
  // and wherever the law asks for speed; the constant limit (tau_max) is none here.
  const MotorLimits<S> motor{S(3), S(12)};
  typename C::Config cfg = TestType::config();
  cfg.motor = motor;
  C c;
  REQUIRE(c.init(cfg) == ConfigError::None);
  Rig<TestType> rig;
  rig.reset();
  ControlOutput<S> out;
  int over = 0, limited = 0;
  for (int k = 0; k < 3000; ++k) {
    const Measurement<S> m = rig.plant.measure();
    const StepStatus st = rig.step(c, out);
    const ControlVector<S> line = motor_torque(motor, out.tau, m.wheel_rates);
    if (!(line == out.tau)) ++over;  // outside the envelope at the measured rates
    limited += st.has(Fault::TorqueLimited);
  }
  INFO(over << " steps outside the motor's envelope, " << limited << " steps limited");
  CHECK(over == 0);
  CHECK(limited > 0);  // it did act
  // Without a motor the same config runs as before: the line is not in the way.
  typename C::Config plain = TestType::config();
  C a, b;
  REQUIRE(a.init(plain) == ConfigError::None);
  plain.motor = MotorLimits<S>::none();
  REQUIRE(b.init(plain) == ConfigError::None);
  Rig<TestType> ra, rb;
  ra.reset();
  rb.reset();
  ControlOutput<S> oa, ob;
  bool same = true;
  for (int k = 0; k < 500; ++k) {
    ra.step(a, oa);
    rb.step(b, ob);
    same = same && oa.tau == ob.tau;
  }
  CHECK(same);
}

// ---- (d) reset() reruns bit for bit ---------------------------------------------

TEMPLATE_LIST_TEST_CASE("conformance: reset(), init() again and a fresh controller rerun bit for bit", "[conformance]",
                        Cases) {
  INFO(TestType::name());
  using S = typename TestType::Scalar;
  using C = typename TestType::C;
  constexpr int kSteps = 2500;
  int cfg_index = 0;
  for (const typename C::Config& cfg : variants<TestType>()) {
    ++cfg_index;
    C c;
    if (c.init(cfg) != ConfigError::None) continue;  // traction compiled out
    Rig<TestType> rig;
    rig.traj = Trajectory<S>::figure_eight();
    std::vector<ControlVector<S>> first(kSteps), again(kSteps);
    std::vector<std::uint32_t> flags(kSteps), flags_again(kSteps);
    // Faults on the way (held torque, weight reset) so the recovery paths are part of the rerun.
    auto run = [&](C& ctl, std::vector<ControlVector<S>>& taus, std::vector<std::uint32_t>& fl) {
      rig.reset();
      ControlOutput<S> out;
      for (int k = 0; k < kSteps; ++k) {
        const int f = k == 700 ? 6 : (k == 1200 ? 0 : -1);
        const S v = k == 700 ? std::numeric_limits<S>::max() : std::numeric_limits<S>::quiet_NaN();
        fl[k] = rig.step(ctl, out, f, v).flags;
        taus[k] = out.tau;
      }
    };
    run(c, first, flags);
    std::uint32_t seen = 0;
    for (std::uint32_t f : flags) seen |= f;
    CHECK(StepStatus{seen}.has(Fault::NonFiniteInput));
    c.reset();
    run(c, again, flags_again);
    INFO("config variant " << cfg_index);
    CHECK(std::memcmp(first.data(), again.data(), sizeof(ControlVector<S>) * kSteps) == 0);
    CHECK(flags == flags_again);
    c.init(cfg);
    run(c, again, flags_again);
    CHECK(std::memcmp(first.data(), again.data(), sizeof(ControlVector<S>) * kSteps) == 0);
    C fresh(cfg);
    run(fresh, again, flags_again);
    CHECK(std::memcmp(first.data(), again.data(), sizeof(ControlVector<S>) * kSteps) == 0);
    CHECK(flags == flags_again);
  }
}

// ---- the plants ------------------------------------------------------------------

namespace {

template <class S>
struct PaperPlantCase {
  using P = SlippingSimulator<S>;
  static std::string name() { return std::string("SlippingSimulator ") + (sizeof(S) == 4 ? "float" : "double"); }
  static P make() { return paper::plant<S>(); }
};
template <class S>
struct FrictionPlantCase {
  using P = FrictionPlant<S>;
  static std::string name() { return std::string("FrictionPlant ") + (sizeof(S) == 4 ? "float" : "double"); }
  static P make() {
    FrictionPlantConfig<S> c;
    c.disturbance = Disturbance<S>::paper();
    c.floor.patch_x0 = S(0.5);  // a low-friction band on the way
    c.floor.patch_x1 = S(1.0);
    return P(c);
  }
};

using PlantCases = std::tuple<PaperPlantCase<float>, PaperPlantCase<double>, FrictionPlantCase<double>>;

/// A torque sequence that drives the plant about (turns, spins the wheels on the patch).
template <class S>
ControlVector<S> torque_at(int k) {
  return ControlVector<S>(S(12) + S(10) * std::sin(S(k) * S(0.01)), S(9) + S(10) * std::cos(S(k) * S(0.007)));
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("plant conformance: the plant interface, measure/advance/time contract", "[conformance][plant]",
                        PlantCases) {
  INFO(TestType::name());
  using P = typename TestType::P;
  using S = typename P::Scalar;
  STATIC_REQUIRE(check_plant<P>());
  P p = TestType::make();
  StateVector<S> x0 = StateVector<S>::Zero();
  x0[state::kX] = S(0.25);
  x0[state::kY] = S(-0.5);
  x0[state::kTheta] = S(0.3);
  p.reset(x0);
  CHECK(p.steps() == 0);
  CHECK(p.time() == S(0));
  CHECK(p.measure().pose[0] == x0[state::kX]);
  CHECK(p.measure().pose[1] == x0[state::kY]);
  CHECK(p.measure().pose[2] == x0[state::kTheta]);
  bool ok_time = true, ok_measure = true, ok_finite = true;
  for (int k = 0; k < 1500; ++k) {
    // measure() only reads: twice in a row the same bits, time and step count unchanged.
    const StateVector<S> before = p.state();
    const Measurement<S> a = p.measure();
    const Measurement<S> b = p.measure();
    const Measurement<S> t = p.true_measurement();
    ok_measure = ok_measure && same_bits(a, b) && same_bits(a, t) && same_bits(before, StateVector<S>(p.state())) &&
                 p.steps() == k;
    p.advance(torque_at<S>(k));
    // advance() moves exactly one control period: t_k = k dt from the integer count.
    ok_time = ok_time && p.steps() == k + 1 && p.time() == S(k + 1) * p.dt();
    ok_finite = ok_finite && p.state().allFinite();
  }
  CHECK(ok_measure);
  CHECK(ok_time);
  CHECK(ok_finite);
}

TEMPLATE_LIST_TEST_CASE("plant conformance: deterministic, reset() reruns bit for bit", "[conformance][plant]",
                        PlantCases) {
  INFO(TestType::name());
  using P = typename TestType::P;
  using S = typename P::Scalar;
  constexpr int kSteps = 2000;
  auto run = [](P& p, std::vector<Measurement<S>>& out) {
    for (int k = 0; k < kSteps; ++k) {
      out[k] = p.measure();
      p.advance(torque_at<S>(k));
    }
  };
  std::vector<Measurement<S>> a(kSteps), b(kSteps), c(kSteps);
  P p1 = TestType::make();
  P p2 = TestType::make();
  run(p1, a);
  run(p2, b);
  bool same = true;
  for (int k = 0; k < kSteps; ++k) same = same && same_bits(a[k], b[k]);
  CHECK(same);  // two plants, the same commands: the same run
  const StateVector<S> end = p1.state();
  p1.reset(StateVector<S>::Zero());
  run(p1, c);
  same = true;
  for (int k = 0; k < kSteps; ++k) same = same && same_bits(a[k], c[k]);
  CHECK(same);  // reset() reruns it
  CHECK(same_bits(end, StateVector<S>(p1.state())));
  // A copy continues as the original does.
  P copy = p1;
  bool cont = true;
  for (int k = 0; k < 200; ++k) {
    p1.advance(torque_at<S>(k));
    copy.advance(torque_at<S>(k));
    cont = cont && same_bits(p1.measure(), copy.measure());
  }
  CHECK(cont);
}
