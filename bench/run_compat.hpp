// run_scenario_of(s, csv): one scenario run, as the library at hand runs it. The performance report
// builds this tree's bench/ against its baseline commit too (scripts/perf-report.sh), which predates
// wmr::simulate: both spellings compile here.
#pragma once

#include <stdexcept>
#include <type_traits>
#include <utility>

#include "wmr/tools/scenario.hpp"

namespace wmr_bench {

/// One scenario run, as the library at hand runs it: wmr::simulate (its Result's value) where the library has
/// it, else the run_scenario it replaced (the report's baseline build predates simulate; found by ADL on the
/// scenario's type, so this compiles against either).
namespace run_detail {
template <class S, class Csv>
auto run(const S& s, Csv* csv, int) -> std::decay_t<decltype(simulate(s, csv).value())> {
  auto r = simulate(s, csv);
  if (!r.ok()) throw std::runtime_error(r.error().message());  // the benchmark stops with the message
  return std::move(r).value();
}
template <class S, class Csv>
wmr::ScenarioResult run(const S& s, Csv* csv, long) {
  return run_scenario(s, csv);
}
}  // namespace run_detail
template <class S, class Csv>
auto run_scenario_of(const S& s, Csv* csv) {
  return run_detail::run(s, csv, 0);
}

}  // namespace wmr_bench
