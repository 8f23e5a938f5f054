// What a user sets of the sensors as a robot has them (sensors.hpp): the noise on the pose and
// its rate, the encoders' resolution and the measurement delay, each field declared once
// (visit_fields, include/wmr/field.hpp) and so an option row (options.cpp), a TOML key, a
// Python keyword and a batch axis. The defaults are the paper's exact sensors, bit for bit.
#pragma once

#include "wmr/field.hpp"

namespace wmr {
namespace tools {

/// The longest measurement (and actuation) delay, in control periods.
inline constexpr int kMaxDelay = 1000;

struct SensorNoise {
  double pose_sigma[2] = {0, 0};  ///< Gaussian pose noise: sigma on x, y (m), on theta (rad)
  double rate_sigma[2] = {0, 0};  ///< Gaussian pose-rate noise (pose rate measured): m/s on x', y', rad/s on theta'
  long long encoder_counts = 0;   ///< encoder counts per wheel turn; 0: exact wheel rates
  int delay = 0;                  ///< measurement delay in control periods (0 .. kMaxDelay)

  template <class Self, class Visit>
  static void visit_fields(Self& c, Visit&& visit) {
    visit(c.pose_sigma, FieldSpec{"pose-noise", "SIGMA_M [SIGMA_RAD]", "sigma", "",
                                  "Gaussian noise of the measured pose: standard deviation on x_M, y_M (m) and on "
                                  "theta (rad)",
                                  0, 1, false, 0, 0, false, nullptr, 2});
    visit(c.rate_sigma, FieldSpec{"rate-noise", "SIGMA_MPS [SIGMA_RADPS]", "sigma", "",
                                  "Gaussian noise of the measured pose rate (with --pose-rate measured): standard "
                                  "deviation on x_M', y_M' (m/s) and on theta' (rad/s)",
                                  0, 100, false, 0, 0, false, nullptr, 2});
    FieldSpec counts{"encoder-counts",
                     "N",
                     "N",
                     "",
                     "encoder counts per wheel turn: the wheel rates become count differences per control period",
                     0,
                     1e6,
                     false,
                     0,
                     0,
                     false,
                     "exact rates at 0"};
    counts.integer = true;
    visit(c.encoder_counts, counts);
    FieldSpec delay{"delay",
                    "N",
                    "N",
                    "",
                    "measurement delay: the controller sees the sensors of N control periods ago",
                    0,
                    static_cast<double>(kMaxDelay),
                    false,
                    0,
                    0,
                    false};
    delay.integer = true;
    visit(c.delay, delay);
  }
};

}  // namespace tools
}  // namespace wmr
