// Step status: what a controller step detected and how it was handled.
// Steps never throw; they return these flags (Ruckig-style result) and the
// torque they return is always finite, for any input and any configuration
// (one that check() refuses included). Every controller runs its law inside
// the one shell of controller_shell.hpp, which guarantees it:
//  * a non-finite input or law output holds the last torque sent (finite,
//    within every limit when it was sent);
//  * the torque limit is tau_max for tau_max >= 0 (+inf: no limit); a tau_max
//    that check() refuses as NaN (ConfigError::NonFinite) or as negative
//    (NonPositiveBound) limits the torque to 0: no torque rather than an
//    unlimited one, and init() reports the error.
#pragma once

#include <cstdint>

namespace wmr {

enum class Fault : std::uint32_t {
  NonFiniteInput = 1u << 0,     ///< NaN/Inf in the measurement or reference: last good torque held
  SingularH = 1u << 1,          ///< |zeta1| below its floor: h regularised (Remark 2)
  NonFiniteOutput = 1u << 2,    ///< the law gave NaN/Inf: last good torque held, networks reset
  DilationProjected = 1u << 3,  ///< a wavelet dilation was pushed back from 0
  WeightReset = 1u << 4,        ///< non-finite weights: networks restored to their initial weights
  WeightClamped = 1u << 5,      ///< weight vector scaled back onto its norm bound
  TorqueLimited = 1u << 6,      ///< torque saturated at tau_max: no learning this step (anti-windup)
  StaleInput = 1u << 7,         ///< measurement bit-identical to the previous one while the target moves: no learning
  Recovering = 1u << 8,  ///< outside the law's domain (target abeam, behind or too near): recovery law blended in, no
                         ///< learning (recovery.hpp)
  TractionLimited = 1u << 9,  ///< a wheel slips or its torque window acts: no learning (traction.hpp)
  TipLimited = 1u << 10,      ///< the wheel torques' sum clamped to keep every normal load positive (traction.hpp)
};

struct StepStatus {
  std::uint32_t flags = 0;

  constexpr bool ok() const noexcept { return flags == 0; }
  constexpr bool has(Fault f) const noexcept { return (flags & static_cast<std::uint32_t>(f)) != 0; }
  constexpr void set(Fault f) noexcept { flags |= static_cast<std::uint32_t>(f); }
  /// True when the step could not run the control law on this measurement.
  constexpr bool degraded() const noexcept {
    return has(Fault::NonFiniteInput) || has(Fault::NonFiniteOutput) || has(Fault::WeightReset);
  }
};

}  // namespace wmr
