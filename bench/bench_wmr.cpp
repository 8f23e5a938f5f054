// wmr_bench: Google Benchmark suite of the core and the CSV path.
//
//   BM_PlantRhs_*      one evaluation of the plant's right-hand side
//   BM_Exogenous[_Shifted]  slips and tau_d at a new time: directly, or from
//                      the cached time by the addition theorems (RK4 mid-point)
//   BM_Rk4_{Ours,Odeint}[_NoSlip|_Linear]   RK4 steps on the same system, our
//                      stepper against Boost.Odeint's runge_kutta4 (same grid);
//                      _OdeintCalls: ours called as Odeint is (last stage at t + dt)
//   BM_Controller_*    one controller step on recorded closed-loop measurements
//   BM_ClosedLoop_*    one closed-loop period (measure, control, true f, RK4)
//   BM_Format_*        one number, std::to_chars against wmr::io::format_*
//   BM_CsvRow          one 25-field row through CsvWriter into an AtomicOutput
//   BM_Scenario_*      a whole wmr_sim run (40 s, 40,000 steps) via run_scenario
//                      (wall clock; counter cpu_ms_all_threads = process CPU)
//   BM_LibmFloor_Asmc1 the libm calls one ASMC step of this design makes
//
// Per-step / per-call times are the counters ("step", "row", "value"; seconds
// per item, printed in ns/us). Before the benchmarks, the integrator peers are
// checked against each other (--wmr_check_only runs only that check).
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "bench_common.hpp"
#include "run_compat.hpp"
#include "wmr/io/csv_writer.hpp"
#include "wmr/tools/scenario.hpp"
#if __has_include("wmr/tools/trace_columns.hpp")
#include "wmr/tools/trace_columns.hpp"
#else
#include "wmr/tools/trace_rows.hpp"  // the report's baseline build (scripts/perf-report.sh): RowValues before the table
#endif

namespace {

using namespace wmr_bench;
using benchmark::Counter;

constexpr double kDt = 0.001;

Counter per_item(double n) { return Counter(n, Counter::kIsIterationInvariantRate | Counter::kInvert); }

// ---- plant -----------------------------------------------------------------

void BM_PlantRhs_SameTime(benchmark::State& st) {  // exogenous cache hit: dynamics only
  SlippingWmr<double> plant = paper_plant<double>();
  State x = State::Zero(), dx;
  x << 0.1, 0.2, 0.3, 4.0, 3.0, 0.0, 0.0, 0.0;
  plant.set_torque(ControlVector<double>(5, 4));
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    plant(x, dx, 7.25);
    benchmark::DoNotOptimize(dx);
  }
  st.counters["value"] = per_item(1);
}
BENCHMARK(BM_PlantRhs_SameTime);

void BM_PlantRhs_NewTime(benchmark::State& st) {  // slips and tau_d evaluated every call
  SlippingWmr<double> plant = paper_plant<double>();
  State x = State::Zero(), dx;
  x << 0.1, 0.2, 0.3, 4.0, 3.0, 0.0, 0.0, 0.0;
  plant.set_torque(ControlVector<double>(5, 4));
  double t = 7.0;
  for (auto _ : st) {
    t += 0.0005;
    plant(x, dx, t);
    benchmark::DoNotOptimize(dx);
  }
  st.counters["value"] = per_item(1);
}
BENCHMARK(BM_PlantRhs_NewTime);

void BM_Exogenous(benchmark::State& st) {  // slip profile (6 sin/cos + 2 tanh) + tau_d
  SlippingWmr<double> plant = paper_plant<double>();
  double t = 7.0;
  for (auto _ : st) {
    t += 0.0005;
    benchmark::DoNotOptimize(plant.exogenous(t));
  }
  st.counters["value"] = per_item(1);
}
BENCHMARK(BM_Exogenous);

void BM_Exogenous_Shifted(benchmark::State& st) {  // t + dt/2 from the cached t: addition theorems
  SlippingWmr<double> plant = stepped_plant(true, true, kDt);
  double t = 7.0;
  for (auto _ : st) {
    t += 0.0005;  // t == cached t + dt/2 every call
    benchmark::DoNotOptimize(plant.exogenous(t));
  }
  st.counters["value"] = per_item(1);
}
BENCHMARK(BM_Exogenous_Shifted);

// ---- RK4: ours against Boost.Odeint -------------------------------------------

State initial_state() {
  State x = State::Zero();
  x << 0.1, -0.2, 0.3, 2.0, 1.5, 0.0, 0.0, 0.0;
  return x;
}

