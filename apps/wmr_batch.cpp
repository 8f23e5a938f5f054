// wmr_batch: run a grid or a random sample of wmr_sim scenarios in parallel and
// write one summary CSV row per scenario (its parameters and its metrics).
//
//   wmr_batch --traj line,circle --controller asmc,fl -o table.csv
//   wmr_batch --gain-k 3,6,12,24,48 --traj line,circle -o k_sweep.csv
//   wmr_batch --init paper --seed 1..10 --traj line,circle -o paper_init.csv
//   wmr_batch --sample 200 --gain-k 2:50:log --mhat-ratio 0.5:1.5 --seed 1..1000 -o random.csv
//
// Many machines: --shard I/N runs the I-th of N contiguous slices of the same
// plan; only shard 1 writes the header (--header auto), so
//   for i in 1 2 3 4; do wmr_batch ... --shard $i/4 -o part$i.csv; done; cat part1.csv ... part4.csv
// gives byte for byte the file that one machine writes without --shard.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <map>
#include <exception>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "wmr/tools/cli_numbers.hpp"

#include "wmr/tools/batch.hpp"
#include "wmr/tools/config_file.hpp"
#include "wmr/io/cleanup.hpp"
#include "wmr/io/csv_writer.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/outcome_tally.hpp"
#include "wmr/tools/plan_cli.hpp"
#include "wmr/tools/prepare.hpp"
#include "wmr/tools/scenario.hpp"
#include "wmr/tools/sim_cli.hpp"
#include "wmr/version.hpp"

