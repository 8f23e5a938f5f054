// wmr_probe: a fixed amount of work for callgrind / perf / time.
//   wmr_probe CASE STEPS
// runs STEPS steps of CASE and prints a checksum. Instructions per step are
// (I(n2) - I(n1)) / (n2 - n1) from two runs, so start-up cancels out
// (scripts/perf-report.sh does this).
// Cases: asmc1 asmc1-notruef asmc1-float asmc4-figure8 asmc16 fl  (closed loop, circle
// unless named), asmc1-paper-law (the paper's law alone, true f not computed: no
// supervisor, traction control compiled out), rk4-ours rk4-odeint (open-loop plant steps), csv-circle (run_scenario
// with CSV rows, STEPS = steps of the run; the file is discarded, never fsync'ed),
// csv-circle-float (the same in float), shift-chains (no simulation: for double and float,
// how often RK4's last stage t_{k+1} = (k+1) dt is reached by a second stage shift from the
// mid-point t_k + dt/2 instead of a direct evaluation, as SlippingSimulator steps; prints
// "scalar fraction-chained longest-run direct-evaluations steps").
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_common.hpp"
#include "run_compat.hpp"
#include "wmr/io/csv_writer.hpp"
#include "wmr/tools/scenario.hpp"

namespace {

using namespace wmr_bench;

template <class Loop>
double run_loop(Loop loop, long n, bool true_f = true) {
  loop.set_log_true_f(true_f);
  double sum = 0;
  for (long k = 0; k < n; ++k) {
    const auto& r = loop.step();
    sum += static_cast<double>(r.control.tau[0]) + static_cast<double>(r.f[0]);
  }
  return sum + static_cast<double>(loop.state()[0]);
}

double run_rk4(bool odeint, long n) {
  SlippingWmr<double> plant = stepped_plant(true, true, 0.001);
  State x = State::Zero();
  x << 0.1, -0.2, 0.3, 2.0, 1.5, 0.0, 0.0, 0.0;
  if (odeint) {
    OdeintRk4 rk;
    run_odeint(plant, rk, x, 0, n, 0.001);
  } else {
    Rk4<State> rk;
    run_ours(plant, rk, x, 0, n, 0.001);
  }
  return x.sum();
}

double run_csv(long n, wmr::ScalarKind scalar = wmr::ScalarKind::Double) {
  wmr::Scenario s;
  s.scalar = scalar;
  s.duration = static_cast<double>(n) * s.dt;
  const std::string target = "/tmp/wmr_probe." + std::to_string(::getpid()) + ".csv";
  wmr::io::AtomicOutput out;
  if (const wmr::Error err = out.open(target)) {
    std::fprintf(stderr, "wmr_probe: %s\n", err.message().c_str());
    std::exit(2);
  }
  wmr::ScenarioResult res;
  {
    wmr::io::CsvWriter csv(out);
    res = wmr_bench::run_scenario_of(s, &csv);  // a run the tools cannot make: an exception ends the probe
    csv.flush();
  }
  out.abort();
  return res.metrics.rms_error + static_cast<double>(res.steps);
}

template <class Scalar>
[[gnu::noinline]] void shift_chains(const char* name, long n) {  // out of line: main's other cases stay as they were
  const Scalar dt = Scalar(0.001), h = dt / Scalar(2);           // SlippingSimulator: stage shift dt/2
  long chained = 0, direct = 0, run = 0, longest = 0;
  for (long k = 0; k < n; ++k) {
    const Scalar t = Scalar(k) * dt, mid = t + h, next = Scalar(k + 1) * dt;
    if (next == mid + h) {  // SlippingWmr::refresh: t == cache_t_ + h, cache_t_ = the mid-point
      ++chained;
      longest = std::max(longest, ++run);
    } else {
      ++direct;
      run = 0;
    }
  }
  std::printf("%s %.4f %ld %ld %ld\n", name, static_cast<double>(chained) / static_cast<double>(n), longest, direct, n);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: wmr_probe CASE STEPS\n");
    return 2;
  }
  const std::string c = argv[1];
  const long n = std::atol(argv[2]);
  double r = 0;
  if (c == "asmc1")
    r = run_loop(asmc_loop<double, 1>(), n);
  else if (c == "asmc1-notruef")
    r = run_loop(asmc_loop<double, 1>(), n, false);
  else if (c == "asmc1-paper-law")
    r = run_loop(asmc_paper_law_loop<double>(), n, false);
  else if (c == "asmc1-float")
    r = run_loop(asmc_loop<float, 1>(), n);
  else if (c == "asmc4-figure8")
    r = run_loop(asmc_loop<double, 4>(Trajectory<double>::figure_eight()), n);
  else if (c == "asmc16")
    r = run_loop(asmc_loop<double, 16>(), n);
  else if (c == "fl")
    r = run_loop(fl_loop<double>(), n);
  else if (c == "rk4-ours")
    r = run_rk4(false, n);
  else if (c == "rk4-odeint")
    r = run_rk4(true, n);
  else if (c == "csv-circle")
    r = run_csv(n);
  else if (c == "csv-circle-float")
    r = run_csv(n, wmr::ScalarKind::Float);
  else if (c == "shift-chains") {
    shift_chains<double>("double", n);
    shift_chains<float>("float", n);
    return 0;
  } else {
    std::fprintf(stderr, "wmr_probe: unknown case '%s'\n", c.c_str());
    return 2;
  }
  std::printf("%s %ld %.17g\n", c.c_str(), n, r);
  return 0;
}