// Stepper: 0 ours as ClosedLoop calls it (last stage at (k+1) dt), 1 Odeint,
// 2 ours called like Odeint (last stage at t + dt: the same evaluations).
template <int Stepper>
void rk4_plant(benchmark::State& st, bool slip) {
  const std::int64_t n = st.range(0);
  SlippingWmr<double> plant = stepped_plant(slip, slip, kDt);
  Rk4<State> ours;
  OdeintRk4 peer;
  for (auto _ : st) {
    State x = initial_state();
    if constexpr (Stepper == 1)
      run_odeint(plant, peer, x, 0, n, kDt);
    else
      run_ours(plant, ours, x, 0, n, kDt, Stepper == 0);
    benchmark::DoNotOptimize(x);
  }
  st.counters["step"] = per_item(static_cast<double>(n));
}
void BM_Rk4_Ours(benchmark::State& st) { rk4_plant<0>(st, true); }
void BM_Rk4_Odeint(benchmark::State& st) { rk4_plant<1>(st, true); }
void BM_Rk4_Ours_OdeintCalls(benchmark::State& st) { rk4_plant<2>(st, true); }
void BM_Rk4_Ours_NoSlip(benchmark::State& st) { rk4_plant<0>(st, false); }
void BM_Rk4_Odeint_NoSlip(benchmark::State& st) { rk4_plant<1>(st, false); }
BENCHMARK(BM_Rk4_Ours)->Arg(1000);
BENCHMARK(BM_Rk4_Odeint)->Arg(1000);
BENCHMARK(BM_Rk4_Ours_OdeintCalls)->Arg(1000);
BENCHMARK(BM_Rk4_Ours_NoSlip)->Arg(1000);
BENCHMARK(BM_Rk4_Odeint_NoSlip)->Arg(1000);

template <bool Odeint>
void rk4_linear(benchmark::State& st) {
  const std::int64_t n = st.range(0);
  LinearSystem sys;
  Rk4<State> ours;
  OdeintRk4 peer;
  for (auto _ : st) {
    State x = initial_state();
    for (std::int64_t k = 0; k < n; ++k) {
      if constexpr (Odeint)
        peer.do_step(std::ref(sys), x, static_cast<double>(k) * kDt, kDt);
      else
        ours.do_step(sys, x, static_cast<double>(k) * kDt, kDt);
    }
    benchmark::DoNotOptimize(x);
  }
  st.counters["step"] = per_item(static_cast<double>(n));
}
void BM_Rk4_Ours_Linear(benchmark::State& st) { rk4_linear<false>(st); }
void BM_Rk4_Odeint_Linear(benchmark::State& st) { rk4_linear<true>(st); }
BENCHMARK(BM_Rk4_Ours_Linear)->Arg(1000);
BENCHMARK(BM_Rk4_Odeint_Linear)->Arg(1000);

// ---- controllers on recorded measurements ----------------------------------------

template <class Scalar>
struct Recording {
  std::vector<Measurement<Scalar>> m;
  std::vector<TrajectoryPoint<Scalar>> ref;
};

/// Measurements and references of the first n steps of the closed loop.
template <class Scalar, int PN>
Recording<Scalar> record(std::int64_t n, const Trajectory<Scalar>& traj) {
  auto loop = asmc_loop<Scalar, PN>(traj);
  Recording<Scalar> r;
  for (std::int64_t k = 0; k < n; ++k) {
    r.m.push_back(loop_measurement(loop));
    r.ref.push_back(traj(loop.time()));
    loop.step();
  }
  return r;
}

template <class Controller, class Scalar>
void controller_steps(benchmark::State& st, const Controller& pristine, const Recording<Scalar>& rec) {
  ControlOutput<Scalar> out;
  const std::size_t n = rec.m.size();
  for (auto _ : st) {
    Controller c = pristine;
    for (std::size_t k = 0; k < n; ++k) c.step(rec.m[k], rec.ref[k], out);
    benchmark::DoNotOptimize(out);
  }
  st.counters["step"] = per_item(static_cast<double>(n));
}

