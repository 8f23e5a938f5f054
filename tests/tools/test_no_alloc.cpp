// No heap after construction: thousands of closed-loop steps of the ASMC and
// every baseline (traction control compiled in, on, and out), in float and
// double, on the examples (and with faults injected, so the recovery paths
// run too) allocate nothing. Two independent guards watch:
//  * Eigen's runtime guard (EIGEN_RUNTIME_NO_MALLOC + set_is_malloc_allowed(false)):
//    any Eigen heap allocation trips eigen_assert, which this file redefines to
//    count (it is compiled out under NDEBUG otherwise);
//  * a counting replacement of every global operator new/delete and, on glibc,
//    of malloc/calloc/realloc/free/aligned_alloc/posix_memalign/memalign for
//    the whole test binary.
// Positive controls prove both guards see an allocation when there is one.

// Must come before anything that includes Eigen.
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace wmr_test {
inline std::atomic<long> eigen_assert_failures{0};
inline const char* volatile last_eigen_assert = nullptr;
}  // namespace wmr_test
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)                             \
  do {                                              \
    if (!(x)) {                                     \
      wmr_test::eigen_assert_failures.fetch_add(1); \
      wmr_test::last_eigen_assert = #x;             \
    }                                               \
  } while (false)

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "sim_helpers.hpp"
#include "wmr/tools/realtime.hpp"

// ---- counting allocation functions ------------------------------------------
namespace {
std::atomic<long> g_allocations{0};  // every successful or attempted allocation call
}

#if defined(__GLIBC__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = __libc_memalign(a, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}
#define WMR_COUNTS_MALLOC 1
#else
#define WMR_COUNTS_MALLOC 0
#endif

namespace {
void* counted_new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (n == 0) n = 1;
#if WMR_COUNTS_MALLOC
  void* p = __libc_malloc(n);
#else
  void* p = std::malloc(n);
#endif
  if (!p) throw std::bad_alloc();
  return p;
}
void* counted_new_aligned(std::size_t n, std::align_val_t a) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t al = static_cast<std::size_t>(a);
  if (n == 0) n = 1;
#if WMR_COUNTS_MALLOC
  void* p = __libc_memalign(al, n);
#else
  void* p = std::aligned_alloc(al, (n + al - 1) / al * al);
#endif
  if (!p) throw std::bad_alloc();
  return p;
}
void counted_free(void* p) noexcept {
#if WMR_COUNTS_MALLOC
  __libc_free(p);
#else
  std::free(p);
#endif
}
}  // namespace

