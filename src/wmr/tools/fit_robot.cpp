// --fit-robot auto (fit_robot.hpp; the rule and its measurements are in
// docs/FIT_ROBOT.md).
//
// WHY this rule. The paper's Section 4 scenario is sized for Table 1's robot
// (b = 0.3 m, r = 0.15 m, 14 kg, no motor limit): targets 2.5-4 m away moving at
// 0.75-1.1 m/s, slips of up to 0.2 m/s, a disturbance of up to 4 N m. A robot
// other than Table 1's needs the same *task* in its own units:
//   * size S = b / b_T1: the path (and the start offset, which scale() keeps
//     about the origin) and the look-ahead C grow with the track width, the
//     length that sets how sharply the robot can turn;
//   * speed: the wheel speed the path asks for, (|p_D'| + b |w_D|) / r, is at
//     most kSpeedFraction of the motor's no-load speed omega_0 (the path runs
//     R times slower; never faster than the paper's, R <= 1), leaving the rest
//     to catch up the initial offset and to reject errors. No motor speed
//     known: keep the time scale (R = 1, speeds x S);
//   * slips are a slip *ratio* of the rolling speed: their rates scale with the
//     path's speed (x S R);
//   * disturbance: its peak is kDisturbanceFraction of the stall torque (never
//     more than the paper's), so the motor keeps most of its torque for
//     tracking. No stall torque known: the paper's push per kg, x (m r)/(m r)_T1;
//   * the controller's torque limit is not the fit's: --tau-max auto gives
//     every robot its default (robot_limits.hpp: motors, traction, tipping);
//   * Lambda (1/s) sets the approach speed Lambda |e| the sliding surface asks
//     for; it is lowered so that Lambda |e(0)| fits into the speed left over by
//     the path (at most the paper's 2). K, Gamma, sigma and the input scales are
//     kept: the law tau = Mhat h^-1 (-K s - fhat) already carries the robot's
//     inertia (Mhat = 0.8 M of this robot), K is a rate (1/s), and the
//     networks' inputs (wheel rates, kappa) stay of the paper's order because
//     the path's wheel speeds do.
#include "wmr/tools/fit_robot.hpp"

#include "wmr/tools/registry.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <cstdio>

#include "wmr/tools/config_file.hpp"
#include "wmr/disturbance.hpp"
#include "wmr/trajectory.hpp"

