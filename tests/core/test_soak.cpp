// Long runs (issue 4): one hour of simulated time -- 3.6 million 1 ms control
// steps -- on the circle and the figure-eight, with the paper's slippery patch
// repeating every 40 s (SlipProfile::paper().repeating(40)) and the paper's
// disturbance, in double; the circle also for 20 minutes in float (the
// firmware scalar).
// Logging off and the true f not computed: one step costs ~1.1 us (Release),
// so each hour runs in about 4 s.
//
// Asserted, per step: finite torque and state, no degraded status, t_k taken
// from the integer step count (exactly k dt in double; within half an ulp of
// k dt in float: no accumulated drift). Per 40 s period (one slip cycle):
// max and mean |e|, max |tau|, max weight norm; the last ten periods must be
// no worse than periods 2-11 (no slow drift of error or weights) and
// everything stays below stated bounds.
//
// WMR_SOAK_SECONDS (at least 480) sets the length of every case, e.g. shorter
// under valgrind; WMR_TEST_VERBOSE=1 prints the per-period figures.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim_helpers.hpp"

using namespace wmr_test;

namespace {

constexpr double kPeriod = 40.0;  ///< s: slip cycle and the bin of the statistics

double soak_seconds(double default_seconds) {
  const char* v = std::getenv("WMR_SOAK_SECONDS");
  if (!v || !*v) return default_seconds;
  const double s = std::atof(v);
  return std::isfinite(s) && s >= 12 * kPeriod ? std::floor(s / kPeriod) * kPeriod : 12 * kPeriod;
}

bool verbose() {
  const char* v = std::getenv("WMR_TEST_VERBOSE");
  return v && *v && std::string(v) != "0";
}

struct Period {
  double max_e = 0, sum_e = 0, max_tau = 0, max_w = 0;
  std::int64_t n = 0;
  double mean_e() const { return n ? sum_e / static_cast<double>(n) : 0.0; }
};

struct SoakResult {
  std::vector<Period> periods;
  std::int64_t steps = 0;
  std::int64_t bad_steps = 0;       ///< non-finite torque or state
  std::int64_t degraded_steps = 0;  ///< NonFiniteInput/Output, WeightReset
  std::int64_t clamped_steps = 0;   ///< WeightClamped
  std::int64_t t_mismatch = 0;      ///< steps whose t_k is not k dt (see below)
  double max_t_error = 0;           ///< max |t_k - k dt| (s)
  double final_time = 0;
  double final_w = 0;
};

template <class Scalar>
SoakResult soak(TrajectoryKind kind, double seconds) {
  const Trajectory<Scalar> tr =
      kind == TrajectoryKind::Circle ? Trajectory<Scalar>::circle() : Trajectory<Scalar>::figure_eight();
  SlippingWmr<Scalar> plant(paper::robot<Scalar>(), paper::slip<Scalar>().repeating(Scalar(kPeriod)),
                            paper::disturbance<Scalar>());
  ClosedLoop<Scalar, Asmc<Scalar>> loop(plant, Asmc<Scalar>(paper_asmc<Scalar>()), tr);
  loop.set_log_true_f(false);

  const std::int64_t per_period = std::llround(kPeriod * 1000);
  const std::int64_t n = std::llround(seconds * 1000);
  const Scalar dt = loop.dt();
  // float t_k = float(k) * dt is within half an ulp (6e-8 relative) of k dt(float),
  // which is off k * 1e-3 by dt's own representation error (4.7e-8 relative):
  // |t_k - k 1e-3| <= 1.1e-7 t_k, 4e-4 s at 3600 s, whatever the run length
  // before (no accumulation).
  const double t_tol = sizeof(Scalar) == sizeof(double) ? 0.0 : 1.1e-7;
  SoakResult res;
  res.periods.assign(static_cast<std::size_t>(n / per_period), Period{});
  for (std::int64_t k = 0; k < n; ++k) {
    const StepRecord<Scalar>& r = loop.step();
    const bool ok = r.control.tau.allFinite() && loop.state_finite();
    if (!ok) {
      ++res.bad_steps;
      break;
    }
    if (r.control.status.degraded()) ++res.degraded_steps;
    if (r.control.status.has(Fault::WeightClamped)) ++res.clamped_steps;
    const double exact = static_cast<double>(k) * 1e-3;
    const double t_err = std::fabs(static_cast<double>(r.t) - exact);
    res.max_t_error = std::max(res.max_t_error, t_err);
    if (sizeof(Scalar) == sizeof(double) ? !(r.t == Scalar(k) * dt) : !(t_err <= t_tol * exact + 1e-9))
      ++res.t_mismatch;
    Period& p = res.periods[static_cast<std::size_t>(k / per_period)];
    const double e = static_cast<double>((r.ref.p - r.p_P).norm());
    p.max_e = std::max(p.max_e, e);
    p.sum_e += e;
    ++p.n;
    if (r.t >= Scalar(1)) p.max_tau = std::max(p.max_tau, static_cast<double>(r.control.tau.cwiseAbs().maxCoeff()));
    p.max_w = std::max(p.max_w, static_cast<double>(r.weight_norm));
    res.final_w = static_cast<double>(r.weight_norm);
    ++res.steps;
  }
  res.final_time = static_cast<double>(loop.time());
  return res;
}

/// Max (or mean of means) over periods [a, b).
double window_max(const std::vector<Period>& ps, std::size_t a, std::size_t b, double Period::*field) {
  double m = 0;
  for (std::size_t i = a; i < b && i < ps.size(); ++i) m = std::max(m, ps[i].*field);
  return m;
}
double window_mean_e(const std::vector<Period>& ps, std::size_t a, std::size_t b) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = a; i < b && i < ps.size(); ++i, ++n) s += ps[i].mean_e();
  return n ? s / static_cast<double>(n) : 0.0;
}

