// The shell every controller shares (issue 21): what wraps a control law so
// that ClosedLoop, the firmware and the tools can rely on one contract
// (status.hpp, config_error.hpp, controller_concept.hpp), written once. A
// controller is a law; ControllerShell<Law, Config, Scalar, Traction> (CRTP:
// static dispatch, no virtual call, no type erasure, no allocation) gives it
//   ConfigError init(const Config&) noexcept   cfg.check(); ConfigError::BadTraction when the
//                                              config enables traction control that the
//                                              Traction policy compiled out (NoTractionControl)
//   ConfigError init_status() const noexcept   what the last init() returned (NotInitialised before)
//   void reset() noexcept                      the law's memory, the held torque, the supervisor
//                                              and traction control back to their initial state
//   StepStatus step(measured, ref, out) noexcept
//   const Config& config() const noexcept
// and runs each step as
//   1. traction control's view of the measurement (traction.hpp: a slipping
//      wheel's rate latched out);
//   2. a non-finite entry in the measurement or the reference: Fault::NonFiniteInput,
//      the law does not run, the last torque is held;
//   3. else the law's candidate torque (the controller's own equation, e.g. eq. 29),
//      with the any-start supervisor (recovery.hpp) when the law calls supervise()
//      (its braking curves from tau_max, or the motors' stall torque where less);
//      a non-finite candidate (or estimate): Fault::NonFiniteOutput, the last torque held;
//   4. traction and tipping limits (traction.hpp), then |tau_i| <= tau_max
//      (Fault::TorqueLimited), then the motors' torque-speed line at the measured
//      wheel rates where cfg.motor is set (motor.hpp; Fault::TorqueLimited too),
//      then the torque is sent (traction.hpp's commit);
//   5. the law adapts (learns, integrates) after a step it computed, told whether
//      it was in charge of the plant: its candidate within tau_max and the motor line, neither
//      traction nor tipping limit acting (anti-windup); it adds its own conditions.
// The torque step() returns is finite for any input and any configuration,
// one that check() refuses included (status.hpp): the held torque passed every
// limit when it was sent, a candidate is used only when finite, a traction limit
// that gives a non-finite torque (only with a refused TractionConfig) holds the
// last one instead, and the torque limit is always a number in [0, +inf]:
//   tau_limit = tau_max       for tau_max >= 0 (+inf: no limit)
//   tau_limit = 0             for a tau_max check() refuses as NaN (NonFinite) or
//                             negative (NonPositiveBound): no torque (fail safe)
// A law provides (private, with `friend Shell;`):
//   bool control_law(const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref,
//                    ControlVector<Scalar>& cand, ControlOutput<Scalar>& out, StepStatus& st) noexcept
//        the candidate torque on a finite measurement (out.fhat for a law that
//        estimates f); false when its own estimates are not finite
// and, where it has something to do (the shell's defaults do nothing):
//   void on_init() noexcept                        after the configuration is set, before reset
//   void on_reset() noexcept                       the law's memory to its initial state
//   void on_nonfinite_output(StepStatus&) noexcept step 3 rejected the candidate
//   void adapt(bool in_charge, StepStatus&) noexcept  step 5
// Config holds tracking, tau_max, motor and traction (and recovery, M_hat, dt, and K unless the
// law gives recovery_gain(), for supervise()).
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "wmr/config_error.hpp"
#include "wmr/control_output.hpp"
#include "wmr/motor.hpp"
#include "wmr/nominal.hpp"
#include "wmr/recovery.hpp"
#include "wmr/status.hpp"
#include "wmr/tracking.hpp"
#include "wmr/traction.hpp"
#include "wmr/trajectory.hpp"
#include "wmr/types.hpp"

namespace wmr {

template <class Law, class Config, class Scalar, class Traction>
class ControllerShell {
 public:
  /// Set the configuration and return cfg.check() (also kept as init_status()).
  /// A bad configuration is reported, not refused: the controller is set up
  /// anyway and its steps stay noexcept and finite, but its torque is then
  /// meaningless (a refused tau_max gives none): callers must check the result.
  ConfigError init(const Config& cfg) noexcept {
    cfg_ = cfg;
    init_status_ = cfg_.check();
    if (!Traction::kAvailable && cfg_.traction.enabled && init_status_ == ConfigError::None)
      init_status_ = ConfigError::BadTraction;  // asked for what this instance compiled out
    // tau_max >= 0 (+inf: no limit) as it is; NaN or negative (refused): 0.
    tau_limit_ = cfg_.tau_max >= Scalar(0) ? cfg_.tau_max : Scalar(0);
    // The supervisor's limit: tau_max, or the motors' stall torque where that is less.
    supervisor_limit_ = tau_limit_;
    if (cfg_.motor.active() && cfg_.motor.stall_torque < supervisor_limit_) supervisor_limit_ = cfg_.motor.stall_torque;
    law().on_init();
    reset();
    return init_status_;
  }

  /// What the last init() returned (NotInitialised before the first).
  ConfigError init_status() const noexcept { return init_status_; }

  /// The law's memory back to its initial state, zero torque held, the
  /// supervisor and traction control reset: the next steps rerun bit for bit.
  void reset() noexcept {
    law().on_reset();
    last_tau_.setZero();
    supervisor_.reset();
    traction_.reset();
  }

