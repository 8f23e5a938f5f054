// The batch runner's library (src/wmr/tools/batch.*): plans (grids and random
// samples), shards, the parallel run and the summary CSV; and the summary
// metrics checked against a scenario whose metrics are known in closed form.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "run_ok.hpp"
#include "wmr/tools/batch.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/scenario.hpp"
#include "wmr/tools/shared_exogenous.hpp"
#include "test_files.hpp"

using namespace wmr;
using namespace wmr::batch;

namespace {

Plan plan_of(std::initializer_list<std::pair<const char*, const char*>> knobs) {
  Plan p;
  for (const auto& kv : knobs) {
    const std::string err = p.set(kv.first, kv.second).message();
    INFO(kv.first << " " << kv.second << ": " << err);
    REQUIRE(err.empty());
  }
  return p;
}

using wmr_test::read_file;
using wmr_test::TempDir;

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

/// Equal, or both n/a (NaN): bit-for-bit results compare equal.
bool same(double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); }

bool same_metrics(const ScenarioResult& a, const ScenarioResult& b) {
  const TrackingMetrics &x = a.metrics, &y = b.metrics;
  return same(x.rms_error, y.rms_error) && same(x.steady_error, y.steady_error) &&
         same(x.max_error_after, y.max_error_after) && same(x.settle_time, y.settle_time) &&
         same(x.max_torque, y.max_torque) && same(x.max_torque_after, y.max_torque_after) && same(x.energy, y.energy) &&
         a.steps == b.steps && a.diverged == b.diverged && a.outcome == b.outcome &&
         same(a.max_wheel_speed, b.max_wheel_speed) && a.max_weight_norm == b.max_weight_norm &&
         a.final_weight_norm == b.final_weight_norm && a.faults_seen == b.faults_seen;
}

}  // namespace

TEST_CASE("grid: the product of the lists, first knob slowest, seed fastest, whatever the flag order") {
  // Flags given in an order different from the grid order.
  Plan p = plan_of({{"seed", "1..3"}, {"controller", "asmc,fl"}, {"traj", "line,circle"}, {"gain-k", "3,6/12"}});
  REQUIRE(p.check().ok());
  REQUIRE(p.size() == 2u * 2u * 2u * 3u);
  // Index = ((traj * 2 + controller) * 2 + gain) * 3 + seed.
  const Scenario s0 = p.at(0);
  CHECK(s0.trajectory == TrajectoryKind::Line);
  CHECK(s0.controller == "asmc");
  CHECK(s0.gain("gain-k", 0) == 3.0);
  CHECK(s0.gain("gain-k", 1) == 3.0);
  CHECK(s0.seed == 1u);
  const Scenario s1 = p.at(1);
  CHECK(s1.seed == 2u);
  CHECK(s1.gain("gain-k", 0) == 3.0);
  const Scenario s3 = p.at(3);
  CHECK(s3.seed == 1u);
  CHECK(s3.gain("gain-k", 0) == 6.0);
  CHECK(s3.gain("gain-k", 1) == 12.0);
  const Scenario s6 = p.at(6);
  CHECK(s6.controller == "fl");
  CHECK(s6.trajectory == TrajectoryKind::Line);
  const Scenario s12 = p.at(12);
  CHECK(s12.trajectory == TrajectoryKind::Circle);
  CHECK(s12.controller == "asmc");
  const Scenario last = p.at(23);
  CHECK(last.trajectory == TrajectoryKind::Circle);
  CHECK(last.controller == "fl");
  CHECK(last.gain("gain-k", 1) == 12.0);
  CHECK(last.seed == 3u);
  // Every combination exactly once.
  std::set<std::string> seen;
  for (std::uint64_t i = 0; i < p.size(); ++i) {
    const Scenario s = p.at(i);
    std::ostringstream key;
    key << static_cast<int>(s.trajectory) << s.controller << "/" << s.gain("gain-k", 0) << "/" << s.gain("gain-k", 1)
        << "/" << s.seed;
    seen.insert(key.str());
  }
  CHECK(seen.size() == p.size());
  // Knobs not in the plan keep wmr_sim's defaults: the table's, and the controller's own (issue 23).
  Scenario own;
  own.controller = s0.controller;
  tools::apply_controller_defaults(own, FitInputs{});
  CHECK(s0.duration == 40.0);
  CHECK(s0.mhat_ratio == 0.8);
  CHECK(s0.gain("gamma") == own.gain("gamma"));
  CHECK(s0.gain("lambda", 0) == own.gain("lambda", 0));
  CHECK(std::isnan(s0.tau_max));  // auto: the robot's limit (issue 22)
}

