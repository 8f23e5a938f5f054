// wmr_sim: one closed-loop simulation of the slipping robot, written as CSV.
// `wmr_sim --traj circle` runs the paper's Example 2 with the paper's settings.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "wmr/io/csv.hpp"
#include "wmr/io/urdf.hpp"
#include "wmr/realtime.hpp"
#include "wmr/scenario.hpp"

namespace {

/// data/wmr.urdf relative to the executable (same layout in the build and the
/// install tree), never the working directory.
std::string default_robot_path() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return "wmr.urdf";
  buf[n] = '\0';
  std::string exe(buf);
  const std::string dir = exe.substr(0, exe.find_last_of('/'));
  return dir + "/" + WMR_BIN_TO_DATA + "/wmr.urdf";
}

// --realtime: the scenario polls its stop hook once before every control step;
// the hook sleeps to the next absolute 1 ms deadline first.
wmr::rt::Pacer* g_pacer = nullptr;
bool pace_then_check_interrupt() {
  if (g_pacer) g_pacer->wait_next();
  return wmr::io::interrupted();
}

int fail(const std::string& msg, int code = 2) {
  std::fprintf(stderr, "wmr_sim: error: %s\n", msg.c_str());
  return code;
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }
bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0; }

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Simulate the SRWNN adaptive sliding-mode controller (or the feedback-linearisation baseline) on a "
      "differential-drive robot with wheel slip, model error and disturbances; write the run as CSV.",
      "wmr_sim"};

  std::string traj = "circle", controller = "asmc", slip = "paper", disturbance = "paper", init = "zero-output";
  std::string robot, out, scalar = "double", zeta_dot = "pose-rate";
  double duration = 40, mhat_ratio = 0.8, gamma = 0.005, sigma = 0.15, C = 0.5, slip_scale = 1.0;
  double tau_max = std::numeric_limits<double>::infinity();
  std::vector<double> gain_k{6, 6}, lambda{2, 2}, input_scale{1, 1, 1, 1};
  long long log_every = 1;
  unsigned long long seed = 1;
  int product_nodes = 1;
  bool realtime = false;

  app.add_option("--traj", traj, "target trajectory: line (Example 1), circle (Example 2), figure8")
      ->check(CLI::IsMember({"line", "circle", "figure8"}))
      ->capture_default_str();
  app.add_option("--controller", controller, "asmc (SRWNN ASMC, eq. 29-30) or fl (feedback linearisation)")
      ->check(CLI::IsMember({"asmc", "fl"}))
      ->capture_default_str();
  app.add_option("--duration", duration, "simulated time (s)")->capture_default_str();
  app.add_option("--robot", robot, "robot URDF (default: the project's data/wmr.urdf, Table 1)");
  app.add_option("--lookahead", C, "distance C of the tracked point P ahead of the axle (m)")->capture_default_str();
  app.add_option("--slip", slip, "wheel slip profile: none or paper")
      ->check(CLI::IsMember({"none", "paper"}))
      ->capture_default_str();
  app.add_option("--slip-scale", slip_scale, "multiply the slip profile by this factor")->capture_default_str();
  app.add_option("--disturbance", disturbance, "disturbance torque: none or paper ([3+sin(0.5t), 2.5+cos(0.4t)] N m)")
      ->check(CLI::IsMember({"none", "paper"}))
      ->capture_default_str();
  app.add_option("--mhat-ratio", mhat_ratio, "the controller's mass matrix estimate Mhat = ratio * M")
      ->capture_default_str();
  app.add_option("--init", init, "initial SRWNN weights: zero-output (default) or paper (known to diverge)")
      ->check(CLI::IsMember({"zero-output", "paper"}))
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the initial weights")->capture_default_str();
  app.add_option("--gain-k", gain_k, "K = diag(k1, k2) of eq. (29); one value sets both")->expected(1, 2);
  app.add_option("--lambda", lambda, "Lambda = diag(l1, l2) of eq. (18); one value sets both")->expected(1, 2);
  app.add_option("--gamma", gamma, "tuning gain Gamma of eq. (30)")->capture_default_str();
  app.add_option("--sigma", sigma, "sigma-modification gain of eq. (30)")->capture_default_str();
  app.add_option("--product-nodes", product_nodes, "SRWNN product nodes N_v: 1, 2, 4, 8 or 16")
      ->capture_default_str();
  app.add_option("--input-scale", input_scale, "scale of the network inputs [v1, v2, kappa1, kappa2]; one value sets all")
      ->expected(1, 4);
  app.add_option("--tau-max", tau_max, "torque limit |tau_i| <= tau-max (N m); default: none");
  app.add_option("--zeta-dot", zeta_dot, "zeta_dot from the measured pose rate (pose-rate) or from encoders only")
      ->check(CLI::IsMember({"pose-rate", "encoders"}))
      ->capture_default_str();
  app.add_option("--scalar", scalar, "arithmetic of the core: double or float")
      ->check(CLI::IsMember({"double", "float"}))
      ->capture_default_str();
  app.add_option("-o,--out", out, "CSV output file ('-' for stdout); default <traj>_<controller>.csv");
  app.add_flag("--realtime", realtime,
               "pace the loop on absolute deadlines of CLOCK_MONOTONIC, one control step per period "
               "(same CSV); report lateness at the end");
  app.add_option("--log-every", log_every, "write one CSV row every N control steps (1 ms each)")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see wmr_sim --help)");
  }

  // Range checks, one message each naming the flag.
  if (!finite_positive(duration)) return fail("--duration must be a positive number of seconds, got " + fmt(duration));
  if (!finite_positive(C)) return fail("--lookahead must be a positive distance, got " + fmt(C));
  if (!finite_nonneg(slip_scale)) return fail("--slip-scale must be a finite number >= 0, got " + fmt(slip_scale));
  if (!finite_positive(mhat_ratio)) return fail("--mhat-ratio must be a positive number, got " + fmt(mhat_ratio));
  for (double k : gain_k)
    if (!finite_positive(k)) return fail("--gain-k must be positive, got " + fmt(k));
  for (double l : lambda)
    if (!finite_positive(l)) return fail("--lambda must be positive, got " + fmt(l));
  if (!finite_nonneg(gamma)) return fail("--gamma must be a finite number >= 0, got " + fmt(gamma));
  if (!finite_nonneg(sigma)) return fail("--sigma must be a finite number >= 0, got " + fmt(sigma));
  if (std::isnan(tau_max) || tau_max <= 0) return fail("--tau-max must be positive, got " + fmt(tau_max));
  for (double v : input_scale)
    if (!finite_positive(v)) return fail("--input-scale factors must be positive, got " + fmt(v));
  if (input_scale.size() != 1 && input_scale.size() != 4)
    return fail("--input-scale takes 1 or 4 values, got " + std::to_string(input_scale.size()));
  if (log_every < 1) return fail("--log-every must be at least 1, got " + std::to_string(log_every));

  wmr::Scenario s;
  static const std::map<std::string, wmr::TrajectoryKind> trajs = {
      {"line", wmr::TrajectoryKind::Line}, {"circle", wmr::TrajectoryKind::Circle},
      {"figure8", wmr::TrajectoryKind::FigureEight}};
  s.trajectory = trajs.at(traj);
  s.controller = controller == "fl" ? wmr::ControllerKind::FeedbackLinearization : wmr::ControllerKind::Asmc;
  s.scalar = scalar == "float" ? wmr::ScalarKind::Float : wmr::ScalarKind::Double;
  s.duration = duration;
  s.C = C;
  s.slip = slip == "paper";
  s.slip_scale = slip_scale;
  s.disturbance = disturbance == "paper";
  s.mhat_ratio = mhat_ratio;
  s.init = init == "paper" ? wmr::WeightInit::Paper : wmr::WeightInit::ZeroOutput;
  s.seed = seed;
  s.K[0] = gain_k[0];
  s.K[1] = gain_k.size() > 1 ? gain_k[1] : gain_k[0];
  s.Lambda[0] = lambda[0];
  s.Lambda[1] = lambda.size() > 1 ? lambda[1] : lambda[0];
  s.Gamma = gamma;
  s.sigma = sigma;
  s.product_nodes = product_nodes;
  s.tau_max = tau_max;
  for (int i = 0; i < 4; ++i) s.input_scale[i] = input_scale.size() == 4 ? input_scale[i] : input_scale[0];
  s.zeta_dot = zeta_dot == "encoders" ? wmr::ZetaDotSource::Encoders : wmr::ZetaDotSource::PoseRate;
  s.log_every = log_every;

  // The robot.
  const std::string robot_path = robot.empty() ? default_robot_path() : robot;
  const wmr::io::UrdfLoadResult urdf = wmr::io::load_urdf_file(robot_path);
  if (!urdf.ok) return fail(urdf.error);
  for (const std::string& w : urdf.robot.warnings) std::fprintf(stderr, "wmr_sim: warning: %s\n", w.c_str());
  s.robot = urdf.robot.params;

  if (const std::string err = wmr::validate(s); !err.empty()) return fail(err);
  if (s.init == wmr::WeightInit::Paper && s.controller == wmr::ControllerKind::Asmc)
    std::fprintf(stderr,
                 "wmr_sim: warning: --init paper (every weight U[0,1]) is known to diverge for most seeds "
                 "(see MODEL-NOTES / README)\n");

  if (out.empty()) out = std::string(wmr::to_string(s.trajectory)) + "_" + wmr::to_string(s.controller) + ".csv";

  wmr::io::install_cleanup_on_signals();
  wmr::io::AtomicOutput file;
  std::string err;
  if (!file.open(out, err)) return fail(err);

  wmr::rt::Pacer pacer;
  if (realtime) {
    const auto period = std::chrono::nanoseconds(std::llround(s.dt * 1e9));
    if (!pacer.start(period, static_cast<std::size_t>(std::llround(s.duration / s.dt))))
      return fail("--realtime: cannot read CLOCK_MONOTONIC");
    g_pacer = &pacer;
  }
  const auto t0 = std::chrono::steady_clock::now();
  wmr::ScenarioResult res;
  {
    wmr::io::CsvWriter csv(file);
    res = wmr::run_scenario(s, &csv, realtime ? &pace_then_check_interrupt : &wmr::io::interrupted);
    csv.flush();
  }
  g_pacer = nullptr;
  if (realtime) std::fprintf(stderr, "wmr_sim: realtime: %s\n", pacer.report().c_str());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (res.interrupted) {
    file.abort();
    std::fprintf(stderr, "wmr_sim: interrupted at t = %.3f s after %lld steps; nothing written to %s\n",
                 static_cast<double>(res.steps) * s.dt, static_cast<long long>(res.steps), out.c_str());
    return 130;
  }
  if (!file.commit(err)) return fail(err, 1);

  const wmr::TrackingMetrics& m = res.metrics;
  std::fprintf(stderr,
               "wmr_sim: %s %s: RMS |e| %.4g m, mean |e| last 5 s %.4g m, max |tau| %.4g N m "
               "(%.4g after 1 s), %lld steps, wall %.1f ms%s%s\n",
               wmr::to_string(s.trajectory), wmr::to_string(s.controller), m.rms_error, m.mean_error_tail,
               m.max_torque, m.max_torque_after, static_cast<long long>(res.steps), wall * 1e3,
               res.diverged ? ", DIVERGED at t = " : "", res.diverged ? (fmt(res.diverged_at) + " s").c_str() : "");
  return res.diverged ? 3 : 0;
}
