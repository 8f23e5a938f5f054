// Adaptive sliding-mode controller with two SRWNNs (Section 3.3):
//   tau = Mhat h^-1 (-K s - fhat),  fhat = [y_SRWNN1, y_SRWNN2]       eq. (29)
//   W'  = Gamma f'(W)^T s - sigma Gamma ||s|| W                       eq. (30)
// Eq. (30) is discretised by forward Euler at the control period dt; network i
// only drives output i, so f'(W)^T s is dy_i/dw_i s_i for each network.
// Network inputs: x = [v1, v2, kappa1, kappa2] (optionally scaled element-wise).
// Departure (off by default in the paper's preset, docs/MODEL.md 18): an
// integral sliding surface, tau = Mhat h^-1 (-K s - K_I z - fhat) with z' = s
// (z: the integral of s, not eq. 30's sigma), the integral action of fl-i
// (feedback_linearization_integral.hpp) with the same anti-windup; K_I = 0
// skips the term, so the law is eq. (29) bit for bit (the golden test).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "wmr/config_error.hpp"
#include "wmr/control_output.hpp"
#include "wmr/controller_shell.hpp"
#include "wmr/motor.hpp"
#include "wmr/nominal.hpp"
#include "wmr/paper_values.hpp"
#include "wmr/recovery.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/srwnn.hpp"
#include "wmr/status.hpp"
#include "wmr/tracking.hpp"
#include "wmr/traction.hpp"
#include "wmr/types.hpp"

namespace wmr {

template <class Scalar>
struct AsmcConfig {
  TrackingConfig<Scalar> tracking{};                          ///< r, b, C, Lambda, zeta_dot source
  Vector2<Scalar> K = Vector2<Scalar>(paper::kK, paper::kK);  ///< diag(K), eq. (29)
  Scalar Gamma{Scalar(paper::kGamma)};                        ///< tuning gain, eq. (30)
  Scalar sigma{Scalar(paper::kSigma)};                        ///< sigma-modification, eq. (30)
  Vector2<Scalar> K_I = Vector2<Scalar>::Zero();              ///< integral surface gain (1/s^2; not in the paper: 0)
  Scalar integral_max{2};                                     ///< |int s dt| bound (m), as fl-i's
  Scalar dt{Scalar(paper::kDt)};                              ///< control period (s)
  Matrix2<Scalar> M_hat = Matrix2<Scalar>::Zero();            ///< Mhat (set by from_robot)
  Eigen::Matrix<Scalar, 4, 1> input_scale = Eigen::Matrix<Scalar, 4, 1>::Ones();  ///< x_k <- scale_k x_k
  WeightInit init{WeightInit::ZeroOutput};
  std::uint64_t seed{1};
  Scalar dilation_floor{Scalar(1e-3)};                      ///< |vs| >= floor (projection; not in the paper)
  Scalar weight_norm_max{Scalar(1e4)};                      ///< ||w_i|| bound (projection; not in the paper)
  Scalar tau_max{std::numeric_limits<Scalar>::infinity()};  ///< |tau_i| limit (off by default)
  MotorLimits<Scalar> motor{};  ///< the drive motors' torque-speed line on top of tau_max (motor.hpp; none by default)
  RecoveryConfig<Scalar> recovery{};  ///< any-start supervisor (recovery.hpp); enabled = false: the paper's law only
  TractionConfig<Scalar> traction{};  ///< traction and tipping control (traction.hpp); off by default
  /// false: the ablation without the wavelet layer: the output weights v are
  /// held at 0 and only the linear weights a of eq. (14) are tuned, so each
  /// network is the adaptive linear regressor a^T x (--controller asmc-linear).
  bool wavelets{true};

  /// Its declared gains (field.hpp): K of eq. (29), Gamma and sigma of eq. (30), the input scales.
  template <class Self, class Visit>
  static void visit_gains(Self& c, Visit&& visit) {
    visit(c.K, kGainKSpec);
    visit(c.Gamma,
          FieldSpec{"gamma", "G", "G", "", "the tuning gain Gamma of eq. (30)", 0, 1e6, false, 1e-4, 10, true});
    visit(c.sigma,
          FieldSpec{"sigma", "S", "S", "", "the sigma-modification gain of eq. (30)", 0, 1e6, false, 0.01, 10, true});
    visit(c.input_scale,
          FieldSpec{"input-scale", "S1 [S2 S3 S4]", "S", "", "the scale of the network inputs [v1, v2, kappa1, kappa2]",
                    0, 1e6, true, 0.01, 10, true, nullptr, 4});
  }