  /// One control period: measurement and reference at t_k in, torque out (header comment).
  StepStatus step(const Measurement<Scalar>& measured, const TrajectoryPoint<Scalar>& ref,
                  ControlOutput<Scalar>& out) noexcept {
    const Measurement<Scalar>& m = traction_.view(cfg_.traction, measured);  // a slipping wheel's rate latched out
    StepStatus st;
    ControlVector<Scalar> tau;
    bool computed = false;
    const bool runs = all_finite(m, ref);
    if constexpr (full_tracking_law()) tracked_exact_ = runs && &m == &measured;  // no traction latch
    if (!runs) {
      st.set(Fault::NonFiniteInput);  // hold the last torque; the law does not run
    } else if (law().control_law(m, ref, tau, out, st) && finite_all(tau)) {
      computed = true;  // the law's candidate (and its estimates) are finite
    } else {
      st.set(Fault::NonFiniteOutput);  // hold the last torque
      law().on_nonfinite_output(st);
    }
    if (!computed) {
      tau = last_tau_;
      out.fhat.setZero();
    } else if constexpr (!Law::kEstimatesF) {
      out.fhat.setZero();  // a law without an estimate of f reports none
    }
    // Anti-windup: the law's candidate is in charge only within the limits.
    bool within_limit = computed && tau.cwiseAbs().maxCoeff() <= tau_limit_;
    const bool motor = cfg_.motor.active();
    if (motor && within_limit) within_limit = motor_torque(cfg_.motor, tau, measured.wheel_rates) == tau;
    if constexpr (Traction::kAvailable) {
      traction_.limit(cfg_.traction, tau, st);
      if (!finite_all(tau)) {  // only with a TractionConfig check() refuses
        st.set(Fault::NonFiniteOutput);
        tau = last_tau_;
      }
    }
    limit_torque(tau, tau_limit_, st);
    if (motor) {  // the motors' torque-speed line at the wheels' measured rates (motor.hpp)
      const ControlVector<Scalar> line = motor_torque(cfg_.motor, tau, measured.wheel_rates);
      if (line != tau) st.set(Fault::TorqueLimited);
      tau = line;
    }
    traction_.commit(tau);
    last_tau_ = tau;
    if (computed) law().adapt(within_limit && !st.has(Fault::TractionLimited) && !st.has(Fault::TipLimited), st);
    out.tau = tau;
    out.status = st;
    return st;
  }

  const Config& config() const noexcept { return cfg_; }

  /// The law's tracking state (eq. 16-19: e, s, h, kappa, ...) computed at the last step
  /// from the measurement exactly as given, or null: a law that computes only part of it
  /// (Law::kFullTracking unset: backstepping, pure pursuit), a step where the law did not
  /// run (non-finite input) or where traction control latched a wheel's rate out. What
  /// ClosedLoop logs as the truth's with exact sensors, instead of computing it again.
  const TrackingState<Scalar>* exact_tracking() const noexcept {
    if constexpr (full_tracking_law()) {
      return tracked_exact_ ? &static_cast<const Law&>(*this).tracking() : nullptr;
    } else {
      return nullptr;
    }
  }

 protected:
  ControllerShell() noexcept = default;

  /// The any-start supervisor of recovery.hpp on the law's torque `tau` (in
  /// place): unchanged inside the law's domain, else blended with the recovery law.
  WMR_INLINE void supervise(const TrackingState<Scalar>& ts, const Measurement<Scalar>& m,
                            const TrajectoryPoint<Scalar>& ref, ControlVector<Scalar>& tau, StepStatus& st) noexcept {
    supervisor_.apply(cfg_.recovery, cfg_.tracking, ts, m, ref, static_cast<const Law&>(*this).recovery_gain(),
                      cfg_.M_hat, cfg_.dt, supervisor_limit_, tau, st);
  }

  /// True when a torque limit is in force: a finite tau_max or the motors' stall torque
  /// (what the supervisor is given). Backstepping and pure pursuit supervise only then.
  bool torque_limited() const noexcept { return supervisor_limit_ < std::numeric_limits<Scalar>::infinity(); }

  /// The recovery wheel loop's K (recovery.hpp): the law's K by default; a law
  /// without K (backstepping, pure pursuit) gives its wheel loop's K_p.
  const Vector2<Scalar>& recovery_gain() const noexcept { return cfg_.K; }

  /// The torque limit in force: tau_max, or 0 for a refused one (header comment).
  Scalar tau_limit() const noexcept { return tau_limit_; }

  // The defaults of the optional hooks: nothing to do.
  void on_init() noexcept {}
  void on_reset() noexcept {}
  void on_nonfinite_output(StepStatus&) noexcept {}
  void adapt(bool, StepStatus&) noexcept {}

  Config cfg_{};

 private:
  Law& law() noexcept { return static_cast<Law&>(*this); }

  template <class L, class = void>
  struct full_tracking : std::false_type {};
  template <class L>
  struct full_tracking<L, std::void_t<decltype(L::kFullTracking)>> : std::integral_constant<bool, L::kFullTracking> {};
  // A function, not a constant: evaluated where a member is used, when Law is complete.
  static constexpr bool full_tracking_law() noexcept { return full_tracking<Law>::value; }

  ConfigError init_status_{ConfigError::NotInitialised};
  Scalar tau_limit_{std::numeric_limits<Scalar>::infinity()};
  Scalar supervisor_limit_{std::numeric_limits<Scalar>::infinity()};  ///< min(tau_limit_, stall torque)
  ControlVector<Scalar> last_tau_ = ControlVector<Scalar>::Zero();
  bool tracked_exact_ = false;  ///< exact_tracking() is valid (laws with kFullTracking)
  RecoverySupervisor<Scalar> supervisor_{};
  Traction traction_{};
};

}  // namespace wmr
