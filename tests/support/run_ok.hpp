// run_ok(s): wmr::simulate(s) without a CSV, REQUIRE'd to run (its error, if
// any, printed): the tests of the runner's results (outcomes, sensors, fits, batches).
#pragma once

#include <catch2/catch.hpp>

#include "wmr/tools/scenario.hpp"

inline wmr::ScenarioResult run_ok(const wmr::Scenario& s) {
  wmr::Result<wmr::ScenarioResult> r = wmr::simulate(s, nullptr);
  INFO("simulate: " << r.error().message());
  REQUIRE(r.ok());
  return std::move(r).value();
}
