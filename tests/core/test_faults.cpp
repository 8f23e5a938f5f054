// Fault injection in the closed loop (issue 4): non-finite and stale
// measurements, finite outliers, the target behind the robot (zeta1 crosses 0,
// h singular), slips far beyond the paper's, a 10x disturbance step, actuator
// saturation known and unknown to the controller.
//
// Every case compares the faulted run with the same run without the fault
// (same seed, same slips: the loop is deterministic) and asserts
//   * the fault is reported through StepStatus where the controller can see it,
//   * the torque is finite at every step and bounded by a stated value,
//   * the weight norm stays below kWeightBound (twice its initial 2.41),
//   * tracking recovers: from t_end + T on, |e_fault(t)| <= |e_nominal(t)| + delta
//     for every remaining step (T and delta stated per case, measured values
//     in the comments; the bounds leave a margin of about 2x).
// |e| here is the true |p_D - p_P| from the plant state, not the controller's
// (possibly corrupted) view of it.
//
// Some cases first exposed missing behaviour (stale input not reported, weight
// wind-up under saturation, divergence with the target abeam); the fixes are
// in asmc.hpp (no learning when saturated, when h is regularised or when the
// measurement is stale) and the cases are plain tests now.
//
// WMR_TEST_VERBOSE=1 prints the measured figures of every case.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "sim_helpers.hpp"

using namespace wmr_test;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFaultTime = 20.0;   ///< s: after the slippery patch (5-15 s) and the transient
constexpr double kRunTime = 40.0;     ///< s
constexpr double kWeightBound = 5.0;  ///< twice the initial weight norm (2.41); normal runs stay below 2.5
constexpr std::int64_t kFaultStep = 20000;

bool verbose() {
  const char* v = std::getenv("WMR_TEST_VERBOSE");
  return v && *v && std::string(v) != "0";
}

/// What one run did, step by step.
struct Trace {
  std::vector<double> e;    ///< true |p_D - p_P| (m)
  std::vector<double> tau;  ///< max_i |tau_i| (N m)
  std::vector<double> w;    ///< weight norm
  std::vector<std::uint32_t> flags;
  bool finite = true;  ///< torque and plant state finite at every step
  double dt = 1e-3;

  /// Step index of time t, clamped to [0, size()].
  std::int64_t index(double t) const {
    if (!(t > 0)) return 0;
    if (!(t < static_cast<double>(size()) * dt)) return size();
    return static_cast<std::int64_t>(std::llround(t / dt));
  }
  std::int64_t size() const { return static_cast<std::int64_t>(e.size()); }

  double max_tau(double from = 0, double to = 1e300) const { return max_of(tau, from, to); }
  double max_w() const { return max_of(w, 0, 1e300); }
  double max_e(double from, double to = 1e300) const { return max_of(e, from, to); }
  double mean_e(double from, double to = 1e300) const {
    double s = 0;
    std::int64_t n = 0;
    for (std::int64_t k = index(from); k < std::min(size(), index(to)); ++k, ++n) s += e[k];
    return n ? s / static_cast<double>(n) : 0.0;
  }
  /// Steps in [from, to) whose status has `f`.
  std::int64_t count(Fault f, double from = 0, double to = 1e300) const {
    std::int64_t n = 0;
    for (std::int64_t k = index(from); k < std::min(size(), index(to)); ++k)
      if (flags[k] & static_cast<std::uint32_t>(f)) ++n;
    return n;
  }
  /// Steps in [from, to) with a degraded status (input/output fault, weight reset).
  std::int64_t degraded(double from = 0, double to = 1e300) const {
    std::int64_t n = 0;
    for (std::int64_t k = index(from); k < std::min(size(), index(to)); ++k)
      if (StepStatus{flags[k]}.degraded()) ++n;
    return n;
  }
  /// First time >= from at which |e| stays below `level` until the end (inf if never).
  double settles_below(double level, double from = 0) const {
    std::int64_t last_bad = index(from) - 1;
    for (std::int64_t k = index(from); k < size(); ++k)
      if (!(e[k] < level)) last_bad = k;
    if (last_bad == size() - 1) return std::numeric_limits<double>::infinity();
    return static_cast<double>(last_bad + 1) * dt;
  }

 private:
  double max_of(const std::vector<double>& v, double from, double to) const {
    double m = 0;
    for (std::int64_t k = index(from); k < std::min(size(), index(to)); ++k) {
      if (!std::isfinite(v[k])) return std::numeric_limits<double>::infinity();
      m = std::max(m, v[k]);
    }
    return m;
  }
};

/// Seconds after t_end from which |e_f| <= |e_n| + delta holds at every later
/// step of the run (0 if it always holds; infinity if it fails at the last step).
double recovery_time(const Trace& f, const Trace& n, double t_end, double delta) {
  std::int64_t last_bad = -1;
  const std::int64_t k0 = f.index(t_end), k1 = std::min(f.size(), n.size());
  for (std::int64_t k = k0; k < k1; ++k)
    if (!(f.e[k] <= n.e[k] + delta)) last_bad = k;
  if (f.size() < n.size() || last_bad == k1 - 1) return std::numeric_limits<double>::infinity();
  return last_bad < 0 ? 0.0 : static_cast<double>(last_bad + 1 - k0) * f.dt;
}

