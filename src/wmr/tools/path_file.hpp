// A user's path for `--traj file:PATH.csv`: a CSV with a header naming the
// columns t, x and y (any order; other columns are ignored; '#' lines are
// comments), one sample a row, t strictly increasing (s, m). The target follows
// the natural cubic spline through the samples (include/wmr/spline_path.hpp).
// Refused, with the line: not a regular file, larger than kMaxBytes, no t/x/y
// header, a row with another number of fields, a number that is not finite or
// beyond 1e6, t not increasing, fewer than kMinRows samples, more than kMaxRows.
#pragma once

#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "wmr/io/error.hpp"
#include "wmr/spline_path.hpp"

namespace wmr {

struct PathSamples {
  /// Samples in time (a t column), or, when `waypoints`, points without time
  /// (t empty; `speed` holds each waypoint's asked speed and `heading` its
  /// asked direction of travel in rad from the x axis, NaN for none):
  /// time_waypoints() (waypoints.hpp) times them.
  bool waypoints = false;
  std::vector<double> t, x, y, speed, heading;
  double peak_speed = 0;      ///< the fastest segment's |dp|/dt (m/s)
  std::size_t peak_line = 0;  ///< the file's line where that segment ends
};

/// A path's physical bounds, whatever the robot (issue 26 B): samples closer
/// than 1 us in time (finer than any control period the apps accept),
/// segments faster than 50 m/s (180 km/h: no wheeled mobile robot this library
/// models moves so fast; a path in millimetres or milliseconds does) and a
/// change of velocity between consecutive segments above 1000 m/s^2 are
/// refused with the line named. With the robot's motors known, the apps also
/// refuse a path faster than kPathSpeedFactor times its top speed
/// (prepare.cpp).
inline constexpr double kPathMinSpacing = 1e-6;  ///< s
inline constexpr double kPathMaxSpeed = 50;      ///< m/s
inline constexpr double kPathMaxAccel = 1000;    ///< m/s^2 (100 g) between consecutive segments
inline constexpr double kPathSpeedFactor = 3;    ///< x the robot's top speed r * no-load speed
inline constexpr std::size_t kWaypointMinRows = 2;
inline constexpr double kWaypointMinGap = 1e-6;  ///< m: closer consecutive waypoints are duplicates
inline constexpr double kWaypointMaxTurn = 175 * 3.14159265358979323846 / 180;  ///< rad: sharper turns back are refused

inline constexpr std::size_t kPathMaxBytes = 64u << 20;  ///< 64 MiB
inline constexpr std::size_t kPathMinRows = 4;
inline constexpr std::size_t kPathMaxRows = 2000000;

Result<PathSamples> read_path_csv(const std::string& path);
/// The same on a file's text already read (`path` names it in messages): the
/// fuzz harness's entry.
Result<PathSamples> read_path_text(std::string_view text, const std::string& path);

/// A path given in memory (Python's arrays, issue 24): `text` in the CSV
/// format, read by read_path_text() under the same rules, and kept for the
/// process (the 64 latest; the same text twice is one entry). Returns the name
/// that load_path_cached() and --traj file:NAME then know it by,
/// "<array N>"; a refusal names `label` and the row.
Result<std::string> register_path_text(const std::string& text, const std::string& label);

/// read_path_csv() once per file and process (thread-safe): the apps check a
/// path up front, every run of it (a batch's thousands) shares the samples.
Result<std::shared_ptr<const PathSamples>> load_path_cached(const std::string& path);

/// The spline of a path in arithmetic Scalar: knots and moments owned here,
/// view() for Trajectory::spline (valid while this object lives, unmoved).
template <class Scalar>
struct SplinePath {
  std::vector<Scalar> t, x, y, mx, my;

  explicit SplinePath(const PathSamples& s)
      : t(s.t.begin(), s.t.end()), x(s.x.begin(), s.x.end()), y(s.y.begin(), s.y.end()), mx(t.size()), my(t.size()) {
    std::vector<Scalar> scratch(t.size());
    natural_spline_moments(t.data(), x.data(), t.size(), mx.data(), scratch.data());
    natural_spline_moments(t.data(), y.data(), t.size(), my.data(), scratch.data());
  }
  SplinePath(const SplinePath&) = delete;
  SplinePath& operator=(const SplinePath&) = delete;

  SplinePathView<Scalar> view() const noexcept {
    return SplinePathView<Scalar>{t.data(), x.data(), y.data(), mx.data(), my.data(), t.size()};
  }
};

}  // namespace wmr