TEST_CASE(
    "grid: an empty plan is the single default scenario, and Plan::set twice keeps the last list (the CLI refuses a "
    "repeated flag)") {
  Plan p;
  REQUIRE(p.check().ok());
  REQUIRE(p.size() == 1u);
  CHECK(p.at(0).trajectory == TrajectoryKind::Circle);
  REQUIRE(p.set("gamma", "0.1,0.2").ok());
  REQUIRE(p.set("--gamma", "0.3").ok());  // leading dashes accepted
  REQUIRE(p.size() == 1u);
  CHECK(p.at(0).gain("gamma") == 0.3);
}

TEST_CASE("values: components, integer ranges, inf, every knob") {
  Plan p = plan_of({{"input-scale", "1/1/0.01/0.01"},
                    {"lambda", "1/3"},
                    {"tau-max", "inf"},
                    {"slip", "none"},
                    {"slip-scale", "2.5"},
                    {"disturbance", "none"},
                    {"mhat-ratio", "1"},
                    {"init", "paper"},
                    {"zeta-dot", "encoders"},
                    {"sigma", "0"},
                    {"product-nodes", "16"},
                    {"lookahead", "0.4"},
                    {"duration", "12.5"},
                    {"scalar", "float"},
                    {"seed", "18446744073709551615"}});
  REQUIRE(p.size() == 1u);
  const Scenario s = p.at(0);
  CHECK(s.gain("input-scale", 0) == 1.0);
  CHECK(s.gain("input-scale", 3) == 0.01);
  CHECK(s.gain("lambda", 0) == 1.0);
  CHECK(s.gain("lambda", 1) == 3.0);
  CHECK(std::isinf(s.tau_max));
  CHECK_FALSE(s.slip);
  CHECK(s.slip_scale == 2.5);
  CHECK(s.disturbance == DisturbanceKind::None);
  CHECK(s.mhat_ratio == 1.0);
  CHECK(s.init == WeightInit::Paper);
  CHECK(s.zeta_dot == ZetaDotSource::Encoders);
  CHECK(s.gain("sigma") == 0.0);
  CHECK(s.product_nodes == 16);
  CHECK(s.C == 0.4);
  CHECK(s.duration == 12.5);
  CHECK(s.scalar == ScalarKind::Float);
  CHECK(s.seed == 18446744073709551615ull);  // exact, not through a double

  Plan q = plan_of({{"seed", "5..7,1"}, {"input-scale", "0.5"}});
  REQUIRE(q.size() == 4u);
  CHECK(q.at(0).seed == 5u);
  CHECK(q.at(2).seed == 7u);
  CHECK(q.at(3).seed == 1u);
  for (int k = 0; k < 4; ++k) CHECK(q.at(0).gain("input-scale", k) == 0.5);
}

TEST_CASE("values: bad lists are refused with a line naming the flag") {
  struct Bad {
    const char* knob;
    const char* spec;
    const char* says;
  };
  const Bad bad[] = {
      {"traj", "line,square", "--traj: 'square' is not one of line, circle, figure8"},
      {"controller", "pid", "--controller"},
      {"gain-k", "", "--gain-k: empty value"},
      {"gain-k", "3,,6", "--gain-k: empty value"},
      {"gain-k", "abc", "--gain-k: 'abc' is not a number"},
      {"gain-k", "-6", "--gain-k -6: must be positive and at most 1e+06, got -6"},
      {"gain-k", "0", "--gain-k 0: must be positive"},
      {"gain-k", "nan", "--gain-k nan: must be positive and at most 1e+06, got nan"},
      {"gain-k", "1/2/3", "--gain-k: '1/2/3' must have 1 or 2"},
      {"input-scale", "1/2", "--input-scale: '1/2' must have 1 or 4"},
      {"gamma", "1/2", "--gamma: '1/2' must have 1 component"},
      {"lambda", "0", "--lambda 0: must be positive"},
      {"sigma", "-0.1", "--sigma -0.1: must be a number from 0 to"},
      {"tau-max", "0", "--tau-max 0: must be in [0.001, 1e+06], or inf, or auto, got 0"},
      {"product-nodes", "3", "--product-nodes 3: must be one of 1, 2, 4, 8, 16, got 3"},
      {"product-nodes", "2.5", "not a non-negative integer"},
      {"seed", "-1", "not a non-negative integer"},
      {"seed", "9..3", "empty range"},
      {"seed", "1..x", "not an integer range"},
      {"duration", "0", "--duration 0: must be positive"},
      {"mhat-ratio", "0", "--mhat-ratio 0: must be in [0.01, 100]"},
      {"gain-k", "1e-320", "--gain-k: '1e-320' is subnormal"},
      {"gain-k", "1e-400", "--gain-k: '1e-400' underflows to 0"},
      {"gain-k", "1e400", "--gain-k: '1e400' overflows"},
      {"slip-scale", "-1", "--slip-scale -1: must be a number from 0 to 100, got -1"},
      {"gamma", "1:0.5", "needs lo < hi"},
      {"gamma", "0:1:log", "log range '0:1:log' needs lo > 0"},
      {"gamma", "1:2:lin", "must be lo:hi or lo:hi:log"},
      {"gamma", "0.1,0.2:0.3", "must be the option's only value"},
      {"sigma", "-1:1", "--sigma -1:1: must be a number from 0"},
      {"bogus", "1", "unknown option 'bogus'"},
      {"log-every", "1", "not a batch axis"},
  };
  for (const Bad& b : bad) {
    Plan p;
    const std::string err = p.set(b.knob, b.spec).message();
    INFO(b.knob << " '" << b.spec << "' -> " << err);
    CHECK(err.find(b.says) != std::string::npos);
    CHECK(err.find('\n') == std::string::npos);
    CHECK(p.axes.empty());  // a refused list leaves the plan unchanged
  }
  // A range is for samples only.
  Plan g = plan_of({{"gamma", "0.001:0.1"}});
  CHECK(g.check().message().find("needs --sample N") != std::string::npos);
  g.sample = 5;
  CHECK(g.check().ok());
}

