// Waypoint paths (src/wmr/tools/waypoints.hpp): read, smoothed, timed under the
// speed and acceleration limits; the times against hand computations.
#include <cmath>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "test_files.hpp"
#include "wmr/tools/path_file.hpp"
#include "wmr/tools/waypoints.hpp"

using namespace wmr;

namespace {
void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

PathSamples waypoints(std::initializer_list<std::pair<double, double>> pts) {
  PathSamples w;
  w.waypoints = true;
  for (const auto& [x, y] : pts) {
    w.x.push_back(x);
    w.y.push_back(y);
    w.speed.push_back(std::nan(""));
  }
  return w;
}

double speed(const PathSamples& s, std::size_t k) {
  return std::hypot(s.x[k + 1] - s.x[k], s.y[k + 1] - s.y[k]) / (s.t[k + 1] - s.t[k]);
}
}  // namespace

TEST_CASE("waypoints: a straight line takes L/v + v/a, as by hand, from rest to rest") {
  // Trapezoid: accelerate for v/a, cruise, decelerate for v/a; distance L = v^2/a + v (T - 2 v/a).
  // The jerk limit's moving average (0.2 s, waypoints.hpp) adds its window less one 10 ms sample.
  const double jerk = 0.19;
  for (const auto& [L, v, a] : {std::tuple{10.0, 0.5, 0.5}, std::tuple{3.0, 1.2, 2.0}, std::tuple{25.0, 0.3, 0.1}}) {
    const Result<PathSamples> r = time_waypoints(waypoints({{0, 0}, {L, 0}}), v, a, "line");
    REQUIRE(r.ok());
    const PathSamples& s = r.value();
    INFO("L " << L << " v " << v << " a " << a);
    CHECK(std::fabs(s.t.back() - (L / v + v / a + jerk)) <= 0.011);
    CHECK(s.x.back() == Approx(L).margin(1e-9));
    double vmax = 0;
    for (std::size_t k = 0; k + 1 < s.t.size(); ++k) vmax = std::max(vmax, speed(s, k));
    CHECK(vmax <= v * (1 + 1e-3));
    CHECK(vmax >= v * (1 - 1e-3));
    CHECK(speed(s, 0) < 0.02 * v);  // starts at rest (the first 10 ms: a t^2 / 2)
    CHECK(speed(s, s.t.size() - 2) < 0.05 * v);
  }
  // Too short to reach v: a triangle, T = 2 sqrt(L / a).
  const Result<PathSamples> r = time_waypoints(waypoints({{0, 0}, {0.5, 0}}), 2.0, 0.5, "short");
  REQUIRE(r.ok());
  CHECK(std::fabs(r.value().t.back() - (2 * std::sqrt(0.5 / 0.5) + jerk)) <= 0.011);
}

TEST_CASE("waypoints: a closed square slows for its corners within both limits") {
  const double v = 1.0, a = 0.25;  // v^2 / a = 4 m: the rounded corners (radius about 1 m) need slowing
  const Result<PathSamples> r = time_waypoints(waypoints({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}}), v, a, "square");
  REQUIRE(r.ok());
  const PathSamples& s = r.value();
  CHECK(s.x.back() == Approx(0).margin(1e-9));
  CHECK(s.y.back() == Approx(0).margin(1e-9));
  // The reference as it runs (the time spline through the samples): speed, and the
  // tangential and lateral accelerations p'.p''/|p'| and |p' x p''|/|p'|.
  const SplinePath<double> sp(s);
  double vmax = 0, lateral = 0, tangential = 0, vmin_mid = 1e9;
  for (double t = 0.0005; t < s.t.back(); t += 0.001) {
    const SplineSample<double> q = sp.view().eval(t);
    const double sp_ = q.pd.norm();
    vmax = std::max(vmax, sp_);
    if (sp_ > 1e-3) {
      tangential = std::max(tangential, std::fabs(q.pd.dot(q.pdd)) / sp_);
      lateral = std::max(lateral, std::fabs(q.pd[0] * q.pdd[1] - q.pd[1] * q.pdd[0]) / sp_);
    }
    if (std::fabs(q.p[0] - 4) < 0.05 && std::fabs(q.p[1]) < 0.05) vmin_mid = std::min(vmin_mid, sp_);
  }
  INFO("tangential " << tangential << " lateral " << lateral << " a " << a);
  CHECK(vmax <= v * 1.01);
  // At most a at the samples of the profile; between them the time spline adds a little to the
  // tangential part (measured here 6.8%; without the jerk limit 25%, and 30% laterally).
  CHECK(tangential <= a * 1.10);
  CHECK(lateral <= a * 1.02);
  CHECK(vmin_mid < 0.8 * v);  // the corner at (4, 0) is taken slower than the straights
  // Longer than the straights alone at v (16 m / 0.5) plus one start and stop (v / a).
  CHECK(s.t.back() > 16 / v + v / a);
}

