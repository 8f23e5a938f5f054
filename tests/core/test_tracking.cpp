// The tracking output: det h, zeta_dot and zeta_dd = h v' + Psi1 + Psi2 by
// finite differences along a slipping trajectory, kappa through s' = h (v' + kappa) + Psi2,
// and the encoder-only zeta_dot.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <Eigen/LU>

#include "wmr/plant.hpp"
#include "wmr/random.hpp"
#include "wmr/rk4.hpp"
#include "wmr/tracking.hpp"

using namespace wmr;
using S = StateVector<double>;

namespace {
const RobotParameters<double> P = RobotParameters<double>::table1();

TrackingConfig<double> config() {
  TrackingConfig<double> c;
  c.r = P.r;
  c.b = P.b;
  c.C = 0.5;
  c.Lambda << 2.0, 3.0;
  return c;
}

Measurement<double> measure(SlippingWmr<double>& plant, const S& x, double t) {
  Measurement<double> m;
  m.pose = x.head<3>();
  m.pose_rate = plant.pose_rate(x, t);
  m.wheel_rates = x.segment<2>(3);
  return m;
}

Vector2<double> zeta_of(const S& x, const Vector2<double>& pD) {
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  const Vector2<double> d = pD - x.head<2>();
  return Vector2<double>(c * d[0] + s * d[1], -s * d[0] + c * d[1]);
}

/// State at t0 + n h from x0 at t0 (n may be negative), torque held.
S flow(SlippingWmr<double>& plant, S x, double t0, int n, double h) {
  Rk4<S> rk;
  const double step = n >= 0 ? h : -h;
  for (int i = 0; i < std::abs(n); ++i) rk.do_step(plant, x, t0 + i * step, step);
  return x;
}
}  // namespace

TEST_CASE("det h = -zeta1 r^2/(2b) (Remark 2)", "[tracking]") {
  SplitMix64 rng(3);
  for (int i = 0; i < 20; ++i) {
    Measurement<double> m;
    m.pose << 4 * rng.uniform01(), 4 * rng.uniform01(), 6 * rng.uniform01() - 3;
    TrajectoryPoint<double> ref{Vector2<double>(3 * rng.uniform01(), 3 * rng.uniform01()), Vector2<double>::Zero(),
                                Vector2<double>::Zero()};
    TrackingState<double> ts;
    StepStatus st;
    compute_tracking(config(), m, ref, ts, st);
    CHECK(ts.h.determinant() == Approx(-ts.zeta[0] * P.r * P.r / (2 * P.b)).margin(1e-15));
    if (!st.has(Fault::SingularH)) CHECK((ts.h * ts.h_inv - Matrix2<double>::Identity()).norm() < 1e-12);
  }
}