void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted_new(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted_new(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t a) { return counted_new_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_new_aligned(n, a); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  try {
    return counted_new_aligned(n, a);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  try {
    return counted_new_aligned(n, a);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { counted_free(p); }
void operator delete[](void* p) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { counted_free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { counted_free(p); }

// ---- the guarded window ------------------------------------------------------
namespace {

using namespace wmr_test;

/// Allocation calls and Eigen guard trips inside `body` (no Catch2 macro may
/// run inside: they allocate).
struct Window {
  long allocations = 0;
  long eigen_trips = 0;
};

template <class F>
Window guarded(F&& body) {
  const long a0 = g_allocations.load();
  const long e0 = eigen_assert_failures.load();
  Eigen::internal::set_is_malloc_allowed(false);
  body();
  Eigen::internal::set_is_malloc_allowed(true);
  return Window{g_allocations.load() - a0, eigen_assert_failures.load() - e0};
}

void* volatile g_sink = nullptr;  // keeps the positive controls' allocations observable

/// Corrupts the measurement now and then: NaN (NonFiniteInput), a huge wheel
/// rate (non-finite torque -> NonFiniteOutput and a weight reset).
struct FaultInjector {
  template <class Scalar>
  void operator()(std::int64_t k, wmr::Measurement<Scalar>& m) const noexcept {
    if (k % 997 == 500) m.pose[0] = std::numeric_limits<Scalar>::quiet_NaN();
    if (k % 1499 == 700) m.wheel_rates[0] = std::numeric_limits<Scalar>::max();
  }
};

template <class Scalar, class Controller>
void run_loop(ClosedLoop<Scalar, Controller>& loop, long steps, bool faults, double& checksum, std::uint32_t& flags) {
  MetricsAccumulator acc(1e-3, 1.0);
  for (long k = 0; k < steps; ++k) {
    const StepRecord<Scalar>& r = faults ? loop.step(FaultInjector{}) : loop.step();
    acc.add(r.t, r.e, r.control.tau);
    flags |= r.control.status.flags;
  }
  checksum += acc.result().rms_error;
}

template <class Scalar, class Controller, class Config>
void check_loop(const char* what, const Config& cfg, const Trajectory<Scalar>& traj, bool faults,
                const SlippingWmr<Scalar>& model = paper_plant<Scalar>(), bool output_faults = true) {
  // Construction (may allocate in principle) happens before the window.
  ClosedLoop<Scalar, Controller> loop(model, Controller(cfg), traj);
  loop.set_log_true_f(Controller::kEstimatesF);
  double checksum = 0;
  std::uint32_t flags = 0;
  const Window w = guarded([&] { run_loop(loop, 3000, faults, checksum, flags); });
  INFO(what << (faults ? " with faults" : "") << ": " << w.allocations << " allocation calls, " << w.eigen_trips
            << " Eigen guard trips" << (w.eigen_trips ? std::string(" (") + last_eigen_assert + ")" : ""));
  CHECK(w.allocations == 0);
  CHECK(w.eigen_trips == 0);
  CHECK(loop.steps() == 3000);
  CHECK(std::isfinite(checksum));
  if (faults) {  // the recovery paths really ran inside the window
    StepStatus seen{flags};
    CHECK(seen.has(Fault::NonFiniteInput));
    if (output_faults) {  // traction control latches the huge wheel rate out: no output fault then
      CHECK(seen.has(Fault::NonFiniteOutput));
      if (Controller::kEstimatesF) CHECK(seen.has(Fault::WeightReset));
    }
  }
}

}  // namespace

TEST_CASE("positive controls: the counters see new, malloc and an Eigen heap matrix", "[no_alloc]") {
  Window w = guarded([] {
    int* p = new int(42);
    g_sink = p;
    delete p;
  });
  CHECK(w.allocations == 1);
  CHECK(w.eigen_trips == 0);
#if WMR_COUNTS_MALLOC
  w = guarded([] {
    void* p = std::malloc(64);
    g_sink = p;
    std::free(p);
  });
  CHECK(w.allocations == 1);
#endif
  w = guarded([] {
    Eigen::MatrixXd m(3, 3);  // dynamic size: Eigen's heap, forbidden in the window
    m.setZero();
    g_sink = m.data();
  });
  CHECK(w.eigen_trips >= 1);
  CHECK(w.allocations >= 1);
  // Outside the window Eigen may allocate again.
  const long e0 = eigen_assert_failures.load();
  Eigen::MatrixXd ok(2, 2);
  ok.setZero();
  CHECK(eigen_assert_failures.load() == e0);
}

TEST_CASE("ASMC closed loop allocates nothing after construction (double)", "[no_alloc]") {
  check_loop<double, Asmc<double>>("ASMC circle double", paper_asmc<double>(), Trajectory<double>::circle(), false);
  check_loop<double, Asmc<double>>("ASMC line double", paper_asmc<double>(), Trajectory<double>::line(), true);
  check_loop<double, Asmc<double, 4>>("ASMC 4 nodes figure-eight double", paper_asmc<double>(),
                                      Trajectory<double>::figure_eight(), true);
  check_loop<double, Asmc<double, 16>>("ASMC 16 nodes circle double", paper_asmc<double>(),
                                       Trajectory<double>::circle(), false);
}

TEST_CASE("ASMC closed loop allocates nothing after construction (float)", "[no_alloc]") {
  check_loop<float, Asmc<float>>("ASMC circle float", paper_asmc<float>(), Trajectory<float>::circle(), false);
  check_loop<float, Asmc<float>>("ASMC line float", paper_asmc<float>(), Trajectory<float>::line(), true);
  check_loop<float, Asmc<float, 8>>("ASMC 8 nodes circle float", paper_asmc<float>(), Trajectory<float>::circle(),
                                    true);
}

TEST_CASE("baseline closed loop allocates nothing after construction (float and double)", "[no_alloc]") {
  check_loop<double, FeedbackLinearization<double>>("baseline circle double", paper_fl<double>(),
                                                    Trajectory<double>::circle(), false);
  check_loop<double, FeedbackLinearization<double>>("baseline line double", paper_fl<double>(),
                                                    Trajectory<double>::line(), true);
  check_loop<float, FeedbackLinearization<float>>("baseline circle float", paper_fl<float>(),
                                                  Trajectory<float>::circle(), true);
  check_loop<float, FeedbackLinearization<float>>("baseline line float", paper_fl<float>(), Trajectory<float>::line(),
                                                  false);
}

TEST_CASE("closed loop with drive motors allocates nothing after construction", "[no_alloc][motor]") {
  const auto with_motor = [](auto scalar) {
    using Scalar = decltype(scalar);
    return SlippingWmr<Scalar>(paper::robot<Scalar>(), paper::slip<Scalar>(), paper::disturbance<Scalar>(),
                               MotorLimits<Scalar>{Scalar(5), Scalar(10)});
  };
  check_loop<double, Asmc<double>>("ASMC circle double, motors", paper_asmc<double>(), Trajectory<double>::circle(),
                                   true, with_motor(0.0));
  check_loop<float, Asmc<float>>("ASMC line float, motors", paper_asmc<float>(), Trajectory<float>::line(), false,
                                 with_motor(0.0f));
  check_loop<double, FeedbackLinearization<double>>("baseline circle double, motors", paper_fl<double>(),
                                                    Trajectory<double>::circle(), false, with_motor(0.0));
}

TEST_CASE("controller steps alone, init and reset allocate nothing", "[no_alloc]") {
  Asmc<float> asmc(paper_asmc<float>());
  FeedbackLinearization<double> fl(paper_fl<double>());
  Measurement<float> mf;
  Measurement<double> md;
  ControlOutput<float> of;
  ControlOutput<double> od;
  const Trajectory<float> tf = Trajectory<float>::circle();
  const Trajectory<double> td = Trajectory<double>::line();
  const Window w = guarded([&] {
    for (int k = 0; k < 2000; ++k) {
      mf.pose << 0.001f * float(k), 0.f, 0.01f;
      mf.wheel_rates << 1.f, 0.5f;
      asmc.step(mf, tf(0.001f * float(k)), of);
      md.pose << 0.001 * k, 0.1, 0.0;
      fl.step(md, td(0.001 * k), od);
    }
    asmc.reset();
    asmc.init(paper_asmc<float>());
    fl.reset();
  });
  CHECK(w.allocations == 0);
  CHECK(w.eigen_trips == 0);
}

/// The configuration with traction and tipping control on (traction.hpp) and a torque limit.
template <class Config>
Config with_traction(Config c) {
  using Scalar = decltype(c.tau_max);
  c.traction = TractionConfig<Scalar>::from_robot(paper::robot<Scalar>(), Scalar(paper::kDt));
  c.tau_max = Scalar(30);
  return c;
}

TEST_CASE("every controller's closed loop allocates nothing, traction compiled in, on, or out", "[no_alloc]") {
  const Trajectory<double> circle = Trajectory<double>::circle(), eight = Trajectory<double>::figure_eight();
  const Trajectory<float> line_f = Trajectory<float>::line(), circle_f = Trajectory<float>::circle();
  check_loop<double, FeedbackLinearizationIntegral<double>>("fl-i circle double", paper_fli<double>(), circle, true);
  check_loop<float, FeedbackLinearizationIntegral<float>>("fl-i line float", paper_fli<float>(), line_f, true);
  check_loop<double, Backstepping<double>>("backstepping figure-eight double", paper_backstepping<double>(), eight,
                                           true);
  check_loop<float, Backstepping<float>>("backstepping circle float", paper_backstepping<float>(), circle_f, true);
  check_loop<double, BoundaryLayerSmc<double>>("smc circle double", paper_smc<double>(), circle, true);
  check_loop<float, BoundaryLayerSmc<float>>("smc line float", paper_smc<float>(), line_f, true);
  check_loop<double, PurePursuit<double>>("pure pursuit circle double", paper_pure_pursuit<double>(), circle, true);
  check_loop<float, PurePursuit<float, NoTractionControl<float>>>("pure pursuit line float, no traction",
                                                                  paper_pure_pursuit<float>(), line_f, true);
  // Traction control on (it latches the injected huge wheel rate out: no output fault).
  const SlippingWmr<double> plant = paper_plant<double>();
  const SlippingWmr<float> plant_f = paper_plant<float>();
  check_loop<double, Asmc<double>>("ASMC circle double, traction", with_traction(paper_asmc<double>()), circle, true,
                                   plant, false);
  check_loop<float, FeedbackLinearization<float>>("fl line float, traction", with_traction(paper_fl<float>()), line_f,
                                                  true, plant_f, false);
  check_loop<double, FeedbackLinearizationIntegral<double>>(
      "fl-i figure-eight double, traction", with_traction(paper_fli<double>()), eight, true, plant, false);
  check_loop<float, Backstepping<float>>("backstepping circle float, traction",
                                         with_traction(paper_backstepping<float>()), circle_f, true, plant_f, false);
  check_loop<double, BoundaryLayerSmc<double>>("smc circle double, traction", with_traction(paper_smc<double>()),
                                               circle, true, plant, false);
  // Traction compiled out (NoTractionControl).
  check_loop<float, Asmc<float, 1, NoTractionControl<float>>>("ASMC line float, no traction", paper_asmc<float>(),
                                                              line_f, true);
  check_loop<double, FeedbackLinearization<double, NoTractionControl<double>>>("fl circle double, no traction",
                                                                               paper_fl<double>(), circle, true);
  check_loop<float, FeedbackLinearizationIntegral<float, NoTractionControl<float>>>("fl-i circle float, no traction",
                                                                                    paper_fli<float>(), circle_f, true);
  check_loop<double, Backstepping<double, NoTractionControl<double>>>(
      "backstepping line double, no traction", paper_backstepping<double>(), Trajectory<double>::line(), true);
  check_loop<float, BoundaryLayerSmc<float, NoTractionControl<float>>>(
      "smc figure-eight float, no traction", paper_smc<float>(), Trajectory<float>::figure_eight(), true);
}

namespace {
/// Steps on made-up and poisoned measurements, reset(), init() and more steps, all in the window.
template <class Controller, class Config>
void check_steps_alone(const char* what, const Config& cfg) {
  using Scalar = decltype(cfg.tau_max);
  Controller c(cfg);
  Measurement<Scalar> m;
  ControlOutput<Scalar> out;
  const Trajectory<Scalar> traj = Trajectory<Scalar>::circle();
  const Window w = guarded([&] {
    for (int round = 0; round < 2; ++round) {
      for (int k = 0; k < 1500; ++k) {
        m.pose << Scalar(0.001) * Scalar(k), Scalar(0.05), Scalar(0.01);
        m.pose_rate << Scalar(0.5), Scalar(0.1), Scalar(0.02);
        m.wheel_rates << Scalar(1), Scalar(0.5);
        if (k % 301 == 100) m.pose_rate[1] = std::numeric_limits<Scalar>::quiet_NaN();
        if (k % 499 == 200) m.wheel_rates[1] = std::numeric_limits<Scalar>::max();
        c.step(m, traj(Scalar(0.001) * Scalar(k)), out);
      }
      c.reset();
      c.init(cfg);
    }
  });
  INFO(what << ": " << w.allocations << " allocation calls, " << w.eigen_trips << " Eigen guard trips");
  CHECK(w.allocations == 0);
  CHECK(w.eigen_trips == 0);
  CHECK(out.tau.allFinite());
}
}  // namespace

TEST_CASE("every controller's steps alone, init and reset allocate nothing", "[no_alloc]") {
  check_steps_alone<Asmc<double, 4>>("ASMC 4 nodes double", with_traction(paper_asmc<double>()));
  check_steps_alone<Asmc<float, 1, NoTractionControl<float>>>("ASMC float, no traction", paper_asmc<float>());
  check_steps_alone<FeedbackLinearization<float>>("fl float, traction", with_traction(paper_fl<float>()));
  check_steps_alone<FeedbackLinearizationIntegral<double>>("fl-i double", paper_fli<double>());
  check_steps_alone<FeedbackLinearizationIntegral<float, NoTractionControl<float>>>("fl-i float, no traction",
                                                                                    paper_fli<float>());
  check_steps_alone<Backstepping<double>>("backstepping double, traction", with_traction(paper_backstepping<double>()));
  check_steps_alone<Backstepping<float, NoTractionControl<float>>>("backstepping float, no traction",
                                                                   paper_backstepping<float>());
  check_steps_alone<BoundaryLayerSmc<float>>("smc float, traction", with_traction(paper_smc<float>()));
  check_steps_alone<BoundaryLayerSmc<double, NoTractionControl<double>>>("smc double, no traction",
                                                                         paper_smc<double>());
}

TEST_CASE("the real-time pacer allocates nothing after start()", "[no_alloc][realtime]") {
  wmr::rt::Pacer pacer;
  REQUIRE(pacer.start(std::chrono::milliseconds(1), 20));
  const Window w = guarded([&] {
    for (int k = 0; k < 20; ++k) pacer.wait_next();
  });
  CHECK(w.allocations == 0);
  CHECK(pacer.steps() == 20);
}
