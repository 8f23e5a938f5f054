// 04_own_path: your own path instead of the paper's line and circle. A CSV of
// waypoints x, y (no time column) is joined by a natural cubic spline through
// them and timed as the robot can drive it: its speed capped by --path-speed
// and its tangential and lateral acceleration by --path-accel, starting and
// ending at rest (waypoints.hpp). The ASMC tracks the moving target p_D(t)
// with the point P a look-ahead C ahead of the axle, under the paper's slips
// and disturbance torque, through the front end every app shares: the run of
//   wmr_sim --traj file:PATH.csv --duration 30
// Usage: example_04_own_path [PATH.csv] (default: a path of six waypoints
// written here to a temporary file). Exit status 0 when it tracked.
#include <wmr/tools/options.hpp>
#include <wmr/tools/prepare.hpp>
#include <wmr/tools/scenario.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <utility>

#ifndef WMR_EXAMPLE_DATA
#error "WMR_EXAMPLE_DATA: the folder of the default robot wmr.urdf (this example's CMakeLists.txt defines it)"
#endif

namespace {

// An S through six waypoints, about 10 m long (m).
const char kPath[] =
    "x,y\n"
    "0,0\n"
    "2,0\n"
    "3,1\n"
    "3,3\n"
    "1,4\n"
    "-1,3\n";

// The path to a new temporary file; empty when it cannot be written.
std::string write_temporary_path() {
  std::string name = (std::filesystem::temp_directory_path() / "04_own_path_XXXXXX.csv").string();
  const int fd = mkstemps(name.data(), 4);
  if (fd < 0) return {};
  const ssize_t n = static_cast<ssize_t>(sizeof kPath - 1);
  const bool ok = write(fd, kPath, sizeof kPath - 1) == n;
  close(fd);
  if (!ok) std::remove(name.c_str());
  return ok ? name : std::string();
}

}  // namespace

int main(int argc, char** argv) {
  const bool own_file = argc > 1;
  const std::string path = own_file ? argv[1] : write_temporary_path();
  if (path.empty()) {
    std::fprintf(stderr, "04_own_path: cannot write a temporary file\n");
    return 1;
  }

  // The options by their wmr_sim names, read and checked by the option table
  // (options.hpp) as the command line's are; `given` tells the front end what
  // the user chose.
  wmr::Scenario s;  // the paper's settings, Table 1's robot
  wmr::FitInputs given;
  const std::pair<const char*, std::string> options[] = {{"traj", "file:" + path}, {"duration", "30"}};
  for (const auto& [name, value] : options) {
    const wmr::options::Option& row = *wmr::options::find(name);
    const wmr::Result<wmr::options::Value> v = wmr::options::parse(row, {value});
    if (!v.ok()) {
      std::fprintf(stderr, "04_own_path: --%s: %s\n", name, v.error().message().c_str());
      return 1;
    }
    row.set(s, v.value());
    given.given.insert(name);
  }
  // The front end reads the path (refusing a bad file with its line) and the
  // default robot, which it finds here in the package's data rather than beside wmr_sim.
  wmr::tools::FrontEnd fe;
  fe.default_robot = std::string(WMR_EXAMPLE_DATA) + "/wmr.urdf";
  const wmr::Result<wmr::tools::Prepared> prepared = wmr::tools::prepare(s, given, fe);
  if (!prepared.ok()) {
    std::fprintf(stderr, "04_own_path: %s\n", prepared.error().message().c_str());
    if (!own_file) std::remove(path.c_str());
    return 1;
  }
  for (const std::string& w : prepared.value().warnings) std::fprintf(stderr, "04_own_path: warning: %s\n", w.c_str());

  const wmr::Scenario& run = prepared.value().scenario;
  const wmr::Result<wmr::ScenarioResult> ran =
      wmr::simulate(run, nullptr);  // reads the path once more (load_path_cached)
  if (!ran.ok()) {
    std::fprintf(stderr, "04_own_path: %s\n", ran.error().message().c_str());
    if (!own_file) std::remove(path.c_str());
    return 1;
  }
  const wmr::ScenarioResult& r = ran.value();
  if (!own_file) std::remove(path.c_str());
  std::printf(
      "04_own_path: %s %s: %s (settled at %.3g s below %.3g m), RMS |e| %.3g m, steady error %.3g m, max |tau| %.4g "
      "N m (limit %.4g), %lld steps\n",
      ("file:" + run.traj_file).c_str(), run.controller.c_str(), wmr::to_string(r.outcome), r.metrics.settle_time,
      r.ok_threshold, r.metrics.rms_error, r.metrics.steady_error, r.max_abs_torque, r.torque_limit,
      static_cast<long long>(r.steps));
  // The S above: steady error 0.011 m (the target at rest at its end), ok below 0.034 m.
  return (r.outcome == wmr::Outcome::Ok && (own_file || r.metrics.steady_error < 0.02)) ? 0 : 1;
}
