// The simulated robot the firmware controls: the core's plant
// (wmr::SlippingSimulator of the paper's set-up, wmr::paper::plant: Table 1
// robot, the paper's slip profile and disturbance torque, one classic RK4 step
// per control period at t_k = k dt), the same object wmr::ClosedLoop steps.
#include "app.hpp"

namespace fw {

Plant plant;

void plant_init() noexcept {
  plant = wmr::paper::plant<Scalar>();  // M at the origin, theta = 0, wheels at rest, slips at 0
}

void plant_measure(Measurement& m) noexcept {
  m = plant.measure();
  sensor(m);  // as the set-up's heading sensor reports it
}

void plant_step(const wmr::ControlVector<Scalar>& tau) noexcept { plant.advance(tau); }

}  // namespace fw
