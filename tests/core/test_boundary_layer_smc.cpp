// The boundary-layer sliding-mode baseline: eta = 0 is FL, the layer's width
// sets the steady error under the paper's slip and tau_d, the interface
// (noexcept, NaN input, configuration errors).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "sim_helpers.hpp"

using namespace wmr_test;

namespace {

using Smc = BoundaryLayerSmc<double>;

Trajectory<double> path(int i) {
  return i == 0 ? Trajectory<double>::line()
                : (i == 1 ? Trajectory<double>::circle() : Trajectory<double>::figure_eight());
}
const char* path_name(int i) { return i == 0 ? "line" : (i == 1 ? "circle" : "figure8"); }

}  // namespace

TEST_CASE("smc implements the controller interface, step and reset are noexcept", "[smc]") {
  STATIC_REQUIRE(check_controller<Smc, double>());
  STATIC_REQUIRE(check_controller<BoundaryLayerSmc<float>, float>());
  const BoundaryLayerSmcConfig<double> cfg = paper_smc();
  Smc c(cfg);
  Measurement<double> m;
  ControlOutput<double> out;
  const auto ref = Trajectory<double>::line()(0.0);
  STATIC_REQUIRE(noexcept(c.step(m, ref, out)));
  STATIC_REQUIRE(noexcept(c.reset()));
  STATIC_REQUIRE(noexcept(c.init(cfg)));
  CHECK(c.init_status() == ConfigError::None);
  CHECK(c.weight_norm() == 0);
}

TEST_CASE("smc with eta = 0 is FeedbackLinearization bit for bit", "[smc]") {
  BoundaryLayerSmcConfig<double> cfg = paper_smc();
  cfg.eta.setZero();
  ClosedLoop<double, Smc> a(paper_plant(), Smc(cfg), Trajectory<double>::line());
  ClosedLoop<double, FeedbackLinearization<double>> b(paper_plant(), FeedbackLinearization<double>(paper_fl()),
                                                      Trajectory<double>::line());
  int differ = 0;
  for (int k = 0; k < 3000; ++k) {
    const ControlVector<double> ta = a.step().control.tau, tb = b.step().control.tau;
    differ += std::memcmp(ta.data(), tb.data(), sizeof(double) * 2) != 0;
  }
  CHECK(differ == 0);
}

TEST_CASE("paper setup (slip + tau_d): smc tracks within its boundary layer, 8x better than FL, phi sets the error",
          "[smc]") {
  // Measured (mean |e| over the last 5 s of 40 s): 13.2 mm on each path with
  // phi = 0.05, 2.9 mm with phi = 0.01; FL 145 mm.
  for (int i = 0; i < 3; ++i) {
    INFO(path_name(i));
    ClosedLoop<double, Smc> a(paper_plant(), Smc(paper_smc()), path(i));
    const TrackingMetrics m = run(a, 40.0);
    BoundaryLayerSmcConfig<double> thin = paper_smc();
    thin.phi << 0.01, 0.01;
    ClosedLoop<double, Smc> t(paper_plant(), Smc(thin), path(i));
    const double e_thin = run(t, 40.0).steady_error;
    INFO("steady " << m.steady_error << " thin layer " << e_thin);
    REQUIRE(a.state_finite());
    CHECK(m.steady_error < 0.018);
    CHECK(m.steady_error > 0.008);
    ClosedLoop<double, FeedbackLinearization<double>> fl(paper_plant(), FeedbackLinearization<double>(paper_fl()),
                                                         path(i));
    CHECK(run(fl, 40.0).steady_error > 8 * m.steady_error);
    CHECK(m.settle_time < 2.5);
    CHECK(e_thin < 0.005);
  }
}

TEST_CASE("smc holds its torque on a non-finite input and clips at tau_max", "[smc]") {
  BoundaryLayerSmcConfig<double> cfg = paper_smc();
  cfg.tau_max = 20;
  Smc c(cfg);
  Measurement<double> m;
  ControlOutput<double> out;
  const auto traj = Trajectory<double>::line();
  CHECK(c.step(m, traj(0.0), out).has(Fault::TorqueLimited));  // the paper's start asks for ~95 N m
  CHECK(out.tau.cwiseAbs().maxCoeff() == 20);
  const ControlVector<double> good = out.tau;
  m.pose[2] = std::numeric_limits<double>::infinity();
  CHECK(c.step(m, traj(0.001), out).has(Fault::NonFiniteInput));
  CHECK(out.tau == good);
}

TEST_CASE("BoundaryLayerSmcConfig::check and init report each configuration error", "[smc][config]") {
  const BoundaryLayerSmcConfig<double> good = paper_smc();
  CHECK(good.check() == ConfigError::None);
  CHECK(Smc().init_status() == ConfigError::NotInitialised);
  auto expect = [](const BoundaryLayerSmcConfig<double>& c, ConfigError e) {
    INFO(to_string(e));
    CHECK(c.check() == e);
    Smc f;
    CHECK(f.init(c) == e);
    CHECK(Smc(c).init_status() == e);
    Measurement<double> m;
    ControlOutput<double> out;
    f.step(m, Trajectory<double>::line()(0.0), out);
    CHECK(out.tau.allFinite());
  };
  BoundaryLayerSmcConfig<double> c = good;
  c.tracking.Lambda[1] = 0;
  expect(c, ConfigError::NonPositiveGain);
  c = good;
  c.phi[0] = std::numeric_limits<double>::quiet_NaN();
  expect(c, ConfigError::NonFinite);
  c = good;
  c.tau_max = std::numeric_limits<double>::quiet_NaN();
  expect(c, ConfigError::NonFinite);
  c = good;
  c.K[1] = -6;
  expect(c, ConfigError::NonPositiveGain);
  c = good;
  c.eta[0] = -1;
  expect(c, ConfigError::NegativeGain);
  c = good;
  c.phi[1] = 0;
  expect(c, ConfigError::NonPositiveBound);
  c = good;
  c.tau_max = 0;
  expect(c, ConfigError::NonPositiveBound);
  c = good;
  c.M_hat << 1, 1, 1, 1;
  expect(c, ConfigError::SingularMhat);
}
