// Host real-time pacing for a fixed-step loop (wmr_sim --realtime): absolute
// deadlines t0 + k T on CLOCK_MONOTONIC, slept to with
// clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME), so the period never drifts
// whatever each step costs. Every wake-up records its lateness (wake-up time
// minus deadline) into storage reserved by start(): nothing allocates in the
// loop. report() gives p50, p99, max and the missed deadlines at the end.
//
//   wmr::rt::Pacer pacer;
//   pacer.start(std::chrono::milliseconds(1), n_steps);  // once, before the loop
//   for (k = 0; k < n_steps; ++k) { pacer.wait_next(); step(); }
//   std::fprintf(stderr, "%s\n", pacer.report().c_str());
//
// A deadline is *missed* when wait_next() is called after it has already
// passed (the previous step overran its period): the step then runs at once,
// late, and the schedule stays k T (no skipped periods, so a simulation keeps
// its time base). Lateness includes the sleep's wake-up jitter and any such
// overrun. POSIX (Linux).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <string>
#include <vector>

namespace wmr::rt {

/// Statistics of a set of lateness samples (nanoseconds).
struct LatenessStats {
  std::int64_t samples = 0;  ///< wake-ups recorded
  std::int64_t missed = 0;   ///< deadlines already past when the loop asked to wait
  std::int64_t dropped = 0;  ///< samples beyond the reserved capacity (counted in max/missed only)
  std::int64_t p50_ns = 0;   ///< median lateness (nearest rank)
  std::int64_t p99_ns = 0;   ///< 99th percentile (nearest rank)
  std::int64_t max_ns = 0;   ///< largest lateness
  double mean_ns = 0;
};

/// Nearest-rank percentile of sorted samples: the smallest sample with at
/// least p percent of the samples at or below it (p in (0, 100]); 0 if empty.
std::int64_t percentile_sorted(const std::int64_t* sorted, std::size_t n, double p) noexcept;

/// Statistics of `samples` (any order; sorted in place).
LatenessStats summarize(std::vector<std::int64_t>& samples, std::int64_t missed = 0, std::int64_t dropped = 0);

/// One line: "N steps at T: lateness p50 .. us, p99 .. us, max .. us, M missed deadlines".
std::string format_report(const LatenessStats& s, std::chrono::nanoseconds period);

class Pacer {
 public:
  Pacer() = default;

  /// The most samples kept for the percentiles, whatever the run's length.
  static constexpr std::size_t kMaxSamples = std::size_t{1} << 20;

  /// Reserve room for `expected_steps` samples, at most kMaxSamples (the only
  /// allocation: memory does not grow with the run), read the
  /// clock and set the first deadline one period from now. Returns false if
  /// the period is not positive or the clock cannot be read.
  bool start(std::chrono::nanoseconds period, std::size_t expected_steps);

  /// Sleep until the next deadline (absolute), record the lateness, advance
  /// the deadline by one period. Returns false if the clock fails (the loop
  /// may go on unpaced). Never allocates.
  bool wait_next() noexcept;

  /// Record one lateness sample as wait_next() does (also for tests).
  void record(std::int64_t lateness_ns, bool missed) noexcept;

  /// Statistics so far (sorts a copy of the samples: call at the end).
  LatenessStats stats() const;
  /// format_report(stats(), period()).
  std::string report() const;

  std::chrono::nanoseconds period() const noexcept { return std::chrono::nanoseconds(period_ns_); }
  std::size_t capacity() const noexcept { return samples_.capacity(); }
  std::int64_t steps() const noexcept { return steps_; }

 private:
  std::vector<std::int64_t> samples_;
  std::int64_t period_ns_ = 0;
  std::int64_t steps_ = 0, missed_ = 0, dropped_ = 0, max_ns_ = 0;
  timespec next_{};
};

}  // namespace wmr::rt
