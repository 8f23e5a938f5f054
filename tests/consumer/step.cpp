// The cross-compiled consumer: one float ASMC step, as firmware calls it from
// its 1 kHz interrupt (built as a static library: no board to link for).
#include <wmr/version.hpp>
#include <wmr/wmr.hpp>

namespace {
wmr::Asmc<float> g_asmc(wmr::paper::asmc_config<float>());
const wmr::Trajectory<float> g_target = wmr::paper::example2<float>();
}  // namespace

extern "C" const char* consumer_wmr_version() { return WMR_VERSION_STRING; }

extern "C" int consumer_step(const float pose[3], const float pose_rate[3], const float wheel_rates[2], float t,
                             float tau[2]) {
  wmr::Measurement<float> m;
  m.pose = wmr::Vector3<float>(pose[0], pose[1], pose[2]);
  m.pose_rate = wmr::Vector3<float>(pose_rate[0], pose_rate[1], pose_rate[2]);
  m.wheel_rates = wmr::WheelRates<float>(wheel_rates[0], wheel_rates[1]);
  wmr::ControlOutput<float> out;
  const wmr::StepStatus st = g_asmc.step(m, g_target(t), out);
  tau[0] = out.tau[0];
  tau[1] = out.tau[1];
  return st.ok() ? 0 : 1;
}
