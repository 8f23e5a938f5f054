// The MuJoCo plant (src/wmr/mujoco, docs/MUJOCO.md): the MJCF read back from
// the compiled model, the measurement mapping, the high-friction agreement
// with the analytic plant (slip off), the low-friction patch, copies.
#include <mujoco/mujoco.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "skid_spin.hpp"
#include "wmr/closed_loop.hpp"
#include "wmr/friction_plant.hpp"
#include "wmr/feedback_linearization.hpp"
#include "wmr/mujoco/mujoco_api.hpp"
#include "wmr/mujoco/mujoco_plant.hpp"
#include "wmr/simulator.hpp"

using wmr::ControlVector;
using wmr::mujoco::MujocoPlant;

namespace {

MujocoPlant::Config high_friction() {
  MujocoPlant::Config c;
  c.world.floor_friction = 3;  // no patch
  return c;
}

/// The plant of `c` (from rest at the origin), REQUIRE'd to compile.
MujocoPlant made(const MujocoPlant::Config& c, const wmr::StateVector<double>& x0 = wmr::StateVector<double>::Zero()) {
  wmr::Result<MujocoPlant> p = MujocoPlant::create(c, x0);
  INFO(p.error().message());
  REQUIRE(p.ok());
  return std::move(p).value();
}

ControlVector<double> open_loop_torque(double t) {
  return ControlVector<double>(1.0 + 0.5 * std::sin(t), 0.8 + 0.3 * std::cos(0.7 * t));
}

}  // namespace

TEST_CASE("the compiled model has the parameters' masses, inertias, radius and separation") {
  MujocoPlant::Config c = high_friction();
  c.world.robot.m_G = 7.5;
  c.world.robot.I_G = 2.5;
  c.world.robot.a = 0.12;
  const MujocoPlant plant = made(c);
  const mjModel* m = plant.model();
  const wmr::RobotParameters<double>& p = c.world.robot;
  const int platform = mj_name2id(m, mjOBJ_BODY, "platform");
  const int wR = mj_name2id(m, mjOBJ_BODY, "wheel_R"), wL = mj_name2id(m, mjOBJ_BODY, "wheel_L");
  REQUIRE(platform > 0);
  REQUIRE(wR > 0);
  REQUIRE(wL > 0);
  CHECK(m->body_mass[platform] == Approx(p.m_G).epsilon(1e-12));
  CHECK(m->body_inertia[3 * platform + 2] == Approx(p.I_G).epsilon(1e-12));  // yaw about G
  CHECK(m->body_ipos[3 * platform + 0] == Approx(p.a).epsilon(1e-12));       // G ahead of M
  for (int w : {wR, wL}) {
    CHECK(m->body_mass[w] == Approx(p.m_W).epsilon(1e-12));
    CHECK(m->body_inertia[3 * w + 1] == Approx(p.I_W).epsilon(1e-12));  // about the axle
    CHECK(m->body_inertia[3 * w + 2] == Approx(p.I_D).epsilon(1e-12));  // about a diameter, vertical
  }
  CHECK(m->body_pos[3 * wR + 1] == Approx(-p.b));
  CHECK(m->body_pos[3 * wL + 1] == Approx(p.b));
  const int g = mj_name2id(m, mjOBJ_GEOM, "wheel_R");
  CHECK(m->geom_size[3 * g] == Approx(p.r));
  CHECK(m->nu == 2);
  CHECK(mj_name2id(m, mjOBJ_GEOM, "patch") < 0);  // no patch asked for
}

