#include "wmr/tools/realtime.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>

namespace wmr::rt {
namespace {

constexpr std::int64_t kNsPerS = 1000000000;

std::int64_t to_ns(const timespec& t) noexcept {
  return static_cast<std::int64_t>(t.tv_sec) * kNsPerS + static_cast<std::int64_t>(t.tv_nsec);
}

void add_ns(timespec& t, std::int64_t ns) noexcept {
  std::int64_t nsec = static_cast<std::int64_t>(t.tv_nsec) + ns;
  t.tv_sec += static_cast<time_t>(nsec / kNsPerS);
  nsec %= kNsPerS;
  t.tv_nsec = static_cast<long>(nsec);
}

}  // namespace

std::int64_t percentile_sorted(const std::int64_t* sorted, std::size_t n, double p) noexcept {
  if (n == 0) return 0;
  if (!(p > 0)) return sorted[0];
  if (p >= 100) return sorted[n - 1];
  // rank = ceil(p/100 n), 1-based; computed in integers where p n/100 is exact.
  const double r = std::ceil(p / 100.0 * static_cast<double>(n) - 1e-9);
  std::size_t rank = r < 1 ? 1 : static_cast<std::size_t>(r);
  if (rank > n) rank = n;
  return sorted[rank - 1];
}

LatenessStats summarize(std::vector<std::int64_t>& samples, std::int64_t missed, std::int64_t dropped) {
  LatenessStats s;
  s.samples = static_cast<std::int64_t>(samples.size()) + dropped;
  s.missed = missed;
  s.dropped = dropped;
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  s.p50_ns = percentile_sorted(samples.data(), samples.size(), 50);
  s.p99_ns = percentile_sorted(samples.data(), samples.size(), 99);
  s.max_ns = samples.back();
  double sum = 0;
  for (std::int64_t v : samples) sum += static_cast<double>(v);
  s.mean_ns = sum / static_cast<double>(samples.size());
  return s;
}

std::string format_report(const LatenessStats& s, std::chrono::nanoseconds period) {
  char buf[256];
  const double T_ms = static_cast<double>(period.count()) / 1e6;
  std::snprintf(
      buf, sizeof buf, "%lld steps at %g ms: lateness p50 %.1f us, p99 %.1f us, max %.1f us, %lld missed deadline%s",
      static_cast<long long>(s.samples), T_ms, static_cast<double>(s.p50_ns) / 1e3, static_cast<double>(s.p99_ns) / 1e3,
      static_cast<double>(s.max_ns) / 1e3, static_cast<long long>(s.missed), s.missed == 1 ? "" : "s");
  std::string out(buf);
  if (s.dropped > 0) {
    std::snprintf(buf, sizeof buf, " (%lld samples beyond the reserved %lld left out of the percentiles)",
                  static_cast<long long>(s.dropped), static_cast<long long>(s.samples - s.dropped));
    out += buf;
  }
  return out;
}

bool Pacer::start(std::chrono::nanoseconds period, std::size_t expected_steps) {
  if (period.count() <= 0) return false;
  period_ns_ = period.count();
  samples_.clear();
  // O(1) memory: at most kMaxSamples samples are kept (8 MiB, 17 min at 1 kHz);
  // later ones count in max and missed only (LatenessStats::dropped).
  samples_.reserve(std::min(expected_steps, kMaxSamples));
  steps_ = missed_ = dropped_ = max_ns_ = 0;
  if (clock_gettime(CLOCK_MONOTONIC, &next_) != 0) return false;
  add_ns(next_, period_ns_);
  return true;
}

void Pacer::record(std::int64_t lateness_ns, bool missed) noexcept {
  ++steps_;
  if (missed) ++missed_;
  if (lateness_ns > max_ns_) max_ns_ = lateness_ns;
  if (samples_.size() < samples_.capacity())
    samples_.push_back(lateness_ns);  // within the reserved capacity: no allocation
  else
    ++dropped_;
}

bool Pacer::wait_next() noexcept {
  if (period_ns_ <= 0) return false;
  timespec now{};
  if (clock_gettime(CLOCK_MONOTONIC, &now) != 0) return false;
  const bool missed = to_ns(now) > to_ns(next_);
  if (!missed) {
    int rc;
    do {
      rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr);
    } while (rc == EINTR);  // a signal: sleep on to the same absolute deadline
    if (rc != 0) return false;
    if (clock_gettime(CLOCK_MONOTONIC, &now) != 0) return false;
  }
  const std::int64_t late = to_ns(now) - to_ns(next_);
  record(late > 0 ? late : 0, missed);
  add_ns(next_, period_ns_);
  return true;
}

LatenessStats Pacer::stats() const {
  std::vector<std::int64_t> copy(samples_);
  LatenessStats s = summarize(copy, missed_, dropped_);
  if (max_ns_ > s.max_ns) s.max_ns = max_ns_;  // a dropped sample may hold the max
  return s;
}

std::string Pacer::report() const { return format_report(stats(), period()); }

}  // namespace wmr::rt
