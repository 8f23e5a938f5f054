// The SRWNN of eqs. (14)-(15): output formula, analytic Jacobian against
// central finite differences for every weight, self-feedback memory, the
// initial-weight schemes and the dilation projection.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "wmr/srwnn.hpp"

using namespace wmr;

namespace {
template <class Net>
void randomise_active(Net& net, SplitMix64& rng) {
  // Weights where the wavelets are active (|z| ~ 1), memory nonzero.
  auto& w = net.weights();
  for (int i = 0; i < Net::kWeights; ++i) w[i] = 2 * rng.uniform01() - 1;
  for (int i = Net::kDilation; i < Net::kRho; ++i) w[i] = 0.5 + rng.uniform01();
}

template <class Net>
typename Net::InputVector random_input(SplitMix64& rng) {
  typename Net::InputVector x;
  for (int k = 0; k < Net::kInputs; ++k) x[k] = 2 * rng.uniform01() - 1;
  return x;
}

template <int PN>
void check_jacobian(std::uint64_t seed) {
  using Net = Srwnn<double, 4, PN>;
  SplitMix64 rng(seed);
  for (int trial = 0; trial < 20; ++trial) {
    Net net;
    randomise_active(net, rng);
    // Build a nonzero memory phi(N-1) with one step, then evaluate.
    net.forward(random_input<Net>(rng));
    net.commit_memory();
    const typename Net::InputVector x = random_input<Net>(rng);
    net.forward(x);
    typename Net::WeightVector g;
    net.gradient(g);
    for (int i = 0; i < Net::kWeights; ++i) {
      const double h = 1e-6;
      Net plus = net, minus = net;  // same memory: phi(N-1) held constant
      plus.weights()[i] += h;
      minus.weights()[i] -= h;
      const double fd = (plus.forward(x) - minus.forward(x)) / (2 * h);
      INFO("PN " << PN << " weight " << i << " analytic " << g[i] << " fd " << fd);
      CHECK(g[i] == Approx(fd).margin(1e-8).epsilon(1e-6));
    }
  }
}
}  // namespace

TEST_CASE("SRWNN weight vector layout: 17 weights for 4 inputs and 1 product node", "[srwnn]") {
  STATIC_REQUIRE(Srwnn<double, 4, 1>::kWeights == 17);
  STATIC_REQUIRE(Srwnn<double, 4, 3>::kWeights == 4 + 3 * 12 + 3);
}

TEST_CASE("SRWNN output follows eq. (14)", "[srwnn]") {
  using Net = Srwnn<double, 2, 2>;
  Net net;
  auto& w = net.weights();
  // a, beta(2x2), vs(2x2), rho(2x2), v(2)
  w << 0.3, -0.2, /**/ 0.1, 0.4, -0.3, 0.2, /**/ 0.9, 1.1, 0.7, 1.3, /**/ 0.5, -0.4, 0.2, 0.6, /**/ 1.5, -0.8;
  auto phi = [](double z) { return -z * std::exp(-z * z / 2); };
  const Net::InputVector x1(0.6, -0.5);
  // First step: memory is 0, so rho has no effect.
  double expect = 0.3 * 0.6 - 0.2 * -0.5;
  const double p0 = phi((0.6 - 0.1) / 0.9) * phi((-0.5 - 0.4) / 1.1);
  const double p1 = phi((0.6 + 0.3) / 0.7) * phi((-0.5 - 0.2) / 1.3);
  expect += 1.5 * p0 - 0.8 * p1;
  CHECK(net.forward(x1) == Approx(expect).epsilon(1e-14));
  net.commit_memory();
  // Second step: z_jk = (x_k + rho_jk phi_jk(N-1) - beta_jk)/vs_jk.
  const double m00 = phi((0.6 - 0.1) / 0.9), m01 = phi((-0.5 - 0.4) / 1.1);
  const double m10 = phi((0.6 + 0.3) / 0.7), m11 = phi((-0.5 - 0.2) / 1.3);
  const Net::InputVector x2(0.1, 0.2);
  double e2 = 0.3 * 0.1 - 0.2 * 0.2;
  e2 += 1.5 * phi((0.1 + 0.5 * m00 - 0.1) / 0.9) * phi((0.2 - 0.4 * m01 - 0.4) / 1.1);
  e2 += -0.8 * phi((0.1 + 0.2 * m10 + 0.3) / 0.7) * phi((0.2 + 0.6 * m11 - 0.2) / 1.3);
  CHECK(net.forward(x2) == Approx(e2).epsilon(1e-14));
  net.reset_memory();
  CHECK(net.forward(x1) == Approx(expect).epsilon(1e-14));
}

TEST_CASE("SRWNN analytic Jacobian matches central finite differences for every weight", "[srwnn]") {
  check_jacobian<1>(1);
  check_jacobian<3>(2);
}

TEST_CASE("SRWNN Jacobian is exact where a wavelet is exactly zero", "[srwnn]") {
  // z = 0 for input 0 -> phi = 0: the product has a zero factor; a division-based
  // leave-one-out product would give NaN.
  using Net = Srwnn<double, 2, 1>;
  Net net;
  net.weights() << 0, 0, /*beta*/ 0.5, 0.1, /*vs*/ 1, 1, /*rho*/ 0, 0, /*v*/ 2;
  net.forward(Net::InputVector(0.5, 0.3));
  Net::WeightVector g;
  net.gradient(g);
  REQUIRE(g.allFinite());
  // dy/dbeta_00 = -v phi'(0) phi(z_01)/vs = -2 * (-1) * phi(0.2)
  const double phi02 = -0.2 * std::exp(-0.02);
  CHECK(g[Net::kBeta] == Approx(2 * phi02).epsilon(1e-14));
  CHECK(g[Net::kBeta + 1] == 0.0);
}

