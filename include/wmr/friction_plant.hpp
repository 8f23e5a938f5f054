// A friction-limited plant (--plant friction, docs/MODEL.md 13): the robot as a
// planar rigid body whose wheels slip because the floor cannot carry the
// traction, not because a signal says so. Fast and deterministic (RK4 at a
// fixed substep), for tests and Monte Carlo; the physics engine beside it is
// the MuJoCo plant (src/wmr/mujoco).
//
// Bodies: the platform (m_G at G, a ahead of the axle midpoint M, yaw inertia
// I_G) and the two drive wheels (m_W at (0, -+b), spin inertia I_W about the
// axle, I_D about a diameter), one rigid body in the plane with velocity
// (u, v) of M in the body frame (v, the lateral velocity, is a state, not a
// constraint) and yaw rate w; each wheel spins at phidot_i. With
//   m = m_G + 2 m_W,  x_c = m_G a / m,  I_M = I_G + m_G a^2 + 2 (I_D + m_W b^2):
//   m (u' - v w - x_c w^2)      = F_xR + F_xL
//   m v' + m x_c w'             = F_yR + F_yL - m u w
//   m x_c v' + I_M w'           = b (F_xR - F_xL) - m x_c u w
//   I_W phidot_i'               = tau_i - tau_d,i - r F_xi           (tau_d as in eq. 13)
// (with no slip this is eq. (13)'s robot: I_w = m_W r^2 + I_W, yaw I_G + 2 I_D).
// Contact: wheel i's contact point slides at c_i = (u_i - r phidot_i, v),
// u_R = u + b w, u_L = u - b w (the right wheel on the -y side). The ground
// force opposes it with a regularised Coulomb law (isotropic, combined slip):
//   F_i = -mu_i N_i tanh(|c_i| / s0) c_i / |c_i|        (saturates at mu_i N_i)
// s0 (m/s) is the slip speed at which the force reaches tanh(1) = 76% of mu N.
// Normal loads (quasi-static; the centre of mass at axle height, h = r, so
// the acceleration gives no pitch moment about the axle): the supports
// besides the wheels are the robot's casters at caster_front (> 0) and
// caster_back (< 0); the wheel torques' reaction T = tau_R + tau_L pitches the
// platform nose-up, so the moment the casters must carry about the axle is
//   P = m_G g a - T:   P >= 0: N_front = P / caster_front,  P < 0: N_back = P / caster_back,
// the wheels carry the rest, W = m g - N_front - N_back, shifted by the
// lateral load transfer of the cornering acceleration u w:
//   N_R = W/2 + m u w h / (2b),  N_L = W/2 - m u w h / (2b).
// A load that reaches zero (P > 0 with no front caster or P < 0 with no back
// caster: the robot pitches onto nothing; W <= 0: it noses over onto a caster
// and lifts its wheels; one wheel's load <= 0: it lifts) is a failure: the
// plant reports it (failure()) and the run ends as diverged.
// Friction per floor region: mu = floor_friction, or patch_friction where the
// wheel's contact point is inside the band patch_x0 <= x <= patch_x1.
//
// The plant state (plant.hpp's layout, what loops log): x, y, theta of M,
// phidot_R, phidot_L, and the slip integrated to metres with the MuJoCo
// plant's convention gammadot_i = u_i - r phidot_i (ground minus rim),
// etadot = v. Integration (docs/MODEL.md 13.1): RK4 with n substeps per
// control period where n from the stiffest contact mode (the slip dynamics,
// rate mu N / s0 times r^2 / I_W + 1/m + 2 b^2 / I_M; h * rate <= 1, RK4 is
// stable to 2.78) is at most kMaxRk4Substeps; a stiffer robot (a light wheel:
// TurtleBot3, Kobuki, most of the gallery) is stepped instead by ROS2, the
// linearly implicit two-stage Rosenbrock-W method of Verwer, Spee, Blom and
// Hundsdorfer (SIAM J. Sci. Comput. 20(4), 1999), order 2 for any Jacobian
// and L-stable with the exact one, with the contact forces' Jacobian in the
// velocities (u, v, w, phidot_R, phidot_L) as its W: kImplicitSubsteps
// substeps (more where dt > 1 ms: at most 0.25 ms each), whatever the stiffness.
// Per substep, with Mass the velocities' mass matrix and A = sum over the
// contacts of G^T (dF/dg) G (g the contact's sliding velocity, G = dg/dz):
//   (Mass + gamma h A) k1_z = Mass f_z(y_n),             gamma = 1 + 1/sqrt(2)
//   (Mass + gamma h A) k2_z = Mass (f_z(y_n + h k1) - 2 k1_z)
//   y_n+1 = y_n + 3/2 h k1 + 1/2 h k2   (the other states: k = f, Heun's)
//
// A skid-steer robot (RobotParameters::wheels_per_side = n > 1, docs/MODEL.md
// 17): n wheels per side at x_j (body frame, relative to M), each side's
// wheels turning together (spin inertia n I_W per side), the body's mass
// m = m_G + 2 n m_W, x_c = (m_G a + 2 m_W sum x_j) / m, I_M = I_G + m_G a^2 +
// 2 sum_j (I_D + m_W (b^2 + x_j^2)). Wheel (i, j) slides at
// c_ij = (u_i - r phidot_i, v + x_j w) under the same law with its own load
// and floor; the lateral parts (v + x_j w: the skid of a turn) resist the
// yaw with the moment sum x_j F_y,ij. No casters: the wheels carry the
// pitch moment P = m g x_c - T, distributed as on equal springs,
//   N_ij = W_i / n + P x_j / (2 sum_j x_j^2),  W_R,L = W/2 +- m a_y h / (2b);
// P beyond W x_front (W x_rear) tips the robot over its front (rear) wheels
// (PitchDown, RearUp), any other load <= 0 lifts a wheel (WheelLift).
// normal_loads() gives each side's sum. What the loop sees is the equivalent
// differential drive's (RobotParameters::equivalent_drive(), half track
// chi b): parameters() is it, the slip rates are u +- chi b w - r phidot_i.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "wmr/eigen_config.hpp"  // before Eigen: its asserts routed (Debug without a heap)
#include <Eigen/Cholesky>

