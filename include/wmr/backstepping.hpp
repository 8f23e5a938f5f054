// Kinematic backstepping baseline ("backstepping", docs/MODEL.md "Baselines"):
// a Kanayama tracking law on the posture of the axle midpoint M gives the
// wheel rates, a PI wheel-rate loop through Mhat gives the torque. No sliding
// surface, no h: nothing is singular when the target is abeam or behind.
//
// 1. Reference posture for M (the "hitch point" reference). The loop logs the
//    error of P = M + C [cos th, sin th] w.r.t. D (eq. 18), so M's reference is
//    the posture that puts P on D while moving as a unicycle can:
//      p_r = p_D - C t(th_r),  t(a) = [cos a, sin a],  n(a) = [-sin a, cos a]
//      th_r' = w_r = n(th_r) . p_D' / C                 (M's velocity p_r' stays along t(th_r))
//      v_r = t(th_r) . p_D'                             (then p_r' = v_r t(th_r) exactly)
//    th_r is the controller's own state (forward Euler over dt), started at the
//    path's tangent atan2(p_D') on the first step after reset() (the robot's
//    heading if |p_D'| = 0). On a line th_r converges to the tangent at the
//    rate |p_D'|/C; on a curve it lags it (on a circle of radius R by
//    asin(C/R)), as a trailer hitched at distance C behind D does. Because
//    p_r + C t(th_r) = p_D at every step, Kanayama's convergence of M onto
//    (p_r, th_r) is convergence of P onto D: the logged |e| is comparable with
//    the other controllers'. (The simpler p_r = p_D - C t(atan2 p_D'), heading
//    atan2 p_D', w = (p_D' x p_D'')/|p_D'|^2 is not a unicycle motion on a
//    curve -- p_r' has the lateral part -C w -- and leaves P off D by a
//    curvature-dependent amount: measured without slip or tau_d, 29 mm on the
//    paper's circle and 89 mm on the figure-eight, against < 0.1 mm here. This form
//    needs neither p_D'' nor a guard for |p_D'| -> 0: w_r and v_r go to 0 with it.)
// 2. Kanayama et al., "A stable tracking control method for an autonomous
//    mobile robot", ICRA 1990, on the posture error in M's frame
//      [e_x; e_y] = R^T (p_r - p_M),  e_th = remainder(th_r - th, 2 pi)
//      v_c = v_r cos e_th + k_x e_x
//      w_c = w_r + v_r (k_y e_y + k_th sin e_th)
//    Linearised about zero error at constant v_r: e_x' = -k_x e_x + w_r e_y,
//    e_y'' + v_r k_th e_y' + v_r^2 k_y e_y = 0: damping k_th/(2 sqrt(k_y)) at
//    any speed. Gains k_x = 2 1/s (Lambda's rate), k_y = 9 1/m^2, k_th = 6 1/m:
//    critically damped, lateral natural frequency 3 v_r (3.4 rad/s on the line,
//    2.3 on the circle), below the wheel loop's 10 rad/s. (k_y = 4, k_th = 4
//    halves the first instant's torque peak, ~400 instead of ~660 N m on the
//    line, and doubles the steady error: 1.2 / 1.8 / 3.2 cm instead of
//    0.5 / 0.7 / 1.5 cm on line / circle / figure-eight under the paper's slip
//    and tau_d: what is left is the slip, which the law sees only through the
//    posture error it causes; the wheel loop's integral removes tau_d.)
//    Desired wheel rates (eq. 3-4 without slip): v_d = [(v_c + b w_c)/r, (v_c - b w_c)/r].
//    Not capped at a motor's speed as pure pursuit's are: measured on the
//    gallery, scaling v_d within 0.9 of the no-load speed lost 5 of 24 runs
//    (Kanayama's e_x then grows and asks still more), capping the forward part
//    first lost 23; uncapped, all 24 are ok.
// 3. Wheel-rate loop: with M v' + B(w) v + d = tau (eq. 20) and e_v = v_d - v,
//      iota' = e_v                                                   (integrator)
//      tau = Mhat (v_d' + K_p e_v + K_i iota) + Bhat(mu) v,  Bhat = ratio Bc mu J
//    With Mhat = M and d = 0: e_v'' + K_p e_v' + K_i e_v = 0 per wheel; the
//    integral rejects a constant d (the paper's tau_d). K_p = 20 1/s,
//    K_i = 100 1/s^2: a double pole at -10 (Mhat = 0.8 M: -8 +- 4j, damping
//    0.89). The gains multiply Mhat, so the bandwidth is the same on any robot.
//    The feed-forward v_d' is the exact derivative of v_d along the measured
//    motion (the measured pose rate, or the encoders' when
//    tracking.zeta_dot_source = Encoders) and p_D'': differentiating v_c, w_c
//    with e_x' = w e_y + [R^T (p_r' - p_M')]_x, e_y' = -w e_x + [R^T (p_r' - p_M')]_y,
//    e_th' = w_r - w, v_r' = w_r (n . p_D') + t . p_D'', w_r' = (n . p_D'' - w_r v_r)/C.
//    Anti-windup: iota is integrated (after the torque of step k, with iota_k)
//    only on steps where the unclipped torque is within tau_max, never on a
//    non-finite input or output, each |iota_i| clamped to integral_max.
// 4. The any-start supervisor of recovery.hpp, as the ASMC's (issue 22).
//    Kanayama's law is globally defined, but its v_c = v_r cos e_th + k_x e_x
//    grows with the distance: from far starts both wheels ask for more than the
//    torque limit and, clamped alike, have none left to steer (3.7% of issue
//    22's far starts lost on the friction plant, the error up to 38 m; a clamp
//    of e_x to +-2 C, tried, lost more). Outside the law's domain the recovery
//    law drives the robot in; its wheel loop's gain is K_p (its integral gain
//    K_p^2/4: 100 at the struct's K_p = 20, its K_i; the tools' tuned default
//    K_p = 1.25 makes it a slow loop, a double pole at -0.63 1/s, measured
//    better than a fixed 20 on the gallery: with 20 the Husky's figure-eight
//    ran a wheel past the motors' no-load speed, infeasible, while the far
//    starts settled by 21.5 s instead of 28.3 s). Only under a torque limit
//    (a finite tau_max or a motor line): without one the law is global and
//    reaches any start, and the supervisor stays out, bit for bit. Inside the
//    domain (every nominal start of the paper's paths) the torque is the law's,
//    bit for bit; while recovering, iota does not integrate (th_r runs on: it
//    depends on the path only).
// The tracking config (r, b, C, Lambda) is the truth's (what the loop logs: e of
// P, s with Lambda); the law uses r, b and C and the zeta_dot source only.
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
struct BacksteppingConfig {
  TrackingConfig<Scalar> tracking{};  ///< r, b, C (the hitch distance), Lambda (logging only), zeta_dot source
  Scalar k_x{2};                      ///< Kanayama gain on e_x (1/s)
  Scalar k_y{9};                      ///< Kanayama gain on e_y (1/m^2)
  Scalar k_theta{6};                  ///< Kanayama gain on sin e_th (1/m)
  Vector2<Scalar> K_p =
      Vector2<Scalar>(kWheelLoopKp, kWheelLoopKp);  ///< wheel-rate loop, proportional (1/s), times Mhat
  Vector2<Scalar> K_i = Vector2<Scalar>(kWheelLoopKi, kWheelLoopKi);  ///< wheel-rate loop, integral (1/s^2), times Mhat
  bool feedforward{true};                                             ///< add Mhat v_d' (the exact derivative of v_d)
  Matrix2<Scalar> M_hat = Matrix2<Scalar>::Zero();
  Scalar Bc_hat{0};                                         ///< nominal B coefficient (ratio Bc)
  Scalar dt{Scalar(paper::kDt)};                            ///< control period (s): integrators' step
  Scalar integral_max{2};                                   ///< |iota_i| bound (rad); the paper needs ~0.15
  Scalar tau_max{std::numeric_limits<Scalar>::infinity()};  ///< |tau_i| limit (off by default)
  MotorLimits<Scalar> motor{};  ///< the drive motors' torque-speed line on top of tau_max (motor.hpp; none by default)
  RecoveryConfig<Scalar> recovery{};  ///< any-start supervisor (recovery.hpp), as the ASMC's (issue 22)
  TractionConfig<Scalar> traction{};  ///< traction and tipping control (traction.hpp); off by default

