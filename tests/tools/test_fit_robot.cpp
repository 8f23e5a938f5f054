// --fit-robot auto (src/wmr/tools/fit_robot.hpp, docs/FIT_ROBOT.md).
#include "run_ok.hpp"
#include "wmr/tools/fit_robot.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "sim_helpers.hpp"
#include "wmr/tools/prepare.hpp"
#include "wmr/tools/scenario.hpp"

using namespace wmr;
using wmr_test::turtlebot3;

namespace {

Scenario turtlebot3_scenario(TrajectoryKind k) {
  Scenario s;
  s.trajectory = k;
  s.robot = turtlebot3();
  s.motor.stall_torque = 1.5;
  s.motor.no_load_speed = 6.4;
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The numeric fields of a scenario that fit_robot may touch, and more.
std::vector<double> numbers(const Scenario& a) {
  std::vector<double> x = {a.traj.scale,
                           a.traj.rate,
                           a.traj.circle_radius,
                           a.traj.circle_rate,
                           a.traj.figure8_rate,
                           a.traj.line_start[0],
                           a.traj.line_velocity[0],
                           a.duration,
                           a.dt,
                           a.C,
                           a.slip_scale,
                           a.disturbance_scale,
                           a.mhat_ratio,
                           a.gain("gamma"),
                           a.gain("sigma"),
                           a.tau_max,
                           a.start[0],
                           a.start[1],
                           a.start[2],
                           a.motor.stall_torque,
                           a.motor.no_load_speed,
                           a.robot.m_G,
                           a.robot.I_G,
                           a.robot.a,
                           a.robot.m_W,
                           a.robot.I_W,
                           a.robot.I_D,
                           a.robot.b,
                           a.robot.r};
  for (int k = 0; k < 2; ++k) x.insert(x.end(), {a.gain("gain-k", k), a.gain("lambda", k)});
  for (int k = 0; k < 4; ++k) x.push_back(a.gain("input-scale", k));
  return x;
}

/// Every numeric field of the scenario, bit for bit (the fields fit_robot may touch and more).
bool same_scenario(const Scenario& a, const Scenario& b) {
  bool ok = a.trajectory == b.trajectory && a.controller == b.controller && a.slip == b.slip &&
            a.disturbance == b.disturbance && a.fit_robot == b.fit_robot && a.product_nodes == b.product_nodes;
  const std::vector<double> x = numbers(a), y = numbers(b);
  for (std::size_t i = 0; i < x.size(); ++i) ok = ok && same_bits(x[i], y[i]);
  return ok;
}

}  // namespace

TEST_CASE("Table 1's robot: nothing changes, every field bit-identical") {
  for (TrajectoryKind k : {TrajectoryKind::Line, TrajectoryKind::Circle, TrajectoryKind::FigureEight}) {
    Scenario s;
    s.trajectory = k;
    const Scenario before = s;
    const FitReport r = fit_robot(s, FitInputs{});
    CHECK_FALSE(r.applied);
    CHECK(r.summary.empty());
    CHECK(same_scenario(s, before));
  }
  // Even with motor values given: Table 1's robot keeps the paper's scenario.
  Scenario s;
  s.motor.stall_torque = 1.5;
  s.motor.no_load_speed = 6.4;
  const Scenario before = s;
  CHECK_FALSE(fit_robot(s, FitInputs{}).applied);
  CHECK(same_scenario(s, before));
}

TEST_CASE("fit-robot off changes nothing") {
  Scenario s = turtlebot3_scenario(TrajectoryKind::Circle);
  s.fit_robot = FitRobot::Off;
  const Scenario before = s;
  CHECK_FALSE(fit_robot(s, FitInputs{}).applied);
  CHECK(same_scenario(s, before));
}

TEST_CASE("a TurtleBot3 gets a one-line summary, a smaller path, its motors' torque limit by default") {
  Scenario s = turtlebot3_scenario(TrajectoryKind::Circle);
  const FitReport r = fit_robot(s, FitInputs{});
  REQUIRE(r.applied);
  CHECK(r.summary.rfind("fit-robot: ", 0) == 0);
  CHECK(r.summary.find('\n') == std::string::npos);
  CHECK(std::isnan(s.tau_max));  // --tau-max auto: the robot's limit, not the fit's (robot_limits.hpp)
  CHECK(s.torque_limit() <= 1.5);
  CHECK(s.torque_limit() > 0);
  CHECK(s.follows_motor_line());
  CHECK(s.traj.scale == Approx(0.08 / 0.3));
  CHECK(s.traj.rate < 1.0);
  CHECK(s.C == Approx(0.5 * 0.08 / 0.3));
  CHECK(s.gain("lambda", 0) < 2.0);
  CHECK(s.gain("gain-k", 0) > 6.0);
  CHECK(s.gain("gain-k", 0) <= fit::kMaxK);
  CHECK(s.gain("gamma") == Scenario{}.gain("gamma"));
}

TEST_CASE("an explicit flag is kept") {
  Scenario s = turtlebot3_scenario(TrajectoryKind::Circle);
  s.tau_max = 0.7;
  s.traj.rate = 0.9;
  s.set_gain("lambda", 1.5);
  s.set_gain("gain-k", 8);
  s.disturbance_scale = 0.5;
  s.C = 0.2;
  FitInputs in;
  in.given = {"tau-max", "traj-rate", "lambda", "gain-k", "disturbance-scale", "lookahead"};
  const FitReport r = fit_robot(s, in);
  CHECK(r.applied);
  CHECK(s.tau_max == 0.7);
  CHECK(s.traj.rate == 0.9);
  CHECK(s.gain("lambda", 0) == 1.5);
  CHECK(s.gain("lambda", 1) == 1.5);
  CHECK(s.gain("gain-k", 0) == 8);
  CHECK(s.disturbance_scale == 0.5);
  CHECK(s.C == 0.2);
  CHECK(s.traj.scale == Approx(0.08 / 0.3));  // not given: still fitted
}

TEST_CASE("fit_inputs_from_command_line: --name and --name=value, nothing after --") {
  const char* argv[] = {"wmr_sim", "--tau-max", "2", "--gain-k=5", "-o", "x.csv", "--", "--lambda"};
  const FitInputs in = fit_inputs_from_command_line(8, argv, "");
  CHECK(in.has("tau-max"));
  CHECK(in.has("gain-k"));
  CHECK_FALSE(in.has("lambda"));
  CHECK_FALSE(in.has("o"));
}

TEST_CASE("the fitted path's peak wheel speed is within the stated fraction of the no-load speed") {
  for (TrajectoryKind k : {TrajectoryKind::Line, TrajectoryKind::Circle, TrajectoryKind::FigureEight}) {
    Scenario s = turtlebot3_scenario(k);
    fit_robot(s, FitInputs{});
    const PathPeaks pk = path_peaks(s);
    CHECK(pk.wheel_speed <= fit::kSpeedFraction * s.motor.no_load_speed * (1 + 1e-6));        // sampled every 10 ms
    CHECK(pk.speed <= fit::kSpeedFraction * s.robot.r * s.motor.no_load_speed * (1 + 1e-6));  // sampled every 10 ms
    CHECK(pk.speed > 0.25 * fit::kSpeedFraction * s.robot.r * s.motor.no_load_speed);         // not stalled either
  }
}

TEST_CASE("the fitted disturbance's peak is within the stated fraction of the stall torque") {
  for (TrajectoryKind k : {TrajectoryKind::Line, TrajectoryKind::Circle, TrajectoryKind::FigureEight}) {
    Scenario s = turtlebot3_scenario(k);
    fit_robot(s, FitInputs{});
    CHECK(disturbance_peak(s) > 0);
    CHECK(disturbance_peak(s) <= fit::kDisturbanceFraction * s.motor.stall_torque * (1 + 1e-9));
  }
  // A heavy robot with weak motors hits the cap.
  Scenario s = turtlebot3_scenario(TrajectoryKind::Circle);
  s.robot.m_G = 50;
  s.robot.I_G = 5;
  s.robot.b = 0.25;
  s.robot.r = 0.1;
  s.motor.stall_torque = 0.5;
  fit_robot(s, FitInputs{});
  CHECK(disturbance_peak(s) == Approx(fit::kDisturbanceFraction * 0.5));
}

TEST_CASE("motor unknown: documented fallback (the paper's time scale), the limit from traction and tipping") {
  Scenario s;
  s.robot = turtlebot3();
  const FitReport r = fit_robot(s, FitInputs{});
  CHECK(r.applied);
  CHECK(s.traj.rate == 1.0);
  CHECK(std::isnan(s.tau_max));
  CHECK(std::isfinite(s.torque_limit()));
  CHECK_FALSE(s.follows_motor_line());
  CHECK(s.traj.scale == Approx(0.08 / 0.3));
  CHECK(s.disturbance_scale < 0.01);
}

TEST_CASE("closed loop: a TurtleBot3 on the fitted circle does not diverge, steady error bounded") {
  for (const char* c : {"asmc", "fl"}) {
    Scenario s = turtlebot3_scenario(TrajectoryKind::Circle);
    s.controller = c;
    fit_robot(s, FitInputs{});
    const ScenarioResult r = run_ok(s);
    INFO("controller " << c << ": mean |e| last 5 s " << r.metrics.steady_error << " m, max |tau| "
                       << r.metrics.max_torque << " N m");
    CHECK_FALSE(r.diverged);
    CHECK(r.steps == 40000);
    // Measured 5.0 mm (ASMC) and 5.2 mm (baseline); the goal is 5 cm.
    CHECK(r.metrics.steady_error < 0.015);
    CHECK(r.metrics.max_torque <= 1.5);
  }
}

TEST_CASE(
    "a real motor: TurtleBot3 Waffle's XM430 keeps Lambda at the path's rate (or its acceleration's) and every path "
    "ok") {
  // Issue 22: the rule before set Lambda to 0.069 1/s (a 14.5 s time constant) from the start's distance
  // and the ASMC lost the line (151 mm) and the figure-eight (93 mm). The URDF carries the XM430-W210's
  // 3.0 N m and 8.06 rad/s (data/robots/turtlebot3_waffle.urdf).
  for (TrajectoryKind k : {TrajectoryKind::Line, TrajectoryKind::Circle, TrajectoryKind::FigureEight}) {
    Scenario s;
    s.trajectory = k;
    s.robot_file = std::string(WMR_DATA_DIR) + "robots/turtlebot3_waffle.urdf";
    const Result<tools::Prepared> p = tools::prepare(s, FitInputs{});
    REQUIRE(p.ok());
    const Scenario& f = p.value().scenario;
    INFO(to_string(k) << ": " << p.value().fit);
    CHECK(f.motor.stall_torque == 3.0);
    // The controller's own Lambda (its tuned default, issue 23) times R, or sqrt(a_max / L) where
    // lower; never the approach's 0.069. K keeps the static stiffness K Lambda, up to kMaxK.
    Scenario d;
    tools::apply_controller_defaults(d, FitInputs{});
    const double lam0 = d.gain("lambda", 0), k0 = d.gain("gain-k", 0);
    CHECK(f.gain("lambda", 0) > 0.4);
    CHECK(f.gain("lambda", 0) <= lam0 * f.traj.rate * (1 + 1e-12));
    CHECK(f.gain("gain-k", 0) == Approx(std::min(fit::kMaxK, std::max(k0, k0 * lam0 / f.gain("lambda", 0)))));
    const ScenarioResult r = run_ok(f);
    INFO("steady error " << r.metrics.steady_error << " m, threshold " << r.ok_threshold << " m, " << r.failure);
    CHECK(r.outcome == Outcome::Ok);
    CHECK(r.metrics.steady_error < 0.01);  // measured 2.2, 3.9, 4.6 mm
    CHECK(r.metrics.max_torque <= 3.0);
  }
}
