// Reference trajectories for the target D: position, velocity and acceleration
// at time t. Line: eq. (40) (Example 1); circle: eq. (41) (Example 2);
// figure-eight: a Lissajous 1:2 curve of similar speed (not in the paper);
// a user's path: a natural cubic spline through sampled points (spline_path.hpp).
// Every shape has its own parameters (TrajectoryParams: the defaults are the
// paper's), and any of them can be scaled in size and in time:
//   p(t) = S p0(R t),  p'(t) = S R p0'(R t),  p''(t) = S R^2 p0''(R t)
// (S = --traj-scale: every length, about the origin where the robot starts;
// R = --traj-rate: the path run R times faster). With S = R = 1 nothing is
// multiplied, so the paper's trajectories are bit for bit eqs. (40), (41).
#pragma once

#include <cmath>

#include "wmr/field.hpp"
#include "wmr/spline_path.hpp"
#include "wmr/types.hpp"

namespace wmr {

template <class Scalar>
struct TrajectoryPoint {
  Vector2<Scalar> p;    ///< p_D (m)
  Vector2<Scalar> pd;   ///< dp_D/dt (m/s)
  Vector2<Scalar> pdd;  ///< d2p_D/dt2 (m/s^2)
};

enum class TrajectoryKind { Line, Circle, FigureEight, Spline };

/// The shapes' parameters; the defaults are the paper's (eqs. 40, 41) and the
/// project's figure-eight.
template <class Scalar>
struct TrajectoryParams {
  Vector2<Scalar> line_start = Vector2<Scalar>(4, -2);      ///< p_D(0) of the line (m)
  Vector2<Scalar> line_velocity = Vector2<Scalar>(1, 0.5);  ///< its constant velocity (m/s)
  Vector2<Scalar> circle_center = Vector2<Scalar>(5, 2);    ///< (m)
  Scalar circle_radius{3};                                  ///< (m)
  Scalar circle_rate{Scalar(0.25)};                         ///< angular rate (rad/s)
  Vector2<Scalar> figure8_center = Vector2<Scalar>(4, 0);   ///< (m)
  Vector2<Scalar> figure8_size = Vector2<Scalar>(3, 1.5);   ///< half-width Ax, half-height Ay (m)
  Scalar figure8_rate{Scalar(0.2)};                         ///< w: x = Ax sin(w t), y = Ay sin(2 w t) (rad/s)
  Scalar scale{1};                                          ///< S: every length times S
  Scalar rate{1};                                           ///< R: run R times faster

  /// Its declared fields (field.hpp): the tools' --traj-scale, --traj-rate and each shape's.
  template <class Self, class Visit>
  static void visit_fields(Self& c, Visit&& visit) {
    visit(c.scale, FieldSpec{"traj-scale", "S", "S", "", "every length of the path times S, about the origin", 0, 1e3,
                             true, 0, 0, false});
    visit(c.rate, FieldSpec{"traj-rate", "R", "R", "", "run the path R times faster", 0, 1e3, true, 0, 0, false});
    visit(c.line_start, FieldSpec{"line-start", "X Y", "p", "m", "line: the target's start point", -1e4, 1e4, false, 0,
                                  0, false, nullptr, 2});
    visit(c.line_velocity, FieldSpec{"line-velocity", "VX VY", "v", "m/s", "line: the target's velocity", -100, 100,
                                     false, 0, 0, false, nullptr, 2});
    visit(c.circle_center,
          FieldSpec{"circle-center", "X Y", "p", "m", "circle: its centre", -1e4, 1e4, false, 0, 0, false, nullptr, 2});
    visit(c.circle_radius, FieldSpec{"circle-radius", "R", "R", "m", "circle: its radius", 0, 1e4, true, 0, 0, false});
    visit(c.circle_rate,
          FieldSpec{"circle-rate", "W", "W", "rad/s", "circle: its angular rate", 0, 100, true, 0, 0, false});
    visit(c.figure8_center, FieldSpec{"figure8-center", "X Y", "p", "m", "figure8: its centre", -1e4, 1e4, false, 0, 0,
                                      false, nullptr, 2});
    visit(c.figure8_size, FieldSpec{"figure8-size", "AX AY", "A", "m", "figure8: half-width and half-height", 0, 1e4,
                                    true, 0, 0, false, "x = AX sin(w t), y = AY sin(2 w t)", 2});
    visit(c.figure8_rate,
          FieldSpec{"figure8-rate", "W", "W", "rad/s", "figure8: its rate w", 0, 100, true, 0, 0, false});
  }

  template <class To>
  TrajectoryParams<To> cast() const noexcept {
    TrajectoryParams<To> q;
    q.line_start = line_start.template cast<To>();
    q.line_velocity = line_velocity.template cast<To>();
    q.circle_center = circle_center.template cast<To>();
    q.circle_radius = To(circle_radius);
    q.circle_rate = To(circle_rate);
    q.figure8_center = figure8_center.template cast<To>();
    q.figure8_size = figure8_size.template cast<To>();
    q.figure8_rate = To(figure8_rate);
    q.scale = To(scale);
    q.rate = To(rate);
    return q;
  }
};

template <class Scalar>
class Trajectory {
 public:
  /// Eq. (40): x_D = 4 + t, y_D = -2 + 0.5 t.
  static Trajectory line() noexcept { return Trajectory(TrajectoryKind::Line); }
  /// Eq. (41): x_D = 5 - 3 cos(0.25 t), y_D = 2 - 3 sin(0.25 t).
  static Trajectory circle() noexcept { return Trajectory(TrajectoryKind::Circle); }
  /// x_D = 4 + 3 sin(0.2 t), y_D = 1.5 sin(0.4 t): a figure-eight 6 m x 3 m,
  /// peak speed about 0.85 m/s.
  static Trajectory figure_eight() noexcept { return Trajectory(TrajectoryKind::FigureEight); }
  /// A user's path: the spline's knots stay the caller's (not copied) and
  /// must outlive the trajectory. Scaled by params.scale and params.rate.
  static Trajectory spline(const SplinePathView<Scalar>& path, const TrajectoryParams<Scalar>& params = {}) noexcept {
    Trajectory t(TrajectoryKind::Spline, params);
    t.spline_ = path;
    return t;
  }