TEST_CASE("zeta_dd = h v' + Psi1 + Psi2 along a slipping trajectory (finite differences)", "[tracking]") {
  SlippingWmr<double> plant(P, SlipProfile<double>::paper(), Disturbance<double>::paper());
  const Trajectory<double> tr = Trajectory<double>::circle();
  plant.set_torque(ControlVector<double>(5.0, 3.5));
  SplitMix64 rng(9);
  for (double t0 : {3.0, 5.1, 7.4, 14.8}) {  // before, at the edge of, and inside the slippery patch
    S x0 = S::Zero();
    x0 << 1 + rng.uniform01(), 0.5 * rng.uniform01(), 0.8 * rng.uniform01(), 8 + 4 * rng.uniform01(),
        6 + 4 * rng.uniform01(), 0, 0, 0;
    const double h = 1e-3;
    const S xm = flow(plant, x0, t0, -1, h), xp = flow(plant, x0, t0, 1, h);
    const Vector2<double> zm = zeta_of(xm, tr(t0 - h).p), z0 = zeta_of(x0, tr(t0).p), zp = zeta_of(xp, tr(t0 + h).p);
    const Vector2<double> zeta_dot_fd = (zp - zm) / (2 * h);
    const Vector2<double> zeta_dd_fd = (zp - 2 * z0 + zm) / (h * h);

    const Measurement<double> m = measure(plant, x0, t0);
    TrackingState<double> ts;
    StepStatus st;
    compute_tracking(config(), m, tr(t0), ts, st);
    CHECK((ts.zeta - z0).norm() < 1e-15);
    CHECK((ts.zeta_dot - zeta_dot_fd).norm() < 1e-5);

    // Psi2 = vt J (zeta_dot + R^T pD_dot) + vt_dot J zeta - [chi_dd; eta_dd]
    const SlipSample<double> sl = plant.slip()(t0);
    const double vt = (sl.rate[0] - sl.rate[1]) / (2 * P.b), vt_dot = (sl.accel[0] - sl.accel[1]) / (2 * P.b);
    const Vector2<double> Psi2 = vt * apply_J(Vector2<double>(ts.zeta_dot + ts.RT_pD_dot)) + vt_dot * apply_J(ts.zeta) -
                                 Vector2<double>((sl.accel[0] + sl.accel[1]) / 2, sl.accel[2]);
    const ExogenousSample<double>& ex = plant.exogenous(t0);
    const Vector2<double> vdot = plant.wheel_acceleration(x0, ex, plant.torque());
    const Vector2<double> zeta_dd = ts.h * vdot + ts.Psi1 + Psi2;
    INFO("t0 " << t0 << " fd " << zeta_dd_fd.transpose() << " model " << zeta_dd.transpose());
    CHECK((zeta_dd - zeta_dd_fd).norm() < 1e-4 * (1 + zeta_dd.norm()));
    if (t0 > 5 && t0 < 15) CHECK(Psi2.norm() > 1e-2);  // the slip term is not negligible there

    // s' = h (v' + kappa) + Psi2 (zeta_d constant): kappa is right.
    const Vector2<double> s_dot = zeta_dd + config().Lambda.cwiseProduct(ts.zeta_dot);
    CHECK((s_dot - (ts.h * (vdot + ts.kappa) + Psi2)).norm() < 1e-10 * (1 + s_dot.norm()));
  }
}

TEST_CASE("encoder-only zeta_dot equals the pose-rate one without slip, differs with it", "[tracking]") {
  TrackingConfig<double> enc = config();
  enc.zeta_dot_source = ZetaDotSource::Encoders;
  S x = S::Zero();
  x << 0.3, -0.2, 0.4, 7, 5, 0, 0, 0;
  const TrajectoryPoint<double> ref = Trajectory<double>::circle()(9.0);
  for (bool slip : {false, true}) {
    SlippingWmr<double> plant(P, slip ? SlipProfile<double>::paper() : SlipProfile<double>::none());
    const Measurement<double> m = measure(plant, x, 9.0);
    TrackingState<double> a, b;
    StepStatus st;
    compute_tracking(config(), m, ref, a, st);
    compute_tracking(enc, m, ref, b, st);
    if (slip)
      CHECK((a.zeta_dot - b.zeta_dot).norm() > 1e-2);
    else
      CHECK((a.zeta_dot - b.zeta_dot).norm() < 1e-14);
  }
}

TEST_CASE("h is regularised near zeta1 = 0 and says so", "[tracking]") {
  Measurement<double> m;
  const TrajectoryPoint<double> ref{Vector2<double>(0.0, 1.0), Vector2<double>::Zero(), Vector2<double>::Zero()};
  TrackingState<double> ts;
  StepStatus st;
  compute_tracking(config(), m, ref, ts, st);  // target straight to the left: zeta1 = 0
  CHECK(st.has(Fault::SingularH));
  CHECK(ts.h_inv.allFinite());
  CHECK(ts.kappa.allFinite());
  StepStatus st2;
  const TrajectoryPoint<double> ahead{Vector2<double>(1.0, 0.2), Vector2<double>::Zero(), Vector2<double>::Zero()};
  compute_tracking(config(), m, ahead, ts, st2);
  CHECK_FALSE(st2.has(Fault::SingularH));
}

