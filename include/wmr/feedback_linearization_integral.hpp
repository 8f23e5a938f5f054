// Feedback linearisation with integral action on the sliding vector (baseline
// "fl-i", docs/MODEL.md "Baselines"): the FL baseline of
// feedback_linearization.hpp plus the integral sigma of the sliding vector
// s = e' + Lambda e of eq. (18):
//   sigma' = s                                                       (integrator)
//   tau = Mhat [h^-1 (-K s - K_I sigma) - kappa] + Bhat(mu) v,  Bhat = ratio Bc mu J
// With the true model and no slip, a torque d that is constant in the wheel
// frame enters eq. (21) as s' = -K s - K_I sigma - h M^-1 d; near the set point
// (zeta -> [C, 0]) h is constant, so the closed loop is
//   sigma'' + K sigma' + K_I sigma = -h M^-1 d     =>  s -> 0, e -> 0
// and the paper's tau_d = [3 + sin(0.5 t), 2.5 + cos(0.4 t)] N m, nearly
// constant, is rejected (plain FL leaves e ~ h M^-1 d / (K Lambda)). Since
// sigma = e - e(0) + Lambda int e, this is a PID on e through the FL.
//
// Gains: K_I = 8 1/s^2 with the paper's K = 6, Lambda = 2. Per channel the
// nominal closed loop (Mhat = M) is (p + Lambda)(p^2 + K p + K_I) = (p + 2)^2 (p + 4):
// real poles, no overshoot from the integrator, the slowest pole that of plain
// FL (-Lambda). With Mhat = rho M (Mhat^-1 M = rho^-1 I commutes with h) the
// loop gains are rho K, rho K_I: p^2 + 6 rho p + 8 rho, damping
// 1.06 sqrt(rho) (0.95 at the paper's rho = 0.8: poles -2.4 +- 0.8j, and -2).
// K_I = K^2/4 = 9 would be the critically damped alternative (poles -3, -3).
//
// Anti-windup: sigma is integrated (forward Euler over the control period dt,
// after the torque of step k is computed with sigma_k) only on steps where the
// unclipped torque is within tau_max and h was not regularised
// (Fault::SingularH: the target abeam of M, s means nothing there), and never
// on a non-finite input or output; each |sigma_i| is clamped to integral_max.
// With K_I = 0 the law is FeedbackLinearization's, bit for bit.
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
struct FeedbackLinearizationIntegralConfig {
  TrackingConfig<Scalar> tracking{};                          ///< r, b, C, Lambda, zeta_dot source
  Vector2<Scalar> K = Vector2<Scalar>(paper::kK, paper::kK);  ///< diag(K) (1/s), as FL's
  Vector2<Scalar> K_I = Vector2<Scalar>(8, 8);                ///< diag(K_I) (1/s^2), integral gain on sigma = int s
  Matrix2<Scalar> M_hat = Matrix2<Scalar>::Zero();
  Scalar Bc_hat{0};                                         ///< nominal B coefficient (ratio Bc)
  Scalar dt{Scalar(paper::kDt)};                            ///< control period (s): the integrator's step
  Scalar integral_max{2};                                   ///< |sigma_i| bound (m); the paper needs ~0.3
  Scalar tau_max{std::numeric_limits<Scalar>::infinity()};  ///< |tau_i| limit (off by default)
  MotorLimits<Scalar> motor{};  ///< the drive motors' torque-speed line on top of tau_max (motor.hpp; none by default)
  RecoveryConfig<Scalar> recovery{};  ///< any-start supervisor (recovery.hpp), as the ASMC's
  TractionConfig<Scalar> traction{};  ///< traction and tipping control (traction.hpp); off by default

  /// Its declared gain (field.hpp): K of eq. (29), as the ASMC's.
  template <class Self, class Visit>
  static void visit_gains(Self& c, Visit&& visit) {
    visit(c.K, kGainKSpec);
  }

