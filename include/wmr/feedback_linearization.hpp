// Feedback-linearisation baseline (in the spirit of the paper's ref. [11]):
// the nominal model with slips and tau_d ignored, same measurements and the
// same closed-loop poles as the ASMC (e'' + (K + Lambda) e' + K Lambda e = 0):
//   tau = Mhat [h^-1 (-K s) - kappa] + Bhat(mu) v,   Bhat = ratio Bc mu J
// With the true model and no slip this gives s' = -K s exactly.
#pragma once

#include <cmath>
#include <limits>

#include "wmr/config_error.hpp"
#include "wmr/control_output.hpp"
#include "wmr/controller_shell.hpp"
#include "wmr/motor.hpp"
#include "wmr/nominal.hpp"
#include "wmr/paper_values.hpp"
#include "wmr/recovery.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/status.hpp"
#include "wmr/tracking.hpp"
#include "wmr/traction.hpp"

namespace wmr {

template <class Scalar>
struct FeedbackLinearizationConfig {
  TrackingConfig<Scalar> tracking{};
  Vector2<Scalar> K = Vector2<Scalar>(paper::kK, paper::kK);
  Matrix2<Scalar> M_hat = Matrix2<Scalar>::Zero();
  Scalar Bc_hat{0};  ///< nominal B coefficient (ratio Bc)
  Scalar tau_max{std::numeric_limits<Scalar>::infinity()};
  MotorLimits<Scalar> motor{};  ///< the drive motors' torque-speed line on top of tau_max (motor.hpp; none by default)
  Scalar dt{Scalar(paper::kDt)};      ///< control period (s): the supervisor's hand-over ramp
  RecoveryConfig<Scalar> recovery{};  ///< any-start supervisor (recovery.hpp), as the ASMC's
  TractionConfig<Scalar> traction{};  ///< traction and tipping control (traction.hpp); off by default

  /// Its declared gain (field.hpp): K of eq. (29), as the ASMC's.
  template <class Self, class Visit>
  static void visit_gains(Self& c, Visit&& visit) {
    visit(c.K, kGainKSpec);
  }

  /// The first problem, or ConfigError::None: the tracking output, the supervisor, every
  /// number finite (tau_max may be +inf), K > 0, Mhat invertible, tau_max > 0.
  ConfigError check() const noexcept {
    const ConfigError t = tracking.check();
    if (t != ConfigError::None) return t;
    const ConfigError rc = recovery.check();
    if (rc != ConfigError::None) return rc;
    const ConfigError tc = traction.check();
    if (tc != ConfigError::None) return tc;
    const Scalar all[] = {K[0], K[1], M_hat(0, 0), M_hat(0, 1), M_hat(1, 0), M_hat(1, 1), Bc_hat, dt};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    if (std::isnan(tau_max)) return ConfigError::NonFinite;
    if (!(dt > 0)) return ConfigError::NonPositiveDt;
    if (!(K[0] > 0 && K[1] > 0)) return ConfigError::NonPositiveGain;
    if (!(tau_max > 0)) return ConfigError::NonPositiveBound;
    Matrix2<Scalar> inv;
    if (!invert2(M_hat, inv)) return ConfigError::SingularMhat;
    return check_motor(motor);
  }

  static FeedbackLinearizationConfig from_robot(const RobotParameters<Scalar>& p, Scalar C = Scalar(0.5),
                                                Scalar mhat_ratio = Scalar(0.8)) noexcept {
    FeedbackLinearizationConfig c;
    set_nominal_model(c, p, C, mhat_ratio);
    return c;
  }
};

/// Traction: traction.hpp's control (default) or NoTractionControl<Scalar> (compiled out).
/// init(), init_status(), reset(), step() and config() are the shell's (controller_shell.hpp).
template <class Scalar, class Traction = TractionControl<Scalar>>
class FeedbackLinearization : public ControllerShell<FeedbackLinearization<Scalar, Traction>,
                                                     FeedbackLinearizationConfig<Scalar>, Scalar, Traction> {
  using Shell =
      ControllerShell<FeedbackLinearization<Scalar, Traction>, FeedbackLinearizationConfig<Scalar>, Scalar, Traction>;
  friend Shell;

 public:
  using Config = FeedbackLinearizationConfig<Scalar>;
  static constexpr bool kEstimatesF = false;
  /// control_law computes the whole tracking state (tracking()) from m first, every time it runs
  /// (controller_shell.hpp: exact_tracking()).
  static constexpr bool kFullTracking = true;

  FeedbackLinearization() noexcept = default;
  /// init(cfg); its result stays available as init_status().
  explicit FeedbackLinearization(const Config& cfg) noexcept { this->init(cfg); }

  const TrackingState<Scalar>& tracking() const noexcept { return ts_; }
  Scalar weight_norm() const noexcept { return Scalar(0); }

 private:
  using Shell::cfg_;

  // tau = Mhat [h^-1 (-K s) - kappa] + Bhat(mu) v, then the any-start supervisor.
  WMR_INLINE bool control_law(const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref,
                              ControlVector<Scalar>& cand, ControlOutput<Scalar>&, StepStatus& st) noexcept {
    compute_tracking(cfg_.tracking, m, ref, ts_, st);
    const Vector2<Scalar> u = ts_.h_inv * (-cfg_.K.cwiseProduct(ts_.s)) - ts_.kappa;
    cand = cfg_.M_hat * u + (cfg_.Bc_hat * ts_.mu) * apply_J(Vector2<Scalar>(m.wheel_rates));
    this->supervise(ts_, m, ref, cand, st);
    return true;
  }

  TrackingState<Scalar> ts_{};
};

}  // namespace wmr
