// float vs double: both examples (line, eq. 40; circle, eq. 41), the ASMC and
// the baseline, 40 s each with the paper's slips and disturbance, run in float
// and in double side by side.
//
// The bound. Tracking feeds position errors back, so rounding errors do not
// add up over the run; what remains is a bias. The position update
// x += dt/6 (k1 + 2 k2 + 2 k3 + k4) adds ~1 mm per 1 ms step to a coordinate
// of size |x|; in float each addition is rounded to the grid ulp(|x|), an
// error of up to ulp/2 per step that repeats from step to step while the
// increment changes slowly, i.e. a velocity bias of up to ulp/(2 dt). The loop
// s = e' + Lambda e (eq. 18) holds a velocity bias b with a position offset of
// b / Lambda. Per coordinate, with the largest |x| and |y| of the run:
//   bound = sqrt(ulp(x_max)^2 + ulp(y_max)^2) / (2 dt Lambda)
// (circle, |x| < 8 m, |y| < 8 m: 0.17 mm; line, |x| up to 44 m, |y| up to
// 18 m: 1.07 mm). The test allows 1.5 times that for transients and the
// rounding of everything else (whose errors the same loop also forgets).
// The float run must differ from the double run (it really is float), stay
// within the bound, and give the same RMS tracking error to 0.1 %.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "sim_helpers.hpp"
#include "wmr/random.hpp"
#include "wmr/types.hpp"

using namespace wmr_test;

namespace {

struct Comparison {
  double max_dp = 0;    ///< max |p_P(float) - p_P(double)| over the run (m)
  double bound = 0;     ///< the quantisation bound above, for this run (m)
  double max_dtau = 0;  ///< max |tau(float) - tau(double)| after 1 s (N m)
  double max_tau = 0;   ///< max |tau| after 1 s (double) (N m)
  double rms_f = 0, rms_d = 0;
  bool finite = true;
};

double ulp_float(double v) {
  const float f = static_cast<float>(std::fabs(v));
  return static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity()) - f);
}

template <template <class> class Controller, class CfgF, class CfgD>
Comparison compare(const CfgF& cf, const CfgD& cd, const Trajectory<float>& tf, const Trajectory<double>& td) {
  ClosedLoop<float, Controller<float>> lf(paper_plant<float>(), Controller<float>(cf), tf);
  ClosedLoop<double, Controller<double>> ld(paper_plant<double>(), Controller<double>(cd), td);
  lf.set_log_true_f(false);
  ld.set_log_true_f(false);
  MetricsAccumulator af(1e-3, 40.0), ad(1e-3, 40.0);
  Comparison c;
  double x_max = 0, y_max = 0;
  for (long k = 0; k < 40000; ++k) {
    const StepRecord<float>& rf = lf.step();
    const StepRecord<double>& rd = ld.step();
    c.max_dp = std::max(c.max_dp, (rf.p_P.cast<double>() - rd.p_P).norm());
    x_max = std::max(x_max, std::fabs(rd.x[state::kX]));
    y_max = std::max(y_max, std::fabs(rd.x[state::kY]));
    if (rd.t >= 1.0) {
      c.max_dtau = std::max(c.max_dtau, (rf.control.tau.cast<double>() - rd.control.tau).cwiseAbs().maxCoeff());
      c.max_tau = std::max(c.max_tau, rd.control.tau.cwiseAbs().maxCoeff());
    }
    af.add(rf.t, rf.e, rf.control.tau);
    ad.add(rd.t, rd.e, rd.control.tau);
  }
  c.finite = lf.state_finite() && ld.state_finite();
  const double dt = 1e-3, Lambda = 2.0;  // the paper's settings (sim_helpers)
  c.bound = std::hypot(ulp_float(x_max), ulp_float(y_max)) / (2 * dt * Lambda);
  c.rms_f = af.result().rms_error;
  c.rms_d = ad.result().rms_error;
  return c;
}

void check(const char* what, const Comparison& c) {
  INFO(what << ": max |dp_P| " << c.max_dp << " m, bound " << c.bound << " m (x1.5 allowed), max |dtau| " << c.max_dtau
            << " N m of max |tau| " << c.max_tau << ", RMS |e| float " << c.rms_f << " double " << c.rms_d);
  CHECK(c.finite);
  CHECK(c.max_dp > 1e-9);                // float arithmetic really ran
  CHECK(c.max_dp < 1.5 * c.bound);       // the quantisation bound
  CHECK(c.max_dtau < 0.01 * c.max_tau);  // torques agree to 1 % of their peak
  CHECK(std::fabs(c.rms_f - c.rms_d) < 1e-3 * c.rms_d);
}

template <class S>
using AsmcN1 = Asmc<S, 1>;

}  // namespace