/// Seconds after t_end until |e| stays below the nominal run's peak after its
/// transient (max |e| over t >= 5 s) plus `margin`: recovery in absolute terms,
/// for faults after which the networks have learnt something else and the run
/// does not return to the nominal one step for step.
double settle_time(const Trace& f, const Trace& n, double t_end, double margin) {
  return f.settles_below(n.max_e(5.0) + margin, t_end) - t_end;
}

/// Mean |e| over the last 5 s of the faulted run minus the nominal run's.
double tail_excess(const Trace& f, const Trace& n) {
  const double t = static_cast<double>(f.size()) * f.dt - 5.0;
  return f.mean_e(t) - n.mean_e(t);
}

struct NoHook {
  template <class Loop>
  void operator()(Loop&, std::int64_t) const noexcept {}
};

/// Run `loop` for `seconds`; `filter(k, m)` corrupts measurements, `hook(loop, k)`
/// runs before step k (e.g. to change the plant). Stops at the first non-finite state.
template <class Loop, class Filter = ExactMeasurement, class Hook = NoHook>
Trace simulate(Loop& loop, double seconds, Filter filter = Filter{}, Hook hook = Hook{}) {
  loop.set_log_true_f(false);
  Trace tr;
  tr.dt = static_cast<double>(loop.dt());
  const std::int64_t n = std::llround(seconds / tr.dt);
  tr.e.reserve(n);
  tr.tau.reserve(n);
  tr.w.reserve(n);
  tr.flags.reserve(n);
  for (std::int64_t k = 0; k < n; ++k) {
    hook(loop, k);
    const auto& r = loop.step(filter);
    tr.e.push_back(static_cast<double>((r.ref.p - r.p_P).norm()));
    tr.tau.push_back(static_cast<double>(r.control.tau.cwiseAbs().maxCoeff()));
    tr.w.push_back(static_cast<double>(r.weight_norm));
    tr.flags.push_back(r.control.status.flags);
    if (!r.control.tau.allFinite() || !loop.state_finite()) {
      tr.finite = false;
      break;
    }
  }
  return tr;
}

const char* name(TrajectoryKind k) {
  return k == TrajectoryKind::Line ? "line" : k == TrajectoryKind::Circle ? "circle" : "figure8";
}

/// The paper's Section 4 set-up (slips, tau_d, Mhat = 0.8 M, K = 6, Lambda = 2).
template <class Scalar = double>
ClosedLoop<Scalar, Asmc<Scalar>> paper_loop(TrajectoryKind k, const AsmcConfig<Scalar>& cfg = paper_asmc<Scalar>(),
                                            const SlipProfile<Scalar>& slip = paper::slip<Scalar>(),
                                            const Disturbance<Scalar>& dist = paper::disturbance<Scalar>()) {
  return ClosedLoop<Scalar, Asmc<Scalar>>(SlippingWmr<Scalar>(paper::robot<Scalar>(), slip, dist), Asmc<Scalar>(cfg),
                                          Trajectory<Scalar>::of(k));
}

/// The unfaulted run, computed once per trajectory and scalar.
template <class Scalar = double>
const Trace& nominal(TrajectoryKind k) {
  static Trace cache[3];
  static bool done[3] = {false, false, false};
  const int i = static_cast<int>(k);
  if (!done[i]) {
    auto loop = paper_loop<Scalar>(k);
    cache[i] = simulate(loop, kRunTime);
    done[i] = true;
  }
  return cache[i];
}

void report(const std::string& what, const Trace& f, const Trace& n, double t_end, double delta) {
  if (!verbose()) return;
  std::printf(
      "%-48s finite %d  max|tau| %8.3f (after fault %8.3f)  max w %.3f  flags-steps: in %lld out %lld "
      "singH %lld lim %lld clamp %lld  peak |e| after fault %.4f  recovery(+%.3g m) %.3f s  settle(<%.3f m) %.3f s  "
      "tail excess %.4f m\n",
      what.c_str(), f.finite, f.max_tau(), f.max_tau(kFaultTime), f.max_w(),
      static_cast<long long>(f.count(Fault::NonFiniteInput)), static_cast<long long>(f.count(Fault::NonFiniteOutput)),
      static_cast<long long>(f.count(Fault::SingularH)), static_cast<long long>(f.count(Fault::TorqueLimited)),
      static_cast<long long>(f.count(Fault::WeightClamped)), f.max_e(t_end), delta, recovery_time(f, n, t_end, delta),
      n.max_e(5.0) + 0.05, settle_time(f, n, t_end, 0.05), tail_excess(f, n));
}