  /// Its own gains, declared once (field.hpp): the tools' --kanayama-kx, --kanayama-ky,
  /// --kanayama-ktheta, --wheel-kp, --wheel-ki (one value for both wheels).
  template <class Self, class Visit>
  static void visit_gains(Self& c, Visit&& visit) {
    visit(c.k_x, FieldSpec{"kanayama-kx", "KX", "k", "1/s", "Kanayama's gain k_x on the along-track error", 0, 1e6,
                           true, 0.1, 200, true});
    visit(c.k_y, FieldSpec{"kanayama-ky", "KY", "k", "1/m^2", "Kanayama's gain k_y on the cross-track error", 0, 1e6,
                           true, 0.9, 2000, true});
    visit(c.k_theta, FieldSpec{"kanayama-ktheta", "KT", "k", "1/m", "Kanayama's gain k_theta on the heading error", 0,
                               1e6, true, 0.3, 600, true});
    visit(c.K_p, kWheelLoopKpSpec);
    visit(c.K_i, kWheelLoopKiSpec);
  }

  /// The first problem, or ConfigError::None (in this order): the tracking
  /// output, every number finite (tau_max may be +inf), dt > 0, k_x, k_y,
  /// k_theta, K_p > 0, K_i >= 0, tau_max and integral_max > 0, Mhat invertible.
  ConfigError check() const noexcept {
    const ConfigError t = tracking.check();
    if (t != ConfigError::None) return t;
    const ConfigError rc = recovery.check();
    if (rc != ConfigError::None) return rc;
    const ConfigError tc = traction.check();
    if (tc != ConfigError::None) return tc;
    const Scalar all[] = {k_x,         k_y,         k_theta,     K_p[0],      K_p[1], K_i[0], K_i[1],
                          M_hat(0, 0), M_hat(0, 1), M_hat(1, 0), M_hat(1, 1), Bc_hat, dt,     integral_max};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    if (std::isnan(tau_max)) return ConfigError::NonFinite;
    if (!(dt > 0)) return ConfigError::NonPositiveDt;
    if (!(k_x > 0 && k_y > 0 && k_theta > 0 && K_p[0] > 0 && K_p[1] > 0)) return ConfigError::NonPositiveGain;
    if (!(K_i[0] >= 0 && K_i[1] >= 0)) return ConfigError::NegativeGain;
    if (!(tau_max > 0 && integral_max > 0)) return ConfigError::NonPositiveBound;
    Matrix2<Scalar> inv;
    if (!invert2(M_hat, inv)) return ConfigError::SingularMhat;
    return check_motor(motor);
  }

