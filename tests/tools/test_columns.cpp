// The column tables of src/wmr/tools/trace_columns.hpp and summary_columns.hpp
// (docs/CSV.md is generated from them) name exactly the columns the tools
// write, and each row's getter fills its own column.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "wmr/tools/batch.hpp"
#include "wmr/io/csv_writer.hpp"
#include "wmr/tools/row_sink.hpp"
#include "wmr/tools/summary_columns.hpp"
#include "wmr/tools/trace_columns.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/scenario.hpp"

using namespace wmr;

TEST_CASE("trace_columns.hpp: the trace table is csv_columns(), in order") {
  std::vector<std::string> documented;
  for (const auto& c : tools::kTraceColumns) documented.emplace_back(c.name);
  CHECK(documented == csv_columns());
}

TEST_CASE("summary_columns.hpp: the summary table is the summary header's columns that are not options, in order") {
  std::set<std::string> option_columns;
  for (const options::Option& o : options::table())
    for (const std::string& c : options::columns(o)) option_columns.insert(c);
  std::vector<std::string> metrics;
  for (const std::string& c : batch::summary_columns())
    if (!option_columns.count(c)) metrics.push_back(c);
  std::vector<std::string> documented;
  for (const auto& c : tools::kSummaryColumns) documented.emplace_back(c.name);
  CHECK(documented == metrics);
}

TEST_CASE("columns: every row has a unit and a description") {
  for (const auto& c : tools::kTraceColumns) {
    INFO(c.name);
    CHECK(c.unit != nullptr);
    CHECK(!std::string(c.unit).empty());
    CHECK(std::string(c.description).size() > 5);
  }
  for (const auto& c : tools::kSummaryColumns) {
    INFO(c.name);
    CHECK(c.unit != nullptr);
    CHECK(!std::string(c.unit).empty());
    CHECK(std::string(c.description).size() > 5);
  }
}

namespace {
// A step record whose every logged number is distinct: a getter that reads the
// wrong field, or a column in the wrong place, shows as a wrong value.
template <class Scalar>
StepRecord<Scalar> distinct_record() {
  StepRecord<Scalar> r;
  r.t = Scalar(1);
  r.ref.p << Scalar(2), Scalar(3);
  r.p_P << Scalar(4), Scalar(5);
  r.x[state::kX] = Scalar(6);
  r.x[state::kY] = Scalar(7);
  r.x[state::kTheta] = Scalar(8);
  r.e << Scalar(9), Scalar(10);
  r.s << Scalar(11), Scalar(12);
  r.control.tau << Scalar(13), Scalar(14);
  r.x[state::kPhidotR] = Scalar(15);
  r.x[state::kPhidotL] = Scalar(16);
  r.x[state::kGammaR] = Scalar(17);
  r.x[state::kGammaL] = Scalar(18);
  r.x[state::kEta] = Scalar(19);
  r.control.fhat << Scalar(20), Scalar(21);
  r.f << Scalar(22), Scalar(23);
  r.weight_norm = Scalar(24);
  r.control.status.flags = 25u | (1u << 30);  // a high bit: the flags are not rounded through a float
  r.tau_wheel << Scalar(26), Scalar(27);
  r.slip_rate << Scalar(28), Scalar(29), Scalar(30);
  r.normal_load << Scalar(31), Scalar(32), Scalar(33);
  r.skid = Scalar(34);
  r.ref.pd << Scalar(3), Scalar(4);  // d = p_D - p_P = (-2, -2): along -14/5, cross 2/5
  return r;
}

template <class Row, class Record>
std::string formatted(const Record& r) {
  Row row;
  row.set(r);
  std::string bytes;
  {
    io::CsvWriter csv(bytes);
    row.write(csv);
  }
  return bytes;
}
}  // namespace

TEMPLATE_TEST_CASE("trace_columns.hpp: every getter takes its own number, in the table's order", "", double, float) {
  const StepRecord<TestType> r = distinct_record<TestType>();
  tools::RowValues<TestType> row;
  row.set(r);
  REQUIRE(tools::RowValues<TestType>::kCount == 36);
  for (std::size_t i = 0; i < 34; ++i) {
    INFO(tools::kTraceColumns[i].name);
    const double want = i == 24 ? double(25u | (1u << 30)) : double(i + 1);
    CHECK(row.v[i] == want);
  }
  CHECK(row.v[34] == Approx(-2.8).epsilon(1e-15));  // e_along: the robot leads (negative lag)
  CHECK(row.v[35] == Approx(0.4).epsilon(1e-15));   // e_cross
  CHECK(formatted<tools::RowValues<TestType>>(r) ==
        "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,1073741849,26,27,28,29,30,31,32,33,34,-2.8,0."
        "4\n");
}

TEST_CASE("trace_columns.hpp: f is empty where eq. (23) does not apply, a NaN load empty, flags a whole number") {
  StepRecord<double> r = distinct_record<double>();
  CHECK(formatted<tools::RowValues<double, false>>(r) ==
        "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,,,24,1073741849,26,27,28,29,30,31,32,33,34,-2.8,0.4\n");
  r.normal_load.setConstant(std::numeric_limits<double>::quiet_NaN());
  r.ref.pd.setZero();  // a target at rest: no direction, no along- or cross-track error
  r.t = 0.1;
  CHECK(formatted<tools::RowValues<double>>(r) ==
        "0.1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,1073741849,26,27,28,29,30,,,,34,,\n");
  // A float run writes the float's shortest form, not the double's of the widened number.
  StepRecord<float> rf = distinct_record<float>();
  rf.t = 0.1f;
  const std::string f = formatted<tools::RowValues<float>>(rf);
  CHECK(f.substr(0, 4) == "0.1,");
}

