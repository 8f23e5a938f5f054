// Pure-pursuit baseline ("pure-pursuit", docs/MODEL.md "Baselines"): the
// geometric path tracker of mobile robotics (Coulter, "Implementation of the
// Pure Pursuit Path Tracking Algorithm", CMU-RI-TR-92-01, 1992) on the moving
// target D, with a PI wheel-rate loop through Mhat for the torque. No sliding
// surface, no model of f: the simplest law a robotics engineer would try first.
//
// 1. The target in M's frame: [d_x, d_y] = R(th)^T (p_D - p_M).
// 2. Speed: the target's speed along the heading, plus a correction that keeps
//    D at the look-ahead C ahead of M (then the tracked point P = M + C t(th)
//    sits on D, the error the loop logs), its gap clamped to +-2 C so that the
//    catch-up speed stays within k_v 2 C (1 m/s for the paper's robot): from a
//    far start an unbounded k_v (d_x - C) saturates both wheels alike and
//    leaves no torque to steer (issue 22: 20 m away, target behind, the robot
//    spun without reaching the path):
//      v_c = t(th) . p_D' + k_v clamp(d_x - C, -2 C, 2 C)
// 3. Turn: the arc from M, tangent to the heading, through D has curvature
//    kappa = 2 d_y / l^2, l^2 = d_x^2 + d_y^2 (floored at (C/2)^2: no
//    singularity on D), so w = v_c kappa steers onto it (Coulter's law); a
//    bearing term k_b sin(atan2(d_y, d_x)) turns the robot toward a target it
//    does not yet drive to (at rest, abeam or behind), and is 0 on the path:
//      w_c = v_c kappa + k_b d_y / l
// 4. Wheel rates (eq. 3-4 without slip) v_d = [(v_c + b w_c)/r, (v_c - b w_c)/r]
//    (with a motor scaled, both wheels alike, to at most wheel_speed_share = 0.9
//    of its no-load speed, motor.hpp: the law's catch-up speed and turn can ask
//    more than the motor gives, and a wheel driven at its no-load speed while
//    the other brakes for a turn is pushed past it through the coupling of M:
//    Jackal's figure-eight under the supervisor reached 20.83 rad/s, past the
//    judge's 2% margin over the 20.41 rad/s no-load speed (20.82), infeasible;
//    with the cap 0.9 every gallery run is `ok`)
//    and the wheel-rate loop of backstepping.hpp without its feed-forward:
//      tau = Mhat (K_p e_v + K_i iota) + Bhat(mu) v,  e_v = v_d - v,  iota' = e_v
//    (anti-windup: iota integrates only while the shell says the law is in
//    charge, each |iota_i| <= integral_max).
// 5. The any-start supervisor of recovery.hpp, as the ASMC's (issue 22): from a
//    far start with D abeam or behind, the law above asks both wheels for more
//    than the torque limit, the clamp sends both the same torque and none is
//    left to stop a turn: the robot spun for 65 s (23% of issue 22's far starts
//    lost on the paper's plant, 37% on the friction plant). Outside the law's
//    domain the recovery law's braking curves turn the robot toward D and drive
//    it in; its wheel loop's gain is K_p (its integral gain K_p^2/4: 100 at
//    the struct's K_p = 20, its K_i; the tools' tuned default is 22.8).
//    Only under a torque limit (a finite tau_max or a motor line): without
//    one the wheels follow v_d from any start and the supervisor stays out,
//    bit for bit. While recovering, iota does not integrate.
// On a curve pure pursuit cuts inside (the chord to D is not the path): it is
// a baseline, not a tracker of record. Gains: k_v = 2 1/s (Lambda's rate),
// k_b = 2 1/s, K_p = 20 1/s, K_i = 100 1/s^2 (backstepping's wheel loop).
#pragma once

#include <cmath>
#include <limits>

