// 01_controller_step: the ASMC called from your own 1 kHz loop, as firmware
// would call it from a timer interrupt. The measurement and the output are the
// caller's (no allocation, nothing thrown after init); here the "robot" is the
// paper's simulated plant, on a real one read_sensors()/apply_torque() would
// talk to the hardware.
//
// The program counts heap allocations: none may happen inside the loop.
#include <wmr/wmr.hpp>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Counting global allocator (only to show that the loop allocates nothing).
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
#if defined(__cpp_exceptions)
  throw std::bad_alloc();
#else
  std::abort();  // built with -fno-exceptions, as firmware is
#endif
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using Scalar = float;  // the firmware's arithmetic; double works the same way

wmr::SlippingSimulator<Scalar> g_robot = wmr::paper::plant<Scalar>();  // stands in for the hardware

// Your board's I/O: pose (e.g. from a tracker), pose rate, wheel encoders.
void read_sensors(wmr::Measurement<Scalar>& m) { m = g_robot.measure(); }
// Your motor drivers: the torque is held until the next period.
void apply_torque(const wmr::ControlVector<Scalar>& tau) { g_robot.advance(tau); }

}  // namespace

int main() {
  wmr::Asmc<Scalar> asmc;
  if (const wmr::ConfigError err = asmc.init(wmr::paper::asmc_config<Scalar>()); err != wmr::ConfigError::None) {
    std::fprintf(stderr, "01_controller_step: config refused: %s\n", wmr::to_string(err));
    return 1;
  }
  // The circle of eq. (41) at step k (t = k dt), its phase held as an integer:
  // as accurate and as cheap after days as at k = 0 (reference_generator.hpp);
  // target(Scalar(k) * dt) would lose the float time's resolution within hours.
  wmr::ReferenceGenerator<Scalar> reference;
  if (const wmr::ConfigError err = reference.init(wmr::paper::example2<Scalar>(), Scalar(wmr::paper::kDt));
      err != wmr::ConfigError::None) {
    std::fprintf(stderr, "01_controller_step: reference refused: %s\n", wmr::to_string(err));
    return 1;
  }

  wmr::Measurement<Scalar> m;      // caller-owned, reused every period
  wmr::ControlOutput<Scalar> out;  // caller-owned, reused every period
  long faults = 0;
  const long before = g_allocations.load();
  for (long k = 0; k < 20000; ++k) {  // 20 s; on hardware: one iteration per timer tick
    read_sensors(m);
    const wmr::StepStatus st = asmc.step(m, reference.point(), out);  // noexcept
    if (!st.ok()) ++faults;                                           // a safeguard acted (status.hpp)
    apply_torque(out.tau);                                            // always finite
    reference.advance();                                              // the next period's t
  }
  const long allocated = g_allocations.load() - before;

  const wmr::Vector2<Scalar> p_D = reference.point().p;  // at k = 20000: t = 20 s
  const wmr::Vector3<Scalar> pose = g_robot.measure().pose;
  const Scalar C = Scalar(wmr::paper::kC);
  const Scalar ex = p_D[0] - (pose[0] + C * std::cos(pose[2]));
  const Scalar ey = p_D[1] - (pose[1] + C * std::sin(pose[2]));
  const double err = std::sqrt(double(ex * ex + ey * ey));
  std::printf(
      "01_controller_step: 20000 steps at 1 kHz, |e| at 20 s = %.4f m, %ld steps with a safeguard, "
      "%ld heap allocations in the loop\n",
      err, faults, allocated);
  return (allocated == 0 && err < 0.5) ? 0 : 1;
}