TEST_CASE("waypoints: a path too long to sample is refused before it is sampled") {
  // 1000 km at 0.5 m/s: 2e6 s, 2e8 samples of 10 ms; refused at once (not 4.8 GB of samples).
  const Result<PathSamples> r = time_waypoints(waypoints({{0, 0}, {1e6, 0}}), 0.5, 0.5, "far");
  REQUIRE(!r.ok());
  INFO(r.error().message());
  CHECK(r.error().message().find("s, more than the 2,000,000 samples of 10 ms a path may have") != std::string::npos);
}

TEST_CASE("waypoints: the speed column caps the speed at its waypoint") {
  PathSamples w = waypoints({{0, 0}, {5, 0}, {10, 0}});
  w.speed[1] = 0.1;
  const Result<PathSamples> r = time_waypoints(w, 1.0, 0.5, "capped");
  REQUIRE(r.ok());
  const PathSamples& s = r.value();
  double at_waypoint = 1e9;  // the slowest sample within 1 cm of the waypoint (5, 0)
  for (std::size_t k = 0; k + 1 < s.t.size(); ++k)
    if (std::fabs(s.x[k] - 5) < 0.01) at_waypoint = std::min(at_waypoint, speed(s, k));
  CHECK(at_waypoint <= 0.1 * 1.05);
  // Without the cap the middle is passed at full speed.
  const Result<PathSamples> free = time_waypoints(waypoints({{0, 0}, {5, 0}, {10, 0}}), 1.0, 0.5, "free");
  REQUIRE(free.ok());
  CHECK(free.value().t.back() < s.t.back());
}

TEST_CASE("waypoints: the header tells samples from waypoints, and bad waypoints are refused with the line") {
  wmr_test::TempDir dir;
  write_text(dir / "w.csv", "x,y,speed\n0,0,\n1,0,0.3\n2,1,\n");
  const Result<PathSamples> r = read_path_csv(dir / "w.csv");
  REQUIRE(r.ok());
  CHECK(r.value().waypoints);
  CHECK(r.value().t.empty());
  CHECK(r.value().x.size() == 3);
  CHECK(std::isnan(r.value().speed[0]));
  CHECK(r.value().speed[1] == 0.3);
  const auto timed = load_timed_path(dir / "w.csv", 0.5, 0.5);
  REQUIRE(timed.ok());
  CHECK(timed.value()->t.size() > 100);
  CHECK(!timed.value()->waypoints);
  struct Bad {
    const char* text;
    const char* says;
  };
  const Bad bad[] = {
      {"x,y\n0,0\n", "1 waypoint, too few (at least 2)"},
      {"x,y\n0,0\n1,0\n1,0\n2,0\n", ":4: the same point as the waypoint before it"},
      {"x,y\n0,0\n1,nan\n", ":3: y 'nan' is not a finite number"},
      {"x,y\n0,0\n2,0\n0,0.001\n", ":4: the path turns back by 180 degrees"},
      {"t,x,y,heading\n0,0,0,0\n", ":1: a heading column with t"},
      {"x,y,heading,heading\n0,0,0,0\n1,0,0,0\n", ":1: the column 'heading' is named twice"},
      {"x,x,y\n0,0,0\n1,1,0\n", ":1: the column 'x' is named twice"},
      {"x,y,heading\n0,0,0\n1,0,inf\n", ":3: heading 'inf' is not a finite number"},
      {"x,y,heading\n0,0,3.14159\n1,0,\n",
       ":3: the heading 3.14159 rad at the waypoint before points away from this one"},
      {"x,y,heading\n0,0,\n1,0,0\n2,0,-2\n", ":4: the heading -2 rad points back to the waypoint before"},
      {"t,x,y,speed\n0,0,0,1\n", ":1: a speed column with t"},
      {"x,y,speed\n0,0,0\n1,0,1\n", ":2: speed 0 must be positive"},
      {"x,y,speed\n0,0,60\n1,0,1\n", ":2: speed 60 must be positive and at most 50 m/s"},
      {"a,b\n0,0\n", ":1: the first line must be a header naming the columns t, x and y (samples in time) or x and y"},
  };
  for (const Bad& b : bad) {
    write_text(dir / "bad.csv", b.text);
    const Result<PathSamples> br = read_path_csv(dir / "bad.csv");
    INFO(b.text << " -> " << br.error().message());
    REQUIRE(!br.ok());
    CHECK(br.error().message().find(b.says) != std::string::npos);
  }
}

