// OutcomeTally (src/wmr/tools/outcome_tally.hpp): exact quantiles while small,
// the histogram's within its stated 2.3% once past a million values.
#include <cmath>
#include <cstdint>

#include <catch2/catch.hpp>

#include "wmr/tools/outcome_tally.hpp"

using wmr::Outcome;
using wmr::batch::OutcomeTally;

TEST_CASE("outcome tally: exact order statistics while small, every outcome counted") {
  OutcomeTally t;
  for (int i = 1; i <= 20; ++i) t.add(i <= 15 ? Outcome::Ok : Outcome::Lost, i * 1e-3);
  t.add(Outcome::Diverged, std::nan(""));  // no steady error: counted, not in the quantiles
  t.add_refused();
  bool exact = false;
  CHECK(t.quantile(0.5, &exact) == 10e-3);  // the lower median of 20
  CHECK(exact);
  CHECK(t.quantile(0.95) == 19e-3);
  CHECK(t.count(Outcome::Ok) == 15);
  CHECK(t.count(Outcome::Lost) == 5);
  CHECK(t.count(Outcome::Diverged) == 1);
  CHECK(t.line() ==
        "15 ok, 5 lost, 1 diverged, 0 tipped, 0 infeasible, 0 too-short, 1 refused; steady error median 10 mm, "
        "95th percentile 19 mm (of 20)");
}

TEST_CASE("outcome tally: past a million values the histogram stays within 2.3 percent") {
  OutcomeTally t;
  const std::uint64_t n = OutcomeTally::kExactValues + 500000;
  // Log-uniform over 1e-6 .. 1 m, deterministic: quantile q is 10^(6 q - 6).
  for (std::uint64_t i = 0; i < n; ++i) t.add(Outcome::Ok, std::pow(10.0, 6.0 * (i + 0.5) / n - 6));
  bool exact = true;
  const double med = t.quantile(0.5, &exact);
  CHECK(!exact);
  CHECK(med == Approx(1e-3).epsilon(0.023));
  CHECK(t.quantile(0.95) == Approx(std::pow(10.0, 6 * 0.95 - 6)).epsilon(0.023));
  CHECK(t.line().find("median ~") != std::string::npos);
}
