#include "wmr/scenario.hpp"

#include <cmath>
#include <sstream>

#include "wmr/asmc.hpp"
#include "wmr/closed_loop.hpp"
#include "wmr/feedback_linearization.hpp"
#include "wmr/io/csv.hpp"

namespace wmr {
namespace {

bool finite(double v) { return std::isfinite(v); }

template <class Scalar>
SlippingWmr<Scalar> make_plant(const Scenario& s) {
  SlipProfile<Scalar> slip = s.slip ? SlipProfile<Scalar>::paper().scaled(Scalar(s.slip_scale))
                                    : SlipProfile<Scalar>::none();
  Disturbance<Scalar> dist = s.disturbance ? Disturbance<Scalar>::paper() : Disturbance<Scalar>::none();
  return SlippingWmr<Scalar>(s.robot.cast<Scalar>(), slip, dist);
}

template <class Scalar>
Trajectory<Scalar> make_trajectory(TrajectoryKind k) {
  switch (k) {
    case TrajectoryKind::Line: return Trajectory<Scalar>::line();
    case TrajectoryKind::FigureEight: return Trajectory<Scalar>::figure_eight();
    case TrajectoryKind::Circle: break;
  }
  return Trajectory<Scalar>::circle();
}

template <class Scalar>
void fill_tracking(const Scenario& s, TrackingConfig<Scalar>& t) {
  t.Lambda << Scalar(s.Lambda[0]), Scalar(s.Lambda[1]);
  t.zeta_dot_source = s.zeta_dot;
}

template <class Scalar, class Controller>
ScenarioResult run_loop(const Scenario& s, const Controller& controller, io::CsvWriter* csv,
                        StopFn stop) {
  ClosedLoop<Scalar, Controller> loop(make_plant<Scalar>(s), controller, make_trajectory<Scalar>(s.trajectory),
                                      Scalar(s.dt));
  loop.set_log_true_f(csv != nullptr);
  const std::int64_t n = std::llround(s.duration / s.dt);
  MetricsAccumulator acc(s.dt, s.duration - 5.0, 5.0, 1.0);
  ScenarioResult res;
  if (csv) csv->header(csv_columns());
  for (std::int64_t k = 0; k < n; ++k) {
    if (stop && stop()) {
      res.interrupted = true;
      break;
    }
    const StepRecord<Scalar>& r = loop.step();
    acc.add(r.t, r.e, r.control.tau);
    res.faults_seen |= r.control.status.flags;
    if (r.control.status.degraded()) ++res.fault_steps;
    const double wn = static_cast<double>(r.weight_norm);
    if (wn > res.max_weight_norm) res.max_weight_norm = wn;
    res.final_weight_norm = wn;
    if (csv && k % s.log_every == 0) {
      const auto& x = r.x;
      const Scalar row[] = {r.t,         r.ref.p[0],         r.ref.p[1],         r.p_P[0],
                            r.p_P[1],    x[state::kX],       x[state::kY],       x[state::kTheta],
                            r.e[0],      r.e[1],             r.s[0],             r.s[1],
                            r.control.tau[0], r.control.tau[1], x[state::kPhidotR], x[state::kPhidotL],
                            x[state::kGammaR], x[state::kGammaL], x[state::kEta],  r.control.fhat[0],
                            r.control.fhat[1], r.f[0],          r.f[1],             r.weight_norm};
      for (Scalar v : row) csv->field(v);
      csv->field(static_cast<long long>(r.control.status.flags));
      csv->end_row();
    }
    ++res.steps;
    const StateVector<Scalar>& xn = loop.state();
    const bool blown = !xn.allFinite() || !(r.e.norm() < Scalar(1e3)) ||
                       !(std::fabs(xn[state::kPhidotR]) < Scalar(1e4)) ||
                       !(std::fabs(xn[state::kPhidotL]) < Scalar(1e4));
    if (blown) {
      res.diverged = true;
      res.diverged_at = static_cast<double>(loop.time());
      break;
    }
  }
  res.metrics = acc.result();
  return res;
}

template <class Scalar, int PN>
ScenarioResult run_asmc(const Scenario& s, io::CsvWriter* csv, StopFn stop) {
  AsmcConfig<Scalar> c = AsmcConfig<Scalar>::from_robot(s.robot.cast<Scalar>(), Scalar(s.C), Scalar(s.mhat_ratio));
  fill_tracking(s, c.tracking);
  c.K << Scalar(s.K[0]), Scalar(s.K[1]);
  c.Gamma = Scalar(s.Gamma);
  c.sigma = Scalar(s.sigma);
  c.dt = Scalar(s.dt);
  c.init = s.init;
  c.seed = s.seed;
  c.tau_max = Scalar(s.tau_max);
  for (int i = 0; i < 4; ++i) c.input_scale[i] = Scalar(s.input_scale[i]);
  return run_loop<Scalar>(s, Asmc<Scalar, PN>(c), csv, stop);
}

template <class Scalar>
ScenarioResult run_scalar(const Scenario& s, io::CsvWriter* csv, StopFn stop) {
  if (s.controller == ControllerKind::FeedbackLinearization) {
    FeedbackLinearizationConfig<Scalar> c = FeedbackLinearizationConfig<Scalar>::from_robot(
        s.robot.cast<Scalar>(), Scalar(s.C), Scalar(s.mhat_ratio));
    fill_tracking(s, c.tracking);
    c.K << Scalar(s.K[0]), Scalar(s.K[1]);
    c.tau_max = Scalar(s.tau_max);
    return run_loop<Scalar>(s, FeedbackLinearization<Scalar>(c), csv, stop);
  }
  switch (s.product_nodes) {
    case 2: return run_asmc<Scalar, 2>(s, csv, stop);
    case 4: return run_asmc<Scalar, 4>(s, csv, stop);
    case 8: return run_asmc<Scalar, 8>(s, csv, stop);
    case 16: return run_asmc<Scalar, 16>(s, csv, stop);
    default: return run_asmc<Scalar, 1>(s, csv, stop);
  }
}

}  // namespace

const char* to_string(TrajectoryKind k) {
  switch (k) {
    case TrajectoryKind::Line: return "line";
    case TrajectoryKind::Circle: return "circle";
    case TrajectoryKind::FigureEight: return "figure8";
  }
  return "?";
}

const char* to_string(ControllerKind k) { return k == ControllerKind::Asmc ? "asmc" : "fl"; }

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> cols = {
      "t",     "x_D",   "y_D",      "x_P",      "y_P",     "x_M",     "y_M",   "theta",  "e1",
      "e2",    "s1",    "s2",       "tau_R",    "tau_L",   "phidot_R", "phidot_L", "gamma_R", "gamma_L",
      "eta",   "fhat1", "fhat2",    "f1",       "f2",      "w_norm",  "status"};
  return cols;
}