TEST_CASE("check: a --plant list with caster lists is refused if one combination does not stand on its casters") {
  if (!wmr::have_mujoco()) return;  // --plant mujoco is refused on its own without MuJoCo
  // Each value is valid alone (set() passes); paper with 0.1 runs, mujoco with 0.1 would tip over (a = 0.2).
  Plan p = plan_of({{"plant", "paper,mujoco"}, {"caster-front", "0.45,0.1"}});
  const std::string err = p.check().message();
  INFO(err);
  CHECK(err.rfind("--plant mujoco: ", 0) == 0);
  CHECK(err.find("--caster-front 0.1") != std::string::npos);
  CHECK(plan_of({{"plant", "paper,mujoco"}, {"caster-front", "0.45,0.6"}}).check().ok());
  CHECK(plan_of({{"plant", "paper"}, {"caster-front", "0.45,0.1"}}).check().ok());
  Plan r = plan_of({{"plant", "mujoco"}, {"caster-front", "0.1:0.6"}});  // a sample's range: its ends
  r.sample = 5;
  CHECK(r.check().message().find("--caster-front 0.1") != std::string::npos);
}

TEST_CASE("sample: scenario i depends on (seed, i) only, stays in its ranges, covers its lists") {
  Plan p = plan_of({{"traj", "line,circle"},
                    {"gain-k", "2:50:log"},
                    {"mhat-ratio", "0.5:1.5"},
                    {"seed", "1..1000"},
                    {"disturbance", "paper,none"}});
  p.sample = 400;
  p.sample_seed = 42;
  REQUIRE(p.check().ok());
  REQUIRE(p.size() == 400u);
  int lines = 0, dist = 0, k_low = 0, m_low = 0;
  std::set<std::uint64_t> seeds;
  for (std::uint64_t i = 0; i < p.size(); ++i) {
    const Scenario s = p.at(i);
    REQUIRE(s.gain("gain-k", 0) >= 2.0);
    REQUIRE(s.gain("gain-k", 0) < 50.0);
    REQUIRE(s.gain("gain-k", 1) == s.gain("gain-k", 0));
    REQUIRE(s.mhat_ratio >= 0.5);
    REQUIRE(s.mhat_ratio < 1.5);
    REQUIRE(s.seed >= 1u);
    REQUIRE(s.seed <= 1000u);
    REQUIRE(options::validate(s).ok());
    lines += s.trajectory == TrajectoryKind::Line;
    dist += s.disturbance == DisturbanceKind::Paper;
    k_low += s.gain("gain-k", 0) < 10.0;  // log-uniform: P(K < 10) = ln 5 / ln 25 = 0.5
    m_low += s.mhat_ratio < 1.0;
    seeds.insert(s.seed);
  }
  // Binomial(400, 1/2): 4 standard deviations = 40.
  CHECK(std::abs(lines - 200) < 40);
  CHECK(std::abs(dist - 200) < 40);
  CHECK(std::abs(k_low - 200) < 40);
  CHECK(std::abs(m_low - 200) < 40);
  CHECK(seeds.size() > 300u);

  // Deterministic, and the same scenario whatever the sample size.
  Plan q = p;
  q.sample = 1000;
  for (std::uint64_t i : {0ull, 1ull, 17ull, 399ull}) {
    CHECK(p.at(i).gain("gain-k", 0) == q.at(i).gain("gain-k", 0));
    CHECK(p.at(i).seed == q.at(i).seed);
  }
  // Adding a knob leaves the draws of the others unchanged.
  Plan r = p;
  REQUIRE(r.set("sigma", "0.01:1").ok());
  for (std::uint64_t i : {0ull, 5ull, 123ull}) {
    CHECK(p.at(i).gain("gain-k", 0) == r.at(i).gain("gain-k", 0));
    CHECK(p.at(i).mhat_ratio == r.at(i).mhat_ratio);
    CHECK(p.at(i).trajectory == r.at(i).trajectory);
  }
  // Another sample seed gives another sample.
  Plan o = p;
  o.sample_seed = 43;
  int same = 0;
  for (std::uint64_t i = 0; i < 50; ++i) same += o.at(i).gain("gain-k", 0) == p.at(i).gain("gain-k", 0);
  CHECK(same == 0);
}

