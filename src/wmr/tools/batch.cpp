#include "wmr/tools/batch.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <string_view>
#include <thread>

#include "wmr/io/atomic_output.hpp"
#include "wmr/io/number_read.hpp"
#include "wmr/io/csv_writer.hpp"
#include "wmr/tools/fit_robot.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/path_file.hpp"
#include "wmr/tools/shared_exogenous.hpp"
#include "wmr/tools/summary_columns.hpp"
#include "wmr/random.hpp"

namespace wmr {
namespace batch {
namespace {

using options::Kind;
using options::Option;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t p = s.find(sep, start);
    out.push_back(trim(s.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start)));
    if (p == std::string_view::npos) break;
    start = p + 1;
  }
  return out;
}

bool parse_double(std::string_view s, double& v) { return io::read_double(s, v) == io::NumberText::Ok; }

bool parse_u64(std::string_view s, std::uint64_t& v) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

double draw(const Value& v, double u) {
  const double lo = v.num[0], hi = v.num[1];
  if (v.log) return std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo)));
  return lo + u * (hi - lo);
}

const Option& row(std::size_t i) { return options::table()[i]; }

/// Set option `o` of `s` to entry `v` (a range evaluated at the draw u in
/// [0, 1); an integer range at its offset `j`), through the table's setter.
void apply(const Option& o, const Value& v, double u, std::uint64_t j, Scenario& s) {
  options::Value x;
  if (o.kind == Kind::Choice || o.kind == Kind::Path) {
    x.text = v.text;
  } else if (o.kind == Kind::Seed) {
    x.seed = v.int_range ? v.lo + j : v.lo;  // integers kept exact, never through a double
  } else if (v.range) {
    x.num[0] = draw(v, u);
    x.n = 1;
  } else if (v.int_range) {
    x.num[0] = static_cast<double>(v.lo + j);
    x.n = 1;
  } else {
    for (std::size_t i = 0; i < v.num.size() && i < 4; ++i) x.num[i] = v.num[i];
    x.n = static_cast<int>(v.num.size());
  }
  o.set(s, x);
}

/// The j-th value of an axis (integer ranges counted in full).
void apply_index(const Axis& a, std::uint64_t j, Scenario& s) {
  for (const Value& v : a.values) {
    if (j < v.count()) {
      apply(row(a.option), v, 0.0, j, s);
      return;
    }
    j -= v.count();
  }
}

std::string flag(const Option& o) { return std::string("--") + o.name; }

/// Parse one comma-separated token of option `o` into one value.
Error parse_token(const Option& o, std::string_view tok, std::vector<Value>& out) {
  const std::string f = flag(o);
  const std::string t(tok);
  if (tok.empty()) return Error(f + (o.kind == Kind::Path ? ": empty file name" : ": empty value in the list"));
  Value v;
  v.text = t;
  if (o.kind == Kind::Choice || o.kind == Kind::Path) {
    if (Error e = options::check(o, [&] {
          options::Value x;
          x.text = t;
          return x;
        }()))
      return e.prefixed(f);
    out.push_back(std::move(v));
    return {};
  }
  if (o.kind == Kind::Seed || o.kind == Kind::Count) {
    const std::size_t dots = tok.find("..");
    std::uint64_t a = 0, b = 0;
    if (dots != std::string_view::npos) {
      if (!parse_u64(trim(tok.substr(0, dots)), a) || !parse_u64(trim(tok.substr(dots + 2)), b))
        return Error(f + ": '" + t + "' is not an integer range a..b");
      if (b < a) return Error(f + ": empty range '" + t + "'");
      if (b - a >= kMaxScenarios) return Error(f + ": range '" + t + "' is too long");
    } else {
      if (!parse_u64(tok, a)) return Error(f + ": '" + t + "' is not a non-negative integer");
      b = a;
    }
    v.int_range = a != b;
    v.lo = a;
    v.hi = b;
    v.num = {static_cast<double>(a)};
    out.push_back(std::move(v));
    return {};
  }
  // Real: a range lo:hi[:log], or '/'-separated components.
  if (tok.find(':') != std::string_view::npos) {
    const std::vector<std::string_view> p = split(tok, ':');
    v.range = true;
    if (p.size() == 3 && p[2] == "log")
      v.log = true;
    else if (p.size() != 2)
      return Error(f + ": range '" + t + "' must be lo:hi or lo:hi:log");
    double lo = 0, hi = 0;
    if (!parse_double(p[0], lo) || !parse_double(p[1], hi) || !std::isfinite(lo) || !std::isfinite(hi))
      return Error(f + ": range '" + t + "' needs two finite numbers");
    if (!(lo < hi)) return Error(f + ": range '" + t + "' needs lo < hi");
    if (v.log && !(lo > 0)) return Error(f + ": log range '" + t + "' needs lo > 0");
    v.num = {lo, hi};
    out.push_back(std::move(v));
    return {};
  }
  const std::vector<std::string_view> comps = split(tok, '/');
  const std::size_t allowed = static_cast<std::size_t>(o.arity);
  if (comps.size() != 1 && comps.size() != allowed)
    return Error(f + ": '" + t + "' must have 1" +
                 (allowed > 1 ? " or " + std::to_string(allowed) + " '/'-separated components" : " component"));
  for (std::string_view c : comps) {
    double x = 0;
    if (o.range.auto_ok && comps.size() == 1 && c == "auto") {
      x = Scenario::kAuto;  // the option's "auto" (options.hpp)
    } else if (const io::NumberText r = io::read_double(c, x); r != io::NumberText::Ok) {
      return Error(f + ": " + io::number_problem(r, c));
    } else if (std::isnan(x) && o.range.auto_ok) {  // NaN holds auto: a written "nan" is not it
      return Error(f + ": '" + std::string(c) + "' is not a number (auto is written auto)");
    }
    v.num.push_back(x);
  }
  out.push_back(std::move(v));
  return {};
}