TEST_CASE("the measurement is MuJoCo's state: pose, pose rate and wheel rates") {
  MujocoPlant plant = made(high_friction());
  for (int k = 0; k < 1500; ++k) plant.advance(open_loop_torque(plant.time()));
  const mjData* d = plant.data();
  const mjModel* m = plant.model();
  const wmr::Measurement<double> me = plant.measure();
  CHECK(me.pose[0] == d->qpos[0]);
  CHECK(me.pose[1] == d->qpos[1]);
  CHECK(std::cos(me.pose[2]) == Approx(1 - 2 * (d->qpos[5] * d->qpos[5] + d->qpos[6] * d->qpos[6])).margin(1e-9));
  CHECK(me.pose_rate[0] == d->qvel[0]);
  CHECK(me.pose_rate[1] == d->qvel[1]);
  CHECK(me.pose_rate[2] == Approx(d->qvel[5]).margin(1e-6));  // planar: body z is world z
  const int jR = mj_name2id(m, mjOBJ_JOINT, "wheel_R"), jL = mj_name2id(m, mjOBJ_JOINT, "wheel_L");
  CHECK(me.wheel_rates[0] == d->qvel[m->jnt_dofadr[jR]]);
  CHECK(me.wheel_rates[1] == d->qvel[m->jnt_dofadr[jL]]);
  CHECK(plant.state()[wmr::state::kTheta] == me.pose[2]);
  CHECK(plant.steps() == 1500);
  CHECK(plant.time() == Approx(1.5));
  CHECK(plant.substeps() == 5);
}

TEST_CASE(
    "high friction, no disturbance: MuJoCo and the analytic plant (slip off) agree open loop within 1% over 5 s") {
  MujocoPlant mj = made(high_friction());
  wmr::SlippingSimulator<double> paper;  // Table 1, no slip, no disturbance
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const ControlVector<double> tau = open_loop_torque(k * 1e-3);
    mj.advance(tau);
    paper.advance(tau);
    const auto& a = paper.state();
    const auto& b = mj.state();
    const double travelled = std::hypot(a[0], a[1]);
    if (travelled > 0.5) worst = std::max(worst, std::hypot(a[0] - b[0], a[1] - b[1]) / travelled);
    CHECK(std::fabs(a[2] - b[2]) < 0.01);  // rad
  }
  INFO("worst position difference / distance " << worst);
  CHECK(worst < 0.01);                                       // measured 0.50% (docs/MUJOCO.md)
  CHECK(std::fabs(mj.state()[wmr::state::kGammaR]) < 0.01);  // m: the wheels hardly slip
}

TEST_CASE("the low-friction patch: a torque the floor carries spins the wheels only on the band") {
  MujocoPlant::Config c;
  c.world.floor_friction = 0.8;
  c.world.patch_friction = 0.05;
  c.world.patch_x0 = 1.0;
  c.world.patch_x1 = 1.6;
  MujocoPlant plant = made(c);
  double before = 0, inside = 0;
  while (plant.state()[0] < 1.5 && plant.time() < 10) {
    plant.advance(ControlVector<double>(2, 2));
    const double x = plant.state()[0];  // the wheels' x (the axle)
    const double slip = std::max(std::fabs(plant.slip_rate()[0]), std::fabs(plant.slip_rate()[1]));
    if (x < 0.95 && plant.time() > 0.05) before = std::max(before, slip);
    if (x > 1.1) inside = std::max(inside, slip);
  }
  INFO("max slip speed before the band " << before << " m/s, on it " << inside << " m/s");
  CHECK(plant.state()[0] >= 1.5);
  CHECK(before < 0.05);  // measured 0.037 m/s: a jolt as the caster climbs the 1 mm band (0.0015 elsewhere)
  CHECK(inside > 0.2);   // measured 0.73 m/s
}

TEST_CASE("copies are independent and deterministic, and the closed loop stores the plant") {
  MujocoPlant a = made(high_friction());
  for (int k = 0; k < 200; ++k) a.advance(open_loop_torque(k * 1e-3));
  MujocoPlant b = a;  // mj_copyData
  for (int k = 0; k < 300; ++k) {
    a.advance(open_loop_torque(k * 1e-3));
    b.advance(open_loop_torque(k * 1e-3));
  }
  CHECK(a.state() == b.state());
  MujocoPlant moved = std::move(b);
  CHECK(moved.state() == a.state());
  a.reset();
  CHECK(a.steps() == 0);
  CHECK(a.state().isZero());

  using Fl = wmr::FeedbackLinearization<double>;
  const Fl fl(wmr::FeedbackLinearizationConfig<double>::from_robot(wmr::RobotParameters<double>::table1(), 0.5, 0.8));
  const auto traj = wmr::Trajectory<double>::of(wmr::TrajectoryKind::Circle, {});
  wmr::ClosedLoop<double, Fl, MujocoPlant> l1(made(high_friction()), fl, traj), l2 = l1;
  for (int k = 0; k < 500; ++k) {
    l1.step();
    l2.step();
  }
  CHECK(l1.state() == l2.state());
}