  /// Mhat = ratio M, Bc_hat = ratio Bc (as FeedbackLinearizationConfig), the
  /// default gains above, dt = 1 ms.
  static BacksteppingConfig from_robot(const RobotParameters<Scalar>& p, Scalar C = Scalar(0.5),
                                       Scalar mhat_ratio = Scalar(0.8)) noexcept {
    BacksteppingConfig c;
    set_nominal_model(c, p, C, mhat_ratio);
    return c;
  }
};

/// Traction: traction.hpp's control (default) or NoTractionControl<Scalar> (compiled out).
/// init(), init_status(), reset(), step() and config() are the shell's (controller_shell.hpp),
/// the any-start supervisor too (step 4).
template <class Scalar, class Traction = TractionControl<Scalar>>
class Backstepping
    : public ControllerShell<Backstepping<Scalar, Traction>, BacksteppingConfig<Scalar>, Scalar, Traction> {
  using Shell = ControllerShell<Backstepping<Scalar, Traction>, BacksteppingConfig<Scalar>, Scalar, Traction>;
  friend Shell;

 public:
  using Config = BacksteppingConfig<Scalar>;
  static constexpr bool kEstimatesF = false;

  Backstepping() noexcept = default;
  /// init(cfg); its result stays available as init_status().
  explicit Backstepping(const Config& cfg) noexcept { this->init(cfg); }

  Scalar weight_norm() const noexcept { return Scalar(0); }
  /// The wheel-rate integrator iota = int (v_d - v) dt (rad), the value the next step uses.
  const Vector2<Scalar>& integral() const noexcept { return iota_; }
  /// The last step's desired wheel rates v_d (rad/s) and their derivative v_d' (rad/s^2, 0 without feedforward).
  const Vector2<Scalar>& wheel_rate_command() const noexcept { return v_d_; }
  const Vector2<Scalar>& wheel_acceleration_command() const noexcept { return a_d_; }
  /// The last step's Kanayama posture error [e_x, e_y, e_th] of M w.r.t. its reference.
  const Vector3<Scalar>& posture_error() const noexcept { return err_; }
  /// The reference heading th_r the next step uses (rad, in [-pi, pi]).
  Scalar reference_heading() const noexcept { return th_r_; }

 private:
  using Shell::cfg_;

  /// The recovery wheel loop's gain (controller_shell.hpp): this law's own K_p
  /// (header comment, 4).
  const Vector2<Scalar>& recovery_gain() const noexcept { return cfg_.K_p; }

  /// Wheel integrator emptied, reference heading restarted from the path's
  /// tangent at the next step.
  void on_reset() noexcept {
    iota_.setZero();
    v_d_.setZero();
    a_d_.setZero();
    e_v_.setZero();
    err_.setZero();
    th_r_ = Scalar(0);
    has_ref_ = false;
  }

  // Hitch-point reference, Kanayama's law, the PI wheel-rate loop (header comment, 1-3).
  WMR_INLINE bool control_law(const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref,
                              ControlVector<Scalar>& cand, ControlOutput<Scalar>&, StepStatus& st) noexcept {
    const Scalar th = wrap_heading(m.pose[2]);
    const Scalar c = std::cos(th), s = std::sin(th);
    const Scalar C = cfg_.tracking.C, r = cfg_.tracking.r, b = cfg_.tracking.b;
    if (!has_ref_) {  // start the hitch heading on the path's tangent
      const Scalar sp = ref.pd.norm();
      th_r_ = sp > Scalar(0) ? Scalar(std::atan2(ref.pd[1], ref.pd[0])) : th;
      has_ref_ = true;
    }
    const Scalar cr = std::cos(th_r_), sr = std::sin(th_r_);
    // Hitch-point reference: p_r = p_D - C t(th_r), v_r = t . p_D', w_r = n . p_D' / C.
    const Scalar pd_t = cr * ref.pd[0] + sr * ref.pd[1], pd_n = -sr * ref.pd[0] + cr * ref.pd[1];
    const Scalar pdd_t = cr * ref.pdd[0] + sr * ref.pdd[1], pdd_n = -sr * ref.pdd[0] + cr * ref.pdd[1];
    const Scalar v_r = pd_t, w_r = pd_n / C;
    const Vector2<Scalar> dp(ref.p[0] - C * cr - m.pose[0], ref.p[1] - C * sr - m.pose[1]);
    // Kanayama posture error in M's frame.
    const Scalar ex = c * dp[0] + s * dp[1], ey = -s * dp[0] + c * dp[1];
    const Scalar eth = std::remainder(th_r_ - th, Scalar(6.283185307179586476925286766559));
    const Scalar ce = std::cos(eth), se = std::sin(eth);
    const Scalar lat = cfg_.k_y * ey + cfg_.k_theta * se;
    const Scalar v_c = v_r * ce + cfg_.k_x * ex;
    const Scalar w_c = w_r + v_r * lat;
    v_d_ << (v_c + b * w_c) / r, (v_c - b * w_c) / r;
    err_ << ex, ey, eth;

    if (cfg_.feedforward) {
      // The measured motion of M: world velocity and yaw rate.
      Scalar vx, vy, w;
      if (cfg_.tracking.zeta_dot_source == ZetaDotSource::PoseRate) {
        vx = m.pose_rate[0];
        vy = m.pose_rate[1];
        w = m.pose_rate[2];
      } else {
        const Scalar fwd = r * (m.wheel_rates[0] + m.wheel_rates[1]) / Scalar(2);
        vx = fwd * c;
        vy = fwd * s;
        w = r * (m.wheel_rates[0] - m.wheel_rates[1]) / (Scalar(2) * b);
      }
      const Vector2<Scalar> ddp(v_r * cr - vx, v_r * sr - vy);  // p_r' - p_M'
      const Scalar ex_d = w * ey + c * ddp[0] + s * ddp[1];
      const Scalar ey_d = -w * ex - s * ddp[0] + c * ddp[1];
      const Scalar eth_d = w_r - w;
      const Scalar v_r_d = w_r * pd_n + pdd_t;
      const Scalar w_r_d = (pdd_n - w_r * v_r) / C;
      const Scalar v_c_d = v_r_d * ce - v_r * se * eth_d + cfg_.k_x * ex_d;
      const Scalar w_c_d = w_r_d + v_r_d * lat + v_r * (cfg_.k_y * ey_d + cfg_.k_theta * ce * eth_d);
      a_d_ << (v_c_d + b * w_c_d) / r, (v_c_d - b * w_c_d) / r;
    } else {
      a_d_.setZero();
    }

    // tau = Mhat (v_d' + K_p e_v + K_i iota) + Bhat(mu) v
    const Vector2<Scalar> v(m.wheel_rates);
    e_v_ = v_d_ - v;
    const Scalar mu = r * (v[0] - v[1]) / (Scalar(2) * b);
    cand = cfg_.M_hat * (a_d_ + cfg_.K_p.cwiseProduct(e_v_) + cfg_.K_i.cwiseProduct(iota_)) +
           (cfg_.Bc_hat * mu) * apply_J(v);
    if (this->torque_limited()) {  // 4. the supervisor, only under a torque limit
      set_target_view(cfg_.tracking, m, ref, ts_, c, s);
      this->supervise(ts_, m, ref, cand, st);
    }
    // Advance the reference heading (forward Euler), kept within [-pi, pi].
    const Scalar next = th_r_ + cfg_.dt * w_r;
    if (std::isfinite(next)) th_r_ = std::remainder(next, Scalar(6.283185307179586476925286766559));
    return true;
  }

  // Conditional integration (anti-windup): only while the unclipped torque is within
  // tau_max and no traction or tipping limit acts.
  WMR_INLINE void adapt(bool in_charge, StepStatus& st) noexcept {
    if (!in_charge || st.has(Fault::Recovering)) return;
    integrate_clamped(iota_, e_v_, cfg_.dt, cfg_.integral_max);
  }

  TrackingState<Scalar> ts_{};  ///< the supervisor's view of D: zeta, R^T p_D' and e only (set_target_view)
  Vector2<Scalar> iota_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> v_d_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> a_d_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> e_v_ = Vector2<Scalar>::Zero();  ///< v_d - v of the last step
  Vector3<Scalar> err_ = Vector3<Scalar>::Zero();
  Scalar th_r_{0};
  bool has_ref_{false};
};

}  // namespace wmr