/// SplitMix64 stream of scenario `index` of a sample seeded `seed`.
SplitMix64 sample_stream(std::uint64_t seed, std::uint64_t index) {
  SplitMix64 a(seed);
  SplitMix64 b(a.next() + index);
  return SplitMix64(b.next());
}

std::uint64_t mul_sat(std::uint64_t a, std::uint64_t b) {
  if (a == 0 || b == 0) return 0;
  return a > std::numeric_limits<std::uint64_t>::max() / b ? std::numeric_limits<std::uint64_t>::max() : a * b;
}

}  // namespace

std::uint64_t Axis::size() const noexcept {
  std::uint64_t n = 0;
  for (const Value& v : values) {
    const std::uint64_t c = v.count();
    n = n > std::numeric_limits<std::uint64_t>::max() - c ? std::numeric_limits<std::uint64_t>::max() : n + c;
  }
  return n;
}

Error Plan::set(std::string_view name, std::string_view spec) {
  while (!name.empty() && name.front() == '-') name.remove_prefix(1);
  const Option* o = options::find(name);
  if (!o || !o->batch_axis) return Error("unknown option '" + std::string(name) + "' (not a batch axis)");
  const std::size_t index = static_cast<std::size_t>(o - options::table().data());
  Axis axis;
  axis.option = index;
  for (std::string_view tok : split(trim(spec), ',')) {
    if (Error err = parse_token(*o, tok, axis.values)) return err;
    if (axis.values.size() > kMaxScenarios) return Error(flag(*o) + ": too many values");
  }
  if (axis.size() > kMaxScenarios) return Error(flag(*o) + ": more than 1e8 values");
  // A user's path is read (once) now, so that a bad file stops the plan before anything runs.
  if (o->prefix)
    for (const Value& v : axis.values)
      if (v.text.rfind(o->prefix, 0) == 0)
        if (const auto p = load_path_cached(v.text.substr(std::string(o->prefix).size())); !p.ok()) return p.error();
  bool has_range = false;
  for (const Value& v : axis.values) has_range = has_range || v.range;
  if (has_range && axis.values.size() != 1) return Error(flag(*o) + ": a range lo:hi must be the option's only value");
  // Every value must make a valid scenario on its own (an integer range: its ends).
  for (const Value& v : axis.values) {
    const double probes[] = {0.0, 1.0};
    for (double u : probes) {
      Scenario t = base;
      apply(*o, v, u, u > 0 ? v.count() - 1 : 0, t);
      if (const Error err = options::validate(t)) {
        const std::string own = flag(*o) + ": ";  // this option's own check: do not name it twice
        const std::string& m = err.message();
        return Error(flag(*o) + " " + v.text + ": " + (m.rfind(own, 0) == 0 ? m.substr(own.size()) : m));
      }
      if (!v.range && !v.int_range) break;
    }
  }
  auto it = std::find_if(axes.begin(), axes.end(), [index](const Axis& a) { return a.option == index; });
  if (it != axes.end())
    *it = std::move(axis);
  else {
    axes.push_back(std::move(axis));
    std::stable_sort(axes.begin(), axes.end(), [](const Axis& a, const Axis& b) { return a.option < b.option; });
  }
  return {};
}