TEST_CASE("a world that does not compile is refused with MuJoCo's message") {
  MujocoPlant::Config c;
  c.world.robot.m_G = -1;  // MuJoCo refuses a negative mass
  const wmr::Result<MujocoPlant> p = MujocoPlant::create(c);
  REQUIRE_FALSE(p.ok());
  CHECK_THAT(p.error().message(), Catch::StartsWith("MuJoCo: the robot's model does not compile: "));
}

TEST_CASE("the casters: a frictionless ball at each of the robot's caster_front and caster_back that is not 0") {
  const auto caster = [](const mjModel* m, const char* name) { return mj_name2id(m, mjOBJ_GEOM, name); };
  SECTION("Table 1: one, 0.45 m ahead of M") {
    const MujocoPlant plant = made(high_friction());
    const mjModel* m = plant.model();
    const int f = caster(m, "caster_front");
    REQUIRE(f >= 0);
    CHECK(caster(m, "caster_back") < 0);
    CHECK(m->geom_pos[3 * f + 0] == 0.45);
    CHECK(m->geom_pos[3 * f + 1] == 0);
    CHECK(m->geom_pos[3 * f + 2] == Approx(wmr::mujoco::caster_radius(high_friction().world.robot) - 0.15));
    CHECK(m->geom_friction[3 * f] == 0);
    CHECK(m->geom_condim[f] == 1);
  }
  SECTION("two, ahead and behind (Kobuki-like), and one behind only (TurtleBot-like)") {
    struct Case {
      double a, front, back;
    };
    for (const Case& k : {Case{-0.01, 0.3, -0.25}, Case{-0.05, 0, -0.2}}) {
      MujocoPlant::Config c = high_friction();
      c.world.robot.a = k.a;
      c.world.robot.caster_front = k.front;
      c.world.robot.caster_back = k.back;
      const MujocoPlant plant = made(c);
      const mjModel* m = plant.model();
      const int f = caster(m, "caster_front"), b = caster(m, "caster_back");
      INFO("front " << k.front << ", back " << k.back);
      REQUIRE(b >= 0);
      CHECK(m->geom_pos[3 * b] == k.back);
      if (k.front != 0) {
        REQUIRE(f >= 0);
        CHECK(m->geom_pos[3 * f] == k.front);
      } else {
        CHECK(f < 0);
      }
    }
  }
  SECTION("the robot stands on them: 1 s at rest, the platform stays level") {
    MujocoPlant::Config c = high_friction();
    c.world.robot.a = -0.05;
    c.world.robot.caster_front = 0.3;
    c.world.robot.caster_back = -0.25;
    MujocoPlant plant = made(c);
    for (int k = 0; k < 1000; ++k) plant.advance(ControlVector<double>(0, 0));
    const mjData* d = plant.data();
    CHECK(std::fabs(d->qpos[2] - 0.15) < 1e-3);  // platform origin (M) still at wheel height
    CHECK(std::fabs(d->qpos[4]) < 1e-3);         // no roll (quaternion x)
    CHECK(std::fabs(d->qpos[5]) < 1e-3);         // no pitch (quaternion y)
  }
}

TEST_CASE("a robot whose centre of mass is not inside its support is refused before MuJoCo runs") {
  struct Case {
    double a, front, back;
  };
  for (const Case& k : {Case{0.2, 0.1, 0}, Case{0.2, 0, -0.3}, Case{-0.1, 0.45, 0}, Case{0, 0, 0}}) {
    MujocoPlant::Config c;
    c.world.robot.a = k.a;
    c.world.robot.caster_front = k.front;
    c.world.robot.caster_back = k.back;
    INFO("a " << k.a << ", front " << k.front << ", back " << k.back);
    REQUIRE_FALSE(c.world.robot.statically_stable());
    const wmr::Result<MujocoPlant> p = MujocoPlant::create(c);
    REQUIRE_FALSE(p.ok());
    CHECK_THAT(p.error().message(), Catch::Contains("not inside its support") && Catch::Contains("caster_front") &&
                                        Catch::Contains("caster_back"));
  }
}