namespace wmr {

bool is_table1(const RobotParameters<double>& p) noexcept {
  const RobotParameters<double> t = RobotParameters<double>::table1();
  return p.m_G == t.m_G && p.I_G == t.I_G && p.a == t.a && p.m_W == t.m_W && p.I_W == t.I_W && p.I_D == t.I_D &&
         p.b == t.b && p.r == t.r;
}

PathPeaks path_peaks(const Scenario& s) {
  PathPeaks pk;
  if (s.trajectory == TrajectoryKind::Spline) return pk;
  const Trajectory<double> traj = Trajectory<double>::of(s.trajectory, s.traj);
  const double h = 0.01;
  const long n = std::max(1L, static_cast<long>(std::ceil(s.duration / h)));
  const double b = s.robot.equivalent_drive().b;  // a skid-steer robot turns as its equivalent drive
  for (long i = 0; i <= n; ++i) {
    const TrajectoryPoint<double> q = traj(static_cast<double>(i) * h);
    const double v = q.pd.norm();
    const double w = v > 1e-12 ? std::abs(q.pd[0] * q.pdd[1] - q.pd[1] * q.pdd[0]) / (v * v) : 0.0;
    pk.speed = std::max(pk.speed, v);
    pk.wheel_speed = std::max(pk.wheel_speed, (v + b * w) / s.robot.r);
  }
  return pk;
}

double disturbance_peak(const Scenario& s) {
  if (s.disturbance == DisturbanceKind::None) return 0;
  double k = s.disturbance_scale;
  if (s.disturbance == DisturbanceKind::PerKg) {
    const RobotParameters<double> t1 = RobotParameters<double>::table1();
    const RobotParameters<double> p = s.robot.equivalent_drive();
    k *= (p.m_G + 2 * p.m_W) * p.r / ((t1.m_G + 2 * t1.m_W) * t1.r);
  }
  return 4.0 * k;  // the paper's tau_d peaks at 3 + 1 N m (right wheel)
}

namespace {

/// %.3g, but never a decimal comma: std::to_chars ignores the C locale, which
/// an embedding program (Python's locale.setlocale) may have changed.
std::string g3(double v) {
  char b[32];
  const std::to_chars_result r = std::to_chars(b, b + sizeof b, v, std::chars_format::general, 3);
  return std::string(b, r.ptr);
}

/// The smaller eigenvalue of M = [[m11, m12], [m12, m11]] (kg m^2): the yaw mode.
double soft_mode(const RobotParameters<double>& p) {
  const ReducedDynamics<double> d = ReducedDynamics<double>::from(p);
  return d.m11 - std::abs(d.m12);
}

}  // namespace

FitReport fit_robot(Scenario& s, const FitInputs& given) {
  FitReport rep;
  if (s.fit_robot == FitRobot::Off || is_table1(s.robot)) return rep;
  const RobotParameters<double> t1 = RobotParameters<double>::table1();
  const RobotParameters<double> p = s.robot.equivalent_drive();  // what the controllers see
  const bool stall_known = std::isfinite(s.motor.stall_torque);
  const bool speed_known = std::isfinite(s.motor.no_load_speed);
  const bool path = s.trajectory != TrajectoryKind::Spline;  // a user's path is in the user's units
  std::string out = "fit-robot:";
  auto add = [&out](const std::string& part) { out += (out.back() == ':' ? " " : ", ") + part; };

  // Size.
  const double S = p.b / t1.b;
  if (path && !given.has("traj-scale")) {
    s.traj.scale *= S;
    add("path x" + g3(S) + " in size (b " + g3(p.b) + " m / " + g3(t1.b) + " m)");
  }
  if (!given.has("lookahead")) {
    s.C = std::max(s.C * S, 0.06);
    add("look-ahead C " + g3(s.C) + " m");
  }

  // Speed.
  double speed_factor = path && !given.has("traj-scale") ? S : 1.0;
  if (path && !given.has("traj-rate")) {
    if (speed_known) {
      const PathPeaks pk = path_peaks(s);
      const double R =
          pk.wheel_speed > 0 ? std::min(1.0, fit::kSpeedFraction * s.motor.no_load_speed / pk.wheel_speed) : 1.0;
      s.traj.rate *= R;
      speed_factor *= R;
      const PathPeaks now = path_peaks(s);
      add("x" + g3(speed_factor) + " in speed (R " + g3(R) + ": peak " + g3(now.speed) + " m/s, wheel " +
          g3(now.wheel_speed) + " rad/s = " + g3(now.wheel_speed / s.motor.no_load_speed) + " of the " +
          g3(s.motor.no_load_speed) + " rad/s no-load speed)");
    } else {
      add("x" + g3(speed_factor) + " in speed (no motor speed known: the paper's time scale)");
    }
  }
  // The prescribed slip is the paper plant's only: on MuJoCo the slip comes
  // from the floor (and --slip-scale is refused there).
  if (s.slip && !tools::plant_traits(s.plant).friction_slip && !given.has("slip-scale") && speed_factor != 1.0) {
    s.slip_scale *= speed_factor;
    add("slips x" + g3(speed_factor));
  }

  // Disturbance: as hard for this robot, relative to its path, as the paper's
  // is for Table 1's robot on its path. tau_d moves the wheels at tau_d / M, the
  // softer mode of M (the yaw mode, eigenvalue m11 - |m12|) the most; the path's
  // wheel accelerations scale as (peak wheel speed ratio) x R. So
  //   k = [lambda_min(M) / lambda_min(M_T1)] x [W / W_T1] x R,
  // capped so that the peak is at most kDisturbanceFraction of the stall torque
  // and never above the paper's (k <= 1).
  if (s.disturbance == DisturbanceKind::Paper && !given.has("disturbance") && !given.has("disturbance-scale")) {
    Scenario paper;  // the paper's scenario on Table 1's robot, same shape and duration
    paper.trajectory = s.trajectory;
    paper.traj = s.traj;
    paper.traj.scale = paper.traj.rate = 1;
    paper.duration = s.duration;
    const double w_paper = path ? path_peaks(paper).wheel_speed : 0.0;
    const double w_fit = path ? path_peaks(s).wheel_speed : 0.0;
    const double q = w_paper > 0 ? (w_fit / w_paper) * s.traj.rate : 1.0;
    const double lam = soft_mode(p) / soft_mode(t1);
    double k = std::min(1.0, lam * q);
    std::string why = "x" + g3(lam) + " for the inertia, x" + g3(q) + " for the path";
    if (stall_known && 4.0 * k > fit::kDisturbanceFraction * s.motor.stall_torque) {
      k = fit::kDisturbanceFraction * s.motor.stall_torque / 4.0;
      why = "capped at " + g3(fit::kDisturbanceFraction) + " of the stall torque";
    }
    s.disturbance_scale *= k;
    add("disturbance x" + g3(k) + " (" + why + "; peak " + g3(disturbance_peak(s)) + " N m" +
        (stall_known ? " = " + g3(disturbance_peak(s) / s.motor.stall_torque) + " of the " + g3(s.motor.stall_torque) +
                           " N m stall torque)"
                     : ")"));
  }

  // Lambda: a rate, so the paper's on the paper's time scale -- R times slower
  // with the path, never faster than the paper's -- and at most sqrt(a_max / L),
  // the bandwidth at which correcting an error of the path's size L
  // (kPathSize x --traj-scale) takes all the acceleration a_max = 2 tau / (r m)
  // the torque limit gives. Not from the start's distance (the rule before issue
  // 22, which set TurtleBot3 Waffle's Lambda to 0.069 1/s and lost the line): the
  // approach from far is the any-start supervisor's and the torque limit's.
  if (path && !given.has("lambda")) {
    const double lam0 = std::min(s.gain("lambda", 0), s.gain("lambda", 1));
    const double R = s.traj.rate;
    const double tau = s.torque_limit();
    const double a_max =
        std::isfinite(tau) ? 2.0 * tau / (p.r * (p.m_G + 2.0 * p.m_W)) : std::numeric_limits<double>::infinity();
    const double L = fit::kPathSize * s.traj.scale;
    const double by_rate = lam0 * std::min(1.0, R), by_accel = std::sqrt(a_max / L);
    const double lam = std::min(by_rate, by_accel);
    if (lam < s.gain("lambda", 0) || lam < s.gain("lambda", 1)) {
      // K: with s = e' + Lambda e and s' = -K s + (f - fhat), a constant
      // unlearned f leaves e = f / (K Lambda); keep the paper's K Lambda
      // (the error's static stiffness) when Lambda is lowered, with K at most
      // kMaxK (K dt = 0.1 at 1 kHz).
      if (!given.has("gain-k")) {
        const double k0 = std::min(s.gain("gain-k", 0), s.gain("gain-k", 1));
        const double K = std::min(fit::kMaxK, std::max(k0, k0 * lam0 / lam));
        s.set_gain("gain-k", K);
        add("K " + g3(K) + " 1/s (K Lambda " + g3(K * lam) + " 1/s^2)");
      }
      s.set_gain("lambda", lam);
      add("Lambda " + g3(lam) + " 1/s (" +
          (by_rate <= by_accel ? "the paper's x R " + g3(R)
                               : "sqrt(a_max / L): a_max " + g3(a_max) + " m/s^2 at the " + g3(tau) +
                                     " N m torque limit, L " + g3(L) + " m") +
          ")");
    }
  }
  add("Gamma, sigma, input scales kept");
  rep.applied = true;
  rep.summary = out;
  return rep;
}

FitInputs fit_inputs_from_command_line(int argc, const char* const* argv, const std::string& config) {
  FitInputs in;
  for (int i = 1; i < argc; ++i) {
    if (!argv[i]) continue;
    std::string a = argv[i];
    if (a == "--") break;
    if (a.size() < 3 || a.compare(0, 2, "--") != 0) continue;
    a = a.substr(2);
    const std::size_t eq = a.find('=');
    if (eq != std::string::npos) a.resize(eq);
    in.given.insert(a);
  }
  if (!config.empty()) {
    const Result<std::vector<config::Entry>> file = config::read(config, config::Shape::Scalar);
    if (file.ok())
      for (const config::Entry& e : file.value()) in.given.insert(e.key);
  }
  return in;
}

}  // namespace wmr