std::uint64_t Plan::size() const {
  if (sample > 0) return sample;
  std::uint64_t n = 1;
  for (const Axis& a : axes) n = mul_sat(n, a.size());
  return std::min<std::uint64_t>(n, kMaxScenarios + 1);
}

Error Plan::check() const {
  if (sample == 0) {
    for (const Axis& a : axes)
      for (const Value& v : a.values)
        if (v.range)
          return Error(flag(row(a.option)) + ": the range " + v.text + " needs --sample N (a grid takes value lists)");
  }
  if (size() > kMaxScenarios) return Error("the batch has more than 1e8 scenarios");
  if (const Error err = options::validate(base)) return err;
  // The MuJoCo plant refuses a robot that does not stand on its casters
  // (options::validate, docs/MUJOCO.md): set() checks each value on its own,
  // so a --plant list with --caster-front / --caster-back lists is checked
  // here in every combination (a range: its ends), before anything runs.
  std::vector<Scenario> combos{base};
  for (const char* name : {"plant", "caster-front", "caster-back"}) {
    const auto it = std::find_if(axes.begin(), axes.end(),
                                 [name](const Axis& a) { return std::string_view(row(a.option).name) == name; });
    if (it == axes.end()) continue;
    std::vector<Scenario> next;
    for (const Scenario& c : combos)
      for (const Value& v : it->values)
        for (double u : {0.0, 1.0}) {
          Scenario t = c;
          apply(row(it->option), v, u, u > 0 ? v.count() - 1 : 0, t);
          next.push_back(t);
          if (!v.range && !v.int_range) break;
        }
    if (next.size() > 100000) return {};  // too many to list: each scenario is still refused when it runs
    combos.swap(next);
  }
  for (const Scenario& t : combos)
    if (const Error err = options::validate(t)) return err;
  return {};
}

FitInputs Plan::inputs() const {
  FitInputs in;
  in.given = given;
  for (const Axis& a : axes) in.given.insert(row(a.option).name);
  return in;
}

Scenario Plan::at(std::uint64_t index) const {
  Scenario s = at_unfitted(*this, index);
  const FitInputs in = inputs();
  tools::apply_preset(s, in);
  fit_robot(s, in);  // nothing for Table 1's robot or --fit-robot off
  return s;
}

Result<tools::Prepared> Plan::prepared(std::uint64_t index) const {
  return tools::finish(at_unfitted(*this, index), inputs());
}

Error check_scenarios(const Plan& plan, std::uint64_t first, std::uint64_t last, std::vector<std::string>* warnings) {
  const FitInputs in = plan.inputs();
  // The warnings depend on the controller, the motors and the initial weights
  // only (prepare.cpp): built once per kind of scenario, not per scenario.
  struct Kind {
    std::string controller;
    tools::Motors motors;
    WeightInit init;
  };
  std::vector<Kind> seen;
  for (std::uint64_t i = first; i < last; ++i) {
    Scenario s = at_unfitted(plan, i);
    bool fresh = false;
    if (warnings) {
      const tools::Motors m = tools::motors_of(s);
      fresh = std::none_of(seen.begin(), seen.end(), [&](const Kind& k) {
        return k.motors == m && k.init == s.init && k.controller == s.controller;
      });
      if (fresh) seen.push_back({s.controller, m, s.init});
    }
    const Result<tools::Prepared> p = tools::finish(std::move(s), in, fresh);
    if (!p.ok()) return Error("scenario " + std::to_string(i) + ": " + p.error().message());
    for (const std::string& w : p.value().warnings)
      if (std::find(warnings->begin(), warnings->end(), w) == warnings->end()) warnings->push_back(w);
  }
  return {};
}

