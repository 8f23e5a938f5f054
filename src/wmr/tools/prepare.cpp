// The one front end (prepare.hpp).
#include "wmr/tools/prepare.hpp"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "wmr/tools/options.hpp"
#include "wmr/tools/path_file.hpp"
#include "wmr/tools/waypoints.hpp"
#include "wmr/urdf/physical_bounds.hpp"
#include "wmr/tools/registry.hpp"
#include "wmr/urdf/loader.hpp"

#ifndef WMR_BIN_TO_DATA
#define WMR_BIN_TO_DATA "../share/wmr"
#endif

namespace wmr {
namespace tools {
namespace {

/// The options no preset sets: the path, the robot and its own properties,
/// the output, and the preset itself.
constexpr std::string_view kNotInPreset[] = {"traj",         "robot",       "wheel-radius",       "caster-front",
                                             "caster-back",  "log-every",   "motor-stall-torque", "motor-no-load-speed",
                                             "right-wheels", "left-wheels", "icr-factor",         "preset"};

bool in_preset(std::string_view name) {
  for (std::string_view n : kNotInPreset)
    if (n == name) return false;
  return true;
}

}  // namespace

Result<std::string> default_robot_file() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0 || static_cast<std::size_t>(n) >= sizeof(buf) - 1)
    return Error(std::string("cannot find the default robot (data/wmr.urdf beside the executable): "
                             "/proc/self/exe cannot be read (") +
                 (n < 0 ? std::strerror(errno) : "name too long") + "); give the robot with --robot FILE");
  const std::string exe(buf, static_cast<std::size_t>(n));
  const std::size_t slash = exe.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : exe.substr(0, slash);
  return dir + "/" + WMR_BIN_TO_DATA + "/wmr.urdf";
}