#include "wmr/config_error.hpp"
#include "wmr/disturbance.hpp"
#include "wmr/field.hpp"
#include "wmr/bearing_friction.hpp"
#include "wmr/motor.hpp"
#include "wmr/paper_values.hpp"
#include "wmr/plant.hpp"
#include "wmr/plant_concept.hpp"
#include "wmr/robot_limits.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/tracking.hpp"
#include "wmr/types.hpp"

namespace wmr {

/// The floor: friction per region and the contact law's slip scale.
template <class Scalar>
struct FrictionFloor {
  Scalar floor_friction{Scalar(kNominalFriction)};  ///< mu of the floor (robot_limits.hpp)
  Scalar patch_friction{Scalar(kBandFriction)};     ///< mu of the band
  Scalar patch_x0{0}, patch_x1{0};                  ///< the band across the path; x0 == x1: none
  Scalar slip_scale{Scalar(0.02)};                  ///< s0 of the friction law (m/s)
  Scalar g{Scalar(9.81)};                           ///< gravity (m/s^2)
  bool has_patch() const noexcept { return patch_x1 > patch_x0; }

  /// Its fields a user sets, declared once (field.hpp): the tools' --floor-friction,
  /// --patch-friction (the band's place, slip_scale and g are the run's).
  template <class Self, class Visit>
  static void visit_fields(Self& c, Visit&& visit) {
    visit(c.floor_friction, FieldSpec{"floor-friction", "MU", "MU", "", "the floor's sliding friction coefficient", 0,
                                      100, true, 0, 0, false});
    visit(c.patch_friction,
          FieldSpec{"patch-friction", "MU", "MU", "", "the low-friction band's sliding friction coefficient", 0, 100,
                    true, 0, 0, false});
  }

