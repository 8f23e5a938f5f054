// Batches of scenarios for wmr_batch: a grid (Cartesian product of value
// lists) or a seeded random sample, split into deterministic shards, run in
// parallel, summarised one CSV row per scenario.
//
// Plan syntax (one value list per knob, the knobs and names of wmr_sim):
//   --gain-k 3,6,12        three values (comma separates values)
//   --gain-k 6/12          one value with two components: K = diag(6, 12)
//   --input-scale 0.1/0.1/1/1   one 4-component value (one number sets all 4)
//   --seed 1..10           integer range, expands to 1,2,...,10
//   --gamma 0.001:0.1      continuous range (sample mode only), uniform
//   --gamma 0.001:0.1:log  continuous range, log-uniform
// Grid order: the knobs in the fixed order of kAxisOrder below (NOT the order
// of the flags), the first knob varying slowest and the seed fastest; within a
// knob, values in the order given. Scenario i of a plan is a pure function of
// (plan, i): shards and thread counts never change it.
// Random sample: scenario i draws one number per knob (in kAxisOrder) from
// SplitMix64 seeded by (sample_seed, i): a list gives a uniform choice, a
// range a uniform (or log-uniform) value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wmr/scenario.hpp"

namespace wmr {
namespace io {
class CsvWriter;
}

namespace batch {

/// The knobs a plan can vary, in grid order (first = slowest).
enum class Knob {
  Traj,
  Controller,
  Slip,
  SlipScale,
  Disturbance,
  MhatRatio,
  Init,
  ZetaDot,
  GainK,
  Lambda,
  Gamma,
  Sigma,
  ProductNodes,
  InputScale,
  TauMax,
  Lookahead,
  Duration,
  Scalar,
  Seed,
};
inline constexpr int kKnobCount = 19;

/// The flag name of a knob without dashes ("gain-k"), and back (false if unknown).
const char* knob_name(Knob k);
/// Its flag's help text (values and default).
const char* knob_help(Knob k);
bool knob_from_name(std::string_view name, Knob& out);

/// One value of a knob: text for the enumerations, numbers otherwise; or a
/// continuous range [lo, hi] (sample mode only).
struct Value {
  std::string text;          ///< enumerations: the choice ("line", "fl", ...)
  std::vector<double> num;   ///< numbers (1, 2 or 4 components); range: {lo, hi}
  bool range = false;
  bool log = false;          ///< range drawn log-uniformly
};

struct Axis {
  Knob knob = Knob::Traj;
  std::vector<Value> values;
};

struct Plan {
  Scenario base{};          ///< every knob not in `axes` keeps this value
  std::vector<Axis> axes;   ///< at most one per knob, kept in Knob order
  std::uint64_t sample = 0;       ///< 0: grid; else the number of random scenarios
  std::uint64_t sample_seed = 1;

  /// Parse `spec` (see above) as the value list of knob `name` (e.g. "gain-k")
  /// and put it in the plan, replacing an earlier list for the same knob.
  /// Each value is checked against wmr::validate on the base scenario.
  /// Returns "" or one line saying what is wrong (naming the flag).
  std::string set(std::string_view name, std::string_view spec);

  /// Number of scenarios: the product of the list sizes (grid) or `sample`.
  /// Ranges make a grid invalid: check() says so.
  std::uint64_t size() const;

  /// "" when the plan can run (no range in grid mode, size <= kMaxScenarios).
  std::string check() const;

  /// Scenario `index` (0-based, < size()).
  Scenario at(std::uint64_t index) const;
};

inline constexpr std::uint64_t kMaxScenarios = 100000000;  // 1e8

inline constexpr std::uint64_t kMaxShards = 1000000000;  // 1e9

/// --shard I/N: the I-th (1-based) of N disjoint contiguous slices.
struct Shard {
  std::uint64_t index = 1, count = 1;
};
/// Parse "I/N" (1 <= I <= N, N >= 1). Returns "" or an error line.
std::string parse_shard(std::string_view text, Shard& out);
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
  std::string error;  ///< trace output failed (the result is still valid)
};

struct RunOptions {
  unsigned jobs = 1;                 ///< worker threads (>= 1)
  StopFn stop = nullptr;             ///< polled every step of every scenario
  std::string trace_dir;             ///< non-empty: per-scenario CSV traces here
  long long log_every = 10;          ///< trace: one row every N steps
  double progress_period = 2.0;      ///< s between progress() calls (<= 0: never)
  /// Called from the calling thread while the batch runs (done, total, diverged).
  std::function<void(std::uint64_t, std::uint64_t, std::uint64_t)> progress;
};

/// Path of the trace of scenario `index` in `dir`: dir/scenario_000042.csv.
std::string trace_path(const std::string& dir, std::uint64_t index);

/// Run scenarios [first, last) of the plan on opts.jobs threads. The rows come
/// back in index order whatever the order in which the threads finish; each is
/// the result wmr::run_scenario gives for that scenario alone.
std::vector<Row> run(const Plan& plan, std::uint64_t first, std::uint64_t last, const RunOptions& opts);

/// The summary CSV: its columns, and one row of a run.
const std::vector<std::string>& summary_columns();
void write_row(io::CsvWriter& csv, const Row& row, std::string_view tag);

/// Write the summary of `rows` (header first if `header`) to `path` ('-':
/// stdout) through an AtomicOutput: the file appears complete or not at all.
/// Returns "" or an error line.
std::string write_summary(const std::string& path, const std::vector<Row>& rows, std::string_view tag, bool header);

/// "ok" or "diverged" (or "interrupted").
const char* status_text(const ScenarioResult& r);

}  // namespace batch
}  // namespace wmr
