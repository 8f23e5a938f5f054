// Tracking metrics of a run, accumulated step by step without storing the run:
// RMS of the position error |e| = |p_D - p_P|, the steady error, its max after
// the transient, the settling time, the peak torque and the control energy
// (integral of tau^T tau dt, rectangle rule at the control period: tau is held),
// and the steady error split along and across the path (a lag is not accuracy).
//
// One definition everywhere (wmr_sim's summary, wmr_batch's columns, every
// report): the **steady error** is the mean |e| over the last 5 s of the run
// (of the whole run when it is shorter). The **along-track** error is the
// component of p_D - p_P along the target's velocity (positive: the robot lags
// behind), the **cross-track** error the component across it; their steady
// values are mean |.| over the same window (steps where the target stands still
// have no direction and count in neither). A metric that does not exist -- the
// run diverged, or it is shorter than the metric's window -- is NaN here,
// printed "n/a" and written as an empty CSV field, never 0.
//
// Outcome (wmr_batch's status column; docs/USAGE.md "Metrics and outcomes"):
// **ok** when the run settled -- |e| stays below the ok threshold from some
// time at least 5 s before the end on (that time is the settling time) --,
// **lost** when it stayed finite but did not settle, **too-short** when the run
// is shorter than the steady window (5 s: it cannot be judged, since ok needs
// 5 s below the threshold; its metrics are over what exists), **diverged** when the state left
// its bounds. The tools add **tipped** and **infeasible** from the physics
// (scenario_loop.hpp) and **interrupted**.
//
// The ok threshold (ok_threshold): kOkFraction = 2% of the path's size, the
// size being the distance the target covers over the steady window (5 s) at
// its mean speed over the run -- so |e| must stay below the distance the target
// covers in 0.1 s --, at least kOkFloor. One rule for every robot and path:
// lines and users' paths have no other size, and it scales with --traj-scale
// and --traj-rate as the errors do (a lag grows with the speed).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "wmr/types.hpp"

namespace wmr {

inline constexpr double kSteadyWindow = 5.0;  ///< s: the steady error's window, and the settled margin
inline constexpr double kOkFraction = 0.02;   ///< ok: |e| below this fraction of the path's size
inline constexpr double kOkFloor = 0.005;     ///< m: the least ok threshold (a target standing still)

/// The along- and cross-track components [along, cross] of the world-frame
/// error d = p_D - p_P against the target's velocity v (header comment), in
/// double: along positive when the robot lags behind, cross positive when the
/// target is to the robot's left of the path direction; both NaN where the
/// target is at rest (no direction). The summary's steady_along/steady_cross
/// and the trace's e_along/e_cross columns are this one projection.
template <class Scalar>
Vector2<double> track_components(const Vector2<Scalar>& d, const Vector2<Scalar>& v) noexcept {
  const double vx = static_cast<double>(v[0]), vy = static_cast<double>(v[1]);
  const double sp = std::sqrt(vx * vx + vy * vy);
  if (!(sp > 0)) return Vector2<double>::Constant(std::numeric_limits<double>::quiet_NaN());
  const double dx = static_cast<double>(d[0]), dy = static_cast<double>(d[1]);
  return Vector2<double>((dx * vx + dy * vy) / sp, (vx * dy - vy * dx) / sp);
}

/// The ok threshold (m) of a path whose target moves at `mean_speed` (m/s) on
/// average over the run (header comment).
inline double ok_threshold(double mean_speed) noexcept {
  const double t = kOkFraction * mean_speed * kSteadyWindow;
  return t > kOkFloor ? t : kOkFloor;
}

struct TrackingMetrics {
  static constexpr double kNa = std::numeric_limits<double>::quiet_NaN();
  double rms_error = kNa;         ///< sqrt(mean |e|^2) over the whole run (m)
  double steady_error = kNa;      ///< mean |e| over the last 5 s (the whole run if shorter) (m)
  double steady_along = kNa;      ///< mean |along-track error| over the same window (m)
  double steady_cross = kNa;      ///< mean |cross-track error| over the same window (m)
  double max_error_after = kNa;   ///< max |e| after the transient (5 s) (m)
  double settle_time = kNa;       ///< from then on |e| < threshold; n/a unless settled 5 s before the end (s)
  double max_torque = kNa;        ///< max |tau_i| over the run (N m)
  double max_torque_after = kNa;  ///< max |tau_i| after the first second (N m)
  double energy = kNa;            ///< integral of tau^T tau dt (N^2 m^2 s)
  /// Chattering: the total variation of tau after the first second per second of
  /// run, sum_k |tau_k - tau_{k-1}|_1 / (t_end - 1 s) (N m/s; n/a for a run under 1 s).
  double torque_variation = kNa;
  std::int64_t steps = 0;
};

enum class Outcome { Ok, Lost, Diverged, Interrupted, Tipped, Infeasible, TooShort };

inline const char* to_string(Outcome o) noexcept {
  switch (o) {
    case Outcome::Ok: return "ok";
    case Outcome::Lost: return "lost";
    case Outcome::Diverged: return "diverged";
    case Outcome::Interrupted: return "interrupted";
    case Outcome::Tipped: return "tipped";
    case Outcome::Infeasible: return "infeasible";
    case Outcome::TooShort: return "too-short";
  }
  return "?";
}

class MetricsAccumulator {
 public:
  /// A run of `duration` s at control period dt; |e| below `threshold` (m)
  /// counts as settled.
  MetricsAccumulator(double dt, double duration, double threshold = 0.2) noexcept
      : dt_(dt), duration_(duration), threshold_(threshold), tail_start_(duration - kSteadyWindow) {}