  Scalar mu_at(Scalar x) const noexcept {
    return (has_patch() && x >= patch_x0 && x <= patch_x1) ? patch_friction : floor_friction;
  }
};

/// Quasi-static normal loads (N) of the two wheels and the casters.
template <class Scalar>
struct NormalLoads {
  Scalar right{0}, left{0}, caster{0};
  SupportFailure failure{SupportFailure::None};
};

/// The loads of the comment at the top for wheel torques T = tau_R + tau_L
/// and cornering acceleration a_y = u w, which the ground can give only up
/// to mu W / m (the lateral forces sum to at most mu W): |a_y| is clamped
/// there, mu the larger of the wheels' (a skidding robot does not tip).
template <class Scalar>
NormalLoads<Scalar> normal_loads(const RobotParameters<Scalar>& p, Scalar g, Scalar T, Scalar a_y,
                                 Scalar mu = std::numeric_limits<Scalar>::infinity()) noexcept {
  NormalLoads<Scalar> n;
  const Scalar m = p.m_G + Scalar(2) * p.m_W;
  const Scalar P = p.m_G * g * p.a - T;
  if (P > 0) {
    if (p.caster_front > 0) {
      n.caster = P / p.caster_front;
    } else {
      n.failure = SupportFailure::PitchDown;
    }
  } else if (P < 0) {
    if (p.caster_back < 0) {
      n.caster = P / p.caster_back;
    } else {
      n.failure = SupportFailure::RearUp;
    }
  }
  const Scalar W = m * g - n.caster;
  const Scalar a_max = W > 0 ? mu * W / m : Scalar(0);
  const Scalar ay = a_y > a_max ? a_max : (a_y < -a_max ? -a_max : a_y);
  const Scalar dN = m * ay * p.r / (Scalar(2) * p.b);
  n.right = W / 2 + dN;
  n.left = W / 2 - dN;
  if (n.failure == SupportFailure::None) {
    if (!(W > 0)) {
      n.failure = SupportFailure::NoseOver;
    } else if (!(n.right > 0 && n.left > 0)) {
      n.failure = SupportFailure::WheelLift;
    }
  }
  return n;
}

/// What the wheel loads of a skid-steer robot need of its layout, computed once
/// (the plant keeps it; every RHS evaluation uses it).
template <class Scalar>
struct SkidLayout {
  int n{1};                ///< wheels per side
  Scalar m{};              ///< m_G + 2 n m_W
  Scalar moment{};         ///< m_G a + 2 m_W sum x_j: the weights' first moment about M per g
  Scalar x_mean{};         ///< mean x_j
  Scalar spread{};         ///< sum (x_j - x_mean)^2
  Scalar front{}, rear{};  ///< the foremost and rearmost x_j
  static SkidLayout of(const RobotParameters<Scalar>& p) noexcept {
    SkidLayout l;
    l.n = std::min(std::max(p.wheels_per_side, 1), RobotParameters<Scalar>::kMaxWheelsPerSide);
    Scalar sum_x = 0;
    for (int j = 0; j < l.n; ++j) sum_x += p.wheel_x[j];
    l.x_mean = sum_x / Scalar(l.n);
    for (int j = 0; j < l.n; ++j) l.spread += (p.wheel_x[j] - l.x_mean) * (p.wheel_x[j] - l.x_mean);
    l.m = p.m_G + Scalar(2 * l.n) * p.m_W;
    l.moment = p.m_G * p.a + Scalar(2) * p.m_W * sum_x;
    l.front = p.front_wheel_x();
    l.rear = p.rear_wheel_x();
    return l;
  }
};

/// The loads of a skid-steer robot's wheels (the comment at the top): N[i][j]
/// of side i (0: right) wheel j, the sums of each side in the result with the
/// failure, if any. a_y clamped as in normal_loads().
template <class Scalar>
NormalLoads<Scalar> skid_normal_loads(const RobotParameters<Scalar>& p, const SkidLayout<Scalar>& l, Scalar g, Scalar T,
                                      Scalar a_y, Scalar mu,
                                      Scalar (&N)[2][RobotParameters<Scalar>::kMaxWheelsPerSide]) noexcept {
  NormalLoads<Scalar> out;
  const Scalar W = l.m * g;
  const Scalar P = g * l.moment - T;
  const Scalar beta = (P - W * l.x_mean) / (Scalar(2) * l.spread);
  const Scalar a_max = mu * W / l.m;
  const Scalar ay = a_y > a_max ? a_max : (a_y < -a_max ? -a_max : a_y);
  const Scalar dN = l.m * ay * p.r / (Scalar(2) * p.b);
  const Scalar side[2] = {W / 2 + dN, W / 2 - dN};
  bool lifted = false;
  for (int i = 0; i < 2; ++i) {
    Scalar total = 0;
    for (int j = 0; j < l.n; ++j) {
      N[i][j] = side[i] / Scalar(l.n) + beta * (p.wheel_x[j] - l.x_mean);
      total += N[i][j];
      lifted = lifted || !(N[i][j] > 0);
    }
    (i == 0 ? out.right : out.left) = total;
  }
  if (P > W * l.front) {
    out.failure = SupportFailure::PitchDown;
  } else if (P < W * l.rear) {
    out.failure = SupportFailure::RearUp;
  } else if (lifted) {
    out.failure = SupportFailure::WheelLift;
  }
  return out;
}

/// The regularised Coulomb law: the force (per unit mu N) along the sliding
/// velocity for a sliding speed q >= 0, divided by q: tanh(q / s0) / q
/// (1 / s0 at q = 0). F = -mu N * friction_gain(|c|) * c.
template <class Scalar>
Scalar friction_gain(Scalar q, Scalar s0) noexcept {
  const Scalar z = q / s0;
  if (z < Scalar(1e-4)) return (Scalar(1) - z * z / 3) / s0;  // tanh(z)/z, to round-off
  return std::tanh(z) / q;
}

/// How the friction plant integrates a control period (the top; docs/MODEL.md 13.1).
enum class FrictionIntegrator : std::uint8_t {
  Auto,  ///< RK4 where its stability needs at most kMaxRk4Substeps substeps, else ROS2
  Rk4,   ///< RK4 always (substeps: as many as its stability needs, unless given)
  Ros2,  ///< ROS2 always
};

template <class Scalar>
struct FrictionPlantConfig {
  RobotParameters<Scalar> robot = RobotParameters<Scalar>::table1();
  FrictionFloor<Scalar> floor{};
  Scalar dt{Scalar(paper::kDt)};  ///< control period (s)
  Disturbance<Scalar> disturbance = Disturbance<Scalar>::none();
  MotorLimits<Scalar> motor = MotorLimits<Scalar>::none();
  BearingFriction<Scalar> bearing =
      BearingFriction<Scalar>::none();  ///< the wheels' (unmodelled; bearing_friction.hpp)
  /// The integrator and its substeps per control period (0: the method's own count, the top):
  /// for convergence studies; the defaults are what every run uses.
  FrictionIntegrator integrator{FrictionIntegrator::Auto};
  int substeps{0};
  /// ROS2's error estimate (m/s: the largest velocity of the step's difference from a first-order
  /// step) above which a substep is halved (at most 10 times): where a wheel breaks loose or grips
  /// again. Infinity: never (the fixed-step method, for its convergence order).
  Scalar ros2_tolerance{Scalar(1e-4)};
  static constexpr int kMaxGivenSubsteps = 1 << 16;

  /// The first problem, or ConfigError::None: the robot valid with I_W > 0
  /// (a wheel without spin inertia has no slip dynamics) and statically
  /// stable on its casters, frictions > 0, slip scale > 0, dt > 0, g > 0.
  ConfigError check() const noexcept {
    const ConfigError e = robot.check();
    if (e != ConfigError::None) return e;
    const Scalar all[] = {
        floor.floor_friction, floor.patch_friction, floor.patch_x0, floor.patch_x1, floor.slip_scale, floor.g, dt};
    for (Scalar v : all)
      if (!std::isfinite(v)) return ConfigError::NonFinite;
    if (!(dt > 0)) return ConfigError::NonPositiveDt;
    if (!(robot.I_W > 0)) return ConfigError::NegativeInertia;
    if (!robot.statically_stable()) return ConfigError::CasterSide;
    if (!(floor.floor_friction > 0 && floor.patch_friction > 0 && floor.slip_scale > 0 && floor.g > 0))
      return ConfigError::NonPositiveBound;
    if (substeps < 0 || substeps > kMaxGivenSubsteps || !(ros2_tolerance > 0)) return ConfigError::NonPositiveBound;
    return check_bearing(bearing);
  }
};

template <class Scalar_>
class FrictionPlant {
 public:
  using Scalar = Scalar_;
  using State = StateVector<Scalar>;
  using Config = FrictionPlantConfig<Scalar>;
  /// RK4 while the stiffest mode needs at most this many substeps (Table 1: 3, bit for bit as before).
  static constexpr int kMaxRk4Substeps = 4;
  /// ROS2's substeps per control period of 1 ms (each at most kImplicitStep long).
  static constexpr int kImplicitSubsteps = 4;
  static constexpr double kImplicitStep = 0.25e-3;  ///< s
  /// How many times ROS2 may halve a substep (FrictionPlantConfig::ros2_tolerance).
  static constexpr int kMaxHalvings = 10;
  /// The RK4 bound before ROS2 took over: it no longer limits anything.
  [[deprecated("no longer a bound: ROS2 steps a stiff robot (kImplicitSubsteps)")]] static constexpr int kMaxSubsteps =
      256;