  /// The trajectory of a kind (for code that selects it at run time); Spline
  /// needs spline() and its knots.
  static Trajectory of(TrajectoryKind k, const TrajectoryParams<Scalar>& params = {}) noexcept {
    return Trajectory(k, params);
  }

  TrajectoryKind kind() const noexcept { return kind_; }
  const TrajectoryParams<Scalar>& params() const noexcept { return prm_; }

  TrajectoryPoint<Scalar> operator()(Scalar t) const noexcept { return scaled(shape(is_scaled() ? prm_.rate * t : t)); }

  /// Circle and figure-eight: the angular rate of their phase in the scaled
  /// time, R w (rad/s); 0 for the line and a spline (not periodic).
  Scalar phase_rate() const noexcept {
    switch (kind_) {
      case TrajectoryKind::Circle: return prm_.rate * prm_.circle_rate;
      case TrajectoryKind::FigureEight: return prm_.rate * prm_.figure8_rate;
      default: return Scalar(0);
    }
  }

  /// Circle and figure-eight at a given phase: operator()(t) is
  /// at_phase(R w t, 2 R w t); the phases may be wrapped by any multiple of
  /// 2 pi (ReferenceGenerator keeps them in [-pi, pi]). The circle ignores
  /// phase2. Other shapes: the point at t = 0.
  TrajectoryPoint<Scalar> at_phase(Scalar phase, Scalar phase2) const noexcept {
    switch (kind_) {
      case TrajectoryKind::Circle: return scaled(circle_at(phase));
      case TrajectoryKind::FigureEight: return scaled(figure_eight_at(phase, phase2));
      default: return (*this)(Scalar(0));
    }
  }

 private:
  explicit Trajectory(TrajectoryKind k, const TrajectoryParams<Scalar>& params = {}) noexcept
      : kind_(k), prm_(params) {}

  bool is_scaled() const noexcept { return !(prm_.scale == Scalar(1) && prm_.rate == Scalar(1)); }

  /// S p0, S R p0', S R^2 p0'' (nothing multiplied when S = R = 1).
  TrajectoryPoint<Scalar> scaled(TrajectoryPoint<Scalar> q) const noexcept {
    if (is_scaled()) {
      const Scalar sr = prm_.scale * prm_.rate;
      q.p *= prm_.scale;
      q.pd *= sr;
      q.pdd *= sr * prm_.rate;
    }
    return q;
  }

  /// Eq. (41) at phase wt.
  TrajectoryPoint<Scalar> circle_at(Scalar wt) const noexcept {
    TrajectoryPoint<Scalar> q;
    const Scalar w = prm_.circle_rate, R = prm_.circle_radius;
    const Scalar c = std::cos(wt), s = std::sin(wt);
    q.p << prm_.circle_center[0] - R * c, prm_.circle_center[1] - R * s;
    q.pd << R * w * s, -R * w * c;
    q.pdd << R * w * w * c, R * w * w * s;
    return q;
  }

  /// The figure-eight at phases wt and 2wt.
  TrajectoryPoint<Scalar> figure_eight_at(Scalar wt, Scalar w2t) const noexcept {
    TrajectoryPoint<Scalar> q;
    const Scalar w = prm_.figure8_rate, Ax = prm_.figure8_size[0], Ay = prm_.figure8_size[1];
    const Scalar s1 = std::sin(wt), c1 = std::cos(wt);
    const Scalar s2 = std::sin(w2t), c2 = std::cos(w2t);
    q.p << prm_.figure8_center[0] + Ax * s1, prm_.figure8_center[1] + Ay * s2;
    q.pd << Ax * w * c1, 2 * Ay * w * c2;
    q.pdd << -Ax * w * w * s1, -4 * Ay * w * w * s2;
    return q;
  }

  /// The unscaled shape at time t.
  TrajectoryPoint<Scalar> shape(Scalar t) const noexcept {
    TrajectoryPoint<Scalar> q;
    switch (kind_) {
      case TrajectoryKind::Line:
        q.p << prm_.line_start[0] + prm_.line_velocity[0] * t, prm_.line_start[1] + prm_.line_velocity[1] * t;
        q.pd = prm_.line_velocity;
        q.pdd.setZero();
        break;
      case TrajectoryKind::Circle: q = circle_at(prm_.circle_rate * t); break;
      case TrajectoryKind::FigureEight: q = figure_eight_at(prm_.figure8_rate * t, 2 * prm_.figure8_rate * t); break;
      case TrajectoryKind::Spline: {
        const SplineSample<Scalar> a = spline_.eval(t);
        q.p = a.p;
        q.pd = a.pd;
        q.pdd = a.pdd;
        break;
      }
    }
    return q;
  }

  TrajectoryKind kind_;
  TrajectoryParams<Scalar> prm_{};
  SplinePathView<Scalar> spline_{};
};

}  // namespace wmr
