// See sim_cli.hpp. The options and checks are those of apps/wmr_sim.cpp.
#include "wmr/sim_cli.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "wmr/cli_numbers.hpp"

namespace wmr {
namespace {

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }
bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0; }

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

SimCliResult fail(const std::string& msg) { return SimCliResult{SimCliAction::Fail, printable(msg)}; }

SimCliResult parse(int argc, const char* const* argv, Scenario& s, SimCliOptions& o) {
  CLI::App app{
      "Simulate the SRWNN adaptive sliding-mode controller (or the feedback-linearisation baseline) on a "
      "differential-drive robot with wheel slip, model error and disturbances; write the run as CSV.",
      "wmr_sim"};

  std::string traj = "circle", controller = "asmc", slip = "paper", disturbance = "paper", init = "zero-output";
  std::string robot, out, scalar = "double", zeta_dot = "pose-rate";
  std::uint64_t seed = 1;
  double duration = 40, mhat_ratio = 0.8, gamma = 0.005, sigma = 0.15, C = 0.5, slip_scale = 1.0;
  double tau_max = std::numeric_limits<double>::infinity();
  std::vector<double> gain_k{6, 6}, lambda{2, 2}, input_scale{1, 1, 1, 1};
  long long log_every = 1;
  int product_nodes = 1;

  app.add_option("--traj", traj, "target trajectory: line (Example 1), circle (Example 2), figure8")
      ->check(CLI::IsMember({"line", "circle", "figure8"}))
      ->capture_default_str();
  app.add_option("--controller", controller, "asmc (SRWNN ASMC, eq. 29-30) or fl (feedback linearisation)")
      ->check(CLI::IsMember({"asmc", "fl"}))
      ->capture_default_str();
  app.add_option("--duration", duration, "simulated time (s)")->capture_default_str();
  CLI::Option* robot_opt =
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
  app.add_option("--seed", seed, "seed of the initial weights")
      ->transform(decimal<std::uint64_t>())
      ->capture_default_str();
  app.add_option("--gain-k", gain_k, "K = diag(k1, k2) of eq. (29); one value sets both")->expected(1, 2);
  app.add_option("--lambda", lambda, "Lambda = diag(l1, l2) of eq. (18); one value sets both")->expected(1, 2);
  app.add_option("--gamma", gamma, "tuning gain Gamma of eq. (30)")->capture_default_str();
  app.add_option("--sigma", sigma, "sigma-modification gain of eq. (30)")->capture_default_str();
  app.add_option("--product-nodes", product_nodes, "SRWNN product nodes N_v: 1, 2, 4, 8 or 16")
      ->transform(decimal<int>())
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
  CLI::Option* out_opt =
      app.add_option("-o,--out", out, "CSV output file ('-' for stdout); default <traj>_<controller>.csv");
  bool realtime = false;
  app.add_flag("--realtime", realtime,
               "pace the loop on absolute deadlines of CLOCK_MONOTONIC, one control step per period "
               "(same CSV); report lateness at the end");
  app.add_option("--log-every", log_every, "write one CSV row every N control steps (1 ms each)")
      ->transform(decimal<long long>())
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    return SimCliResult{SimCliAction::PrintHelp, app.help()};
  } catch (const CLI::CallForAllHelp&) {
    return SimCliResult{SimCliAction::PrintHelp, app.help("", CLI::AppFormatMode::All)};
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see wmr_sim --help)");
  }

  // Range checks, one message each naming the flag.
  if (!finite_positive(duration)) return fail("--duration must be a positive number of seconds, got " + fmt(duration));
  if (!finite_positive(C)) return fail("--lookahead must be a positive distance, got " + fmt(C));
  if (C <= TrackingConfig<double>{}.zeta1_floor)
    return fail("--lookahead must be larger than the " + fmt(TrackingConfig<double>{}.zeta1_floor) +
                " m floor of |zeta1| (h is regularised below it), got " + fmt(C));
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
  if (robot_opt->count() > 0 && robot.empty()) return fail("--robot: empty file name");
  if (out_opt->count() > 0 && out.empty()) return fail("--out: empty file name (use '-' for stdout)");

  static const std::map<std::string, TrajectoryKind> trajs = {
      {"line", TrajectoryKind::Line}, {"circle", TrajectoryKind::Circle}, {"figure8", TrajectoryKind::FigureEight}};
  s = Scenario{};
  s.trajectory = trajs.at(traj);
  s.controller = controller == "fl" ? ControllerKind::FeedbackLinearization : ControllerKind::Asmc;
  s.scalar = scalar == "float" ? ScalarKind::Float : ScalarKind::Double;
  s.duration = duration;
  s.C = C;
  s.slip = slip == "paper";
  s.slip_scale = slip_scale;
  s.disturbance = disturbance == "paper";
  s.mhat_ratio = mhat_ratio;
  s.init = init == "paper" ? WeightInit::Paper : WeightInit::ZeroOutput;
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
  s.zeta_dot = zeta_dot == "encoders" ? ZetaDotSource::Encoders : ZetaDotSource::PoseRate;
  s.log_every = log_every;
  o.robot = robot;
  o.out = out;
  o.realtime = realtime;
  return SimCliResult{SimCliAction::Run, {}};
}

}  // namespace

std::string printable(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", u);
      out += b;
    } else {
      out += c;
    }
  }
  return out;
}

SimCliResult parse_sim_cli(int argc, const char* const* argv, Scenario& s, SimCliOptions& o) noexcept {
  try {
    return parse(argc, argv, s, o);
  } catch (const std::exception& e) {
    try {
      return fail(std::string("internal error: ") + e.what());
    } catch (...) {
    }
  } catch (...) {
  }
  SimCliResult r;  // allocation failed even for the message
  return r;
}

}  // namespace wmr