TEST_CASE("shards: disjoint contiguous slices that cover the batch in order, sizes within one") {
  for (std::uint64_t n : {0ull, 1ull, 2ull, 7ull, 10ull, 97ull, 1000ull, 99999989ull}) {
    for (std::uint64_t N : {1ull, 2ull, 3ull, 4ull, 7ull, 10ull, 64ull, 1000ull}) {
      std::uint64_t next = 0, lo = ~0ull, hi = 0;
      for (std::uint64_t i = 1; i <= N; ++i) {
        const auto r = shard_range(n, Shard{i, N});
        INFO("n " << n << " shard " << i << "/" << N);
        REQUIRE(r.first == next);  // contiguous, in order, no overlap, no gap
        REQUIRE(r.second >= r.first);
        next = r.second;
        lo = std::min(lo, r.second - r.first);
        hi = std::max(hi, r.second - r.first);
      }
      INFO("n " << n << " N " << N);
      REQUIRE(next == n);
      REQUIRE(hi - lo <= 1);
    }
  }
  // Large N (empty shards) without overflow.
  const auto r = shard_range(5, Shard{kMaxShards, kMaxShards});
  CHECK(r.first == 4u);
  CHECK(r.second == 5u);
}

TEST_CASE("shards: --shard I/N is parsed and refused with one line") {
  Shard s;
  REQUIRE(parse_shard("3/8", s).ok());
  CHECK(s.index == 3u);
  CHECK(s.count == 8u);
  REQUIRE(parse_shard("1/1", s).ok());
  for (const char* bad : {"0/3", "4/3", "1/0", "a/b", "1/", "/3", "3", "", "1/2/3", "-1/3", "1/2000000000"}) {
    Shard t;
    const std::string err = parse_shard(bad, t).message();
    INFO(bad << " -> " << err);
    CHECK_FALSE(err.empty());
    CHECK(err.find("--shard") != std::string::npos);
  }
  CHECK(header_wanted(Header::Auto, Shard{1, 4}));
  CHECK_FALSE(header_wanted(Header::Auto, Shard{2, 4}));
  CHECK(header_wanted(Header::Always, Shard{3, 4}));
  CHECK_FALSE(header_wanted(Header::Never, Shard{1, 1}));
}

TEST_CASE("run: rows in index order, the same for 1 and 3 threads, each equal to simulate alone") {
  Plan p = plan_of({{"traj", "line,circle"}, {"controller", "asmc,fl"}, {"gain-k", "6,12"}, {"duration", "0.7,0.3"}});
  RunOptions one;
  one.jobs = 1;
  RunOptions three;
  three.jobs = 3;
  const std::vector<Row> a = run(p, 0, p.size(), one);
  const std::vector<Row> b = run(p, 0, p.size(), three);
  REQUIRE(a.size() == p.size());
  REQUIRE(b.size() == p.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("row " << i);
    CHECK(a[i].index == i);
    CHECK(b[i].index == i);
    CHECK(same_metrics(a[i].result, b[i].result));
    const ScenarioResult alone = run_ok(p.at(i));
    CHECK(same_metrics(a[i].result, alone));
    CHECK(a[i].result.steps == std::llround(p.at(i).duration / 1e-3));
  }
  // A sub-range gives the same rows with their global indices.
  const std::vector<Row> c = run(p, 5, 11, three);
  REQUIRE(c.size() == 6u);
  for (std::size_t i = 0; i < c.size(); ++i) {
    CHECK(c[i].index == 5 + i);
    CHECK(same_metrics(c[i].result, a[5 + i].result));
  }
  CHECK(run(p, 4, 4, three).empty());
}

