// Batches of scenarios for wmr_batch: a grid (Cartesian product of value
// lists) or a seeded random sample, split into deterministic shards, run in
// parallel, summarised one CSV row per scenario.
//
// Plan syntax (one value list per option: the scenario options of the option
// table, options.hpp, with wmr_sim's names):
//   --gain-k 3,6,12        three values (comma separates values)
//   --gain-k 6/12          one value with two components: K = diag(6, 12)
//   --input-scale 0.1/0.1/1/1   one 4-component value (one number sets all 4)
//   --seed 1..10           integer range: the values 1, 2, ..., 10 (not
//                          expanded in memory: --seed 0..99999999 costs nothing)
//   --gamma 0.001:0.1      continuous range (sample mode only), uniform
//   --gamma 0.001:0.1:log  continuous range, log-uniform
// Grid order: the options in the order of the table (NOT the order of the
// flags), the first varying slowest; within an option, values in the order
// given. Scenario i of a plan is a pure function of (plan, i): shards and
// thread counts never change it.
// Random sample: scenario i draws one number per row of the table (in table
// order, present in the plan or not; new options are appended to the table,
// so they never move the draws of the others) from SplitMix64 seeded by
// (sample_seed, i): a list gives a uniform choice, a range a uniform (or
// log-uniform) value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wmr/io/error.hpp"
#include "wmr/tools/fit_robot.hpp"
#include "wmr/tools/prepare.hpp"
#include "wmr/tools/scenario.hpp"

namespace wmr {
namespace io {
class CsvWriter;
}

namespace batch {

/// One entry of an option's list: text for choices, numbers otherwise; a
/// continuous range [lo, hi] (sample mode only); or an integer range a..b,
/// which stands for b - a + 1 values.
struct Value {
  std::string text;         ///< choices: the choice ("line", "fl", ...); else as written
  std::vector<double> num;  ///< numbers (1, 2 or 4 components); range: {lo, hi}
  bool range = false;
  bool log = false;        ///< range drawn log-uniformly
  bool int_range = false;  ///< a..b: the values lo, lo + 1, ..., hi
  std::uint64_t lo = 0, hi = 0;
  std::uint64_t count() const noexcept { return int_range ? hi - lo + 1 : 1; }
};

struct Axis {
  std::size_t option = 0;  ///< row of options::table()
  std::vector<Value> values;
  std::uint64_t size() const noexcept;  ///< values, integer ranges counted in full (saturates at 2^64 - 1)
};

struct Plan {
  Scenario base{};           ///< every option not in `axes` keeps this value
  std::vector<Axis> axes;    ///< at most one per option, kept in table order
  std::uint64_t sample = 0;  ///< 0: grid; else the number of random scenarios
  /// Options the user gave outside the axes (--fit-robot never overrides them,
  /// nor an axis): each scenario is fitted to a robot other than Table 1's as
  /// wmr_sim would fit it (fit_robot.hpp), after its axes are applied.
  std::set<std::string> given;
  std::uint64_t sample_seed = 1;
  /// The robots of a --robot axis (issue 24), each loaded once, by file name:
  /// a scenario gets its robot's parameters and motors (tools::apply_robot)
  /// after its axes are applied; empty without a robot axis (`base` holds the robot).
  std::map<std::string, tools::LoadedRobot> robots;

  /// Parse `spec` (see above) as the value list of option `name` (e.g.
  /// "gain-k") and put it in the plan, replacing an earlier list for it.
  /// Each value is checked against options::validate on the base scenario.
  /// The error is one line naming the flag.
  Error set(std::string_view name, std::string_view spec);

  /// Number of scenarios: the product of the list sizes (grid) or `sample`.
  /// Ranges make a grid invalid: check() says so.
  std::uint64_t size() const;

  /// Success when the plan can run (no range in grid mode, size <= kMaxScenarios).
  Error check() const;

  /// Scenario `index` (0-based, < size()), with its preset and fitted to its
  /// robot (--fit-robot), not checked.
  Scenario at(std::uint64_t index) const;

  /// Scenario `index` through the front end every app shares (tools::finish,
  /// prepare.hpp): preset, fit, every check wmr_sim makes. The robot is
  /// already in `base` (tools::load_robot and apply_robot, once per plan).
  Result<tools::Prepared> prepared(std::uint64_t index) const;

