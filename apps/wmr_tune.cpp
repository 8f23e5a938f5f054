// wmr_tune: tune a controller's settings over a training set of scenarios with
// NLopt (a global search, then a local one; src/wmr/tune/search.hpp), the cost
// one function of the batch summary (src/wmr/tune/cost.hpp, docs/TUNING.md).
//
//   wmr_tune --controller fl-i --traj line,circle,figure8 --budget 100 -o fl-i.toml --log trials.csv
//   wmr_tune --controller asmc --tune gain-k,lambda=0.5:8:log --sample 20 --start-x -2:2 -o asmc.toml
//   wmr_tune ... --resume trials.csv --log trials.csv     (replays the logged trials, then goes on)
//   wmr_sim --config asmc.toml --traj circle               (the tuned settings in use)
//
// The training set is given with wmr_batch's scenario options (lists, ranges,
// --sample, --config); every evaluation runs all of it on --jobs threads.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "wmr/io/atomic_output.hpp"
#include "wmr/io/cleanup.hpp"
#include "wmr/io/file_claims.hpp"
#include "wmr/tools/batch.hpp"
#include "wmr/tools/cli_numbers.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/plan_cli.hpp"
#include "wmr/tools/sim_cli.hpp"
#include "wmr/tune/cost.hpp"
#include "wmr/tune/search.hpp"
#include "wmr/tune/tuning.hpp"
#include "wmr/version.hpp"