  FrictionPlant() noexcept : FrictionPlant(Config{}) {}
  /// The plant at x0 (plant.hpp's layout; wheels rolling at x0[3], x0[4], the
  /// body moving as they roll). A bad configuration (check()) still gives a
  /// plant that steps finitely; callers check config().check() first.
  explicit FrictionPlant(const Config& c, const State& x0 = State::Zero()) noexcept : cfg_(c) {
    const RobotParameters<Scalar>& p = cfg_.robot;
    n_wheels_ = std::min(std::max(p.wheels_per_side, 1), RobotParameters<Scalar>::kMaxWheelsPerSide);
    drive_ = p.equivalent_drive();
    layout_ = SkidLayout<Scalar>::of(p);
    reach_ = p.b;
    for (int j = 0; j < n_wheels_; ++j) reach_ = std::max(reach_, std::abs(p.wheel_x[j]) + p.b);
    const Scalar mu = std::max(cfg_.floor.floor_friction, cfg_.floor.has_patch() ? cfg_.floor.patch_friction : 0);
    Scalar rate_per_s0;
    if (n_wheels_ == 1) {
      m_ = p.m_G + Scalar(2) * p.m_W;
      x_c_ = p.m_G * p.a / m_;
      I_M_ = p.I_G + p.m_G * p.a * p.a + Scalar(2) * (p.I_D + p.m_W * p.b * p.b);
      I_W_ = std::max(p.I_W, std::numeric_limits<Scalar>::min());
      // The stiffest contact mode, at the largest mu and the whole weight on one wheel.
      rate_per_s0 =
          mu * m_ * cfg_.floor.g * (p.r * p.r / I_W_ + Scalar(1) / m_ + Scalar(2) * p.b * p.b / I_M_ + Scalar(2) / m_);
    } else {
      const Scalar n = Scalar(n_wheels_);
      Scalar sum_x = 0, wheels_yaw = 0, x2max = 0;
      for (int j = 0; j < n_wheels_; ++j) {
        const Scalar x = p.wheel_x[j];
        sum_x += x;
        wheels_yaw += p.I_D + p.m_W * (p.b * p.b + x * x);
        x2max = std::max(x2max, x * x);
      }
      m_ = p.m_G + Scalar(2) * n * p.m_W;
      x_c_ = (p.m_G * p.a + Scalar(2) * p.m_W * sum_x) / m_;
      I_M_ = p.I_G + p.m_G * p.a * p.a + Scalar(2) * wheels_yaw;
      I_W_ = std::max(n * p.I_W, std::numeric_limits<Scalar>::min());  // a side's wheels turn together
      // The whole weight on one side's wheels, on one wheel for the body's modes.
      rate_per_s0 = mu * m_ * cfg_.floor.g *
                    (p.r * p.r / I_W_ + Scalar(1) / m_ + Scalar(2) * (p.b * p.b + x2max) / I_M_ + Scalar(2) / m_);
    }
    const Scalar det = m_ * I_M_ - m_ * x_c_ * m_ * x_c_;  // > 0: I_M > m x_c^2 (parallel axes)
    inv_det_ = Scalar(1) / det;
    s0_ = cfg_.floor.slip_scale;
    const Scalar need = cfg_.dt * rate_per_s0 / s0_;  // RK4's substeps for h * rate <= 1
    implicit_ = cfg_.integrator == FrictionIntegrator::Ros2 ||
                (cfg_.integrator == FrictionIntegrator::Auto && !(need <= Scalar(kMaxRk4Substeps)));
    if (cfg_.substeps > 0) {
      n_sub_ = std::min(cfg_.substeps, Config::kMaxGivenSubsteps);
    } else if (!implicit_) {
      n_sub_ = need <= Scalar(Config::kMaxGivenSubsteps) ? std::max(1, static_cast<int>(std::ceil(need)))
                                                         : Config::kMaxGivenSubsteps;
    } else {  // stiff: ROS2 (the top), at most kImplicitStep a substep
      const Scalar per = std::ceil(cfg_.dt / Scalar(kImplicitStep) - Scalar(1e-9));
      n_sub_ = std::isfinite(per) && per > Scalar(kImplicitSubsteps)
                   ? static_cast<int>(std::min(per, Scalar(Config::kMaxGivenSubsteps)))
                   : kImplicitSubsteps;
    }
    h_ = cfg_.dt / Scalar(n_sub_);
    mass_.setZero();
    mass_(0, 0) = m_;
    mass_(1, 1) = m_;
    mass_(1, 2) = mass_(2, 1) = m_ * x_c_;
    mass_(2, 2) = I_M_;
    mass_(3, 3) = mass_(4, 4) = I_W_;
    reset(x0);
  }

