// Tests of the URDF loader (src/wmr/urdf/loader.hpp, docs/URDF.md).
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "sim_helpers.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <initializer_list>
#include <string>
#include <vector>

#include "wmr/urdf/loader.hpp"

#ifndef WMR_DATA_DIR
#error "WMR_DATA_DIR (absolute path of data/, with a trailing slash) must be defined"
#endif
#ifndef WMR_TEST_DATA_DIR
#error "WMR_TEST_DATA_DIR (absolute path of tests/data/, with a trailing slash) must be defined"
#endif

namespace {

using wmr::urdf::load_urdf_file;
using wmr::urdf::load_urdf_string;
using wmr::urdf::UrdfLoadOptions;
using wmr::urdf::UrdfRobot;
using UrdfLoadResult = wmr::Result<UrdfRobot>;

const std::string kPi2 = "1.5707963267948966";

// ------------------------------------------------------------ URDF builder

struct WheelSpec {
  std::string joint, link;
  std::string xyz;            // joint origin in the parent frame
  std::string rpy = "0 0 0";  // joint origin rotation
  std::string axis = "0 1 0";
  std::string type = "continuous";
  std::string parent = "base_link";
  std::string mass = "2";
  std::string inertia = R"(ixx="0.05" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.05")";
  std::string radius = "0.15";
  std::string collision_rpy = kPi2 + " 0 0";  // URDF cylinders lie along z
  bool collision = true;
};

WheelSpec right_wheel() {
  WheelSpec w;
  w.joint = "right_wheel_joint";
  w.link = "right_wheel";
  w.xyz = "0 -0.3 0";
  return w;
}

WheelSpec left_wheel() {
  WheelSpec w;
  w.joint = "left_wheel_joint";
  w.link = "left_wheel";
  w.xyz = "0 0.3 0";
  return w;
}

struct RobotSpec {
  std::string mass = "10";
  std::string com = "0.2 0 0";
  std::string inertia = R"(ixx="1.2" ixy="0" ixz="0" iyy="2.9" iyz="0" izz="4")";
  std::vector<WheelSpec> wheels{right_wheel(), left_wheel()};
  // data/wmr.urdf's massless ball caster 0.45 m ahead (docs/URDF.md "Casters"):
  // without one the loader warns that it assumed one.
  std::string caster =
      R"(  <link name="caster_link"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="caster_joint" type="fixed"><parent link="base_link"/><child link="caster_link"/>
    <origin xyz="0.45 0 -0.1"/></joint>
)";
  std::string extra;  // more XML inside <robot>
};

std::string wheel_xml(const WheelSpec& w) {
  std::string s = "  <link name=\"" + w.link + "\">\n";
  if (!w.mass.empty())
    s += "    <inertial><origin xyz=\"0 0 0\"/><mass value=\"" + w.mass + "\"/><inertia " + w.inertia +
         "/></inertial>\n";
  if (w.collision)
    s += "    <collision><origin xyz=\"0 0 0\" rpy=\"" + w.collision_rpy + "\"/><geometry><cylinder radius=\"" +
         w.radius + "\" length=\"0.05\"/></geometry></collision>\n";
  s += "  </link>\n";
  s += "  <joint name=\"" + w.joint + "\" type=\"" + w.type + "\">\n    <parent link=\"" + w.parent +
       "\"/>\n    <child link=\"" + w.link + "\"/>\n    <origin xyz=\"" + w.xyz + "\" rpy=\"" + w.rpy +
       "\"/>\n    <axis xyz=\"" + w.axis + "\"/>\n";
  if (w.type == "revolute") s += "    <limit lower=\"-1e9\" upper=\"1e9\" effort=\"10\" velocity=\"10\"/>\n";
  s += "  </joint>\n";
  return s;
}

std::string urdf(const RobotSpec& r) {
  std::string s = "<?xml version=\"1.0\"?>\n<robot name=\"test_robot\">\n  <link name=\"base_link\">\n";
  if (!r.mass.empty())
    s += "    <inertial><origin xyz=\"" + r.com + "\"/><mass value=\"" + r.mass + "\"/><inertia " + r.inertia +
         "/></inertial>\n";
  s += "  </link>\n";
  for (const WheelSpec& w : r.wheels) s += wheel_xml(w);
  s += r.caster;
  s += r.extra;
  s += "</robot>\n";
  return s;
}

// A fixed child link of base_link with an inertial.
std::string fixed_link(const std::string& name, const std::string& xyz, const std::string& rpy, const std::string& mass,
                       const std::string& inertia, const std::string& inertial_xyz = "0 0 0") {
  return "  <link name=\"" + name + "\"><inertial><origin xyz=\"" + inertial_xyz + "\"/><mass value=\"" + mass +
         "\"/><inertia " + inertia + "/></inertial></link>\n  <joint name=\"" + name +
         "_joint\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"" + name + "\"/><origin xyz=\"" + xyz +
         "\" rpy=\"" + rpy + "\"/></joint>\n";
}

// ------------------------------------------------------------ helpers

UrdfLoadResult load(const RobotSpec& spec) { return load_urdf_string(urdf(spec), "robot.urdf"); }

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

bool any_contains(const std::vector<std::string>& v, const std::string& what) {
  for (const auto& s : v)
    if (contains(s, what)) return true;
  return false;
}

// ok == false, a single line starting with "<source>: ", and every keyword in it.
void require_error(const UrdfLoadResult& r, const std::string& source, std::initializer_list<const char*> keywords) {
  INFO("error: " << r.error().message());
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message().rfind(source + ": ", 0) == 0);
  CHECK_FALSE(contains(r.error().message(), "\n"));
  for (const char* k : keywords) {
    INFO("keyword: " << k);
    CHECK(contains(r.error().message(), k));
  }
}

void require_error(const RobotSpec& spec, std::initializer_list<const char*> keywords) {
  require_error(load(spec), "robot.urdf", keywords);
}

void require_error_xml(const std::string& xml, std::initializer_list<const char*> keywords) {
  require_error(load_urdf_string(xml, "robot.urdf"), "robot.urdf", keywords);
}

constexpr double kTol = 1e-12;

void check_table1(const wmr::RobotParameters<double>& p) {
  const auto t = wmr::RobotParameters<double>::table1();
  CHECK(std::abs(p.m_G - t.m_G) <= kTol);
  CHECK(std::abs(p.I_G - t.I_G) <= kTol);
  CHECK(std::abs(p.a - t.a) <= kTol);
  CHECK(std::abs(p.m_W - t.m_W) <= kTol);
  CHECK(std::abs(p.I_W - t.I_W) <= kTol);
  CHECK(std::abs(p.I_D - t.I_D) <= kTol);
  CHECK(std::abs(p.b - t.b) <= kTol);
  CHECK(std::abs(p.r - t.r) <= kTol);
}

// Warnings other than the expected I_W > m_W r^2 one of Table 1.
std::vector<std::string> other_warnings(const std::vector<std::string>& warnings) {
  std::vector<std::string> out;
  for (const auto& w : warnings)
    if (!contains(w, "I_W = 0.1 kg m^2 exceeds m_W r^2")) out.push_back(w);
  return out;
}

}  // namespace

// ============================================================ valid robots

TEST_CASE("data/wmr.urdf gives Table 1", "[urdf]") {
  const UrdfLoadResult r = load_urdf_file(WMR_DATA_DIR "wmr.urdf");
  INFO(r.error().message());
  REQUIRE(r.ok());
  CHECK(r.error().message().empty());
  check_table1(r.value().params);
  CHECK(r.value().params.valid());
  CHECK(r.value().right_wheel_joints == std::vector<std::string>{"right_wheel_joint"});
  CHECK(r.value().left_wheel_joints == std::vector<std::string>{"left_wheel_joint"});
  // The only warning: Table 1's I_W exceeds m_W r^2.
  REQUIRE(r.value().warnings.size() == 1);
  const std::string& w = r.value().warnings[0];
  CHECK(contains(w, "I_W = 0.1 kg m^2 exceeds m_W r^2 = 0.045 kg m^2"));
  CHECK(contains(w, "impossible for a real wheel"));
  CHECK(contains(w, "Table 1"));
  CHECK(w.rfind(WMR_DATA_DIR "wmr.urdf: ", 0) == 0);  // names the file
}

