// Sliding-mode baseline without networks ("smc", docs/MODEL.md "Baselines"):
// the ASMC's sliding surface s = e' + Lambda e of eq. (18), the nominal
// equivalent control of the FL baseline, and a switching term smoothed by a
// boundary layer of width phi (Slotine and Li, "Applied Nonlinear Control",
// 1991, sec. 7.2):
//   tau = Mhat [h^-1 (-K s - eta sat(s/phi)) - kappa] + Bhat(mu) v,  sat(x) = clamp(x, -1, 1)
// (componentwise). With eq. (21) and Mhat = M: s' = -K s - eta sat(s/phi) + delta,
// delta = -h M^-1 d + Psi2 (slip and tau_d): outside the layer s moves towards
// it as long as |delta_i| < eta_i; inside, the law is linear with gain
// K + eta/phi, so s_i settles near delta_i/(K + eta/phi) -- the layer trades
// the chattering of sign(s) for a steady error that shrinks with phi.
// Gains: eta = 3 m/s^2 (the paper's tau_d gives |h M^-1 d| ~ 1.6 m/s^2 at the
// set point, 2 with Mhat = 0.8 M), phi = 0.05 m/s: gain in the layer
// K + eta/phi = 66 1/s, 53 with Mhat = 0.8 M, far below the 2/dt = 2000 1/s
// where the forward-Euler (sample-and-hold) loop would chatter. The ASMC with
// Gamma = 0 is the same law with eta = 0, without kappa and without Bhat;
// eta = 0 here is the FL baseline bit for bit.
// Measured under the paper's slip and tau_d (mean |e| over the last 5 s of
// 40 s): 13.2 mm on line, circle and figure-eight (phi = 0.01: 2.9 mm, with
// no more torque variation than FL's at 1 ms; phi = 0.2: 41 mm).
// No integrator, no estimate: the steady error is what the layer leaves.
#pragma once

#include <cmath>
#include <limits>

#include "wmr/field.hpp"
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
struct BoundaryLayerSmcConfig {
  TrackingConfig<Scalar> tracking{};                          ///< r, b, C, Lambda, zeta_dot source
  Vector2<Scalar> K = Vector2<Scalar>(paper::kK, paper::kK);  ///< diag(K) (1/s), as eq. (29)
  Vector2<Scalar> eta = Vector2<Scalar>(3, 3);                ///< switching gain (m/s^2), above |h M^-1 d|
  Vector2<Scalar> phi = Vector2<Scalar>(0.05, 0.05);          ///< boundary-layer width (m/s)
  Matrix2<Scalar> M_hat = Matrix2<Scalar>::Zero();
  Scalar Bc_hat{0};                                         ///< nominal B coefficient (ratio Bc)
  Scalar tau_max{std::numeric_limits<Scalar>::infinity()};  ///< |tau_i| limit (off by default)
  MotorLimits<Scalar> motor{};  ///< the drive motors' torque-speed line on top of tau_max (motor.hpp; none by default)
  Scalar dt{Scalar(paper::kDt)};      ///< control period (s): the supervisor's hand-over ramp
  RecoveryConfig<Scalar> recovery{};  ///< any-start supervisor (recovery.hpp), as the ASMC's
  TractionConfig<Scalar> traction{};  ///< traction and tipping control (traction.hpp); off by default

  /// Its gains, declared once (field.hpp): K of eq. (29), as the ASMC's; its own --smc-eta, --smc-phi (one value for
  /// both wheels).
  template <class Self, class Visit>
  static void visit_gains(Self& c, Visit&& visit) {
    visit(c.K, kGainKSpec);
    visit(c.eta, FieldSpec{"smc-eta", "ETA", "eta", "m/s^2", "the switching gain eta, above |h M^-1 d|", 0, 1e6, false,
                           0.3, 100, true});
    visit(c.phi,
          FieldSpec{"smc-phi", "PHI", "phi", "m/s", "the boundary layer's width phi", 0, 1e3, true, 0.001, 0.5, true});
  }