/// The common safeguard checks: finite everywhere, torque and weights bounded.
void require_bounded(const Trace& f, double tau_bound, double from = 0) {
  REQUIRE(f.finite);
  CHECK(f.max_tau(from) <= tau_bound);
  CHECK(f.max_w() <= kWeightBound);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Set measurement entry `i` (0..7: pose x, y, theta, pose rate x, y, theta, wheel R, L) to v.
template <class Scalar>
void corrupt(Measurement<Scalar>& m, int i, Scalar v) {
  if (i < 3)
    m.pose[i] = v;
  else if (i < 6)
    m.pose_rate[i - 3] = v;
  else
    m.wheel_rates[i - 6] = v;
}

/// Actuator whose torque is clipped to |tau_i| <= limit during [t_on, t_off)
/// (motor derating, a tripped driver at limit 0) without the controller knowing.
template <class Inner>
class DeratedActuator {
 public:
  using Scalar = double;
  using Config = typename Inner::Config;
  static constexpr bool kEstimatesF = Inner::kEstimatesF;

  DeratedActuator(const Inner& inner, double t_on, double t_off, double limit, double dt = 1e-3)
      : inner_(inner), k_on_(std::llround(t_on / dt)), k_off_(std::llround(t_off / dt)), limit_(limit) {}

  void reset() noexcept {
    inner_.reset();
    k_ = 0;
  }
  StepStatus step(const Measurement<double>& m, const TrajectoryPoint<double>& ref,
                  ControlOutput<double>& out) noexcept {
    const StepStatus st = inner_.step(m, ref, out);
    if (k_ >= k_on_ && k_ < k_off_) out.tau = out.tau.cwiseMax(-limit_).cwiseMin(limit_);
    ++k_;
    return st;
  }
  const Config& config() const noexcept { return inner_.config(); }
  const TrackingState<double>& tracking() const noexcept { return inner_.tracking(); }
  const Matrix2<double>& M_hat_inverse() const noexcept { return inner_.M_hat_inverse(); }
  double weight_norm() const noexcept { return inner_.weight_norm(); }

 private:
  Inner inner_;
  std::int64_t k_on_, k_off_, k_ = 0;
  double limit_;
};

/// Initial heading that puts the first target point p_D(0) at `bearing_deg`
/// in the robot frame (0 = straight ahead, 180 = behind, +90 = left).
StateVector<double> start_with_target_at(TrajectoryKind k, double bearing_deg) {
  const Vector2<double> pd = Trajectory<double>::of(k)(0.0).p;
  StateVector<double> x0 = StateVector<double>::Zero();
  x0[state::kTheta] = std::atan2(pd.y(), pd.x()) - bearing_deg * kPi / 180.0;
  return x0;
}

}  // namespace

// ---------------------------------------------------------------------------
// Non-finite measurements
// ---------------------------------------------------------------------------

TEST_CASE("one NaN or Inf measurement entry for one step: reported, torque held, nothing learnt, no trace left",
          "[faults]") {
  // Measured: the run is bit-identical to the nominal one up to the fault and
  // stays within 0.1 mm of it afterwards (one held 1 ms torque).
  const Trace& n = nominal(TrajectoryKind::Circle);
  for (double bad : {kNaN, kInf, -kInf}) {
    for (int field = 0; field < 8; ++field) {
      auto loop = paper_loop(TrajectoryKind::Circle);
      std::vector<double> w_at;
      ControlVector<double> tau_before = ControlVector<double>::Zero(), tau_at = ControlVector<double>::Zero();
      const Trace f = simulate(
          loop, kRunTime,
          [&](std::int64_t k, Measurement<double>& m) {
            if (k == kFaultStep) corrupt(m, field, bad);
          },
          [&](auto& l, std::int64_t k) {
            if (k == kFaultStep) {
              tau_before = l.last().control.tau;
              w_at.push_back(l.controller().weight_norm());
            }
            if (k == kFaultStep + 1) {
              tau_at = l.last().control.tau;
              w_at.push_back(l.controller().weight_norm());
            }
          });
      INFO("entry " << field << " = " << bad);
      report("1 step, entry " + std::to_string(field) + " = " + std::to_string(bad), f, n, kFaultTime, 1e-4);
      require_bounded(f, 65.0);  // the nominal peak (62.5 N m at t = 0)
      CHECK(f.count(Fault::NonFiniteInput) == 1);
      CHECK(f.flags[kFaultStep] & static_cast<std::uint32_t>(Fault::NonFiniteInput));
      CHECK(f.degraded() == 1);
      CHECK(tau_at == tau_before);  // the last good torque is held
      REQUIRE(w_at.size() == 2);
      CHECK(w_at[1] == w_at[0]);  // no weight update from garbage
      CHECK(recovery_time(f, n, kFaultTime + 0.001, 1e-4) == 0.0);
    }
  }
}