TEST_CASE("the I_W > m_W r^2 warning names Table 1 only for Table 1's robot", "[urdf]") {
  RobotSpec spec;
  spec.mass = "12";  // Table 1's wheels on another platform
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  REQUIRE(r.value().warnings.size() == 1);
  const std::string& w = r.value().warnings[0];
  INFO(w);
  CHECK(w.rfind("robot.urdf: ", 0) == 0);
  CHECK(contains(w, "I_W = 0.1 kg m^2 exceeds m_W r^2 = 0.045 kg m^2"));
  CHECK(contains(w, "m_W = 2 kg, r = 0.15 m"));
  CHECK_FALSE(contains(w, "Table 1"));
  CHECK_FALSE(contains(w, "paper"));
}

TEST_CASE("the generated Table-1 robot matches the data file", "[urdf]") {
  const UrdfLoadResult r = load(RobotSpec{});
  INFO(r.error().message());
  REQUIRE(r.ok());
  check_table1(r.value().params);
  CHECK(other_warnings(r.value().warnings).empty());
}

TEST_CASE("a realistic wheel (I_W < m_W r^2) gives no warning", "[urdf]") {
  RobotSpec spec;
  for (auto& w : spec.wheels) w.inertia = R"(ixx="0.012" ixy="0" ixz="0" iyy="0.0225" iyz="0" izz="0.012")";
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  CHECK(r.value().warnings.empty());
  CHECK(std::abs(r.value().params.I_W - 0.0225) <= kTol);
  CHECK(std::abs(r.value().params.I_D - 0.012) <= kTol);
}

TEST_CASE("moving the platform centre of mass changes a only", "[urdf]") {
  RobotSpec spec;
  spec.com = "0.35 0 0.1";  // forward and up: a = 0.35, I_G about G unchanged
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  CHECK(std::abs(r.value().params.a - 0.35) <= kTol);
  CHECK(std::abs(r.value().params.m_G - 10) <= kTol);
  CHECK(std::abs(r.value().params.I_G - 4) <= kTol);
  CHECK(other_warnings(r.value().warnings).empty());

  SECTION("a centre of mass behind the axle gives a negative a") {
    spec.com = "-0.1 0 0";
    const UrdfLoadResult rb = load(spec);
    REQUIRE(rb.ok());
    CHECK(std::abs(rb.value().params.a + 0.1) <= kTol);
  }
  SECTION("a lateral offset gives a warning") {
    spec.com = "0.2 0.05 0";
    const UrdfLoadResult rl = load(spec);
    REQUIRE(rl.ok());
    CHECK(std::abs(rl.value().params.a - 0.2) <= kTol);
    CHECK(std::abs(rl.value().params.I_G - 4) <= kTol);
    CHECK(any_contains(rl.value().warnings, "to the side of the axle midpoint"));
  }
}

TEST_CASE("an extra fixed child link with mass is lumped into the platform", "[urdf]") {
  // A 2 kg battery 0.1 m behind M (and 0.05 m up), its frame rolled by 90 deg:
  // its link-frame iyy becomes the base-frame izz. Its inertial origin is
  // 0.02 m along the link y axis, which the roll turns into base z (no
  // effect on a or I_G; it would if the rotation were ignored).
  RobotSpec spec;
  spec.extra = fixed_link("battery", "-0.1 0 0.05", kPi2 + " 0 0", "2",
                          R"(ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.02")", "0 0.02 0");
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  const auto& p = r.value().params;
  // m_G = 10 + 2; G_x = (10 * 0.2 + 2 * -0.1) / 12 = 0.15.
  CHECK(std::abs(p.m_G - 12) <= kTol);
  CHECK(std::abs(p.a - 0.15) <= kTol);
  // I_G = 4 + 10 * 0.05^2 + 0.03 + 2 * 0.25^2 = 4.18.
  CHECK(std::abs(p.I_G - 4.18) <= kTol);
  // The wheels are untouched.
  CHECK(std::abs(p.m_W - 2) <= kTol);
  CHECK(std::abs(p.I_W - 0.1) <= kTol);
  CHECK(std::abs(p.I_D - 0.05) <= kTol);
  CHECK(other_warnings(r.value().warnings).empty());
}

TEST_CASE("a swivel caster (with a lateral-axis caster wheel) belongs to the platform", "[urdf]") {
  RobotSpec spec;
  spec.caster.clear();  // the swivel is the only caster
  spec.extra = R"(
  <link name="caster_swivel"><inertial><origin xyz="0 0 0"/><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.002"/></inertial></link>
  <joint name="caster_swivel_joint" type="continuous"><parent link="base_link"/><child link="caster_swivel"/>
    <origin xyz="0.45 0 -0.05"/><axis xyz="0 0 1"/></joint>
  <link name="caster_wheel"><inertial><origin xyz="0 0 0"/><mass value="0.5"/>
    <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0003"/></inertial>
    <collision><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision></link>
  <joint name="caster_wheel_joint" type="continuous"><parent link="caster_swivel"/><child link="caster_wheel"/>
    <origin xyz="-0.03 0 -0.05"/><axis xyz="0 1 0"/></joint>
)";
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  CHECK(r.value().right_wheel_joints == std::vector<std::string>{"right_wheel_joint"});
  CHECK(r.value().left_wheel_joints == std::vector<std::string>{"left_wheel_joint"});
  const auto& p = r.value().params;
  const double m = 11;
  const double gx = (10 * 0.2 + 0.5 * 0.45 + 0.5 * 0.42) / m;
  const double ig = 4 + 10 * (0.2 - gx) * (0.2 - gx) + 0.002 + 0.5 * (0.45 - gx) * (0.45 - gx) + 0.0003 +
                    0.5 * (0.42 - gx) * (0.42 - gx);
  CHECK(std::abs(p.m_G - m) <= kTol);
  CHECK(std::abs(p.a - gx) <= kTol);
  CHECK(std::abs(p.I_G - ig) <= kTol);
  CHECK(std::abs(p.r - 0.15) <= kTol);
  // Its ground contact is its wheel's (the trailing wheel at 0.45 - 0.03), not the swivel axis.
  CHECK(std::abs(p.caster_front - 0.42) <= kTol);
  CHECK(p.caster_back == 0);
  CHECK(other_warnings(r.value().warnings).empty());
}

TEST_CASE("rotated wheel frames (axis 0 0 1 turned lateral by the joint origin) are found", "[urdf]") {
  // TurtleBot-style: the joint origin rolls the wheel frame by -90 deg so its
  // z axis (the joint axis, and the cylinder's axis) points to +y. In the
  // wheel frame the axle is z (izz = I_W) and the base vertical is -y (iyy = I_D).
  RobotSpec spec;
  spec.wheels.clear();
  for (const char* side : {"a", "b"}) {
    WheelSpec w;
    w.joint = std::string("wheel_") + side + "_joint";
    w.link = std::string("wheel_") + side;
    w.xyz = side[0] == 'a' ? "0 0.3 0" : "0 -0.3 0";  // wheel_a is the left one
    w.rpy = "-" + kPi2 + " 0 0";
    w.axis = "0 0 1";
    w.collision_rpy = "0 0 0";
    w.inertia = R"(ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.1")";
    spec.wheels.push_back(w);
  }
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  check_table1(r.value().params);
  CHECK(r.value().left_wheel_joints == std::vector<std::string>{"wheel_a_joint"});
  CHECK(r.value().right_wheel_joints == std::vector<std::string>{"wheel_b_joint"});
  CHECK(other_warnings(r.value().warnings).empty());

  SECTION("I_D is the inertia about the base vertical, not about the wheel's own z") {
    for (auto& w : spec.wheels) w.inertia = R"(ixx="0.04" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.1")";
    const UrdfLoadResult r2 = load(spec);
    REQUIRE(r2.ok());
    CHECK(std::abs(r2.value().params.I_W - 0.1) <= kTol);
    CHECK(std::abs(r2.value().params.I_D - 0.06) <= kTol);
    CHECK(any_contains(r2.value().warnings, "not rotationally symmetric"));
  }
}

