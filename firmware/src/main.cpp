// wmr-asmc firmware example: the float SRWNN-ASMC controller at a 1 kHz step
// against the float RK4 plant on the circle of Example 2 (the paper's slips
// and disturbance torque), the same loop as wmr::ClosedLoop::step on the same
// plant object (wmr::SlippingSimulator, plant.cpp):
//   t_k = k dt;  m = plant.measure();  tau_k = controller(m, reference(t_k));
//   log e, p_P from the plant's truth (wmr::Truth);  plant.advance(tau_k).
// Prints a row every 100 steps and a summary; on the emulated M4F it also
// prints the instructions per step (SysTick under qemu -icount shift=10) and
// the stack each step used (painted stack). Exit status 0 when the run tracked
// the circle and every self-check passed.
#include <cstdint>
#include <cstring>
#include <limits>

#include "app.hpp"
#include "format.hpp"
#include "port.hpp"
#include "wmr/reference_generator.hpp"
#include "wmr/truth.hpp"

#if defined(FW_HOST_CROSSCHECK)
#include "wmr/closed_loop.hpp"
#endif

#ifndef FW_DURATION_MS
#define FW_DURATION_MS 6000  // a few seconds: the slippery patch starts to bite at ~4 s
#endif

namespace {

using fw::Scalar;

constexpr std::int64_t kSteps = FW_DURATION_MS;  // 1 ms per step
constexpr Scalar kDt = Scalar(wmr::paper::kDt);
constexpr std::int64_t kRowEvery = 100;

fw::Measurement meas;
fw::Reference ref;
fw::Output out, shadow_out;
wmr::Truth<Scalar> truth;  // e and p_P from the plant's true state, for the log and the statistics

/// Instructions of one measured call: min, max, sum.
struct Cost {
  std::uint32_t min = 0xFFFFFFFFu, max = 0;
  std::uint64_t sum = 0, n = 0;
  void add(std::uint32_t v) {
    if (v < min) min = v;
    if (v > max) max = v;
    sum += v;
    ++n;
  }
};
Cost cost_controller, cost_baseline, cost_plant, cost_measure, cost_reference;
std::uint32_t window_overhead = 0;  // instructions of an empty measured window
std::uint32_t stack_controller = 0, stack_baseline = 0, stack_plant = 0;

// Measure `call` in instructions (when there is a counter).
template <class F>
inline void measured(Cost& c, F&& call) {
  const std::uint32_t a = fw::counter_now();
  call();
  const std::uint32_t b = fw::counter_now();
  if (fw::has_counter()) c.add(fw::ticks_to_instructions(fw::ticks_between(a, b)) - window_overhead);
}

// Deepest stack use of `call`, bytes below the caller's stack pointer.
template <class F>
inline void probed(std::uint32_t& deepest, F&& call) {
  fw::stack_paint();
  const std::uintptr_t sp = fw::stack_pointer();
  call();
  const std::uintptr_t low = fw::stack_lowest_written();
  if (sp > low && sp - low > deepest) deepest = static_cast<std::uint32_t>(sp - low);
}

// SysTick ticks of a window holding 1000 nops, read the way counter_now()
// reads (one load from a register holding the SysTick address, so the window
// is the nops plus the same one instruction as the empty window). All in one
// asm block with its own literal pool ahead of the window: 1000 nops are 2000
// bytes, beyond the reach (1020 bytes) of a Thumb-1 (Cortex-M0+) literal load
// across them, and the compiler, counting the .rept as one line, would place
// its pool out of range.
[[gnu::noinline]] std::uint32_t ticks_of_1000_nops() {
#if defined(FW_TARGET_MPS2)
  std::uint32_t a, b, addr;
  asm volatile(
      "ldr %2, =0xE000E018\n\t"
      "b 1f\n\t"
      ".ltorg\n"
      "1:\n\t"
      "ldr %0, [%2]\n\t"
      ".rept 1000\n\tnop\n\t.endr\n\t"
      "ldr %1, [%2]"
      : "=&l"(a), "=&l"(b), "=&l"(addr)
      :
      : "memory");
  return fw::ticks_between(a, b);
#else
  return 0;
#endif
}

bool calibrate_counter(fw::Line& line) {
  if (!fw::has_counter()) return true;
  std::uint32_t a = fw::counter_now();
  std::uint32_t b = fw::counter_now();
  window_overhead = fw::ticks_to_instructions(fw::ticks_between(a, b));
  const std::uint32_t nops = fw::ticks_to_instructions(ticks_of_1000_nops()) - window_overhead;
  line.str("counter: SysTick at 1024/40 ticks per instruction, empty window ")
      .u(window_overhead)
      .str(" instructions, 1000 nops measured as ")
      .u(nops)
      .emit();
  return nops == 1000;
}

// Instructions of the libm functions the core calls, on a few typical
// arguments, and their deepest stack (huge arguments take sinf/cosf through
// the long argument reduction, the deepest path).
volatile float libm_sink;
void measure_libm(fw::Line& line) {
  if (!fw::has_counter()) return;
  // Four typical arguments, one of the size a heading reaches after many
  // turns (1e4 rad), one huge (1e30: the long argument reduction).
  static volatile float args[4][6] = {{0.1f, 1.3f, 2.9f, 5.5f, 1e4f, 1e30f},
                                      {0.1f, 1.3f, 2.9f, 5.5f, 1e4f, 1e30f},
                                      {-0.1f, -2.0f, -10.0f, -30.0f, -80.0f, 100.0f},
                                      {-10.5f, -0.3f, 0.4f, 9.0f, 20.0f, 1e30f}};
  static const char* const names[5] = {"sinf", "cosf", "expf", "tanhf", "sqrtf"};
  std::uint32_t deepest = 0, deepest_huge = 0;
  for (int f = 0; f < 5; ++f) {
    Cost c;
    for (int i = 0; i < 6; ++i) {
      // Argument read and result written through volatiles inside the window,
      // so the call cannot move out of it.
      volatile float* const arg = &args[f < 4 ? f : 0][i];
      auto call = [&] {
        const float a = *arg;
        float r;
        switch (f) {
          case 0: r = std::sin(a); break;
          case 1: r = std::cos(a); break;
          case 2: r = std::exp(a); break;
          case 3: r = std::tanh(a); break;
          default: r = std::sqrt(a); break;
        }
        libm_sink = r;
      };
      if (i < 4) measured(c, call);  // typical arguments
      probed(i < 5 ? deepest : deepest_huge, call);
    }
    line.str("cost libm ").str(names[f]).str(" instructions min ").u(c.min).str(" max ").u(c.max).emit();
  }
  line.str("stack libm deepest call bytes ")
      .u(deepest)
      .str(" (arguments up to 1e4), ")
      .u(deepest_huge)
      .str(" (huge arguments, 1e30)")
      .emit();
}

// ---- worst case: controller_step on adversarial inputs --------------------
// Every fault path the paper's configuration can take (wmr::Fault, status.hpp;
// with tau_max infinite, recovery off and traction compiled out the reachable
// ones are NonFiniteInput, SingularH, NonFiniteOutput, DilationProjected,
// WeightReset, WeightClamped and StaleInput): a non-finite or extreme entry in
// each field of the measurement and the reference, headings over the whole
// turn and far beyond it (12566 rad, 1e10, 1e30, +-FLT_MAX: wmr::wrap_heading's
// integer remainder), huge but finite rates, subnormals, the target abeam of M
// (zeta1 = 0 and around the floor: h regularised), behind it, on it, a stale
// (repeated) measurement. Each probe starts from a snapshot of the controller
// (after the normal run, and freshly initialised) and the controller is put
// back afterwards: the probes never change the normal run's state.
struct Worst {
  std::uint32_t max = 0, n = 0, stack = 0, flags_seen = 0, flags = 0;
  char input[72] = {0};
};
Worst worst;
fw::Controller snapshot;  // static storage: 1 KB, not on the stack

void copy_label(char* dst, const char* a, const char* b, std::size_t cap) {
  std::size_t k = 0;
  for (const char* p = a; *p && k + 1 < cap; ++p) dst[k++] = *p;
  for (const char* p = b; *p && k + 1 < cap; ++p) dst[k++] = *p;
  dst[k] = '\0';
}

// One probe: restore the snapshot, optionally step once unmeasured (`pre`),
// then time and stack-probe the step on (m, r).
void probe_one(const fw::Measurement& m, const fw::Reference& r, const char* what, const char* value,
               const fw::Measurement* pre = nullptr, const fw::Reference* pre_r = nullptr) {
  fw::Output o;
  Cost c;
  fw::controller = snapshot;
  if (pre) fw::controller_step(*pre, *pre_r, o);
  measured(c, [&] { fw::controller_step(m, r, o); });
  const std::uint32_t flags = o.status.flags;
  fw::controller = snapshot;
  if (pre) fw::controller_step(*pre, *pre_r, o);
  std::uint32_t st = 0;
  probed(st, [&] { fw::controller_step(m, r, o); });
  ++worst.n;
  worst.flags_seen |= flags;
  if (st > worst.stack) worst.stack = st;
  if (c.max > worst.max) {
    worst.max = c.max;
    worst.flags = flags;
    copy_label(worst.input, what, value, sizeof(worst.input));
  }
}

void probe_worst_case(const fw::Measurement& base_m, const fw::Reference& base_r) {
  using L = std::numeric_limits<Scalar>;
  const Scalar nan = L::quiet_NaN(), inf = L::infinity(), big = L::max(), sub = Scalar(1e-40f);
  static const char* const field[14] = {
      "pose x=",       "pose y=",  "heading=", "pose rate x=", "pose rate y=", "heading rate=", "wheel rate R=",
      "wheel rate L=", "ref p x=", "ref p y=", "ref pd x=",    "ref pd y=",    "ref pdd x=",    "ref pdd y="};
  const Scalar values[] = {
      nan,           inf,          -inf,         big,           -big, Scalar(1e30f), Scalar(-1e30f),
      Scalar(1e15f), Scalar(1e6f), Scalar(1e3f), Scalar(-1e3f), sub,  -sub,          Scalar(0)};
  static const char* const value_name[] = {"NaN",  "inf", "-inf", "FLT_MAX", "-FLT_MAX", "1e30",   "-1e30",
                                           "1e15", "1e6", "1e3",  "-1e3",    "1e-40",    "-1e-40", "0"};
  constexpr int kValues = sizeof(values) / sizeof(values[0]);
  auto slot = [](fw::Measurement& m, fw::Reference& r, int f) -> Scalar& {
    switch (f) {
      case 0:
      case 1:
      case 2: return m.pose[f];
      case 3:
      case 4:
      case 5: return m.pose_rate[f - 3];
      case 6:
      case 7: return m.wheel_rates[f - 6];
      case 8:
      case 9: return r.p[f - 8];
      case 10:
      case 11: return r.pd[f - 10];
      default: return r.pdd[f - 12];
    }
  };
  for (int f = 0; f < 14; ++f)
    for (int v = 0; v < kValues; ++v) {
      fw::Measurement m = base_m;
      fw::Reference r = base_r;
      slot(m, r, f) = values[v];
      probe_one(m, r, field[f], value_name[v]);
    }
  // Every rate huge at once, both signs.
  for (int v = 3; v <= 8; ++v) {
    fw::Measurement m = base_m;
    for (int i = 0; i < 3; ++i) m.pose_rate[i] = values[v];
    for (int i = 0; i < 2; ++i) m.wheel_rates[i] = values[v];
    probe_one(m, base_r, "every rate=", value_name[v]);
  }
  // Any heading: 256 headings over the turn, each also 2000 turns on (12566 rad,
  // unwrapped) and 1e4 turns back.
  for (int i = 0; i < 256; ++i) {
    const Scalar th = Scalar(-3.14159265358979323846 + 6.28318530717958647692 * (i + 0.5) / 256);
    static const Scalar turns[3] = {Scalar(0), Scalar(2000 * 6.28318530717958647692),
                                    Scalar(-1e4 * 6.28318530717958647692)};
    static const char* const turn_name[3] = {"in [-pi, pi]", "+2000 turns", "-1e4 turns"};
    for (int k = 0; k < 3; ++k) {
      fw::Measurement m = base_m;
      m.pose[2] = th + turns[k];
      m.has_heading = false;
      probe_one(m, base_r, "heading grid of 256, ", turn_name[k]);
    }
  }
  // Headings far out: wrap_heading's integer remainder on the largest exponents.
  {
    const Scalar far[] = {Scalar(1e10f), Scalar(-1e10f), Scalar(1e20f), Scalar(3e38f), Scalar(1.7e38f)};
    static const char* const far_name[] = {"1e10", "-1e10", "1e20", "3e38", "1.7e38"};
    for (int i = 0; i < 5; ++i) {
      fw::Measurement m = base_m;
      m.pose[2] = far[i];
      m.has_heading = false;
      probe_one(m, base_r, "heading=", far_name[i]);
    }
  }
  // The target abeam of M (zeta1 = 0: h singular, regularised), near the
  // floor (|zeta1| = 0.05), behind M, on M.
  {
    static const Scalar z1[] = {Scalar(0),     Scalar(1e-30f),   Scalar(-1e-30f), Scalar(0.0499f),
                                Scalar(0.05f), Scalar(-0.0499f), Scalar(-1),      Scalar(0.5f)};
    static const Scalar z2[] = {Scalar(1),    Scalar(1), Scalar(-1), Scalar(0.3f),
                                Scalar(0.3f), Scalar(0), Scalar(0),  Scalar(0)};
    static const char* const name[] = {"0 (abeam)", "1e-30",   "-1e-30",      "0.0499",
                                       "0.05",      "-0.0499", "-1 (behind)", "0.5, zeta2 0 (on target)"};
    for (int i = 0; i < 8; ++i) {
      fw::Measurement m = base_m;
      fw::Reference r = base_r;
      const Scalar th = m.pose[2];
      const Scalar c = std::cos(th), s = std::sin(th);
      r.p[0] = m.pose[0] + c * z1[i] - s * z2[i];
      r.p[1] = m.pose[1] + s * z1[i] + c * z2[i];
      probe_one(m, r, "target at zeta1=", name[i]);
    }
    fw::Measurement m = base_m;
    fw::Reference r = base_r;
    r.p[0] = m.pose[0];
    r.p[1] = m.pose[1];
    probe_one(m, r, "target on M (zeta = 0)", "");
  }
  // Far targets: huge but finite errors (the learning step overflows the weights).
  {
    static const Scalar d[] = {Scalar(1e3f), Scalar(1e10f), Scalar(1e19f), Scalar(1e30f)};
    static const char* const name[] = {"1e3", "1e10", "1e19", "1e30"};
    for (int i = 0; i < 4; ++i) {
      fw::Reference r = base_r;
      r.p[0] += d[i];
      r.pd[1] = d[i];
      probe_one(base_m, r, "target and its velocity off by ", name[i]);
    }
  }
  // Stale input: the same measurement twice while the target moves on.
  {
    fw::Reference r2 = base_r;
    r2.p[0] += Scalar(1e-3f);
    probe_one(base_m, r2, "stale (repeated) measurement", "", &base_m, &base_r);
  }
}

// ---- the reference for long runs: wmr::ReferenceGenerator --------------------
// The circle's reference at k = 0, 12 h and 24 h at 1 kHz (seek), compared
// with the reference computed here in double from the exact k: w dt k is
// exact in double (w = 0.25, dt = the float 1 ms: 24 bits, k < 2^27), fmod is
// exact, 2 pi's rounding adds < 1e-12 rad. Timing: point()'s cost depends on
// the phase through sinf/cosf (phase 0 returns at once, |phase| < pi/4 skips
// the argument reduction), so each start k0 is timed at 64 steps spread over
// one turn from it (k0 + 393 j, 393 x 64 steps = 25.2 s, the circle's period
// 25.1 s): the maxima at 0, 12 h and 24 h must agree within 10 %, and every
// one of the 192 points must be within 2e-6 m of the double reference.
// The loop above keeps Trajectory<float>(t_k), as wmr::ClosedLoop does: the
// generator's phase rounds differently (1919 of the 6000 points differ, by up
// to 9.5e-7 m), so it would break the bit-for-bit check against ClosedLoop.
// Static storage: the measured window must reload the generator and store
// the point (no computation hoisted out of it).
wmr::ReferenceGenerator<Scalar> refgen;
fw::Reference refgen_point;

bool check_reference_generator(fw::Line& line) {
  const wmr::Trajectory<Scalar> circle = wmr::paper::example2<Scalar>();
  if (refgen.init(circle, kDt) != wmr::ConfigError::None) {
    line.str("FAIL: ReferenceGenerator refused the circle at dt 1 ms").emit();
    return false;
  }
  const wmr::TrajectoryParams<Scalar>& prm = circle.params();
  static const std::uint64_t ks[3] = {0, 43200000u, 86400000u};
  static const char* const names[3] = {"0", "43200000 (12 h)", "86400000 (24 h)"};
  bool ok = true;
  std::uint32_t lo = 0xFFFFFFFFu, hi = 0;
  for (int i = 0; i < 3; ++i) {
    Cost c;
    double worst_err = 0, err_at_k0 = 0;
    for (std::uint64_t j = 0; j < 64; ++j) {
      const std::uint64_t k = ks[i] + 393u * j;
      refgen.seek(k);
      measured(c, [&] { refgen_point = refgen.point(); });
      const double two_pi = 6.283185307179586476925286766559;
      const double ph = __builtin_fmod(double(prm.circle_rate) * double(kDt) * double(k), two_pi);
      const double ex = double(prm.circle_center[0]) - double(prm.circle_radius) * __builtin_cos(ph);
      const double ey = double(prm.circle_center[1]) - double(prm.circle_radius) * __builtin_sin(ph);
      const double dx = double(refgen_point.p[0]) - ex, dy = double(refgen_point.p[1]) - ey;
      const double err = __builtin_sqrt(dx * dx + dy * dy);
      if (j == 0) err_at_k0 = err;
      if (!(err <= worst_err)) worst_err = err;
    }
    if (fw::has_counter()) {
      if (c.max < lo) lo = c.max;
      if (c.max > hi) hi = c.max;
    }
    line.str("refgen circle k ")
        .str(names[i])
        .str(" error ")
        .sci(err_at_k0)
        .str(" m, over the turn from it: max error ")
        .sci(worst_err)
        .str(" m, point() instructions min ")
        .u(fw::has_counter() ? c.min : 0)
        .str(" max ")
        .u(c.max)
        .emit();
    if (!(worst_err < 2e-6)) {
      line.str("FAIL: ReferenceGenerator point near k ")
          .str(names[i])
          .str(" is ")
          .sci(worst_err)
          .str(" m off (limit 2e-06 m)")
          .emit();
      ok = false;
    }
  }
  if (fw::has_counter() && !(hi * 10u <= lo * 11u)) {
    line.str("FAIL: ReferenceGenerator point() costs at most ")
        .u(lo)
        .str(" to ")
        .u(hi)
        .str(" instructions at 0, 12 h, 24 h (limit: within 10 %)")
        .emit();
    ok = false;
  }
  return ok;
}

void print_cost(fw::Line& line, const char* what, const Cost& c) {
  line.str("cost ")
      .str(what)
      .str(" instructions min ")
      .u(c.min)
      .str(" mean ")
      .u(c.n ? (c.sum + c.n / 2) / c.n : 0)
      .str(" max ")
      .u(c.max)
      .str(" over ")
      .u(c.n)
      .str(" calls")
      .emit();
}

void print_row(fw::Line& line, std::int64_t k, Scalar t, const wmr::Vector2<Scalar>& p_P, const wmr::Vector2<Scalar>& e,
               const fw::Output& o, Scalar w_norm) {
  line.str("row ")
      .i(k)
      .sp()
      .sci(t)
      .sp()
      .sci(p_P[0])
      .sp()
      .sci(p_P[1])
      .sp()
      .sci(e[0])
      .sp()
      .sci(e[1])
      .sp()
      .sci(o.tau[0])
      .sp()
      .sci(o.tau[1])
      .sp()
      .sci(w_norm)
      .sp()
      .hex(o.status.flags)
      .emit();
}

}  // namespace