TEST_CASE("run: sharing the exogenous phases (shared_exogenous.hpp) changes no byte of the summary") {
  // Scales, starts, durations (recordings shorter and longer than a run), dt, float and double, slip off and on.
  TempDir dir;
  Plan p = plan_of({{"traj", "circle,figure8"},
                    {"start-x", "-1:1"},
                    {"disturbance-scale", "0.5:1.5"},
                    {"slip-scale", "0.5,1"},
                    {"slip", "paper,none"},
                    {"duration", "0.4,0.9"},
                    {"dt", "0.001,0.002"},
                    {"scalar", "double,float"},
                    {"pose-noise", "0.001"},
                    {"noise-seed", "1..1000"}});
  p.sample = 40;
  p.sample_seed = 3;
  const std::uint64_t n = p.size();
  REQUIRE(n == 40u);
  RunOptions on, off;
  on.jobs = off.jobs = 2;
  off.share_exogenous = false;
  SharedCounts c_on, c_off;
  on.shared_counts = &c_on;
  off.shared_counts = &c_off;
  const std::string a = dir.path + "/on.csv", b = dir.path + "/off.csv";
  REQUIRE(write_summary(a, run(p, 0, n, on), "t", header_wanted(Header::Auto, Shard{1, 1})).ok());
  REQUIRE(write_summary(b, run(p, 0, n, off), "t", header_wanted(Header::Auto, Shard{1, 1})).ok());
  CHECK(read_file(a) == read_file(b));
  // Sharing did happen (about 8 keys over 40 scenarios), and not without it.
  CHECK(c_on.recordings >= 4u);
  CHECK(c_on.replays >= 20u);
  CHECK(c_off.recordings == 0u);
  CHECK(c_off.replays == 0u);
}

TEST_CASE("SharedExogenous: recorded on a key's second sighting, replayed from then on, the same results") {
  Scenario s;
  s.trajectory = TrajectoryKind::Circle;
  s.duration = 0.5;
  tools::SharedExogenous share;
  std::vector<ScenarioResult> shared, alone;
  for (int i = 0; i < 5; ++i) {
    Scenario si = s;
    si.disturbance_scale = 0.6 + 0.2 * i;  // amplitudes are not in the key
    si.start[1] = 0.1 * i;
    {
      const tools::SharedExogenous::Scope scope(&share);
      CHECK(tools::SharedExogenous::current() == &share);
      shared.push_back(run_ok(si));
    }
    CHECK(tools::SharedExogenous::current() == nullptr);
    alone.push_back(run_ok(si));
  }
  CHECK(share.recordings() == 1u);
  CHECK(share.replays() == 4u);  // the first sighting computes; the second records, then replays
  for (int i = 0; i < 5; ++i) CHECK(same_metrics(shared[i], alone[i]));
  // Another key (dt): noted, not recorded on its first sighting.
  Scenario other = s;
  other.dt = 0.002;
  {
    const tools::SharedExogenous::Scope scope(&share);
    run_ok(other);
  }
  CHECK(share.recordings() == 1u);
  CHECK(share.replays() == 4u);
}

TEST_CASE("summary CSV: the shards' files concatenated in order equal the unsharded file byte for byte") {
  TempDir dir;
  Plan p = plan_of({{"traj", "line,circle,figure8"}, {"controller", "asmc,fl"}, {"seed", "1,2"}, {"duration", "0.2"}});
  const std::uint64_t n = p.size();
  REQUIRE(n == 12u);
  RunOptions opts;
  opts.jobs = 2;
  const std::string whole = dir.path + "/whole.csv";
  REQUIRE(write_summary(whole, run(p, 0, n, opts), "t1", header_wanted(Header::Auto, Shard{1, 1})).ok());
  for (std::uint64_t N : {2ull, 5ull, 12ull, 13ull}) {
    std::string cat;
    for (std::uint64_t i = 1; i <= N; ++i) {
      const Shard s{i, N};
      const auto r = shard_range(n, s);
      const std::string part = dir.path + "/part" + std::to_string(i) + ".csv";
      REQUIRE(write_summary(part, run(p, r.first, r.second, opts), "t1", header_wanted(Header::Auto, s)).ok());
      cat += read_file(part);
    }
    INFO(N << " shards");
    CHECK(cat == read_file(whole));
  }
  // The layout: header, then one row per scenario with every column.
  std::istringstream in(read_file(whole));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = split_csv_line(line);
  CHECK(head == summary_columns());
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split_csv_line(line);
    REQUIRE(f.size() == head.size());
    CHECK(f[0] == std::to_string(rows));
    CHECK(f[1] == "t1");
    ++rows;
  }
  CHECK(rows == 12);
}