  /// The first problem of the configuration, or ConfigError::None (checked
  /// in this order): the tracking output (TrackingConfig::check), every number
  /// finite (tau_max and weight_norm_max may be +inf), dt > 0, K > 0, input
  /// scale > 0, Gamma, sigma and K_I >= 0 (eq. 30), positive bounds, Mhat invertible.
  ConfigError check() const noexcept {
    const ConfigError t = tracking.check();
    if (t != ConfigError::None) return t;
    const ConfigError rc = recovery.check();
    if (rc != ConfigError::None) return rc;
    const ConfigError tc = traction.check();
    if (tc != ConfigError::None) return tc;
    const Scalar all[] = {K[0],           K[1],           Gamma,          sigma,          dt,
                          M_hat(0, 0),    M_hat(0, 1),    M_hat(1, 0),    M_hat(1, 1),    input_scale[0],
                          input_scale[1], input_scale[2], input_scale[3], dilation_floor, K_I[0],
                          K_I[1],         integral_max};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    if (std::isnan(weight_norm_max) || std::isnan(tau_max)) return ConfigError::NonFinite;
    if (!(dt > 0)) return ConfigError::NonPositiveDt;
    if (!(K[0] > 0 && K[1] > 0) || !(input_scale.minCoeff() > 0)) return ConfigError::NonPositiveGain;
    if (!(Gamma >= 0 && sigma >= 0 && K_I[0] >= 0 && K_I[1] >= 0)) return ConfigError::NegativeGain;
    if (!(dilation_floor > 0 && weight_norm_max > 0 && tau_max > 0 && integral_max > 0))
      return ConfigError::NonPositiveBound;
    Matrix2<Scalar> inv;
    if (!invert2(M_hat, inv)) return ConfigError::SingularMhat;
    return check_motor(motor);
  }

  /// The paper's Section 4 settings for a robot: Mhat = ratio M, K = 6, Lambda = 2.
  static AsmcConfig from_robot(const RobotParameters<Scalar>& p, Scalar C = Scalar(0.5),
                               Scalar mhat_ratio = Scalar(0.8)) noexcept {
    AsmcConfig c;
    c.tracking.r = p.r;
    c.tracking.b = p.b;
    c.tracking.C = C;
    c.M_hat = mhat_ratio * ReducedDynamics<Scalar>::from(p).M();
    return c;
  }
};

/// Traction: the traction and tipping control of traction.hpp (default), or
/// NoTractionControl<Scalar> to compile it out. init(), init_status(), reset(),
/// step() and config() are the shell's (controller_shell.hpp): init() sets the
/// configuration and draws the initial weights (CMSIS-style init) and returns
/// cfg.check(); with a bad configuration the controller is set up anyway (a
/// singular Mhat leaves Mhat^-1 at the identity) but its torque is meaningless.
template <class Scalar, int ProductNodes = 1, class Traction = TractionControl<Scalar>>
class Asmc : public ControllerShell<Asmc<Scalar, ProductNodes, Traction>, AsmcConfig<Scalar>, Scalar, Traction> {
  using Shell = ControllerShell<Asmc<Scalar, ProductNodes, Traction>, AsmcConfig<Scalar>, Scalar, Traction>;
  friend Shell;

 public:
  using Network = Srwnn<Scalar, 4, ProductNodes>;
  using Config = AsmcConfig<Scalar>;
  static constexpr bool kEstimatesF = true;
  /// control_law computes the whole tracking state (tracking()) from m first, every time it runs
  /// (controller_shell.hpp: exact_tracking()).
  static constexpr bool kFullTracking = true;

  Asmc() noexcept = default;
  /// init(cfg); its result stays available as init_status().
  explicit Asmc(const Config& cfg) noexcept { this->init(cfg); }

  const TrackingState<Scalar>& tracking() const noexcept { return ts_; }
  const Matrix2<Scalar>& M_hat_inverse() const noexcept { return M_hat_inv_; }
  const Network& network(int i) const noexcept { return nets_[i]; }
  /// The integral surface's state z = int s dt (m); zero while K_I = 0.
  const Vector2<Scalar>& integral() const noexcept { return integral_; }
  Network& network(int i) noexcept { return nets_[i]; }

  /// Norm of all weights of both networks.
  Scalar weight_norm() const noexcept {
    return std::sqrt(nets_[0].weights().squaredNorm() + nets_[1].weights().squaredNorm());
  }

 private:
  using Shell::cfg_;

  void on_init() noexcept {
    integral_on_ = cfg_.K_I[0] != 0 || cfg_.K_I[1] != 0;
    M_hat_inv_.setIdentity();
    invert2(cfg_.M_hat, M_hat_inv_);  // a singular Mhat (check(): SingularMhat) leaves the identity
  }

  /// Back to the initial weights (same seed), empty memory.
  void on_reset() noexcept {
    SplitMix64 rng(cfg_.seed);
    for (Network& n : nets_) {
      n.initialise(cfg_.init, rng);
      n.project_dilations(cfg_.dilation_floor);
      if (!cfg_.wavelets) n.weights().template tail<ProductNodes>().setZero();  // v = 0: no wavelet output
    }
    for (int i = 0; i < 2; ++i) initial_[i] = nets_[i].weights();
    integral_.setZero();
    has_prev_ = false;
  }

