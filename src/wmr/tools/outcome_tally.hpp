// wmr-asmc -- a batch's outcomes counted and its steady errors' median and
// 95th percentile, in memory bounded whatever the plan's size (issue 25):
// exact up to kExactValues values, then a histogram of 100 bins per decade
// from 1e-12 m to 1e6 m (a quantile then within 2.3% of the exact one, said
// with "~"). Not thread-safe: fed from the batch's calling thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "wmr/metrics.hpp"

namespace wmr::batch {

class OutcomeTally {
 public:
  static constexpr std::size_t kExactValues = 1000000;

  void add(Outcome o, double steady_error);
  void add_refused() noexcept { ++refused_; }
  std::uint64_t count(Outcome o) const noexcept { return counts_[static_cast<std::size_t>(o)]; }
  std::uint64_t refused() const noexcept { return refused_; }
  /// The q-quantile (0..1) of the finite steady errors, NaN when none;
  /// `exact` says whether it is the exact order statistic.
  double quantile(double q, bool* exact = nullptr) const;
  /// "5 ok, 2 lost, 0 diverged, 0 tipped, 0 infeasible, 0 too-short, 0 refused; steady error median 1.2 mm,
  /// 95th percentile 8.4 mm (of 7)".
  std::string line() const;

 private:
  void bin(double e);
  static constexpr int kPerDecade = 100, kDecades = 18;  // 1e-12 .. 1e6 m
  std::array<std::uint64_t, 7> counts_{};
  std::uint64_t refused_ = 0;
  std::vector<double> values_;  // exact while small
  std::vector<std::uint64_t> bins_;
  std::uint64_t finite_ = 0;
};

}  // namespace wmr::batch
