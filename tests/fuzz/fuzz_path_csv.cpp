// libFuzzer harness for the path CSV reader (--traj file:PATH, issue 26):
// wmr::read_path_text() on arbitrary bytes never crashes, hangs or trips a
// sanitizer, and keeps its contract (src/wmr/tools/path_file.hpp): either ok
// with at least kPathMinRows samples, strictly increasing t at least
// kPathMinSpacing apart, finite coordinates within 1e6 m and no segment
// faster than kPathMaxSpeed; or one printable line naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "wmr/tools/path_file.hpp"
#include "wmr/tools/waypoints.hpp"

namespace {
[[noreturn]] void contract(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_path_csv: contract broken: %s: %s\n", what, detail.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256 * 1024) return -1;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const wmr::Result<wmr::PathSamples> r = wmr::read_path_text(text, "fuzz.csv");
  if (!r.ok()) {
    const std::string& e = r.error().message();
    if (e.find("fuzz.csv") == std::string::npos) contract("error does not name the file", e);
    if (e.find('\n') != std::string::npos) contract("error of more than one line", e);
    return 0;
  }
  const wmr::PathSamples& s = r.value();
  if (s.waypoints) {  // x, y[, speed]: at least 2, none equal to the one before; then timed
    if (s.x.size() < wmr::kWaypointMinRows || s.y.size() != s.x.size() || s.speed.size() != s.x.size())
      contract("ok with too few waypoints or columns of different lengths", std::to_string(s.x.size()));
    for (std::size_t i = 1; i < s.x.size(); ++i)
      if (std::hypot(s.x[i] - s.x[i - 1], s.y[i] - s.y[i - 1]) < wmr::kWaypointMinGap)
        contract("a duplicate waypoint accepted", std::to_string(i));
    // Timed fast (50 m/s, 100 m/s^2) so that a long path stays small; the timing's own contract:
    // samples as a t, x, y path has them, or one line naming the file.
    const wmr::Result<wmr::PathSamples> t = wmr::time_waypoints(s, 50, 100, "fuzz.csv");
    if (!t.ok()) {
      if (t.error().message().find('\n') != std::string::npos) contract("timing error of more than one line", "");
      return 0;
    }
    const wmr::PathSamples& ts = t.value();
    if (ts.t.size() < wmr::kPathMinRows || ts.t.size() > wmr::kPathMaxRows) contract("timed: a bad sample count", "");
    for (std::size_t i = 1; i < ts.t.size(); ++i)
      if (!(ts.t[i] > ts.t[i - 1]) || !std::isfinite(ts.x[i]) || !std::isfinite(ts.y[i]))
        contract("timed: t not increasing or a non-finite sample", std::to_string(i));
    return 0;
  }
  if (s.t.size() < wmr::kPathMinRows) contract("ok with too few samples", std::to_string(s.t.size()));
  if (s.x.size() != s.t.size() || s.y.size() != s.t.size()) contract("columns of different lengths", "");
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (!std::isfinite(s.t[i]) || !(std::fabs(s.x[i]) <= 1e6) || !(std::fabs(s.y[i]) <= 1e6))
      contract("a sample out of bounds", std::to_string(i));
    if (i == 0) continue;
    const double dt = s.t[i] - s.t[i - 1];
    if (!(dt >= wmr::kPathMinSpacing)) contract("samples too close", std::to_string(i));
    if (std::hypot(s.x[i] - s.x[i - 1], s.y[i] - s.y[i - 1]) / dt > wmr::kPathMaxSpeed)
      contract("a segment too fast", std::to_string(i));
  }
  return 0;
}
