// The sampled-data loop: t_k from the integer step count, zero-order hold over
// one RK4 step, bit-identical reruns, and the logged true f of eq. (23).
#include <catch2/catch.hpp>

#include <cstring>

#include "sim_helpers.hpp"

using namespace wmr_test;

TEST_CASE("t_k = k dt exactly, for a long run", "[closed_loop]") {
  ClosedLoop<double, FeedbackLinearization<double>> loop(paper_plant(), FeedbackLinearization<double>(paper_fl()),
                                                         Trajectory<double>::circle());
  for (long k = 0; k < 20000; ++k) REQUIRE(loop.step().t == static_cast<double>(k) * 1e-3);
  CHECK(loop.steps() == 20000);
  CHECK(loop.time() == 20.0);
}

TEST_CASE("two runs give bit-identical records", "[closed_loop]") {
  auto make = [] {
    return ClosedLoop<double, Asmc<double>>(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::line());
  };
  auto a = make(), b = make();
  for (long k = 0; k < 5000; ++k) {
    const auto& ra = a.step();
    const auto& rb = b.step();
    REQUIRE(std::memcmp(ra.x.data(), rb.x.data(), sizeof(double) * 8) == 0);
    REQUIRE(std::memcmp(ra.control.tau.data(), rb.control.tau.data(), sizeof(double) * 2) == 0);
  }
  // reset() restarts the same run.
  a.reset();
  auto c = make();
  for (long k = 0; k < 100; ++k) REQUIRE(a.step().x == c.step().x);
}

TEST_CASE("the torque is held over the step: the plant sees tau_k from t_k to t_k+1", "[closed_loop]") {
  ClosedLoop<double, Asmc<double>> loop(paper_plant(), Asmc<double>(paper_asmc()), Trajectory<double>::circle());
  for (int k = 0; k < 10; ++k) {
    const auto& r = loop.step();
    CHECK(loop.plant().torque() == r.control.tau);
  }
}

TEST_CASE("logged true f satisfies s' = h Mhat^-1 tau + f (finite differences at small dt)", "[closed_loop]") {
  const double dt = 1e-4;  // finer than 1 ms so the forward difference of s is accurate
  AsmcConfig<double> cfg = paper_asmc();
  cfg.dt = dt;
  ClosedLoop<double, Asmc<double>> loop(paper_plant(), Asmc<double>(cfg), Trajectory<double>::circle(), dt);
  double worst = 0, scale = 0;
  StepRecord<double> prev = loop.step();
  Matrix2<double> h_prev = loop.controller().tracking().h;
  for (long k = 1; k < 100000; ++k) {
    const StepRecord<double> r = loop.step();
    if (prev.t > 2.0 && k % 97 == 0) {
      const Vector2<double> sdot_fd = (r.s - prev.s) / dt;
      const Vector2<double> pred = h_prev * (loop.controller().M_hat_inverse() * prev.control.tau) + prev.f;
      worst = std::max(worst, (sdot_fd - pred).norm());
      scale = std::max(scale, pred.norm());
    }
    prev = r;
    h_prev = loop.controller().tracking().h;
  }
  INFO("worst |s'_fd - (h Mhat^-1 tau + f)| = " << worst << ", max |s'| " << scale);
  CHECK(scale > 0.1);
  CHECK(worst < 0.02 * scale);
}