TEST_CASE("normal loads at rest: the weight, split as the geometry says, the platform level") {
  MujocoPlant::Config c = high_friction();
  MujocoPlant plant = made(c);
  const wmr::RobotParameters<double>& p = c.world.robot;
  const double g = 9.81, W = (p.m_G + 2 * p.m_W) * g;
  for (int k = 0; k < 500; ++k) plant.advance(ControlVector<double>(0, 0));  // 0.5 s at rest: settled
  const wmr::Vector3<double> n = plant.normal_loads(ControlVector<double>(0, 0));
  INFO("loads " << n.transpose() << " N, weight " << W << " N");
  CHECK(n.sum() == Approx(W).epsilon(0.01));
  // Moments about the axle: the caster carries m_G g a / caster_front, the wheels the rest, equally.
  const double caster = p.m_G * g * p.a / p.caster_front;
  CHECK(n[2] == Approx(caster).epsilon(0.03));
  CHECK(n[0] == Approx(n[1]).epsilon(0.01));
  CHECK(n[0] == Approx((W - caster) / 2).epsilon(0.03));
  CHECK(std::fabs(plant.pitch()) < 1e-3);
  // The loop logs them: ClosedLoop records the plant's loads (has_normal_loads_v).
  static_assert(wmr::has_normal_loads_v<MujocoPlant>, "the MuJoCo plant reports normal loads");
  // Two casters (Kobuki-like): both carry, the sum is still the weight.
  MujocoPlant::Config c2 = high_friction();
  c2.world.robot.a = -0.05;
  c2.world.robot.caster_front = 0.3;
  c2.world.robot.caster_back = -0.25;
  MujocoPlant two = made(c2);
  for (int k = 0; k < 500; ++k) two.advance(ControlVector<double>(0, 0));
  const wmr::Vector3<double> n2 = two.normal_loads(ControlVector<double>(0, 0));
  INFO("two casters: loads " << n2.transpose() << " N");
  CHECK(n2.sum() == Approx(W).epsilon(0.01));
  CHECK(n2[2] > 0.05 * W);
}

TEST_CASE("a big positive torque sum pitches the platform nose-up and unloads the caster") {
  // 40 N m per wheel (80 N m > m_G g a = 19.6 N m) open loop for 0.3 s on Table 1: the wheels' reaction
  // lifts the nose; pitch() > 0 is nose-up. The opposite torque noses the platform over onto the caster
  // ahead (pitch < 0, the wheels lifting) and presses the caster.
  MujocoPlant up = made(high_friction());
  double peak = 0, least_caster = 1e9;
  for (int k = 0; k < 300; ++k) {
    up.advance(ControlVector<double>(40, 40));
    peak = std::max(peak, up.pitch());
    least_caster = std::min(least_caster, up.normal_loads(ControlVector<double>(40, 40))[2]);
  }
  INFO("peak pitch " << peak << " rad, least caster load " << least_caster << " N");
  CHECK(peak > 0.1);           // nose-up, clearly
  CHECK(least_caster < 1e-6);  // the caster left the floor
  MujocoPlant down = made(high_friction());
  double least = 0, caster_max = 0;
  for (int k = 0; k < 300; ++k) {
    down.advance(ControlVector<double>(-40, -40));
    least = std::min(least, down.pitch());
    caster_max = std::max(caster_max, down.normal_loads(ControlVector<double>(0, 0))[2]);
  }
  INFO("reverse: least pitch " << least << " rad, caster max " << caster_max << " N");
  CHECK(least < -0.1);  // nose-down: the platform pivots on the caster, the wheels lift
  const wmr::RobotParameters<double> p = wmr::RobotParameters<double>::table1();
  CHECK(caster_max > 1.5 * p.m_G * 9.81 * p.a / p.caster_front);  // pressed harder than at rest
}