TEST_CASE("initial weights: zero output by default, the paper's U[0,1] on request, reproducible", "[srwnn]") {
  using Net = Srwnn<double, 4, 1>;
  SplitMix64 r1(42), r2(42), r3(43);
  Net a, b, c;
  a.initialise(WeightInit::ZeroOutput, r1);
  b.initialise(WeightInit::ZeroOutput, r2);
  c.initialise(WeightInit::ZeroOutput, r3);
  CHECK(a.weights() == b.weights());
  CHECK(a.weights() != c.weights());
  SplitMix64 in(3);
  const Net::InputVector x = random_input<Net>(in) * 50;
  CHECK(a.forward(x) == 0.0);  // a = 0 and v = 0
  for (int i = Net::kBeta; i < Net::kRho; ++i) {
    CHECK(a.weights()[i] >= 0.0);
    CHECK(a.weights()[i] < 1.0);
  }
  for (int i = Net::kRho; i < Net::kV; ++i) CHECK(a.weights()[i] == 0.0);
  SplitMix64 r4(42);
  Net p;
  p.initialise(WeightInit::Paper, r4);
  CHECK(p.weights().head<4>().minCoeff() > 0.0);
  CHECK(p.weights()[Net::kV] > 0.0);
  CHECK(p.weights().segment<4>(Net::kRho).norm() == 0.0);
  // The generator's values are fixed (no std:: distribution): pin one.
  SplitMix64 pin(1);
  CHECK(pin.next() == 0x910a2dec89025cc1ULL);
}

TEST_CASE("dilation projection keeps vs away from zero with its sign", "[srwnn]") {
  using Net = Srwnn<double, 2, 1>;
  Net net;
  net.weights().setOnes();
  net.weights()[Net::kDilation] = 1e-9;
  net.weights()[Net::kDilation + 1] = -1e-9;
  CHECK(net.project_dilations(1e-3));
  CHECK(net.weights()[Net::kDilation] == 1e-3);
  CHECK(net.weights()[Net::kDilation + 1] == -1e-3);
  CHECK_FALSE(net.project_dilations(1e-3));
  net.weights()[Net::kDilation] = std::nan("");
  CHECK(net.project_dilations(1e-3));
  CHECK(net.weights()[Net::kDilation] == 1e-3);
}

TEST_CASE("float initial weights are drawn without double arithmetic and equal the float of the double draw",
          "[srwnn]") {
  SplitMix64 a(0x5EEDu), b(0x5EEDu);
  for (int i = 0; i < 200000; ++i) {
    const float f = a.uniform01<float>();
    const double d = b.uniform01();
    REQUIRE(f == static_cast<float>(d));
    REQUIRE(f >= 0.0f);
    REQUIRE(f <= 1.0f);  // a draw within 2^-25 of 1 rounds to 1 in float, as the double's float did
  }
  Srwnn<float, 4, 2> nf;
  Srwnn<double, 4, 2> nd;
  SplitMix64 ra(7), rb(7);
  nf.initialise(WeightInit::Paper, ra);
  nd.initialise(WeightInit::Paper, rb);
  CHECK(nf.weights() == nd.weights().cast<float>());
}

TEST_CASE("float wavelet exp: within 2 ulp of e^x over [-96 ln 2, 0], 0 below, NaN stays NaN", "[srwnn]") {
  double worst = 0;
  std::size_t n = 0;
  // Every 61st float from -0 down to -96 ln 2 (about 17 million arguments), and the ends.
  for (std::uint32_t b = 0x80000000u; b <= 0xC2851592u; b += 61) {
    float x;
    std::memcpy(&x, &b, sizeof x);
    const double want = std::exp(static_cast<double>(x));
    if (want < 0x1p-96) continue;
    const float got = exp_nonpositive_flushed(x);
    const double ulp = std::ldexp(1.0, std::ilogb(static_cast<float>(want)) - 23);
    worst = std::max(worst, std::fabs(static_cast<double>(got) - want) / ulp);
    ++n;
  }
  INFO(n << " arguments, worst " << worst << " ulp");
  CHECK(n > 15000000);
  CHECK(worst <= 2.0);
  CHECK(exp_nonpositive_flushed(0.0f) == 1.0f);
  CHECK(exp_nonpositive_flushed(-0.0f) == 1.0f);
  CHECK(exp_nonpositive_flushed(-1e-40f) == 1.0f);  // a subnormal argument
  CHECK(exp_nonpositive_flushed(-66.6f) == 0.0f);   // e^x < 2^-96: flushed, as flush_tiny does
  CHECK(exp_nonpositive_flushed(-INFINITY) == 0.0f);
  CHECK(std::isnan(exp_nonpositive_flushed(std::nanf(""))));
  CHECK(exp_nonpositive_flushed(1.0f) == std::exp(1.0f));  // outside its range: libm's
  CHECK(exp_nonpositive_flushed(-1.0f) == Approx(0.36787944117144233).epsilon(2.4e-7));
}