template <class Scalar, int PN>
void BM_Controller_Asmc(benchmark::State& st) {
  static const Recording<Scalar> rec = record<Scalar, PN>(2000, Trajectory<Scalar>::circle());
  controller_steps(st, Asmc<Scalar, PN>(paper_asmc<Scalar>()), rec);
}
// Scaling in the number of wavelets: 1, 2, 4, 8, 16 product nodes.
BENCHMARK(BM_Controller_Asmc<double, 1>);
BENCHMARK(BM_Controller_Asmc<double, 2>);
BENCHMARK(BM_Controller_Asmc<double, 4>);
BENCHMARK(BM_Controller_Asmc<double, 8>);
BENCHMARK(BM_Controller_Asmc<double, 16>);
BENCHMARK(BM_Controller_Asmc<float, 1>);

void BM_Controller_Fl(benchmark::State& st) {
  static const Recording<double> rec = record<double, 1>(2000, Trajectory<double>::circle());
  controller_steps(st, FeedbackLinearization<double>(paper_fl<double>()), rec);
}
BENCHMARK(BM_Controller_Fl);

void BM_Srwnn_ForwardGradient(benchmark::State& st) {
  Srwnn<double, 4, 1> net;
  SplitMix64 rng(1);
  net.initialise(WeightInit::Paper, rng);
  Srwnn<double, 4, 1>::InputVector x(0.4, -0.3, 0.2, 0.1);
  Srwnn<double, 4, 1>::WeightVector g;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(net.forward(x));
    net.gradient(g);
    benchmark::DoNotOptimize(g);
  }
  st.counters["value"] = per_item(1);
}
BENCHMARK(BM_Srwnn_ForwardGradient);

// ---- the closed loop ---------------------------------------------------------------

template <class Loop>
void loop_steps(benchmark::State& st, const Loop& pristine, bool log_true_f) {
  const std::int64_t n = st.range(0);
  for (auto _ : st) {
    Loop loop = pristine;
    loop.set_log_true_f(log_true_f);
    for (std::int64_t k = 0; k < n; ++k) benchmark::DoNotOptimize(loop.step().control.tau);
  }
  st.counters["step"] = per_item(static_cast<double>(n));
}

void BM_ClosedLoop_Asmc1(benchmark::State& st) { loop_steps(st, asmc_loop<double, 1>(), true); }
void BM_ClosedLoop_Asmc1_NoTrueF(benchmark::State& st) { loop_steps(st, asmc_loop<double, 1>(), false); }
void BM_ClosedLoop_Asmc1_Float(benchmark::State& st) { loop_steps(st, asmc_loop<float, 1>(), true); }
void BM_ClosedLoop_Asmc4_Figure8(benchmark::State& st) {
  loop_steps(st, asmc_loop<double, 4>(Trajectory<double>::figure_eight()), true);
}
template <int PN>
void BM_ClosedLoop_AsmcN(benchmark::State& st) {
  loop_steps(st, asmc_loop<double, PN>(), true);
}
void BM_ClosedLoop_Asmc16(benchmark::State& st) { loop_steps(st, asmc_loop<double, 16>(), true); }
void BM_ClosedLoop_Fl(benchmark::State& st) { loop_steps(st, fl_loop<double>(), true); }
BENCHMARK(BM_ClosedLoop_Asmc1)->Arg(40000);
BENCHMARK(BM_ClosedLoop_Asmc1_NoTrueF)->Arg(40000);
BENCHMARK(BM_ClosedLoop_Asmc1_Float)->Arg(40000);
BENCHMARK(BM_ClosedLoop_Asmc4_Figure8)->Arg(40000);
BENCHMARK(BM_ClosedLoop_Asmc16)->Arg(40000);
BENCHMARK(BM_ClosedLoop_AsmcN<2>)->Arg(40000);
BENCHMARK(BM_ClosedLoop_AsmcN<4>)->Arg(40000);
BENCHMARK(BM_ClosedLoop_AsmcN<8>)->Arg(40000);
BENCHMARK(BM_ClosedLoop_Fl)->Arg(40000);

// ---- the libm floor ------------------------------------------------------------------------