namespace {
/// A --robot axis: the scenario's robot (parameters, motors) once its axes are set.
Scenario with_its_robot(const Plan& plan, Scenario s) {
  if (plan.robots.empty()) return s;
  const auto it = plan.robots.find(s.robot_file);
  if (it != plan.robots.end()) tools::apply_robot(s, it->second, plan.inputs());
  return s;
}
}  // namespace

Scenario at_unfitted(const Plan& plan, std::uint64_t index) {
  const Scenario& base = plan.base;
  const std::uint64_t sample = plan.sample, sample_seed = plan.sample_seed;
  const std::vector<Axis>& axes = plan.axes;
  Scenario s = base;
  if (sample > 0) {
    SplitMix64 rng = sample_stream(sample_seed, index);
    std::vector<double> u(options::table().size());
    for (double& x : u) x = rng.uniform01();  // one draw per row, present or not
    for (const Axis& a : axes) {
      const double ui = u[a.option];
      const Value& v0 = a.values.front();
      if (v0.range) {
        apply(row(a.option), v0, ui, 0, s);
      } else {
        const std::uint64_t m = a.size();
        std::uint64_t j = static_cast<std::uint64_t>(ui * static_cast<double>(m));
        if (j >= m) j = m - 1;
        apply_index(a, j, s);
      }
    }
    return with_its_robot(plan, std::move(s));
  }
  std::uint64_t rest = index;
  for (auto it = axes.rbegin(); it != axes.rend(); ++it) {
    const std::uint64_t m = it->size();
    apply_index(*it, rest % m, s);
    rest /= m;
  }
  return with_its_robot(plan, std::move(s));
}

Error parse_shard(std::string_view text, Shard& out) {
  const std::size_t slash = text.find('/');
  Shard s;
  if (slash == std::string_view::npos || !parse_u64(trim(text.substr(0, slash)), s.index) ||
      !parse_u64(trim(text.substr(slash + 1)), s.count))
    return Error("--shard must be I/N (e.g. 3/8), got '" + std::string(text) + "'");
  if (s.count < 1 || s.count > kMaxShards)
    return Error("--shard I/N needs 1 <= N <= 1e9, got '" + std::string(text) + "'");
  if (s.index < 1 || s.index > s.count) return Error("--shard I/N needs 1 <= I <= N, got '" + std::string(text) + "'");
  out = s;
  return {};
}

bool header_wanted(Header h, Shard s) { return h == Header::Always || (h == Header::Auto && s.index == 1); }

std::pair<std::uint64_t, std::uint64_t> shard_range(std::uint64_t n, Shard s) {
  // floor(n k / N) without overflow: n = q N + r, so n k / N = q k + r k / N
  // (r k < N^2 <= 1e18 since N <= kMaxShards).
  auto cut = [&](std::uint64_t k) { return (n / s.count) * k + (n % s.count) * k / s.count; };
  return {cut(s.index - 1), cut(s.index)};
}

std::string trace_path(const std::string& dir, std::uint64_t index) {
  char name[64];
  std::snprintf(name, sizeof name, "scenario_%06llu.csv", static_cast<unsigned long long>(index));
  if (dir.empty() || dir.back() == '/') return dir + name;
  return dir + "/" + name;
}