TEST_CASE("summary_columns.hpp: every getter takes its own number or text, a missing metric empty") {
  Scenario s;
  ScenarioResult r;
  double k = 1;
  for (double* m : {&r.metrics.settle_time,
                    &r.diverged_at,
                    &r.metrics.rms_error,
                    &r.metrics.steady_error,
                    &r.metrics.max_error_after,
                    &r.metrics.max_torque,
                    &r.metrics.max_torque_after,
                    &r.max_wheel_speed,
                    &r.metrics.energy,
                    &r.max_weight_norm,
                    &r.final_weight_norm,
                    &r.max_slip_after_1s,
                    &r.mean_slip_after_1s,
                    &r.max_abs_torque,
                    &r.min_normal_load,
                    &r.max_abs_pitch,
                    &r.metrics.steady_along,
                    &r.metrics.steady_cross,
                    &r.ok_threshold,
                    &r.torque_limit,
                    &r.saturated_time,
                    &r.airborne_time,
                    &r.metrics.torque_variation})
    *m = k++ + 0.5;
  r.steps = 1000;
  r.faults_seen = 1u << 31;
  r.fault_steps = 7;
  r.outcome = Outcome::Lost;
  r.failure = "a, \"quoted\" failure";
  auto row = [&](const tools::SummaryInput& in) {
    std::string bytes;
    {
      io::CsvWriter csv(bytes);
      tools::write_summary_fields(csv, in, 0, tools::kSummaryColumnCount);
      csv.end_row();
    }
    return bytes;
  };
  const std::string motors = tools::to_string(tools::motors_of(s));
  CHECK(row({s, r, 42, "run a", false, ""}) ==
        "42,run a,lost,1.5,2.5,1000,3.5,4.5,5.5,6.5,7.5,8.5,9.5,2147483648,7,10.5,11.5,"
        "12.5,13.5,14.5,15.5,16.5,\"a, \"\"quoted\"\" failure\"," +
            motors + ",17.5,18.5,19.5,20.5,21.5,22.5,23.5\n");
  r.metrics.settle_time = std::numeric_limits<double>::quiet_NaN();  // a Metric: empty
  r.max_weight_norm = std::numeric_limits<double>::quiet_NaN();      // a Real: written
  const std::string refused = row({s, r, 3, "", true, "bad option"});
  CHECK(refused.rfind("3,,refused,,2.5,1000,", 0) == 0);
  CHECK(refused.find(",nan,") != std::string::npos);
  CHECK(refused.find(",bad option,") != std::string::npos);
}

namespace {
/// The rows of a run, kept (log_every 1: every step).
struct KeepRows final : tools::RowSink {
  std::vector<std::array<double, tools::kTraceColumnCount>> rows;
  template <class Row>
  void keep(const Row& r) {
    std::array<double, tools::kTraceColumnCount> a{};
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = r.v[i];
    rows.push_back(a);
  }
  void row(const tools::RowValues<double>& r) override { keep(r); }
  void row(const tools::RowValues<float>& r) override { keep(r); }
  void row(const tools::RowValues<double, false>& r) override { keep(r); }
};
std::size_t trace_index(const char* name) {
  for (std::size_t i = 0; i < tools::kTraceColumnCount; ++i)
    if (std::string(tools::kTraceColumns[i].name) == name) return i;
  FAIL("no trace column " << name);
  return 0;
}
}  // namespace

TEST_CASE(
    "trace_columns.hpp: e_along and e_cross over the steady window average to the summary's steady_along, "
    "steady_cross") {
  for (const TrajectoryKind traj : {TrajectoryKind::Circle, TrajectoryKind::FigureEight}) {
    Scenario s;
    s.trajectory = traj;
    s.duration = 8.0;
    KeepRows sink;
    const Result<ScenarioResult> ran = simulate(s, sink);
    REQUIRE(ran.ok());
    const ScenarioResult& res = ran.value();
    const std::size_t it = trace_index("t"), ia = trace_index("e_along"), ic = trace_index("e_cross");
    const std::size_t ie1 = trace_index("e1"), ie2 = trace_index("e2");
    double along = 0, cross = 0;
    int n = 0;
    for (const auto& row : sink.rows) {
      // |e| = |d|: the two components are d in another frame.
      CHECK(std::hypot(row[ia], row[ic]) == Approx(std::hypot(row[ie1], row[ie2])).epsilon(1e-9).margin(1e-15));
      if (row[it] < s.duration - kSteadyWindow) continue;
      along += std::fabs(row[ia]);
      cross += std::fabs(row[ic]);
      ++n;
    }
    REQUIRE(n > 4000);
    CHECK(along / n == Approx(res.metrics.steady_along).epsilon(1e-12));
    CHECK(cross / n == Approx(res.metrics.steady_cross).epsilon(1e-12));
    CHECK(res.metrics.steady_along > 0);
    CHECK(res.metrics.steady_cross > 0);
  }
}