  /// The first problem, or ConfigError::None (in this order): the tracking
  /// output, the supervisor, every number finite (tau_max may be +inf), dt > 0, K > 0,
  /// K_I >= 0 (0: plain FL), tau_max and integral_max > 0, Mhat invertible.
  ConfigError check() const noexcept {
    const ConfigError t = tracking.check();
    if (t != ConfigError::None) return t;
    const ConfigError rc = recovery.check();
    if (rc != ConfigError::None) return rc;
    const ConfigError tc = traction.check();
    if (tc != ConfigError::None) return tc;
    const Scalar all[] = {K[0],        K[1],        K_I[0], K_I[1], M_hat(0, 0), M_hat(0, 1),
                          M_hat(1, 0), M_hat(1, 1), Bc_hat, dt,     integral_max};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    if (std::isnan(tau_max)) return ConfigError::NonFinite;
    if (!(dt > 0)) return ConfigError::NonPositiveDt;
    if (!(K[0] > 0 && K[1] > 0)) return ConfigError::NonPositiveGain;
    if (!(K_I[0] >= 0 && K_I[1] >= 0)) return ConfigError::NegativeGain;
    if (!(tau_max > 0 && integral_max > 0)) return ConfigError::NonPositiveBound;
    Matrix2<Scalar> inv;
    if (!invert2(M_hat, inv)) return ConfigError::SingularMhat;
    return check_motor(motor);
  }

  /// Mhat = ratio M, Bc_hat = ratio Bc (as FeedbackLinearizationConfig), the
  /// default gains K = 6, K_I = 8, Lambda = 2, dt = 1 ms.
  static FeedbackLinearizationIntegralConfig from_robot(const RobotParameters<Scalar>& p, Scalar C = Scalar(0.5),
                                                        Scalar mhat_ratio = Scalar(0.8)) noexcept {
    FeedbackLinearizationIntegralConfig c;
    set_nominal_model(c, p, C, mhat_ratio);
    return c;
  }
};

/// Traction: traction.hpp's control (default) or NoTractionControl<Scalar> (compiled out).
/// init(), init_status(), reset(), step() and config() are the shell's (controller_shell.hpp).
template <class Scalar, class Traction = TractionControl<Scalar>>
class FeedbackLinearizationIntegral
    : public ControllerShell<FeedbackLinearizationIntegral<Scalar, Traction>,
                             FeedbackLinearizationIntegralConfig<Scalar>, Scalar, Traction> {
  using Shell = ControllerShell<FeedbackLinearizationIntegral<Scalar, Traction>,
                                FeedbackLinearizationIntegralConfig<Scalar>, Scalar, Traction>;
  friend Shell;

 public:
  using Config = FeedbackLinearizationIntegralConfig<Scalar>;
  static constexpr bool kEstimatesF = false;
  /// control_law computes the whole tracking state (tracking()) from m first, every time it runs
  /// (controller_shell.hpp: exact_tracking()).
  static constexpr bool kFullTracking = true;

  FeedbackLinearizationIntegral() noexcept = default;
  /// init(cfg); its result stays available as init_status().
  explicit FeedbackLinearizationIntegral(const Config& cfg) noexcept { this->init(cfg); }

  const TrackingState<Scalar>& tracking() const noexcept { return ts_; }
  /// The integrator state sigma = int s dt (m), the value the next step uses.
  const Vector2<Scalar>& integral() const noexcept { return sigma_; }
  Scalar weight_norm() const noexcept { return Scalar(0); }

 private:
  using Shell::cfg_;

  void on_reset() noexcept { sigma_.setZero(); }  // integrator emptied

  // tau = Mhat [h^-1 (-K s - K_I sigma) - kappa] + Bhat(mu) v, then the any-start supervisor.
  WMR_INLINE bool control_law(const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref,
                              ControlVector<Scalar>& cand, ControlOutput<Scalar>&, StepStatus& st) noexcept {
    compute_tracking(cfg_.tracking, m, ref, ts_, st);
    const Vector2<Scalar> u = ts_.h_inv * (-cfg_.K.cwiseProduct(ts_.s) - cfg_.K_I.cwiseProduct(sigma_)) - ts_.kappa;
    cand = cfg_.M_hat * u + (cfg_.Bc_hat * ts_.mu) * apply_J(Vector2<Scalar>(m.wheel_rates));
    this->supervise(ts_, m, ref, cand, st);
    return true;
  }

  // Conditional integration (anti-windup): not while the law is clipped or limited,
  // h regularised or the recovery law blended in.
  WMR_INLINE void adapt(bool in_charge, StepStatus& st) noexcept {
    if (!in_charge || st.has(Fault::SingularH) || st.has(Fault::Recovering)) return;
    integrate_clamped(sigma_, ts_.s, cfg_.dt,
                      cfg_.integral_max);  // sigma_{k+1} = sigma_k + dt s_k, within +-integral_max
  }

  TrackingState<Scalar> ts_{};
  Vector2<Scalar> sigma_ = Vector2<Scalar>::Zero();
};

}  // namespace wmr