namespace {

int fail(const std::string& msg, int code = 2) {
  std::fprintf(stderr, "wmr_tune: error: %s\n", wmr::printable(msg).c_str());
  return code;
}

std::string mm(double m) {
  char b[32];
  if (!std::isfinite(m)) return "n/a";
  std::snprintf(b, sizeof b, "%.3g mm", m * 1e3);
  return b;
}

std::string g4(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

/// Write `text` to `path` through an AtomicOutput: complete or not at all.
wmr::Error write_file(const std::string& path, const std::string& text, bool force) {
  wmr::io::AtomicOutput out;
  wmr::io::OpenOptions o;
  o.force = force;
  if (const wmr::Error err = out.open(path, o)) return err;
  out.write(text);
  return out.commit();
}

const char* kCostHelp =
    "The cost J is the mean over the training set's runs of c_i = ln(s/theta + 1e-4) + 0.2 ln(rms/theta + 1e-4) "
    "+ 0.5 min(E/(tau_lim^2 T), 1) + 0.5 min(TV/(100 tau_lim), 1) for an ok run, and 20 + ln(1 + min(s/theta, "
    "1000)) for any other (lost, diverged, tipped, infeasible, refused): s the steady error, rms the RMS error, "
    "theta the run's ok threshold, E the energy, T the duration, TV the torque's variation per second after 1 s, "
    "tau_lim the robot's default torque limit (docs/TUNING.md). The weights are fixed.";

}  // namespace

int run_main(int argc, char** argv) {
  CLI::App app{
      std::string("Tune the settings of one controller over a training set of scenarios, given as wmr_batch gives "
                  "a plan (lists, ranges, --sample, --config): a global search (NLopt's CRS2-LM, seeded by "
                  "--search-seed), then a local one (Sbplx) from its best point, starting from the settings the "
                  "training set has. Every evaluation runs the whole training set on --jobs threads. ") +
          kCostHelp +
          " Budget: --budget N evaluations (the start's included; 60% to the global phase), or --budget-seconds S "
          "of wall time. With --budget N the -o file and the --log file are byte for byte the same on every "
          "rerun and for every --jobs (no times in them; timings go to stderr); --budget-seconds is not "
          "reproducible. Outputs: the best settings as a TOML scenario file (-o; read by wmr_sim and wmr_batch "
          "--config), the trial log as CSV (--log; --resume replays it, wmr_plot --tune-log plots it).",
      "wmr_tune"};

  wmr::tools::PlanCli plan_cli;
  plan_cli.add_options(app, "draw N random scenarios as the training set instead of the grid (0: the grid)");
  std::string tune_spec, out = "-", log_path, resume_path;
  long long budget = 200;
  double budget_seconds = 0, progress = 2.0;
  unsigned long long search_seed = 1;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool dry_run = false, quiet = false, force = false;
  app.add_option("--tune", tune_spec,
                 "what to tune: NAME[=LO:HI[:log|:lin]],... option names (a vector's component as gain-k1); "
                 "without an interval, the option's tuning interval (docs/CLI.md); default: the controller's gains")
      ->type_name("LIST");
  CLI::Option* budget_opt = app.add_option("--budget", budget, "evaluations of the training set in all (1 to 1e6)")
                                ->transform(wmr::decimal<long long>().description(""))
                                ->type_name("N")
                                ->capture_default_str();
  CLI::Option* seconds_opt =
      app.add_option("--budget-seconds", budget_seconds, "stop after this much wall time instead (s; not reproducible)")
          ->type_name("S");
  app.add_option("--search-seed", search_seed,
                 "seed of the global search's random numbers (0 to 2^64-1; --seed is the scenarios' weights' seed)")
      ->transform(wmr::decimal<unsigned long long>().description(""))
      ->type_name("SEED")
      ->capture_default_str();
  app.add_option("-o,--out", out, "the best settings as a TOML scenario file ('-' for stdout)")
      ->type_name("FILE")
      ->capture_default_str();
  app.add_option("--log", log_path, "the trial log (CSV): one row per evaluation (default: none)")->type_name("FILE");
  app.add_option("--resume", resume_path,
                 "replay the trials of this log (written by --log for the same tuning), then go on")
      ->type_name("FILE");
  app.add_option("--jobs", jobs, "worker threads, 1 to 1024 (default: the machine's hardware threads)")
      ->transform(wmr::decimal<unsigned>().description(""))
      ->type_name("N")
      ->capture_default_str();
  app.add_option("--progress", progress, "seconds between progress lines on stderr (s, >= 0; 0: none)")
      ->type_name("SECONDS")
      ->capture_default_str();
  app.add_flag("--dry-run", dry_run, "print what would be tuned (intervals, start) and the training set's size");
  app.add_flag("-q,--quiet", quiet, "no progress and no summary line: errors only");
  app.add_flag("--force", force, "replace existing output files even if they are write-protected");
  app.set_version_flag("--version", std::string("wmr_tune ") + WMR_VERSION_STRING, "print the version and exit");

  if (const int code = wmr::tools::parse_command_line(app, argc, argv, "wmr_tune"); code >= 0) return code;
  if (jobs < 1) return fail("--jobs must be at least 1");
  if (jobs > 1024) return fail("--jobs must be at most 1024, got " + std::to_string(jobs));
  if (!(progress >= 0 && progress <= wmr::batch::kMaxProgressPeriod))
    return fail("--progress must be a number of seconds from 0 (none) to 1e6");
  if (budget_opt->count() > 0 && seconds_opt->count() > 0)
    return fail("--budget and --budget-seconds: give one (evaluations or wall time)");
  if (budget < 1 || budget > 1000000) return fail("--budget must be from 1 to 1e6, got " + std::to_string(budget));
  if (seconds_opt->count() > 0 && !(budget_seconds > 0 && budget_seconds <= 1e7))
    return fail("--budget-seconds must be positive and at most 1e7");
  if (out.empty()) return fail("-o/--out: empty file name");
  if (app.count("--log") > 0 && log_path.empty()) return fail("--log: empty file name");
  if (app.count("--resume") > 0 && resume_path.empty()) return fail("--resume: empty file name");

  wmr::batch::Plan plan;
  std::vector<std::string> warnings;
  if (const wmr::Error err = plan_cli.build(app, plan, warnings)) return fail(err.message());
  const std::uint64_t n = plan.size();
  if (n == 0) return fail("the training set is empty");
  if (n > wmr::tune::kMaxTrainingScenarios)
    return fail("the training set has " + std::to_string(n) + " scenarios; at most " +
                std::to_string(wmr::tune::kMaxTrainingScenarios) + " (every evaluation runs each)");
  const auto params = wmr::tune::parse_params(tune_spec, plan);
  if (!params.ok()) return fail(params.error().message());
  const std::vector<wmr::tune::Param>& P = params.value();
  if (P.size() > 64) return fail("--tune: " + std::to_string(P.size()) + " values; at most 64 can be tuned at once");
  // No output is an input or the other output (io/file_claims.hpp). The log
  // may be the --resume file: it is read whole first, then rewritten.
  {
    wmr::io::FileClaims claims;
    wmr::tools::claim_inputs(claims, plan, plan_cli.config_path());
    if (const wmr::Error err = claims.output(out, "-o")) return fail(err.message());
    if (const wmr::Error err = claims.output(log_path, "--log")) return fail(err.message());
    for (const std::string& f : {out, log_path})
      if (f == "-" && wmr::io::stdout_was_closed())
        return fail("cannot write '-': standard output is closed (run without >&- or name a file)");
    if (!resume_path.empty() && resume_path != log_path) {
      wmr::io::FileClaims resumed;
      resumed.input(resume_path, "the --resume file");
      if (const wmr::Error err = resumed.output(out, "-o")) return fail(err.message());
    }
  }
  // Every scenario through the front end at the start point: a training set wmr_sim would refuse stops here.
  std::vector<double> u0, v0;
  for (const wmr::tune::Param& p : P) {
    u0.push_back(p.unit(p.start));
    v0.push_back(p.value(u0.back()));
  }
  if (const wmr::Error err = wmr::batch::check_scenarios(wmr::tune::with_values(plan, P, v0), 0, n, &warnings))
    return fail(err.message());

  wmr::tune::SearchSettings settings;
  settings.budget = budget;
  settings.budget_seconds = seconds_opt->count() > 0 ? budget_seconds : 0;
  settings.seed = search_seed;
  const std::uint64_t fp = wmr::tune::fingerprint(plan, P, settings);
  std::vector<wmr::tune::Trial> replay;
  if (!resume_path.empty()) {
    auto r = wmr::tune::read_log(resume_path, P, fp);
    if (!r.ok()) return fail(r.error().message());
    replay = std::move(r.value());
  }
  if (!quiet)
    for (const std::string& w : warnings) std::fprintf(stderr, "wmr_tune: warning: %s\n", wmr::printable(w).c_str());
  if (dry_run) {
    std::printf("controller %s; training set %llu scenarios; budget %s; search seed %llu\n",
                wmr::batch::at_unfitted(plan, 0).controller.c_str(), static_cast<unsigned long long>(n),
                settings.budget_seconds > 0 ? (g4(settings.budget_seconds) + " s").c_str()
                                            : (std::to_string(budget) + " evaluations").c_str(),
                static_cast<unsigned long long>(search_seed));
    for (const wmr::tune::Param& p : P)
      std::printf("  %s in [%s, %s]%s, from %s\n", p.name.c_str(), wmr::options::number_text(p.lo).c_str(),
                  wmr::options::number_text(p.hi).c_str(), p.log ? " (log)" : "",
                  wmr::options::number_text(p.start).c_str());
    if (!replay.empty()) std::printf("  %zu logged trials to replay\n", replay.size());
    return 0;
  }

  wmr::io::install_cleanup_on_signals();
  // The outputs opened before the search (their temporaries beside them): a file that cannot be
  // written is said now, not after the tuning. -o is committed at the end; the log is rewritten
  // as the search goes (write_file), its first temporary only probes the place.
  wmr::io::AtomicOutput best_out;
  if (out != "-") {
    wmr::io::OpenOptions o;
    o.force = force;
    if (const wmr::Error err = best_out.open(out, o)) return fail(err.message());
  }
  if (!log_path.empty() && log_path != "-") {
    wmr::io::AtomicOutput probe;
    wmr::io::OpenOptions o;
    o.force = force;
    if (const wmr::Error err = probe.open(log_path, o)) return fail("--log: " + err.message());
    probe.abort();
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::vector<wmr::tune::Trial> trials;
  std::vector<double> best_so_far;
  std::size_t best = 0;
  std::string log_text;  // header and rows: what --log holds
  {
    const std::vector<std::string> cols = wmr::tune::log_columns(P);
    for (std::size_t i = 0; i < cols.size(); ++i) log_text += (i ? "," : "") + cols[i];
    log_text += "\n";
  }
  std::map<std::vector<double>, wmr::tune::Summary> memo;  // every point evaluated, by its u
  std::string mismatch;
  double last_log = 0, last_progress = -1e9;
  wmr::batch::RunOptions opts;
  opts.jobs = jobs;
  opts.stop = [] { return wmr::io::interrupted(); };
  opts.progress_period = 0;
  const bool tty = ::isatty(2) == 1;
  bool printed = false;

  const wmr::tune::Objective objective = [&](const std::vector<double>& u, wmr::tune::Phase phase, double& cost) {
    wmr::tune::Trial t;
    t.index = static_cast<long long>(trials.size());
    t.phase = phase;
    t.u = u;
    for (std::size_t i = 0; i < P.size(); ++i) t.values.push_back(P[i].value(u[i]));
    if (static_cast<std::size_t>(t.index) < replay.size()) {
      const wmr::tune::Trial& r = replay[static_cast<std::size_t>(t.index)];
      if (r.u != u || r.phase != phase) {
        mismatch = "--resume " + resume_path + ": trial " + std::to_string(t.index) +
                   " is not the point this search asks for (the log was edited, or NLopt differs)";
        return false;
      }
      t.summary = r.summary;
    } else if (const auto seen = memo.find(u); seen != memo.end()) {
      t.summary =
          seen->second;  // a point asked for again (CRS2 starts from the start point): the runs are deterministic
    } else {
      if (wmr::io::interrupted()) return false;
      const std::vector<wmr::batch::Row> rows = wmr::batch::run(wmr::tune::with_values(plan, P, t.values), 0, n, opts);
      if (wmr::io::interrupted() || rows.size() != n) return false;
      t.summary = wmr::tune::summarise(rows);
    }
    memo.emplace(u, t.summary);
    cost = t.summary.cost;
    trials.push_back(t);
    if (trials.size() == 1 || t.summary.cost < trials[best].summary.cost) best = trials.size() - 1;
    log_text += wmr::tune::log_row(t, trials[best].summary.cost, fp);
    const double now = elapsed();
    if (!log_path.empty() && log_path != "-" && now - last_log >= 10) {  // resumable as it goes
      if (!write_file(log_path, log_text, force)) last_log = now;
    }
    if (!quiet && progress > 0 && (now - last_progress >= progress || trials.size() == 1)) {
      last_progress = now;
      const wmr::tune::Summary& b = trials[best].summary;
      std::fprintf(stderr,
                   "%swmr_tune: trial %lld%s (%s): cost %s; best %s at trial %zu (median steady %s, ok %llu/%llu), "
                   "%.0f s%s",
                   tty ? "\r" : "", t.index + 1,
                   settings.budget_seconds > 0 ? "" : ("/" + std::to_string(budget)).c_str(),
                   wmr::tune::to_string(phase), g4(t.summary.cost).c_str(), g4(b.cost).c_str(), best + 1,
                   mm(b.median_steady).c_str(), static_cast<unsigned long long>(b.ok),
                   static_cast<unsigned long long>(b.runs), now, tty ? "\033[K" : "\n");
      std::fflush(stderr);
      printed = true;
    }
    return true;
  };
  const wmr::tune::SearchResult result = wmr::tune::search(u0, settings, objective);
  if (printed && tty) std::fputc('\n', stderr);
  if (!mismatch.empty()) return fail(mismatch);

  // The log first (it is what --resume needs), whether or not the search finished.
  if (!log_path.empty()) {
    if (log_path == "-") {
      std::fputs(log_text.c_str(), stdout);
    } else if (const wmr::Error err = write_file(log_path, log_text, force)) {
      return fail("--log: " + err.message(), 1);
    }
  }
  if (result.stopped || wmr::io::interrupted()) {
    std::fprintf(stderr, "wmr_tune: interrupted after %zu trials; nothing written to %s%s\n", trials.size(),
                 out == "-" ? "stdout" : wmr::printable(out).c_str(),
                 log_path.empty() ? "" : ("; the log has them: rerun with --resume " + log_path).c_str());
    return 130;
  }
  if (trials.empty()) return fail("no trial ran");
  const wmr::tune::Trial& b = trials[best];
  const wmr::tune::Summary& s0 = trials.front().summary;
  std::string header = "wmr_tune " + std::string(WMR_VERSION_STRING) + ": the best settings of " +
                       wmr::batch::at_unfitted(plan, 0).controller + " found, trial " + std::to_string(b.index + 1) +
                       " of " + std::to_string(trials.size()) + "\n";
  char fp_hex[17];
  std::snprintf(fp_hex, sizeof fp_hex, "%016llx", static_cast<unsigned long long>(fp));
  header += "training set: " + std::to_string(n) + " scenarios (fingerprint " + fp_hex + ")\n";
  header += "budget: " +
            (settings.budget_seconds > 0 ? wmr::options::number_text(settings.budget_seconds) + " s"
                                         : std::to_string(budget) + " evaluations") +
            ", search seed " + std::to_string(search_seed) + "\n";
  header += "cost " + wmr::options::number_text(b.summary.cost) + " (start " + wmr::options::number_text(s0.cost) +
            "); median steady error " + mm(b.summary.median_steady) + " (start " + mm(s0.median_steady) +
            "); 95th percentile " + mm(b.summary.p95_steady) + "; ok " + std::to_string(b.summary.ok) + " of " +
            std::to_string(b.summary.runs) + "\n";
  const std::string toml = wmr::tune::best_settings(plan, P, b, header);
  if (out == "-") {
    std::fputs(toml.c_str(), stdout);
  } else {
    best_out.write(toml);
    if (const wmr::Error err = best_out.commit()) return fail(err.message(), 1);
  }
  if (!quiet) {
    std::string set;
    for (std::size_t i = 0; i < P.size(); ++i) set += (i ? ", " : "") + P[i].name + " " + g4(b.values[i]);
    std::fprintf(stderr,
                 "wmr_tune: best cost %s at trial %lld of %zu (%s); median steady error %s -> %s, ok %llu/%llu; "
                 "%.1f s on %u threads -> %s\n",
                 g4(b.summary.cost).c_str(), b.index + 1, trials.size(), set.c_str(), mm(s0.median_steady).c_str(),
                 mm(b.summary.median_steady).c_str(), static_cast<unsigned long long>(b.summary.ok),
                 static_cast<unsigned long long>(b.summary.runs), elapsed(), jobs,
                 out == "-" ? "stdout" : wmr::printable(out).c_str());
  }
  return 0;
}

int main(int argc, char** argv) { return wmr::tools::guarded_main("wmr_tune", run_main, argc, argv); }