TEST_CASE("revolute wheel joints, the left wheel listed first", "[urdf]") {
  RobotSpec spec;
  spec.wheels = {left_wheel(), right_wheel()};
  for (auto& w : spec.wheels) w.type = "revolute";
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  check_table1(r.value().params);
  CHECK(r.value().right_wheel_joints == std::vector<std::string>{"right_wheel_joint"});
  CHECK(r.value().left_wheel_joints == std::vector<std::string>{"left_wheel_joint"});
}

TEST_CASE("links fixed to a wheel are folded into the wheel", "[urdf]") {
  // Rim 1.5 kg (no collision) + tyre 0.5 kg carrying the cylinder collision.
  RobotSpec spec;
  for (auto& w : spec.wheels) {
    w.mass = "1.5";
    w.inertia = R"(ixx="0.03" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03")";
    w.collision = false;
    spec.extra += "  <link name=\"" + w.link +
                  "_tyre\"><inertial><mass value=\"0.5\"/>"
                  "<inertia ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.04\" iyz=\"0\" izz=\"0.02\"/></inertial>"
                  "<collision><origin rpy=\"" +
                  kPi2 +
                  " 0 0\"/><geometry><cylinder radius=\"0.15\" length=\"0.05\"/>"
                  "</geometry></collision></link>\n  <joint name=\"" +
                  w.link +
                  "_tyre_joint\" type=\"fixed\">"
                  "<parent link=\"" +
                  w.link + "\"/><child link=\"" + w.link + "_tyre\"/></joint>\n";
  }
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  check_table1(r.value().params);
}

TEST_CASE("doubtful geometry gives warnings, not errors", "[urdf]") {
  RobotSpec spec;
  SECTION("wheels not coaxial") {
    spec.wheels[0].xyz = "0.01 -0.3 0";
    const UrdfLoadResult r = load(spec);
    REQUIRE(r.ok());
    CHECK(any_contains(r.value().warnings, "not coaxial"));
  }
  SECTION("base frame not centred between the wheels") {
    spec.wheels[0].xyz = "0 -0.2 0";
    spec.wheels[1].xyz = "0 0.4 0";
    spec.com = "0.2 0.1 0";
    const UrdfLoadResult r = load(spec);
    REQUIRE(r.ok());
    CHECK(std::abs(r.value().params.b - 0.3) <= kTol);
    CHECK(any_contains(r.value().warnings, "not at y = +-b"));
    CHECK_FALSE(any_contains(r.value().warnings, "to the side"));  // G is on the x axis through M
  }
  SECTION("a wheel axis pointing to -y") {
    spec.wheels[0].axis = "0 -1 0";
    const UrdfLoadResult r = load(spec);
    REQUIRE(r.ok());
    check_table1(r.value().params);
    CHECK(any_contains(r.value().warnings, "points to -y"));
  }
  SECTION("a cylinder not along the axle") {
    spec.wheels[1].collision_rpy = "0 0 0";
    const UrdfLoadResult r = load(spec);
    REQUIRE(r.ok());
    CHECK(std::abs(r.value().params.r - 0.15) <= kTol);
    CHECK(any_contains(r.value().warnings, "not aligned with the axle"));
  }
}

TEST_CASE("xacro mentioned only in comments is fine", "[urdf]") {
  RobotSpec spec;
  spec.extra = "  <!-- generated by xacro from robot.urdf.xacro: ${wheel_radius} <xacro:macro name=\"w\"/> -->\n";
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  check_table1(r.value().params);
}

// ============================================================ file-level errors

TEST_CASE("file-level errors", "[urdf][errors]") {
  SECTION("missing file") {
    const UrdfLoadResult r = load_urdf_file(WMR_TEST_DATA_DIR "urdf/does_not_exist.urdf");
    require_error(r, WMR_TEST_DATA_DIR "urdf/does_not_exist.urdf", {"does_not_exist.urdf", "not found"});
  }
  SECTION("a directory") {
    const UrdfLoadResult r = load_urdf_file(WMR_TEST_DATA_DIR "urdf");
    require_error(r, WMR_TEST_DATA_DIR "urdf", {"directory"});
  }
  SECTION("empty path") {
    const UrdfLoadResult r = load_urdf_file("");
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.error().message(), "no file name"));
  }
  SECTION("empty file") {
    const UrdfLoadResult r = load_urdf_file(WMR_TEST_DATA_DIR "urdf/empty.urdf");
    require_error(r, WMR_TEST_DATA_DIR "urdf/empty.urdf", {"empty.urdf", "empty"});
  }
  SECTION("white space only") { require_error_xml("  \n\t\n", {"empty"}); }
  SECTION("not XML") {
    const UrdfLoadResult r = load_urdf_file(WMR_TEST_DATA_DIR "urdf/not_xml.urdf");
    require_error(r, WMR_TEST_DATA_DIR "urdf/not_xml.urdf", {"not_xml.urdf", "not an XML file", "This is not"});
  }
  SECTION("truncated XML") {
    const UrdfLoadResult r = load_urdf_file(WMR_TEST_DATA_DIR "urdf/truncated.urdf");
    require_error(r, WMR_TEST_DATA_DIR "urdf/truncated.urdf", {"truncated.urdf", "malformed XML", "truncated"});
  }
  SECTION("malformed XML (mismatched tags)") {
    require_error_xml("<robot name=\"r\">\n  <link name=\"a\">\n  </joint>\n</robot>\n", {"malformed XML", "line 3"});
  }
  SECTION("a saved xacro file") {
    const UrdfLoadResult r = load_urdf_file(WMR_TEST_DATA_DIR "urdf/xacro.urdf");
    require_error(r, WMR_TEST_DATA_DIR "urdf/xacro.urdf",
                  {"xacro.urdf", "still contains xacro", "<xacro:property>", "line 4", "run xacro first"});
  }
  SECTION("one drive wheel (file)") {
    const UrdfLoadResult r = load_urdf_file(WMR_TEST_DATA_DIR "urdf/one_wheel.urdf");
    require_error(r, WMR_TEST_DATA_DIR "urdf/one_wheel.urdf", {"one_wheel.urdf", "only 1 drive wheel found"});
  }
  SECTION("not a URDF (an SDF file)") {
    require_error_xml("<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"><model name=\"m\"/></sdf>\n",
                      {"<sdf>", "expected <robot>"});
  }
  SECTION("string sources are named by source_name, \"<string>\" by default") {
    const UrdfLoadResult r = load_urdf_string("");
    require_error(r, "<string>", {"empty"});
  }
}

// TinyXML 2.6.2 steps over as many bytes as a UTF-8 lead byte announces, even
// past the end of the text (a heap over-read found by fuzz_urdf): the loader
// checks the encoding first. Each case must be refused with the position.
TEST_CASE("text that is not UTF-8 is refused before any XML parser sees it", "[urdf][errors]") {
  SECTION("a 3-byte lead byte as the last byte (the fuzzer's find)") {
    require_error_xml("<robot name=\"r\">\n<link name=\"base_link\xEC",
                      {"not valid UTF-8", "0xEC", "3-byte", "cuts short", "line 2, column 22", "byte offset 38"});
  }
  SECTION("a 4-byte character cut after two bytes") {
    require_error_xml("<robot name=\"\xF0\x9F", {"not valid UTF-8", "0xF0", "4-byte", "cuts short", "line 1"});
  }
  SECTION("a stray continuation byte (Latin-1 text)") {
    require_error_xml("<robot name=\"caf\xE9\"/>\n", {"not valid UTF-8", "0xE9", "malformed 3-byte"});
    require_error_xml("<robot name=\"\x80\"/>\n", {"not valid UTF-8", "0x80", "cannot start"});
  }
  SECTION("an overlong form, a surrogate, a code point above U+10FFFF") {
    require_error_xml("<robot name=\"\xC0\xBC\"/>", {"0xC0", "cannot start"});
    require_error_xml("<robot name=\"\xE0\x80\xBC\"/>", {"0xE0", "malformed 3-byte"});
    require_error_xml("<robot name=\"\xED\xA0\x80\"/>", {"0xED", "malformed 3-byte"});
    require_error_xml("<robot name=\"\xF4\x90\x80\x80\"/>", {"0xF4", "malformed 4-byte"});
    require_error_xml("<robot name=\"\xF8\x88\x80\x80\x80\"/>", {"0xF8", "cannot start"});
  }
  SECTION("a binary file's start is quoted as ASCII (bytes >= 0x80 as \\xNN, never raw)") {
    const UrdfLoadResult r = load_urdf_string("\x89PNG\r\n\x1a\n", "robot.urdf");
    require_error(r, "robot.urdf", {"not an XML file", "\\x89PNG"});
    for (char c : r.error().message()) CHECK(static_cast<unsigned char>(c) < 0x80);
  }
  SECTION("well-formed UTF-8 of every length loads (comments, names)") {
    RobotSpec spec;
    spec.extra = "  <!-- r\xC3\xA9glage \xE2\x86\x92 \xF0\x9F\xA4\x96 \xF4\x8F\xBF\xBF -->\n" +
                 fixed_link("capteur_\xC3\xA9\xE2\x82\xAC", "0 0 0", "0 0 0", "0.001",
                            R"(ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6")");
    const UrdfLoadResult r = load(spec);
    INFO(r.error().message());
    REQUIRE(r.ok());
  }
}