  void reset(const State& x0 = State::Zero()) noexcept {
    const RobotParameters<Scalar>& p = drive_;
    y_.setZero();
    y_[0] = x0[state::kX];
    y_[1] = x0[state::kY];
    y_[2] = x0[state::kTheta];
    y_[6] = x0[state::kPhidotR];
    y_[7] = x0[state::kPhidotL];
    y_[3] = p.r * (y_[6] + y_[7]) / 2;
    y_[5] = p.r * (y_[6] - y_[7]) / (Scalar(2) * drive_.b);  // rolling as the equivalent drive (chi b)
    y_[8] = x0[state::kGammaR];
    y_[9] = x0[state::kGammaL];
    y_[10] = x0[state::kEta];
    k_ = 0;
    steps_taken_ = 0;
    failure_ = SupportFailure::None;
    unchecked_ = false;
    tau_.setZero();
    refresh();
  }

  /// measure() is the true measurement and true_heading() its heading_cs (plant_concept.hpp).
  static constexpr bool kMeasureIsTruth = true;
  Measurement<Scalar> measure() noexcept { return meas_; }
  Measurement<Scalar> true_measurement() noexcept { return meas_; }

  /// Hold tau over one control period (zero-order hold; the motor envelope
  /// and tau_d at every RK4 stage), n substeps of RK4.
  void advance(const ControlVector<Scalar>& tau) noexcept {
    tau_ = tau;
    const Scalar t0 = time();
    for (int i = 0; i < n_sub_; ++i) {
      const Scalar t = t0 + Scalar(i) * h_;
      if (implicit_) {
        ros2_interval(t, h_, 0);
        continue;
      }
      ++steps_taken_;
      rhs(y_, t, k1_);
      tmp_ = y_ + (h_ / 2) * k1_;
      rhs(tmp_, t + h_ / 2, k2_);
      tmp_ = y_ + (h_ / 2) * k2_;
      rhs(tmp_, t + h_ / 2, k3_);
      tmp_ = y_ + h_ * k3_;
      rhs(tmp_, t + h_, k4_);
      y_ += (h_ / 6) * (k1_ + Scalar(2) * k2_ + Scalar(2) * k3_ + k4_);
      check_support();
    }
    if (unchecked_) check_support();  // ROS2: the period's end state (the others: in ros2_step)
    ++k_;
    refresh();
  }

  Scalar time() const noexcept { return Scalar(k_) * cfg_.dt; }
  std::int64_t steps() const noexcept { return k_; }
  Scalar dt() const noexcept { return cfg_.dt; }
  const State& state() const noexcept { return x_; }
  Vector2<Scalar> true_heading() noexcept { return meas_.heading_cs; }
  const ExogenousSample<Scalar>& true_exogenous() noexcept { return exo_; }
  /// NaN: f of eq. (23) is the analytic model's and does not apply here.
  Vector2<Scalar> true_wheel_acceleration(const ControlVector<Scalar>&) noexcept {
    return Vector2<Scalar>::Constant(std::numeric_limits<Scalar>::quiet_NaN());
  }
  ControlVector<Scalar> true_wheel_torque(const ControlVector<Scalar>& tau) const noexcept {
    return drive_torque(tau, Vector2<Scalar>(y_[6], y_[7]));
  }
  /// The robot the loop sees: the equivalent differential drive (the robot itself for one wheel per side).
  const RobotParameters<Scalar>& parameters() const noexcept { return drive_; }
  const Config& config() const noexcept { return cfg_; }

  /// [N_R, N_L, N_caster] at t_k under the command tau (plant_concept's optional normal_loads());
  /// a skid-steer robot: the sums over each side's wheels, and 0.
  Vector3<Scalar> normal_loads(const ControlVector<Scalar>& tau) const noexcept {
    const NormalLoads<Scalar> n = loads_at(y_, tau, std::cos(y_[2]), std::sin(y_[2]));
    return Vector3<Scalar>(n.right, n.left, n.caster);
  }
  /// The first support failure since reset (None while the robot stands).
  SupportFailure failure() const noexcept { return failure_; }
  int substeps() const noexcept { return n_sub_; }
  /// The integrator's steps since reset (RK4's substeps, or ROS2's, halvings and the tries they
  /// replaced counted): its cost.
  std::int64_t integration_steps() const noexcept { return steps_taken_; }
  /// True when the plant steps with ROS2 (a stiff contact: the top), false with RK4.
  bool implicit() const noexcept { return implicit_; }
  /// The slip scale s0 of the friction law (the floor's).
  Scalar slip_scale() const noexcept { return s0_; }

 private:
  using Y = Eigen::Matrix<Scalar, 11, 1>;  // x y theta u v w phidot_R phidot_L gamma_R gamma_L eta

  using WheelN = Scalar[2][RobotParameters<Scalar>::kMaxWheelsPerSide];
  using Mat5 = Eigen::Matrix<Scalar, 5, 5>;  // over the velocities u v w phidot_R phidot_L (y[3..7])
  using Vec5 = Eigen::Matrix<Scalar, 5, 1>;

  void check_support() noexcept {
    unchecked_ = false;
    if (failure_ == SupportFailure::None) {
      const Vector2<Scalar> cs = heading(y_[2]);
      const NormalLoads<Scalar> n = loads_at(y_, tau_, cs[0], cs[1]);
      if (n.failure != SupportFailure::None) failure_ = n.failure;
    }
  }