/// The libm work of one ASMC (N_v = 1) closed-loop step of this design, on
/// the same kind of arguments: sin/cos of the 4 distinct headings (state x_k
/// and RK4 stages 2-4; the code does 5: the controller recomputes x_k's), of
/// the circle reference, 6 sin/cos pairs and 2 tanh for the slips at the one
/// new time t_{k+1} (t_k is cached from the last step, t_k + dt/2 comes from it
/// by the addition theorems, tau_d shares the slip's 0.5 t and 0.4 t), and
/// 2 networks x 4 wavelets exp.
void BM_LibmFloor_Asmc1(benchmark::State& st) {
  const std::int64_t n = st.range(0);
  const double w[6] = {0.5, 1.5, 0.4, 1.2, 0.3, 0.8};
  double acc = 0;
  for (auto _ : st) {
    for (std::int64_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * kDt, t1 = static_cast<double>(k + 1) * kDt;
      const double theta = 0.25 * t + 1.2;
      for (int s = 0; s < 4; ++s) {
        benchmark::DoNotOptimize(theta);
        acc += std::sin(theta + 1e-6 * s) + std::cos(theta + 1e-6 * s);
      }
      acc += std::sin(0.25 * t) + std::cos(0.25 * t);
      for (double wi : w) acc += std::sin(wi * t1) + std::cos(wi * t1);
      acc += std::tanh((t1 - 5.0) * 2.0) - std::tanh((t1 - 15.0) * 2.0);
      for (int i = 0; i < 8; ++i) {
        const double z = 0.3 + 1e-3 * i + 1e-6 * static_cast<double>(k);
        acc += std::exp(-0.5 * z * z);
      }
    }
  }
  benchmark::DoNotOptimize(acc);
  st.counters["step"] = per_item(static_cast<double>(n));
}
BENCHMARK(BM_LibmFloor_Asmc1)->Arg(40000);

// ---- number formatting and CSV rows ---------------------------------------------------

/// The 24 numeric CSV fields of the first n steps of the circle run.
template <class Scalar>
std::vector<Scalar> csv_values(std::int64_t n) {
  auto loop = asmc_loop<Scalar, 1>();
  std::vector<Scalar> v;
  for (std::int64_t k = 0; k < n; ++k) {
    const StepRecord<Scalar>& r = loop.step();
    tools::RowValues<Scalar> row;  // the trace CSV's row (src/wmr/tools/trace_columns.hpp)
    row.set(r);
    v.insert(v.end(), std::begin(row.v), std::end(row.v));
  }
  return v;
}

template <class Scalar, bool Ours>
void BM_Format(benchmark::State& st) {
  static const std::vector<Scalar> values = csv_values<Scalar>(2000);
  char buf[64];
  std::size_t total = 0;
  for (auto _ : st) {
    for (Scalar v : values) {
      if constexpr (Ours) {
        if constexpr (std::is_same_v<Scalar, double>)
          total += wmr::io::format_double(buf, sizeof buf, v);
        else
          total += wmr::io::format_float(buf, sizeof buf, v);
      } else {
        total += static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, v).ptr - buf);
      }
      benchmark::DoNotOptimize(buf);
    }
  }
  benchmark::DoNotOptimize(total);
  st.counters["value"] = per_item(static_cast<double>(values.size()));
}
void BM_Format_StdToChars_Double(benchmark::State& st) { BM_Format<double, false>(st); }
void BM_Format_Ours_Double(benchmark::State& st) { BM_Format<double, true>(st); }
void BM_Format_StdToChars_Float(benchmark::State& st) { BM_Format<float, false>(st); }
void BM_Format_Ours_Float(benchmark::State& st) { BM_Format<float, true>(st); }
BENCHMARK(BM_Format_StdToChars_Double);
BENCHMARK(BM_Format_Ours_Double);
BENCHMARK(BM_Format_StdToChars_Float);
BENCHMARK(BM_Format_Ours_Float);

std::string temp_target(const char* name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/" + name + "." + std::to_string(::getpid()) + ".csv";
}

void BM_CsvRow(benchmark::State& st) {  // 24 doubles + the status integer, like run_loop
  static const std::vector<double> values = csv_values<double>(2000);
  const std::size_t rows = values.size() / 24;
  wmr::io::AtomicOutput out;
  if (const wmr::Error err = out.open(temp_target("wmr_bench_row"))) {
    st.SkipWithError(err.message().c_str());
    return;
  }
  {
    wmr::io::CsvWriter csv(out);
    for (auto _ : st) {
      for (std::size_t r = 0; r < rows; ++r) {
        for (int i = 0; i < 24; ++i) csv.field(values[r * 24 + static_cast<std::size_t>(i)]);
        csv.field(0LL);
        csv.end_row();
      }
    }
  }
  out.abort();  // never commit: no fsync, no file left
  st.counters["row"] = per_item(static_cast<double>(rows));
}
BENCHMARK(BM_CsvRow);

// ---- whole runs (what wmr_sim does, minus URDF loading and the final fsync) -------------

