// The host real-time pacer of wmr_sim --realtime: lateness statistics from
// injected samples (nearest-rank percentiles, missed and dropped counts), and
// the pacing loop's bookkeeping. No assertion depends on how fast the machine is.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <vector>

#include "wmr/random.hpp"
#include "wmr/tools/realtime.hpp"

using wmr::rt::LatenessStats;
using wmr::rt::Pacer;

namespace {

// 1..n shuffled with a fixed seed (Fisher-Yates on SplitMix64).
std::vector<std::int64_t> shuffled(std::int64_t n, std::uint64_t seed) {
  std::vector<std::int64_t> v;
  for (std::int64_t i = 1; i <= n; ++i) v.push_back(i);
  wmr::SplitMix64 rng(seed);
  for (std::size_t i = v.size() - 1; i > 0; --i) std::swap(v[i], v[rng.next() % (i + 1)]);
  return v;
}

std::int64_t now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}

}  // namespace

TEST_CASE("nearest-rank percentiles of 1..100 in any order", "[realtime]") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    std::vector<std::int64_t> v = shuffled(100, seed);
    const LatenessStats s = wmr::rt::summarize(v);
    CHECK(s.samples == 100);
    CHECK(s.p50_ns == 50);  // 50 of the 100 samples are <= 50
    CHECK(s.p99_ns == 99);
    CHECK(s.max_ns == 100);
    CHECK(s.mean_ns == Approx(50.5));
    CHECK(s.missed == 0);
  }
}

TEST_CASE("percentiles of small and skewed sets", "[realtime]") {
  std::vector<std::int64_t> one{7};
  LatenessStats s = wmr::rt::summarize(one);
  CHECK(s.p50_ns == 7);
  CHECK(s.p99_ns == 7);
  CHECK(s.max_ns == 7);

  std::vector<std::int64_t> two{20, 10};
  s = wmr::rt::summarize(two);
  CHECK(s.p50_ns == 10);
  CHECK(s.p99_ns == 20);

  // 1000 samples: 989 at 5 us, 10 at 80 us, one 2 ms outlier. p99 is rank 990.
  std::vector<std::int64_t> skew(989, 5000);
  skew.insert(skew.end(), 10, 80000);
  skew.push_back(2000000);
  std::reverse(skew.begin(), skew.end());
  s = wmr::rt::summarize(skew);
  CHECK(s.p50_ns == 5000);
  CHECK(s.p99_ns == 80000);
  CHECK(s.max_ns == 2000000);

  std::vector<std::int64_t> none;
  s = wmr::rt::summarize(none);
  CHECK(s.samples == 0);
  CHECK(s.max_ns == 0);
}

TEST_CASE("percentile_sorted: rank = ceil(p n / 100)", "[realtime]") {
  const std::int64_t v[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  CHECK(wmr::rt::percentile_sorted(v, 10, 10) == 1);
  CHECK(wmr::rt::percentile_sorted(v, 10, 10.5) == 2);
  CHECK(wmr::rt::percentile_sorted(v, 10, 50) == 5);
  CHECK(wmr::rt::percentile_sorted(v, 10, 90) == 9);
  CHECK(wmr::rt::percentile_sorted(v, 10, 99) == 10);
  CHECK(wmr::rt::percentile_sorted(v, 10, 100) == 10);
  CHECK(wmr::rt::percentile_sorted(v, 0, 50) == 0);
}

TEST_CASE("record(): missed deadlines, capacity, dropped samples keep the max", "[realtime]") {
  Pacer p;
  REQUIRE(p.start(std::chrono::milliseconds(1), 4));
  const std::size_t cap = p.capacity();
  REQUIRE(cap >= 4);
  // Fill exactly the reserved capacity, then two more (one of them the max).
  for (std::size_t i = 0; i < cap; ++i) p.record(static_cast<std::int64_t>(1000 * (i + 1)), i == 1);
  p.record(9000000, true);
  p.record(10, false);
  CHECK(p.capacity() == cap);  // no growth: nothing allocated after start
  const LatenessStats s = p.stats();
  CHECK(s.samples == static_cast<std::int64_t>(cap) + 2);
  CHECK(s.dropped == 2);
  CHECK(s.missed == 2);
  CHECK(s.max_ns == 9000000);
  CHECK(s.p99_ns == static_cast<std::int64_t>(1000 * cap));  // percentiles over the kept samples
  const std::string r = p.report();
  CHECK(r.find("missed deadlines") != std::string::npos);
  CHECK(r.find("max 9000.0 us") != std::string::npos);
  CHECK(r.find("left out of the percentiles") != std::string::npos);
}

TEST_CASE("report() formats microseconds", "[realtime]") {
  LatenessStats s;
  s.samples = 3;
  s.p50_ns = 52300;
  s.p99_ns = 81000;
  s.max_ns = 1250000;
  s.missed = 1;
  const std::string r = wmr::rt::format_report(s, std::chrono::milliseconds(1));
  CHECK(r == "3 steps at 1 ms: lateness p50 52.3 us, p99 81.0 us, max 1250.0 us, 1 missed deadline");
}

TEST_CASE("start() refuses a non-positive period, and wait_next() needs start()", "[realtime]") {
  Pacer p;
  CHECK_FALSE(p.wait_next());
  CHECK_FALSE(p.start(std::chrono::nanoseconds(0), 10));
  CHECK_FALSE(p.start(std::chrono::nanoseconds(-5), 10));
}

TEST_CASE("wait_next(): absolute deadlines, one sample per step, no growth", "[realtime]") {
  Pacer p;
  const int n = 25;
  const std::int64_t T = 1000000;  // 1 ms
  const std::int64_t t0 = now_ns();
  REQUIRE(p.start(std::chrono::nanoseconds(T), n));
  const std::size_t cap = p.capacity();
  for (int k = 0; k < n; ++k) REQUIRE(p.wait_next());
  // The k-th wake-up is never before t0 + k T (absolute deadlines cannot run early).
  CHECK(now_ns() - t0 >= n * T);
  CHECK(p.steps() == n);
  CHECK(p.capacity() == cap);
  const LatenessStats s = p.stats();
  CHECK(s.samples == n);
  CHECK(s.dropped == 0);
  CHECK(s.p50_ns >= 0);
  CHECK(s.p50_ns <= s.p99_ns);
  CHECK(s.p99_ns <= s.max_ns);
  CHECK(s.missed <= n);
}

TEST_CASE("an overrun step counts a missed deadline and the schedule catches up", "[realtime]") {
  Pacer p;
  const std::int64_t T = 1000000;
  REQUIRE(p.start(std::chrono::nanoseconds(T), 8));
  REQUIRE(p.wait_next());
  // Busy for 3.5 periods: the next three deadlines have passed when we ask.
  const std::int64_t until = now_ns() + 3 * T + T / 2;
  while (now_ns() < until) {
  }
  for (int k = 0; k < 3; ++k) REQUIRE(p.wait_next());
  const LatenessStats s = p.stats();
  CHECK(s.missed >= 3);      // the three passed deadlines (scheduling may add more, never fewer)
  CHECK(s.max_ns >= 2 * T);  // the first late step ran >= 2.5 periods after its deadline
}

TEST_CASE("start() reserves at most kMaxSamples whatever the run's length (--realtime --duration 1e7)", "[realtime]") {
  Pacer p;
  REQUIRE(p.start(std::chrono::milliseconds(1), static_cast<std::size_t>(1e10)));  // 1e7 s at 1 kHz
  CHECK(p.capacity() <= Pacer::kMaxSamples);
  CHECK(p.capacity() >= 1000);
}
