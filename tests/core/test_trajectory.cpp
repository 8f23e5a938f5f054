// Trajectories: eqs. (40), (41), and velocity/acceleration against finite differences.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <vector>

#include "wmr/reference_generator.hpp"
#include "wmr/trajectory.hpp"

using namespace wmr;

TEST_CASE("velocity and acceleration are the derivatives of the position", "[trajectory]") {
  const double h = 1e-5;
  for (const Trajectory<double>& tr :
       {Trajectory<double>::line(), Trajectory<double>::circle(), Trajectory<double>::figure_eight()}) {
    for (double t = 0; t < 40; t += 1.37) {
      const TrajectoryPoint<double> q = tr(t);
      CHECK(((tr(t + h).p - tr(t - h).p) / (2 * h) - q.pd).norm() < 1e-8);
      CHECK(((tr(t + h).pd - tr(t - h).pd) / (2 * h) - q.pdd).norm() < 1e-8);
    }
  }
}

TEST_CASE("Example 1 line (40) and Example 2 circle (41)", "[trajectory]") {
  const auto l = Trajectory<double>::line()(3.0);
  CHECK(l.p == Vector2<double>(7.0, -0.5));
  const double t = 2.2;
  const auto c = Trajectory<double>::circle()(t);
  CHECK(c.p[0] == Approx(5 - 3 * std::cos(0.25 * t)));
  CHECK(c.p[1] == Approx(2 - 3 * std::sin(0.25 * t)));
  CHECK((c.p - Vector2<double>(5, 2)).norm() == Approx(3.0));
  const auto f = Trajectory<double>::figure_eight();
  CHECK(f(0).p == Vector2<double>(4, 0));
  // Period 10 pi s; it crosses its own centre again at half period.
  CHECK((f(5 * M_PI).p - Vector2<double>(4, 0)).norm() < 1e-12);
}

TEST_CASE("parameters, scale and rate: the defaults are the paper's bit for bit, S and R scale as stated",
          "[trajectory]") {
  for (TrajectoryKind k : {TrajectoryKind::Line, TrajectoryKind::Circle, TrajectoryKind::FigureEight}) {
    const Trajectory<double> paper = Trajectory<double>::of(k);
    TrajectoryParams<double> one;
    one.scale = 1;
    one.rate = 1;
    const Trajectory<double> same = Trajectory<double>::of(k, one);
    TrajectoryParams<double> sr;
    sr.scale = 0.25;
    sr.rate = 1.5;
    const Trajectory<double> scaled = Trajectory<double>::of(k, sr);
    for (double t = 0; t < 40; t += 0.731) {
      const TrajectoryPoint<double> a = paper(t), b = same(t), c = scaled(t), d = paper(1.5 * t);
      CHECK(a.p == b.p);  // exactly: nothing is multiplied at S = R = 1
      CHECK(a.pd == b.pd);
      CHECK(a.pdd == b.pdd);
      CHECK((c.p - 0.25 * d.p).norm() < 1e-12);
      CHECK((c.pd - 0.25 * 1.5 * d.pd).norm() < 1e-12);
      CHECK((c.pdd - 0.25 * 1.5 * 1.5 * d.pdd).norm() < 1e-12);
    }
  }
  // Each shape's own parameters.
  TrajectoryParams<double> p;
  p.circle_center << -1, 2;
  p.circle_radius = 0.5;
  p.circle_rate = 2;
  const Trajectory<double> c = Trajectory<double>::of(TrajectoryKind::Circle, p);
  for (double t = 0; t < 10; t += 0.37) {
    CHECK((c(t).p - Vector2<double>(-1, 2)).norm() == Approx(0.5));
    CHECK(c(t).pd.norm() == Approx(1.0));  // R w
  }
  p.line_start << 1, 1;
  p.line_velocity << 0.1, -0.2;
  CHECK((Trajectory<double>::of(TrajectoryKind::Line, p)(10).p - Vector2<double>(2, -1)).norm() < 1e-12);
  p.figure8_center << 0, 0;
  p.figure8_size << 1, 0.5;
  const Trajectory<double> f = Trajectory<double>::of(TrajectoryKind::FigureEight, p);
  CHECK(f(0).p.norm() == 0.0);
  const double h = 1e-5;
  for (double t = 0.1; t < 20; t += 1.1) {
    CHECK(((f(t + h).p - f(t - h).p) / (2 * h) - f(t).pd).norm() < 1e-8);
    CHECK(((f(t + h).pd - f(t - h).pd) / (2 * h) - f(t).pdd).norm() < 1e-8);
  }
}

