// The simulated robot the firmware controls: the slipping plant of the core
// (Table 1 robot, the paper's slip profile and disturbance torque) advanced by
// one classic RK4 step per control period, exactly as wmr::ClosedLoop does.
#include "app.hpp"

namespace fw {

Plant plant;
State state = State::Zero();
namespace {
Stepper stepper;
}

void plant_init(Scalar dt) noexcept {
  plant = Plant(wmr::RobotParameters<Scalar>::table1(), wmr::SlipProfile<Scalar>::paper(),
                wmr::Disturbance<Scalar>::paper());
  plant.set_stage_shift(dt / Scalar(2));  // RK4 mid-points without sin/cos/tanh, as in ClosedLoop
  state.setZero();  // M at the origin, theta = 0, wheels at rest, slips at 0
}

void plant_measure(Scalar t, Measurement& m) noexcept {
  m.pose = state.head<3>();
  m.pose[2] = wrap_heading(m.pose[2]);  // as a real heading sensor reports it
  m.pose_rate = plant.pose_rate(state, t);
  m.wheel_rates = state.segment<2>(wmr::state::kPhidotR);
}

void plant_step(Scalar t, Scalar dt, Scalar t_next, const wmr::ControlVector<Scalar>& tau) noexcept {
  plant.set_torque(tau);
  stepper.do_step(plant, state, t, dt, t_next);
}

Vec2 plant_tracked_point(Scalar C) noexcept {
  const Vec2 cs = plant.heading(state[wmr::state::kTheta]);  // cached: plant_measure computed it
  return Vec2(state[wmr::state::kX] + C * cs[0], state[wmr::state::kY] + C * cs[1]);
}

bool plant_state_finite() noexcept { return state.allFinite(); }

}  // namespace fw
