#include "wmr/tools/scenario.hpp"

#include "wmr/tools/trace_columns.hpp"
#include "wmr/tools/waypoints.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "wmr/spline_path.hpp"
#include "wmr/tools/path_file.hpp"
#include "wmr/trajectory.hpp"

namespace wmr {

const char* to_string(TrajectoryKind k) {
  switch (k) {
    case TrajectoryKind::Line: return "line";
    case TrajectoryKind::Circle: return "circle";
    case TrajectoryKind::FigureEight: return "figure8";
    case TrajectoryKind::Spline: return "file";
  }
  return "?";
}

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> cols = [] {  // the one list: tools/trace_columns.hpp
    std::vector<std::string> c;
    for (const auto& d : tools::kTraceColumns) c.emplace_back(d.name);
    return c;
  }();
  return cols;
}

bool have_mujoco() noexcept {
#ifdef WMR_HAVE_MUJOCO
  return true;
#else
  return false;
#endif
}

double Scenario::path_speed_limit() const noexcept {
  if (!std::isnan(path_speed)) return path_speed;
  const double top = motor.no_load_speed * robot.r;
  return std::isfinite(top) && top > 0 ? 0.5 * top : 0.5;
}

double Scenario::path_accel_limit() const noexcept { return std::isnan(path_accel) ? 0.5 : path_accel; }

Error patch_band(const Scenario& s, double& x0, double& x1) {
  if (std::isfinite(s.patch_x[0]) && std::isfinite(s.patch_x[1])) {
    x0 = s.patch_x[0];
    x1 = s.patch_x[1];
    return Error{};
  }
  std::unique_ptr<SplinePath<double>> spline;
  Trajectory<double> traj = Trajectory<double>::of(s.trajectory, s.traj);
  if (s.trajectory == TrajectoryKind::Spline) {
    const Result<std::shared_ptr<const PathSamples>> samples =
        load_timed_path(s.traj_file, s.path_speed_limit(), s.path_accel_limit());
    if (!samples.ok()) return samples.error();
    spline = std::make_unique<SplinePath<double>>(*samples.value());
    traj = Trajectory<double>::spline(spline->view(), s.traj);
  }
  const double a = traj(10.0).p[0], b = traj(12.0).p[0];
  x0 = std::min(a, b);
  x1 = std::max(a, b);
  if (x1 - x0 < 0.2) {
    const double mid = 0.5 * (x0 + x1);
    x0 = mid - 0.1;
    x1 = mid + 0.1;
  }
  return Error{};
}

}  // namespace wmr
