// wmr_tune's parts (src/wmr/tune): the search finds known minima within its
// budget and is a pure function of its seed; the parameters map and refuse as
// documented; the cost orders runs as documented; the trial log reads back
// bit for bit; a deliberately bad gain set is improved on a short scenario.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "wmr/tools/batch.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/prepare.hpp"
#include "wmr/tune/cost.hpp"
#include "wmr/tune/search.hpp"
#include "wmr/tune/tuning.hpp"

using namespace wmr;
using namespace wmr::tune;

namespace {

/// A plan of the default robot (Table 1) with `lists` set ("name", "list").
batch::Plan plan_of(const std::vector<std::pair<std::string, std::string>>& lists) {
  batch::Plan p;
  p.base.robot_file = std::string(WMR_DATA_DIR) + "wmr.urdf";
  const auto robot = tools::load_robot(p.base);
  REQUIRE(robot.ok());
  tools::apply_robot(p.base, robot.value(), FitInputs{});
  for (const auto& [name, list] : lists) {
    const Error err = p.set(name, list);
    INFO(err.message());
    REQUIRE(!err);
  }
  REQUIRE(!p.check());
  return p;
}

std::string refusal(const std::string& spec, batch::Plan p) {
  const auto r = parse_params(spec, p);
  return r.ok() ? std::string("accepted") : r.error().message();
}

}  // namespace

TEST_CASE("search: finds the minimum of a smooth bowl off the start, to 1e-3, within its budget") {
  const std::vector<double> c = {0.31, 0.74, 0.52};
  long long calls = 0;
  const Objective f = [&](const std::vector<double>& u, Phase, double& cost) {
    ++calls;
    cost = 0;
    for (std::size_t i = 0; i < u.size(); ++i) cost += (u[i] - c[i]) * (u[i] - c[i]);
    return true;
  };
  SearchSettings s;
  s.budget = 400;
  const SearchResult r = search({0.5, 0.5, 0.5}, s, f);
  CHECK(r.evaluations == calls);
  CHECK(r.evaluations <= s.budget);
  CHECK(r.evaluations >= s.budget - 5);  // the budget is spent, not left (a phase may end a few early)
  for (std::size_t i = 0; i < c.size(); ++i) CHECK(std::fabs(r.best_u[i] - c[i]) < 1e-3);
  CHECK(r.best_cost < 1e-6);
}

TEST_CASE("search: the global phase finds the deepest of several basins (not the one at the start)") {
  // A shallow basin at the start (0.5, 0.5), the deep one at (0.85, 0.15); a step (a failure's penalty)
  // over the corner u0 < 0.1 as the contest's costs have.
  const Objective f = [](const std::vector<double>& u, Phase, double& cost) {
    const double a = (u[0] - 0.5) * (u[0] - 0.5) + (u[1] - 0.5) * (u[1] - 0.5);
    const double b = (u[0] - 0.85) * (u[0] - 0.85) + (u[1] - 0.15) * (u[1] - 0.15);
    cost = std::min(0.5 + 10 * a, 10 * b) + (u[0] < 0.1 ? 20 : 0);
    return true;
  };
  SearchSettings s;
  s.budget = 300;
  const SearchResult r = search({0.5, 0.5}, s, f);
  CHECK(std::fabs(r.best_u[0] - 0.85) < 0.01);
  CHECK(std::fabs(r.best_u[1] - 0.15) < 0.01);
  CHECK(r.best_cost < 0.01);
}

TEST_CASE("search: a pure function of the seed and the costs, another seed gives other points") {
  auto run = [](std::uint64_t seed) {
    std::vector<std::vector<double>> points;
    const Objective f = [&](const std::vector<double>& u, Phase, double& cost) {
      points.push_back(u);
      cost = std::sin(7 * u[0]) + std::cos(5 * u[1]) + u[0] * u[1];
      return true;
    };
    SearchSettings s;
    s.budget = 60;
    s.seed = seed;
    search({0.5, 0.5}, s, f);
    return points;
  };
  const auto a = run(7), b = run(7), c = run(8);
  CHECK(a == b);  // bit for bit
  CHECK(a != c);
  REQUIRE(a.size() == 60);
  CHECK(a[0] == std::vector<double>{0.5, 0.5});  // the start first
}

