// The outcomes from the physics (issue 22; docs/USAGE.md "Metrics and
// outcomes"): each class on a run built to reach it, through simulate as
// every front end runs it, with the reason in `failure`.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "run_ok.hpp"
#include "wmr/tools/scenario.hpp"

using namespace wmr;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
bool says(const ScenarioResult& r, const char* what) { return r.failure.find(what) != std::string::npos; }
}  // namespace

TEST_CASE("tipped: the friction plant's robot rears up under the paper's unlimited first torques") {
  Scenario s;
  s.plant = "friction";
  s.traction = TractionMode::Off;
  s.tau_max = kInf;
  s.duration = 2;
  const ScenarioResult r = run_ok(s);
  INFO(r.failure);
  CHECK(r.outcome == Outcome::Tipped);
  CHECK(r.diverged);  // the plant cannot go on: the run stopped
  CHECK(says(r, "reared up"));
  CHECK(r.steps == 1);
  // The default torque limit alone keeps it on its wheels (docs/MODEL.md 14).
  s.tau_max = Scenario::kAuto;
  const ScenarioResult d = run_ok(s);
  CHECK(d.outcome == Outcome::TooShort);  // 2 s: nothing wrong, too short to judge
  CHECK(d.min_normal_load > 5);
  CHECK(d.torque_limit == Approx(5.6244).epsilon(1e-4));
}

TEST_CASE("infeasible: a wheel driven past its motor's no-load speed, a torque asked above its stall torque") {
  Scenario s;
  s.motor.stall_torque = 3;
  s.motor.no_load_speed = 20;
  s.duration = 3;
  s.disturbance_scale = 5;  // tau_d up to 20 N m against a 3 N m motor: the wheels are driven backwards
  const ScenarioResult r = run_ok(s);
  INFO(r.failure);
  CHECK(r.outcome == Outcome::Infeasible);
  CHECK(says(r, "no-load speed"));
  CHECK(r.max_wheel_speed > 20 * 1.02);
  // --tau-max above the stall torque: the controller asks what the motor cannot give.
  Scenario t;
  t.motor.stall_torque = 3;
  t.motor.no_load_speed = 20;
  t.tau_max = 10;
  t.duration = 6;
  const ScenarioResult q = run_ok(t);
  INFO(q.failure);
  CHECK(q.outcome == Outcome::Infeasible);
  CHECK(says(q, "stall torque"));
  // By default the controller keeps to the motor (its line and stall torque): never infeasible for that.
  t.tau_max = Scenario::kAuto;
  const ScenarioResult d = run_ok(t);
  INFO(d.failure);
  CHECK(d.outcome != Outcome::Infeasible);
  CHECK(d.metrics.max_torque <= 3.0);
  CHECK(d.torque_limit == 3.0);
  // Unknown motors are never judged infeasible (said instead: the motors note).
  Scenario u;
  u.duration = 6;
  u.tau_max = 50;
  CHECK(run_ok(u).outcome != Outcome::Infeasible);
}

TEST_CASE("too-short: a run shorter than the steady window is not judged lost") {
  Scenario s;
  s.duration = 4.9;
  const ScenarioResult r = run_ok(s);
  CHECK(r.outcome == Outcome::TooShort);
  CHECK(std::isfinite(r.metrics.steady_error));  // over what exists
  s.duration = 5.0;
  CHECK(run_ok(s).outcome != Outcome::TooShort);
}

TEST_CASE("ok threshold: 2% of the distance the target covers in 5 s, in the summary") {
  Scenario s;
  s.duration = 0.1;
  CHECK(run_ok(s).ok_threshold == Approx(0.075));  // circle: 0.75 m/s
  s.trajectory = TrajectoryKind::Line;
  CHECK(run_ok(s).ok_threshold == Approx(0.02 * std::sqrt(1.25) * 5));
  s.traj.scale = 2;  // twice the size and speed
  CHECK(run_ok(s).ok_threshold == Approx(0.04 * std::sqrt(1.25) * 5));
  s.settle_threshold = 0.2;  // given: M times --traj-scale, as before issue 22
  CHECK(run_ok(s).ok_threshold == Approx(0.4));
}

