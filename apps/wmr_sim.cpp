// wmr_sim: one closed-loop simulation of the slipping robot, written as CSV.
// `wmr_sim --traj circle` runs the paper's Example 2 with the paper's settings.
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "wmr/tools/config_file.hpp"
#include "wmr/tools/fit_robot.hpp"
#include "wmr/io/atomic_output.hpp"
#include "wmr/io/cleanup.hpp"
#include "wmr/io/file_claims.hpp"
#include "wmr/io/csv_writer.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/prepare.hpp"
#include "wmr/tools/registry.hpp"
#include "wmr/tools/realtime.hpp"
#include "wmr/tools/scenario.hpp"
#include "wmr/tools/sim_cli.hpp"

namespace {

// --realtime: the scenario polls its stop hook once before every control step;
// the hook sleeps to the next absolute 1 ms deadline first.
wmr::rt::Pacer* g_pacer = nullptr;
// Stop at SIGINT, and at the first failed write (a full disk, `ulimit -f`, a
// closed pipe): computing on would only be thrown away.
bool stop_run() { return wmr::io::interrupted() || wmr::io::any_write_failed(); }
bool pace_then_check_stop() {
  if (g_pacer) g_pacer->wait_next();
  return stop_run();
}

/// The run's inputs, claimed before any output (io/file_claims.hpp).
wmr::io::FileClaims claim_inputs(const wmr::Scenario& s, const std::string& config) {
  wmr::io::FileClaims claims;
  claims.input(s.robot_file, "the --robot file");
  if (s.trajectory == wmr::TrajectoryKind::Spline) claims.input(s.traj_file, "the --traj file");
  claims.input(config, "the --config file");
  return claims;
}

int fail(const std::string& msg, int code = 2) {
  std::fprintf(stderr, "wmr_sim: error: %s\n", wmr::printable(msg).c_str());
  return code;
}

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

int run_main(int argc, char** argv) {
  wmr::Scenario s;
  wmr::SimCliOptions opt;
  const wmr::SimCliResult parsed = wmr::parse_sim_cli(argc, argv, s, opt);
  if (parsed.action == wmr::SimCliAction::PrintHelp) {
    std::fputs(parsed.help.c_str(), stdout);
    return 0;
  }
  if (parsed.action == wmr::SimCliAction::Fail) return fail(parsed.error.message());
  const bool realtime = opt.realtime;
  std::string out = opt.out;

  // The front end every app shares (prepare.hpp): robot, motors, casters, preset, fit, checks.
  const wmr::FitInputs given = wmr::fit_inputs_from_command_line(argc, argv, opt.config);
  wmr::Result<wmr::tools::Prepared> prepared = wmr::tools::prepare(s, given);
  if (!prepared.ok()) return fail(prepared.error().message());
  for (const std::string& w : prepared.value().warnings)
    std::fprintf(stderr, "wmr_sim: warning: %s\n", wmr::printable(w).c_str());
  if (!prepared.value().fit.empty()) std::fprintf(stderr, "wmr_sim: %s\n", prepared.value().fit.c_str());
  s = std::move(prepared.value().scenario);

  wmr::io::OpenOptions open_options;
  open_options.force = opt.force;
  open_options.fsync = opt.fsync;
  if (out.empty()) out = std::string(wmr::to_string(s.trajectory)) + "_" + s.controller + ".csv";
  // No output is an input or the other output; --dry-run writes no CSV.
  wmr::io::FileClaims claims = claim_inputs(s, opt.config);
  open_options.keep = claims.input_ids();  // checked again at each commit
  if (const wmr::Error err = claims.output(opt.write_config, "--write-config")) return fail(err.message());
  if (!opt.dry_run)
    if (const wmr::Error err = claims.output(out, "-o")) return fail(err.message());
  if (!opt.write_config.empty()) {
    // A streamed robot (--robot -, a pipe, a FIFO) cannot be read again from the file's name:
    // refused rather than written as a name that runs another robot, or none (issue 24).
    struct stat rst {};
    if (s.robot_file == "-" ||
        (::stat(s.robot_file.c_str(), &rst) == 0 && (S_ISFIFO(rst.st_mode) || S_ISCHR(rst.st_mode))))
      return fail("--write-config: the robot was read from a stream (--robot " + s.robot_file +
                  "), which a scenario file cannot name; save it to a file first (xacro robot.urdf.xacro > "
                  "robot.urdf) and give --robot robot.urdf");
    wmr::io::AtomicOutput cfg;
    if (const wmr::Error err = cfg.open(opt.write_config, open_options))
      return fail("--write-config: " + err.message());
    cfg.write(wmr::config::write(s,
                                 "wmr_sim scenario: wmr_sim --config FILE reproduces this run\n"
                                 "keys: the long option names (wmr_sim --help)"));
    if (const wmr::Error err = cfg.commit()) return fail("--write-config: " + err.message(), 1);
  }
  if (opt.dry_run) return 0;

  wmr::io::install_cleanup_on_signals();
  wmr::io::AtomicOutput file;
  if (const wmr::Error err = file.open(out, open_options)) return fail(err.message());

  wmr::rt::Pacer pacer;
  if (realtime) {
    const auto period = std::chrono::nanoseconds(std::llround(s.dt * 1e9));
    if (!pacer.start(period, static_cast<std::size_t>(std::llround(s.duration / s.dt))))
      return fail("--realtime: cannot read CLOCK_MONOTONIC");
    g_pacer = &pacer;
  }
  const auto t0 = std::chrono::steady_clock::now();
  wmr::Result<wmr::ScenarioResult> ran = wmr::Error("not run");
  {
    wmr::io::CsvWriter csv(file);
    ran = wmr::simulate(s, &csv, realtime ? &pace_then_check_stop : &stop_run);
    csv.flush();
  }
  g_pacer = nullptr;
  if (!ran.ok()) {  // a run the checks let through and the runner could not make: nothing written
    file.abort();
    return fail(ran.error().message());
  }
  const wmr::ScenarioResult& res = ran.value();
  if (realtime) std::fprintf(stderr, "wmr_sim: realtime: %s\n", pacer.report().c_str());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (!file.good()) {  // the first failed write stopped the run: one line naming the file, no file left
    const wmr::Error err = file.commit();
    return fail(err ? err.message() : "cannot write '" + out + "'", 1);
  }
  if (res.interrupted) {
    file.abort();
    std::fprintf(stderr, "wmr_sim: interrupted at t = %.3f s after %lld steps; nothing written to %s\n",
                 static_cast<double>(res.steps) * s.dt, static_cast<long long>(res.steps), wmr::printable(out).c_str());
    return 130;
  }
  if (const wmr::Error err = file.commit()) return fail(err.message(), 1);

  // The run's lines (not before: an error is one line alone).
  if (std::isnan(s.tau_max))  // --tau-max auto: the limit the robot gives, and why (docs/MODEL.md 14)
    std::fprintf(stderr, "wmr_sim: torque limit %s: %s (--tau-max auto)\n",
                 std::isinf(s.torque_limit()) ? "none" : (fmt(s.torque_limit()) + " N m").c_str(),
                 s.torque_limit_reason().c_str());
  // One line; a metric that does not exist (diverged, run too short) is n/a.
  const wmr::TrackingMetrics& m = res.metrics;
  auto g = [](double v, const char* unit) { return std::isnan(v) ? std::string("n/a") : fmt(v) + unit; };
  std::string outcome = wmr::to_string(res.outcome);
  if (res.diverged)
    outcome = std::string(res.outcome == wmr::Outcome::Tipped ? "TIPPED" : "DIVERGED") +
              " at t = " + fmt(res.diverged_at) + " s" + (res.failure.empty() ? "" : ": " + res.failure);
  else if (res.outcome == wmr::Outcome::Ok)
    outcome = "ok (settled at " + fmt(m.settle_time) + " s below " + fmt(res.ok_threshold) + " m)";
  else if (!res.failure.empty())
    outcome += " (" + res.failure + ")";
  else if (res.outcome == wmr::Outcome::Lost)
    outcome += " (|e| not below " + fmt(res.ok_threshold) + " m for the last 5 s)";
  std::fprintf(stderr,
               "wmr_sim: %s %s: %s, RMS |e| %s, steady error %s (mean |e| over the last 5 s; along %s, across %s), "
               "max |tau| %s (%s after 1 s; limit %s, saturated %s), max wheel speed %s, %lld steps, wall %.1f ms%s\n",
               wmr::to_string(s.trajectory), s.controller.c_str(), outcome.c_str(), g(m.rms_error, " m").c_str(),
               g(m.steady_error, " m").c_str(), g(m.steady_along, " m").c_str(), g(m.steady_cross, " m").c_str(),
               g(m.max_torque, " N m").c_str(), g(m.max_torque_after, "").c_str(),
               std::isinf(res.torque_limit) ? "none" : g(res.torque_limit, " N m").c_str(),
               g(res.saturated_time, " s").c_str(), g(res.max_wheel_speed, " rad/s").c_str(),
               static_cast<long long>(res.steps), wall * 1e3,
               wmr::tools::motors_of(s) == wmr::tools::Motors::Known ? "" : "; motors unknown");
  if (wmr::tools::plant_traits(s.plant)
          .friction_slip)  // where slip comes from friction: how the wheels and loads fared
    std::fprintf(stderr,
                 "wmr_sim: slip speed after 1 s: max %s, mean %s; min normal load %s; max |pitch| %s; "
                 "traction control %s\n",
                 g(res.max_slip_after_1s, " m/s").c_str(), g(res.mean_slip_after_1s, " m/s").c_str(),
                 g(res.min_normal_load, " N").c_str(), g(res.max_abs_pitch, " rad").c_str(),
                 s.traction_on() ? "on" : "off");
  return res.diverged ? 3 : 0;
}

// No exception leaves main: one error line and exit 2 (the temporaries are
// removed by the AtomicOutputs' destructors on the way out).
int main(int argc, char** argv) {
  // A closed stdout/stderr must not become the output's temporary file.
  if (!wmr::io::open_standard_fds()) return 2;
  try {
    const int rc = run_main(argc, argv);
    std::string why;  // --help, --dry-run or -o - into /dev/full or a closed stdout
    if (!wmr::io::stdout_delivered(why)) {
      std::fprintf(stderr, "wmr_sim: error: cannot write to standard output: %s\n", why.c_str());
      return rc == 0 ? 1 : rc;
    }
    return rc;
  } catch (const std::bad_alloc&) {
    std::fputs("wmr_sim: error: out of memory\n", stderr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wmr_sim: error: internal error: %s\n", wmr::printable(e.what()).c_str());
  } catch (...) {
    std::fputs("wmr_sim: error: internal error (unknown exception)\n", stderr);
  }
  return 2;
}
