// Runs two seconds of a scenario through an installed wmr::tools (the runner
// wmr_sim uses), without a CSV: the compiled tools link from outside.
#include <cmath>
#include <cstdio>

#include <wmr/tools/scenario.hpp>

int main() {
  wmr::Scenario s;  // the paper's settings, Table 1's robot
  s.duration = 2.0;
  s.trajectory = wmr::TrajectoryKind::Line;
  const wmr::Result<wmr::ScenarioResult> ran = wmr::simulate(s, nullptr);
  if (!ran.ok()) {
    std::fprintf(stderr, "tools: %s\n", ran.error().message().c_str());
    return 1;
  }
  const wmr::ScenarioResult& r = ran.value();
  std::printf("tools: %s %s, %lld steps, RMS |e| %g m\n", wmr::to_string(s.trajectory), s.controller.c_str(),
              static_cast<long long>(r.steps), r.metrics.rms_error);
  return (r.steps == 2000 && std::isfinite(r.metrics.rms_error)) ? 0 : 1;
}
