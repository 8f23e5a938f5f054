#include "wmr/mujoco/mujoco_plant.hpp"

#include <mujoco/mujoco.h>

#include "wmr/mujoco/mujoco_api.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>

namespace wmr {
namespace mujoco {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// MuJoCo's functions (mujoco_api.hpp): opened by build() before any plant
/// exists, so every member of a plant finds them loaded.
const MujocoApi& mj() noexcept {
  static const MujocoApi* const api = mujoco_api().value();
  return *api;
}

/// Compile MJCF text from memory (a one-file VFS), or say why not.
Result<mjModel*> compile(const std::string& xml) {
  // mjVFS holds its file names inline (about 2 MB in MuJoCo 2.2): on the heap, not the stack
  // (a worker thread's stack, and valgrind's stack tracking, are not made for such a frame).
  const std::unique_ptr<mjVFS> vfs = std::make_unique<mjVFS>();
  mj().defaultVFS(vfs.get());
  const char* name = "wmr.xml";
  if (mj().makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    return Error("MuJoCo: cannot hold the model in its virtual file system");
  const int i = mj().findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj().loadXML(name, vfs.get(), err, sizeof err);
  mj().deleteVFS(vfs.get());
  if (!m) return Error(std::string("MuJoCo: the robot's model does not compile: ") + err);
  return m;
}

}  // namespace

Result<MujocoPlant> MujocoPlant::create(const Config& c, const State& x0) {
  MujocoPlant p;
  if (Error e = p.build(c, x0)) return e;
  return p;
}

MujocoPlant::MujocoPlant(const Config& c, const State& x0) {
  if (const Error e = build(c, x0)) throw std::runtime_error(e.message());
}

Error MujocoPlant::build(const Config& c, const State& x0) {
  if (const Result<const MujocoApi*> api = mujoco_api(); !api.ok()) return api.error();
  cfg_ = c;
  dt_ = c.dt;
  // A robot that would tip onto its platform is no robot to simulate (docs/MUJOCO.md).
  if (const std::string why = support_problem(c.world.robot); !why.empty()) return Error("MuJoCo plant: " + why);
  n_sub_ = static_cast<int>(std::llround(c.dt / c.world.timestep));
  if (n_sub_ < 1) n_sub_ = 1;
  h_ = c.dt / n_sub_;
  World w = c.world;
  w.timestep = h_;
  xml_ = mjcf(w);
  const Result<mjModel*> compiled = compile(xml_);
  if (!compiled.ok()) return compiled.error();
  mjModel* m = compiled.value();
  model_ = std::shared_ptr<const mjModel_>(m, [](const mjModel_* q) { mj().deleteModel(const_cast<mjModel*>(q)); });
  drive_ = c.world.robot.equivalent_drive();
  n_wheels_ = std::max(1, std::min(c.world.robot.wheels_per_side, RobotParameters<double>::kMaxWheelsPerSide));
  geom_slot_.assign(static_cast<std::size_t>(m->ngeom), -1);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < n_wheels_; ++j) {
      const std::string name = wheel_name(i, j);
      const int jid = mj().name2id(m, mjOBJ_JOINT, name.c_str());
      const int gid = mj().name2id(m, mjOBJ_GEOM, name.c_str());
      if (jid < 0 || gid < 0) return Error("MuJoCo: the model lacks " + name);
      dof_[i][j] = m->jnt_dofadr[jid];
      qpos_[i][j] = m->jnt_qposadr[jid];
      geom_slot_[static_cast<std::size_t>(gid)] = static_cast<signed char>(i);
    }
  for (const char* caster : {"caster_front", "caster_back"})  // absent where the robot has no caster on that side
    if (const int g = mj().name2id(m, mjOBJ_GEOM, caster); g >= 0) geom_slot_[static_cast<std::size_t>(g)] = 2;
  data_ = mj().makeData(m);
  if (!data_) return Error("MuJoCo: out of memory for the model's data");
  reset(x0);
  return Error{};
}

MujocoPlant::MujocoPlant(const MujocoPlant& o)
    : cfg_(o.cfg_),
      xml_(o.xml_),
      model_(o.model_),
      n_sub_(o.n_sub_),
      h_(o.h_),
      dt_(o.dt_),
      k_(o.k_),
      drive_(o.drive_),
      n_wheels_(o.n_wheels_),
      geom_slot_(o.geom_slot_),
      x_(o.x_),
      meas_(o.meas_),
      exo_(o.exo_),
      loads_(o.loads_) {
  std::memcpy(dof_, o.dof_, sizeof dof_);
  std::memcpy(qpos_, o.qpos_, sizeof qpos_);
  if (!o.data_) return;  // a moved-from plant: its copy is one too (nothing to copy, MuJoCo not needed)
  const mjModel* m = model_.get();
  data_ = mj().makeData(m);
  if (!data_) throw std::bad_alloc();  // a copy's one failure, as any container's
  mj().copyData(data_, m, o.data_);
}

MujocoPlant& MujocoPlant::operator=(const MujocoPlant& o) {
  if (this != &o) {
    MujocoPlant copy(o);
    *this = std::move(copy);
  }
  return *this;
}

MujocoPlant::MujocoPlant(MujocoPlant&& o) noexcept
    : cfg_(o.cfg_),
      xml_(std::move(o.xml_)),
      model_(std::move(o.model_)),
      data_(o.data_),
      n_sub_(o.n_sub_),
      h_(o.h_),
      dt_(o.dt_),
      k_(o.k_),
      drive_(o.drive_),
      n_wheels_(o.n_wheels_),
      geom_slot_(std::move(o.geom_slot_)),
      x_(o.x_),
      meas_(o.meas_),
      exo_(o.exo_),
      loads_(o.loads_) {
  std::memcpy(dof_, o.dof_, sizeof dof_);
  std::memcpy(qpos_, o.qpos_, sizeof qpos_);
  o.data_ = nullptr;
}

MujocoPlant& MujocoPlant::operator=(MujocoPlant&& o) noexcept {
  if (this != &o) {
    if (data_) mj().deleteData(data_);
    cfg_ = o.cfg_;
    xml_ = std::move(o.xml_);
    model_ = std::move(o.model_);
    data_ = o.data_;
    o.data_ = nullptr;
    n_sub_ = o.n_sub_;
    h_ = o.h_;
    dt_ = o.dt_;
    k_ = o.k_;
    drive_ = o.drive_;
    n_wheels_ = o.n_wheels_;
    std::memcpy(dof_, o.dof_, sizeof dof_);
    std::memcpy(qpos_, o.qpos_, sizeof qpos_);
    geom_slot_ = std::move(o.geom_slot_);
    x_ = o.x_;
    meas_ = o.meas_;
    exo_ = o.exo_;
    loads_ = o.loads_;
  }
  return *this;
}

MujocoPlant::~MujocoPlant() {
  if (data_) mj().deleteData(data_);
}

void MujocoPlant::reset(const State& x0) noexcept {
  const mjModel* m = model_.get();
  mj().resetData(m, data_);
  const RobotParameters<double>& p = drive_;
  const double th = x0[state::kTheta];
  const double c = std::cos(th), s = std::sin(th);
  data_->qpos[0] = x0[state::kX];
  data_->qpos[1] = x0[state::kY];
  data_->qpos[2] = p.r;
  data_->qpos[3] = std::cos(th / 2);  // yaw about z: (cos th/2, 0, 0, sin th/2)
  data_->qpos[4] = 0;
  data_->qpos[5] = 0;
  data_->qpos[6] = std::sin(th / 2);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < n_wheels_; ++j) data_->qpos[qpos_[i][j]] = 0;
  // Rolling without slip at the start wheel rates.
  const double vR = x0[state::kPhidotR], vL = x0[state::kPhidotL];
  const double Omega = p.r * (vR + vL) / 2, w = p.r * (vR - vL) / (2 * p.b);
  data_->qvel[0] = Omega * c;
  data_->qvel[1] = Omega * s;
  data_->qvel[2] = 0;
  data_->qvel[3] = 0;  // angular velocity in the body frame
  data_->qvel[4] = 0;
  data_->qvel[5] = w;
  for (int j = 0; j < n_wheels_; ++j) {
    data_->qvel[dof_[0][j]] = vR;
    data_->qvel[dof_[1][j]] = vL;
  }
  mj().forward(m, data_);
  k_ = 0;
  loads_.setConstant(std::numeric_limits<double>::quiet_NaN());
  x_ = x0;
  read_state();
}