  /// cos and sin of theta, computed once for a value: the RHS at a step's start, the support
  /// check and refresh() share them (the same bits as computing them again).
  Vector2<Scalar> heading(Scalar theta) noexcept {
    if (!(theta == cs_theta_)) {
      cs_theta_ = theta;
      cs_ << std::cos(theta), std::sin(theta);
    }
    return cs_;
  }

  /// True when no wheel's contact point can be in the low-friction band with M at x (the wheels
  /// reach at most reach_ from M along x; the margin is far above the rounding of their positions):
  /// mu_at() is then floor_friction for every wheel.
  bool off_band(Scalar x) const noexcept {
    if (!cfg_.floor.has_patch()) return true;
    const Scalar r = reach_ + Scalar(1e-6) * (Scalar(1) + std::abs(x) + reach_);
    return x + r < cfg_.floor.patch_x0 || x - r > cfg_.floor.patch_x1;
  }

  /// tau_d(t), computed once for a time: a substep's end and the next one's start often share it.
  Vector2<Scalar> disturbance_at(Scalar t) noexcept {
    if (!(t == td_t_)) {
      td_t_ = t;
      td_ = cfg_.disturbance(t);
    }
    return td_;
  }

  /// [t, t + hs] by ROS2: one step, or, where its error estimate is above ros2_tolerance (a wheel
  /// breaking loose or gripping again within the step), two halves, each by the same rule.
  void ros2_interval(Scalar t, Scalar hs, int depth) noexcept {
    if (ros2_step(t, hs) <= cfg_.ros2_tolerance || depth >= kMaxHalvings) {
      y_ = y_next_;
      unchecked_ = true;  // its support: checked by the next ros2_step's RHS, or at the period's end
      return;
    }
    ros2_interval(t, hs / 2, depth + 1);
    ros2_interval(t + hs / 2, hs / 2, depth + 1);
  }

  /// One ROS2 step of hs from (t, y_) into y_next_ (the top; W = the contact forces' Jacobian at
  /// y_), returning its error estimate: the largest velocity (m/s; w times b, phidot times r) of
  /// hs/2 (k1 + k2), the step's difference from the first-order y_ + hs k1.
  Scalar ros2_step(Scalar t, Scalar hs) noexcept {
    ++steps_taken_;
    const Scalar gamma = Scalar(1.7071067811865475244);  // 1 + 1/sqrt(2)
    Mat5 A = Mat5::Zero();
    const SupportFailure f = rhs<true>(y_, t, k1_, &A);
    if (unchecked_) {  // y_ is the last accepted state: check_support() as the RHS saw it
      unchecked_ = false;
      if (failure_ == SupportFailure::None) failure_ = f;
    }
    const Eigen::LLT<Mat5> llt(mass_ + (gamma * hs) * A);  // symmetric positive definite: Mass is, A >= 0
    const auto solve = [&](Y& k) {                         // k_z <- (Mass + gamma h A)^-1 Mass k_z
      // Mass k_z by Mass's nonzeros (the dense product adds exact zeros only: the same bits).
      Vec5 b;
      b << m_ * k[3], m_ * k[4] + m_ * x_c_ * k[5], m_ * x_c_ * k[4] + I_M_ * k[5], I_W_ * k[6], I_W_ * k[7];
      k.template segment<5>(3) = llt.solve(b);
    };
    solve(k1_);
    tmp_ = y_ + hs * k1_;
    rhs(tmp_, t + hs, k2_);
    k2_ -= Scalar(2) * k1_;
    solve(k2_);
    y_next_ = y_ + (Scalar(1.5) * hs) * k1_ + (Scalar(0.5) * hs) * k2_;
    const Vec5 e = (hs / 2) * (k1_.template segment<5>(3) + k2_.template segment<5>(3));
    const Scalar b = cfg_.robot.b, r = cfg_.robot.r;
    const Scalar err =
        std::max({std::abs(e[0]), std::abs(e[1]), std::abs(e[2] * b), std::abs(e[3] * r), std::abs(e[4] * r)});
    return err == err ? err : std::numeric_limits<Scalar>::infinity();
  }

  /// Adds G^T D G to A for one contact: g = (sx, -vl) its sliding velocity (rim minus ground
  /// along the heading, minus the ground's lateral), G = dg/d(u v w phidot_R phidot_L) with
  /// rows (-1, 0, -bs, r [side 0], r [side 1]) and (0, -1, -x, 0, 0); D = dF/dg of
  /// F = mu N k(|g|) g: mu N (k I + (k'(q)/q) g g^T), k = friction_gain.
  /// k is friction_gain(q, s0) as the RHS computed it (tanh(z) = k q: no second tanh).
  void add_contact_jacobian(Mat5& A, int side, Scalar bs, Scalar x, Scalar muN, Scalar sx, Scalar vl, Scalar q,
                            Scalar k) const noexcept {
    const Scalar z = q / s0_;
    Scalar kq;  // k'(q) / q
    if (z < Scalar(1e-4)) {
      kq = Scalar(-2) / (Scalar(3) * s0_ * s0_ * s0_);
    } else {
      const Scalar th = k * q;
      kq = (z * (Scalar(1) - th * th) - th) / (q * q * q);
    }
    const Scalar g0 = sx, g1 = -vl;
    const Scalar d00 = muN * (k + kq * g0 * g0), d01 = muN * kq * g0 * g1, d11 = muN * (k + kq * g1 * g1);
    // A += G^T D G, its lower triangle (all the Cholesky factorisation reads), over G's nonzero
    // columns 0, 1, 2 and j = 3 + side: G's rows there are a = (-1, 0, -bs, r) and b = (0, -1, -x, 0),
    // t = G^T D, (t G)_mn = t_m0 a_n + t_m1 b_n. The products with G's zeros and ones are left out:
    // they are exact, so these are the dense product's bits.
    const Scalar t20 = -bs * d00 + -x * d01, t21 = -bs * d01 + -x * d11;  // t_2.
    const Scalar t30 = cfg_.robot.r * d00, t31 = cfg_.robot.r * d01;      // t_j.
    const int j = 3 + side;
    A(0, 0) += d00;
    A(1, 0) += d01;
    A(1, 1) += d11;
    A(2, 0) += -t20;
    A(2, 1) += -t21;
    A(2, 2) += t20 * -bs + t21 * -x;
    A(j, 0) += -t30;
    A(j, 1) += -t31;
    A(j, 2) += t30 * -bs + t31 * -x;
    A(j, j) += t30 * cfg_.robot.r;
  }