TEST_CASE("summary CSV: every field is the scenario's parameter or metric, exactly (round trip)") {
  Plan p = plan_of({{"traj", "line"},
                    {"controller", "asmc"},
                    {"gain-k", "7/9"},
                    {"input-scale", "1/1/0.01/0.01"},
                    {"tau-max", "25"},
                    {"duration", "1.5"},
                    {"seed", "3"}});
  RunOptions opts;
  const std::vector<Row> rows = run(p, 0, 1, opts);
  TempDir dir;
  const std::string path = dir.path + "/one.csv";
  REQUIRE(write_summary(path, rows, "my tag", true).ok());
  std::istringstream in(read_file(path));
  std::string h, v;
  std::getline(in, h);
  std::getline(in, v);
  const std::vector<std::string> names = split_csv_line(h), vals = split_csv_line(v);
  REQUIRE(names.size() == vals.size());
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return vals[i];
    FAIL("no column " << name);
    return std::string();
  };
  auto num = [&](const std::string& name) { return std::strtod(col(name).c_str(), nullptr); };
  const Row& r = rows[0];
  const TrackingMetrics& m = r.result.metrics;
  CHECK(col("tag") == "my tag");
  CHECK(col("traj") == "line");
  CHECK(col("controller") == "asmc");
  CHECK(col("slip") == "paper");
  CHECK(col("init") == "zero-output");
  CHECK(col("zeta_dot") == "pose-rate");
  CHECK(col("status") == "too-short");  // 1.5 s: shorter than the 5 s window, it cannot be judged
  CHECK(col("settle_time").empty());
  CHECK(num("gain_k1") == 7.0);
  CHECK(num("gain_k2") == 9.0);
  CHECK(num("input_scale3") == 0.01);
  CHECK(num("tau_max") == 25.0);
  CHECK(col("seed") == "3");
  CHECK(col("steps") == "1500");
  CHECK(num("rms_error") == m.rms_error);
  CHECK(num("steady_error") == m.steady_error);  // over what exists: the whole 1.5 s run (issue 22)
  CHECK(num("steady_along") == m.steady_along);
  CHECK(num("steady_cross") == m.steady_cross);
  CHECK(num("ok_threshold") == r.result.ok_threshold);
  CHECK(num("torque_limit") == 25.0);  // --tau-max given: it is the limit in force
  CHECK(num("saturated_time") == r.result.saturated_time);
  CHECK(col("airborne_time").empty());    // planar: no contacts to lose
  CHECK(col("max_error_after").empty());  // nothing after 5 s in a 1.5 s run
  CHECK(num("max_torque") == m.max_torque);
  CHECK(num("max_torque_after") == m.max_torque_after);
  CHECK(num("energy") == m.energy);
  CHECK(num("max_weight_norm") == r.result.max_weight_norm);
  CHECK(num("final_weight_norm") == r.result.final_weight_norm);
  // The traction columns come after the older ones, whose order is kept; issue 22's, then issue 23's last.
  REQUIRE(names.size() >= 15);
  CHECK(names[names.size() - 15] == "final_weight_norm");
  CHECK(names[names.size() - 14] == "max_slip_after_1s");
  CHECK(names[names.size() - 9] == "failure");
  CHECK(names[names.size() - 8] == "motors");
  CHECK(names[names.size() - 7] == "steady_along");
  CHECK(names.back() == "torque_variation");
  CHECK(num("torque_variation") == m.torque_variation);
  CHECK(col("motors") == "unknown");  // Table 1 has no motor figures
  CHECK(num("max_slip_after_1s") == r.result.max_slip_after_1s);
  CHECK(num("mean_slip_after_1s") == r.result.mean_slip_after_1s);
  CHECK(num("max_abs_torque") == r.result.max_abs_torque);
  CHECK(num("max_abs_torque") == m.max_torque);
  CHECK(col("min_normal_load").empty());  // the paper's plant has no loads: empty, not 0
  CHECK(col("max_abs_pitch").empty());    // nor a pitch
  CHECK(col("failure").empty());
  CHECK(num("max_torque") <= 25.0);
  CHECK(m.max_torque > 0.0);
}