std::string default_robot_file_beside(const std::string& module) {
  const std::size_t slash = module.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : module.substr(0, slash);
  const std::string candidates[] = {dir + "/wmr_data/wmr.urdf", dir + "/" + WMR_BIN_TO_DATA + "/wmr.urdf"};
  for (const std::string& c : candidates) {
    struct stat st {};
    if (::stat(c.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return c;
  }
  return candidates[0];
}

Result<std::string> default_robot_file_for(const void* code) {
  Dl_info info{};
  if (code != nullptr && ::dladdr(code, &info) != 0 && info.dli_fname != nullptr && *info.dli_fname != '\0')
    return default_robot_file_beside(info.dli_fname);
  return default_robot_file();
}

Result<LoadedRobot> load_robot(const Scenario& s, const FrontEnd& fe) {
  LoadedRobot r;
  if (fe.robot) {  // by its parameters: checked as the loader checks a URDF's
    if (!s.robot_file.empty()) return Error("robot: give a robot file or its parameters, not both");
    const RobotParameters<double>& p = fe.robot->params;
    if (const ConfigError e = p.check(); e != ConfigError::None) return Error(std::string("robot: ") + to_string(e));
    r.params = p;
    r.stall_torque = fe.robot->stall_torque;
    r.no_load_speed = fe.robot->no_load_speed;
    return r;
  }
  if (!s.robot_file.empty()) {
    r.file = s.robot_file;
  } else if (!fe.default_robot.empty()) {
    r.file = fe.default_robot;
  } else {
    Result<std::string> d = default_robot_file_for(fe.code);
    if (!d.ok()) return d.error();
    r.file = d.value();
  }
  if (s.left_wheels.empty() != s.right_wheels.empty())
    return Error(s.left_wheels.empty() ? "--right-wheels needs --left-wheels too (the drive joints of both sides)"
                                       : "--left-wheels needs --right-wheels too (the drive joints of both sides)");
  urdf::UrdfLoadOptions load;
  if (s.wheel_radius > 0) load.wheel_radius = s.wheel_radius;
  for (int i = 0; i < 2; ++i) {
    const std::string& names = i == 0 ? s.right_wheels : s.left_wheels;
    std::vector<std::string>& out = i == 0 ? load.right_wheels : load.left_wheels;
    for (std::size_t a = 0, b; !names.empty() && a <= names.size(); a = b + 1) {
      b = names.find('/', a);
      if (b == std::string::npos) b = names.size();
      out.push_back(names.substr(a, b - a));
    }
  }
  Result<urdf::UrdfRobot> u = urdf::load_urdf_file(r.file, load);
  if (!u.ok()) return s.robot_file.empty() ? u.error() : Error("--robot " + u.error().message());  // the flag named
  r.params = u.value().params;
  r.stall_torque = u.value().motor.stall_torque;
  r.no_load_speed = u.value().motor.no_load_speed;
  r.right_wheel_joints = u.value().right_wheel_joints;
  r.left_wheel_joints = u.value().left_wheel_joints;
  r.warnings = std::move(u.value().warnings);
  return r;
}

void apply_robot(Scenario& s, const LoadedRobot& r, const FitInputs& given) {
  const double caster_front = s.robot.caster_front, caster_back = s.robot.caster_back;  // as the options set them
  const double icr_factor = s.robot.icr_factor;
  s.robot = r.params;
  if (given.has("caster-front")) s.robot.caster_front = caster_front;
  if (given.has("caster-back")) s.robot.caster_back = caster_back;
  if (given.has("icr-factor")) s.robot.icr_factor = icr_factor;
  if (!given.has("motor-stall-torque") && r.stall_torque) s.motor.stall_torque = *r.stall_torque;
  if (!given.has("motor-no-load-speed") && r.no_load_speed) s.motor.no_load_speed = *r.no_load_speed;
}

Scenario paper_settings() {
  // The paper's Section 4 (Table 1's robot, the slips of eq. 33-34, tau_d,
  // K = diag(6, 6), Lambda = diag(2, 2), Gamma, sigma, Mhat = 0.8 M, 1 ms,
  // 40 s). A default that is moved off the paper's value gets the paper's
  // value set here:
  //   tau-max: auto (the robot's limit, issue 22) by default; the paper has none.
  // The judgement of a run (--settle-threshold auto) is not the paper's: kept.
  Scenario p;
  p.tau_max = std::numeric_limits<double>::infinity();
  return p;
}

void apply_controller_defaults(Scenario& s, const FitInputs& given) {
  const ControllerEntry* c = find_controller(s.controller);
  if (!c) return;  // validate() names it
  for (const auto& [name, text] : c->traits.defaults) {
    if (given.has(name)) continue;
    const options::Option* row = options::find(name);
    std::vector<std::string> comps;
    for (std::size_t i = 0, j; i < std::strlen(text); i = j + 1) {
      j = std::string(text).find(' ', i);
      if (j == std::string::npos) j = std::strlen(text);
      comps.emplace_back(text + i, text + j);
    }
    const Result<options::Value> v = options::parse(*row, comps);
    if (!v.ok())  // a registry entry's own default: a programming error, caught by test_prepare
      throw std::logic_error(std::string("the default ") + name + " = " + text + " of " + c->name + ": " +
                             v.error().message());
    row->set(s, v.value());
  }
}

void apply_preset(Scenario& s, const FitInputs& given) {
  if (s.preset == Preset::Default) {
    apply_controller_defaults(s, given);
    return;
  }
  const Scenario p = paper_settings();
  const bool slip_given = s.slip_given;  // the preset's slip is not the user's: a plant of its own ignores it
  for (const options::Option& o : options::table())
    if (in_preset(o.name) && !given.has(o.name)) o.set(s, o.get(p));
  s.slip_given = slip_given;
}

Motors motors_of(const Scenario& s) noexcept {
  if (!std::isfinite(s.motor.stall_torque) || !std::isfinite(s.motor.no_load_speed)) return Motors::Unknown;
  if (s.motor.stall_torque == 100 && s.motor.no_load_speed == 100) return Motors::Placeholder;
  return Motors::Known;
}

const char* to_string(Motors m) noexcept {
  switch (m) {
    case Motors::Known: return "known";
    case Motors::Unknown: return "unknown";
    case Motors::Placeholder: return "placeholder";
  }
  return "?";
}

Result<Prepared> finish(Scenario s, const FitInputs& given, bool with_warnings) {
  Prepared out;
  try {
    // Whatever the robot came from (a URDF, Python's parameter dict): the bounds a robot meets.
    if (const std::string why = urdf::out_of_bounds(s.robot); !why.empty()) return Error("robot: " + why);
    apply_preset(s, given);
    if (const FitReport fit = fit_robot(s, given); fit.applied) out.fit = fit.summary;
    if (const Error err = options::validate(s)) {
      // A value the user never gave (the fit derived it, or the robot file held it): said where it came from.
      const std::string& m = err.message();
      const std::size_t end = m.find_first_of(": ", 2);
      const std::string name = m.rfind("--", 0) == 0 && end != std::string::npos ? m.substr(2, end - 2) : "";
      if (!name.empty() && options::find(name) && !given.has(name.c_str()))
        return Error(m + " (--" + name + " was not given: the robot fit (--fit-robot " +
                     std::string(s.fit_robot == FitRobot::Off ? "off" : "auto") +
                     ", docs/FIT_ROBOT.md) or the robot file set it; give --" + name + " yourself)");
      return err;
    }
    if (s.trajectory == TrajectoryKind::Spline) {
      const auto path = load_timed_path(s.traj_file, s.path_speed_limit(), s.path_accel_limit());
      if (!path.ok()) return path.error();
      // A path the robot's motors cannot come near (path_file.hpp: kPathSpeedFactor).
      const double top = s.motor.no_load_speed * s.robot.r;
      if (motors_of(s) == Motors::Known && path.value()->peak_speed > kPathSpeedFactor * top)
        return Error("--traj file:" + s.traj_file + ":" + std::to_string(path.value()->peak_line) +
                     ": the path moves at " + options::number_text(std::round(path.value()->peak_speed * 1e3) / 1e3) +
                     " m/s, more than " + options::number_text(kPathSpeedFactor) + " times the robot's top speed " +
                     options::number_text(std::round(top * 1e3) / 1e3) + " m/s (motor no-load speed " +
                     options::number_text(s.motor.no_load_speed) + " rad/s x wheel radius " +
                     options::number_text(s.robot.r) + " m): slow the path (its t column) or give the motor's figures");
    }
    if (!with_warnings) {
      out.scenario = std::move(s);
      return out;
    }
    const ControllerTraits& ct = controller_traits(s.controller);
    if (s.init == WeightInit::Paper && ct.has_networks)
      out.warnings.push_back("--init paper (every weight U[0,1]) is known to diverge for most seeds (docs/USAGE.md)");
    // Options given that the controller does not read: said, not silently ignored.
    std::string unused;
    for (const std::string& o : law_options())
      if (given.has(o.c_str()) && !ct.reads(o)) unused += " --" + o;
    if (!unused.empty())
      out.warnings.push_back("--controller " + s.controller + " does not use" + unused + " (registry.hpp: its traits)");
    // The tuned defaults were tuned inside the robot's torque limit (issue 23): without one, said.
    if (std::isinf(s.tau_max) && s.preset == Preset::Default && !ct.defaults.empty()) {
      bool own = false;
      for (const auto& d : ct.defaults) own = own || !given.has(d.first);
      if (own)
        out.warnings.push_back("--tau-max inf with " + s.controller +
                               "'s tuned defaults: they were tuned inside the robot's torque limit, and without one "
                               "they can diverge at the first steps (docs/MODEL.md 16); --preset paper gives the "
                               "paper's unlimited law");
    }
    // Half a motor: both figures make its torque-speed line; one alone is not used (said, not dropped).
    if (std::isfinite(s.motor.stall_torque) != std::isfinite(s.motor.no_load_speed)) {
      const bool speed = std::isfinite(s.motor.no_load_speed);
      out.warnings.push_back(std::string("only one motor figure is known: the ") +
                             (speed ? "no-load speed " + options::number_text(s.motor.no_load_speed) + " rad/s"
                                    : "stall torque " + options::number_text(s.motor.stall_torque) + " N m") +
                             ", without the " + (speed ? "stall torque" : "no-load speed") +
                             "; a motor is modelled only with both (its torque-speed line), so this one is not used: "
                             "give --" +
                             (speed ? "motor-stall-torque" : "motor-no-load-speed") + " too");
    }
    switch (motors_of(s)) {
      case Motors::Known: break;
      case Motors::Unknown:
        out.warnings.push_back(
            "motors unknown: the robot has no motor figures (no <limit effort velocity> on its drive joints, no "
            "--motor-stall-torque / --motor-no-load-speed): its wheel speeds and torques are not checked against a "
            "motor's");
        break;
      case Motors::Placeholder:
        out.warnings.push_back(
            "motors unknown: effort 100 N m and velocity 100 rad/s is Gazebo's placeholder, not a motor's figures; "
            "give --motor-stall-torque and --motor-no-load-speed from the motor's datasheet");
        break;
    }
  } catch (const std::bad_alloc&) {
    return Error("out of memory");
  } catch (const std::exception& e) {
    return Error(std::string("internal error: ") + e.what());
  }
  out.scenario = std::move(s);
  return out;
}

Result<Prepared> prepare(Scenario s, const FitInputs& given, const LoadedRobot& robot) {
  apply_robot(s, robot, given);
  Result<Prepared> p = finish(std::move(s), given);
  if (!p.ok()) return p;
  std::vector<std::string> w = robot.warnings;
  for (std::string& x : p.value().warnings) w.push_back(std::move(x));
  p.value().warnings = std::move(w);
  p.value().robot = robot;
  return p;
}

Result<Prepared> prepare(Scenario s, const FitInputs& given, const FrontEnd& fe) {
  const Result<LoadedRobot> robot = load_robot(s, fe);
  if (!robot.ok()) return robot.error();
  return prepare(std::move(s), given, robot.value());
}

Result<Prepared> prepare(const std::vector<OptionText>& options, const FrontEnd& fe) {
  Scenario s;
  FitInputs given;
  for (const OptionText& o : options) {
    const options::Option* row = options::find(o.name);
    if (row == nullptr) return Error("unknown option '" + o.name + "'");
    const Result<options::Value> v = options::parse(*row, o.components);
    if (!v.ok()) return Error("--" + o.name + ": " + v.error().message());
    row->set(s, v.value());
    given.given.insert(o.name);
  }
  return prepare(std::move(s), given, fe);
}

}  // namespace tools
}  // namespace wmr