TEST_CASE("the bound itself: float ulp at the run's coordinates", "[float]") {
  CHECK(ulp_float(1.0) == Approx(1.1920929e-7));
  CHECK(ulp_float(8.0) == Approx(9.5367432e-7));
  CHECK(ulp_float(44.0) == Approx(3.8146973e-6));
  // circle: |x| < 8 m, |y| < 8 m -> 0.17 mm; line at 40 s: 1.07 mm
  CHECK(std::hypot(ulp_float(7.9), ulp_float(4.9)) / 4e-3 == Approx(1.686e-4).epsilon(0.01));
  CHECK(std::hypot(ulp_float(44.0), ulp_float(18.0)) / 4e-3 == Approx(1.066e-3).epsilon(0.01));
}

TEST_CASE("float vs double, ASMC, circle (Example 2)", "[float]") {
  check("ASMC circle", compare<AsmcN1>(paper_asmc<float>(), paper_asmc<double>(), Trajectory<float>::circle(),
                                       Trajectory<double>::circle()));
}

TEST_CASE("float vs double, ASMC, line (Example 1)", "[float]") {
  check("ASMC line", compare<AsmcN1>(paper_asmc<float>(), paper_asmc<double>(), Trajectory<float>::line(),
                                     Trajectory<double>::line()));
}

TEST_CASE("float vs double, baseline, circle (Example 2)", "[float]") {
  check("baseline circle", compare<FeedbackLinearization>(paper_fl<float>(), paper_fl<double>(),
                                                          Trajectory<float>::circle(), Trajectory<double>::circle()));
}

TEST_CASE("float vs double, baseline, line (Example 1)", "[float]") {
  check("baseline line", compare<FeedbackLinearization>(paper_fl<float>(), paper_fl<double>(),
                                                        Trajectory<float>::line(), Trajectory<double>::line()));
}

TEST_CASE("float: no subnormal weight or wavelet on the hot path (the core's flush, whatever the FTZ mode)",
          "[float]") {
  // Before the flush, sigma-modification left 2.8 % of the weights and 3.1 % of the wavelet values
  // of this run subnormal (measured, issue 14).
  ClosedLoop<float, Asmc<float, 1>> loop(paper_plant<float>(), Asmc<float, 1>(paper_asmc<float>()),
                                         paper::example2<float>());
  long subnormal = 0, tiny = 0;
  for (long k = 0; k < 40000; ++k) {
    loop.step();
    for (int i = 0; i < 2; ++i) {
      const auto& net = loop.controller().network(i);
      for (int j = 0; j < net.weights().size(); ++j) {
        const float v = net.weights()[j];
        subnormal += std::fpclassify(v) == FP_SUBNORMAL;
        tiny += v != 0.0f && std::fabs(v) < kFlushTinyFloat;
      }
      for (int j = 0; j < net.wavelets().size(); ++j) {
        const float v = net.wavelets()(j);
        subnormal += std::fpclassify(v) == FP_SUBNORMAL;
        tiny += v != 0.0f && std::fabs(v) < kFlushTinyFloat;
      }
    }
  }
  CHECK(subnormal == 0);
  CHECK(tiny == 0);
}

TEST_CASE("flush_tiny: float values below 2^-96 to 0, everything else and every double untouched", "[float]") {
  CHECK(flush_tiny(0x1p-97f) == 0.0f);
  CHECK(flush_tiny(-0x1p-100f) == 0.0f);
  CHECK(flush_tiny(std::numeric_limits<float>::denorm_min()) == 0.0f);
  CHECK(flush_tiny(0x1p-96f) == 0x1p-96f);
  CHECK(flush_tiny(-1.5f) == -1.5f);
  CHECK(std::isnan(flush_tiny(std::numeric_limits<float>::quiet_NaN())));
  CHECK(flush_tiny(std::numeric_limits<float>::infinity()) == std::numeric_limits<float>::infinity());
  const double d = std::numeric_limits<double>::denorm_min();
  CHECK(flush_tiny(d) == d);
  CHECK(flush_tiny(1e-300) == 1e-300);
  Srwnn<double, 4, 1> nd;
  nd.weights().setConstant(1e-310);
  nd.flush_tiny_weights();
  CHECK((nd.weights().array() == 1e-310).all());
  Srwnn<float, 4, 1> nf;
  nf.weights().setConstant(1e-35f);
  nf.weights()[3] = 0.25f;
  nf.flush_tiny_weights();
  CHECK(nf.weights()[3] == 0.25f);
  CHECK(nf.weights().cwiseAbs().sum() == 0.25f);
}

