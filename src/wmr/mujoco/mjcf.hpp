// The robot of RobotParameters as MuJoCo MJCF text (docs/MUJOCO.md): a
// platform on a free joint (mass m_G, yaw inertia I_G about its centre of mass
// G, a ahead of the axle midpoint M, the body's origin), two thin cylinder
// wheels (mass m_W, inertia I_W about the axle, I_D about a diameter, radius
// r) on hinges at +-b, a frictionless ball caster (condim 1, the highest
// contact priority) at each of the robot's caster_front and caster_back that
// is not 0, carrying the rest of the weight, and a floor plane whose
// friction is floor_friction except on a band x in [patch_x0, patch_x1]
// across the path: a 1 mm thick box lying on the floor with patch_friction.
// The wheels take the floor's (or the patch's) friction: the ground geoms have
// the higher priority. A skid-steer robot (RobotParameters::wheels_per_side
// n > 1) has n wheels per side at x = wheel_x[j], each a contact, named
// wheel_R, wheel_R1, ... (wheel_L, ...), and no caster; an equality
// constraint couples each wheel's hinge to its side's first, which the motor
// drives. No MuJoCo header here: the text is plain MJCF.
#pragma once

#include <string>

#include "wmr/robot_limits.hpp"
#include "wmr/robot_parameters.hpp"

namespace wmr {
namespace mujoco {

struct World {
  RobotParameters<double> robot = RobotParameters<double>::table1();
  double floor_friction = kNominalFriction;  ///< sliding friction coefficient of the floor (robot_limits.hpp)
  double patch_friction = kBandFriction;     ///< of the low-friction band
  double patch_x0 = 0, patch_x1 = 0;         ///< the band across the path; x0 == x1: no patch
  double timestep = 2e-4;                    ///< MuJoCo's step (s), Euler (semi-implicit)
  bool has_patch() const noexcept { return patch_x1 > patch_x0; }
};

/// Half-width of the wheel cylinders (m): thin, so that the rim's two contact
/// points do not scrub in yaw (a point-contact wheel, as in the paper's model).
inline constexpr double kWheelHalfWidth = 5e-4;
/// Half-thickness of the patch box (m): its top is 2 * this above the floor.
inline constexpr double kPatchHalfHeight = 5e-4;
/// Half-extent of the patch band across the path (m).
inline constexpr double kPatchHalfLength = 1e4;

/// The time constant (s) of the constraint that turns a side's wheels together.
inline constexpr double kCouplingTimeConstant = 2e-3;

/// The name of wheel j of a side (0: right): its body, hinge and geom.
std::string wheel_name(int side, int j);

/// Radius of the caster balls (m): min(0.05, r / 2).
double caster_radius(const RobotParameters<double>& p) noexcept;

/// Empty when the robot rests on its wheels and casters (RobotParameters::
/// statically_stable()), else the one-line reason, naming the casters: the
/// MuJoCo plant refuses such a robot (it would tip onto its platform).
std::string support_problem(const RobotParameters<double>& p);

/// The MJCF text of the world (the robot statically stable: support_problem()
/// empty). The caster geoms are named caster_front and caster_back. The platform's roll and pitch inertias (which
/// a planar model leaves free) are 0.6 I_G each, the wheel's inertia about
/// the forward axis I_W + I_D: both satisfy MuJoCo's triangle inequality;
/// every inertia is at least 1e-6 kg m^2.
std::string mjcf(const World& w);

}  // namespace mujoco
}  // namespace wmr
