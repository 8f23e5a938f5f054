// The paper's Section 4 simulation set-up in one place (docs/MODEL.md holds the
// corrections and our choices): the Table 1 robot, the gains of eq. (29)-(30)
// (K = diag(6, 6), Lambda = diag(2, 2), Gamma = 0.005, sigma = 0.15, one
// product node), the look-ahead C = 0.5 m, Mhat = 0.8 M, the 1 ms control
// period, 40 s runs, the "paper" slip profile (ours: the paper gives only a
// figure) and the paper's tau_d = [3 + sin(0.5 t), 2.5 + cos(0.4 t)] N m, and
// the two examples' targets, eq. (40) and (41). Tests, benchmarks and the
// firmware take the set-up from here instead of keeping copies.
#pragma once

#include "wmr/asmc.hpp"
#include "wmr/backstepping.hpp"
#include "wmr/boundary_layer_smc.hpp"
#include "wmr/disturbance.hpp"
#include "wmr/feedback_linearization.hpp"
#include "wmr/feedback_linearization_integral.hpp"
#include "wmr/paper_values.hpp"
#include "wmr/plant.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/simulator.hpp"
#include "wmr/slip.hpp"
#include "wmr/trajectory.hpp"

namespace wmr {
namespace paper {

/// Table 1.
template <class Scalar>
RobotParameters<Scalar> robot() noexcept {
  return RobotParameters<Scalar>::table1();
}

/// The slip profile (a slippery patch from 5 to 15 s, docs/MODEL.md).
template <class Scalar>
SlipProfile<Scalar> slip() noexcept {
  return SlipProfile<Scalar>::paper();
}

/// tau_d = [3 + sin(0.5 t), 2.5 + cos(0.4 t)] N m.
template <class Scalar>
Disturbance<Scalar> disturbance() noexcept {
  return Disturbance<Scalar>::paper();
}

/// The robot model with (or without) the slips and tau_d.
template <class Scalar>
SlippingWmr<Scalar> model(bool with_slip = true, bool with_disturbance = true) noexcept {
  return SlippingWmr<Scalar>(robot<Scalar>(), with_slip ? slip<Scalar>() : SlipProfile<Scalar>::none(),
                             with_disturbance ? disturbance<Scalar>() : Disturbance<Scalar>::none());
}

/// The simulated robot at the 1 ms control period from M at the origin,
/// theta = 0, wheels at rest (the plant of plant_concept.hpp).
template <class Scalar>
SlippingSimulator<Scalar> plant(bool with_slip = true, bool with_disturbance = true) noexcept {
  return SlippingSimulator<Scalar>(model<Scalar>(with_slip, with_disturbance), Scalar(kDt));
}

/// The ASMC of eq. (29)-(30) with the paper's gains for robot p.
template <class Scalar>
AsmcConfig<Scalar> asmc_config(Scalar mhat_ratio = Scalar(kMhatRatio),
                               const RobotParameters<Scalar>& p = robot<Scalar>()) noexcept {
  AsmcConfig<Scalar> c = AsmcConfig<Scalar>::from_robot(p, Scalar(kC), mhat_ratio);
  c.tracking.Lambda << Scalar(kLambda), Scalar(kLambda);
  c.K << Scalar(kK), Scalar(kK);
  c.Gamma = Scalar(kGamma);
  c.sigma = Scalar(kSigma);
  c.dt = Scalar(kDt);
  return c;
}

/// The feedback-linearisation baseline with the same poles and Mhat.
template <class Scalar>
FeedbackLinearizationConfig<Scalar> feedback_linearization_config(
    Scalar mhat_ratio = Scalar(kMhatRatio), const RobotParameters<Scalar>& p = robot<Scalar>()) noexcept {
  FeedbackLinearizationConfig<Scalar> c = FeedbackLinearizationConfig<Scalar>::from_robot(p, Scalar(kC), mhat_ratio);
  c.tracking.Lambda << Scalar(kLambda), Scalar(kLambda);
  c.K << Scalar(kK), Scalar(kK);
  return c;
}

/// The feedback-linearisation baseline with integral action ("fl-i"): the
/// paper's K, Lambda, Mhat and control period, K_I = 8 (the project's choice,
/// feedback_linearization_integral.hpp).
template <class Scalar>
FeedbackLinearizationIntegralConfig<Scalar> feedback_linearization_integral_config(
    Scalar mhat_ratio = Scalar(kMhatRatio), const RobotParameters<Scalar>& p = robot<Scalar>()) noexcept {
  FeedbackLinearizationIntegralConfig<Scalar> c =
      FeedbackLinearizationIntegralConfig<Scalar>::from_robot(p, Scalar(kC), mhat_ratio);
  c.tracking.Lambda << Scalar(kLambda), Scalar(kLambda);
  c.K << Scalar(kK), Scalar(kK);
  c.dt = Scalar(kDt);
  return c;
}

/// The Kanayama backstepping baseline ("backstepping") with the same C, Mhat
/// and control period (its gains are the project's, backstepping.hpp); Lambda
/// is the paper's, for the logged s only.
template <class Scalar>
BacksteppingConfig<Scalar> backstepping_config(Scalar mhat_ratio = Scalar(kMhatRatio),
                                               const RobotParameters<Scalar>& p = robot<Scalar>()) noexcept {
  BacksteppingConfig<Scalar> c = BacksteppingConfig<Scalar>::from_robot(p, Scalar(kC), mhat_ratio);
  c.tracking.Lambda << Scalar(kLambda), Scalar(kLambda);
  c.dt = Scalar(kDt);
  return c;
}

/// The boundary-layer sliding-mode baseline ("smc"): the paper's K, Lambda
/// and Mhat, eta = 3, phi = 0.05 (the project's, boundary_layer_smc.hpp).
template <class Scalar>
BoundaryLayerSmcConfig<Scalar> boundary_layer_smc_config(Scalar mhat_ratio = Scalar(kMhatRatio),
                                                         const RobotParameters<Scalar>& p = robot<Scalar>()) noexcept {
  BoundaryLayerSmcConfig<Scalar> c = BoundaryLayerSmcConfig<Scalar>::from_robot(p, Scalar(kC), mhat_ratio);
  c.tracking.Lambda << Scalar(kLambda), Scalar(kLambda);
  c.K << Scalar(kK), Scalar(kK);
  return c;
}

/// Example 1: the line of eq. (40).
template <class Scalar>
Trajectory<Scalar> example1() noexcept {
  return Trajectory<Scalar>::line();
}

/// Example 2: the circle of eq. (41).
template <class Scalar>
Trajectory<Scalar> example2() noexcept {
  return Trajectory<Scalar>::circle();
}

}  // namespace paper
}  // namespace wmr