#include "wmr/config_error.hpp"
#include "wmr/control_output.hpp"
#include "wmr/controller_shell.hpp"
#include "wmr/field.hpp"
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
struct PurePursuitConfig {
  TrackingConfig<Scalar> tracking{};  ///< r, b, C (the look-ahead), Lambda (logging only)
  Scalar k_v{2};                      ///< speed correction on d_x - C (1/s)
  Scalar k_b{2};                      ///< bearing term (1/s)
  Vector2<Scalar> K_p =
      Vector2<Scalar>(kWheelLoopKp, kWheelLoopKp);  ///< wheel-rate loop, proportional (1/s), times Mhat
  Vector2<Scalar> K_i = Vector2<Scalar>(kWheelLoopKi, kWheelLoopKi);  ///< wheel-rate loop, integral (1/s^2), times Mhat
  Matrix2<Scalar> M_hat = Matrix2<Scalar>::Zero();
  Scalar Bc_hat{0};                       ///< nominal B coefficient (ratio Bc)
  Scalar dt{Scalar(paper::kDt)};          ///< control period (s): the integrator's step
  Scalar integral_max{2};                 ///< |iota_i| bound (rad)
  Scalar wheel_speed_share{Scalar(0.9)};  ///< with a motor: |v_d_i| <= this share of its no-load speed (step 4)
  Scalar tau_max{std::numeric_limits<Scalar>::infinity()};  ///< |tau_i| limit (off by default)
  MotorLimits<Scalar> motor{};  ///< the drive motors' torque-speed line on top of tau_max (motor.hpp; none by default)
  RecoveryConfig<Scalar> recovery{};  ///< any-start supervisor (recovery.hpp), as the ASMC's (issue 22)
  TractionConfig<Scalar> traction{};  ///< traction and tipping control (traction.hpp)

  /// Its own gains, declared once (field.hpp): the tools' --pursuit-kv, --pursuit-kb, --wheel-kp,
  /// --wheel-ki (one value for both wheels), with their ranges and wmr_tune's intervals.
  template <class Self, class Visit>
  static void visit_gains(Self& c, Visit&& visit) {
    visit(c.k_v, FieldSpec{"pursuit-kv", "KV", "k", "1/s", "the speed correction k_v on d_x - C", 0, 1e6, true, 0.1, 20,
                           true});
    visit(c.k_b, FieldSpec{"pursuit-kb", "KB", "k", "1/s", "the bearing gain k_b", 0, 1e6, true, 0.1, 20, true});
    visit(c.K_p, kWheelLoopKpSpec);
    visit(c.K_i, kWheelLoopKiSpec);
  }

  /// The first problem, or ConfigError::None: the tracking output, traction,
  /// every number finite (tau_max may be +inf), dt > 0, k_v, k_b, K_p > 0,
  /// K_i >= 0, tau_max and integral_max > 0, 0 < wheel_speed_share <= 1, Mhat invertible.
  ConfigError check() const noexcept {
    const ConfigError t = tracking.check();
    if (t != ConfigError::None) return t;
    const ConfigError rc = recovery.check();
    if (rc != ConfigError::None) return rc;
    const ConfigError tc = traction.check();
    if (tc != ConfigError::None) return tc;
    const Scalar all[] = {k_v,         k_b,         K_p[0],      K_p[1], K_i[0], K_i[1],       M_hat(0, 0),
                          M_hat(0, 1), M_hat(1, 0), M_hat(1, 1), Bc_hat, dt,     integral_max, wheel_speed_share};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    if (std::isnan(tau_max)) return ConfigError::NonFinite;
    if (!(dt > 0)) return ConfigError::NonPositiveDt;
    if (!(k_v > 0 && k_b > 0 && K_p[0] > 0 && K_p[1] > 0)) return ConfigError::NonPositiveGain;
    if (!(K_i[0] >= 0 && K_i[1] >= 0)) return ConfigError::NegativeGain;
    if (!(tau_max > 0 && integral_max > 0 && wheel_speed_share > 0 && wheel_speed_share <= 1))
      return ConfigError::NonPositiveBound;
    Matrix2<Scalar> inv;
    if (!invert2(M_hat, inv)) return ConfigError::SingularMhat;
    return check_motor(motor);
  }

  /// Mhat = ratio M, Bc_hat = ratio Bc (as the other baselines), the gains above.
  static PurePursuitConfig from_robot(const RobotParameters<Scalar>& p, Scalar C = Scalar(0.5),
                                      Scalar mhat_ratio = Scalar(0.8)) noexcept {
    PurePursuitConfig c;
    set_nominal_model(c, p, C, mhat_ratio);
    return c;
  }
};