TEST_CASE("leftover xacro is refused", "[urdf][errors]") {
  SECTION("${wheel_radius}") {
    RobotSpec spec;
    spec.wheels[0].radius = "${wheel_radius}";
    require_error(spec, {"still contains xacro", "${wheel_radius}", "run xacro first"});
  }
  SECTION("$(find ...)") {
    RobotSpec spec;
    spec.extra =
        "  <link name=\"mesh_link\"><visual><geometry><mesh filename=\"$(find wmr)/meshes/base.stl\"/>"
        "</geometry></visual></link>\n";
    require_error(spec, {"still contains xacro", "$(find wmr)"});
  }
  SECTION("<xacro:macro>") {
    RobotSpec spec;
    spec.extra =
        "  <xacro:macro name=\"wheel\" params=\"side\">\n    <link name=\"${side}_wheel\"/>\n"
        "  </xacro:macro>\n";
    require_error(spec, {"still contains xacro", "<xacro:macro>"});
  }
  SECTION("an xacro: attribute") {
    RobotSpec spec;
    spec.extra = "  <link name=\"x\" xacro:if=\"true\"/>\n";
    require_error(spec, {"still contains xacro", "xacro:if attribute"});
  }
}

// ============================================================ robot-level errors

namespace {
/// A skid-steer robot of the test's kind: wheels_per_side wheels a side at
/// the x positions given (the sides mirrored at y = +-0.3), no caster.
RobotSpec skid_spec(const std::vector<std::string>& xs) {
  RobotSpec spec;
  spec.wheels.clear();
  spec.caster.clear();
  spec.com = "0 0 0";
  for (std::size_t j = 0; j < xs.size(); ++j)
    for (const char* side : {"right", "left"}) {
      WheelSpec w = side[0] == 'l' ? left_wheel() : right_wheel();
      const std::string tag = std::string(side) + "_" + std::to_string(j + 1);
      w.joint = tag + "_joint";
      w.link = tag + "_wheel";
      w.xyz = xs[j] + (side[0] == 'l' ? " 0.3 0" : " -0.3 0");
      spec.wheels.push_back(w);
    }
  return spec;
}
}  // namespace

TEST_CASE("drive wheel count", "[urdf][errors]") {
  SECTION("one wheel") {
    RobotSpec spec;
    spec.wheels.pop_back();
    require_error(spec, {"only 1 drive wheel found", "continuous/revolute", "lateral", "at least one on each side"});
  }
  SECTION("no wheel") {
    RobotSpec spec;
    spec.wheels.clear();
    require_error(spec, {"no drive wheel found", "at least one on each side"});
  }
  SECTION("a third wheel on the centre line: its side is ambiguous, the joint named") {
    RobotSpec spec;
    WheelSpec w = left_wheel();
    w.joint = "middle_wheel_joint";
    w.link = "middle_wheel";
    w.xyz = "0.3 0 0";
    spec.wheels.push_back(w);
    require_error(spec, {"middle_wheel_joint", "ambiguous", "centre line", "--left-wheels"});
  }
  SECTION("two wheels on one side, one on the other: refused with every joint named") {
    RobotSpec spec = skid_spec({"0.25", "-0.25"});
    spec.wheels.pop_back();  // the rear left wheel
    require_error(spec, {"different numbers of drive wheels", "'right_1_joint', 'right_2_joint'", "'left_1_joint'",
                         "--right-wheels"});
  }
  SECTION("five wheels a side: more than the model takes") {
    const RobotSpec spec = skid_spec({"0.4", "0.2", "0", "-0.2", "-0.4"});
    require_error(spec, {"5 drive wheels on each side", "at most 4"});
  }
  SECTION("sides that do not mirror each other") {
    RobotSpec spec = skid_spec({"0.25", "-0.25"});
    spec.wheels[0].xyz = "0.3 -0.3 0";  // the front right wheel 5 cm ahead of the front left
    require_error(spec, {"do not mirror", "right_1_joint", "left_1_joint"});
  }
}

TEST_CASE("skid-steer robots: drive wheels grouped by side, 2, 4 and 6 wheels, or named", "[urdf][skid]") {
  SECTION("two wheels: the differential drive, one wheel a side at x = 0") {
    const UrdfLoadResult r = load(RobotSpec{});
    REQUIRE(r.ok());
    CHECK(r.value().params.wheels_per_side == 1);
    CHECK(r.value().params.wheel_x[0] == 0);
    CHECK_FALSE(r.value().params.skid_steer());
  }
  SECTION("four wheels: two a side, front first, M at their centre, no caster") {
    RobotSpec spec = skid_spec({"0.35", "-0.15"});  // centre at x = 0.1: a = 0 - 0.1
    const UrdfLoadResult r = load(spec);
    INFO((r.ok() ? std::string("ok") : r.error().message()));
    REQUIRE(r.ok());
    const wmr::RobotParameters<double>& p = r.value().params;
    CHECK(p.wheels_per_side == 2);
    CHECK(p.wheel_x[0] == Approx(0.25));
    CHECK(p.wheel_x[1] == Approx(-0.25));
    CHECK(p.a == Approx(-0.1));
    CHECK(p.b == Approx(0.3));
    CHECK(p.caster_front == 0);
    CHECK(p.caster_back == 0);
    CHECK(p.m_W == Approx(2));
    CHECK(p.m_G == Approx(10));
    CHECK(r.value().right_wheel_joints == std::vector<std::string>{"right_1_joint", "right_2_joint"});
    CHECK(r.value().left_wheel_joints == std::vector<std::string>{"left_1_joint", "left_2_joint"});
    CHECK(p.valid());
    CHECK(p.statically_stable());
  }
  SECTION("six wheels: three a side, in the order front to back whatever the file's order") {
    RobotSpec spec = skid_spec({"-0.4", "0.4", "0"});
    const UrdfLoadResult r = load(spec);
    REQUIRE(r.ok());
    const wmr::RobotParameters<double>& p = r.value().params;
    CHECK(p.wheels_per_side == 3);
    CHECK(p.wheel_x[0] == Approx(0.4));
    CHECK(p.wheel_x[1] == Approx(0).margin(1e-15));
    CHECK(p.wheel_x[2] == Approx(-0.4));
    CHECK(r.value().right_wheel_joints == std::vector<std::string>{"right_2_joint", "right_3_joint", "right_1_joint"});
  }
  SECTION("named joints (--right-wheels / --left-wheels): only those drive") {
    RobotSpec spec = skid_spec({"0.25", "-0.25"});
    UrdfLoadOptions o;
    o.right_wheels = {"right_1_joint"};
    o.left_wheels = {"left_1_joint"};
    const UrdfLoadResult r = load_urdf_string(urdf(spec), "robot.urdf", o);
    INFO((r.ok() ? std::string("ok") : r.error().message()));
    // The rear wheels now count as platform: one wheel a side, 0.25 m ahead of the wheels' centre.
    REQUIRE(r.ok());
    CHECK(r.value().params.wheels_per_side == 1);
    CHECK(r.value().params.m_G == Approx(14));  // 10 kg + the two rear wheels
    CHECK(r.value().params.a == Approx(-(10 * 0.25 + 4 * 0.5) / 14));
    o.right_wheels = {"right_2_joint", "right_1_joint"};
    o.left_wheels = {"left_1_joint", "left_2_joint"};
    const UrdfLoadResult r4 = load_urdf_string(urdf(spec), "robot.urdf", o);
    REQUIRE(r4.ok());
    CHECK(r4.value().params.wheels_per_side == 2);
    CHECK(r4.value().right_wheel_joints == std::vector<std::string>{"right_1_joint", "right_2_joint"});
  }
  SECTION("named joints: a name not in the file, named twice, on both sides, one side only") {
    const std::string xml = urdf(skid_spec({"0.25", "-0.25"}));
    auto refused = [&](std::vector<std::string> right, std::vector<std::string> left,
                       std::initializer_list<const char*> keys) {
      UrdfLoadOptions o;
      o.right_wheels = std::move(right);
      o.left_wheels = std::move(left);
      const UrdfLoadResult r = load_urdf_string(xml, "robot.urdf", o);
      REQUIRE_FALSE(r.ok());
      for (const char* k : keys) {
        INFO(r.error().message() << " / " << k);
        CHECK(contains(r.error().message(), k));
      }
    };
    refused({"right_1_joint", "nope"}, {"left_1_joint", "left_2_joint"}, {"--right-wheels", "no joint 'nope'"});
    refused({"right_1_joint", "right_1_joint"}, {"left_1_joint"}, {"twice"});
    refused({"right_1_joint", "left_1_joint"}, {"left_1_joint"}, {"both --left-wheels and --right-wheels"});
    refused({"right_1_joint"}, {}, {"--left-wheels is missing"});
  }
  SECTION("a caster on a skid-steer robot is ignored, with a warning") {
    const UrdfLoadResult r = load_urdf_file(WMR_TEST_DATA_DIR "urdf/skid_steer_xacro_ns.urdf");
    REQUIRE(r.ok());
    CHECK(r.value().params.wheels_per_side == 2);
    CHECK(r.value().params.caster_front == 0);
    CHECK(any_contains(r.value().warnings, "caster 'caster_link' is ignored"));
  }
  SECTION("motors: a side's stall torque is its wheels' sum") {
    RobotSpec spec = skid_spec({"0.25", "-0.25"});
    for (WheelSpec& w : spec.wheels) w.type = "revolute";  // writes <limit effort="10" velocity="10">
    const UrdfLoadResult r = load(spec);
    REQUIRE(r.ok());
    REQUIRE(r.value().motor.stall_torque);
    CHECK(*r.value().motor.stall_torque == Approx(20));
    CHECK(*r.value().motor.no_load_speed == Approx(10));
  }
}