namespace {
/// The timed path's direction of travel (rad) where it passes nearest (px, py), and that distance.
std::pair<double, double> direction_at(const PathSamples& s, double px, double py) {
  std::size_t best = 1;
  for (std::size_t k = 1; k + 1 < s.x.size(); ++k)
    if (std::hypot(s.x[k] - px, s.y[k] - py) < std::hypot(s.x[best] - px, s.y[best] - py)) best = k;
  return {std::atan2(s.y[best + 1] - s.y[best - 1], s.x[best + 1] - s.x[best - 1]),
          std::hypot(s.x[best] - px, s.y[best] - py)};
}
}  // namespace

TEST_CASE("waypoints: the heading column sets the direction of travel at its waypoint, in radians") {
  wmr_test::TempDir dir;
  const double v = 0.5, a = 0.5;
  // A straight line through (1, 0): crossed at 0 rad without a heading, at the heading given with one;
  // at the start, the heading given there; the other waypoints' directions follow the spline.
  struct Case {
    const char* text;
    double px, py, want;
  };
  const Case cases[] = {
      {"x,y\n0,0\n1,0\n2,0\n", 1, 0, 0.0},
      {"x,y,heading\n0,0,\n1,0,0.3\n2,0,\n", 1, 0, 0.3},
      {"x,y,heading\n0,0,\n1,0,-0.5\n2,0,\n", 1, 0, -0.5},
      {"x,y,heading,speed\n0,0,0.6,\n2,0,,\n", 0.016507, 0.011293, 0.6},  // 2 cm along 0.6 rad (it starts at rest)
      {"heading,y,x\n1.5707963267948966,0,0\n,1,1\n", 0, 0.02, 1.5707963267948966},  // columns in any order
      {"x,y,heading\n0,0,\n2,0,\n2,2,2.0\n", 2, 2, 2.0},                             // at the end (it stops there)
  };
  for (const Case& c : cases) {
    INFO(c.text);
    write_text(dir / "h.csv", c.text);
    const auto timed = load_timed_path(dir / "h.csv", v, a);
    REQUIRE(timed.ok());
    const PathSamples& s = *timed.value();
    // Where the path ends at a heading the target rests: look just before the end instead.
    const bool at_end = c.px == 2 && c.py == 2;
    const auto [dir_at, miss] = at_end ? direction_at(s, 2 - 0.02 * std::cos(c.want), 2 - 0.02 * std::sin(c.want))
                                       : direction_at(s, c.px, c.py);
    CHECK(miss < 0.01);
    CHECK(std::fabs(dir_at - c.want) < 0.03);
    double vmax = 0;
    for (std::size_t k = 0; k + 1 < s.t.size(); ++k) vmax = std::max(vmax, speed(s, k));
    CHECK(vmax <= v * (1 + 1e-3));
  }
  // The heading leaves the other waypoints' positions where they are.
  write_text(dir / "h.csv", "x,y,heading\n0,0,\n1,0,0.3\n2,0,\n3,1,\n");
  const auto timed = load_timed_path(dir / "h.csv", v, a);
  REQUIRE(timed.ok());
  for (const auto& [px, py] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}, {3.0, 1.0}})
    CHECK(direction_at(*timed.value(), px, py).second < 0.01);
}

TEST_CASE("waypoints: the reference through the timed samples is C2 and keeps the limits between them") {
  const double v = 0.8, a = 0.4;
  const Result<PathSamples> r = time_waypoints(waypoints({{0, 0}, {3, 0}, {5, 2}, {5, 6}}), v, a, "spline");
  REQUIRE(r.ok());
  const SplinePath<double> sp(r.value());
  double vmax = 0, amax = 0, jump = 0;
  SplineSample<double> prev = sp.view().eval(0.0);
  for (double t = 0.0005; t < r.value().t.back(); t += 0.001) {
    const SplineSample<double> q = sp.view().eval(t);
    vmax = std::max(vmax, q.pd.norm());
    amax = std::max(amax, q.pdd.norm());
    jump = std::max(jump, (q.pdd - prev.pdd).norm());  // acceleration continuous: small steps at 1 ms
    prev = q;
  }
  CHECK(vmax <= v * 1.01);
  // Tangential and lateral each at most a: the total at most sqrt(2) a.
  CHECK(amax <= 1.02 * std::sqrt(2.0) * a);
  CHECK(jump < 0.1 * a);  // no step: at most 10% of a in 1 ms
}