TEST_CASE("search: the objective's stop ends it at once, the start's cost is always known") {
  int calls = 0;
  const Objective f = [&](const std::vector<double>&, Phase, double& cost) {
    cost = 1;
    return ++calls < 5;
  };
  SearchSettings s;
  s.budget = 100;
  const SearchResult r = search({0.2}, s, f);
  CHECK(r.stopped);
  CHECK(calls == 5);
  CHECK(r.evaluations == 4);
}

TEST_CASE("params: the unit interval maps onto [lo, hi], log or linear, ends exact, inverse clamped") {
  Param p;
  p.lo = 0.6;
  p.hi = 60;
  p.log = true;
  CHECK(p.value(0) == 0.6);
  CHECK(p.value(1) == 60);
  CHECK(p.value(0.5) == Approx(6).epsilon(1e-12));  // the geometric middle
  CHECK(p.unit(6) == Approx(0.5).epsilon(1e-12));
  CHECK(p.unit(1e9) == 1);
  CHECK(p.unit(1e-9) == 0);
  p.log = false;
  p.lo = -2;
  p.hi = 2;
  CHECK(p.value(0.75) == 1);
  CHECK(p.unit(1) == 0.75);
}

TEST_CASE("params: the controller's gains by default, from the training set's values (after the preset)") {
  batch::Plan p = plan_of({{"controller", "backstepping"}, {"preset", "paper"}});  // the laws' own constants
  const auto r = parse_params("", p);
  REQUIRE(r.ok());
  std::vector<std::string> names;
  for (const Param& q : r.value()) names.push_back(q.name);
  CHECK(names == std::vector<std::string>{"kanayama-kx", "kanayama-ky", "kanayama-ktheta", "wheel-kp", "wheel-ki"});
  CHECK(r.value()[0].start == 2);
  CHECK(r.value()[0].lo == 0.1);
  CHECK(r.value()[0].log);
  // fl-i's auto K_I starts in the middle of its interval (8: the auto rule's value at K = 6).
  batch::Plan fli_plan = plan_of({{"controller", "fl-i"}, {"preset", "paper"}});
  const auto fli = parse_params("gain-ki", fli_plan);
  REQUIRE(fli.ok());
  CHECK(fli.value()[0].start == Approx(8).epsilon(1e-12));  // the middle of [0.008, 8000]
}

TEST_CASE("params: an interval, a component, and every refusal names --tune and why") {
  batch::Plan p = plan_of({{"controller", "asmc"}, {"traj", "line,circle"}});
  const auto r = parse_params("gain-k1,lambda=0.5:8:lin,mhat-ratio=0.5:1", p);
  REQUIRE(r.ok());
  CHECK(r.value()[0].component == 0);
  CHECK(!r.value()[1].log);
  CHECK(r.value()[1].hi == 8);
  CHECK(r.value()[2].start == 0.8);
  CHECK_THAT(refusal("banana", p), Catch::Contains("--tune banana: no such option"));
  CHECK_THAT(refusal("plant", p), Catch::Contains("only real-valued options"));
  CHECK_THAT(refusal("smc-eta", p), Catch::Contains("does not use it"));
  CHECK_THAT(refusal("mhat-ratio", p), Catch::Contains("no default tuning interval"));
  CHECK_THAT(refusal("gain-k=5:1", p), Catch::Contains("LO must be below HI"));
  CHECK_THAT(refusal("gain-k=-1:5:log", p), Catch::Contains("positive"));
  CHECK_THAT(refusal("gain-k=1:1e9", p), Catch::Contains("--tune gain-k=1:1e9"));
  CHECK_THAT(refusal("gain-k=1:0x10", p), Catch::Contains("finite numbers"));
  CHECK_THAT(refusal("gain-k=1:5:cube", p), Catch::Contains("LO:HI, LO:HI:log"));
  CHECK_THAT(refusal("gain-k,gain-k", p), Catch::Contains("given twice"));
  CHECK_THAT(refusal("gain-k,gain-k2", p), Catch::Contains("both as one value and by its components"));
  CHECK_THAT(refusal("gain-k,", p), Catch::Contains("an empty name"));
  CHECK_THAT(refusal("", plan_of({{"controller", "asmc,fl"}})), Catch::Contains("one controller at a time"));
  CHECK_THAT(refusal("", plan_of({{"gain-k", "3,6"}})), Catch::Contains("also a list of the training set"));
  batch::Plan sampled = plan_of({});
  sampled.sample = 2;
  REQUIRE(!sampled.set("gain-k", "3:6"));
  CHECK_THAT(refusal("", sampled), Catch::Contains("also a list"));
}