TEST_CASE("tipped on MuJoCo: fl-i without traction control or torque limit pitches past the tip-over angle") {
  if (!have_mujoco()) SUCCEED("no MuJoCo in this build");
  if (!have_mujoco()) return;
  Scenario s;
  s.plant = "mujoco";
  s.controller = "fl-i";
  s.traction = TractionMode::Off;
  s.tau_max = kInf;
  const ScenarioResult r = run_ok(s);
  INFO(r.failure << "; max |pitch| " << r.max_abs_pitch << " rad, airborne " << r.airborne_time << " s");
  CHECK(r.outcome == Outcome::Tipped);
  CHECK_FALSE(r.diverged);  // MuJoCo goes on: the outcome is judged after the run
  CHECK(says(r, "tip-over angle"));
  // The defaults (traction on, the torque limit) keep the robot down.
  s.traction = TractionMode::Auto;
  s.tau_max = Scenario::kAuto;
  const ScenarioResult d = run_ok(s);
  INFO(d.failure << "; max |pitch| " << d.max_abs_pitch << " rad");
  CHECK(d.outcome != Outcome::Tipped);
  CHECK(d.airborne_time == 0);
}

TEST_CASE("far starts: 20 m from the path, target ahead or behind, no controller diverges with its defaults") {
  // Issue 22: without a torque limit the default asmc diverged in 9 of 96 starts 10 m away (torques
  // of 3e9 N m). The study over rings of starts is scripts/robustness-study.sh (docs/ROBUSTNESS.md).
  for (const char* c : {"asmc", "fl", "fl-i", "backstepping", "smc", "pure-pursuit"})
    for (double theta : {0.0, 3.14159265358979}) {
      Scenario s;
      s.controller = c;
      s.start[0] = 5 + 23;  // 20 m beyond the circle (centre (5, 2), radius 3), on its +x side
      s.start[1] = 2;
      s.start[2] = theta;
      s.duration = 65;
      const ScenarioResult r = run_ok(s);
      INFO(c << ", heading " << theta << ": " << to_string(r.outcome) << " " << r.failure << ", steady error "
             << r.metrics.steady_error << " m, max |tau| " << r.metrics.max_torque);
      CHECK_FALSE(r.diverged);
      CHECK((r.outcome == Outcome::Ok || r.outcome == Outcome::Lost));
      CHECK(r.metrics.max_torque <= r.torque_limit);
      // It found the path and settled (issue 22), but for fl at Scenario's K = 6 (not its tuned
      // default, which the front end sets): its unintegrated error is 0.18 m, above the 0.075 m
      // ok threshold of the circle.
      if (std::string(c) == "fl")
        CHECK(r.metrics.steady_error < 0.2);
      else
        CHECK(r.outcome == Outcome::Ok);
    }
}

TEST_CASE("far starts under the torque limit: backstepping and pure pursuit settle where they were lost") {
  // Before they had the any-start supervisor (docs/MODEL.md 9.5a) these starts of the far-start
  // study (docs/ROBUSTNESS.md (f)) were lost: both wheels clipped alike left no torque to steer.
  // Measured then: backstepping 38.3 m and 37.8 m steady error on the friction plant, pure pursuit
  // 90.1 m (paper plant, spinning) and 20.0 m (friction plant, circle).
  struct Start {
    const char* controller;
    const char* plant;
    TrajectoryKind traj;
    double x, y, theta;
  };
  const Start starts[] = {
      {"backstepping", "friction", TrajectoryKind::Line, -16, -2, 4.71238898038469},
      {"backstepping", "friction", TrajectoryKind::Line, 24, -22, 3.141592653589793},
      {"pure-pursuit", "paper", TrajectoryKind::Line, -16, -22, 3.141592653589793},
      {"pure-pursuit", "friction", TrajectoryKind::Circle, -18, 22, 1.5707963267948966},
  };
  for (const Start& k : starts) {
    Scenario s;
    s.controller = k.controller;
    s.plant = k.plant;
    s.trajectory = k.traj;
    s.start[0] = k.x;
    s.start[1] = k.y;
    s.start[2] = k.theta;
    s.duration = 65;
    const ScenarioResult r = run_ok(s);
    INFO(k.controller << " on " << k.plant << " from (" << k.x << ", " << k.y << ", " << k.theta
                      << "): " << to_string(r.outcome) << ", steady error " << r.metrics.steady_error
                      << " m, settled at " << r.metrics.settle_time << " s");
    CHECK(r.outcome == Outcome::Ok);  // in a 65 s run: settled within 60 s
    CHECK(r.metrics.max_torque <= r.torque_limit);
  }
}

