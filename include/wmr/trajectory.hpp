// Reference trajectories for the target D: position, velocity and acceleration
// at time t. Line: eq. (40) (Example 1); circle: eq. (41) (Example 2);
// figure-eight: a Lissajous 1:2 curve of similar speed (not in the paper).
#pragma once

#include <cmath>

#include "wmr/types.hpp"

namespace wmr {

template <class Scalar>
struct TrajectoryPoint {
  Vector2<Scalar> p;    ///< p_D (m)
  Vector2<Scalar> pd;   ///< dp_D/dt (m/s)
  Vector2<Scalar> pdd;  ///< d2p_D/dt2 (m/s^2)
};

enum class TrajectoryKind { Line, Circle, FigureEight };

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

  /// The trajectory of a kind (for code that selects it at run time).
  static Trajectory of(TrajectoryKind k) noexcept { return Trajectory(k); }

  TrajectoryKind kind() const noexcept { return kind_; }

  TrajectoryPoint<Scalar> operator()(Scalar t) const noexcept {
    TrajectoryPoint<Scalar> q;
    switch (kind_) {
      case TrajectoryKind::Line:
        q.p << Scalar(4) + t, Scalar(-2) + Scalar(0.5) * t;
        q.pd << Scalar(1), Scalar(0.5);
        q.pdd.setZero();
        break;
      case TrajectoryKind::Circle: {
        const Scalar w = Scalar(0.25), R = Scalar(3);
        const Scalar c = std::cos(w * t), s = std::sin(w * t);
        q.p << Scalar(5) - R * c, Scalar(2) - R * s;
        q.pd << R * w * s, -R * w * c;
        q.pdd << R * w * w * c, R * w * w * s;
        break;
      }
      case TrajectoryKind::FigureEight: {
        const Scalar w = Scalar(0.2), Ax = Scalar(3), Ay = Scalar(1.5);
        const Scalar s1 = std::sin(w * t), c1 = std::cos(w * t);
        const Scalar s2 = std::sin(2 * w * t), c2 = std::cos(2 * w * t);
        q.p << Scalar(4) + Ax * s1, Ay * s2;
        q.pd << Ax * w * c1, 2 * Ay * w * c2;
        q.pdd << -Ax * w * w * s1, -4 * Ay * w * w * s2;
        break;
      }
    }
    return q;
  }

 private:
  explicit Trajectory(TrajectoryKind k) noexcept : kind_(k) {}
  TrajectoryKind kind_;
};

}  // namespace wmr