void MujocoPlant::read_state() noexcept {
  const RobotParameters<double>& p = drive_;
  const mjtNum* q = data_->qpos;
  const mjtNum* v = data_->qvel;
  // Yaw of the platform's forward axis (its x axis) projected on the floor.
  const double qw = q[3], qx = q[4], qy = q[5], qz = q[6];
  const double fx = 1 - 2 * (qy * qy + qz * qz), fy = 2 * (qx * qy + qw * qz);
  const double yaw = std::atan2(fy, fx);
  double d = yaw - x_[state::kTheta];
  d -= 2 * kPi * std::floor((d + kPi) / (2 * kPi));  // the change since the last read, in [-pi, pi)
  const double th = x_[state::kTheta] + d;
  // The body's angular velocity in the world frame: its z component is theta'.
  mjtNum wl[3] = {v[3], v[4], v[5]}, ww[3];
  const mjtNum quat[4] = {qw, qx, qy, qz};
  mj().rotVecQuat(ww, wl, quat);
  const double c = std::cos(th), s = std::sin(th);
  const double Omega = v[0] * c + v[1] * s, etad = -v[0] * s + v[1] * c, w = ww[2];
  const double vR = v[dof_[0][0]], vL = v[dof_[1][0]];
  x_[state::kX] = q[0];
  x_[state::kY] = q[1];
  x_[state::kTheta] = th;
  x_[state::kPhidotR] = vR;
  x_[state::kPhidotL] = vL;
  meas_.pose << q[0], q[1], th;
  meas_.pose_rate << v[0], v[1], w;
  meas_.wheel_rates << vR, vL;
  exo_.slip.rate << Omega + w * p.b - p.r * vR, Omega - w * p.b - p.r * vL, etad;
  exo_.slip.accel.setZero();
  exo_.tau_d = cfg_.disturbance(time());
  if (n_wheels_ > 1) {
    double skid = 0;
    for (int j = 0; j < n_wheels_; ++j) skid = std::max(skid, std::abs(etad + cfg_.world.robot.wheel_x[j] * w));
    exo_.skid = skid;
  }
}