namespace {

/// Scenario `r.index` run (with its trace when opts.trace_dir is set) into `r`.
void run_one(const Plan& plan, const RunOptions& opts, Row& r) {
  if (opts.stop && opts.stop()) {
    r.result.interrupted = true;
    return;
  }
  try {
    Result<tools::Prepared> p = plan.prepared(r.index);
    if (!p.ok()) {  // past check_scenarios()'s first kMaxPrechecked: a row that says why, nothing run
      r.scenario = plan.at(r.index);
      r.error = p.error().message();
      r.refused = true;
      return;
    }
    r.scenario = std::move(p.value().scenario);
    // The runner's refusal (simulate: a run the checks let through and it could not make) is the row's error.
    const auto take = [&r](Result<ScenarioResult> ran) {
      if (ran.ok()) {
        r.result = std::move(ran).value();
        return true;
      }
      r.error = ran.error().message();
      r.refused = true;  // nothing ran
      return false;
    };
    if (opts.trace_dir.empty()) {
      take(simulate(r.scenario, nullptr, opts.stop));
      return;
    }
    Scenario s = r.scenario;
    if (opts.log_every > 0) s.log_every = opts.log_every;
    io::AtomicOutput out;
    if (const Error err = out.open(trace_path(opts.trace_dir, r.index))) {
      r.error = err.message();
      r.trace_failed = true;
      take(simulate(r.scenario, nullptr, opts.stop));
      return;
    }
    bool ran;
    {
      io::CsvWriter csv(out);
      ran = take(simulate(s, &csv, opts.stop));
      csv.flush();
    }
    if (!ran) {
      out.abort();
    } else if (!out.good()) {  // a failed write: the message, the temporary removed
      r.trace_failed = true;
      r.error = out.commit().message();
    } else if (r.result.interrupted) {
      out.abort();
    } else if (const Error err = out.commit()) {
      r.trace_failed = true;
      r.error = err.message();
    }
  } catch (const std::exception& e) {
    r.error = e.what();
  } catch (...) {
    r.error = "unknown exception";
  }
}

}  // namespace

std::uint64_t run(const Plan& plan, std::uint64_t first, std::uint64_t last, const RunOptions& opts,
                  const std::function<bool(const Row&)>& sink) {
  const std::uint64_t n = last > first ? last - first : 0;
  if (n == 0) return 0;
  const unsigned jobs = static_cast<unsigned>(std::max<std::uint64_t>(1, std::min<std::uint64_t>(opts.jobs, n)));
  // The rows between the oldest one not yet handed to `sink` and the newest
  // one being run: a window of a few rows per thread, whatever n is.
  const std::size_t window = static_cast<std::size_t>(std::min<std::uint64_t>(n, 4ull * jobs + 4));
  std::vector<Row> ring(window);
  std::vector<char> ready(window, 0);
  std::mutex mu;
  std::condition_variable main_cv, work_cv;
  std::uint64_t next = 0, emitted = 0, done = 0, diverged = 0;  // under mu
  bool halt = false;                                            // under mu
  // The phases the scenarios share (shared_exogenous.hpp), for every thread of this call.
  tools::SharedExogenous share;
  tools::SharedExogenous* const shared = opts.share_exogenous ? &share : nullptr;

  auto worker = [&]() {
    const tools::SharedExogenous::Scope scope(shared);
    for (;;) {
      std::uint64_t i;
      {
        std::unique_lock<std::mutex> lock(mu);
        work_cv.wait(lock, [&] { return halt || next >= n || next < emitted + window; });
        if (halt || next >= n) return;
        i = next++;
      }
      Row r;
      r.index = first + i;
      run_one(plan, opts, r);
      {
        std::lock_guard<std::mutex> lock(mu);
        if (r.result.diverged) ++diverged;
        ++done;
        ring[static_cast<std::size_t>(i % window)] = std::move(r);
        ready[static_cast<std::size_t>(i % window)] = 1;
      }
      main_cv.notify_one();
    }
  };

  std::vector<std::thread> pool;
  try {
    pool.reserve(jobs);
    for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(worker);
  } catch (const std::exception&) {
    // The machine gave fewer threads than asked for: run on those (or, with
    // none at all, on this thread below).
  }

  const bool report = opts.progress && opts.progress_period > 0;
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(
      report ? std::min(std::max(opts.progress_period, kMinProgressPeriod), kMaxProgressPeriod) : 3600.0));
  auto due = std::chrono::steady_clock::now() + period;
  std::unique_lock<std::mutex> lock(mu);
  while (!halt && emitted < n) {
    if (pool.empty()) {  // no thread could be started: one row at a time, here
      lock.unlock();
      Row r;
      r.index = first + emitted;
      {
        const tools::SharedExogenous::Scope scope(shared);
        run_one(plan, opts, r);
      }
      lock.lock();
      ++next;
      ++done;
      if (r.result.diverged) ++diverged;
      ring[static_cast<std::size_t>(emitted % window)] = std::move(r);
      ready[static_cast<std::size_t>(emitted % window)] = 1;
    }
    // Hand every finished row, in index order, to the sink.
    while (emitted < n && ready[static_cast<std::size_t>(emitted % window)]) {
      const std::size_t k = static_cast<std::size_t>(emitted % window);
      Row r = std::move(ring[k]);
      ready[k] = 0;
      ++emitted;
      lock.unlock();
      work_cv.notify_all();
      const bool go_on = sink(r) && !r.result.interrupted;
      lock.lock();
      if (!go_on) {
        halt = true;
        break;
      }
    }
    if (halt || emitted >= n) break;
    if (!pool.empty())
      main_cv.wait_until(lock, due, [&] { return ready[static_cast<std::size_t>(emitted % window)] != 0; });
    if (std::chrono::steady_clock::now() >= due) {
      if (report) {
        const std::uint64_t d = done, v = diverged;
        lock.unlock();
        opts.progress(d, n, v);
        lock.lock();
      }
      due = std::chrono::steady_clock::now() + period;
    }
  }
  halt = true;
  lock.unlock();
  work_cv.notify_all();
  for (std::thread& t : pool) t.join();
  if (opts.shared_counts) *opts.shared_counts = SharedCounts{share.recordings(), share.replays()};
  return emitted;
}