  /// One step with the path's direction: also the along- and cross-track
  /// errors of the world-frame error d = p_D - p_P against the target's
  /// velocity v (header comment).
  template <class Scalar>
  void add(Scalar t_, const Vector2<Scalar>& e, const Vector2<Scalar>& tau, const Vector2<Scalar>& d,
           const Vector2<Scalar>& v) noexcept {
    add(t_, e, tau);
    if (!(static_cast<double>(t_) < tail_start_)) add_track(d, v);
  }

  template <class Scalar>
  void add(Scalar t_, const Vector2<Scalar>& e, const Vector2<Scalar>& tau) noexcept {
    const double t = static_cast<double>(t_);
    const double e0 = static_cast<double>(e[0]), e1 = static_cast<double>(e[1]);
    const double en2 = e0 * e0 + e1 * e1, en = std::sqrt(en2);
    const double t0 = static_cast<double>(tau[0]), t1 = static_cast<double>(tau[1]);
    const double tmax = std::max(std::fabs(t0), std::fabs(t1));
    sum_e2_ += en2;
    ++n_;
    last_t_ = t;
    if (t >= tail_start_) {
      sum_tail_ += en;
      ++n_tail_;
    }
    if (t >= kSteadyWindow) max_error_after_ = std::max(max_error_after_, en);
    max_torque_ = std::max(max_torque_, tmax);
    if (t >= 1.0) max_torque_after_ = std::max(max_torque_after_, tmax);
    energy_ += (t0 * t0 + t1 * t1) * dt_;
    if (t >= 1.0) {
      if (n_tv_ > 0) tv_ += std::fabs(t0 - prev_tau_[0]) + std::fabs(t1 - prev_tau_[1]);
      ++n_tv_;
    }
    prev_tau_[0] = t0;
    prev_tau_[1] = t1;
    if (!(en < threshold_)) settled_from_ = t + dt_;  // not below: settled at the earliest after this step
  }

  /// The metrics; `diverged`: the run left its bounds (no error metric exists).
  TrackingMetrics result(bool diverged = false) const noexcept {
    TrackingMetrics r;
    r.steps = n_;
    if (n_ == 0) return r;
    const double run = static_cast<double>(n_) * dt_;  // simulated time covered
    r.max_torque = max_torque_;
    r.energy = energy_;
    if (last_t_ >= 1.0) r.max_torque_after = max_torque_after_;
    if (n_tv_ > 1) r.torque_variation = tv_ / (static_cast<double>(n_tv_ - 1) * dt_);
    if (diverged) return r;
    r.rms_error = std::sqrt(sum_e2_ / static_cast<double>(n_));
    if (last_t_ >= kSteadyWindow) r.max_error_after = max_error_after_;
    const bool complete = run >= duration_ - 0.5 * dt_;
    if (complete && n_tail_ > 0) r.steady_error = sum_tail_ / static_cast<double>(n_tail_);
    if (complete && n_track_ > 0) {
      r.steady_along = sum_along_ / static_cast<double>(n_track_);
      r.steady_cross = sum_cross_ / static_cast<double>(n_track_);
    }
    if (complete && settled_from_ <= duration_ - kSteadyWindow) r.settle_time = settled_from_;
    return r;
  }

  /// ok / lost / too-short / diverged of a finished run (from |e| alone).
  Outcome outcome(bool diverged) const noexcept {
    if (diverged) return Outcome::Diverged;
    if (duration_ < kSteadyWindow) return Outcome::TooShort;
    return std::isnan(result(false).settle_time) ? Outcome::Lost : Outcome::Ok;
  }

 private:
  /// The steady window's along- and cross-track sums (the cold part of add()).
  template <class Scalar>
  WMR_NOINLINE void add_track(const Vector2<Scalar>& d, const Vector2<Scalar>& v) noexcept {
    const double vx = static_cast<double>(v[0]), vy = static_cast<double>(v[1]);
    if (!(vx * vx + vy * vy > 0)) return;  // no direction (track_components' speed is 0); a NaN d still counts
    const Vector2<double> ac = track_components(d, v);
    sum_along_ += std::fabs(ac[0]);  // |a| / sp = |a / sp| (rounding is symmetric)
    sum_cross_ += std::fabs(ac[1]);
    ++n_track_;
  }

  double dt_, duration_, threshold_, tail_start_;
  double sum_e2_ = 0, sum_tail_ = 0, sum_along_ = 0, sum_cross_ = 0;
  double max_error_after_ = 0, max_torque_ = 0, max_torque_after_ = 0, energy_ = 0;
  double settled_from_ = 0, last_t_ = 0, tv_ = 0, prev_tau_[2] = {0, 0};
  std::int64_t n_ = 0, n_tail_ = 0, n_track_ = 0, n_tv_ = 0;
};

}  // namespace wmr