struct Bounds {
  double max_e;    ///< max |e| after the first period (m)
  double max_tau;  ///< max |tau| after 1 s (N m)
};

template <class Scalar>
void check_soak(TrajectoryKind kind, const char* label, const Bounds& b, double default_seconds = 3600.0) {
  const double seconds = soak_seconds(default_seconds);
  const SoakResult r = soak<Scalar>(kind, seconds);
  const std::vector<Period>& ps = r.periods;
  const std::size_t np = ps.size();
  REQUIRE(np >= 12);
  const double early_max_e = window_max(ps, 1, 11, &Period::max_e),
               late_max_e = window_max(ps, np - 10, np, &Period::max_e);
  const double early_mean_e = window_mean_e(ps, 1, 11), late_mean_e = window_mean_e(ps, np - 10, np);
  const double early_w = window_max(ps, 1, 11, &Period::max_w), late_w = window_max(ps, np - 10, np, &Period::max_w);
  const double max_e = window_max(ps, 1, np, &Period::max_e), max_w = window_max(ps, 0, np, &Period::max_w);
  const double max_tau = window_max(ps, 0, np, &Period::max_tau);
  if (verbose()) {
    std::printf(
        "%s, %.0f s: max |e| %.4f m (periods 2-11 %.4f, last 10 %.4f), mean |e| %.4f -> %.4f m, max |tau| "
        "%.3f N m, max w %.4f (%.4f -> %.4f), final w %.4f, max |t_k - k dt| %.3g s, t_end %.17g\n",
        label, seconds, max_e, early_max_e, late_max_e, early_mean_e, late_mean_e, max_tau, max_w, early_w, late_w,
        r.final_w, r.max_t_error, r.final_time);
    for (std::size_t i = 0; i < np; i += std::max<std::size_t>(1, np / 10))
      std::printf("  period %3zu: max |e| %.4f mean |e| %.4f max |tau| %.3f max w %.4f\n", i + 1, ps[i].max_e,
                  ps[i].mean_e(), ps[i].max_tau, ps[i].max_w);
  }
  INFO(label << ": " << r.steps << " steps; max |e| " << max_e << " m, periods 2-11 " << early_max_e << ", last 10 "
             << late_max_e << "; mean |e| " << early_mean_e << " -> " << late_mean_e << "; max |tau| " << max_tau
             << "; max w " << max_w << " (" << early_w << " -> " << late_w << ")");
  const std::int64_t n = std::llround(seconds * 1000);
  // No NaN, nothing degraded, no weight ever at its bound.
  CHECK(r.bad_steps == 0);
  REQUIRE(r.steps == n);
  CHECK(r.degraded_steps == 0);
  CHECK(r.clamped_steps == 0);
  // t from the integer step count: no drift.
  CHECK(r.t_mismatch == 0);
  if (sizeof(Scalar) == sizeof(double)) {
    CHECK(r.final_time == static_cast<double>(n) * 1e-3);
    CHECK(r.max_t_error <= 1e-12 * seconds);
  } else {
    CHECK(r.max_t_error <= 1.1e-7 * seconds + 1e-9);
  }
  // Bounded error, torque and weights.
  CHECK(max_e < b.max_e);
  CHECK(max_tau < b.max_tau);
  CHECK(max_w < 3.0);  // initial 2.41; the norm bound (1e4) is never approached
  CHECK(r.final_w > 1.0);
  // No slow drift: the last ten slip cycles are no worse than cycles 2-11.
  CHECK(late_max_e <= 1.1 * early_max_e + 0.005);
  CHECK(late_mean_e <= 1.1 * early_mean_e + 0.002);
  CHECK(late_w <= early_w + 0.05);
}

}  // namespace

// Measured (3600 s, double): circle max |e| after the first cycle 0.078 m,
// max |tau| after 1 s 7.39 N m (in the first cycle; 4.1-4.4 N m later), max
// weight norm 2.411, final 2.014; figure-eight 0.123 m, 4.93 N m, 2.413,
// 1.923. Cycles 2-11 vs the last 10: max |e| 0.077 -> 0.077 m (circle),
// 0.123 -> 0.104 m (figure-eight); mean |e| 3.5 -> 3.4 cm, 4.5 -> 4.2 cm; the
// weight norm decays slowly (sigma-modification: 2.41 -> 2.05). Bounds: about
// 2x the measured values.
TEST_CASE("one hour on the circle, paper slips repeating: no NaN, bounded error and weights, no drift", "[soak]") {
  check_soak<double>(TrajectoryKind::Circle, "circle, double", Bounds{0.2, 15.0});
}

TEST_CASE("one hour on the figure-eight, paper slips repeating: no NaN, bounded error and weights, no drift",
          "[soak]") {
  check_soak<double>(TrajectoryKind::FigureEight, "figure-eight, double", Bounds{0.25, 15.0});
}

// float (the firmware scalar), 20 minutes to keep the suite short (same code
// path as the double hour; the time check is relative): same figures as double
// within 2e-3 m; over a full hour (WMR_SOAK_SECONDS=3600) t_k = float(k) dt
// ends at 3600.000244, one float ulp from 3600, where accumulating t += dt in
// float would be off by seconds.
TEST_CASE("20 minutes on the circle in float: no NaN, bounded, t_k within 1.1e-7 t of k dt", "[soak]") {
  check_soak<float>(TrajectoryKind::Circle, "circle, float", Bounds{0.2, 15.0}, 1200.0);
}