std::vector<Row> run(const Plan& plan, std::uint64_t first, std::uint64_t last, const RunOptions& opts) {
  std::vector<Row> rows;
  run(plan, first, last, opts, [&](const Row& r) {
    rows.push_back(r);
    return true;
  });
  return rows;
}

namespace {
/// The scenario options in the summary: every batch axis and the robot file.
bool in_summary(const Option& o) { return o.batch_axis || o.kind == Kind::Path; }
}  // namespace

const std::vector<std::string>& summary_columns() {
  static const std::vector<std::string> cols = [] {
    std::vector<std::string> c;  // summary_columns.hpp's table, the options' columns after `tag`
    for (std::size_t i = 0; i < tools::kSummaryOptionsAfter; ++i) c.emplace_back(tools::kSummaryColumns[i].name);
    for (const Option& o : options::table())
      if (in_summary(o))
        for (const std::string& name : options::columns(o)) c.push_back(name);
    for (std::size_t i = tools::kSummaryOptionsAfter; i < tools::kSummaryColumnCount; ++i)
      c.emplace_back(tools::kSummaryColumns[i].name);
    return c;
  }();
  return cols;
}

Error write_summary(const std::string& path, const std::vector<Row>& rows, std::string_view tag, bool header,
                    bool force) {
  io::AtomicOutput file;
  io::OpenOptions options;
  options.force = force;
  if (const Error err = file.open(path, options)) return err;
  {
    io::CsvWriter csv(file);
    if (header) csv.header(summary_columns());
    for (const Row& r : rows) write_row(csv, r, tag);
    csv.flush();
  }
  if (const Error err = file.commit()) return err;
  return {};
}

const char* status_text(const ScenarioResult& r) { return to_string(r.outcome); }

void write_row(io::CsvWriter& csv, const Row& row, std::string_view tag) {
  const Scenario& s = row.scenario;
  const tools::SummaryInput in{s, row.result, row.index, tag, row.refused, row.error};
  tools::write_summary_fields(csv, in, 0, tools::kSummaryOptionsAfter);
  for (const Option& o : options::table()) {
    if (!in_summary(o)) continue;
    const options::Value v = o.get(s);
    switch (o.kind) {
      case Kind::Choice:
      case Kind::Path:
      case Kind::Names: csv.text(v.text); break;
      case Kind::Seed: csv.field(static_cast<unsigned long long>(v.seed)); break;
      case Kind::Count: csv.field(static_cast<long long>(v.num[0])); break;
      case Kind::Real:
        if (options::is_auto(o, v)) {  // "auto", as the option is written
          csv.text("auto");
          break;
        }
        for (int i = 0; i < o.arity; ++i) csv.field(v.num[static_cast<std::size_t>(i)]);
        break;
    }
  }
  tools::write_summary_fields(csv, in, tools::kSummaryOptionsAfter, tools::kSummaryColumnCount);
  csv.end_row();
}

}  // namespace batch
}  // namespace wmr