TEST_CASE("spline path: interpolates the samples, C2, converges to a smooth path, holds before and after",
          "[trajectory]") {
  // Samples of the paper's circle every 0.25 s over 40 s.
  const Trajectory<double> circle = Trajectory<double>::circle();
  std::vector<double> t, x, y;
  for (int i = 0; i <= 160; ++i) {
    t.push_back(0.25 * i);
    x.push_back(circle(0.25 * i).p[0]);
    y.push_back(circle(0.25 * i).p[1]);
  }
  std::vector<double> mx(t.size()), my(t.size()), scratch(t.size());
  natural_spline_moments(t.data(), x.data(), t.size(), mx.data(), scratch.data());
  natural_spline_moments(t.data(), y.data(), t.size(), my.data(), scratch.data());
  const SplinePathView<double> view{t.data(), x.data(), y.data(), mx.data(), my.data(), t.size()};
  const Trajectory<double> s = Trajectory<double>::spline(view);
  CHECK(s.kind() == TrajectoryKind::Spline);
  CHECK(mx.front() == 0.0);  // natural ends
  CHECK(mx.back() == 0.0);
  for (std::size_t i = 0; i < t.size(); i += 7) CHECK((s(t[i]).p - Vector2<double>(x[i], y[i])).norm() < 1e-12);
  // Away from the natural ends the spline is the circle to O(h^4) in position, O(h^2) in acceleration.
  for (double q = 5; q < 35; q += 0.173) {
    const TrajectoryPoint<double> a = s(q), b = circle(q);
    CHECK((a.p - b.p).norm() < 1e-5);
    CHECK((a.pd - b.pd).norm() < 1e-4);
    CHECK((a.pdd - b.pdd).norm() < 2e-3);
  }
  // Velocity and acceleration are the derivatives, and continuous across a knot.
  const double h = 1e-6;
  for (double q = 0.3; q < 39.5; q += 1.37) {
    CHECK(((s(q + h).p - s(q - h).p) / (2 * h) - s(q).pd).norm() < 1e-6);
    CHECK(((s(q + h).pd - s(q - h).pd) / (2 * h) - s(q).pdd).norm() < 1e-5);
  }
  for (std::size_t i = 1; i + 1 < t.size(); i += 11) {
    CHECK((s(t[i] - 1e-9).pd - s(t[i] + 1e-9).pd).norm() < 1e-7);
    CHECK((s(t[i] - 1e-9).pdd - s(t[i] + 1e-9).pdd).norm() < 1e-6);
  }
  // Before the first sample the target waits there; after the last it stops there.
  CHECK(s(-1.0).p == Vector2<double>(x.front(), y.front()));
  CHECK(s(-1.0).pd.norm() == 0.0);
  CHECK(s(100.0).p == Vector2<double>(x.back(), y.back()));
  CHECK(s(100.0).pdd.norm() == 0.0);
  // A straight line is reproduced exactly (natural end conditions hold for it).
  std::vector<double> lx, ly, lmx(5), lmy(5);
  const std::vector<double> lt = {0, 1, 3, 4, 7};
  for (double q : lt) {
    lx.push_back(4 + q);
    ly.push_back(-2 + 0.5 * q);
  }
  natural_spline_moments(lt.data(), lx.data(), 5, lmx.data(), scratch.data());
  natural_spline_moments(lt.data(), ly.data(), 5, lmy.data(), scratch.data());
  const SplinePathView<double> lv{lt.data(), lx.data(), ly.data(), lmx.data(), lmy.data(), 5};
  for (double q = 0.1; q < 7; q += 0.3) {
    CHECK((lv.eval(q).p - Trajectory<double>::line()(q).p).norm() < 1e-12);
    CHECK((lv.eval(q).pd - Vector2<double>(1, 0.5)).norm() < 1e-12);
  }
}

