// Recorded exogenous phases (exogenous_recording.hpp): a plant that replays a
// recording steps, bit for bit, as the plant that computes its own, whatever its
// amplitudes, scales, start and torques, past the recording's end and after a
// reset; a recording of another phase key is refused.
#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

#include "wmr/random.hpp"
#include "wmr/simulator.hpp"

using namespace wmr;

namespace {

template <class Scalar>
SlippingSimulator<Scalar> make(const SlipProfile<Scalar>& slip, const Disturbance<Scalar>& dist, Scalar dt,
                               Scalar x0 = Scalar(0)) {
  StateVector<Scalar> x = StateVector<Scalar>::Zero();
  x[state::kX] = x0;
  x[state::kTheta] = Scalar(0.3) * x0;
  return SlippingSimulator<Scalar>(SlippingWmr<Scalar>(RobotParameters<double>::table1().cast<Scalar>(), slip, dist),
                                   dt, x);
}

template <class Scalar>
bool same_bits(const StateVector<Scalar>& a, const StateVector<Scalar>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(Scalar) * 8) == 0;
}

/// Steps a (computing) and b (replaying) under the same pseudo-random torques; false at the first bit that differs.
template <class Scalar>
bool lockstep(SlippingSimulator<Scalar>& a, SlippingSimulator<Scalar>& b, int steps, std::uint64_t seed) {
  SplitMix64 rng(seed);
  for (int k = 0; k < steps; ++k) {
    const ControlVector<Scalar> tau(Scalar(20 * rng.uniform01() - 10), Scalar(20 * rng.uniform01() - 10));
    const Measurement<Scalar> ma = a.measure(), mb = b.measure();
    if (std::memcmp(ma.pose_rate.data(), mb.pose_rate.data(), 3 * sizeof(Scalar)) != 0) return false;
    const ExogenousSample<Scalar>&ea = a.true_exogenous(), &eb = b.true_exogenous();
    if (std::memcmp(ea.slip.accel.data(), eb.slip.accel.data(), 3 * sizeof(Scalar)) != 0 ||
        std::memcmp(ea.tau_d.data(), eb.tau_d.data(), 2 * sizeof(Scalar)) != 0)
      return false;
    a.advance(tau);
    b.advance(tau);
    if (!same_bits(a.state(), b.state())) return false;
  }
  return true;
}

template <class Scalar>
void replay_case() {
  // A repeating window (period 7 s: it wraps, where advance() falls back to phase()) over 10 s.
  const SlipProfile<Scalar> slip = SlipProfile<Scalar>::paper().repeating(Scalar(7));
  const Disturbance<Scalar> dist = Disturbance<Scalar>::paper();
  const Scalar dt = Scalar(0.002);
  const int n = 5000;
  std::vector<ExogenousPhases<Scalar>> store(2 * n + 1);
  ExogenousRecording<Scalar> rec(store.data(), store.size());
  make(slip, dist, dt).record_exogenous(rec, n);
  REQUIRE(rec.size() == store.size());  // two evaluations a step and the start

  SECTION("other amplitudes, scales, start and torques: the same bits, every evaluation replayed") {
    const SlipProfile<Scalar> s2 = slip.scaled(Scalar(0.7));
    const Disturbance<Scalar> d2 =
        dist.scaled(Scalar(1.3)).with_step(Scalar(3), Vector2<Scalar>(Scalar(1), Scalar(-2)));
    SlippingSimulator<Scalar> a = make(s2, d2, dt, Scalar(0.5)), b = make(s2, d2, dt, Scalar(0.5));
    REQUIRE(b.replay_exogenous(&rec));
    CHECK(lockstep(a, b, n, 7));
    CHECK(b.model().replayed() == rec.size());
  }
  SECTION("past the recording's end, and after a reset, it computes on: still the same bits") {
    SlippingSimulator<Scalar> a = make(slip, dist, dt), b = make(slip, dist, dt);
    ExogenousRecording<Scalar> shorter(store.data(), 2001);  // the first 1000 steps of the same recording
    make(slip, dist, dt).record_exogenous(shorter, n);
    REQUIRE(shorter.size() == 2001u);
    REQUIRE(b.replay_exogenous(&shorter));
    CHECK(lockstep(a, b, 1500, 11));
    CHECK(b.model().replayed() == 2001u);
    a.reset();
    b.reset();
    CHECK(lockstep(a, b, 300, 12));
  }
  SECTION("a recording of another key is refused and changes nothing") {
    SlippingSimulator<Scalar> other = make(SlipProfile<Scalar>::paper(), dist, dt);  // no repeat: another key
    CHECK_FALSE(other.replay_exogenous(&rec));
    SlippingSimulator<Scalar> half = make(slip, dist, dt / Scalar(2));  // another stage shift
    CHECK_FALSE(half.replay_exogenous(&rec));
    Disturbance<Scalar> d3 = Disturbance<Scalar>::paper().scaled(Scalar(0));  // no oscillation: another key
    SlippingSimulator<Scalar> quiet = make(slip, d3, dt);
    CHECK_FALSE(quiet.replay_exogenous(&rec));
    SlippingSimulator<Scalar> a = make(SlipProfile<Scalar>::paper(), dist, dt);
    CHECK(lockstep(a, other, 200, 3));
    CHECK(other.model().replayed() == 0u);
  }
}

}  // namespace

TEST_CASE("a replayed recording steps as computing does, bit for bit (double)", "[exogenous]") {
  replay_case<double>();
}

TEST_CASE("a replayed recording steps as computing does, bit for bit (float)", "[exogenous]") { replay_case<float>(); }

TEST_CASE("a wrong replay would be seen: entries shifted by one step differ", "[exogenous]") {
  // The property the cases above rely on: phases of other times give other states.
  const SlipProfile<double> slip = SlipProfile<double>::paper();
  const Disturbance<double> dist = Disturbance<double>::paper();
  std::vector<ExogenousPhases<double>> store(401);
  ExogenousRecording<double> rec(store.data(), store.size());
  make(slip, dist, 0.001).record_exogenous(rec, 200);
  for (std::size_t i = 0; i + 2 < store.size(); ++i)
    store[i] = ExogenousPhases<double>{store[i].t, store[i + 2].slip, store[i + 2].dist};
  SlippingSimulator<double> a = make(slip, dist, 0.001), b = make(slip, dist, 0.001);
  REQUIRE(b.replay_exogenous(&rec));
  CHECK_FALSE(lockstep(a, b, 200, 1));
}

TEST_CASE("a copy of a recording plant does not record: one sequence per recording", "[exogenous]") {
  std::vector<ExogenousPhases<double>> store(16);
  ExogenousRecording<double> rec(store.data(), store.size());
  SlippingWmr<double> p(RobotParameters<double>::table1(), SlipProfile<double>::paper(), Disturbance<double>::paper());
  p.set_stage_shift(0.0005);
  p.record_exogenous(&rec);
  p.exogenous(0.0);
  REQUIRE(rec.size() == 1u);
  SlippingWmr<double> q = p;  // copied mid-recording
  q.exogenous(0.0005);
  q.exogenous(0.001);
  CHECK(rec.size() == 1u);  // the copy computed, and wrote nothing
  SlippingWmr<double> r(RobotParameters<double>::table1());
  r = p;  // assigned: the same
  r.exogenous(0.0005);
  CHECK(rec.size() == 1u);
  p.exogenous(0.0005);  // the recording plant itself goes on
  CHECK(rec.size() == 2u);
}