TEMPLATE_TEST_CASE("a burst of NaN/Inf measurements: reported every step, torque held, recovery after the burst",
                   "[faults]", double, float) {
  using S = TestType;
  // Each burst step corrupts 1-3 random entries with NaN, +Inf or -Inf (SplitMix64, seed 4).
  // Measured (double and float alike): within 1 cm of the nominal run at every
  // step after a 200 ms and a 1 s burst (the held torque is a good one: the
  // robot coasts on it); peak |e| after the burst 0.12 m. Bounds: within 1 cm
  // of the nominal run within 2 s of the end; peak |e| after the burst below
  // 0.3 m (the nominal peak after 5 s is 0.22 m).
  auto nloop = paper_loop<S>(TrajectoryKind::Circle);
  const Trace n = simulate(nloop, kRunTime);
  for (double burst : {0.2, 1.0}) {
    const std::int64_t len = std::llround(burst * 1000);
    SplitMix64 rng(4);
    auto loop = paper_loop<S>(TrajectoryKind::Circle);
    ControlVector<S> held = ControlVector<S>::Zero();
    bool torque_held = true, weights_frozen = true;
    S w_before = 0;
    const Trace f = simulate(
        loop, kRunTime,
        [&](std::int64_t k, Measurement<S>& m) {
          if (k < kFaultStep || k >= kFaultStep + len) return;
          const int hits = 1 + static_cast<int>(rng.next() % 3);
          for (int h = 0; h < hits; ++h) {
            const std::uint64_t r = rng.next();
            const S vals[] = {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity(),
                              -std::numeric_limits<S>::infinity()};
            corrupt(m, static_cast<int>(r % 8), vals[(r >> 8) % 3]);
          }
        },
        [&](auto& l, std::int64_t k) {
          if (k == kFaultStep) {
            held = l.last().control.tau;
            w_before = l.controller().weight_norm();
          }
          if (k > kFaultStep && k <= kFaultStep + len) {
            torque_held = torque_held && l.last().control.tau == held;
            weights_frozen = weights_frozen && l.controller().weight_norm() == w_before;
          }
        });
    const double t_end = kFaultTime + burst;
    INFO("burst " << burst << " s, " << sizeof(S) * 8 << "-bit");
    report("NaN/Inf burst " + std::to_string(burst) + " s, " + std::to_string(sizeof(S) * 8) + "-bit", f, n, t_end,
           0.01);
    require_bounded(f, 65.0);
    CHECK(f.max_tau(kFaultTime) <= 15.0);  // the held torque is an ordinary one (steady peak 7.4 N m)
    CHECK(f.count(Fault::NonFiniteInput) == len);
    CHECK(f.count(Fault::NonFiniteInput, kFaultTime, t_end) == len);
    CHECK(f.degraded() == len);
    CHECK(torque_held);
    CHECK(weights_frozen);
    CHECK(f.max_e(t_end) < 0.3);
    CHECK(recovery_time(f, n, t_end, 0.01) <= 2.0);
  }
}

TEST_CASE("the feedback-linearisation baseline also holds its torque through a NaN burst", "[faults]") {
  ClosedLoop<double, FeedbackLinearization<double>> nl(paper_plant(), FeedbackLinearization<double>(paper_fl()),
                                                       Trajectory<double>::circle());
  const Trace n = simulate(nl, kRunTime);
  ClosedLoop<double, FeedbackLinearization<double>> fl(paper_plant(), FeedbackLinearization<double>(paper_fl()),
                                                       Trajectory<double>::circle());
  const Trace f = simulate(fl, kRunTime, [](std::int64_t k, Measurement<double>& m) {
    if (k >= kFaultStep && k < kFaultStep + 200) m.pose_rate[0] = kNaN;
  });
  report("FL: NaN burst 0.2 s", f, n, kFaultTime + 0.2, 0.01);
  REQUIRE(f.finite);
  CHECK(f.count(Fault::NonFiniteInput) == 200);
  CHECK(f.max_tau(kFaultTime) <= 15.0);
  CHECK(recovery_time(f, n, kFaultTime + 0.2, 0.01) <= 2.0);
}

// ---------------------------------------------------------------------------
// Stale measurements
// ---------------------------------------------------------------------------

TEST_CASE("a stale (frozen) measurement: torque bounded, weights bounded, recovery after it ends", "[faults]") {
  // The measurement of t = 20 s is repeated for 100 ms / 500 ms (a hung
  // localisation or encoder driver). Measured: back within 1 cm of the nominal
  // run 0 s / 0.7 s after the freeze ends; max |tau| after 20 s 4.1 / 12.1 N m.
  // Bounds: recovery within 4 s, |tau| <= 20 N m after 20 s.
  // (A 1 s freeze also recovers but drives |e| to 1.4 m and |tau| to 360 N m.)
  const Trace& n = nominal(TrajectoryKind::Circle);
  for (double len : {0.1, 0.5}) {
    const std::int64_t steps = std::llround(len * 1000);
    auto loop = paper_loop(TrajectoryKind::Circle);
    Measurement<double> frozen;
    const Trace f = simulate(loop, kRunTime, [&](std::int64_t k, Measurement<double>& m) {
      if (k == kFaultStep) frozen = m;
      if (k > kFaultStep && k < kFaultStep + steps) m = frozen;
    });
    INFO("stale for " << len << " s");
    report("stale " + std::to_string(len) + " s", f, n, kFaultTime + len, 0.01);
    require_bounded(f, 65.0);
    CHECK(f.max_tau(kFaultTime) <= 20.0);
    CHECK(f.degraded() == 0);  // a stale value is finite: the law runs on it
    CHECK(recovery_time(f, n, kFaultTime + len, 0.01) <= 4.0);
  }
}

