// The feedback-linearisation baseline with the same gains and Mhat, run in the
// shadow of the ASMC (same measurement, its torque unused) to measure its cost.
#include "app.hpp"

namespace fw {

Baseline baseline;

void baseline_init() noexcept {
  baseline.init(wmr::FeedbackLinearizationConfig<Scalar>::from_robot(wmr::RobotParameters<Scalar>::table1(),
                                                                     Scalar(0.5), Scalar(0.8)));
}

wmr::StepStatus baseline_step(const Measurement& m, const Reference& ref, Output& out) noexcept {
  return baseline.step(m, ref, out);
}

}  // namespace fw