/// Traction: traction.hpp's control (default) or NoTractionControl<Scalar> (compiled out).
/// init(), init_status(), reset(), step() and config() are the shell's (controller_shell.hpp).
template <class Scalar, class Traction = TractionControl<Scalar>>
class PurePursuit : public ControllerShell<PurePursuit<Scalar, Traction>, PurePursuitConfig<Scalar>, Scalar, Traction> {
  using Shell = ControllerShell<PurePursuit<Scalar, Traction>, PurePursuitConfig<Scalar>, Scalar, Traction>;
  friend Shell;

 public:
  using Config = PurePursuitConfig<Scalar>;
  static constexpr bool kEstimatesF = false;

  PurePursuit() noexcept = default;
  /// init(cfg); its result stays available as init_status().
  explicit PurePursuit(const Config& cfg) noexcept { this->init(cfg); }

  Scalar weight_norm() const noexcept { return Scalar(0); }
  /// The last step's desired wheel rates v_d (rad/s) and the integrator iota (rad) the next step uses.
  const Vector2<Scalar>& wheel_rate_command() const noexcept { return v_d_; }
  const Vector2<Scalar>& integral() const noexcept { return iota_; }

 private:
  using Shell::cfg_;

  /// The recovery wheel loop's gain (controller_shell.hpp): this law's own K_p
  /// (header comment, 5).
  const Vector2<Scalar>& recovery_gain() const noexcept { return cfg_.K_p; }

  void on_reset() noexcept {
    iota_.setZero();
    v_d_.setZero();
    e_v_.setZero();
  }

  // Steps 1-5 of the header comment.
  WMR_INLINE bool control_law(const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref,
                              ControlVector<Scalar>& cand, ControlOutput<Scalar>&, StepStatus& st) noexcept {
    const Scalar th = wrap_heading(m.pose[2]);
    const Scalar c = std::cos(th), s = std::sin(th);
    const Scalar C = cfg_.tracking.C, r = cfg_.tracking.r, b = cfg_.tracking.b;
    set_target_view(cfg_.tracking, m, ref, ts_, c, s);  // 1. (zeta: also what the supervisor reads)
    const Scalar dx = ts_.zeta[0], dy = ts_.zeta[1];
    const Scalar gap = std::fmax(-Scalar(2) * C, std::fmin(dx - C, Scalar(2) * C));  // catch up at most k_v 2 C
    const Scalar v_c = ts_.RT_pD_dot[0] + cfg_.k_v * gap;                            // 2. (t(th) . p_D' = [R^T p_D']_x)
    const Scalar floor2 = Scalar(0.25) * C * C;
    const Scalar l2 = std::fmax(dx * dx + dy * dy, floor2);
    const Scalar w_c = v_c * (Scalar(2) * dy / l2) + cfg_.k_b * dy / std::sqrt(l2);  // 3.
    v_d_ << (v_c + b * w_c) / r, (v_c - b * w_c) / r;                                // 4.
    v_d_ *= motor_speed_scale(cfg_.motor, v_d_, cfg_.wheel_speed_share);             // 1 without a motor
    const Vector2<Scalar> v(m.wheel_rates);
    e_v_ = v_d_ - v;
    const Scalar mu = r * (v[0] - v[1]) / (Scalar(2) * b);
    cand = cfg_.M_hat * (cfg_.K_p.cwiseProduct(e_v_) + cfg_.K_i.cwiseProduct(iota_)) + (cfg_.Bc_hat * mu) * apply_J(v);
    if (this->torque_limited()) this->supervise(ts_, m, ref, cand, st);  // 5.
    return true;
  }

  // Conditional integration (anti-windup), as backstepping's.
  WMR_INLINE void adapt(bool in_charge, StepStatus& st) noexcept {
    if (!in_charge || st.has(Fault::Recovering)) return;
    integrate_clamped(iota_, e_v_, cfg_.dt, cfg_.integral_max);
  }

  TrackingState<Scalar> ts_{};  ///< the supervisor's view of D: zeta, R^T p_D' and e only (set_target_view)
  Vector2<Scalar> iota_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> v_d_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> e_v_ = Vector2<Scalar>::Zero();
};

}  // namespace wmr