// A hung sensor repeats its last sample bit for bit: Asmc::step reports
// Fault::StaleInput (pose, pose rate and wheel rates bit-identical to the
// previous step's while the reference moves) and does not learn from it.
TEST_CASE("a stale measurement is reported through the status", "[faults]") {
  auto loop = paper_loop(TrajectoryKind::Circle);
  Measurement<double> frozen;
  const Trace f = simulate(loop, kFaultTime + 1.0, [&](std::int64_t k, Measurement<double>& m) {
    if (k == kFaultStep) frozen = m;
    if (k > kFaultStep && k < kFaultStep + 100) m = frozen;
  });
  std::int64_t reported = 0;
  for (std::int64_t k = kFaultStep + 1; k < kFaultStep + 100; ++k)
    reported += (f.flags[k] & static_cast<std::uint32_t>(Fault::StaleInput)) != 0;
  CHECK(reported == 99);
}

// ---------------------------------------------------------------------------
// Finite outliers (a wild sample that is not NaN)
// ---------------------------------------------------------------------------

// Missing behaviour. One finite wild sample (a 1 km localisation jump, a
// 1e6 rad/s encoder spike) makes the law command ~1e23 N m; with the default
// configuration the plant state becomes NaN within milliseconds. With an
// actuator limit (tau_max = 50 N m) the state stays finite, but the weight
// update on that sample (s and the network input are huge) throws the
// weights to the norm bound (1e4) and tracking is lost (|e| > 1 m at 40 s).
// Proposed fix (include/wmr/asmc.hpp, Asmc::step): skip the weight update
// (eq. 30) on a step whose unsaturated torque exceeds tau_max (anti-windup;
// see also "actuator saturation" below). Measured with that change: the run
// is back on the nominal one (mean |e| over 35-40 s 3.1 cm, max weight norm 2.41).
TEST_CASE("a one-sample finite outlier with an actuator limit: weights bounded, recovery", "[faults]") {
  AsmcConfig<double> cfg = paper_asmc();
  cfg.tau_max = 50;
  auto nl = paper_loop(TrajectoryKind::Circle, cfg);
  const Trace n = simulate(nl, kRunTime);
  struct Glitch {
    const char* what;
    int field;
    double value;
  };
  for (const Glitch& g : {Glitch{"localisation jump x + 1 km", 0, 1e3}, Glitch{"encoder spike 1e6 rad/s", 6, 1e6}}) {
    auto loop = paper_loop(TrajectoryKind::Circle, cfg);
    const Trace f = simulate(loop, kRunTime, [&](std::int64_t k, Measurement<double>& m) {
      if (k == kFaultStep) corrupt(m, g.field, g.field == 0 ? m.pose[0] + g.value : g.value);
    });
    INFO(g.what);
    report(std::string("outlier: ") + g.what, f, n, kFaultTime, 0.02);
    require_bounded(f, 50.0);
    CHECK(recovery_time(f, n, kFaultTime, 0.02) <= 10.0);
  }
}

// ---------------------------------------------------------------------------
// The target behind the robot: zeta1 crosses 0 and h is singular (Remark 2)
// ---------------------------------------------------------------------------

TEST_CASE("target straight behind the robot: zeta1 crosses 0, SingularH reported, the robot turns and tracks",
          "[faults]") {
  // Circle, robot heading away from p_D(0) (zeta = (-2.83, 0)). Measured:
  // SingularH on 284 steps (105 with tau_max = 50), all in the first seconds;
  // max |tau| 662 N m without a limit; |e| < 0.2 m from 1.5 s (6.4 s with
  // tau_max = 50) on; mean |e| over 35-40 s 3.8 cm (4.0 cm). Bounds: |tau|
  // <= 1000 N m (no limit) resp. 50; |e| < 0.2 m from 12 s on; mean |e| over
  // 35-40 s < 6 cm.
  for (double tau_max : {kInf, 50.0}) {
    AsmcConfig<double> cfg = paper_asmc();
    cfg.tau_max = tau_max;
    auto loop = paper_loop(TrajectoryKind::Circle, cfg);
    loop.reset(start_with_target_at(TrajectoryKind::Circle, 180));
    double zeta1_first = 0, zeta1_last = 0;
    const Trace f = simulate(loop, kRunTime, ExactMeasurement{}, [&](auto& l, std::int64_t k) {
      if (k == 0) return;
      const double z1 = l.controller().tracking().zeta[0];
      if (k == 1) zeta1_first = z1;
      zeta1_last = z1;
    });
    INFO("tau_max " << tau_max);
    report("target behind, tau_max " + std::to_string(tau_max), f, nominal(TrajectoryKind::Circle), 0, 0.02);
    require_bounded(f, std::isfinite(tau_max) ? tau_max : 1000.0);
    CHECK(zeta1_first < -2.0);
    CHECK(zeta1_last > 0.25);  // zeta1 went through 0 to near C = 0.5
    CHECK(f.count(Fault::SingularH) > 0);
    CHECK(f.count(Fault::SingularH, 5.0) == 0);  // only while turning
    CHECK(f.degraded() == 0);
    CHECK(f.settles_below(0.2) <= 12.0);
    CHECK(f.mean_e(35.0) < 0.06);
  }
}

