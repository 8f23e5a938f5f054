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
#include "wmr/nominal.hpp"
#include "wmr/recovery.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/status.hpp"
#include "wmr/tracking.hpp"
#include "wmr/traction.hpp"

namespace wmr {

template <class Scalar>
struct FeedbackLinearizationIntegralConfig {
  TrackingConfig<Scalar> tracking{};            ///< r, b, C, Lambda, zeta_dot source
  Vector2<Scalar> K = Vector2<Scalar>(6, 6);    ///< diag(K) (1/s), as FL's
  Vector2<Scalar> K_I = Vector2<Scalar>(8, 8);  ///< diag(K_I) (1/s^2), integral gain on sigma = int s
  Matrix2<Scalar> M_hat = Matrix2<Scalar>::Zero();
  Scalar Bc_hat{0};                                         ///< nominal B coefficient (ratio Bc)
  Scalar dt{0.001};                                         ///< control period (s): the integrator's step
  Scalar integral_max{2};                                   ///< |sigma_i| bound (m); the paper needs ~0.3
  Scalar tau_max{std::numeric_limits<Scalar>::infinity()};  ///< |tau_i| limit (off by default)
  RecoveryConfig<Scalar> recovery{};                        ///< any-start supervisor (recovery.hpp), as the ASMC's
  TractionConfig<Scalar> traction{};  ///< traction and tipping control (traction.hpp); off by default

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
    return ConfigError::None;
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

template <class Scalar>
class FeedbackLinearizationIntegral {
 public:
  using Config = FeedbackLinearizationIntegralConfig<Scalar>;
  static constexpr bool kEstimatesF = false;

  FeedbackLinearizationIntegral() noexcept = default;
  /// init(cfg); its result stays available as init_status().
  explicit FeedbackLinearizationIntegral(const Config& cfg) noexcept { init(cfg); }

  /// Set the configuration; returns cfg.check() (also kept as init_status()).
  /// A bad configuration is reported, not refused (steps stay finite).
  ConfigError init(const Config& cfg) noexcept {
    cfg_ = cfg;
    init_status_ = cfg_.check();
    // A NaN limit (reported as NonFinite) clips nothing, so the torque stays finite.
    tau_limit_ = std::isnan(cfg_.tau_max) ? std::numeric_limits<Scalar>::infinity() : cfg_.tau_max;
    reset();
    return init_status_;
  }

  /// What the last init() returned (NotInitialised before the first).
  ConfigError init_status() const noexcept { return init_status_; }

  /// Zero torque held, integrator emptied.
  void reset() noexcept {
    last_tau_.setZero();
    sigma_.setZero();
    supervisor_.reset();
    traction_.reset();
  }

  StepStatus step(const Measurement<Scalar>& measured, const TrajectoryPoint<Scalar>& ref,
                  ControlOutput<Scalar>& out) noexcept {
    const Measurement<Scalar>& m = traction_.view(cfg_.traction, measured);  // a slipping wheel's rate latched out
    StepStatus st;
    out.fhat.setZero();
    ControlVector<Scalar> tau = last_tau_;
    bool integrate = false;
    if (!all_finite(m, ref)) {
      st.set(Fault::NonFiniteInput);
    } else {
      compute_tracking(cfg_.tracking, m, ref, ts_, st);
      // tau = Mhat [h^-1 (-K s - K_I sigma) - kappa] + Bhat(mu) v
      const Vector2<Scalar> u = ts_.h_inv * (-cfg_.K.cwiseProduct(ts_.s) - cfg_.K_I.cwiseProduct(sigma_)) - ts_.kappa;
      ControlVector<Scalar> cand = cfg_.M_hat * u + (cfg_.Bc_hat * ts_.mu) * apply_J(Vector2<Scalar>(m.wheel_rates));
      supervisor_.apply(cfg_.recovery, cfg_.tracking, ts_, m, ref, cfg_.K, cfg_.M_hat, cfg_.dt, tau_limit_, cand, st);
      if (cand.allFinite()) {
        tau = cand;
        // Conditional integration (anti-windup): not while the law is clipped, h regularised
        // or the recovery law blended in.
        integrate = cand.cwiseAbs().maxCoeff() <= tau_limit_ && !st.has(Fault::SingularH) && !st.has(Fault::Recovering);
      } else {
        st.set(Fault::NonFiniteOutput);
      }
    }
    traction_.limit(cfg_.traction, tau, st);
    limit_torque(tau, tau_limit_, st);
    traction_.commit(tau);
    if (integrate && !st.has(Fault::TractionLimited) && !st.has(Fault::TipLimited)) {
      // sigma_{k+1} = sigma_k + dt s_k, each component within +-integral_max.
      for (int i = 0; i < 2; ++i) {
        const Scalar x = sigma_[i] + cfg_.dt * ts_.s[i];
        if (!std::isfinite(x)) continue;  // only with a bad dt: keep the last finite state
        sigma_[i] = x > cfg_.integral_max ? cfg_.integral_max : (x < -cfg_.integral_max ? -cfg_.integral_max : x);
      }
    }
    last_tau_ = tau;
    out.tau = tau;
    out.status = st;
    return st;
  }

  const Config& config() const noexcept { return cfg_; }
  const TrackingState<Scalar>& tracking() const noexcept { return ts_; }
  /// The integrator state sigma = int s dt (m), the value the next step uses.
  const Vector2<Scalar>& integral() const noexcept { return sigma_; }
  Scalar weight_norm() const noexcept { return Scalar(0); }

 private:
  Config cfg_{};
  ConfigError init_status_{ConfigError::NotInitialised};
  TrackingState<Scalar> ts_{};
  Scalar tau_limit_{std::numeric_limits<Scalar>::infinity()};
  ControlVector<Scalar> last_tau_ = ControlVector<Scalar>::Zero();
  Vector2<Scalar> sigma_ = Vector2<Scalar>::Zero();
  RecoverySupervisor<Scalar> supervisor_{};
  TractionControl<Scalar> traction_{};
};

}  // namespace wmr