TEST_CASE("summary CSV: the traction columns on the friction plant: loads and slip, no pitch") {
  Plan p = plan_of({{"plant", "friction"}, {"traj", "circle"}, {"controller", "fl"}, {"duration", "1.5"}});
  RunOptions opts;
  const std::vector<Row> rows = run(p, 0, 1, opts);
  REQUIRE(rows.size() == 1);
  const ScenarioResult& r = rows[0].result;
  TempDir dir;
  const std::string path = dir.path + "/friction.csv";
  REQUIRE(write_summary(path, rows, "f", true).ok());
  std::istringstream in(read_file(path));
  std::string h, v;
  std::getline(in, h);
  std::getline(in, v);
  const std::vector<std::string> names = split_csv_line(h), vals = split_csv_line(v);
  REQUIRE(names.size() == vals.size());
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return vals[i];
    FAIL("no column " << name);
    return std::string();
  };
  auto num = [&](const std::string& name) { return std::strtod(col(name).c_str(), nullptr); };
  // Table 1 carries (m_G + 2 m_W) g = 137.3 N; the least load (the caster under the first torques) is well above 0.
  REQUIRE_FALSE(col("min_normal_load").empty());
  CHECK(num("min_normal_load") == r.min_normal_load);
  CHECK(r.min_normal_load > 0.0);
  CHECK(r.min_normal_load < 60.0);
  CHECK(num("max_slip_after_1s") == r.max_slip_after_1s);
  CHECK(r.max_slip_after_1s >= r.mean_slip_after_1s);
  CHECK(col("max_abs_pitch").empty());  // planar: no pitch
  CHECK(col("failure") == r.failure);
}

// With the true model (Mhat = M), no slip and no disturbance, the baseline's
// law makes the sliding vector obey s' = -K s exactly (continuous time), and
// since zeta_d is constant, e' = -Lambda e + s. From rest at the origin:
//   e(t) = e0 exp(-L t) + s0 (exp(-L t) - exp(-K t)) / (K - L),  s0 = e0' + L e0,
// with e0 = R^T p_D(0) - [C; 0] and e0' = R^T p_D'(0) (body frame = world frame
// at theta = 0). The metrics are then sums over the control steps t_k = k dt,
// computed here without the simulation; only the zero-order hold of the torque
// over each step separates the two (a relative deviation ~ K dt / 2 in the
// decay rates: 0.3% in rms at dt = 1 ms), so the check runs at dt = 0.25 ms.
TEST_CASE("summary metrics: the baseline with the true model matches the closed-form error") {
  struct Case {
    const char* traj;
    double e0[2], ed0[2];
  };
  const Case cases[] = {{"line", {3.5, -2.0}, {1.0, 0.5}},      // p_D(0) = (4, -2), p_D' = (1, 0.5)
                        {"circle", {1.5, 2.0}, {0.0, -0.75}}};  // p_D(0) = (2, 2), p_D'(0) = (0, -0.75)
  for (const Case& c : cases) {
    for (const char* k : {"6", "12"}) {
      Plan p = plan_of({{"traj", c.traj},
                        {"controller", "fl"},
                        {"slip", "none"},
                        {"disturbance", "none"},
                        {"mhat-ratio", "1"},
                        {"gain-k", k},
                        {"lambda", "2"},
                        {"tau-max", "inf"},  // the closed form is the unlimited law's
                        {"duration", "10"}});
      // 10 s: the transient and the steady error's window (mean |e| over the last 5 s).
      const double K = std::atof(k), L = 2.0, dt = 1e-4, T = 10.0;
      p.base.dt = dt;
      RunOptions opts;
      const std::vector<Row> rows = run(p, 0, 1, opts);
      REQUIRE(rows.size() == 1u);
      const ScenarioResult& res = rows[0].result;
      REQUIRE_FALSE(res.diverged);
      REQUIRE(res.steps == 100000);

      double sum2 = 0, tail = 0, max_after = 0;
      long n = 0, n_tail = 0;
      for (long i = 0; i < 100000; ++i) {
        const double t = static_cast<double>(i) * dt;
        double e2 = 0;
        for (int j = 0; j < 2; ++j) {
          const double s0 = c.ed0[j] + L * c.e0[j];
          const double ej = c.e0[j] * std::exp(-L * t) + s0 * (std::exp(-L * t) - std::exp(-K * t)) / (K - L);
          e2 += ej * ej;
        }
        sum2 += e2;
        ++n;
        if (t >= T - 5.0) {
          tail += std::sqrt(e2);
          ++n_tail;
        }
        if (t >= 5.0) max_after = std::max(max_after, std::sqrt(e2));
      }
      const double rms = std::sqrt(sum2 / static_cast<double>(n));
      const double mean_tail = tail / static_cast<double>(n_tail);
      INFO(c.traj << " K " << k << ": rms " << res.metrics.rms_error << " vs " << rms << ", tail "
                  << res.metrics.steady_error << " vs " << mean_tail << ", max after 5 s "
                  << res.metrics.max_error_after << " vs " << max_after);
      CHECK(res.metrics.rms_error == Approx(rms).epsilon(5e-4));
      CHECK(res.metrics.steady_error == Approx(mean_tail).epsilon(4e-3));  // 2.2e-3 measured (circle, K 6)
      CHECK(res.metrics.max_error_after == Approx(max_after).epsilon(5e-3));
      // ... and the slipping, disturbed robot under the same baseline is far worse.
      Plan q =
          plan_of({{"traj", c.traj}, {"controller", "fl"}, {"mhat-ratio", "1"}, {"gain-k", k}, {"duration", "10"}});
      const ScenarioResult dist = run(q, 0, 1, opts)[0].result;
      CHECK(dist.metrics.steady_error > 20 * res.metrics.steady_error);
    }
  }
}

