// The controller interface ClosedLoop relies on, so that a new controller
// plugs in without touching the loop (checked by wmr::check_controller<C, Scalar>(),
// C++17 trait and static_asserts):
//   StepStatus step(const Measurement<Scalar>&, const TrajectoryPoint<Scalar>&,
//                   ControlOutput<Scalar>&) noexcept       one control period: tau_k (eq. 29 for the ASMC)
//   void reset() noexcept                                  back to the initial memory / weights
// and, optional (diagnostics the loop logs when a controller has them; issue 21 item 5):
//   const Config& config() const noexcept                  with a TrackingConfig<Scalar> `tracking`:
//                                                          the look-ahead C and Lambda the truth uses
//                                                          (absent: TrackingConfig<Scalar>{}, the paper's)
//   static constexpr bool kEstimatesF                      the controller estimates f of eq. (23) (absent: false)
//   Scalar weight_norm() const noexcept                    its networks' weight norm (absent: 0)
//   const Matrix2<Scalar>& M_hat_inverse() const noexcept  required when kEstimatesF: the Mhat of eq. (23)
// Read them through tracking_config_of(), estimates_f_v and weight_norm_of() below.
// What the loop logs comes from the plant's truth (truth.hpp). One optional
// member lets it skip computing that truth twice: exact_tracking() (the
// shell's, controller_shell.hpp), the controller's tracking state of this step
// from the measurement as given, which ClosedLoop logs as the truth's only
// where it is the same function of the same values (exact sensors, the
// truth's geometry: closed_loop.hpp, set_reuse_tracking).
#pragma once

#include <type_traits>
#include <utility>

#include "wmr/control_output.hpp"
#include "wmr/status.hpp"
#include "wmr/tracking.hpp"
#include "wmr/trajectory.hpp"
#include "wmr/types.hpp"

namespace wmr {
namespace controller_detail {

template <class C, class S, class = void>
struct has_step : std::false_type {};
template <class C, class S>
struct has_step<C, S,
                std::void_t<decltype(std::declval<C&>().step(std::declval<const Measurement<S>&>(),
                                                             std::declval<const TrajectoryPoint<S>&>(),
                                                             std::declval<ControlOutput<S>&>()))>>
    : std::integral_constant<
          bool,
          std::is_same<decltype(std::declval<C&>().step(std::declval<const Measurement<S>&>(),
                                                        std::declval<const TrajectoryPoint<S>&>(),
                                                        std::declval<ControlOutput<S>&>())),
                       StepStatus>::value&& noexcept(std::declval<C&>().step(std::declval<const Measurement<S>&>(),
                                                                             std::declval<const TrajectoryPoint<S>&>(),
                                                                             std::declval<ControlOutput<S>&>()))> {};

template <class C, class = void>
struct has_reset : std::false_type {};
template <class C>
struct has_reset<C, std::void_t<decltype(std::declval<C&>().reset())>>
    : std::integral_constant<bool, noexcept(std::declval<C&>().reset())> {};

template <class C, class S, class = void>
struct has_tracking_config : std::false_type {};
template <class C, class S>
struct has_tracking_config<C, S, std::void_t<decltype(std::declval<const C&>().config().tracking)>>
    : std::is_convertible<decltype(std::declval<const C&>().config().tracking), TrackingConfig<S>> {};

template <class C, class = void>
struct has_estimates_f : std::false_type {};
template <class C>
struct has_estimates_f<C, std::void_t<decltype(C::kEstimatesF)>>
    : std::is_same<std::remove_cv_t<decltype(C::kEstimatesF)>, bool> {};

template <class C, class S, class = void>
struct has_weight_norm : std::false_type {};
template <class C, class S>
struct has_weight_norm<C, S, std::void_t<decltype(std::declval<const C&>().weight_norm())>>
    : std::is_convertible<decltype(std::declval<const C&>().weight_norm()), S> {};

template <class C, class S, class = void>
struct has_M_hat_inverse : std::false_type {};
template <class C, class S>
struct has_M_hat_inverse<C, S, std::void_t<decltype(std::declval<const C&>().M_hat_inverse())>>
    : std::is_convertible<decltype(std::declval<const C&>().M_hat_inverse()), Matrix2<S>> {};

template <class C, bool = has_estimates_f<C>::value>
struct estimates_f : std::false_type {};
template <class C>
struct estimates_f<C, true> : std::integral_constant<bool, C::kEstimatesF> {};

}  // namespace controller_detail

/// True when C provides the controller interface above for Scalar (the required part).
template <class C, class Scalar>
inline constexpr bool is_controller_v =
    controller_detail::has_step<C, Scalar>::value&& controller_detail::has_reset<C>::value &&
    (!controller_detail::estimates_f<C>::value || controller_detail::has_M_hat_inverse<C, Scalar>::value);

/// True when C declares kEstimatesF = true (it estimates f of eq. 23 and gives M_hat_inverse()).
template <class C>
inline constexpr bool estimates_f_v = controller_detail::estimates_f<C>::value;

/// The tracking geometry (C, Lambda) of c's config, or the paper's when it has none.
template <class Scalar, class C>
TrackingConfig<Scalar> tracking_config_of(const C& c) noexcept {
  if constexpr (controller_detail::has_tracking_config<C, Scalar>::value) {
    return c.config().tracking;
  } else {
    (void)c;
    return TrackingConfig<Scalar>{};
  }
}

/// c's weight norm, or 0 for a controller without weights (no weight_norm()).
template <class Scalar, class C>
Scalar weight_norm_of(const C& c) noexcept {
  if constexpr (controller_detail::has_weight_norm<C, Scalar>::value) {
    return c.weight_norm();
  } else {
    (void)c;
    return Scalar(0);
  }
}

/// static_assert each part of the interface, one message per missing member.
template <class C, class Scalar>
constexpr bool check_controller() noexcept {
  using namespace controller_detail;
  static_assert(has_step<C, Scalar>::value,
                "a controller provides StepStatus step(const Measurement<Scalar>&, const TrajectoryPoint<Scalar>&, "
                "ControlOutput<Scalar>&) noexcept");
  static_assert(has_reset<C>::value, "a controller provides void reset() noexcept");
  static_assert(!estimates_f<C>::value || has_M_hat_inverse<C, Scalar>::value,
                "a controller that estimates f provides const Matrix2<Scalar>& M_hat_inverse() const (eq. 23)");
  return is_controller_v<C, Scalar>;
}

}  // namespace wmr
