#include "wmr/tools/sensors.hpp"

namespace wmr {
namespace tools {

SensorConfig sensor_config(const Scenario& s) {
  SensorConfig c;
  c.pose_sigma[0] = s.pose_noise[0];
  c.pose_sigma[1] = s.pose_noise[1];
  c.rate_sigma[0] = s.rate_noise[0];
  c.rate_sigma[1] = s.rate_noise[1];
  c.pose_rate = s.pose_rate;
  c.encoder_counts = s.encoder_counts;
  c.delay = static_cast<int>(s.delay < 0 ? 0 : s.delay > kMaxDelay ? kMaxDelay : s.delay);
  c.seed = s.noise_seed;
  c.dt = s.dt;
  c.bandwidth = s.pose_rate_estimator.bandwidth;
  c.r = s.robot.r;
  c.b = s.robot.equivalent_drive().b;  // the kinematics the controller sees (chi b for a skid-steer robot)
  return c;
}

}  // namespace tools
}  // namespace wmr
