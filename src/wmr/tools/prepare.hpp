// The one front end: what every app does between the options a user gave and
// the run. wmr_sim, wmr_batch (for every scenario of a plan), the Python
// module and any later app call these, so that a scenario is accepted, fitted
// and refused the same way whichever front end it came through:
//   1. load_robot:  the URDF (--robot, else the project's data/wmr.urdf) with
//                   --wheel-radius, and its warnings;
//   2. apply_robot: its parameters into the scenario; the casters and motors
//                   the user gave win over the URDF's;
//   3. finish:      the preset (--preset paper: the paper's settings for every
//                   option not given), --fit-robot, every check of the option
//                   table (options::validate), the user's path file, warnings.
// prepare() is the three in order. A batch loads its robot once (1, 2) and
// finishes each scenario (3). Nothing here throws: every problem is a Result.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "wmr/io/error.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/tools/fit_robot.hpp"
#include "wmr/tools/scenario.hpp"

namespace wmr {
namespace tools {

/// The project's robot (data/wmr.urdf, Table 1) as the apps find it: beside
/// the running executable (share/wmr/wmr.urdf relative to bin/, the same in
/// the build and the install tree). Never the working directory: without
/// /proc/self/exe it is an error that says to give --robot.
Result<std::string> default_robot_file();
/// The same robot for front-end code loaded from `module` (a shared object: the
/// Python module): wmr_data/wmr.urdf beside it (pip's layout and the cmake
/// install's), else share/wmr/wmr.urdf relative to its folder as to bin/ (the
/// build tree); the first of the two if neither exists (its load then says so).
std::string default_robot_file_beside(const std::string& module);
/// The default robot for the front end whose code holds the address `code`: beside the
/// object that holds it (dladdr: the Python module's shared object, or an executable;
/// default_robot_file_beside); null, or an address dladdr cannot place: default_robot_file().
Result<std::string> default_robot_file_for(const void* code);

/// A robot as its URDF gives it.
struct LoadedRobot {
  std::string file;  ///< the URDF read (the default robot's resolved path when none was given)
  RobotParameters<double> params = RobotParameters<double>::table1();
  std::optional<double> stall_torque, no_load_speed;               ///< the drive joints' <limit effort velocity>
  std::vector<std::string> right_wheel_joints, left_wheel_joints;  ///< the drive joints' names, front to back
  std::vector<std::string> warnings;                               ///< "<file>: <doubt>"
};

/// A robot given as its parameters instead of a URDF (Python's robot dict), with
/// its motors as given (absent: unknown).
struct RobotByParameters {
  RobotParameters<double> params = RobotParameters<double>::table1();
  std::optional<double> stall_torque, no_load_speed;
};

/// What the app tells the front end besides the options.
struct FrontEnd {
  /// Where the default robot is; empty: default_robot_file_for(code).
  std::string default_robot;
  /// An address in the calling front end's code: a front end loaded as a shared object by
  /// another program (the Python module) gives one, so that its default robot is the one
  /// installed beside it (default_robot_file_for); null: beside the executable.
  const void* code = nullptr;
  /// A robot by its parameters: step 1 checks them as the loader checks a URDF's
  /// (RobotParameters::check; the physical bounds follow in finish()) instead of
  /// reading a file; s.robot_file must then be empty.
  std::optional<RobotByParameters> robot;
};

/// Step 1: fe.robot when given, else s.robot_file (empty: the default robot) with
/// s.wheel_radius and the drive joints named.
Result<LoadedRobot> load_robot(const Scenario& s, const FrontEnd& fe = {});

/// Put a loaded robot into `s`: its parameters, its casters unless
/// caster-front / caster-back were given, its motors unless motor-stall-torque /
/// motor-no-load-speed were given. s.robot_file is left as the user gave it
/// (empty for the default robot), so that written files name what was typed.
void apply_robot(Scenario& s, const LoadedRobot& r, const FitInputs& given);

/// The paper's settings (Section 4, Table 1, Example 2 with --traj circle):
/// what --preset paper gives every option it covers: all but the path (traj),
/// the robot and its own properties (robot, wheel-radius, caster-front,
/// caster-back, motor-stall-torque, motor-no-load-speed), the output
/// (log-every) and preset itself (prepare.cpp, kNotInPreset).
/// Today they are also Scenario{}'s defaults (a test holds the two equal until
/// a default is changed on purpose; the change is then documented in CHANGELOG.md).
Scenario paper_settings();

/// --preset: every option in the preset that the user did not give takes the
/// preset's value; preset default: the controller's own defaults
/// (apply_controller_defaults).
void apply_preset(Scenario& s, const FitInputs& given);

/// The controller's own defaults (registry.hpp, ControllerTraits::defaults: its
/// tuned settings for the Table 1 robot) for every one of them not given.
void apply_controller_defaults(Scenario& s, const FitInputs& given);

// Motors, motors_of: scenario.hpp.

/// A scenario ready to run, and what the user should be told.
struct Prepared {
  Scenario scenario;
  std::vector<std::string> warnings;  ///< one line each, without the app's prefix
  std::string fit;                    ///< what --fit-robot scaled (empty when nothing)
  LoadedRobot robot;                  ///< what step 1 loaded (prepare only; finish leaves the default)
};

/// Steps 3 above on a scenario whose robot is in place: the first problem
/// (naming the option or file), or the scenario as it runs. `with_warnings`
/// false leaves Prepared::warnings empty (a batch asks once per kind of scenario).
Result<Prepared> finish(Scenario s, const FitInputs& given, bool with_warnings = true);

/// The whole front end: load_robot, apply_robot, finish. The URDF's warnings
/// come first in Prepared::warnings.
Result<Prepared> prepare(Scenario s, const FitInputs& given, const FrontEnd& fe = {});
/// One option as a front end was given it: its long name (without dashes) and its
/// value's components as written ("6", "inf", "line"; one or the row's arity).
struct OptionText {
  std::string name;
  std::vector<std::string> components;
};

/// The whole front end from the options as given, for a front end without a
/// parser of its own (Python's keywords): each is parsed and checked by its row of
/// the option table ("--name: <why>"; an unknown name: "unknown option 'name'"),
/// set on Scenario{} and recorded as given, later ones winning; then prepare().
Result<Prepared> prepare(const std::vector<OptionText>& options, const FrontEnd& fe = {});
/// The same with the robot already loaded (a batch loads each robot once):
/// apply_robot, then finish(), the robot's warnings first.
Result<Prepared> prepare(Scenario s, const FitInputs& given, const LoadedRobot& robot);

}  // namespace tools
}  // namespace wmr