// ---- ReferenceGenerator: integer step time, fixed-point phase -------------------

namespace {
// The exact circle (41) at step k, for the generator's own float parameters
// (w, R, the centre and dt are the float values, taken exactly).
Vector2<long double> exact_circle(const TrajectoryParams<float>& prm, float dt, std::uint64_t k) {
  const long double two_pi = 6.283185307179586476925286766559L;
  const long double ph = std::fmod(
      static_cast<long double>(prm.circle_rate) * static_cast<long double>(dt) * static_cast<long double>(k), two_pi);
  return {static_cast<long double>(prm.circle_center[0]) - prm.circle_radius * std::cos(ph),
          static_cast<long double>(prm.circle_center[1]) - prm.circle_radius * std::sin(ph)};
}
double error_of(const Vector2<float>& p, const Vector2<long double>& e) {
  return static_cast<double>(std::hypot(static_cast<long double>(p[0]) - e[0], static_cast<long double>(p[1]) - e[1]));
}
}  // namespace

TEST_CASE(
    "reference generator: stepped through 24 h at 1 kHz, the float circle is as accurate at the end as at "
    "the start, and a float time is not",
    "[trajectory][reference_generator]") {
  const float dt = 0.001f;
  const Trajectory<float> circle = Trajectory<float>::circle();
  ReferenceGenerator<float> gen;
  REQUIRE(gen.init(circle, dt) == ConfigError::None);
  const std::uint64_t hour = 3600000, day = 24 * hour;
  double first_hour = 0, last_hour = 0, float_time_last_hour = 0;
  ReferenceGenerator<float> jumped;
  REQUIRE(jumped.init(circle, dt) == ConfigError::None);
  for (std::uint64_t k = 0; k <= day; ++k, gen.advance()) {
    if (k % 100003 != 0 && k != day) continue;
    REQUIRE(gen.step() == k);
    const TrajectoryPoint<float> q = gen.point();
    const double err = error_of(q.p, exact_circle(circle.params(), dt, k));
    if (k < hour) first_hour = std::max(first_hour, err);
    if (k >= day - hour) {
      last_hour = std::max(last_hour, err);
      const float t = static_cast<float>(k) * dt;  // the loop's old clock
      float_time_last_hour =
          std::max(float_time_last_hour, error_of(circle(t).p, exact_circle(circle.params(), dt, k)));
    }
    // Velocity and acceleration belong to the same phase: |pd| = R w, pdd = -w^2 (p - c).
    CHECK(std::fabs(q.pd.norm() - 0.75f) < 1e-6f);
    CHECK((q.pdd + 0.0625f * (q.p - circle.params().circle_center)).norm() < 1e-6f);
    jumped.seek(k);  // a jump lands on the same phase, bit for bit
    CHECK(jumped.point().p == q.p);
    CHECK(jumped.phase() == gen.phase());
  }
  INFO("max position error, first hour " << first_hour << " m, last hour " << last_hour << " m, float time "
                                         << float_time_last_hour << " m");
  CHECK(first_hour < 2e-6);
  CHECK(last_hour < 2e-6);
  CHECK(last_hour < 2 * first_hour + 1e-7);       // no growth with time
  CHECK(float_time_last_hour > 100 * last_hour);  // what it replaces: a float t of 86,400 s has 7.8 ms spacing
}