TEST_CASE("drive wheel count, axes", "[urdf][errors]") {
  SECTION("wheel axis not lateral") {
    RobotSpec spec;
    spec.wheels[1].axis = "0 0 1";
    require_error(spec, {"only 1 drive wheel found", "left_wheel_joint", "axis", "not lateral"});
  }
  SECTION("no wheel axis lateral") {
    RobotSpec spec;
    for (auto& w : spec.wheels) w.axis = "1 0 0";
    require_error(spec, {"no drive wheel found", "right_wheel_joint", "left_wheel_joint", "not lateral"});
  }
  SECTION("wheels on a movable sub-assembly are not drive wheels") {
    RobotSpec spec;
    spec.extra =
        "  <link name=\"bogie\"/>\n  <joint name=\"bogie_joint\" type=\"continuous\"><parent link=\"base_link\"/>"
        "<child link=\"bogie\"/><axis xyz=\"1 0 0\"/></joint>\n";
    for (auto& w : spec.wheels) w.parent = "bogie";
    require_error(spec, {"no drive wheel found", "below the movable joint 'bogie_joint'"});
  }
}

TEST_CASE("masses", "[urdf][errors]") {
  SECTION("zero platform mass") {
    RobotSpec spec;
    spec.mass = "0";
    require_error(spec, {"platform mass m_G must be positive", "0 kg"});
  }
  SECTION("no platform inertial at all") {
    RobotSpec spec;
    spec.mass = "";
    require_error(spec, {"m_G must be positive"});
  }
  SECTION("zero wheel mass") {
    RobotSpec spec;
    spec.wheels[0].mass = "0";
    require_error(spec, {"wheel mass m_W must be positive", "right_wheel"});
  }
  SECTION("wheel without inertial") {
    RobotSpec spec;
    spec.wheels[1].mass = "";
    require_error(spec, {"m_W must be positive", "left_wheel", "no <inertial>"});
  }
  SECTION("negative platform mass") {
    RobotSpec spec;
    spec.mass = "-10";
    require_error(spec, {"negative mass", "base_link", "-10"});
  }
  SECTION("negative wheel mass") {
    RobotSpec spec;
    spec.wheels[1].mass = "-2";
    require_error(spec, {"negative mass", "left_wheel"});
  }
  SECTION("negative mass hidden among positive ones") {
    RobotSpec spec;
    spec.extra = fixed_link("ballast", "0 0 0", "0 0 0", "-1", R"(ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0")");
    require_error(spec, {"negative mass", "ballast"});
  }
  SECTION("wheel masses differ") {
    RobotSpec spec;
    spec.wheels[1].mass = "2.5";
    require_error(spec, {"wheel masses differ", "2.5"});
  }
}

TEST_CASE("wheel radius and collision", "[urdf][errors]") {
  SECTION("zero radius") {
    RobotSpec spec;
    for (auto& w : spec.wheels) w.radius = "0";
    require_error(spec, {"wheel radius r must be positive", "right_wheel"});
  }
  SECTION("negative radius") {
    RobotSpec spec;
    spec.wheels[1].radius = "-0.15";
    require_error(spec, {"wheel radius r must be positive", "-0.15"});
  }
  SECTION("radii differ") {
    RobotSpec spec;
    spec.wheels[1].radius = "0.16";
    require_error(spec, {"wheel radii differ", "0.15", "0.16"});
  }
  SECTION("missing collision") {
    RobotSpec spec;
    spec.wheels[0].collision = false;
    require_error(spec, {"right_wheel", "no <cylinder> collision"});
  }
  SECTION("a sphere collision instead of a cylinder") {
    RobotSpec spec;
    spec.wheels[1].collision = false;
    spec.extra = "";
    std::string xml = urdf(spec);
    const std::string anchor = "  <link name=\"left_wheel\">\n";
    xml.replace(xml.find(anchor), anchor.size(),
                anchor + "    <collision><geometry><sphere radius=\"0.15\"/></geometry></collision>\n");
    require_error_xml(xml, {"left_wheel", "no <cylinder> collision", "sphere"});
  }
  SECTION("wheels at the same lateral position") {
    RobotSpec spec;
    spec.wheels[0].xyz = "0.2 0.3 0";
    require_error(spec, {"every drive wheel is on the left (+y) side", "right_wheel_joint", "left_wheel_joint"});
  }
  SECTION("absurd but finite sizes are refused with the bound") {
    RobotSpec spec;
    for (auto& w : spec.wheels) w.radius = "1e-300";
    require_error(spec, {"wheel radius r", "1e-300", "outside the 0.001 to 10 m"});
    for (auto& w : spec.wheels) w.radius = "1e6";
    require_error(spec, {"wheel radius r", "outside the 0.001 to 10 m"});
    RobotSpec wide;
    wide.wheels[0].xyz = "0 -1e5 0";
    wide.wheels[1].xyz = "0 1e5 0";
    require_error(wide, {"half wheel separation b", "outside the 0.001 to 50 m"});
    RobotSpec heavy;
    heavy.mass = "1e12";
    require_error(heavy, {"platform mass m_G", "outside the 0.001 to 1e+06 kg"});
  }
}