std::string validate(const Scenario& s) {
  std::ostringstream e;
  if (!finite(s.duration) || s.duration <= 0) e << "duration must be a positive number of seconds";
  else if (!finite(s.dt) || s.dt <= 0 || s.dt > 0.1) e << "dt must be in (0, 0.1] s";
  else if (std::llround(s.duration / s.dt) < 1) e << "duration is shorter than one control step";
  else if (s.duration / s.dt > 1e10) e << "duration is too long (more than 1e10 steps)";
  else if (!s.robot.valid()) e << "robot parameters must be finite with positive masses, radius and separation";
  else if (!finite(s.C) || s.C <= 0) e << "the look-ahead C must be positive";
  else if (!finite(s.slip_scale) || s.slip_scale < 0) e << "slip scale must be a finite number >= 0";
  else if (!finite(s.mhat_ratio) || s.mhat_ratio <= 0) e << "mhat ratio must be a positive number";
  else if (!finite(s.K[0]) || !finite(s.K[1]) || s.K[0] <= 0 || s.K[1] <= 0) e << "gain K must be positive";
  else if (!finite(s.Lambda[0]) || !finite(s.Lambda[1]) || s.Lambda[0] <= 0 || s.Lambda[1] <= 0)
    e << "lambda must be positive";
  else if (!finite(s.Gamma) || s.Gamma < 0) e << "gamma must be a finite number >= 0";
  else if (!finite(s.sigma) || s.sigma < 0) e << "sigma must be a finite number >= 0";
  else if (std::isnan(s.tau_max) || s.tau_max <= 0) e << "tau-max must be positive";
  else if (s.log_every < 1) e << "log-every must be at least 1";
  else {
    bool pn_ok = false;
    for (int p : kSupportedProductNodes) pn_ok = pn_ok || p == s.product_nodes;
    if (!pn_ok) e << "product nodes must be one of 1, 2, 4, 8, 16";
    for (double v : s.input_scale)
      if (!finite(v) || v <= 0) {
        e << "input scale factors must be positive";
        break;
      }
  }
  return e.str();
}

ScenarioResult run_scenario(const Scenario& s, io::CsvWriter* csv, StopFn stop) {
  return s.scalar == ScalarKind::Float ? run_scalar<float>(s, csv, stop) : run_scalar<double>(s, csv, stop);
}

}  // namespace wmr