/// CPU time of the whole process (every thread: run_scenario may format the
/// CSV on a helper thread), in seconds.
double process_cpu_seconds() {
  rusage ru{};
  ::getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

void scenario(benchmark::State& st, wmr::Scenario s, bool with_csv) {
  const double cpu0 = process_cpu_seconds();
  for (auto _ : st) {
    wmr::ScenarioResult res;
    if (with_csv) {
      wmr::io::AtomicOutput out;
      if (const wmr::Error err = out.open(temp_target("wmr_bench_run"))) {
        st.SkipWithError(err.message().c_str());
        return;
      }
      {
        wmr::io::CsvWriter csv(out);
        res = wmr_bench::run_scenario_of(s, &csv);
        csv.flush();
      }
      out.abort();
    } else {
      res = wmr_bench::run_scenario_of(s, static_cast<wmr::io::CsvWriter*>(nullptr));
    }
    benchmark::DoNotOptimize(res);
  }
  st.counters["step"] = per_item(s.duration / s.dt);
  // Process CPU per run (ms), all threads; the time columns are wall clock.
  st.counters["cpu_ms_all_threads"] = 1e3 * (process_cpu_seconds() - cpu0) / static_cast<double>(st.iterations());
}

wmr::Scenario circle() { return wmr::Scenario{}; }
void BM_Scenario_Circle_Csv(benchmark::State& st) { scenario(st, circle(), true); }
void BM_Scenario_Circle_NoCsv(benchmark::State& st) { scenario(st, circle(), false); }
void BM_Scenario_Circle_Float_Csv(benchmark::State& st) {
  wmr::Scenario s = circle();
  s.scalar = wmr::ScalarKind::Float;
  scenario(st, s, true);
}
void BM_Scenario_Figure8_Pn4_Csv(benchmark::State& st) {
  wmr::Scenario s = circle();
  s.trajectory = wmr::TrajectoryKind::FigureEight;
  s.product_nodes = 4;
  scenario(st, s, true);
}
// Cost per simulated second must not grow with the duration (no drift, no growing state).
void BM_Scenario_Circle_NoCsv_Seconds(benchmark::State& st) {
  wmr::Scenario s = circle();
  s.duration = static_cast<double>(st.range(0));
  scenario(st, s, false);
  st.counters["per_sim_second"] = per_item(static_cast<double>(st.range(0)));
}
BENCHMARK(BM_Scenario_Circle_NoCsv_Seconds)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Scenario_Circle_Csv)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Scenario_Circle_NoCsv)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Scenario_Circle_Float_Csv)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Scenario_Figure8_Pn4_Csv)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---- check of the integrator peers ---------------------------------------------------------

/// 40,000 open-loop steps with both steppers from the same state, as timed
/// above: they differ only by the association of the final weighted sum
/// (odeint: x + dt/6 k1 + dt/3 k2 + ...; ours: x + dt/6 (k1 + 2 (k2 + k3) + k4))
/// and by the last stage's time where (k+1) dt and k dt + dt differ in the last
/// bit, so they agree to round-off. Returns false (and says why) if they do not.
bool check_peers() {
  SlippingWmr<double> p1 = stepped_plant(true, true, kDt), p2 = stepped_plant(true, true, kDt);
  Rk4<State> ours;
  OdeintRk4 peer;
  State a = initial_state(), b = initial_state();
  State one_a = a, one_b = b;
  run_ours(p1, ours, one_a, 0, 1, kDt);
  run_odeint(p2, peer, one_b, 0, 1, kDt);
  const double one_step = (one_a - one_b).cwiseAbs().maxCoeff();
  run_ours(p1, ours, a, 0, 40000, kDt);
  run_odeint(p2, peer, b, 0, 40000, kDt);
  const double diff = (a - b).cwiseAbs().maxCoeff(), scale = a.cwiseAbs().maxCoeff();
  std::printf(
      "peer check: one step max |ours - odeint| = %.3g; after 40000 steps max |ours - odeint| = %.3g "
      "(max |x| = %.4g, relative %.3g)\n",
      one_step, diff, scale, diff / scale);
  return a.allFinite() && b.allFinite() && one_step <= 1e-14 && diff <= 1e-9 * scale;
}

}  // namespace

int main(int argc, char** argv) {
  bool check_only = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--wmr_check_only") == 0)
      check_only = true;
    else
      args.push_back(argv[i]);
  }
  if (!check_peers()) {
    std::fprintf(stderr, "wmr_bench: our RK4 and Boost.Odeint's disagree beyond round-off\n");
    return 1;
  }
  if (check_only) return 0;
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