TEST_CASE("params: a tuned option given one value starts the search there, for every scenario") {
  batch::Plan p = plan_of({{"traj", "line,circle"}, {"gain-k", "12"}, {"gamma", "0.5"}});
  const auto r = parse_params("gain-k,gamma", p);
  REQUIRE(r.ok());
  CHECK(r.value()[0].start == 12);
  CHECK(r.value()[1].start == 0.5);
  CHECK(p.axes.size() == 1);  // traj alone
  CHECK(p.size() == 2);
  const batch::Plan q = with_values(p, r.value(), {20, 0.25});
  CHECK(q.at(0).gain("gain-k", 1) == 20);
  CHECK(q.at(1).gain("gamma") == 0.25);
}

TEST_CASE("params: with_values sets every scenario of the plan and marks the options given") {
  batch::Plan p = plan_of({{"traj", "line,circle"}});
  const auto r = parse_params("gain-k2,gamma", p);
  REQUIRE(r.ok());
  const batch::Plan q = with_values(p, r.value(), {17, 0.01});
  for (std::uint64_t i = 0; i < q.size(); ++i) {
    const Scenario s = q.at(i);
    CHECK(s.gain("gain-k", 0) == 6);
    CHECK(s.gain("gain-k", 1) == 17);
    CHECK(s.gain("gamma") == 0.01);
  }
  CHECK(q.given.count("gain-k") == 1);
}