TEST_CASE("traction control over a gain grid: ok on friction wherever the paper plant without slip is ok") {
  // Issue 22, item 5, reduced grid (the full one, K and Lambda from a quarter to 8 times the
  // defaults on three paths, is in the closing note): the circle, K 1.5 / 6 / 48, Lambda 0.5 / 2 / 8.
  for (const char* c : {"asmc", "fl-i"})
    for (double K : {1.5, 6.0, 48.0})
      for (double L : {0.5, 2.0, 8.0}) {
        Scenario s;
        s.controller = c;
        s.set_gain("gain-k", K);
        s.set_gain("lambda", L);
        Scenario paper = s;
        paper.slip = false;
        paper.slip_given = true;
        s.plant = "friction";  // traction control on (auto)
        const ScenarioResult rp = run_ok(paper);
        if (rp.outcome != Outcome::Ok) continue;
        const ScenarioResult rf = run_ok(s);
        INFO(c << " K " << K << " Lambda " << L << ": friction " << to_string(rf.outcome) << ", steady error "
               << rf.metrics.steady_error << " m (paper plant, no slip: " << rp.metrics.steady_error << " m)");
        CHECK(rf.outcome == Outcome::Ok);
      }
}

TEST_CASE("delay compensation with a robot's sensors: 20 ms no worse than twice the undelayed run") {
  // 4096-count encoders, 1 mm / 1 mrad pose noise, the estimated pose rate, the improved settings on the
  // line (docs/MODEL.md 15: the observer at 3 rad/s with such sensors; at 20 rad/s it made 43 mm).
  Scenario s;
  s.trajectory = TrajectoryKind::Line;
  s.set_gain("gain-k", 24);
  s.set_gain("lambda", 1);
  s.set_gain("gamma", 5);
  s.set_gain("sigma", 3);
  s.set_gain("input-scale", 2, 0.01);
  s.set_gain("input-scale", 3, 0.01);
  s.tau_max = 20;
  s.sensors.encoder_counts = 4096;
  s.sensors.pose_sigma[0] = s.sensors.pose_sigma[1] = 0.001;
  s.pose_rate = PoseRateSource::Estimated;
  const double none = run_ok(s).metrics.steady_error;
  s.sensors.delay = 20;
  const double compensated = run_ok(s).metrics.steady_error;
  s.delay_compensation = DelayCompensationMode::Off;
  const double off = run_ok(s).metrics.steady_error;
  INFO("steady error: no delay " << none << " m, 20 ms " << off << " m, compensated " << compensated << " m");
  CHECK(compensated <= 2 * none);  // measured 7.8 against 6.7 mm
  CHECK(compensated < off);        // 15.9 mm uncompensated
}

// Issue 21 item 6: the runner's one error convention. simulate() returns why a
// run cannot be made (a scenario the checks would have refused, handed to it
// directly) and throws nothing; the controller's init() result is read.
TEST_CASE("simulate: a run that cannot be made is an Error naming its option, never an exception") {
  const auto refused = [](const Scenario& s) {
    Result<ScenarioResult> r = Error("not run");
    CHECK_NOTHROW(r = simulate(s, nullptr));
    CHECK_FALSE(r.ok());
    return r.error().message();
  };
  Scenario s;
  s.duration = 0.1;
  s.controller = "no-such-law";
  CHECK(refused(s) == "--controller no-such-law: no such controller");
  s = Scenario{};
  s.duration = 0.1;
  s.plant = "friction";
  s.scalar = ScalarKind::Float;
  CHECK(refused(s) == "--plant friction runs in double only");
  s = Scenario{};
  s.duration = 0.1;
  s.plant = "no-such-plant";
  CHECK(refused(s) == "--plant no-such-plant: not in this build");
  // A config the controller's init() refuses (validate() would have said --gain-k): every law's.
  for (const char* law : {"asmc", "fl", "fl-i", "smc", "asmc-paper", "asmc-linear"}) {
    s = Scenario{};
    s.duration = 0.1;
    s.controller = law;
    s.set_gain("gain-k", 0, -1);
    INFO(law);
    CHECK_THAT(refused(s), Catch::StartsWith(std::string("--controller ") + law + ": "));
  }
  s = Scenario{};
  s.duration = 0.1;
  s.trajectory = TrajectoryKind::Spline;
  s.traj_file = "/nonexistent/path.csv";
  CHECK_THAT(refused(s), Catch::Contains("/nonexistent/path.csv"));
  s.plant = "friction";  // the friction plant's patch band reads the path too
  CHECK_THAT(refused(s), Catch::Contains("/nonexistent/path.csv"));
}