  // eq. (29) with the networks' fhat, then the any-start supervisor; false when fhat is not finite.
  /// Every component equal (a plain loop: Eigen's operator== went out of line, 63 instructions a call).
  template <class V>
  static WMR_INLINE bool same(const V& a, const V& b) noexcept {
    for (Eigen::Index i = 0; i < a.size(); ++i)
      if (!(a[i] == b[i])) return false;
    return true;
  }

  WMR_INLINE bool control_law(const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref,
                              ControlVector<Scalar>& cand, ControlOutput<Scalar>& out, StepStatus& st) noexcept {
    // A frozen sensor repeats its last sample exactly; the law still acts on it
    // but the networks must not learn from a stale error.
    if (has_prev_ && same(m.pose, prev_.pose) && same(m.pose_rate, prev_.pose_rate) &&
        same(m.wheel_rates, prev_.wheel_rates) && !same(ref.p, prev_ref_p_))
      st.set(Fault::StaleInput);
    prev_ = m;
    prev_ref_p_ = ref.p;
    has_prev_ = true;
    compute_tracking(cfg_.tracking, m, ref, ts_, st);

    typename Network::InputVector x;
    x << m.wheel_rates[0], m.wheel_rates[1], ts_.kappa[0], ts_.kappa[1];
    x = x.cwiseProduct(cfg_.input_scale);
    const Vector2<Scalar> fhat(nets_[0].forward(x), nets_[1].forward(x));

    // eq. (29): tau = Mhat h^-1 (-K s - fhat); with the integral surface -K_I z too.
    Vector2<Scalar> u = -cfg_.K.cwiseProduct(ts_.s) - fhat;
    if (integral_on_) u -= cfg_.K_I.cwiseProduct(integral_);
    cand = cfg_.M_hat * (ts_.h_inv * u);
    // Outside the law's domain (Remark 2) the any-start supervisor blends in its recovery law.
    this->supervise(ts_, m, ref, cand, st);
    out.fhat = fhat;
    return finite_all(fhat);
  }

  /// A non-finite torque or estimate: the networks back to their initial weights.
  WMR_INLINE void on_nonfinite_output(StepStatus& st) noexcept { restore_initial_weights(st); }

  // No learning when the law is not in charge of the plant: saturated torque
  // (anti-windup: the weights would integrate an error they cannot act on),
  // traction or tipping limited, a regularised h (target abeam or behind: the
  // gradient direction is meaningless), the recovery law blended in, or a stale
  // measurement. The memory still advances.
  WMR_INLINE void adapt(bool in_charge, StepStatus& st) noexcept {
    if (!in_charge || st.has(Fault::SingularH) || st.has(Fault::StaleInput) || st.has(Fault::Recovering)) {
      for (Network& n : nets_) n.commit_memory();
      return;
    }
    if (integral_on_) integrate_clamped(integral_, ts_.s, cfg_.dt, cfg_.integral_max);  // z += dt s
    // eq. (30): online tuning with sigma-modification, forward Euler over dt.
    const Scalar s_norm = ts_.s.norm();
    for (int i = 0; i < 2; ++i) {
      nets_[i].gradient(grad_);
      if (!cfg_.wavelets) grad_.template tail<Network::kWeights - 4>().setZero();  // only a is tuned
      typename Network::WeightVector& w = nets_[i].weights();
      w += (cfg_.dt * cfg_.Gamma) * (ts_.s[i] * grad_ - (cfg_.sigma * s_norm) * w);
      nets_[i].flush_tiny_weights();  // float: no subnormal weights (srwnn.hpp); double: nothing
      if (nets_[i].project_dilations(cfg_.dilation_floor)) st.set(Fault::DilationProjected);
      const Scalar n = w.norm();
      if (!(n <= cfg_.weight_norm_max)) {
        if (std::isfinite(n)) {
          w *= cfg_.weight_norm_max / n;
          st.set(Fault::WeightClamped);
        } else {
          restore_initial_weights(st);
          break;
        }
      }
      nets_[i].commit_memory();
    }
  }

  void restore_initial_weights(StepStatus& st) noexcept {
    for (int i = 0; i < 2; ++i) {
      nets_[i].weights() = initial_[i];
      nets_[i].reset_memory();
    }
    st.set(Fault::WeightReset);
  }

  Matrix2<Scalar> M_hat_inv_ = Matrix2<Scalar>::Identity();
  Network nets_[2];
  typename Network::WeightVector initial_[2];
  typename Network::WeightVector grad_;
  TrackingState<Scalar> ts_{};
  Measurement<Scalar> prev_{};
  Vector2<Scalar> prev_ref_p_ = Vector2<Scalar>::Zero();
  Vector2<Scalar> integral_ = Vector2<Scalar>::Zero();
  bool integral_on_{false};
  bool has_prev_{false};
};

}  // namespace wmr