TEST_CASE("cost: a run that is not ok costs more than any ok run, halving the error lowers it by ln 2") {
  batch::Row ok;
  ok.scenario = Scenario{};
  ok.result.outcome = Outcome::Ok;
  ok.result.ok_threshold = 0.075;
  ok.result.metrics.steady_error = 0.01;
  ok.result.metrics.rms_error = 0.05;
  ok.result.metrics.energy = 0;
  ok.result.metrics.torque_variation = 0;
  batch::Row better = ok;
  better.result.metrics.steady_error = 0.005;
  better.result.metrics.rms_error = 0.025;
  CHECK(run_cost(ok) - run_cost(better) == Approx(1.2 * std::log(2.0)).epsilon(1e-3));
  // The worst ok run: at the threshold, a huge transient, the torque at its limit, chattering.
  batch::Row worst = ok;
  worst.result.metrics.steady_error = 0.075;
  worst.result.metrics.rms_error = 100;
  worst.result.metrics.energy = 1e9;
  worst.result.metrics.torque_variation = 1e9;
  batch::Row lost = better;
  lost.result.outcome = Outcome::Lost;
  CHECK(run_cost(lost) > run_cost(worst) + 10);
  batch::Row diverged = lost;
  diverged.result.outcome = Outcome::Diverged;
  diverged.result.metrics.steady_error = TrackingMetrics::kNa;
  CHECK(run_cost(diverged) > run_cost(lost));
  batch::Row refused = ok;
  refused.refused = true;
  CHECK(run_cost(refused) >= cost_weights::kFailure);
  const Summary s = summarise({ok, better, lost});
  CHECK(s.runs == 3);
  CHECK(s.ok == 2);
  CHECK(s.median_steady == 0.005);  // 0.005, 0.005 (lost's), 0.01: nearest rank
  CHECK(s.cost == Approx((run_cost(ok) + run_cost(better) + run_cost(lost)) / 3));
  CHECK(nearest_rank({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 0.95) == 10);
  CHECK(nearest_rank({1, 2, 3, 4}, 0.5) == 2);
}

TEST_CASE("log: rows read back bit for bit, another tuning's log is refused") {
  batch::Plan p = plan_of({{"traj", "line"}});
  const auto r = parse_params("gain-k,lambda", p);
  REQUIRE(r.ok());
  const SearchSettings s;
  const std::uint64_t fp = fingerprint(p, r.value(), s);
  std::string text;
  for (const std::string& c : log_columns(r.value())) text += (text.empty() ? "" : ",") + c;
  text += "\n";
  Trial t;
  t.u = {0.1 / 3, 2.0 / 3};
  t.values = {r.value()[0].value(t.u[0]), r.value()[1].value(t.u[1])};
  t.summary.cost = -1.0 / 7;
  t.summary.runs = 3;
  t.summary.ok = 2;
  t.summary.median_steady = 1e-4 / 3;
  text += log_row(t, t.summary.cost, fp);
  Trial t2 = t;
  t2.index = 1;
  t2.phase = Phase::Global;
  text += log_row(t2, t.summary.cost, fp);
  const std::string path = "tune_log_test.csv";
  std::ofstream(path) << text;
  const auto back = read_log(path, r.value(), fp);
  REQUIRE(back.ok());
  REQUIRE(back.value().size() == 2);
  CHECK(back.value()[0].u == t.u);
  CHECK(back.value()[0].summary.cost == t.summary.cost);
  CHECK(back.value()[0].summary.median_steady == t.summary.median_steady);
  CHECK(back.value()[1].phase == Phase::Global);
  const auto other = read_log(path, r.value(), fp ^ 1);
  REQUIRE(!other.ok());
  CHECK_THAT(other.error().message(), Catch::Contains("another tuning"));
  const auto fewer = parse_params("gain-k", p);
  CHECK_THAT(read_log(path, fewer.value(), fp).error().message(), Catch::Contains("columns differ"));
  // Another training set or another seed: another fingerprint.
  SearchSettings s2;
  s2.seed = 2;
  CHECK(fingerprint(p, r.value(), s2) != fp);
  CHECK(fingerprint(plan_of({{"traj", "circle"}}), r.value(), s) != fp);
  std::remove(path.c_str());
}

TEST_CASE("tuning: a deliberately bad gain set (fl, K = 0.8, Lambda 0.3) is improved 5 times on a short run") {
  batch::Plan p = plan_of({{"controller", "fl"}, {"traj", "line,circle"}, {"duration", "10"}});
  p.base.set_gain("gain-k", 0.8);
  p.base.set_gain("lambda", 0.3);
  p.given.insert("gain-k");
  p.given.insert("lambda");
  const auto params = parse_params("gain-k,lambda", p);
  REQUIRE(params.ok());
  std::vector<double> u0;
  for (const Param& q : params.value()) u0.push_back(q.unit(q.start));
  Summary start, best;
  const Objective f = [&](const std::vector<double>& u, Phase phase, double& cost) {
    std::vector<double> v;
    for (std::size_t i = 0; i < u.size(); ++i) v.push_back(params.value()[i].value(u[i]));
    batch::RunOptions o;
    o.jobs = 2;
    const Summary s = summarise(batch::run(with_values(p, params.value(), v), 0, p.size(), o));
    if (phase == Phase::Start) start = s;
    if (phase == Phase::Start || s.cost < best.cost) best = s;
    cost = s.cost;
    return true;
  };
  SearchSettings s;
  s.budget = 25;
  const SearchResult r = search(u0, s, f);
  INFO("start: cost " << start.cost << ", median " << start.median_steady << " m, ok " << start.ok << "; best: cost "
                      << best.cost << ", median " << best.median_steady << " m, ok " << best.ok);
  CHECK(r.best_cost == best.cost);
  CHECK(start.ok < 2);  // the bad set does not even settle
  CHECK(best.ok == 2);
  CHECK(best.median_steady < start.median_steady / 5);
}