// Torque metrics: with a limit far below what the law asks for, both wheels
// sit on the limit at every step, so max |tau| is the limit and the energy is
// exactly 2 tau_max^2 T (rectangle rule at the control period).
TEST_CASE("summary metrics: torque peak and energy of a run held on its torque limit") {
  for (const char* ctrl : {"asmc", "fl"}) {
    Plan p = plan_of({{"traj", "line"}, {"controller", ctrl}, {"tau-max", "0.001"}, {"duration", "3"}});
    RunOptions opts;
    const Row row = run(p, 0, 1, opts)[0];
    const TrackingMetrics& m = row.result.metrics;
    INFO(ctrl);
    CHECK(m.max_torque == 0.001);
    CHECK(m.max_torque_after == 0.001);
    CHECK(m.energy == Approx(2 * 1e-6 * 3.0).epsilon(1e-9));
    CHECK((row.result.faults_seen & static_cast<std::uint32_t>(Fault::TorqueLimited)) != 0u);
    // The robot hardly moves: |e| stays near |p_D(t) - (C, 0)|, which grows from 4.03 m.
    CHECK(m.rms_error > 4.0);
  }
}

TEST_CASE("run: a diverging scenario is a row with its status, not a crash") {
  // The paper's initial weights diverge on the circle for most seeds under the paper's law
  // alone (the any-start supervisor of the default asmc rescues them); seed 7 within 0.3 s.
  Plan p = plan_of(
      {{"traj", "circle"}, {"controller", "asmc-paper"}, {"init", "paper"}, {"seed", "7,8"}, {"duration", "1"}});
  RunOptions opts;
  opts.jobs = 2;
  const std::vector<Row> rows = run(p, 0, p.size(), opts);
  REQUIRE(rows.size() == 2u);
  CHECK(rows[0].result.diverged);
  CHECK(rows[0].result.diverged_at > 0.0);
  CHECK(rows[0].result.diverged_at < 1.0);
  CHECK(rows[0].result.steps < 1000);
  CHECK(std::string(status_text(rows[0].result)) == "diverged");
  CHECK_FALSE(rows[1].result.diverged);
  CHECK(rows[1].result.steps == 1000);
  CHECK(std::string(status_text(rows[1].result)) == "too-short");  // finite, but 1 s cannot be judged
  CHECK(std::isnan(rows[1].result.diverged_at));
  CHECK(std::isnan(rows[0].result.metrics.rms_error));  // a diverged run has no error metric
}

TEST_CASE("run: traces are the wmr_sim CSV of each scenario, named by index") {
  TempDir dir;
  Plan p = plan_of({{"traj", "line,circle"}, {"duration", "0.5"}});
  RunOptions opts;
  opts.jobs = 2;
  opts.trace_dir = dir.path;
  opts.log_every = 10;
  const std::vector<Row> rows = run(p, 0, 2, opts);
  for (const Row& r : rows) {
    CHECK(r.error.empty());
    const std::string text = read_file(trace_path(dir.path, r.index));
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    CHECK(split_csv_line(line) == csv_columns());
    int n = 0;
    while (std::getline(in, line)) ++n;
    CHECK(n == 50);
    // Tracing does not change the metrics.
    CHECK(same_metrics(r.result, run_ok(p.at(r.index))));
  }
  CHECK(trace_path("d", 42) == "d/scenario_000042.csv");
  CHECK(trace_path("d/", 7) == "d/scenario_000007.csv");
  // An unwritable trace directory is an error on the row, not a crash.
  RunOptions bad = opts;
  bad.trace_dir = "/nonexistent-dir";
  const std::vector<Row> r2 = run(p, 0, 1, bad);
  CHECK_FALSE(r2[0].error.empty());
}