TEST_CASE("non-finite numbers", "[urdf][errors]") {
  SECTION("NaN mass") {
    RobotSpec spec;
    spec.mass = "nan";
    require_error(spec, {"non-finite number 'nan'", "<mass value>", "base_link", "line"});
  }
  SECTION("NaN inertia") {
    RobotSpec spec;
    spec.wheels[0].inertia = R"(ixx="0.05" ixy="0" ixz="0" iyy="NaN" iyz="0" izz="0.05")";
    require_error(spec, {"non-finite number 'NaN'", "<inertia iyy>", "right_wheel"});
  }
  SECTION("Inf in an origin") {
    RobotSpec spec;
    spec.wheels[1].xyz = "0 inf 0";
    require_error(spec, {"non-finite number 'inf'", "<origin xyz>", "joint 'left_wheel_joint'"});
  }
  SECTION("-inf in an axis") {
    RobotSpec spec;
    spec.wheels[1].axis = "0 -inf 0";
    require_error(spec, {"non-finite number '-inf'", "<axis xyz>"});
  }
  SECTION("overflowing cylinder radius") {
    RobotSpec spec;
    spec.wheels[1].radius = "1e999";
    require_error(spec, {"non-finite number '1e999'", "<collision><geometry><cylinder radius>", "left_wheel"});
  }
  SECTION("NaN in an inertial origin rpy") {
    RobotSpec spec;
    spec.com = "0.2 0 0\" rpy=\"0 nan 0";
    require_error(spec, {"non-finite number 'nan'", "<inertial><origin rpy>"});
  }
}

TEST_CASE("urdfdom's own errors become one message", "[urdf][errors]") {
  SECTION("a joint naming a missing link (the loader's tree check, before urdfdom)") {
    RobotSpec spec;
    spec.extra =
        "  <joint name=\"ghost_joint\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"ghost\"/></joint>\n";
    require_error(spec, {"joint 'ghost_joint'", "child link 'ghost', which is not a <link>"});
  }
  SECTION("a revolute joint without limits") {
    RobotSpec spec;
    spec.extra =
        "  <link name=\"arm\"/>\n  <joint name=\"arm_joint\" type=\"revolute\"><parent link=\"base_link\"/>"
        "<child link=\"arm\"/><axis xyz=\"0 0 1\"/></joint>\n";
    require_error(spec, {"urdfdom rejected the URDF", "arm_joint", "limits"});
  }
  SECTION("an unparsable number that urdfdom would silently drop") {
    RobotSpec spec;
    spec.wheels[0].mass = "two";
    require_error(spec, {"urdfdom rejected the URDF", "two"});
  }
}

TEST_CASE("the loader prints nothing, not even urdfdom's messages", "[urdf]") {
  std::fflush(stdout);
  std::fflush(stderr);
  std::FILE* sink = std::tmpfile();
  REQUIRE(sink != nullptr);
  const int saved_out = dup(1), saved_err = dup(2);
  REQUIRE(saved_out >= 0);
  REQUIRE(saved_err >= 0);
  dup2(fileno(sink), 1);
  dup2(fileno(sink), 2);

  RobotSpec bad;
  bad.extra =
      "  <joint name=\"ghost_joint\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"ghost\"/></joint>\n";
  RobotSpec dropped;
  dropped.wheels[0].mass = "two";
  const UrdfLoadResult r1 = load(bad);
  const UrdfLoadResult r2 = load(dropped);
  const UrdfLoadResult r3 = load_urdf_file(WMR_TEST_DATA_DIR "urdf/truncated.urdf");
  const UrdfLoadResult r4 = load_urdf_file(WMR_DATA_DIR "wmr.urdf");

  std::fflush(stdout);
  std::fflush(stderr);
  dup2(saved_out, 1);
  dup2(saved_err, 2);
  close(saved_out);
  close(saved_err);
  struct stat st {};
  REQUIRE(fstat(fileno(sink), &st) == 0);
  const long long printed = static_cast<long long>(st.st_size);
  std::fclose(sink);

  CHECK_FALSE(r1.ok());
  CHECK_FALSE(r2.ok());
  CHECK_FALSE(r3.ok());
  CHECK(r4.ok());
  CHECK(printed == 0);
}

// ============================================================ xacro output

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

const std::string kXacroDir = WMR_TEST_DATA_DIR "urdf/xacro_shaped/";

// The parameters of xacro_shaped/diff_drive.urdf, by hand from its numbers
// (frames of base_footprint: base_link is 0.01 m up, the wheels at y = +-0.08).
void check_diff_drive(const UrdfLoadResult& r) {
  INFO(r.error().message());
  REQUIRE(r.ok());
  const wmr::RobotParameters<double>& p = r.value().params;
  struct Body {
    double m, x, Izz;
  };
  const Body bodies[] = {{1.2, -0.03, 0.015}, {0.01, -0.08, 1e-6}, {0.1, -0.02, 1e-4}};  // base, caster, scan
  double m_G = 0, mx = 0;
  for (const Body& b : bodies) {
    m_G += b.m;
    mx += b.m * b.x;
  }
  const double Gx = mx / m_G;
  double I_G = 0;
  for (const Body& b : bodies) I_G += b.Izz + b.m * (b.x - Gx) * (b.x - Gx);
  CHECK(std::abs(p.m_G - 1.31) <= 1e-12);
  CHECK(std::abs(p.a - Gx) <= 1e-12);  // M = (0, 0, 0.033)
  CHECK(std::abs(p.I_G - I_G) <= 1e-12);
  CHECK(std::abs(p.m_W - 0.03) <= 1e-12);
  CHECK(std::abs(p.I_W - 2.0e-5) <= 1e-12);
  CHECK(std::abs(p.I_D - 1.2e-5) <= 1e-12);
  CHECK(std::abs(p.b - 0.08) <= 1e-12);
  CHECK(std::abs(p.r - 0.033) <= 1e-12);
  CHECK(r.value().left_wheel_joints == std::vector<std::string>{"wheel_left_joint"});
  CHECK(r.value().right_wheel_joints == std::vector<std::string>{"wheel_right_joint"});
}

}  // namespace

TEST_CASE("xacro output: the xmlns:xacro declaration, package:// meshes and <limit> are accepted", "[urdf][xacro]") {
  const std::string path = kXacroDir + "diff_drive.urdf";
  REQUIRE(contains(read_text(path), "xmlns:xacro="));
  const UrdfLoadResult r = load_urdf_file(path);
  check_diff_drive(r);
  CHECK(r.value().warnings.empty());
}

TEST_CASE("xacro output: leftover xacro is still refused, with its line", "[urdf][xacro]") {
  const std::string text = read_text(kXacroDir + "diff_drive.urdf");
  REQUIRE_FALSE(text.empty());
  const std::size_t at = text.find("radius=\"0.033\"");
  REQUIRE(at != std::string::npos);
  const std::string line =
      "line " + std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  SECTION("a ${...} expression") {
    std::string t = text;
    t.replace(at, 14, "radius=\"${wheel_radius}\"");
    require_error_xml(t, {"still contains xacro", "${wheel_radius}", line.c_str(), "run xacro first"});
  }
  SECTION("a $(...) substitution") {
    std::string t = text;
    t.replace(at, 14, "radius=\"$(arg wheel_radius)\"");
    require_error_xml(t, {"still contains xacro", "$(arg wheel_radius)", line.c_str()});
  }
  SECTION("an <xacro:include> element") {
    std::string t = text;
    const std::size_t robot_end = t.find(">", t.find("<robot "));
    t.insert(robot_end + 1, "\n  <xacro:include filename=\"$(find pkg)/urdf/common.xacro\"/>");
    require_error_xml(t, {"still contains xacro", "line 10"});
  }
  SECTION("in a comment it is no leftover") {
    std::string t = text;
    t.insert(t.find("<robot "), "<!-- xacro:property wheel_radius = ${wheel_radius} $(arg x) -->\n");
    check_diff_drive(load_urdf_string(t, "robot.urdf"));
  }
}