  /// The first problem, or ConfigError::None (in this order): the tracking
  /// output, the supervisor, every number finite (tau_max may be +inf), dt > 0, K > 0, eta >= 0,
  /// phi > 0 and tau_max > 0, Mhat invertible.
  ConfigError check() const noexcept {
    const ConfigError t = tracking.check();
    if (t != ConfigError::None) return t;
    const ConfigError rc = recovery.check();
    if (rc != ConfigError::None) return rc;
    const ConfigError tc = traction.check();
    if (tc != ConfigError::None) return tc;
    const Scalar all[] = {K[0],        K[1],        eta[0],      eta[1],      phi[0], phi[1],
                          M_hat(0, 0), M_hat(0, 1), M_hat(1, 0), M_hat(1, 1), Bc_hat, dt};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    if (std::isnan(tau_max)) return ConfigError::NonFinite;
    if (!(dt > 0)) return ConfigError::NonPositiveDt;
    if (!(K[0] > 0 && K[1] > 0)) return ConfigError::NonPositiveGain;
    if (!(eta[0] >= 0 && eta[1] >= 0)) return ConfigError::NegativeGain;
    if (!(phi[0] > 0 && phi[1] > 0 && tau_max > 0)) return ConfigError::NonPositiveBound;
    Matrix2<Scalar> inv;
    if (!invert2(M_hat, inv)) return ConfigError::SingularMhat;
    return check_motor(motor);
  }

  /// Mhat = ratio M, Bc_hat = ratio Bc (as FeedbackLinearizationConfig), the gains above.
  static BoundaryLayerSmcConfig from_robot(const RobotParameters<Scalar>& p, Scalar C = Scalar(0.5),
                                           Scalar mhat_ratio = Scalar(0.8)) noexcept {
    BoundaryLayerSmcConfig c;
    set_nominal_model(c, p, C, mhat_ratio);
    return c;
  }
};

/// Traction: traction.hpp's control (default) or NoTractionControl<Scalar> (compiled out).
/// init(), init_status(), reset(), step() and config() are the shell's (controller_shell.hpp).
template <class Scalar, class Traction = TractionControl<Scalar>>
class BoundaryLayerSmc
    : public ControllerShell<BoundaryLayerSmc<Scalar, Traction>, BoundaryLayerSmcConfig<Scalar>, Scalar, Traction> {
  using Shell = ControllerShell<BoundaryLayerSmc<Scalar, Traction>, BoundaryLayerSmcConfig<Scalar>, Scalar, Traction>;
  friend Shell;

 public:
  using Config = BoundaryLayerSmcConfig<Scalar>;
  static constexpr bool kEstimatesF = false;
  /// control_law computes the whole tracking state (tracking()) from m first, every time it runs
  /// (controller_shell.hpp: exact_tracking()).
  static constexpr bool kFullTracking = true;

  BoundaryLayerSmc() noexcept = default;
  /// init(cfg); its result stays available as init_status().
  explicit BoundaryLayerSmc(const Config& cfg) noexcept { this->init(cfg); }

  const TrackingState<Scalar>& tracking() const noexcept { return ts_; }
  Scalar weight_norm() const noexcept { return Scalar(0); }

 private:
  using Shell::cfg_;

  // tau = Mhat [h^-1 (-K s - eta sat(s/phi)) - kappa] + Bhat(mu) v, then the any-start supervisor.
  WMR_INLINE bool control_law(const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref,
                              ControlVector<Scalar>& cand, ControlOutput<Scalar>&, StepStatus& st) noexcept {
    compute_tracking(cfg_.tracking, m, ref, ts_, st);
    Vector2<Scalar> sw;  // eta sat(s/phi)
    for (int i = 0; i < 2; ++i) {
      const Scalar x = ts_.s[i] / cfg_.phi[i];
      sw[i] = cfg_.eta[i] * (x > Scalar(1) ? Scalar(1) : (x < Scalar(-1) ? Scalar(-1) : x));
    }
    const Vector2<Scalar> u = ts_.h_inv * (-cfg_.K.cwiseProduct(ts_.s) - sw) - ts_.kappa;
    cand = cfg_.M_hat * u + (cfg_.Bc_hat * ts_.mu) * apply_J(Vector2<Scalar>(m.wheel_rates));
    this->supervise(ts_, m, ref, cand, st);
    return true;
  }

  TrackingState<Scalar> ts_{};
};

}  // namespace wmr