// Bug. A target abeam of the robot (zeta1 = 0 at t = 0) or a little behind
// it makes the default ASMC diverge: h^-1 is regularised (|zeta1| >= 0.05 m)
// but stays ~500 times larger than at the equilibrium, the law commands up to
// 1e14 N m and the plant state is NaN within 0.1-1.3 s. A larger floor alone
// (0.2, 0.5 m) or freezing the tuning while SingularH does not prevent it:
// only a torque limit does. With tau_max = 50 the state stays finite, but the
// networks wind up to the weight-norm bound (1e4) during the saturated turn
// for bearing +90 deg (|e| ~500 m at 40 s) and bearing -90 deg ends at 0.9 m.
// Proposed fix (include/wmr/asmc.hpp): (1) anti-windup: in Asmc::step, skip
// the weight update (eq. 30) when the unsaturated torque exceeds tau_max
// (still commit the wavelet memory); (2) a finite default AsmcConfig::tau_max
// (e.g. 100 N m; a sim without a limit can still pass infinity), so that the
// default configuration cannot command unbounded torque. Measured with (1)
// and tau_max = 50: |e| < 0.2 m from 19.2 s (bearing -90), 12.8 s (+90),
// 17.1 s (-107) on, max weight norm 2.6; with (1) and tau_max = 100 every
// case below stays finite with |tau| <= 100 N m.
// Without a torque limit (the paper's law) a start with the target abeam or
// behind is outside the method's domain (Remark 2: h is singular at zeta1 = 0):
// the regularised law commands torques the plant cannot survive. Firmware sets
// tau_max; with it, and with no learning while saturated or regularised, the
// robot turns round and recovers.
TEST_CASE("target abeam or behind-right with a torque limit: bounded torque, recovery", "[faults]") {
  for (double bearing : {90.0, -90.0, -107.0}) {
    SECTION("tau_max = 50 N m, bearing " + std::to_string(bearing)) {
      AsmcConfig<double> cfg = paper_asmc();
      cfg.tau_max = 50;
      auto loop = paper_loop(TrajectoryKind::Circle, cfg);
      loop.reset(start_with_target_at(TrajectoryKind::Circle, bearing));
      const Trace f = simulate(loop, kRunTime);
      report("abeam/behind (tau_max 50), bearing " + std::to_string(bearing), f, nominal(TrajectoryKind::Circle), 0,
             0.02);
      require_bounded(f, 50.0);
      CHECK(f.count(Fault::SingularH) > 0);
      CHECK(f.settles_below(0.2) <= 30.0);
    }
  }
}

// ---------------------------------------------------------------------------
// Slip far beyond the paper's
// ---------------------------------------------------------------------------