  /// What the user gave: `given` and every axis (the fit and the preset never override them).
  FitInputs inputs() const;
};

/// check_scenarios() is called on at most this many scenarios of a shard
/// (about 1 us each natively: 0.1 s; about 10 times that under ASan); the
/// rest are checked as they run, and a refused
/// one becomes a row with status "refused" and its reason in `failure`.
inline constexpr std::uint64_t kMaxPrechecked = 100000;

/// Every scenario of [first, last) through Plan::prepared, before anything
/// runs: the first one refused, as "scenario I: <why>", or success. Distinct
/// warnings are collected in `warnings` (may be null). Cost: one front-end
/// pass per scenario (about 2 us; far below a run's).
Error check_scenarios(const Plan& plan, std::uint64_t first, std::uint64_t last,
                      std::vector<std::string>* warnings = nullptr);

/// Scenario `index` of the plan before --fit-robot (what the axes make).
Scenario at_unfitted(const Plan& plan, std::uint64_t index);

inline constexpr std::uint64_t kMaxScenarios = 100000000;  // 1e8

inline constexpr std::uint64_t kMaxShards = 1000000000;  // 1e9

/// --shard I/N: the I-th (1-based) of N disjoint contiguous slices.
struct Shard {
  std::uint64_t index = 1, count = 1;
};
/// Parse "I/N" (1 <= I <= N, N >= 1).
Error parse_shard(std::string_view text, Shard& out);
/// Half-open index range [first, second) of shard `s` out of `n` scenarios:
/// [floor((I-1) n / N), floor(I n / N)). The N ranges are disjoint, cover
/// [0, n) in order and differ in size by at most one.
std::pair<std::uint64_t, std::uint64_t> shard_range(std::uint64_t n, Shard s);

/// --header: auto writes the header unless the shard is not the first, so the
/// shards' files, concatenated in order 1..N, equal the unsharded file.
enum class Header { Auto, Always, Never };
bool header_wanted(Header h, Shard s);

/// One scenario run: its index in the plan, the scenario and its result.
struct Row {
  std::uint64_t index = 0;
  Scenario scenario{};
  ScenarioResult result{};
  std::string error;          ///< trace output failed (the result is still valid), or why it was refused
  bool trace_failed = false;  ///< the trace could not be written (error says why)
  bool refused = false;       ///< the front end refused the scenario (error says why): nothing ran
};

/// The shortest time between two progress() calls (a smaller
/// RunOptions::progress_period is raised to it): a few lines a second at most.
inline constexpr double kMinProgressPeriod = 0.25;
/// The longest period between progress lines (--progress): 1e6 s, 11.6 days;
/// longer would overflow the clock's nanoseconds (issue 26 I).
inline constexpr double kMaxProgressPeriod = 1e6;

/// What the shared exogenous phases (shared_exogenous.hpp) did in one run() call.
struct SharedCounts {
  std::size_t recordings = 0;  ///< phase keys recorded
  std::size_t replays = 0;     ///< scenarios that replayed a recording (the recording ones among them)
};

struct RunOptions {
  unsigned jobs = 1;             ///< worker threads (>= 1)
  StopFn stop = nullptr;         ///< polled every step of every scenario
  std::string trace_dir;         ///< non-empty: per-scenario CSV traces here
  long long log_every = 0;       ///< trace: one row every N steps; 0: each scenario's --log-every (default 1)
  double progress_period = 2.0;  ///< s between progress() calls (<= 0: never; at least kMinProgressPeriod)
  /// Record the slips' and tau_d's phases once per phase key and replay them in every paper-plant run of that key
  /// (shared_exogenous.hpp): the same bits, less work. False: every run computes its own (for comparison).
  bool share_exogenous = true;
  SharedCounts* shared_counts = nullptr;  ///< non-null: set when run() returns (tests, reports)
  /// Called from the calling thread while the batch runs (done, total, diverged).
  std::function<void(std::uint64_t, std::uint64_t, std::uint64_t)> progress;
};

/// Path of the trace of scenario `index` in `dir`: dir/scenario_000042.csv.
std::string trace_path(const std::string& dir, std::uint64_t index);

/// Run scenarios [first, last) of the plan on opts.jobs threads (fewer if the
/// machine cannot start that many; none: on the calling thread), handing each
/// row to `sink` on the calling thread, in index order whatever the order in
/// which the threads finish; each is the result wmr::simulate gives for
/// that scenario alone. Streams: the scenarios are made one at a time from the
/// plan and only a window of a few rows per thread is held, so memory does not
/// grow with last - first. Stops early (no further rows) when `sink` returns
/// false or a row is interrupted (opts.stop); returns the rows handed over.
std::uint64_t run(const Plan& plan, std::uint64_t first, std::uint64_t last, const RunOptions& opts,
                  const std::function<bool(const Row&)>& sink);

/// The rows of run() above collected in a vector (for tests and small batches).
std::vector<Row> run(const Plan& plan, std::uint64_t first, std::uint64_t last, const RunOptions& opts);

/// The summary CSV: its columns, and one row of a run.
const std::vector<std::string>& summary_columns();
void write_row(io::CsvWriter& csv, const Row& row, std::string_view tag);

/// Write the summary of `rows` (header first if `header`) to `path` ('-':
/// stdout) through an AtomicOutput: the file appears complete or not at all.
Error write_summary(const std::string& path, const std::vector<Row>& rows, std::string_view tag, bool header,
                    bool force = false);

/// "ok", "lost" or "diverged" (or "interrupted"): metrics.hpp.
const char* status_text(const ScenarioResult& r);

}  // namespace batch
}  // namespace wmr
