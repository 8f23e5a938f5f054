// 03_urdf_robot: your robot from its URDF. The loader reduces the file to the
// paper's model, the parameters of its Table 1 (platform mass m_G and yaw
// inertia I_G, the centre of mass G a distance a ahead of the axle midpoint M,
// each drive wheel's mass m_W and inertias I_W about its axle and I_D about a
// diameter, half the wheel separation b, the wheel radius r), and the drive
// motors from the wheel joints' <limit effort velocity>. A skid-steer robot
// (the Clearpath Husky, the default) has wheels_per_side wheels a side at the
// positions wheel_x ahead of M; the controllers drive its equivalent
// differential drive, whose half track chi b grows with the wheel base
// (equivalent_drive(), docs/MODEL.md 17). The robot then tracks the circle of
// Example 2 in closed loop through the front end every app shares
// (wmr::tools::prepare: the paper's scenario fitted to the robot's size, speed
// and motors, wmr_sim's checks) on the paper's slipping plant: the run of
//   wmr_sim --robot ROBOT.urdf --duration 30
// (s.plant = "friction" puts every wheel on a Coulomb floor, where a skid-steer
// robot's wheels skid sideways: docs/MODEL.md 17.)
// Usage: example_03_urdf_robot [ROBOT.urdf]. Exit status 0 when it tracked.
#include <wmr/tools/prepare.hpp>
#include <wmr/tools/scenario.hpp>
#include <wmr/urdf/loader.hpp>

#include <cstdio>
#include <string>

#ifndef WMR_EXAMPLE_DATA
#error "WMR_EXAMPLE_DATA: the folder of the robots (this example's CMakeLists.txt defines it)"
#endif

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : std::string(WMR_EXAMPLE_DATA) + "/robots/husky.urdf";
  const wmr::Result<wmr::urdf::UrdfRobot> loaded = wmr::urdf::load_urdf_file(file);
  if (!loaded.ok()) {
    std::fprintf(stderr, "03_urdf_robot: %s\n", loaded.error().message().c_str());
    return 1;
  }
  const wmr::urdf::UrdfRobot& u = loaded.value();
  for (const std::string& w : u.warnings) std::fprintf(stderr, "03_urdf_robot: warning: %s\n", w.c_str());

  // The robot as the model sees it.
  const wmr::RobotParameters<double>& p = u.params;
  std::printf(
      "03_urdf_robot: %s: m_G %.4g kg, I_G %.4g kg m^2, a %.4g m, m_W %.4g kg, I_W %.4g kg m^2, I_D %.4g kg m^2, "
      "b %.4g m, r %.4g m\n",
      file.c_str(), p.m_G, p.I_G, p.a, p.m_W, p.I_W, p.I_D, p.b, p.r);
  std::printf("03_urdf_robot: %d drive wheel(s) a side (%s) at x =", p.wheels_per_side,
              p.skid_steer() ? "skid steer" : "differential drive");
  for (int j = 0; j < p.wheels_per_side; ++j) std::printf(" %+.4g", p.wheel_x[j]);
  const wmr::RobotParameters<double> eq = p.equivalent_drive();
  std::printf(" m; equivalent drive: b %.4g m (chi %.4g), m_W %.4g kg, I_W %.4g kg m^2\n", eq.b, eq.b / p.b, eq.m_W,
              eq.I_W);
  if (u.motor.stall_torque && u.motor.no_load_speed)
    std::printf("03_urdf_robot: motors: stall torque %.4g N m, no-load speed %.4g rad/s at the wheel\n",
                *u.motor.stall_torque, *u.motor.no_load_speed);
  else
    std::printf("03_urdf_robot: motors: unknown (no <limit effort velocity> on the drive joints)\n");

  // The closed loop through the front end, with the robot already loaded
  // (tools::load_robot would read the same file into the same LoadedRobot).
  wmr::Scenario s;  // the paper's scenario: the circle of Example 2, the ASMC, Mhat = 0.8 M, slips and tau_d
  s.robot_file = file;
  s.duration = 30;
  wmr::FitInputs given;  // what the user chose: the front end's fit never overrides it
  given.given = {"robot", "duration"};
  wmr::tools::LoadedRobot robot;
  robot.file = file;
  robot.params = p;
  robot.stall_torque = u.motor.stall_torque;
  robot.no_load_speed = u.motor.no_load_speed;
  robot.right_wheel_joints = u.right_wheel_joints;
  robot.left_wheel_joints = u.left_wheel_joints;
  const wmr::Result<wmr::tools::Prepared> prepared = wmr::tools::prepare(s, given, robot);
  if (!prepared.ok()) {
    std::fprintf(stderr, "03_urdf_robot: %s\n", prepared.error().message().c_str());
    return 1;
  }
  for (const std::string& w : prepared.value().warnings)
    std::fprintf(stderr, "03_urdf_robot: warning: %s\n", w.c_str());
  if (!prepared.value().fit.empty()) std::fprintf(stderr, "03_urdf_robot: %s\n", prepared.value().fit.c_str());

  const wmr::Scenario& run = prepared.value().scenario;
  const wmr::Result<wmr::ScenarioResult> ran = wmr::simulate(run, nullptr);
  if (!ran.ok()) {
    std::fprintf(stderr, "03_urdf_robot: %s\n", ran.error().message().c_str());
    return 1;
  }
  const wmr::ScenarioResult& r = ran.value();
  std::printf(
      "03_urdf_robot: %s %s on the %s plant: %s, steady error %.3g m (ok below %.3g m), max |tau| %.4g N m "
      "(limit %.4g), max wheel speed %.4g rad/s\n",
      wmr::to_string(run.trajectory), run.controller.c_str(), run.plant.c_str(), wmr::to_string(r.outcome),
      r.metrics.steady_error, r.ok_threshold, r.max_abs_torque, r.torque_limit, r.max_wheel_speed);
  // Every robot of data/robots/ settles here to a steady error below 0.08 mm (the Husky: 0.058 mm).
  return (r.outcome == wmr::Outcome::Ok && r.metrics.steady_error < 1e-3) ? 0 : 1;
}
