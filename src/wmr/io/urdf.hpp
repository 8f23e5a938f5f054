// Loading the Table-1 parameters of a differential-drive robot from a URDF file.
//
// load_urdf_file() / load_urdf_string() turn a URDF (already run through xacro)
// into wmr::RobotParameters<double>. They never throw and never print: every
// failure becomes `ok == false` with ONE line in `error` of the form
//     "<file or source name>: <what is wrong>"
// and every doubt becomes a line in `warnings`, which the caller may print.
// urdfdom's own console_bridge messages are captured (never shown) and, when
// urdfdom rejects the file, its first error message is quoted in `error`.
//
// How the file is read
// --------------------
//  * Text checks before any parsing: an unreadable, missing or empty file, a
//    text that does not start with '<' (not XML), a NUL byte, text that is not
//    well-formed UTF-8 (a Latin-1 file, a multi-byte character cut short; the
//    error gives line, column and byte offset: TinyXML 2.6.2, under urdfdom
//    too, reads past the end of such text) and leftover xacro are errors.
//    Xacro is recognised (outside XML comments) by `${`, `$(`, an element or
//    attribute whose name starts with `xacro:` and an `xmlns:xacro`
//    declaration; the error quotes the first hit and its line and asks to run
//    xacro first.
//  * The XML must be well formed (TinyXML, the parser urdfdom uses; malformed or
//    truncated XML is an error with the line, when known) and its root element
//    must be <robot>. Every number in origin xyz/rpy, axis xyz, mass, inertia
//    and cylinder/sphere/box/mesh attributes must be finite: "nan", "inf" or an
//    overflowing literal is an error naming the element, link/joint and line.
//    (urdfdom itself would only log such an element and then silently drop it.)
//  * urdfdom then builds the model. Any error urdfdom reports — even one after
//    which it would carry on, e.g. dropping an unparsable <inertial> — is an
//    error. The numbers it returns are checked once more for NaN/Inf.
//
// How the robot is interpreted (the zero joint configuration is used throughout)
// ----------------------------------------------------------------------------
//  * Base frame = the frame of the root link of the URDF tree, REP-103 axes:
//    x forward, y left, z up.
//  * Drive wheels: joints of type continuous or revolute that hang from the root
//    link through fixed joints only and whose axis, expressed in the base frame
//    (composing all joint-origin rotations from the root), is lateral:
//    |axis . y| > 0.99. A continuous/revolute joint whose axis is not lateral
//    (e.g. a caster swivel), and everything below a non-fixed joint that is not
//    a drive wheel (a swivelling caster's wheel, a suspension arm, ...), belongs
//    to the platform. Exactly two drive wheels are required: fewer is an error
//    (naming continuous/revolute joints that were rejected because their axis
//    is not lateral), more (a four-wheel skid-steer robot) is an error: skid
//    steering is not supported by this model.
//  * Left/right: the drive wheel whose joint origin has the larger y (the
//    positive one, REP-103) is the LEFT wheel, the other the RIGHT wheel.
//  * r = radius of the wheel's <cylinder> collision (the largest one when the
//    wheel link has several; searched in the wheel's descendant links when the
//    wheel link itself has none). A wheel without a cylinder collision, r <= 0,
//    or radii of the two wheels differing by more than 1e-9 (relative) is an
//    error. A cylinder whose axis is not along the wheel axle gives a warning.
//  * b = half the distance between the two wheel joint origins along the base
//    y axis; b <= 0 is an error. M = midpoint of the two joint origins. Wheels
//    that are not mirror images (different x or z, more than 1e-6 m, or
//    M off the base x axis) give a warning.
//  * Wheel mass and inertia: each wheel is its link plus all of the wheel
//    link's descendants (a tyre, a hub, ... rigidly folded into the wheel). m_W
//    = its mass (both wheels must agree within 1e-9 relative, else error; m_W
//    <= 0 is an error). Its inertia tensor is taken about the wheel joint
//    origin (the wheel centre) in the wheel (joint child) frame, inertial-origin
//    rotations and offsets included; I_W = a^T I a for the unit joint axis a,
//    I_D = z^T I z for the base vertical z expressed in the wheel frame (a
//    diameter). If the two wheels' I_W or I_D differ, the mean is used and a
//    warning is given. Warnings also for a wheel whose centre of mass is off
//    its joint origin (more than 1e-6 m), a wheel that is not rotationally
//    symmetric about its axle (by more than 1 % of its diameter inertia), a
//    wheel axis pointing to -y (a positive joint velocity then rolls that
//    wheel backwards) and I_W > m_W r^2 (impossible for a real wheel, whose
//    mass lies within radius r; Table 1 of the paper has such values, so
//    data/wmr.urdf gives this warning).
//  * The wheel joints' own limits, dynamics, mimic and transmission tags are
//    ignored; so are visuals (their numbers are still checked for NaN/Inf).
//  * Platform: every other link (root, fixed children, casters, ...) is lumped
//    into one rigid body. m_G = total mass (must be > 0), G = mass-weighted
//    centre of mass in the base frame (each link's inertial origin transformed
//    to the base frame), a = (G - M) . x. A lateral offset (G - M) . y of more
//    than 1e-6 m gives a warning (the model assumes G on the x axis through M).
//    I_G = yaw inertia about the vertical through G: sum over links of
//    (R I R^T)_zz + m (dx^2 + dy^2), R the link inertial frame rotation in the
//    base frame, (dx, dy) the link's COM offset from G. Links without
//    <inertial> contribute nothing. Negative masses are errors; inertia
//    tensors violating the triangle inequality give a warning.
//
// Thread safety: the functions may be called from several threads; urdfdom
// parsing is serialised internally because console_bridge's output handler
// is process-global (it is swapped for a capturing one during the parse and
// restored afterwards).
#pragma once

#include <string>
#include <vector>

#include "wmr/robot_parameters.hpp"

namespace wmr {
namespace io {

/// A URDF robot reduced to the paper's model.
struct UrdfRobot {
  RobotParameters<double> params;     ///< Table-1 style parameters
  std::string right_wheel_joint;      ///< joint name of the right (-y) drive wheel
  std::string left_wheel_joint;       ///< joint name of the left (+y) drive wheel
  std::vector<std::string> warnings;  ///< e.g. physically impossible values
};

/// Result of loading: when ok is false, `error` holds one readable line that
/// starts with the file (or source) name, and `robot` is default-constructed
/// (no warnings).
struct UrdfLoadResult {
  bool ok = false;
  UrdfRobot robot;
  std::string error;
};

/// Reads and interprets the URDF file at `path` (the path, as given, names the
/// file in messages). Never throws.
UrdfLoadResult load_urdf_file(const std::string& path) noexcept;

/// Interprets URDF text; `source_name` names it in messages. Never throws.
UrdfLoadResult load_urdf_string(const std::string& xml, const std::string& source_name = "<string>") noexcept;

}  // namespace io
}  // namespace wmr