TEST_CASE("xacro output: a wheel with a mesh collision needs the radius given", "[urdf][xacro]") {
  const std::string path = kXacroDir + "mesh_wheels.urdf";
  require_error(load_urdf_file(path), path,
                {"mesh_wheels.urdf: ", "wheel_right_link", "mesh collision", "no radius", "give --wheel-radius"});
  UrdfLoadOptions options;
  options.wheel_radius = 0.033;
  const UrdfLoadResult r = load_urdf_file(path, options);
  check_diff_drive(r);
  CHECK(r.value().warnings.empty());
  for (double bad : {0.0, -0.033, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    options.wheel_radius = bad;
    require_error(load_urdf_file(path, options), path, {"wheel radius r must be a positive number"});
  }
}

TEST_CASE("xacro output: a skid-steer robot with the xmlns:xacro declaration loads", "[urdf][xacro]") {
  const std::string path = WMR_TEST_DATA_DIR "urdf/skid_steer_xacro_ns.urdf";
  REQUIRE(contains(read_text(path), "xmlns:xacro="));
  const UrdfLoadResult r = load_urdf_file(path);
  REQUIRE(r.ok());
  CHECK(r.value().params.wheels_per_side == 2);
}

// ============================================================ drive motors

namespace {

const std::string kMotorDir = WMR_TEST_DATA_DIR "urdf/";

UrdfLoadResult load_motor_file(const std::string& name) {
  const UrdfLoadResult r = load_urdf_file(kMotorDir + name);
  INFO(name << ": " << (r.ok() ? std::string("ok") : r.error().message()));
  REQUIRE(r.ok());
  return r;
}

}  // namespace

TEST_CASE("drive motors from the wheel joints' <limit>: effort = stall torque, velocity = no-load speed",
          "[urdf][motor]") {
  SECTION("with limits on both wheels") {
    const UrdfLoadResult r = load_motor_file("motor_limits.urdf");
    REQUIRE(r.value().motor.stall_torque);
    REQUIRE(r.value().motor.no_load_speed);
    CHECK(*r.value().motor.stall_torque == 1.5);
    CHECK(*r.value().motor.no_load_speed == 6.7);
    CHECK(r.value().warnings.empty());
  }
  SECTION("without <limit>: no motor model, no warning") {
    const UrdfLoadResult r = load_motor_file("motor_none.urdf");
    CHECK_FALSE(r.value().motor.stall_torque);
    CHECK_FALSE(r.value().motor.no_load_speed);
    CHECK(r.value().warnings.empty());
  }
  SECTION("effort = velocity = 0 means not given: no motor model, no warning") {
    const UrdfLoadResult r = load_motor_file("motor_zero.urdf");
    CHECK_FALSE(r.value().motor.stall_torque);
    CHECK_FALSE(r.value().motor.no_load_speed);
    CHECK(r.value().warnings.empty());
  }
  SECTION("effort only: a stall torque, no no-load speed") {
    const UrdfLoadResult r = load_motor_file("motor_effort_only.urdf");
    REQUIRE(r.value().motor.stall_torque);
    CHECK(*r.value().motor.stall_torque == 1.5);
    CHECK_FALSE(r.value().motor.no_load_speed);
    CHECK(r.value().warnings.empty());
  }
  SECTION("on one wheel only: that value for both motors") {
    const UrdfLoadResult r = load_motor_file("motor_one_wheel.urdf");
    REQUIRE(r.value().motor.stall_torque);
    REQUIRE(r.value().motor.no_load_speed);
    CHECK(*r.value().motor.stall_torque == 1.5);
    CHECK(*r.value().motor.no_load_speed == 6.7);
    CHECK(r.value().warnings.empty());
  }
  SECTION("implausible values: warnings naming file, joint and value; treated as absent") {
    const UrdfLoadResult r = load_motor_file("motor_implausible.urdf");
    CHECK_FALSE(r.value().motor.stall_torque);
    CHECK_FALSE(r.value().motor.no_load_speed);
    const std::vector<std::string>& w = r.value().warnings;
    REQUIRE(w.size() == 4);
    for (const std::string& line : w) {
      INFO(line);
      CHECK(line.rfind(kMotorDir + "motor_implausible.urdf: ", 0) == 0);
      CHECK(contains(line, "not a plausible"));
      CHECK(contains(line, "ignored"));
    }
    CHECK(any_contains(w, "<limit effort=\"-2\"> of wheel joint 'right_wheel_joint'"));
    CHECK(any_contains(w, "<limit effort=\"50000\"> of wheel joint 'left_wheel_joint'"));
    CHECK(any_contains(w, "<limit velocity=\"20000\"> of wheel joint 'right_wheel_joint'"));
    CHECK(any_contains(w, "<limit velocity=\"20000\"> of wheel joint 'left_wheel_joint'"));
    CHECK(any_contains(w, "0 < effort <= 1e4 N m"));
    CHECK(any_contains(w, "0 < velocity <= 1e4 rad/s"));
  }
  SECTION("unequal wheels: the smaller value, with a warning") {
    const UrdfLoadResult r = load_motor_file("motor_unequal.urdf");
    REQUIRE(r.value().motor.stall_torque);
    REQUIRE(r.value().motor.no_load_speed);
    CHECK(*r.value().motor.stall_torque == 1.2);
    CHECK(*r.value().motor.no_load_speed == 6.7);
    const std::vector<std::string>& w = r.value().warnings;
    REQUIRE(w.size() == 2);
    CHECK(w[0].rfind(kMotorDir + "motor_unequal.urdf: ", 0) == 0);
    CHECK(contains(
        w[0], "<limit effort> differ: right 1.5 (joint 'right_wheel_joint'), left 1.2 (joint 'left_wheel_joint')"));
    CHECK(contains(w[0], "1.2 N m, is the stall torque of both motors"));
    CHECK(contains(w[1], "<limit velocity> differ: right 6.7"));
    CHECK(contains(w[1], "6.7 rad/s, is the no-load speed of both motors"));
  }
  SECTION("the motor does not change the robot's parameters") {
    const UrdfLoadResult a = load_motor_file("motor_limits.urdf");
    const UrdfLoadResult b = load_motor_file("motor_none.urdf");
    const wmr::RobotParameters<double>& p = a.value().params;
    const wmr::RobotParameters<double>& q = b.value().params;
    CHECK(p.m_G == q.m_G);
    CHECK(p.I_G == q.I_G);
    CHECK(p.a == q.a);
    CHECK(p.m_W == q.m_W);
    CHECK(p.I_W == q.I_W);
    CHECK(p.I_D == q.I_D);
    CHECK(p.b == q.b);
    CHECK(p.r == q.r);
  }
}

TEST_CASE("a <limit> without effort or velocity, or with a non-number, is urdfdom's error", "[urdf][motor][errors]") {
  const std::string text = read_text(kMotorDir + "motor_limits.urdf");
  const std::string lim = "<limit effort=\"1.5\" velocity=\"6.7\"/>";
  const std::size_t at = text.find(lim, text.find("<joint "));  // the right wheel's (not the comment's)
  REQUIRE(at != std::string::npos);
  const auto with = [&](const std::string& replacement) {
    std::string t = text;
    t.replace(at, lim.size(), replacement);
    return t;
  };
  require_error_xml(with("<limit velocity=\"6.7\"/>"), {"urdfdom rejected the URDF", "no effort"});
  require_error_xml(with("<limit effort=\"1.5\"/>"), {"urdfdom rejected the URDF", "no velocity"});
  require_error_xml(with("<limit effort=\"nan\" velocity=\"6.7\"/>"), {"urdfdom rejected the URDF", "effort"});
  require_error_xml(with("<limit effort=\"1.5\" velocity=\"inf\"/>"), {"urdfdom rejected the URDF", "velocity"});
}

TEST_CASE("the paper's robot (data/wmr.urdf) has no motor model", "[urdf][motor]") {
  const UrdfLoadResult r = load_urdf_file(WMR_DATA_DIR "wmr.urdf");
  REQUIRE(r.ok());
  CHECK_FALSE(r.value().motor.stall_torque);
  CHECK_FALSE(r.value().motor.no_load_speed);
}

TEST_CASE("the gallery robots load with their motors (data/robots/*.urdf)", "[urdf][motor]") {
  struct Case {
    const char* file;
    double stall, no_load;
  };
  const Case cases[] = {{"turtlebot3_burger.urdf", 1.5, 6.3879},
                        {"kobuki.urdf", 1.28, 20.0},
                        {"pioneer3dx.urdf", 12.4, 12.31},
                        {"mir100.urdf", 50.7, 24.0}};
  for (const Case& c : cases) {
    INFO(c.file);
    const UrdfLoadResult r = load_urdf_file(std::string(WMR_DATA_DIR "robots/") + c.file);
    REQUIRE(r.ok());
    CHECK(r.value().warnings.empty());
    REQUIRE(r.value().motor.stall_torque);
    REQUIRE(r.value().motor.no_load_speed);
    CHECK(*r.value().motor.stall_torque == c.stall);
    CHECK(*r.value().motor.no_load_speed == c.no_load);
    if (std::string(c.file) == "turtlebot3_burger.urdf") {  // the tests' wmr_test::turtlebot3() is this robot
      const wmr::RobotParameters<double> q = wmr_test::turtlebot3(), &p = r.value().params;
      for (const auto& [got, want] : {std::pair{p.m_G, q.m_G},
                                      {p.I_G, q.I_G},
                                      {p.a, q.a},
                                      {p.m_W, q.m_W},
                                      {p.I_W, q.I_W},
                                      {p.I_D, q.I_D},
                                      {p.b, q.b},
                                      {p.r, q.r}})
        CHECK(got == Approx(want).epsilon(1e-4));
    }
  }
}

TEST_CASE("xacro output: a <limit> on one wheel joint gives both motors", "[urdf][xacro][motor]") {
  const UrdfLoadResult r = load_urdf_file(kXacroDir + "diff_drive.urdf");
  REQUIRE(r.ok());
  REQUIRE(r.value().motor.stall_torque);
  REQUIRE(r.value().motor.no_load_speed);
  CHECK(*r.value().motor.stall_torque == 1.5);
  CHECK(*r.value().motor.no_load_speed == 6.5);
}

// ============================================================ casters

TEST_CASE("casters: data/wmr.urdf's caster_link is 0.45 m ahead of M, none behind (Table 1's default)",
          "[urdf][caster]") {
  const UrdfLoadResult r = load_urdf_file(WMR_DATA_DIR "wmr.urdf");
  REQUIRE(r.ok());
  const auto& p = r.value().params;
  CHECK(p.caster_front == 0.45);  // the same double as RobotParameters::table1()'s: MuJoCo's world is unchanged
  CHECK(p.caster_back == 0);
  CHECK(p.caster_front == wmr::RobotParameters<double>::table1().caster_front);
  CHECK(p.statically_stable());
}

TEST_CASE("casters of the gallery robots: fixed links, front and back, swivels with their wheels", "[urdf][caster]") {
  struct Case {
    const char* file;
    double front, back;  // contact x relative to M (m), from the files' joint origins
  };
  const Case cases[] = {
      {"turtlebot3_burger.urdf", 0, -0.081},                   // caster_back_link, fixed
      {"kobuki.urdf", 0.115, -0.135},                          // caster_front_link and caster_back_link, fixed
      {"pioneer3dx.urdf", 0, -0.185 - 0.026},                  // swivel at -0.185, its wheel 0.026 behind it
      {"mir100.urdf", 0.341346 - 0.0382, -0.270154 - 0.0382},  // four swivels: wheels 0.0382 behind the axes
  };
  for (const Case& c : cases) {
    INFO(c.file);
    const UrdfLoadResult r = load_urdf_file(std::string(WMR_DATA_DIR "robots/") + c.file);
    REQUIRE(r.ok());
    const auto& p = r.value().params;
    CHECK(p.caster_front == Approx(c.front).margin(1e-12));
    CHECK(p.caster_back == Approx(c.back).margin(1e-12));
    CHECK(p.statically_stable());
    CHECK(r.value().warnings.empty());
  }
}

TEST_CASE("casters: a URDF without any gets the fallback rule, and a warning says so", "[urdf][caster]") {
  struct Case {
    const char* com;
    double front, back;
    const char* says;
  };
  const Case cases[] = {
      {"0.2 0 0", 0.45, 0, "assumed one 0.45 m ahead of the axle midpoint M"},  // Table 1: 2 a + 0.05
      {"-0.1 0 0", 0, -0.25, "assumed one 0.25 m behind the axle midpoint M"},  // G behind: behind
      {"0.01 0 0", 0.2, 0, "assumed one 0.2 m ahead"},                          // at least 0.2 m
  };
  for (const Case& c : cases) {
    RobotSpec spec;
    spec.caster.clear();
    spec.com = c.com;
    const UrdfLoadResult r = load(spec);
    INFO(c.com << ": " << r.error().message());
    REQUIRE(r.ok());
    const auto& p = r.value().params;
    CHECK(p.caster_front == Approx(c.front).margin(1e-12));
    CHECK(p.caster_back == Approx(c.back).margin(1e-12));
    CHECK(wmr::urdf::fallback_caster_x(p) == Approx(c.front + c.back).margin(1e-12));
    CHECK(p.statically_stable());
    const std::vector<std::string> w = other_warnings(r.value().warnings);
    REQUIRE(w.size() == 1);
    INFO(w[0]);
    CHECK(w[0].rfind("robot.urdf: no caster found", 0) == 0);
    CHECK(contains(w[0], c.says));
    CHECK(contains(w[0], "2|a| + 0.05 m on the side of G, at least 0.2 m"));
    CHECK(contains(w[0], "--caster-front"));
  }
}

TEST_CASE("casters: a ball on the floor counts without the name, a sphere above it does not", "[urdf][caster]") {
  RobotSpec spec;
  spec.caster =
      R"(  <link name="ball"><collision><origin xyz="0 0 0.01"/><geometry><sphere radius="0.04"/></geometry></collision></link>
  <joint name="ball_joint" type="fixed"><parent link="base_link"/><child link="ball"/><origin xyz="-0.3 0 -0.12"/></joint>
  <link name="dome"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="dome_joint" type="fixed"><parent link="base_link"/><child link="dome"/><origin xyz="0.7 0 0.3"/></joint>
)";
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  CHECK(r.value().params.caster_back == Approx(-0.3).margin(1e-12));  // its centre, 0.04 above the floor at -0.15
  CHECK(r.value().params.caster_front == 0);                          // the dome is no caster
  // G (a = 0.2) ahead of the axle with the only caster behind: loaded, with a warning.
  CHECK_FALSE(r.value().params.statically_stable());
  CHECK(any_contains(r.value().warnings, "is not inside its support"));
}

