// The one front end (src/wmr/tools/prepare.hpp): robot, casters, motors,
// preset, fit and checks, the same for every app.
#include "wmr/tools/prepare.hpp"

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "wmr/tools/fit_robot.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/registry.hpp"

using namespace wmr;

namespace {

FitInputs given_of(std::initializer_list<const char*> names) {
  FitInputs in;
  for (const char* n : names) in.given.insert(n);
  return in;
}

const std::string kData = WMR_DATA_DIR;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("the default robot is data/wmr.urdf beside the executable: Table 1 bit for bit, nothing fitted") {
  const Result<std::string> f = tools::default_robot_file();
  REQUIRE(f.ok());
  CHECK(contains(f.value(), "/share/wmr/wmr.urdf"));
  const Result<tools::Prepared> p = tools::prepare(Scenario{}, {});
  REQUIRE(p.ok());
  CHECK(fit::kSpeedFraction > 0);
  CHECK(is_table1(p.value().scenario.robot));
  CHECK(p.value().fit.empty());
  CHECK(p.value().scenario.robot_file.empty());  // a written file names what the user typed: nothing
  REQUIRE(!p.value().warnings.empty());          // Table 1's wheel inertia (the URDF's doubt)
  CHECK(contains(p.value().warnings[0], "wheel"));
}

TEST_CASE("casters and motors: what the user gave wins over the URDF's, the URDF's over the defaults") {
  Scenario s;
  s.robot_file = kData + "robots/kobuki.urdf";
  const Result<tools::LoadedRobot> r = tools::load_robot(s);
  REQUIRE(r.ok());
  Scenario a = s;
  a.robot.caster_front = 0.3;
  a.motor.stall_torque = 2;
  tools::apply_robot(a, r.value(), given_of({"caster-front", "motor-stall-torque"}));
  CHECK(a.robot.caster_front == 0.3);
  CHECK(a.robot.caster_back == r.value().params.caster_back);
  CHECK(a.motor.stall_torque == 2);
  Scenario b = s;
  b.robot.caster_front = 0.3;  // not given: a stale value the URDF replaces
  tools::apply_robot(b, r.value(), {});
  CHECK(b.robot.caster_front == r.value().params.caster_front);
  CHECK(b.robot.m_G == r.value().params.m_G);
  if (r.value().stall_torque) CHECK(b.motor.stall_torque == *r.value().stall_torque);
}

TEST_CASE("preset paper: every option in the preset not given takes the paper's value, robot properties never") {
  Scenario s;
  s.preset = Preset::Paper;
  s.set_gain("gain-k", 24);  // not given: a stale value
  s.set_gain("gamma", 0.5);  // given: kept
  s.log_every = 7;           // never in a preset
  s.wheel_radius = 0.05;     // a robot property
  s.trajectory = TrajectoryKind::Line;
  tools::apply_preset(s, given_of({"gamma"}));
  const Scenario p = tools::paper_settings();
  CHECK(s.gain("gain-k", 0) == p.gain("gain-k", 0));
  CHECK(s.gain("gain-k", 1) == p.gain("gain-k", 1));
  CHECK(s.gain("gamma") == 0.5);
  CHECK(s.log_every == 7);
  CHECK(s.wheel_radius == 0.05);
  CHECK(s.trajectory == TrajectoryKind::Line);
  CHECK(s.preset == Preset::Paper);
  // The default preset changes only what the controller's own defaults set (next test).
  Scenario d;
  d.controller = "asmc-paper";  // the paper's law alone: no defaults of its own
  d.set_gain("gain-k", 0, 24);
  tools::apply_preset(d, {});
  CHECK(d.gain("gain-k", 0) == 24);
}

TEST_CASE("each controller's own defaults: they parse, are in range, apply unless given or --preset paper") {
  for (const tools::ControllerEntry& c : tools::controllers()) {
    INFO(c.name);
    for (const auto& [name, text] : c.traits.defaults) {
      INFO(name << " = " << text);
      const options::Option* row = options::find(name);
      REQUIRE(row != nullptr);
      // Applied when not given: the option reads back as the registry's text.
      Scenario s;
      s.controller = c.name;
      tools::apply_preset(s, {});
      std::vector<std::string> comps;
      for (std::size_t i = 0, j; i < std::string(text).size(); i = j + 1) {
        j = std::string(text).find(' ', i);
        if (j == std::string::npos) j = std::string(text).size();
        comps.push_back(std::string(text).substr(i, j - i));
      }
      const auto v = options::parse(*row, comps);
      REQUIRE(v.ok());
      Scenario expect;
      row->set(expect, v.value());
      CHECK(options::format(*row, row->get(s)) == options::format(*row, row->get(expect)));
      Scenario given = Scenario{};
      given.controller = c.name;
      tools::apply_preset(given, given_of({name}));
      CHECK(options::format(*row, row->get(given)) == options::format(*row, row->get(Scenario{})));
      // One of its gains (wmr_tune tuned it): the registry says so.
      CHECK(std::find_if(c.traits.gains.begin(), c.traits.gains.end(),
                         [&](const char* g) { return std::string(g) == name; }) != c.traits.gains.end());
      CHECK(!options::validate(s));
      Scenario paper;
      paper.controller = c.name;
      paper.preset = Preset::Paper;
      tools::apply_preset(paper, given_of({"controller"}));
      CHECK(options::format(*row, row->get(paper)) == options::format(*row, row->get(tools::paper_settings())));
    }
  }
  // asmc has tuned defaults off the paper's (docs/CONTEST.md): the run of a default scenario uses them.
  Scenario a;
  tools::apply_preset(a, {});
  CHECK(!(a.gain("gain-k", 0) == 6 && a.gain("lambda", 0) == 2 && a.gain("gamma") == 0.005));
}

TEST_CASE("paper_settings() are today's defaults on every option but those moved off the paper's (documented)") {
  const Scenario p = tools::paper_settings(), d{};
  // The defaults moved off the paper's values (CHANGELOG.md; prepare.cpp's paper_settings):
  const std::vector<std::string> moved = {"tau-max"};  // issue 22: auto, the robot's limit; the paper's: none
  for (const options::Option& o : options::table()) {
    INFO(o.name);
    const bool m = std::find(moved.begin(), moved.end(), o.name) != moved.end();
    CHECK((options::format(o, o.get(p)) == options::format(o, o.get(d))) == !m);
  }
  CHECK(std::isinf(p.tau_max));
  CHECK(std::isnan(d.tau_max));
}

TEST_CASE("finish(): every check of the table after the fit, naming the option, nothing thrown") {
  auto refused = [](Scenario s) {
    const Result<tools::Prepared> p = tools::finish(s, {});
    return p.ok() ? std::string() : p.error().message();
  };
  Scenario s;
  s.product_nodes = 3;
  CHECK(contains(refused(s), "--product-nodes"));
  s = Scenario{};
  s.duration = 0.01;
  s.dt = 0.05;
  CHECK(contains(refused(s), "shorter than one control step"));
  s = Scenario{};
  s.plant = "friction";
  s.slip_scale = 2;
  CHECK(contains(refused(s), "--slip-scale"));
  s = Scenario{};
  s.pose_rate = PoseRateSource::Estimated;
  s.pose_rate_estimator.bandwidth = 2000;
  CHECK(contains(refused(s), "--pose-rate-bandwidth times --dt"));
  s = Scenario{};
  s.trajectory = TrajectoryKind::Spline;
  s.traj_file = "/nonexistent/path.csv";
  CHECK(contains(refused(s), "/nonexistent/path.csv"));
  CHECK(refused(Scenario{}).empty());
}

TEST_CASE("prepare(): a robot file that cannot be read is one error naming it") {
  Scenario s;
  s.robot_file = "/nonexistent/robot.urdf";
  const Result<tools::Prepared> p = tools::prepare(s, {});
  REQUIRE(!p.ok());
  CHECK(contains(p.error().message(), "/nonexistent/robot.urdf"));
  tools::FrontEnd fe;
  fe.default_robot = "/nonexistent/default.urdf";
  const Result<tools::Prepared> q = tools::prepare(Scenario{}, {}, fe);
  REQUIRE(!q.ok());
  CHECK(contains(q.error().message(), "/nonexistent/default.urdf"));
}

TEST_CASE("a fitted robot: the fit is reported and the fitted scenario is checked") {
  Scenario s;
  s.robot_file = kData + "robots/turtlebot3_burger.urdf";
  const Result<tools::Prepared> p = tools::prepare(s, {});
  REQUIRE(p.ok());
  CHECK(!p.value().fit.empty());
  CHECK(!is_table1(p.value().scenario.robot));
  CHECK(options::validate(p.value().scenario).ok());
}

TEST_CASE("another law's gain given to a controller that does not read it is said, once, naming each flag") {
  const auto unused_line = [](const char* controller, std::initializer_list<const char*> given) {
    Scenario s;
    s.controller = controller;
    const Result<tools::Prepared> p = tools::prepare(s, given_of(given));
    REQUIRE(p.ok());
    std::string line;
    for (const std::string& w : p.value().warnings)
      if (contains(w, "does not use")) line = w;
    return line;
  };
  // asmc reads --gain-ki (its opt-in integral surface), fl-i too; asmc-paper and smc do not.
  CHECK(unused_line("asmc", {"gain-ki"}).empty());
  CHECK(unused_line("fl-i", {"gain-ki"}).empty());
  CHECK(contains(unused_line("asmc-paper", {"gain-ki"}), "--gain-ki"));
  const std::string smc = unused_line("smc", {"gain-ki", "wheel-kp", "gamma", "smc-eta"});
  CHECK(contains(smc, "--gain-ki"));
  CHECK(contains(smc, "--wheel-kp"));
  CHECK(smc.find("--gamma") == smc.rfind("--gamma"));      // once, though two rules name it
  CHECK(!contains(smc, "--smc-eta"));                      // its own
  CHECK(unused_line("backstepping", {"lambda"}).empty());  // lambda sets every controller's logged s
  // The same traits decide what the controller is built with: K_I for asmc, never for asmc-paper.
  for (const char* c : {"asmc", "asmc-linear", "asmc-paper"}) {
    Scenario s;
    s.controller = c;
    s.gain_ki = 5;
    CHECK(tools::asmc_config(s).K_I[0] == (std::string(c) == "asmc-paper" ? 0.0 : 5.0));
  }
}

TEST_CASE("a robot by its parameters (FrontEnd::robot, Python's dict): checked in step 1, then the same front end") {
  tools::FrontEnd fe;
  fe.robot = tools::RobotByParameters{};
  fe.robot->params.r = 0.1;
  fe.robot->stall_torque = 3.0;
  const Result<tools::Prepared> p = tools::prepare(Scenario{}, {}, fe);
  REQUIRE(p.ok());
  CHECK(p.value().scenario.robot.r == 0.1);
  CHECK(p.value().scenario.motor.stall_torque == 3.0);
  CHECK(std::isinf(p.value().scenario.motor.no_load_speed));  // absent: unknown
  fe.robot->params.r = -1;                                    // refused as the loader refuses a URDF's
  const Result<tools::Prepared> bad = tools::prepare(Scenario{}, {}, fe);
  REQUIRE(!bad.ok());
  CHECK(contains(bad.error().message(), "robot: "));
  fe.robot->params.r = 0.1;
  Scenario both;
  both.robot_file = kData + "/wmr.urdf";
  const Result<tools::Prepared> two = tools::prepare(both, {}, fe);
  REQUIRE(!two.ok());
  CHECK(contains(two.error().message(), "not both"));
}

TEST_CASE("bearing friction stiffer than the plant's step resolves is refused, naming both flags") {
  // Table 1: I_W = 0.1 kg m^2 at dt 1 ms allows a slope C_V + C_C / 0.1 rad/s up to 20 N m s/rad on the
  // friction plant (the wheel spins on its own inertia); the paper's plant has the reduced M, larger.
  Scenario s;
  s.bearing_friction.viscous = 0.05;
  s.bearing_friction.coulomb = 0.3;
  CHECK(tools::prepare(s, {}).ok());
  s.plant = "friction";
  CHECK(tools::prepare(s, {}).ok());
  s.bearing_friction.viscous = 21;
  const Result<tools::Prepared> r = tools::prepare(s, {});
  REQUIRE_FALSE(r.ok());
  CHECK(contains(r.error().message(), "bearing friction (--bearing-viscous 21, --bearing-coulomb 0.3)"));
  CHECK_FALSE(contains(r.error().message(), "was not given"));  // not blamed on the robot fit
  CHECK(contains(r.error().message(), "--dt"));
  s.dt = 1e-4;  // ten times finer: 200 N m s/rad allowed
  CHECK(tools::prepare(s, {}).ok());
  s.dt = 1e-3;
  s.bearing_friction.viscous = 0;
  s.bearing_friction.coulomb = 2.1;  // slope 21 from the tanh alone
  CHECK_FALSE(tools::prepare(s, {}).ok());
}

TEST_CASE("prepare from option texts: each parsed by its row and given, as the flags' scenario would be") {
  const std::string kobuki = kData + "robots/kobuki.urdf";
  // The same options as a Scenario with its given set (wmr_sim's path) and as texts (Python's).
  Scenario s;
  s.robot_file = kobuki;
  s.set_gain("gain-k", 9);
  s.trajectory = TrajectoryKind::Line;
  const Result<tools::Prepared> a = tools::prepare(s, given_of({"robot", "gain-k", "traj"}));
  const Result<tools::Prepared> b =
      tools::prepare(std::vector<tools::OptionText>{{"robot", {kobuki}}, {"gain-k", {"9"}}, {"traj", {"line"}}});
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(b.value().scenario.gain("gain-k", 0) == 9);  // given: the fit and the controller's defaults leave it
  CHECK(b.value().fit == a.value().fit);
  CHECK(!b.value().fit.empty());  // the Kobuki is fitted
  CHECK(options::validate(b.value().scenario).ok());
  for (const options::Option& o : options::table())
    CHECK(options::format(o, o.get(a.value().scenario)) == options::format(o, o.get(b.value().scenario)));
  // Refusals name the option.
  const auto refused = [](std::vector<tools::OptionText> t) {
    const Result<tools::Prepared> r = tools::prepare(t);
    REQUIRE_FALSE(r.ok());
    return r.error().message();
  };
  CHECK(refused({{"no-such", {"1"}}}) == "unknown option 'no-such'");
  CHECK(contains(refused({{"gain-k", {"banana"}}}), "--gain-k: "));
  CHECK(contains(refused({{"dt", {"-1"}}}), "--dt"));
}

TEST_CASE("the default robot of a front end's code: beside the object that holds it, else beside the executable") {
  const Result<std::string> exe = tools::default_robot_file();
  const Result<std::string> none = tools::default_robot_file_for(nullptr);
  REQUIRE(exe.ok());
  REQUIRE(none.ok());
  CHECK(none.value() == exe.value());
  static const char here = 0;  // an address in this test program
  const Result<std::string> mine = tools::default_robot_file_for(&here);
  REQUIRE(mine.ok());
  CHECK(mine.value().size() > std::string("/wmr.urdf").size());
  CHECK(mine.value().substr(mine.value().size() - 9) == "/wmr.urdf");
  // The build tree has the install tree's layout: the file is there, and it is Table 1's robot.
  tools::FrontEnd fe;
  fe.code = &here;
  const Result<tools::Prepared> p = tools::prepare(Scenario{}, FitInputs{}, fe);
  REQUIRE(p.ok());
  CHECK(p.value().robot.file == mine.value());
}