namespace {

int fail(const std::string& msg, int code = 2) {
  std::fprintf(stderr, "wmr_batch: error: %s\n", wmr::printable(msg).c_str());
  return code;
}

bool is_directory(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

int run_main(int argc, char** argv) {
  CLI::App app{
      "Run a grid (or a random sample) of wmr_sim scenarios in parallel and write one summary CSV row per "
      "scenario: its parameters and its metrics (RMS |e|, mean |e| over the last 5 s, max |e| after 5 s, "
      "max |tau| over the run and after 1 s, energy, status).\n"
      "Each scenario option takes a comma-separated list of values (the grid is their product, knobs in the fixed "
      "order of the columns, the seed fastest); '/' separates the components of one value (--gain-k 6/12 is "
      "K = diag(6, 12)); a..b is an integer range (--seed 1..10); lo:hi or lo:hi:log is a continuous range, "
      "drawn (uniformly, or log-uniformly) with --sample N. Unlike wmr_sim, a flag takes one argument: "
      "--gain-k 6,12 is two scenarios, --gain-k 6/12 one with K = diag(6, 12); each flag may be given once. "
      "The lists can also come from a TOML file (--config FILE: keys the long option names, arrays the lists); "
      "flags on the command line win. A diverging scenario is a row with status "
      "'diverged'. Rows come in scenario order whatever the number of threads.\n"
      "Sharding: --shard I/N runs the I-th of N contiguous slices; with --header auto only shard 1 writes the "
      "header, so the shards' files concatenated in the order 1..N equal the unsharded file byte for byte "
      "(e.g. a Slurm array: --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT).",
      "wmr_batch"};

  wmr::tools::PlanCli plan_cli;
  plan_cli.add_options(app, "draw N random scenarios instead of the grid (0: the grid)");
  std::string out = "-", shard_text = "1/1", header = "auto", tag, trace_dir;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  double progress = 2.0;
  bool dry_run = false, quiet = false, force = false, fsync = false;

  // Readable metavars and every default (CLI11's own type names would be UINT:INT).
  app.add_option("-o,--out", out, "summary CSV file ('-' for stdout)")->type_name("FILE")->capture_default_str();
  app.add_option("--shard", shard_text, "run only the I-th of N disjoint slices (1 <= I <= N)")
      ->type_name("I/N")
      ->capture_default_str();
  app.add_option("--jobs", jobs, "worker threads, 1 to 1024 (default: the machine's hardware threads)")
      ->transform(wmr::decimal<unsigned>().description(""))
      ->type_name("N")
      ->capture_default_str();
  app.add_option("--header", header, "header line: auto (unless a shard other than 1), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}).description(""))
      ->type_name("auto|always|never")
      ->capture_default_str();
  app.add_option("--tag", tag, "text written in the 'tag' column of every row (default: empty)")->type_name("TEXT");
  app.add_option("--trace-dir", trace_dir,
                 "also write each scenario's wmr_sim CSV to DIR/scenario_<index>.csv (default: no traces)")
      ->type_name("DIR");
  app.add_option("--progress", progress, "seconds between progress lines on stderr (s, >= 0; 0: none)")
      ->type_name("SECONDS")
      ->capture_default_str();
  app.add_flag("--dry-run", dry_run, "print how many scenarios the plan and the shard have, run nothing");
  app.add_flag("-q,--quiet", quiet, "no progress, no warnings and no summary line: errors only");
  app.add_flag("--force", force, "replace an existing summary file even if it is write-protected");
  app.add_flag("--fsync", fsync,
               "fsync the summary file before renaming it into place (durable when wmr_batch exits; slower); "
               "without it the summary is still never partial, but a power loss soon after may lose it");
  app.set_version_flag("--version", std::string("wmr_batch ") + WMR_VERSION_STRING, "print the version and exit");

  if (const int code = wmr::tools::parse_command_line(app, argc, argv, "wmr_batch"); code >= 0) return code;

  if (jobs < 1) return fail("--jobs must be at least 1");
  if (jobs > 1024) return fail("--jobs must be at most 1024, got " + std::to_string(jobs));
  if (!(progress >= 0 && progress <= wmr::batch::kMaxProgressPeriod))
    return fail("--progress must be a number of seconds from 0 (none) to 1e6");
  wmr::batch::Shard shard;
  if (const wmr::Error err = wmr::batch::parse_shard(shard_text, shard)) return fail(err.message());
  if (!trace_dir.empty() && !is_directory(trace_dir))
    return fail("--trace-dir '" + trace_dir + "' is not an existing directory");

  wmr::batch::Plan plan;
  std::vector<std::string> warnings;
  {
    std::map<std::string, std::string> extras;
    if (const wmr::Error err = plan_cli.build(app, plan, warnings, {"tag"}, &extras)) return fail(err.message());
    if (extras.count("tag") > 0) tag = extras["tag"];
  }
  const std::string& config_path = plan_cli.config_path();

  const std::uint64_t total = plan.size();
  const auto range = wmr::batch::shard_range(total, shard);
  const std::uint64_t mine = range.second - range.first;
  // Every scenario of the shard through the front end wmr_sim uses, before anything runs
  // (a --dry-run too): a scenario wmr_sim would refuse stops the batch here.
  {
    const std::uint64_t checked_end = range.first + std::min<std::uint64_t>(mine, wmr::batch::kMaxPrechecked);
    if (const wmr::Error err = wmr::batch::check_scenarios(plan, range.first, checked_end, &warnings))
      return fail(err.message());
    if (checked_end < range.second)
      warnings.push_back("checked the first " + std::to_string(checked_end - range.first) + " of " +
                         std::to_string(mine) +
                         " scenarios before running; the rest are checked as they run (a refused one is a row "
                         "with status 'refused', and wmr_batch exits 2)");
  }
  // The warnings, once nothing before the run can fail (a refusal stays one line).
  auto say_warnings = [&] {
    if (!quiet)
      for (const std::string& w : warnings) std::fprintf(stderr, "wmr_batch: warning: %s\n", wmr::printable(w).c_str());
  };
  if (dry_run) {
    say_warnings();
    std::printf("%llu scenarios; shard %llu/%llu runs indices [%llu, %llu): %llu scenarios\n",
                static_cast<unsigned long long>(total), static_cast<unsigned long long>(shard.index),
                static_cast<unsigned long long>(shard.count), static_cast<unsigned long long>(range.first),
                static_cast<unsigned long long>(range.second), static_cast<unsigned long long>(mine));
    return 0;
  }

  wmr::io::install_cleanup_on_signals();
  // The summary is written as the rows finish, in scenario order, into the
  // temporary file; it appears at `out` complete (commit) or not at all.
  // No output is an input, another output or a trace of the run (io/file_claims.hpp).
  wmr::io::FileClaims claims;
  wmr::tools::claim_inputs(claims, plan, config_path);
  if (const wmr::Error err = claims.output(out, "-o")) return fail(err.message());
  if (const wmr::Error err = wmr::tools::refuse_traces(claims, trace_dir, range)) return fail(err.message());
  wmr::io::AtomicOutput summary;
  wmr::io::OpenOptions summary_options;
  summary_options.force = force;
  summary_options.fsync = fsync;
  summary_options.keep = claims.input_ids();  // checked again at commit
  if (const wmr::Error err = summary.open(out, summary_options)) return fail(err.message());
  say_warnings();
  const wmr::batch::Header hmode = header == "always"  ? wmr::batch::Header::Always
                                   : header == "never" ? wmr::batch::Header::Never
                                                       : wmr::batch::Header::Auto;

  const bool tty = ::isatty(2) == 1;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

  wmr::batch::RunOptions opts;
  opts.jobs = jobs;
  // SIGINT, or the first failed write (summary or trace): stop every scenario.
  opts.stop = [] { return wmr::io::interrupted() || wmr::io::any_write_failed(); };
  opts.trace_dir = trace_dir;
  opts.progress_period = quiet ? 0.0 : progress;
  bool printed_progress = false;
  opts.progress = [&](std::uint64_t done, std::uint64_t n, std::uint64_t diverged) {
    const double t = elapsed();
    const double left = done > 0 ? t * static_cast<double>(n - done) / static_cast<double>(done) : 0.0;
    std::fprintf(stderr, "%swmr_batch: %llu/%llu scenarios (%.0f%%), %llu diverged, %.0f s elapsed, ~%.0f s left%s",
                 tty ? "\r" : "", static_cast<unsigned long long>(done), static_cast<unsigned long long>(n),
                 100.0 * static_cast<double>(done) / static_cast<double>(n), static_cast<unsigned long long>(diverged),
                 t, left, tty ? "\033[K" : "\n");
    std::fflush(stderr);
    printed_progress = true;
  };

  std::uint64_t diverged = 0, trace_errors = 0, refused = 0;
  wmr::batch::OutcomeTally tally;  // the final line: every outcome's count, the steady error's median and 95th
  std::string first_trace_error, first_refusal;
  bool interrupted = false;
  {
    wmr::io::CsvWriter csv(summary);
    if (wmr::batch::header_wanted(hmode, shard)) csv.header(wmr::batch::summary_columns());
    wmr::batch::run(plan, range.first, range.second, opts, [&](const wmr::batch::Row& r) {
      interrupted = interrupted || r.result.interrupted;
      if (r.result.diverged) ++diverged;
      if (r.refused)
        tally.add_refused();
      else
        tally.add(r.result.outcome, r.result.metrics.steady_error);
      if (r.refused) {
        if (refused++ == 0) first_refusal = "scenario " + std::to_string(r.index) + ": " + r.error;
      } else if (!r.error.empty()) {
        const std::string e = "scenario " + std::to_string(r.index) + ": " + r.error;
        if (trace_errors++ == 0) first_trace_error = e;
      }
      if (interrupted) return false;
      wmr::batch::write_row(csv, r, tag);
      return summary.good() && !wmr::io::any_write_failed();
    });
    csv.flush();
  }
  if (printed_progress && tty) std::fputc('\n', stderr);

  // The first failed write stopped the batch: one line naming the file, nothing at `out`.
  if (!summary.good()) {
    const wmr::Error err = summary.commit();
    return fail(err ? err.message() : "cannot write '" + out + "'", 1);
  }
  if (wmr::io::any_write_failed()) {  // a trace's write failed
    summary.abort();
    return fail(
        wmr::io::first_write_failure() + "; the batch was stopped, nothing written to " + (out == "-" ? "stdout" : out),
        1);
  }
  if (interrupted || wmr::io::interrupted()) {
    summary.abort();
    std::fprintf(stderr, "wmr_batch: interrupted; nothing written to %s\n", wmr::printable(out).c_str());
    return 130;
  }
  if (const wmr::Error err = summary.commit()) return fail(err.message(), 1);

  if (!quiet) {
    std::fprintf(stderr, "wmr_batch: %llu scenarios", static_cast<unsigned long long>(mine));
    if (shard.count > 1)
      std::fprintf(
          stderr, " (shard %llu/%llu: indices %llu..%llu of %llu)", static_cast<unsigned long long>(shard.index),
          static_cast<unsigned long long>(shard.count), static_cast<unsigned long long>(range.first),
          static_cast<unsigned long long>(range.second ? range.second - 1 : 0), static_cast<unsigned long long>(total));
    std::fprintf(stderr, " in %.1f s on %u threads: %s -> %s\n", elapsed(),
                 static_cast<unsigned>(std::min<std::uint64_t>(jobs, std::max<std::uint64_t>(mine, 1))),
                 tally.line().c_str(), out == "-" ? "stdout" : wmr::printable(out).c_str());
  }
  if (refused > 0)
    return fail(first_refusal + (refused > 1 ? " (and " + std::to_string(refused - 1) + " more)" : "") +
                "; the summary was written, those rows say 'refused'");
  // A failed trace does not cost the summary (its results are valid): written above, then reported.
  if (trace_errors > 0)
    return fail(first_trace_error + (trace_errors > 1 ? " (and " + std::to_string(trace_errors - 1) + " more)" : "") +
                    "; the summary was written",
                1);
  return 0;
}

int main(int argc, char** argv) { return wmr::tools::guarded_main("wmr_batch", run_main, argc, argv); }