TEST_CASE("casters: of a mount and its ball (fixed, both named caster) the ball is the contact", "[urdf][caster]") {
  RobotSpec spec;
  spec.caster = R"(  <link name="caster_mount"/>
  <joint name="caster_mount_joint" type="fixed"><parent link="base_link"/><child link="caster_mount"/><origin xyz="0.5 0 -0.05"/></joint>
  <link name="caster_ball"/>
  <joint name="caster_ball_joint" type="fixed"><parent link="caster_mount"/><child link="caster_ball"/><origin xyz="-0.05 0 -0.05"/></joint>
  <link name="castor_rear"/>
  <joint name="castor_rear_joint" type="fixed"><parent link="base_link"/><child link="castor_rear"/><origin xyz="-0.2 0 -0.1"/></joint>
)";
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  CHECK(r.value().params.caster_front == Approx(0.45).margin(1e-12));  // not the mount's 0.5
  CHECK(r.value().params.caster_back == Approx(-0.2).margin(1e-12));   // "castor" counts too
  CHECK(other_warnings(r.value().warnings).empty());
}

TEST_CASE("casters: G outside the support loads (the paper plant does not care), with a warning", "[urdf][caster]") {
  RobotSpec spec;
  spec.com = "0.6 0 0";  // ahead of the caster at 0.45
  const UrdfLoadResult r = load(spec);
  INFO(r.error().message());
  REQUIRE(r.ok());
  CHECK_FALSE(r.value().params.statically_stable());
  const std::vector<std::string> w = other_warnings(r.value().warnings);
  REQUIRE(w.size() == 1);
  INFO(w[0]);
  CHECK(contains(w[0], "centre of mass G (a = 0.6 m) is not inside its support"));
  CHECK(contains(w[0], "caster_front = 0.45 m and caster_back = 0 m"));
  CHECK(contains(w[0], "--plant mujoco refuses it"));
}

TEST_CASE("casters: a contact farther than 100 m from M is refused", "[urdf][caster]") {
  RobotSpec spec;
  spec.caster = R"(  <link name="caster_link"/>
  <joint name="caster_joint" type="fixed"><parent link="base_link"/><child link="caster_link"/><origin xyz="150 0 -0.1"/></joint>
)";
  require_error(spec, {"caster 'caster_link'", "150 m from the axle midpoint M", "100 m"});
}
