// The plain output struct every controller step fills (the caller owns it).
#pragma once

#include "wmr/status.hpp"
#include "wmr/types.hpp"

namespace wmr {

/// Output of one controller step (a plain struct the caller reads).
template <class Scalar>
struct ControlOutput {
  ControlVector<Scalar> tau = ControlVector<Scalar>::Zero();  ///< torque to hold over the next period
  Vector2<Scalar> fhat = Vector2<Scalar>::Zero();             ///< the networks' estimate of f(x)
  StepStatus status{};
};

}  // namespace wmr