TEST_CASE("skid steer: MuJoCo's spin in place agrees with the friction plant's ICR model within the measured bound") {
  // Four wheels at x = +-0.25, y = +-0.3 (chi = 1 + (0.25/0.3)^2), mu 0.8, G on M.
  const wmr::RobotParameters<double> p = wmr::test::four_wheels(0.25, 0.3);
  MujocoPlant::Config c;
  c.world.robot = p;
  c.world.floor_friction = 0.8;
  MujocoPlant mj = made(c);
  wmr::FrictionPlantConfig<double> fc;
  fc.robot = p;
  fc.floor.floor_friction = 0.8;
  wmr::FrictionPlant<double> fr(fc);
  const wmr::test::SpinResult a = wmr::test::spin_in_place(mj, 4.0, 4, 50);
  const wmr::test::SpinResult b = wmr::test::spin_in_place(fr, 4.0, 4, 50);
  INFO("wheels " << a.wheel_rate_R << " " << a.wheel_rate_L << " / " << b.wheel_rate_R << " " << b.wheel_rate_L);
  INFO("MuJoCo yaw " << a.yaw_rate << " rad/s, torque " << a.torque_R << " / " << a.torque_L << " N m, skid " << a.skid
                     << "; friction plant " << b.yaw_rate << ", " << b.torque_R << " / " << b.torque_L << ", "
                     << b.skid);
  // Measured here (MuJoCo 2.2.2, elliptic cones, 0.2 ms steps): the side
  // torques 2-3 % below the model's, the yaw rate 15 % below (MuJoCo's
  // effective chi 2.0 against the Coulomb spin's 1.69), the skid 11 % below;
  // the bounds below hold those with a margin (docs/MODEL.md 17). With gain 20 instead of 50
  // MuJoCo's yaw rate is 26 % and its skid 22 % below the model's: outside these bounds.
  CHECK(a.torque_R == Approx(b.torque_R).epsilon(0.06));
  CHECK(a.torque_L == Approx(b.torque_L).epsilon(0.06));
  CHECK(a.yaw_rate == Approx(b.yaw_rate).epsilon(0.2));
  CHECK(a.skid == Approx(b.skid).epsilon(0.15));
  CHECK(a.yaw_rate > 0.5);  // it spins: the torque overcomes the skid
}

TEST_CASE("MuJoCo is opened on first use: the library's own functions, or an error naming each file tried") {
  using wmr::mujoco::open_mujoco;
  const std::vector<std::string> files = wmr::mujoco::mujoco_library_files();
  REQUIRE(!files.empty());
  CHECK(files.front().find("libmujoco.so") != std::string::npos);  // the soname first
  // This test links MuJoCo itself: the functions bound are the very ones it links.
  const wmr::Result<wmr::mujoco::MujocoApi> a = open_mujoco({"/nonexistent/libmujoco.so.0", files.front()});
  REQUIRE(a.ok());
  CHECK(a.value().version() == mjVERSION_HEADER);
  CHECK(a.value().step == &::mj_step);
  CHECK(a.value().contactForce == &::mj_contactForce);
  CHECK(a.value().rotVecQuat == &::mju_rotVecQuat);
  const wmr::Result<const wmr::mujoco::MujocoApi*> once = wmr::mujoco::mujoco_api();
  REQUIRE(once.ok());
  CHECK(once.value() == wmr::mujoco::mujoco_api().value());
  CHECK(once.value()->loadXML == &::mj_loadXML);

  const wmr::Result<wmr::mujoco::MujocoApi> none = open_mujoco({"/nonexistent/libmujoco.so.0"});
  REQUIRE(!none.ok());
  CHECK(none.error().message().find("could not be loaded") != std::string::npos);
  CHECK(none.error().message().find("/nonexistent/libmujoco.so.0") != std::string::npos);
  // A library that opens but is not MuJoCo: the first missing function named, each file tried listed.
  const wmr::Result<wmr::mujoco::MujocoApi> libm = open_mujoco({"/nonexistent/a.so", "libm.so.6"});
  REQUIRE(!libm.ok());
  CHECK(libm.error().message().find("libm.so.6 has no mj_version") != std::string::npos);
  CHECK(libm.error().message().find("/nonexistent/a.so") != std::string::npos);
  CHECK(!open_mujoco({}).ok());
  CHECK(!open_mujoco({""}).ok());
}