TEST_CASE("slip 5x and 20x the paper profile: bounded during the patch, recovery after it", "[faults]") {
  // The slippery patch is 5-15 s; 20x means 3 m/s of longitudinal and 1 m/s of
  // lateral slip at the patch peak. Run 60 s. Measured (circle / figure-eight):
  // peak |e| after 5 s 0.17/0.17 m (5x), 0.18/0.24 m (20x). 5x: within 5 cm of
  // the nominal run as soon as the patch ends. 20x: below the nominal run's
  // own peak + 5 cm (0.27/0.25 m) as soon as the patch ends, mean |e| over the
  // last 5 s 2.6/-1.6 cm off the nominal; step for step within 5 cm of the
  // nominal run only after 39/40 s (the networks learnt another compensation).
  // Bounds: peak |e| < 0.5 m, |tau| <= 30 N m after 1 s; 5x: within 5 cm of
  // the nominal within 5 s; 20x: below its peak + 5 cm within 10 s, tail
  // excess < 5 cm.
  const double run = 60.0;
  for (TrajectoryKind k : {TrajectoryKind::Circle, TrajectoryKind::FigureEight}) {
    auto nl = paper_loop(k);
    const Trace n = simulate(nl, run);
    for (double scale : {5.0, 20.0}) {
      auto loop = paper_loop(k, paper_asmc(), SlipProfile<double>::paper().scaled(scale));
      const Trace f = simulate(loop, run);
      INFO(name(k) << ", slip x" << scale);
      report(std::string(name(k)) + ", slip x" + std::to_string(scale), f, n, 15.0, 0.05);
      require_bounded(f, 100.0);
      CHECK(f.max_tau(1.0) <= 30.0);
      CHECK(f.degraded() == 0);
      CHECK(f.max_e(5.0) < 0.5);
      if (scale < 10) {
        CHECK(recovery_time(f, n, 15.0, 0.05) <= 5.0);
      } else {
        CHECK(settle_time(f, n, 15.0, 0.05) <= 10.0);
        CHECK(tail_excess(f, n) < 0.05);
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Disturbance step of 10x
// ---------------------------------------------------------------------------

namespace {
const Vector2<double> kTenfoldStep(27.0, 22.5);  ///< takes tau_d from [3, 2.5] + ripple to 10x the paper's offsets
}

TEST_CASE("a 10x disturbance torque for 1 s and 5 s: bounded, recovery after it ends", "[faults]") {
  // tau_d jumps from [3 + sin, 2.5 + cos] to [30 + sin, 25 + cos] N m at 20 s
  // and back after 1 s / 5 s (the plant is swapped back). Run 60 s. Measured
  // (circle / line): peak |e| 1.1/1.1 m (1 s pulse), 1.4/1.1 m (5 s); max |tau|
  // after the step 33/34 N m; max weight norm 2.5. 1 s pulse: within 2 cm of
  // the nominal run 3.0/5.1 s after the end. 5 s pulse: below the nominal
  // peak + 5 cm 1.1/5.4 s after the end, mean |e| over the last 5 s 3.8/1.7 cm
  // above the nominal. Bounds: peak |e| < 2.5 m, |tau| <= 100 N m; 1 s: within
  // 2 cm of the nominal within 10 s; 5 s: settled within 12 s, tail excess < 8 cm.
  const double run = 60.0;
  for (TrajectoryKind k : {TrajectoryKind::Circle, TrajectoryKind::Line}) {
    auto nl = paper_loop(k);
    const Trace n = simulate(nl, run);
    for (double len : {1.0, 5.0}) {
      auto loop = paper_loop(k, paper_asmc(), SlipProfile<double>::paper(),
                             Disturbance<double>::paper().with_step(kFaultTime, kTenfoldStep));
      const std::int64_t k_end = std::llround((kFaultTime + len) * 1000);
      const Trace f = simulate(loop, run, ExactMeasurement{}, [&](auto& l, std::int64_t step) {
        if (step == k_end) l.plant().set_model(paper::model<double>());
      });
      INFO(name(k) << ", 10x disturbance for " << len << " s");
      report(std::string(name(k)) + ", 10x tau_d for " + std::to_string(len) + " s", f, n, kFaultTime + len, 0.02);
      require_bounded(f, 100.0);
      CHECK(f.max_tau(kFaultTime) <= 100.0);
      CHECK(f.degraded() == 0);
      CHECK(f.max_e(kFaultTime) < 2.5);
      if (len < 2) {
        CHECK(recovery_time(f, n, kFaultTime + len, 0.02) <= 10.0);
      } else {
        CHECK(settle_time(f, n, kFaultTime + len, 0.05) <= 12.0);
        CHECK(tail_excess(f, n) < 0.08);
      }
    }
  }
}

TEST_CASE("a permanent 10x disturbance step: the loop stays bounded", "[faults]") {
  // Not rejected: with sigma-modification and Gamma = 0.005 the networks do
  // not absorb a 30 N m offset; |e| settles at 0.4 m (circle), 1.8 m
  // (figure-eight), 7 cm after 60 s (line) -- the baseline FL sits at 1.7 m.
  // On the line the push makes zeta1 cross 0 (SingularH on 124 steps) and the
  // unlimited law peaks at 600 N m. Asserted: finite, |tau| <= 1000 N m,
  // weights <= kWeightBound, |e| < 2.5 m over the 60 s after the step.
  for (TrajectoryKind k : {TrajectoryKind::Circle, TrajectoryKind::Line, TrajectoryKind::FigureEight}) {
    auto loop = paper_loop(k, paper_asmc(), SlipProfile<double>::paper(),
                           Disturbance<double>::paper().with_step(kFaultTime, kTenfoldStep));
    const Trace f = simulate(loop, 80.0);
    INFO(name(k));
    report(std::string(name(k)) + ", permanent 10x tau_d step", f, nominal(k), kFaultTime, 0.02);
    require_bounded(f, 1000.0);
    CHECK(f.max_e(kFaultTime) < 2.5);
  }
}

// ---------------------------------------------------------------------------
// Actuator saturation
// ---------------------------------------------------------------------------

TEST_CASE("torque limit tau_max = 50 N m: never exceeded, reported exactly when it bites, tracking unchanged",
          "[faults]") {
  // The initial error (2.5 m) asks for up to 62.5 (circle), 86 (line) N m.
  // Measured: limited on the first steps only; mean |e| over 35-40 s equal to
  // the unlimited run's within 0.4 cm (line 2.35 vs 2.53 cm).
  for (TrajectoryKind k : {TrajectoryKind::Circle, TrajectoryKind::Line, TrajectoryKind::FigureEight}) {
    AsmcConfig<double> cfg = paper_asmc();
    cfg.tau_max = 50;
    auto loop = paper_loop(k, cfg);
    bool flag_matches = true;
    const Trace f = simulate(loop, kRunTime, ExactMeasurement{}, [&](auto& l, std::int64_t step) {
      if (step == 0) return;
      const auto& r = l.last();
      const bool at_limit = r.control.tau.cwiseAbs().maxCoeff() == 50.0;
      flag_matches = flag_matches && at_limit == r.control.status.has(Fault::TorqueLimited);
    });
    const Trace& n = nominal(k);
    INFO(name(k));
    report(std::string(name(k)) + ", tau_max 50", f, n, 5.0, 0.02);
    require_bounded(f, 50.0);
    CHECK(f.count(Fault::TorqueLimited) > 0);
    CHECK(f.count(Fault::TorqueLimited, 1.0) == 0);
    CHECK(flag_matches);
    CHECK(std::fabs(f.mean_e(35.0) - n.mean_e(35.0)) < 0.01);
  }
}

// Bug: integrator (weight) wind-up under saturation. A limit of 10 N m is
// above what tracking needs after the transient (peak 7.4 N m on the circle,
// 4.9 on the figure-eight) -- the untuned law (Gamma = 0) tracks with it --
// but the networks keep adapting on the saturated steps, wind up to the norm
// bound (1e4, i.e. 14142 for both) and the robot loses the target (|e| 28 m
// circle, 200 m line, 25 m figure-eight at 40 s). Proposed fix
// (include/wmr/asmc.hpp, Asmc::step): no weight update on a step whose
// unsaturated torque exceeds tau_max. Measured with it: max weight norm 2.41,
// |e| < 0.2 m from 4.7 s (circle), 4.7 s (line), 3.6 s (figure-eight) on.
TEST_CASE("a tight torque limit (10 N m) does not wind up the weights", "[faults]") {
  for (TrajectoryKind k : {TrajectoryKind::Circle, TrajectoryKind::Line, TrajectoryKind::FigureEight}) {
    AsmcConfig<double> cfg = paper_asmc();
    cfg.tau_max = 10;
    auto loop = paper_loop(k, cfg);
    const Trace f = simulate(loop, kRunTime);
    INFO(name(k));
    report(std::string(name(k)) + ", tau_max 10", f, nominal(k), 5.0, 0.02);
    require_bounded(f, 10.0);
    CHECK(f.count(Fault::TorqueLimited) > 0);
    CHECK(f.settles_below(0.2) <= 10.0);
  }
}

TEST_CASE("actuator derating the controller does not know about: bounded, recovery after it ends", "[faults]") {
  // The drive delivers at most 0 N m (a tripped driver) or 2 N m (below the
  // 3 N m disturbance) for 0.5 s / 2 s from 20 s on; the controller sees only
  // the consequences. Measured (circle): peak |e| 2.6 m (0 N m, 2 s), then
  // |tau| up to 138 N m to catch up; back within 2 cm of the nominal run 5.0 s
  // after (0 N m, 2 s), at most 1.6 s in the other cases. Bounds: |tau| <= 300
  // N m, recovery within 10 s.
  const Trace& n = nominal(TrajectoryKind::Circle);
  for (double limit : {0.0, 2.0}) {
    for (double len : {0.5, 2.0}) {
      using Derated = DeratedActuator<Asmc<double>>;
      ClosedLoop<double, Derated> loop(paper_plant(),
                                       Derated(Asmc<double>(paper_asmc()), kFaultTime, kFaultTime + len, limit),
                                       Trajectory<double>::circle());
      const Trace f = simulate(loop, kRunTime);
      INFO("limit " << limit << " N m for " << len << " s");
      report("derated to " + std::to_string(limit) + " N m for " + std::to_string(len) + " s", f, n, kFaultTime + len,
             0.02);
      require_bounded(f, 300.0);
      CHECK(f.max_tau(kFaultTime, kFaultTime + len) <= limit);  // what the plant got
      CHECK(f.degraded() == 0);
      CHECK(recovery_time(f, n, kFaultTime + len, 0.02) <= 10.0);
    }
  }
}

TEST_CASE("a 10x disturbance from the start with a torque limit stays finite and bounded", "[faults]") {
  // tau_d = 10x the paper's from t = 0 pushes the robot back until zeta1
  // crosses 0; without a limit the law then commands ~1e35 N m (outside the
  // method's domain, as above). With tau_max = 50 it stays finite and bounded.
  AsmcConfig<double> cfg = paper_asmc();
  cfg.tau_max = 50;
  auto loop =
      paper_loop(TrajectoryKind::Circle, cfg, SlipProfile<double>::paper(), Disturbance<double>::paper().scaled(10));
  const Trace f = simulate(loop, kRunTime);
  report("circle, 10x tau_d from t = 0 (tau_max 50)", f, nominal(TrajectoryKind::Circle), 0, 0.02);
  require_bounded(f, 50.0);
  CHECK(f.max_e(10.0) < 2.5);
}