void MujocoPlant::advance(const ControlVector<double>& tau) noexcept {
  const mjModel* m = model_.get();
  const double t0 = time();
  Vector3<double> loads = Vector3<double>::Zero();
  for (int i = 0; i < n_sub_; ++i) {
    const Vector2<double> v(data_->qvel[dof_[0][0]], data_->qvel[dof_[1][0]]);
    const ControlVector<double> tw = drive_torque(tau, v);
    const Vector2<double> td = cfg_.disturbance(t0 + i * h_);
    data_->ctrl[0] = tw[0] - td[0];
    data_->ctrl[1] = tw[1] - td[1];
    mj().step(m, data_);
    loads += contact_loads();
    // The slip coordinates: rectangle rule on the slip rates after each MuJoCo step.
    read_state();
    x_.tail<3>() += h_ * exo_.slip.rate;
  }
  ++k_;
  loads_ = loads / n_sub_;
  exo_.tau_d = cfg_.disturbance(time());
}

Vector3<double> MujocoPlant::normal_loads(const ControlVector<double>&) const noexcept { return loads_; }

Vector3<double> MujocoPlant::contact_loads() const noexcept {
  const mjModel* m = model_.get();
  Vector3<double> n = Vector3<double>::Zero();
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    // The robot's geom of this contact (the other is the floor or the patch).
    int slot = -1;
    for (const int g : {c.geom1, c.geom2})
      if (g >= 0 && static_cast<std::size_t>(g) < geom_slot_.size() && geom_slot_[static_cast<std::size_t>(g)] >= 0)
        slot = geom_slot_[static_cast<std::size_t>(g)];
    if (slot < 0) continue;
    mjtNum f[6];
    mj().contactForce(m, data_, i, f);  // in the contact frame: f[0] is the normal force (>= 0)
    n[slot] += f[0];
  }
  return n;
}

double MujocoPlant::pitch() const noexcept {
  const mjtNum* q = data_->qpos;
  const double qw = q[3], qx = q[4], qy = q[5], qz = q[6];
  // The platform's forward axis in the world: its z component is sin(pitch), nose-up positive.
  const double fx = 1 - 2 * (qy * qy + qz * qz), fy = 2 * (qx * qy + qw * qz), fz = 2 * (qx * qz - qw * qy);
  return std::atan2(fz, std::hypot(fx, fy));
}

Vector2<double> MujocoPlant::true_wheel_acceleration(const ControlVector<double>&) noexcept {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return Vector2<double>(nan, nan);
}

}  // namespace mujoco
}  // namespace wmr