int main() {
  fw::board_init();
  fw::Line line;
  line.str("wmr-fw: float SRWNN-ASMC, circle (Example 2), paper slips and tau_d, dt 1 ms, ")
      .i(kSteps)
      .str(" steps on ")
      .str(fw::platform_name())
      .str("; ")
      .str(fw::kSetupName)
      .emit();
  bool ok = calibrate_counter(line);

  fw::plant_init();
  if (!fw::controller_init() || !fw::baseline_init()) {
    line.str("FAIL: the paper's controller configuration was refused: ")
        .str(wmr::to_string(fw::controller.init_status()))
        .str(" / ")
        .str(wmr::to_string(fw::baseline.init_status()))
        .emit();
    return 1;
  }
  truth = wmr::Truth<Scalar>(fw::plant.parameters(), fw::controller.config().tracking);

#if defined(FW_HOST_CROSSCHECK)
  // Host only: the library's own closed loop, stepped beside the firmware's.
  wmr::ClosedLoop<Scalar, fw::Controller> library(fw::plant, fw::controller, wmr::paper::example2<Scalar>());
  library.set_log_true_f(false);
  std::int64_t crosscheck_mismatch = -1;
#endif

  line.str("# columns: k t x_P y_P e1 e2 tau_R tau_L w_norm status").emit();
  double sum_e2 = 0, sum_e_last = 0, max_e_after = 0, max_tau_after = 0;
  std::int64_t n_last = 0;
  std::uint32_t faults = 0;
  for (std::int64_t k = 0; k < kSteps; ++k) {
    const Scalar t = fw::plant.time();  // t_k = k dt
    measured(cost_reference, [&] { fw::reference(t, ref); });
    measured(cost_measure, [&] { fw::plant_measure(meas); });
    if (fw::has_counter() && k % 10 == 0) {  // stack probes: every 10th step (painting costs time)
      probed(stack_controller, [&] { fw::controller_step(meas, ref, out); });
      probed(stack_baseline, [&] { fw::baseline_step(meas, ref, shadow_out); });
    } else {
      measured(cost_controller, [&] { fw::controller_step(meas, ref, out); });
      measured(cost_baseline, [&] { fw::baseline_step(meas, ref, shadow_out); });
    }

    // Log what ClosedLoop logs: P and e from the plant's true state before the step.
    truth.track(fw::plant, ref);
    const fw::Vec2 p_P = truth.p_P();
    const fw::Vec2 e = truth.e();
    const double en2 = double(e[0]) * double(e[0]) + double(e[1]) * double(e[1]);
    sum_e2 += en2;
    if (k >= kSteps - 1000) {
      sum_e_last += __builtin_sqrt(en2);
      ++n_last;
    }
    if (k >= 3000 && en2 > max_e_after * max_e_after) max_e_after = __builtin_sqrt(en2);
    for (int i = 0; i < 2; ++i) {
      const double a = out.tau[i] < 0 ? -double(out.tau[i]) : double(out.tau[i]);
      if (k >= 1000 && a > max_tau_after) max_tau_after = a;
    }
    faults |= out.status.flags;
    if (k % kRowEvery == 0) print_row(line, k, t, p_P, e, out, fw::controller_weight_norm());

    if (fw::has_counter() && k % 10 == 5)
      probed(stack_plant, [&] { fw::plant_step(out.tau); });
    else
      measured(cost_plant, [&] { fw::plant_step(out.tau); });

#if defined(FW_HOST_CROSSCHECK)
    // The same heading sensor as plant_measure.
    const wmr::StepRecord<Scalar>& r = library.step([](std::int64_t, fw::Measurement& lm) { fw::sensor(lm); });
    if (crosscheck_mismatch < 0 &&
        (std::memcmp(r.control.tau.data(), out.tau.data(), sizeof(Scalar) * 2) != 0 ||
         std::memcmp(library.state().data(), fw::plant.state().data(), sizeof(Scalar) * 8) != 0 ||
         std::memcmp(r.p_P.data(), p_P.data(), sizeof(Scalar) * 2) != 0 ||
         std::memcmp(r.e.data(), e.data(), sizeof(Scalar) * 2) != 0))
      crosscheck_mismatch = k;
#endif
    if (!fw::plant.state_finite()) {
      line.str("FAIL: the state is no longer finite at step ").i(k).emit();
      return 1;
    }
  }

  // After the run: one more controller step with the heading 2000 turns on
  // (12566 rad, as a robot that has circled for hours reports it unwrapped).
  // The core brings it back to [-pi, pi] (wmr::wrap_heading) before sin/cos,
  // which would otherwise take newlib's long argument reduction: its cost and stack.
  // The controller as the run left it: the probes below step it, then it is
  // put back (the summary's w_norm is the run's, as on the host).
  static fw::Controller after_run;
  after_run = fw::controller;
  Cost cost_far;
  std::uint32_t stack_far = 0;
  if (fw::has_counter()) {
    fw::Measurement far = meas;
    far.pose[2] += Scalar(2000 * 6.28318530717958647692);
    fw::Output far_out;
    measured(cost_far, [&] { fw::controller_step(far, ref, far_out); });
    probed(stack_far, [&] { fw::controller_step(far, ref, far_out); });
  }

  // The worst case over the adversarial probes, from the state after the run
  // and from a freshly initialised controller; the controller is restored.
  if (fw::has_counter()) {
    snapshot = after_run;
    probe_worst_case(meas, ref);
    fw::controller_init();
    snapshot = fw::controller;
    fw::Measurement m0;
    fw::plant_measure(m0);
    probe_worst_case(m0, ref);
  }
  fw::controller = after_run;

  const double rms = __builtin_sqrt(sum_e2 / double(kSteps));
  const double mean_last = sum_e_last / double(n_last);
  line.str("summary rms_e ")
      .sci(rms)
      .str(" mean_e_last_1s ")
      .sci(mean_last)
      .str(" max_e_after_3s ")
      .sci(max_e_after)
      .str(" max_tau_after_1s ")
      .sci(max_tau_after)
      .str(" w_norm ")
      .sci(fw::controller_weight_norm())
      .str(" faults ")
      .hex(faults)
      .emit();

  if (fw::has_counter()) {
    print_cost(line, "controller_step", cost_controller);
    print_cost(line, "baseline_step", cost_baseline);
    print_cost(line, "plant_step", cost_plant);
    print_cost(line, "plant_measure", cost_measure);
    print_cost(line, "reference", cost_reference);
    measure_libm(line);
    print_cost(line, "controller_step_unwrapped_heading", cost_far);
    line.str("worst controller_step instructions ")
        .u(worst.max)
        .str(" over ")
        .u(worst.n)
        .str(" probes flags ")
        .hex(worst.flags)
        .str(" input ")
        .str(worst.input)
        .emit();
    line.str("worst controller_step fault flags exercised ").hex(worst.flags_seen).emit();
    line.str("stack controller_step_worst_case bytes ").u(worst.stack).emit();
    line.str("stack controller_step bytes ").u(stack_controller).emit();
    line.str("stack controller_step_unwrapped_heading bytes ").u(stack_far).emit();
    line.str("stack baseline_step bytes ").u(stack_baseline).emit();
    line.str("stack plant_step bytes ").u(stack_plant).emit();
    line.str("ram sizeof Controller ")
        .u(sizeof(fw::Controller))
        .str(" Baseline ")
        .u(sizeof(fw::Baseline))
        .str(" SlippingSimulator<float> (SlippingWmr + Rk4 + step count) ")
        .u(sizeof(fw::Plant))
        .str(" Truth<float> ")
        .u(sizeof(truth))
        .emit();
  }
  // On the host too (no instruction counts there): the same points, glibc's double cos/sin.
  if (!check_reference_generator(line)) ok = false;
#if defined(FW_HOST_CROSSCHECK)
  if (crosscheck_mismatch >= 0) {
    line.str("FAIL: the firmware loop differs from wmr::ClosedLoop<float> at step ").i(crosscheck_mismatch).emit();
    ok = false;
  } else {
    line.str("check: the firmware loop equals wmr::ClosedLoop<float, Asmc<float>> bit for bit over ")
        .i(kSteps)
        .str(" steps")
        .emit();
  }
#endif

  // The run must track the circle: |e| has come down from 2.5 m at t = 0 to
  // about 0.2 m (the networks are still learning the disturbance at 6 s).
  if (!(mean_last < 0.3)) {
    line.str("FAIL: mean |e| over the last second is ").sci(mean_last).str(" m (limit 3e-01 m)").emit();
    ok = false;
  }
  if (!ok) line.str("FAIL: a self-check failed").emit();
  line.str(ok ? "PASS" : "FAIL").emit();
  return ok ? 0 : 1;
}