TEST_CASE("wrap_heading: untouched within 16 turns, wrapped beyond with the same sin/cos", "[tracking]") {
  for (double th : {0.0, -0.0, 3.0, -7.5, 100.0, -100.0}) CHECK(wrap_heading(th) == th);
  for (double th : {1e3, -1e3, 12566.37, 1e6}) {
    const double w = wrap_heading(th);
    CHECK(std::fabs(w) <= M_PI + 1e-12);
    CHECK(std::cos(w) == Approx(std::cos(th)).margin(1e-9));
    CHECK(std::sin(w) == Approx(std::sin(th)).margin(1e-9));
  }
  CHECK(std::fabs(wrap_heading(12566.37f)) <= 3.1416f);
}

TEST_CASE("wrap_heading in float: std::remainder bit for bit up to FLT_MAX, in bounded time, NaN stays NaN",
          "[tracking]") {
  // Every exponent the far path sees (|x| > 32 pi up to FLT_MAX), 2,049
  // mantissas each (both ends included), both signs.
  std::size_t n = 0, differ = 0;
  for (std::uint32_t e = 133; e <= 254; ++e) {
    for (std::uint32_t f = 0; f <= 0x7FFFFFu;
         f = (f == 0x7FFFFFu) ? f + 1 : std::min<std::uint32_t>(f + 4093, 0x7FFFFFu)) {
      for (std::uint32_t sign : {0u, 1u}) {
        const std::uint32_t bits = (sign << 31) | (e << 23) | f;
        float x;
        std::memcpy(&x, &bits, sizeof x);
        if (!(std::fabs(x) > 16 * 6.28318548f)) continue;
        const float got = wrap_heading(x), want = std::remainder(x, 6.28318548f);
        ++n;
        if (std::memcmp(&got, &want, sizeof got) != 0) ++differ;
        if (e == 254 && f == 0x7FFFFFu) CHECK(std::fabs(got) <= 3.14159275f);  // +-FLT_MAX
      }
    }
  }
  CHECK(n > 400000);
  CHECK(differ == 0);
  CHECK(std::isnan(wrap_heading(std::nanf(""))));
  CHECK(std::isnan(wrap_heading(INFINITY)));
  CHECK(std::isnan(wrap_heading(-INFINITY)));
  CHECK(wrap_heading(100.0f) == 100.0f);  // inside 16 turns: untouched
}

TEST_CASE("a measurement's own cos/sin of the heading are used only for its exact heading bits", "[tracking]") {
  const TrackingConfig<double> c = config();
  TrajectoryPoint<double> ref;
  ref.p << 1.0, 2.0;
  ref.pd << 0.3, -0.2;
  ref.pdd << 0.01, 0.02;
  Measurement<double> m;
  m.pose << 0.1, -0.3, 0.7;
  m.pose_rate << 0.2, 0.1, -0.05;
  m.wheel_rates << 1.0, 0.5;
  TrackingState<double> plain, cached, stale;
  StepStatus st;
  compute_tracking(c, m, ref, plain, st);
  m.heading_of = 0.7;
  m.heading_cs << std::cos(0.7), std::sin(0.7);
  m.has_heading = true;
  compute_tracking(c, m, ref, cached, st);
  CHECK(cached.s == plain.s);
  CHECK(cached.kappa == plain.kappa);
  CHECK(cached.h_inv == plain.h_inv);
  // A filter moved the heading: the stale cos/sin (here deliberately wrong) must not be used.
  m.heading_cs << 0.0, 1.0;
  m.pose[2] = std::nextafter(0.7, 1.0);
  compute_tracking(c, m, ref, stale, st);
  Measurement<double> fresh = m;
  fresh.has_heading = false;
  TrackingState<double> expect;
  compute_tracking(c, fresh, ref, expect, st);
  CHECK(stale.s == expect.s);
  CHECK(stale.zeta == expect.zeta);
}
