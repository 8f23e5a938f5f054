// Trajectories: eqs. (40), (41), and velocity/acceleration against finite differences.
#include <catch2/catch.hpp>

#include <cmath>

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
