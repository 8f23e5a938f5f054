// See outcome_tally.hpp.
#include "wmr/tools/outcome_tally.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace wmr::batch {
namespace {
std::string mm(double m) {
  char b[32];
  const std::to_chars_result r = std::to_chars(b, b + sizeof b, m * 1e3, std::chars_format::general, 3);
  return std::string(b, r.ptr) + " mm";
}
}  // namespace

void OutcomeTally::bin(double e) {
  const double d = e > 0 ? (std::log10(e) + 12) * kPerDecade : -1;
  // Bin 0: 0 and below 1e-12 m; the last: 1e6 m and above.
  const std::size_t i = d < 0 ? 0 : std::min(bins_.size() - 1, static_cast<std::size_t>(d) + 1);
  ++bins_[i];
}

void OutcomeTally::add(Outcome o, double e) {
  ++counts_[static_cast<std::size_t>(o)];
  if (!std::isfinite(e) || e < 0) return;
  ++finite_;
  if (bins_.empty() && values_.size() < kExactValues) {
    values_.push_back(e);
    return;
  }
  if (bins_.empty()) {  // past kExactValues: into the histogram, the values so far too
    bins_.assign(static_cast<std::size_t>(kPerDecade * kDecades + 2), 0);
    for (double v : values_) bin(v);
    values_.clear();
    values_.shrink_to_fit();
  }
  bin(e);
}

double OutcomeTally::quantile(double q, bool* exact) const {
  if (exact) *exact = bins_.empty();
  if (finite_ == 0) return std::nan("");
  if (bins_.empty()) {
    std::vector<double> v(values_);
    const std::size_t k = std::min(
        v.size() - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - (q > 0 ? 1 : 0));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
  }
  const std::uint64_t want = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(finite_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::uint64_t>(want, 1)) {
      if (i == 0) return 0;
      return std::pow(10.0, (static_cast<double>(i) - 0.5) / kPerDecade - 12);  // the bin's geometric middle
    }
  }
  return std::pow(10.0, kDecades - 12.0);
}

std::string OutcomeTally::line() const {
  std::string out;
  for (Outcome o : {Outcome::Ok, Outcome::Lost, Outcome::Diverged, Outcome::Tipped, Outcome::Infeasible,
                    Outcome::TooShort, Outcome::Interrupted}) {
    if (o == Outcome::Interrupted && count(o) == 0) continue;
    out += (out.empty() ? "" : ", ") + std::to_string(count(o)) + " " + to_string(o);
  }
  out += ", " + std::to_string(refused_) + " refused";
  if (finite_ == 0) return out + "; no steady error";
  bool exact = true;
  const double med = quantile(0.5, &exact), p95 = quantile(0.95);
  const char* approx = exact ? "" : "~";
  return out + "; steady error median " + approx + mm(med) + ", 95th percentile " + approx + mm(p95) + " (of " +
         std::to_string(finite_) + ")";
}

}  // namespace wmr::batch