TEST_CASE("reference generator: the figure-eight's two phases, jumps equal steps, double agrees with Trajectory(t)",
          "[trajectory][reference_generator]") {
  for (const Trajectory<double>& tr :
       {Trajectory<double>::line(), Trajectory<double>::circle(), Trajectory<double>::figure_eight()}) {
    ReferenceGenerator<double> gen;
    REQUIRE(gen.init(tr, 0.001) == ConfigError::None);
    for (int k = 0; k <= 40000; ++k, gen.advance()) {
      if (k % 997 != 0) continue;
      const TrajectoryPoint<double> a = gen.point(), b = tr(k * 0.001);
      CHECK((a.p - b.p).norm() < 1e-12);
      CHECK((a.pd - b.pd).norm() < 1e-12);
      CHECK((a.pdd - b.pdd).norm() < 1e-12);
    }
  }
  // Scaled in size and time: the phase rate is R w, the point S p0(R t).
  TrajectoryParams<double> prm;
  prm.scale = 0.5;
  prm.rate = 3;
  const Trajectory<double> fast = Trajectory<double>::of(TrajectoryKind::FigureEight, prm);
  CHECK(fast.phase_rate() == 3 * 0.2);
  ReferenceGenerator<double> g;
  REQUIRE(g.init(fast, 0.002) == ConfigError::None);
  g.seek(12345);
  CHECK((g.point().p - fast(12345 * 0.002).p).norm() < 1e-12);
  CHECK((g.point().pdd - fast(12345 * 0.002).pdd).norm() < 1e-11);
  // A float figure-eight far out: both phases wrapped, jumps equal steps.
  ReferenceGenerator<float> f, h;
  REQUIRE(f.init(Trajectory<float>::figure_eight(), 0.001f) == ConfigError::None);
  REQUIRE(h.init(Trajectory<float>::figure_eight(), 0.001f) == ConfigError::None);
  f.seek(86400000);
  for (int i = 0; i < 1000; ++i) f.advance();
  h.seek(86401000);
  CHECK(f.point().p == h.point().p);
  CHECK(std::fabs(f.phase()) <= 3.14159275f);
  const long double ph = std::fmod(static_cast<long double>(0.2f) * static_cast<long double>(0.001f) * 86401000.0L,
                                   6.283185307179586476925L);
  CHECK(std::fabs(static_cast<long double>(f.point().p[0]) - (4 + 3 * std::sin(ph))) < 2e-6L);
  CHECK(std::fabs(static_cast<long double>(f.point().p[1]) - 1.5L * std::sin(2 * ph)) < 2e-6L);
}

TEST_CASE("reference generator: refuses a bad period or an aliasing phase step, and stays as it was",
          "[trajectory][reference_generator]") {
  ReferenceGenerator<float> g;
  REQUIRE(g.init(Trajectory<float>::circle(), 0.001f) == ConfigError::None);
  g.seek(777);
  const Vector2<float> before = g.point().p;
  CHECK(g.init(Trajectory<float>::circle(), 0.0f) == ConfigError::NonPositiveDt);
  CHECK(g.init(Trajectory<float>::circle(), -1e-3f) == ConfigError::NonPositiveDt);
  CHECK(g.init(Trajectory<float>::circle(), std::nanf("")) == ConfigError::NonFinite);
  CHECK(g.init(Trajectory<float>::circle(), INFINITY) == ConfigError::NonFinite);
  TrajectoryParams<float> prm;
  prm.circle_rate = 3.2e3f;  // 3.2 rad per 1 ms step: aliases
  CHECK(g.init(Trajectory<float>::of(TrajectoryKind::Circle, prm), 0.001f) == ConfigError::PhaseStepTooLarge);
  prm.circle_rate = 1e38f;  // finite, but w dt overflows
  CHECK(g.init(Trajectory<float>::of(TrajectoryKind::Circle, prm), 1e3f) == ConfigError::PhaseStepTooLarge);
  prm.circle_rate = INFINITY;
  CHECK(g.init(Trajectory<float>::of(TrajectoryKind::Circle, prm), 0.001f) == ConfigError::NonFinite);
  CHECK(g.step() == 777);  // every refusal left it as it was
  CHECK(g.point().p == before);
  prm.circle_rate = -3000;  // clockwise, just under half a turn per step: accepted, wraps correctly
  REQUIRE(g.init(Trajectory<float>::of(TrajectoryKind::Circle, prm), 0.001f) == ConfigError::None);
  g.seek(5);
  CHECK(std::fabs(g.phase() - std::remainder(-15.0f, 6.28318548f)) < 1e-5f);
}
