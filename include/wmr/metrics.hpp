// Tracking metrics of a run, accumulated step by step without storing the run:
// RMS of the position error |e| = |p_D - p_P|, its mean over the last seconds,
// its max after the transient, the peak torque and the control energy
// (integral of tau^T tau dt, rectangle rule at the control period: tau is held).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "wmr/types.hpp"

namespace wmr {

struct TrackingMetrics {
  double rms_error = 0;          ///< sqrt(mean |e|^2) over the whole run (m)
  double mean_error_tail = 0;    ///< mean |e| over the tail window (default last 5 s) (m)
  double max_error_after = 0;    ///< max |e| after the transient (default 5 s) (m)
  double max_torque = 0;         ///< max |tau_i| over the run (N m)
  double max_torque_after = 0;   ///< max |tau_i| after the first second (N m)
  double energy = 0;             ///< integral of tau^T tau dt (N^2 m^2 s)
  std::int64_t steps = 0;
};

class MetricsAccumulator {
 public:
  /// tail_start: start of the window for mean_error_tail (e.g. duration - 5);
  /// error_after: transient end for max_error_after; torque_after: same for torque.
  MetricsAccumulator(double dt, double tail_start, double error_after = 5.0, double torque_after = 1.0) noexcept
      : dt_(dt), tail_start_(tail_start), error_after_(error_after), torque_after_(torque_after) {}

  template <class Scalar>
  void add(Scalar t_, const Vector2<Scalar>& e, const Vector2<Scalar>& tau) noexcept {
    const double t = static_cast<double>(t_);
    const double e0 = static_cast<double>(e[0]), e1 = static_cast<double>(e[1]);
    const double en2 = e0 * e0 + e1 * e1, en = std::sqrt(en2);
    const double t0 = static_cast<double>(tau[0]), t1 = static_cast<double>(tau[1]);
    const double tmax = std::max(std::fabs(t0), std::fabs(t1));
    sum_e2_ += en2;
    ++n_;
    if (t >= tail_start_) {
      sum_tail_ += en;
      ++n_tail_;
    }
    if (t >= error_after_) m_.max_error_after = std::max(m_.max_error_after, en);
    m_.max_torque = std::max(m_.max_torque, tmax);
    if (t >= torque_after_) m_.max_torque_after = std::max(m_.max_torque_after, tmax);
    m_.energy += (t0 * t0 + t1 * t1) * dt_;
  }

  TrackingMetrics result() const noexcept {
    TrackingMetrics r = m_;
    r.steps = n_;
    r.rms_error = n_ ? std::sqrt(sum_e2_ / static_cast<double>(n_)) : 0.0;
    r.mean_error_tail = n_tail_ ? sum_tail_ / static_cast<double>(n_tail_) : 0.0;
    return r;
  }

 private:
  double dt_, tail_start_, error_after_, torque_after_;
  double sum_e2_ = 0, sum_tail_ = 0;
  std::int64_t n_ = 0, n_tail_ = 0;
  TrackingMetrics m_{};
};

}  // namespace wmr
