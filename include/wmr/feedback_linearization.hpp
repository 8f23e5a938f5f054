// Feedback-linearisation baseline (in the spirit of the paper's ref. [11]):
// the nominal model with slips and tau_d ignored, same measurements and the
// same closed-loop poles as the ASMC (e'' + (K + Lambda) e' + K Lambda e = 0):
//   tau = Mhat [h^-1 (-K s) - kappa] + Bhat(mu) v,   Bhat = ratio Bc mu J
// With the true model and no slip this gives s' = -K s exactly.
#pragma once

#include <limits>

#include "wmr/control_output.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/status.hpp"
#include "wmr/tracking.hpp"

namespace wmr {

template <class Scalar>
struct FeedbackLinearizationConfig {
  TrackingConfig<Scalar> tracking{};
  Vector2<Scalar> K = Vector2<Scalar>(6, 6);
  Matrix2<Scalar> M_hat = Matrix2<Scalar>::Zero();
  Scalar Bc_hat{0};  ///< nominal B coefficient (ratio Bc)
  Scalar tau_max{std::numeric_limits<Scalar>::infinity()};

  static FeedbackLinearizationConfig from_robot(const RobotParameters<Scalar>& p, Scalar C = Scalar(0.5),
                                                Scalar mhat_ratio = Scalar(0.8)) noexcept {
    FeedbackLinearizationConfig c;
    c.tracking.r = p.r;
    c.tracking.b = p.b;
    c.tracking.C = C;
    const ReducedDynamics<Scalar> d = ReducedDynamics<Scalar>::from(p);
    c.M_hat = mhat_ratio * d.M();
    c.Bc_hat = mhat_ratio * d.Bc;
    return c;
  }
};

template <class Scalar>
class FeedbackLinearization {
 public:
  using Config = FeedbackLinearizationConfig<Scalar>;
  static constexpr bool kEstimatesF = false;

  FeedbackLinearization() noexcept = default;
  explicit FeedbackLinearization(const Config& cfg) noexcept { init(cfg); }

  void init(const Config& cfg) noexcept {
    cfg_ = cfg;
    reset();
  }
  void reset() noexcept { last_tau_.setZero(); }

  StepStatus step(const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref,
                  ControlOutput<Scalar>& out) noexcept {
    StepStatus st;
    out.fhat.setZero();
    ControlVector<Scalar> tau = last_tau_;
    if (!all_finite(m, ref)) {
      st.set(Fault::NonFiniteInput);
    } else {
      compute_tracking(cfg_.tracking, m, ref, ts_, st);
      const Vector2<Scalar> u = ts_.h_inv * (-cfg_.K.cwiseProduct(ts_.s)) - ts_.kappa;
      const ControlVector<Scalar> cand =
          cfg_.M_hat * u + (cfg_.Bc_hat * ts_.mu) * apply_J(Vector2<Scalar>(m.wheel_rates));
      if (cand.allFinite())
        tau = cand;
      else
        st.set(Fault::NonFiniteOutput);
    }
    for (int i = 0; i < 2; ++i) {
      if (!(tau[i] <= cfg_.tau_max)) { tau[i] = cfg_.tau_max; st.set(Fault::TorqueLimited); }
      if (!(tau[i] >= -cfg_.tau_max)) { tau[i] = -cfg_.tau_max; st.set(Fault::TorqueLimited); }
    }
    last_tau_ = tau;
    out.tau = tau;
    out.status = st;
    return st;
  }

  const Config& config() const noexcept { return cfg_; }
  const TrackingState<Scalar>& tracking() const noexcept { return ts_; }
  Scalar weight_norm() const noexcept { return Scalar(0); }

 private:
  Config cfg_{};
  TrackingState<Scalar> ts_{};
  ControlVector<Scalar> last_tau_ = ControlVector<Scalar>::Zero();
};

}  // namespace wmr