  /// What the wheels get for the command tau at wheel rates v (bearing_friction.hpp).
  ControlVector<Scalar> drive_torque(const ControlVector<Scalar>& tau, const Vector2<Scalar>& v) const noexcept {
    return wmr::drive_torque(cfg_.motor, cfg_.bearing, tau, v);
  }

  /// The loads at y under tau; c, s: cos and sin of y's heading.
  NormalLoads<Scalar> loads_at(const Y& y, const ControlVector<Scalar>& tau, Scalar c, Scalar s) const noexcept {
    const ControlVector<Scalar> tw = drive_torque(tau, Vector2<Scalar>(y[6], y[7]));
    if (n_wheels_ > 1) {
      WheelN N;
      return skid_normal_loads(cfg_.robot, layout_, cfg_.floor.g, tw[0] + tw[1], y[3] * y[5], contact_mu(y, c, s), N);
    }
    return wmr::normal_loads(cfg_.robot, cfg_.floor.g, tw[0] + tw[1], y[3] * y[5], contact_mu(y, c, s));
  }

  /// The largest friction coefficient under the wheels at y (c, s: cos and sin of its heading).
  Scalar contact_mu(const Y& y, Scalar c, Scalar sin_theta) const noexcept {
    const Scalar s = sin_theta * cfg_.robot.b;
    if (n_wheels_ == 1) return std::max(cfg_.floor.mu_at(y[0] + s), cfg_.floor.mu_at(y[0] - s));
    if (off_band(y[0])) return cfg_.floor.floor_friction;
    Scalar mu = 0;
    for (int j = 0; j < n_wheels_; ++j) {
      const Scalar x = y[0] + c * cfg_.robot.wheel_x[j];
      mu = std::max(mu, std::max(cfg_.floor.mu_at(x + s), cfg_.floor.mu_at(x - s)));
    }
    return mu;
  }

  /// The state's derivative; kJacobian: also the contacts' G^T D G summed into *A (ros2_step).
  /// Returns the support failure of the loads it used (loads_at's at y under tau_).
  template <bool kJacobian = false>
  SupportFailure rhs(const Y& y, Scalar t, Y& d, Mat5* A = nullptr) noexcept {
    const RobotParameters<Scalar>& p = cfg_.robot;
    const Vector2<Scalar> cs = heading(y[2]);
    const Scalar c = cs[0], s = cs[1];
    const Scalar u = y[3], v = y[4], w = y[5];
    const ControlVector<Scalar> tw = drive_torque(tau_, Vector2<Scalar>(y[6], y[7]));
    const Vector2<Scalar> td = disturbance_at(t);
    SupportFailure failure;
    const Scalar ui[2] = {u + p.b * w, u - p.b * w};
    Scalar Fx[2], Fy[2], yaw_skid = 0;
    if (n_wheels_ == 1) {
      // Contact points in the world: the right wheel at (0, -b) in the body frame.
      const Scalar xc[2] = {y[0] + p.b * s, y[0] - p.b * s};
      const Scalar mu[2] = {cfg_.floor.mu_at(xc[0]), cfg_.floor.mu_at(xc[1])};
      const NormalLoads<Scalar> n = wmr::normal_loads(p, cfg_.floor.g, tw[0] + tw[1], u * w, std::max(mu[0], mu[1]));
      failure = n.failure;
      const Scalar N[2] = {std::max(n.right, Scalar(0)), std::max(n.left, Scalar(0))};
      for (int i = 0; i < 2; ++i) {
        const Scalar sx = p.r * y[6 + i] - ui[i];  // rim minus ground
        const Scalar q = std::sqrt(sx * sx + v * v);
        const Scalar kg = friction_gain(q, s0_);
        const Scalar k = mu[i] * N[i] * kg;
        Fx[i] = k * sx;  // along the heading, on the robot
        Fy[i] = -k * v;
        if constexpr (kJacobian)
          add_contact_jacobian(*A, i, i == 0 ? p.b : -p.b, Scalar(0), mu[i] * N[i], sx, v, q, kg);
        d[6 + i] = (tw[i] - td[i] - p.r * Fx[i]) / I_W_;
        d[8 + i] = -sx;
      }
    } else {
      // Wheel (i, j) at (x_j, -+b) in the body frame, its contact sliding at (u_i - r phidot_i, v + x_j w);
      // the floor under each contact once, the loads with the largest mu (normal_loads' clamp).
      WheelN N, mu;
      Scalar mu_max = 0;
      const bool off = off_band(y[0]);
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < n_wheels_; ++j) {
          mu[i][j] =
              off ? cfg_.floor.floor_friction : cfg_.floor.mu_at(y[0] + c * p.wheel_x[j] + (i == 0 ? p.b : -p.b) * s);
          mu_max = std::max(mu_max, mu[i][j]);
        }
      failure = skid_normal_loads(p, layout_, cfg_.floor.g, tw[0] + tw[1], u * w, mu_max, N).failure;
      const Scalar bd = drive_.b;
      for (int i = 0; i < 2; ++i) {
        const Scalar sx = p.r * y[6 + i] - ui[i];  // rim minus ground
        Fx[i] = 0;
        Fy[i] = 0;
        for (int j = 0; j < n_wheels_; ++j) {
          const Scalar xj = p.wheel_x[j];
          const Scalar vj = v + xj * w;
          const Scalar q = std::sqrt(sx * sx + vj * vj);
          const Scalar kg = friction_gain(q, s0_);
          const Scalar muN = mu[i][j] * std::max(N[i][j], Scalar(0));
          const Scalar k = muN * kg;
          Fx[i] += k * sx;
          Fy[i] -= k * vj;
          yaw_skid -= xj * k * vj;
          if constexpr (kJacobian) add_contact_jacobian(*A, i, i == 0 ? p.b : -p.b, xj, muN, sx, vj, q, kg);
        }
        d[6 + i] = (tw[i] - td[i] - p.r * Fx[i]) / I_W_;
        d[8 + i] = (i == 0 ? u + bd * w : u - bd * w) - p.r * y[6 + i];  // against the equivalent drive
      }
    }
    d[0] = u * c - v * s;
    d[1] = u * s + v * c;
    d[2] = w;
    d[3] = (Fx[0] + Fx[1]) / m_ + v * w + x_c_ * w * w;
    const Scalar rhs_v = Fy[0] + Fy[1] - m_ * u * w;
    const Scalar rhs_w = n_wheels_ == 1 ? p.b * (Fx[0] - Fx[1]) - m_ * x_c_ * u * w
                                        : p.b * (Fx[0] - Fx[1]) + yaw_skid - m_ * x_c_ * u * w;
    d[4] = (I_M_ * rhs_v - m_ * x_c_ * rhs_w) * inv_det_;
    d[5] = (m_ * rhs_w - m_ * x_c_ * rhs_v) * inv_det_;
    d[10] = v;
    return failure;
  }

