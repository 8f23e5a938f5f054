// The robot in MuJoCo as a plant of plant_concept.hpp (--plant mujoco,
// docs/MUJOCO.md): the MJCF world of mjcf.hpp, the controller's torque held
// over the control period dt (zero-order hold) on the two wheel motors (gear
// 1, no control range) minus the disturbance torque tau_d(t) of eq. (13)
// (evaluated at every MuJoCo step), through the drive-motor envelope when one
// is set (motor.hpp); MuJoCo steps n = round(dt / timestep) times inside one
// period at timestep dt / n (semi-implicit Euler). The slip is not prescribed:
// the wheels slip when the floor cannot carry the traction.
//
// What the loop sees is the analytic plant's layout (plant.hpp's StateVector):
//   x, y       the axle midpoint M (the platform body's origin; a skid-steer
//              robot's: the centre of its wheels)
//   theta      the platform's yaw, unwrapped (continuous over turns)
//   phidot     the wheel hinges' rates (of each side's first wheel)
//   gamma_R, gamma_L, eta  the slip, measured and integrated to metres:
//     gammadot_i = (hub velocity . heading) - r phidot_i  (the velocity of the
//                  wheel's material point at the contact, along the heading;
//                  eq. 3: Omega = r (v_R + v_L)/2 + (gammadot_R + gammadot_L)/2)
//     etadot     = lateral velocity of M (eq. 5)
// true_exogenous() holds those slip rates (accelerations 0: not measured) and
// tau_d; true_wheel_acceleration() is NaN: f of eq. (23) is the analytic
// model's and does not apply here.
//
// Beyond the planar state: normal_loads() (plant_concept.hpp's optional
// method), the floor's normal contact forces on the right wheel, the left
// wheel and the casters (front and back summed), from MuJoCo's constraint
// forces (mj_contactForce, summed over each geom's contacts) averaged over
// the MuJoCo steps of the last control period (the normal impulse over dt:
// a single step's force chatters between a wheel's contact points and 0 as
// the platform rocks on the stiff contacts); NaN at k = 0, before any step;
// and pitch(), the platform's pitch from the free joint's quaternion,
// positive nose-up (the forward axis rising: what the drive torques'
// reaction does when the wheels push forward).
//
// Copies are independent runs: the compiled mjModel is shared (const), the
// mjData copied (mj_copyData).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "wmr/bearing_friction.hpp"
#include "wmr/io/error.hpp"
#include "wmr/disturbance.hpp"
#include "wmr/motor.hpp"
#include "wmr/mujoco/mjcf.hpp"
#include "wmr/plant.hpp"
#include "wmr/plant_concept.hpp"
#include "wmr/tracking.hpp"

struct mjModel_;
struct mjData_;

namespace wmr {
namespace mujoco {

class MujocoPlant {
 public:
  using Scalar = double;
  using State = StateVector<double>;

  struct Config {
    World world{};
    double dt = 1e-3;  ///< control period (s)
    Disturbance<double> disturbance = Disturbance<double>::none();
    MotorLimits<double> motor = MotorLimits<double>::none();
    BearingFriction<double> bearing = BearingFriction<double>::none();  ///< the wheels' (bearing_friction.hpp)
  };

  /// Compile the world, or the error: support_problem()'s (mjcf.hpp), found
  /// before compiling, if the robot does not rest on its wheels and casters;
  /// MuJoCo's message if the model does not compile. Nothing is thrown.
  static Result<MujocoPlant> create(const Config& c, const State& x0 = State::Zero());
  /// create(c, x0).value(), throwing std::runtime_error with its error.
  [[deprecated("use MujocoPlant::create (returns a Result; this throws)")]] explicit MujocoPlant(
      const Config& c, const State& x0 = State::Zero());
  /// A copy is an independent run (the model shared, the data copied); out of
  /// memory for the data: std::bad_alloc, as any copy of a container.
  MujocoPlant(const MujocoPlant& o);
  MujocoPlant& operator=(const MujocoPlant& o);
  MujocoPlant(MujocoPlant&& o) noexcept;
  MujocoPlant& operator=(MujocoPlant&& o) noexcept;
  ~MujocoPlant();

