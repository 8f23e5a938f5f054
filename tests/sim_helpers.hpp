// Shared set-up for the closed-loop tests: the paper's Section 4 scenario.
#pragma once

#include "wmr/wmr.hpp"

namespace wmr_test {

using namespace wmr;

template <class Scalar = double>
SlippingWmr<Scalar> paper_plant(bool slip = true, bool dist = true) {
  return SlippingWmr<Scalar>(RobotParameters<Scalar>::table1(),
                             slip ? SlipProfile<Scalar>::paper() : SlipProfile<Scalar>::none(),
                             dist ? Disturbance<Scalar>::paper() : Disturbance<Scalar>::none());
}

template <class Scalar = double>
AsmcConfig<Scalar> paper_asmc(Scalar mhat_ratio = Scalar(0.8)) {
  return AsmcConfig<Scalar>::from_robot(RobotParameters<Scalar>::table1(), Scalar(0.5), mhat_ratio);
}

template <class Scalar = double>
FeedbackLinearizationConfig<Scalar> paper_fl(Scalar mhat_ratio = Scalar(0.8)) {
  return FeedbackLinearizationConfig<Scalar>::from_robot(RobotParameters<Scalar>::table1(), Scalar(0.5), mhat_ratio);
}

/// Run `seconds` of the loop; metrics with the tail window = last 5 s.
template <class Loop>
TrackingMetrics run(Loop& loop, double seconds) {
  const long n = static_cast<long>(seconds * 1000 + 0.5);
  MetricsAccumulator acc(1e-3, seconds - 5.0);
  for (long k = 0; k < n; ++k) {
    const auto& r = loop.step();
    acc.add(r.t, r.e, r.control.tau);
  }
  return acc.result();
}

}  // namespace wmr_test