namespace {

// The float nearest to x, ties to even, from integer operations alone: the top
// 24 bits, rounded up when the rest is over half their last bit or exactly half
// with the last bit odd, then scaled by 2^shift (std::ldexp of a 24-bit integer
// is exact). It trusts no 64-bit conversion of the machine or of a tool: valgrind,
// for one, converts I64 to F32 through F64 and so rounds twice.
float nearest_float(std::uint64_t x) {
  int n = 0;
  while (n < 64 && (x >> n) != 0u) ++n;
  if (n <= 24) return static_cast<float>(static_cast<std::uint32_t>(x));
  int shift = n - 24;
  std::uint64_t m = x >> shift;
  const std::uint64_t rest = x & ((std::uint64_t{1} << shift) - 1u);
  const std::uint64_t half = std::uint64_t{1} << (shift - 1);
  if (rest > half || (rest == half && (m & 1u) != 0u)) ++m;
  if (m == (std::uint64_t{1} << 24)) {
    m >>= 1;
    ++shift;
  }
  return std::ldexp(static_cast<float>(static_cast<std::uint32_t>(m)), shift);
}

float nearest_float(std::int64_t k) {
  const auto u = static_cast<std::uint64_t>(k);
  return k >= 0 ? nearest_float(u) : -nearest_float(std::uint64_t{0} - u);
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every exponent +-3, the halfway points between neighbouring floats and one
// either side, then 10^6 SplitMix64 draws at every shift: f(x) for each.
template <class F>
long for_probes(F&& f) {
  long checked = 0;
  for (int e = 0; e < 64; ++e) {
    const std::uint64_t base = std::uint64_t{1} << e;
    for (std::uint64_t d = 0; d <= 3; ++d) {
      f(base + d);
      f(base - d);
      checked += 2;
    }
    if (e >= 25) {
      const std::uint64_t half = std::uint64_t{1} << (e - 24);
      for (const std::uint64_t x : {base + half, base + 3 * half, base - half / 2}) {
        f(x - 1);
        f(x);
        f(x + 1);
        checked += 3;
      }
    }
  }
  f(~std::uint64_t{0});
  wmr::SplitMix64 g(0xF10A7u);
  for (int i = 0; i < 1000000; ++i) {
    const std::uint64_t r = g.next();
    f(r);
    f(r >> (i % 64));
    checked += 2;
  }
  return checked;
}

}  // namespace

TEST_CASE("nearest_float, the tests' integer reference, rounds ties to even", "[float]") {
  // 2^24 + 1 is halfway between 2^24 and 2^24 + 2: to even, down; 2^24 + 3 up.
  CHECK(nearest_float(std::uint64_t{(1u << 24) + 1u}) == 16777216.0f);
  CHECK(nearest_float(std::uint64_t{(1u << 24) + 3u}) == 16777220.0f);
  // 2^60 + 2^36 is a tie whose kept bit is even; one more is past it, up.
  const std::uint64_t t = (std::uint64_t{1} << 60) + (std::uint64_t{1} << 36);
  CHECK(nearest_float(t) == 0x1p60f);
  CHECK(nearest_float(t + 1) == 0x1p60f + 0x1p37f);
  CHECK(nearest_float(~std::uint64_t{0}) == 0x1p64f);  // rounds up a binade
  CHECK(nearest_float(std::int64_t{-5}) == -5.0f);
  CHECK(nearest_float(std::numeric_limits<std::int64_t>::min()) == -0x1p63f);
}

TEST_CASE("float_of_u64 and float_of_i64_soft (the Cortex-M0+ path) round to nearest even", "[float]") {
  // The soft path is the one the M0+ runs; here it is tested on the host against
  // the integer reference, negative values included, whatever the host uses.
  const long checked = for_probes([](std::uint64_t x) {
    REQUIRE(same_bits(wmr::float_of_u64(x), nearest_float(x)));
    const auto k = static_cast<std::int64_t>(x);  // two's complement: both signs
    REQUIRE(same_bits(wmr::float_of_i64_soft(k), nearest_float(k)));
    REQUIRE(same_bits(wmr::float_of_i64_soft(-(k >> 1)), nearest_float(-(k >> 1))));
  });
  CHECK(checked > 2000000);
  CHECK(wmr::float_of_i64_soft(std::numeric_limits<std::int64_t>::min()) == -0x1p63f);
  CHECK(wmr::float_of_i64_soft(0) == 0.0f);
}

TEST_CASE("scalar_of_count and float_of_i64 (the target's own conversion) round to nearest even", "[float]") {
  // On a host this is the compiler's int64 -> float, which the soft path must
  // equal; left out under valgrind, which rounds that conversion twice.
  const long checked = for_probes([](std::uint64_t x) {
    const auto k = static_cast<std::int64_t>(x);
    REQUIRE(same_bits(wmr::scalar_of_count<float>(k), nearest_float(k)));
    REQUIRE(same_bits(wmr::float_of_i64(k), wmr::float_of_i64_soft(k)));
    REQUIRE(same_bits(static_cast<float>(x), wmr::float_of_u64(x)));
  });
  CHECK(checked > 2000000);
  CHECK(wmr::scalar_of_count<double>(123456789012345) == 123456789012345.0);
}