  /// Back to k = 0 with M at (x0[0], x0[1]) heading x0[2], wheels at rest
  /// turning at x0[3], x0[4], the platform moving as they roll; slips x0[5..7].
  void reset(const State& x0 = State::Zero()) noexcept;

  Measurement<double> measure() noexcept { return meas_; }
  void advance(const ControlVector<double>& tau) noexcept;
  double time() const noexcept { return double(k_) * dt_; }
  std::int64_t steps() const noexcept { return k_; }
  double dt() const noexcept { return dt_; }

  const State& state() const noexcept { return x_; }
  Measurement<double> true_measurement() noexcept { return meas_; }
  Vector2<double> true_heading() noexcept { return Vector2<double>(std::cos(x_[2]), std::sin(x_[2])); }
  const ExogenousSample<double>& true_exogenous() noexcept { return exo_; }
  Vector2<double> true_wheel_acceleration(const ControlVector<double>&) noexcept;
  ControlVector<double> true_wheel_torque(const ControlVector<double>& tau) const noexcept {
    return drive_torque(tau, Vector2<double>(x_[state::kPhidotR], x_[state::kPhidotL]));
  }
  /// The robot the loop sees: the equivalent differential drive (RobotParameters::equivalent_drive();
  /// the robot itself for one wheel per side).
  const RobotParameters<double>& parameters() const noexcept { return drive_; }
  /// [N_R, N_L, N_caster] (N) at t_k: the normal forces of the floor (and the
  /// patch) on each wheel and on the casters (front + back), averaged over the
  /// MuJoCo steps of the control period that ended at t_k (NaN at k = 0: no
  /// step yet). `tau` is ignored: MuJoCo's forces are those its steps solved for.
  Vector3<double> normal_loads(const ControlVector<double>& tau) const noexcept;
  /// The platform's pitch at t_k (rad): the angle of its forward (x) axis
  /// above the floor, positive nose-up, in [-pi/2, pi/2].
  double pitch() const noexcept;

  /// The measured slip speeds [gammadot_R, gammadot_L, etadot] at t_k (m/s).
  const Vector3<double>& slip_rate() const noexcept { return exo_.slip.rate; }
  int substeps() const noexcept { return n_sub_; }
  const Config& config() const noexcept { return cfg_; }
  const mjModel_* model() const noexcept { return model_.get(); }
  const mjData_* data() const noexcept { return data_; }
  /// The MJCF text this plant was compiled from.
  const std::string& xml() const noexcept { return xml_; }

 private:
  MujocoPlant() = default;                        // create()'s start
  Error build(const Config& c, const State& x0);  // create()'s work
  /// What the wheels get for the command tau at wheel rates v (bearing_friction.hpp).
  ControlVector<double> drive_torque(const ControlVector<double>& tau, const Vector2<double>& v) const noexcept {
    return wmr::drive_torque(cfg_.motor, cfg_.bearing, tau, v);
  }
  void read_state() noexcept;                      // x_, meas_, exo_ from data_ (theta unwrapped from x_[2])
  Vector3<double> contact_loads() const noexcept;  // the normal forces of data_'s contacts, per robot geom

  Config cfg_;
  std::string xml_;
  std::shared_ptr<const mjModel_> model_;
  mjData_* data_ = nullptr;
  int n_sub_ = 1;
  double h_ = 1e-3;
  double dt_ = 1e-3;
  std::int64_t k_ = 0;
  RobotParameters<double> drive_{};                               // cfg_.world.robot's equivalent differential drive
  int n_wheels_ = 1;                                              // per side
  int dof_[2][RobotParameters<double>::kMaxWheelsPerSide] = {};   // the wheel hinges' dofs, [side][j], right first
  int qpos_[2][RobotParameters<double>::kMaxWheelsPerSide] = {};  // and their qpos addresses
  std::vector<signed char> geom_slot_;  // per geom: 0 a right wheel, 1 a left wheel, 2 a caster, -1 other
  State x_ = State::Zero();
  Measurement<double> meas_{};
  ExogenousSample<double> exo_{};
  Vector3<double> loads_ = Vector3<double>::Constant(std::numeric_limits<double>::quiet_NaN());
};

static_assert(check_plant<MujocoPlant>(), "MujocoPlant implements the plant interface");

}  // namespace mujoco
}  // namespace wmr
