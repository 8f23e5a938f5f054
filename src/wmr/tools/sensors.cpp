#include "wmr/tools/sensors.hpp"

namespace wmr {
namespace tools {

SensorConfig sensor_config(const Scenario& s) {
  SensorConfig c;
  static_cast<SensorNoise&>(c) = s.sensors;
  c.delay = s.sensors.delay < 0 ? 0 : s.sensors.delay > kMaxDelay ? kMaxDelay : s.sensors.delay;
  c.pose_rate = s.pose_rate;
  c.seed = s.noise_seed;
  c.dt = s.dt;
  c.bandwidth = s.pose_rate_estimator.bandwidth;
  c.r = s.robot.r;
  c.b = s.robot.equivalent_drive().b;  // the kinematics the controller sees (chi b for a skid-steer robot)
  return c;
}

}  // namespace tools
}  // namespace wmr
