// Shared set-up for the closed-loop tests: the paper's Section 4 scenario.
#pragma once

#include "wmr/wmr.hpp"

namespace wmr_test {

using namespace wmr;

// The set-up is wmr::paper's (include/wmr/paper.hpp); these are the tests' short names.
template <class Scalar = double>
SlippingWmr<Scalar> paper_plant(bool slip = true, bool dist = true) {
  return paper::model<Scalar>(slip, dist);
}

template <class Scalar = double>
AsmcConfig<Scalar> paper_asmc(Scalar mhat_ratio = Scalar(paper::kMhatRatio)) {
  return paper::asmc_config<Scalar>(mhat_ratio);
}

template <class Scalar = double>
FeedbackLinearizationConfig<Scalar> paper_fl(Scalar mhat_ratio = Scalar(paper::kMhatRatio)) {
  return paper::feedback_linearization_config<Scalar>(mhat_ratio);
}

template <class Scalar = double>
FeedbackLinearizationIntegralConfig<Scalar> paper_fli(Scalar mhat_ratio = Scalar(paper::kMhatRatio)) {
  return paper::feedback_linearization_integral_config<Scalar>(mhat_ratio);
}

template <class Scalar = double>
BacksteppingConfig<Scalar> paper_backstepping(Scalar mhat_ratio = Scalar(paper::kMhatRatio)) {
  return paper::backstepping_config<Scalar>(mhat_ratio);
}

/// The pure-pursuit baseline on the paper's robot, look-ahead, Mhat and period (pure_pursuit.hpp).
template <class Scalar = double>
PurePursuitConfig<Scalar> paper_pure_pursuit(Scalar mhat_ratio = Scalar(paper::kMhatRatio)) {
  PurePursuitConfig<Scalar> c =
      PurePursuitConfig<Scalar>::from_robot(paper::robot<Scalar>(), Scalar(paper::kC), mhat_ratio);
  c.tracking.Lambda << Scalar(paper::kLambda), Scalar(paper::kLambda);
  c.dt = Scalar(paper::kDt);
  return c;
}

template <class Scalar = double>
BoundaryLayerSmcConfig<Scalar> paper_smc(Scalar mhat_ratio = Scalar(paper::kMhatRatio)) {
  return paper::boundary_layer_smc_config<Scalar>(mhat_ratio);
}

/// Run `seconds` of the loop; metrics with the tail window = last 5 s.
template <class Loop>
TrackingMetrics run(Loop& loop, double seconds) {
  const long n = static_cast<long>(seconds * 1000 + 0.5);
  MetricsAccumulator acc(1e-3, seconds);
  for (long k = 0; k < n; ++k) {
    const auto& r = loop.step();
    acc.add(r.t, r.e, r.control.tau);
  }
  return acc.result();
}

/// The TurtleBot3 Burger as the URDF loader reduces data/robots/turtlebot3_burger.urdf
/// (data/robots/README.md; test_urdf checks the loader gives these values).
inline RobotParameters<double> turtlebot3() {
  RobotParameters<double> p;
  p.m_G = 0.944735;
  p.I_G = 0.00231141;
  p.a = -0.00429;
  p.m_W = 0.0284989;
  p.I_W = 1.55177e-05;
  p.I_D = 8.5283e-06;
  p.b = 0.080;
  p.r = 0.033;
  return p;
}

}  // namespace wmr_test