  void refresh() noexcept {
    const RobotParameters<Scalar>& p = drive_;
    const Vector2<Scalar> cs = heading(y_[2]);
    const Scalar c = cs[0], s = cs[1];
    x_ << y_[0], y_[1], y_[2], y_[6], y_[7], y_[8], y_[9], y_[10];
    meas_.pose << y_[0], y_[1], y_[2];
    meas_.pose_rate << y_[3] * c - y_[4] * s, y_[3] * s + y_[4] * c, y_[5];
    meas_.wheel_rates << y_[6], y_[7];
    meas_.heading_cs << c, s;  // reused by compute_tracking while the heading needs no wrap
    meas_.heading_of = y_[2];
    meas_.has_heading = true;
    exo_.slip.rate << y_[3] + p.b * y_[5] - p.r * y_[6], y_[3] - p.b * y_[5] - p.r * y_[7], y_[4];
    exo_.slip.accel.setZero();
    exo_.tau_d = disturbance_at(time());
    if (n_wheels_ > 1) {
      Scalar skid = 0;
      for (int j = 0; j < n_wheels_; ++j) skid = std::max(skid, std::abs(y_[4] + cfg_.robot.wheel_x[j] * y_[5]));
      exo_.skid = skid;
    }
  }

  Config cfg_;
  RobotParameters<Scalar> drive_{};  // the equivalent differential drive (cfg_.robot for one wheel per side)
  SkidLayout<Scalar> layout_{};      // what the wheel loads need of the layout (more than one wheel a side)
  Scalar m_{}, x_c_{}, I_M_{}, inv_det_{}, I_W_{}, s0_{}, h_{};
  Scalar reach_{};   // the farthest a contact point is from M along x: |x_j| + b
  int n_wheels_{1};  // wheels per side
  int n_sub_{1};
  bool implicit_{false};                                        // ROS2 rather than RK4 (the top)
  bool unchecked_{false};                                       // ROS2: y_ was accepted and its support not yet checked
  Scalar cs_theta_ = std::numeric_limits<Scalar>::quiet_NaN();  // heading(): the last theta, its cos, sin
  Vector2<Scalar> cs_ = Vector2<Scalar>::Zero();
  Scalar td_t_ = std::numeric_limits<Scalar>::quiet_NaN();  // disturbance_at(): the last t, its tau_d
  Vector2<Scalar> td_ = Vector2<Scalar>::Zero();
  Mat5 mass_ = Mat5::Zero();  // the velocities' mass matrix
  std::int64_t k_{0};
  std::int64_t steps_taken_{0};
  Y y_next_ = Y::Zero();  // ROS2's step result, before it is accepted
  Y y_ = Y::Zero(), k1_ = Y::Zero(), k2_ = Y::Zero(), k3_ = Y::Zero(), k4_ = Y::Zero(), tmp_ = Y::Zero();
  State x_ = State::Zero();
  ControlVector<Scalar> tau_ = ControlVector<Scalar>::Zero();
  Measurement<Scalar> meas_{};
  ExogenousSample<Scalar> exo_{};
  SupportFailure failure_{SupportFailure::None};
};

static_assert(check_plant<FrictionPlant<double>>(), "FrictionPlant implements the plant interface");

}  // namespace wmr
