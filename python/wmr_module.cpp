// The Python module `wmr` (pybind11): run a scenario as wmr_sim does and get
// its CSV columns as numpy arrays; step the ASMC and the slipping plant from
// Python; load a URDF. The options, their checks and their error messages are
// the option table's (src/wmr/tools/options.hpp), as for the command line.

#include <pybind11/eigen.h>
#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "wmr/asmc.hpp"
#include "wmr/paper.hpp"
#include "wmr/simulator.hpp"
#include "result_py.hpp"
#include "wmr/tools/prepare.hpp"
#include "wmr/tools/registry.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/path_file.hpp"
#include "wmr/tools/row_sink.hpp"
#include "wmr/tools/scenario.hpp"
#include "wmr/tools/sim_cli.hpp"
#include "wmr/tools/summary_columns.hpp"
#include "wmr/tools/trace_columns.hpp"
#include "wmr/version.hpp"

namespace py = pybind11;

namespace {

/// wmr.run() refuses a run whose arrays would take more than this.
constexpr double kMaxArrayBytes = 2.0 * 1024 * 1024 * 1024;  // 2 GiB

[[noreturn]] void fail(const std::string& msg) { throw py::value_error(wmr::printable(msg)); }

std::string flag_of(const std::string& key) {
  std::string n = key;
  for (char& c : n)
    if (c == '_') c = '-';
  return n;
}

/// One component of a value as the command line would give it: a text, a
/// whole number in decimal, a real number in its shortest round-trip form.
std::string component(const std::string& flag, py::handle h) {
  if (py::isinstance<py::str>(h)) return h.cast<std::string>();
  if (PyBool_Check(h.ptr())) fail("--" + flag + ": expects a number or a name, got " + std::string(py::repr(h)));
  if (PyIndex_Check(h.ptr())) return py::str(py::reinterpret_steal<py::object>(PyNumber_Index(h.ptr())));
  if (PyFloat_Check(h.ptr()) || PyObject_HasAttrString(h.ptr(), "__float__"))
    return wmr::options::number_text(py::cast<double>(py::float_(py::reinterpret_borrow<py::object>(h))));
  fail("--" + flag + ": expects a number or a name, got " + std::string(py::repr(h)));
}

/// A keyword's value as the command line's arguments: a tuple or list gives
/// one argument per element; a text of a numeric option may hold several
/// ("6 12"), like a shell word split.
std::vector<std::string> components(const wmr::options::Option& o, py::handle v) {
  std::vector<std::string> out;
  if ((py::isinstance<py::tuple>(v) || py::isinstance<py::list>(v) ||
       (py::isinstance<py::array>(v) && py::reinterpret_borrow<py::array>(v).ndim() == 1))) {
    for (py::handle e : py::reinterpret_borrow<py::iterable>(v)) out.push_back(component(o.name, e));
    return out;
  }
  std::string one = component(o.name, v);
  const bool numeric =
      o.kind == wmr::options::Kind::Real || o.kind == wmr::options::Kind::Count || o.kind == wmr::options::Kind::Seed;
  if (numeric && py::isinstance<py::str>(v) && one.find(' ') != std::string::npos) {
    std::size_t i = 0;
    while (i < one.size()) {
      const std::size_t j = one.find(' ', i);
      const std::size_t end = j == std::string::npos ? one.size() : j;
      if (end > i) out.push_back(one.substr(i, end - i));
      i = end + 1;
    }
    return out;
  }
  out.push_back(one);
  return out;
}

/// The parameters of a robot dict (wmr.load_urdf's keys), unchecked.
wmr::RobotParameters<double> robot_of(const py::dict& d) {
  wmr::RobotParameters<double> p = wmr::RobotParameters<double>::table1();
  double* const fields[] = {&p.m_G, &p.I_G, &p.a, &p.m_W, &p.I_W, &p.I_D, &p.b, &p.r};
  const char* const names[] = {"m_G", "I_G", "a", "m_W", "I_W", "I_D", "b", "r"};
  for (int i = 0; i < 8; ++i) {
    if (!d.contains(names[i])) fail(std::string("robot: no '") + names[i] + "' in the parameters");
    *fields[i] = py::cast<double>(d[names[i]]);
  }
  if (d.contains("caster_front")) p.caster_front = py::cast<double>(d["caster_front"]);  // optional: Table 1's
  if (d.contains("caster_back")) p.caster_back = py::cast<double>(d["caster_back"]);
  if (d.contains("wheel_x")) {  // optional: a skid-steer robot's layout (one side's wheels ahead of M, m)
    const std::vector<double> x = py::cast<std::vector<double>>(d["wheel_x"]);
    if (x.empty() || x.size() > static_cast<std::size_t>(wmr::RobotParameters<double>::kMaxWheelsPerSide))
      fail("robot: 'wheel_x' holds 1 to 4 positions, one per wheel of a side");
    p.wheels_per_side = static_cast<int>(x.size());
    for (std::size_t j = 0; j < x.size(); ++j) p.wheel_x[j] = x[j];
  }
  if (d.contains("icr_factor")) p.icr_factor = py::cast<double>(d["icr_factor"]);
  return p;  // checked by the front end (tools::load_robot with FrontEnd::robot)
}

py::dict robot_dict(const wmr::RobotParameters<double>& p) {
  py::dict d;
  d["m_G"] = p.m_G;
  d["I_G"] = p.I_G;
  d["a"] = p.a;
  d["m_W"] = p.m_W;
  d["I_W"] = p.I_W;
  d["I_D"] = p.I_D;
  d["b"] = p.b;
  d["r"] = p.r;
  d["caster_front"] = p.caster_front;
  d["caster_back"] = p.caster_back;
  d["wheel_x"] = std::vector<double>(p.wheel_x.begin(), p.wheel_x.begin() + p.wheels_per_side);
  d["icr_factor"] = p.icr_factor;
  return d;
}

// ---- wmr.run ---------------------------------------------------------------

/// The rows of a run straight into numpy arrays: one array per trace column
/// (trace_columns.hpp), allocated once for the rows the run can log; the
/// fault flags an int64 array, every other column one in the run's scalar.
template <class S>
class ColumnSink final : public wmr::tools::RowSink {
 public:
  using Table = wmr::tools::TraceTable<S>;
  static constexpr std::size_t kCount = Table::kCount;

  /// The bytes of one row's arrays.
  static constexpr std::size_t row_bytes() noexcept {
    std::size_t n = 0;
    for (const auto& c : Table::kColumns)
      n += c.cell == wmr::tools::TraceCell::Flags ? sizeof(std::int64_t) : sizeof(S);
    return n;
  }

  explicit ColumnSink(std::size_t rows) : cap_(rows) {
    const auto n = static_cast<py::ssize_t>(rows);
    for (std::size_t i = 0; i < kCount; ++i) {
      if (Table::kColumns[i].cell == wmr::tools::TraceCell::Flags) {
        py::array_t<std::int64_t> a(n);
        int_[i] = a.mutable_data();
        arrays_.push_back(std::move(a));
      } else {
        py::array_t<S> a(n);
        real_[i] = a.mutable_data();
        arrays_.push_back(std::move(a));
      }
    }
  }
  void row(const wmr::tools::RowValues<double>& r) override { put(r); }
  void row(const wmr::tools::RowValues<float>& r) override { put(r); }
  void row(const wmr::tools::RowValues<double, false>& r) override { put(r); }

  /// The columns in the table's order, cut to the rows written.
  py::dict columns() {
    py::dict d;
    for (std::size_t i = 0; i < kCount; ++i) {
      if (n_ < cap_) arrays_[i].resize({static_cast<py::ssize_t>(n_)}, false);
      d[Table::kColumns[i].name] = arrays_[i];
    }
    return d;
  }

 private:
  template <class R, bool kTrueF>
  void put(const wmr::tools::RowValues<R, kTrueF>& r) noexcept {
    if constexpr (std::is_same_v<R, S>) {
      if (n_ >= cap_) return;  // cannot happen: cap_ counts every logged step
      for (std::size_t i = 0; i < kCount; ++i) {
        switch (Table::kColumns[i].cell) {
          case wmr::tools::TraceCell::Flags: int_[i][n_] = static_cast<std::int64_t>(r.v[i]); break;
          case wmr::tools::TraceCell::TrueF:  // f: n/a (empty in the CSV) where eq. (23) does not apply
            real_[i][n_] = kTrueF ? static_cast<S>(r.v[i]) : std::numeric_limits<S>::quiet_NaN();
            break;
          case wmr::tools::TraceCell::Real:
          case wmr::tools::TraceCell::EmptyIfNaN: real_[i][n_] = static_cast<S>(r.v[i]); break;  // NaN: empty
        }
      }
      ++n_;
    }
  }

  std::size_t cap_, n_ = 0;
  std::vector<py::array> arrays_;
  S* real_[kCount]{};
  std::int64_t* int_[kCount]{};
};

/// Polled every step with the GIL released: every 4096 steps, Ctrl-C. The
/// flag is per thread, as Python's pending exception is: one global flag let a
/// run on another thread clear it, and the interrupted run returned with an
/// exception set (SystemError; issue 26 E).
thread_local bool g_signal_seen = false;
bool check_signals() {
  static thread_local unsigned k = 0;
  if ((++k & 4095u) != 0) return false;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    g_signal_seen = true;
    return true;
  }
  return false;
}

std::string gib(double bytes) {  // locale-free (Python may have called setlocale)
  char b[64];
  const std::to_chars_result r =
      std::to_chars(b, b + sizeof b, bytes / (1024.0 * 1024 * 1024), std::chars_format::general, 3);
  return std::string(b, r.ptr) + " GiB";
}

template <class S>
py::dict run_and_collect(const wmr::Scenario& s, std::size_t rows, wmr::ScenarioResult& res) {
  ColumnSink<S> sink(rows);
  g_signal_seen = false;
  bool ok = false;
  std::string why;
  {
    py::gil_scoped_release release;
    wmr::Result<wmr::ScenarioResult> ran = wmr::simulate(s, sink, &check_signals);
    ok = ran.ok();
    if (ok)
      res = std::move(ran).value();
    else
      why = ran.error().message();
  }
  if (g_signal_seen && PyErr_Occurred()) throw py::error_already_set();
  if (!ok) fail(why);
  return sink.columns();
}

using OptionItems = std::vector<std::pair<std::string, py::object>>;

/// An address in this module's code: the front end finds the default robot
/// (Table 1's data/wmr.urdf) beside the shared object that holds it
/// (tools::default_robot_file_for), as an app's beside its executable.
const void* module_code() {
  static const char here = 0;
  return &here;
}

/// traj as data (issue 24): an (N, 2) array of x, y waypoints, an (N, 3) array
/// of t, x, y samples, or a dict of columns named t, x, y, heading, speed (1-D arrays or
/// lists of one length; a NaN speed or heading: none at that waypoint). Written as the
/// CSV text a path file holds and read by the same reader, so every rule of a
/// path file holds (tools::register_path_text); a refusal names the row.
py::object traj_of_data(py::handle v) {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  auto as_column = [](py::handle c, const std::string& what) {
    const py::array_t<double, py::array::c_style | py::array::forcecast> a =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(c);
    if (!a || a.ndim() != 1) fail("traj: " + what + " must be a 1-D array of numbers");
    return std::vector<double>(a.data(), a.data() + a.size());
  };
  if (py::isinstance<py::dict>(v)) {
    for (const char* n : {"t", "x", "y", "heading", "speed"}) {
      const py::dict d = py::reinterpret_borrow<py::dict>(v);
      if (!d.contains(n)) continue;
      names.push_back(n);
      cols.push_back(as_column(d[n], std::string("traj['") + n + "']"));
    }
    for (auto kv : py::reinterpret_borrow<py::dict>(v)) {
      const std::string k = py::str(kv.first);
      if (k != "t" && k != "x" && k != "y" && k != "heading" && k != "speed")
        fail("traj: unknown column '" + k + "' (t, x, y, heading, speed)");
    }
  } else {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
    if (!a || a.ndim() != 2 || (a.shape(1) != 2 && a.shape(1) != 3))
      fail("traj: an array must be N x 2 (x, y waypoints) or N x 3 (t, x, y samples)");
    names = a.shape(1) == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"t", "x", "y"};
    cols.assign(names.size(), {});
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
      for (py::ssize_t j = 0; j < a.shape(1); ++j) cols[static_cast<std::size_t>(j)].push_back(a.at(i, j));
  }
  if (cols.empty()) fail("traj: a dict needs the columns x and y (and t for samples in time)");
  const std::size_t rows = cols[0].size();
  for (std::size_t j = 1; j < cols.size(); ++j)
    if (cols[j].size() != rows) fail("traj: the columns have different lengths");
  if (rows > wmr::kPathMaxRows) fail("traj: more than 2,000,000 rows");
  std::string text;
  for (std::size_t j = 0; j < names.size(); ++j) text += (j ? "," : "") + names[j];
  text += '\n';
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < names.size(); ++j) {
      if (j) text += ',';
      const double x = cols[j][i];
      if (!((names[j] == "speed" || names[j] == "heading") && std::isnan(x))) text += wmr::options::number_text(x);
    }
    text += '\n';
  }
  const wmr::Result<std::string> name = wmr::register_path_text(text, "traj");
  if (!name.ok()) {
    // "--traj file:traj: ..." or "traj:LINE: ...": the row (line 1 is the header).
    std::string m = name.error().message();
    if (m.rfind("traj:", 0) == 0) {
      const std::size_t colon = m.find(':', 5);
      long long line = 0;
      if (colon != std::string::npos && std::from_chars(m.data() + 5, m.data() + colon, line).ec == std::errc())
        m = "traj row " + std::to_string(line - 2) + m.substr(colon);
    } else if (m.rfind("--traj file:traj", 0) == 0) {
      m = "traj" + m.substr(16);
    }
    fail(m);
  }
  return py::str("file:" + name.value());
}

/// A scenario from option keywords (the option table's names, '-' as '_'),
/// through the front end every app shares (src/wmr/tools/prepare.hpp): the
/// robot (the default URDF, robot_file, or `robot` a parameter dict with its
/// motors and casters: tools::prepare with that robot), the preset, the fit, every check.
/// `who` prefixes an unknown keyword's error.
wmr::tools::Prepared prepared_scenario(const OptionItems& items, py::handle robot = py::none(),
                                       const std::string& who = "") {
  // Only what is Python's here: a keyword's spelling, its value as the command line's
  // components, a path given as data, the robot as a dict. The rest is the front end's.
  std::vector<wmr::tools::OptionText> given;
  for (const auto& [key, given_value] : items) {
    const std::string name = flag_of(key);
    const wmr::options::Option* o = wmr::options::find(name);
    const py::object value = key == "traj" && !py::isinstance<py::str>(given_value) &&
                                     (py::isinstance<py::dict>(given_value) || py::isinstance<py::array>(given_value) ||
                                      py::isinstance<py::list>(given_value) || py::isinstance<py::tuple>(given_value))
                                 ? traj_of_data(given_value)
                                 : given_value;
    if (o == nullptr || key.find('-') != std::string::npos)
      fail(who + "unknown option '" + key +
           "' (the scenario options of wmr_sim --help, '-' written as '_'; wmr.options() lists them)");
    given.push_back({name, components(*o, value)});
  }
  wmr::tools::FrontEnd fe;
  fe.code = module_code();
  if (py::isinstance<py::dict>(robot)) {  // the user's parameters: the front end checks them (step 1)
    const py::dict d = py::reinterpret_borrow<py::dict>(robot);
    auto motor = [&](const char* key) {
      return d.contains(key) && !d[key].is_none() ? std::optional<double>(py::cast<double>(d[key])) : std::nullopt;
    };
    fe.robot = wmr::tools::RobotByParameters{robot_of(d), motor("motor_stall_torque"), motor("motor_no_load_speed")};
  } else if (!robot.is_none()) {
    fail(who + "robot: expects a dict of the robot parameters (wmr.load_urdf gives one)");
  }
  wmr::Result<wmr::tools::Prepared> prepared = wmr::tools::prepare(given, fe);
  if (!prepared.ok()) fail(who + prepared.error().message());
  return std::move(prepared.value());
}

py::object run(py::object traj, py::object controller, py::object duration, const py::kwargs& kw) {
  // Objects, not typed strings: a number given as traj is the table's ValueError, as every option's is.
  OptionItems items = {{"traj", traj}, {"controller", controller}, {"duration", duration}};
  for (auto kv : kw) items.emplace_back(py::cast<std::string>(kv.first), py::reinterpret_borrow<py::object>(kv.second));
  wmr::tools::Prepared prepared = prepared_scenario(items);
  py::list warnings;
  for (const std::string& w : prepared.warnings) warnings.append(w);
  const std::string fit = prepared.fit;
  wmr::Scenario s = std::move(prepared.scenario);

  // The arrays, refused up front when too large.
  const long long steps = std::llround(s.duration / s.dt);
  const long long rows = (steps + s.log_every - 1) / s.log_every;
  // Every column of the trace table: the run's scalar, the flags int64.
  const double row_bytes = static_cast<double>(s.scalar == wmr::ScalarKind::Float ? ColumnSink<float>::row_bytes()
                                                                                  : ColumnSink<double>::row_bytes());
  const double bytes = static_cast<double>(rows) * row_bytes;
  if (bytes > kMaxArrayBytes) {
    const double every = std::ceil(static_cast<double>(s.log_every) * bytes / kMaxArrayBytes);
    fail("the run's arrays would take " + gib(bytes) + " (" + std::to_string(rows) + " rows of " +
         std::to_string(wmr::csv_columns().size()) + " columns), more than wmr.run's limit of " + gib(kMaxArrayBytes) +
         ": keep fewer rows with log_every (one row every N control steps; log_every=" +
         wmr::options::number_text(every) + " fits)");
  }

  wmr::ScenarioResult res;
  py::dict d = s.scalar == wmr::ScalarKind::Float ? run_and_collect<float>(s, static_cast<std::size_t>(rows), res)
                                                  : run_and_collect<double>(s, static_cast<std::size_t>(rows), res);
  d["outcome"] = wmr::to_string(res.outcome);
  d["diverged"] = res.diverged;
  // Every number of the summary's table (summary_columns.hpp), by its column's name: floats (NaN where a metric
  // does not exist), whole numbers as int. The summary's text columns: outcome (its status), failure, motors.
  const wmr::tools::SummaryInput in{s, res, 0, "", false, ""};
  for (std::size_t i = wmr::tools::kSummaryOptionsAfter; i < wmr::tools::kSummaryColumnCount; ++i) {
    const wmr::tools::SummaryColumn& c = wmr::tools::kSummaryColumns[i];
    if (!c.numeric()) continue;
    if (c.cell == wmr::tools::SummaryCell::Count)
      d[c.name] = static_cast<long long>(c.num(in));
    else
      d[c.name] = c.num(in);
  }
  d["failure"] = res.failure.empty() ? py::object(py::none()) : py::object(py::cast(res.failure));
  d["fit_robot"] = fit;
  d["motors"] = wmr::tools::to_string(wmr::tools::motors_of(s));  // known, unknown, placeholder: prepare.hpp
  d["warnings"] = warnings;
  return py::module_::import("wmr").attr("Result")(d);  // a dict with attributes (result_py.hpp)
}

py::dict option_list() {
  py::dict d;
  for (const wmr::options::Option& o : wmr::options::table()) {
    std::string key = o.name;
    for (char& c : key)
      if (c == '-') c = '_';
    py::dict row;
    row["flag"] = std::string("--") + o.name;
    row["default"] = o.kind == wmr::options::Kind::Path ? std::string() : wmr::options::default_text(o);
    row["help"] = wmr::options::help_text(o);
    d[key.c_str()] = row;
  }
  return d;
}

// ---- wmr.load_urdf ---------------------------------------------------------

/// The robot of a scenario prepared by the front end every app shares
/// (prepared_scenario: tools::prepare), the file and the drive-joint options
/// parsed and checked by their option rows as wmr_sim's flags are.
py::dict load_urdf(const std::string& path, py::object wheel_radius, py::object right_wheels, py::object left_wheels) {
  if (path.empty()) fail("robot: empty file name");
  OptionItems items = {{"robot", py::str(path)}};
  const std::pair<const char*, py::object*> given[] = {
      {"wheel_radius", &wheel_radius}, {"right_wheels", &right_wheels}, {"left_wheels", &left_wheels}};
  for (const auto& [name, value] : given)
    if (!value->is_none()) items.emplace_back(name, *value);
  const wmr::tools::LoadedRobot r = prepared_scenario(items).robot;
  py::dict d = robot_dict(r.params);
  d["motor_stall_torque"] = r.stall_torque ? py::cast(*r.stall_torque) : py::none();
  d["motor_no_load_speed"] = r.no_load_speed ? py::cast(*r.no_load_speed) : py::none();
  d["right_wheel_joints"] = r.right_wheel_joints;
  d["left_wheel_joints"] = r.left_wheel_joints;
  d["warnings"] = r.warnings;
  return d;
}

// ---- one's own loop: the ASMC and the plant --------------------------------

using Vec2 = Eigen::Matrix<double, 2, 1>;

struct PyAsmc {
  wmr::Asmc<double> asmc;
  wmr::ControlOutput<double> out;
  wmr::StepStatus status;
};

/// wmr.Asmc's own keywords, each an option of the table (the scenario options are taken too).
const std::pair<const char*, const char*> kAsmcKeywords[] = {{"K", "gain-k"},
                                                             {"Lambda", "lambda"},
                                                             {"Gamma", "gamma"},
                                                             {"sigma", "sigma"},
                                                             {"dt", "dt"},
                                                             {"tau_max", "tau-max"},
                                                             {"lookahead", "lookahead"},
                                                             {"seed", "seed"},
                                                             {"input_scale", "input-scale"},
                                                             {"init", "init"}};

PyAsmc make_asmc(py::object robot, double mhat_ratio, bool supervisor, const py::kwargs& kw) {
  // The scenario of a run with this controller, through the front end (the robot, its fit and torque
  // limit, every check), and the controller built from it as the runner builds it (tools::asmc_config).
  OptionItems items = {{"controller", py::str(supervisor ? "asmc" : "asmc-paper")},
                       {"mhat_ratio", py::float_(mhat_ratio)}};
  for (auto kv : kw) {
    std::string k = py::cast<std::string>(kv.first);
    for (const auto& [ours, option] : kAsmcKeywords)
      if (k == ours) {
        k = option;
        std::replace(k.begin(), k.end(), '-', '_');  // the keyword spelling of the option
      }
    if (k.find('-') != std::string::npos || wmr::options::find(flag_of(k)) == nullptr)
      fail("Asmc: unknown setting '" + py::cast<std::string>(kv.first) +
           "' (K, Lambda, Gamma, sigma, dt, tau_max, lookahead, seed, input_scale, init, or a scenario option)");
    items.emplace_back(k, py::reinterpret_borrow<py::object>(kv.second));
  }
  const wmr::tools::Prepared prepared = prepared_scenario(items, robot, "Asmc: ");
  PyAsmc a;
  if (const wmr::ConfigError e = a.asmc.init(wmr::tools::asmc_config(prepared.scenario)); e != wmr::ConfigError::None)
    fail(std::string("Asmc: ") + wmr::to_string(e));
  return a;
}

py::list status_names(std::uint32_t flags) {
  static const std::pair<wmr::Fault, const char*> names[] = {{wmr::Fault::NonFiniteInput, "non-finite-input"},
                                                             {wmr::Fault::SingularH, "singular-h"},
                                                             {wmr::Fault::NonFiniteOutput, "non-finite-output"},
                                                             {wmr::Fault::DilationProjected, "dilation-projected"},
                                                             {wmr::Fault::WeightReset, "weight-reset"},
                                                             {wmr::Fault::WeightClamped, "weight-clamped"},
                                                             {wmr::Fault::TorqueLimited, "torque-limited"},
                                                             {wmr::Fault::StaleInput, "stale-input"},
                                                             {wmr::Fault::Recovering, "recovering"},
                                                             {wmr::Fault::TractionLimited, "traction-limited"},
                                                             {wmr::Fault::TipLimited, "tip-limited"}};
  py::list l;
  for (const auto& [f, n] : names)
    if (flags & static_cast<std::uint32_t>(f)) l.append(n);
  return l;
}

wmr::TrajectoryKind traj_kind(const std::string& name) {
  if (name == "line") return wmr::TrajectoryKind::Line;
  if (name == "circle") return wmr::TrajectoryKind::Circle;
  if (name == "figure8") return wmr::TrajectoryKind::FigureEight;
  fail("Trajectory: line, circle or figure8, got '" + name + "'");
}

}  // namespace

PYBIND11_MODULE(wmr, m) {
  // numpy first: without it pybind11's arrays fail later with "initialization failed", which hides why.
  try {
    py::module_::import("numpy");
  } catch (py::error_already_set& e) {
    throw py::import_error(
        "wmr needs numpy, which this Python cannot import (" + std::string(e.what()) +
        "); on Debian: apt-get install python3-numpy, and run Debian's /usr/bin/python3 or a venv made with "
        "--system-site-packages");
  }
  m.attr("__version__") = WMR_VERSION_STRING;
  const wmr::Result<std::string> default_robot = wmr::tools::default_robot_file_for(module_code());
  m.attr("DEFAULT_ROBOT") = default_robot.ok() ? default_robot.value() : std::string();
  m.doc() =
      "wmr-asmc from Python: run a scenario as wmr_sim does (wmr.run), step the SRWNN ASMC and the slipping "
      "plant in one's own loop (wmr.Asmc, wmr.Plant, wmr.Trajectory), load a URDF (wmr.load_urdf).";
  m.attr("MAX_ARRAY_BYTES") = kMaxArrayBytes;
  m.attr("COLUMNS") = wmr::csv_columns();

  m.def("run", &run, py::arg("traj") = "circle", py::arg("controller") = "asmc", py::arg("duration") = 40,
        R"(Run one scenario as `wmr_sim` does and return a wmr.Result (a dict whose keys are attributes too, with
to_csv, to_dataframe and plot): every CSV column (wmr.COLUMNS) as a numpy
array (float64; float32 with scalar="float"; status int64), the summary metrics (rms_error,
steady_error, max_error_after, settle_time, max_torque, max_torque_after, energy: NaN when n/a),
steady_along, steady_cross (the steady error along and across the path), outcome ("ok", "lost",
"too-short", "tipped", "infeasible", "diverged", "interrupted"; failure says why it tipped or was
infeasible), ok_threshold, torque_limit, saturated_time, airborne_time, torque_variation (the
total variation of tau after 1 s per second, N m/s: chattering), steps, diverged, diverged_at, max_wheel_speed,
faults_seen, fault_steps, max_weight_norm, final_weight_norm, motors ("known", "unknown" or
"placeholder": what is known of the drive motors), fit_robot (what --fit-robot auto
scaled, or "") and warnings (a list of texts).

Every scenario option of wmr_sim is a keyword, '-' written as '_' (gain_k=(24, 24), tau_max=20,
robot="data/robots/kobuki.urdf"); values are numbers, texts or tuples of numbers, checked by the
option table as on the command line: a bad value raises ValueError with wmr_sim's message.
A run whose arrays would exceed wmr.MAX_ARRAY_BYTES (2 GiB) is refused; use log_every.)");
  // wmr.Result and wmr.monte_carlo (python/result_py.hpp), in the module's namespace.
  py::exec(wmr_python::kResultSource, m.attr("__dict__"));
  m.def("options", &option_list, "The scenario options: keyword -> {flag, default, help}.");
  m.def("load_urdf", &load_urdf, py::arg("path"), py::arg("wheel_radius") = py::none(),
        py::arg("right_wheels") = py::none(), py::arg("left_wheels") = py::none(),
        "Load a robot from a URDF: a dict of the model's parameters (m_G, I_G, a, m_W, I_W, I_D, b, r, the "
        "casters, and a skid-steer robot's wheel_x, one side's wheels ahead of M, and icr_factor; it can be "
        "passed as robot= to wmr.Asmc and wmr.Plant), the motors (motor_stall_torque, motor_no_load_speed, "
        "None when the URDF has no <limit>), the wheel joints (right_wheel_joints, left_wheel_joints, front to "
        "back) and the loader's warnings. right_wheels / left_wheels name the drive joints (lists), as "
        "--right-wheels / --left-wheels. A bad file raises ValueError with the loader's message.");

  py::class_<wmr::Measurement<double>>(m, "Measurement", "What the robot's sensors give at t_k.")
      .def(py::init<>())
      .def_readwrite("pose", &wmr::Measurement<double>::pose, "x_M, y_M (m), theta (rad)")
      .def_readwrite("pose_rate", &wmr::Measurement<double>::pose_rate, "x_M', y_M' (m/s), theta' (rad/s)")
      .def_readwrite("wheel_rates", &wmr::Measurement<double>::wheel_rates, "phidot_R, phidot_L (rad/s)");

  py::class_<wmr::TrajectoryPoint<double>>(m, "Reference", "The target p_D and its first two derivatives.")
      .def(py::init([](const Vec2& p, const Vec2& pd, const Vec2& pdd) {
             return wmr::TrajectoryPoint<double>{p, pd, pdd};
           }),
           py::arg("p"), py::arg("pd") = Vec2::Zero(), py::arg("pdd") = Vec2::Zero())
      .def_readwrite("p", &wmr::TrajectoryPoint<double>::p)
      .def_readwrite("pd", &wmr::TrajectoryPoint<double>::pd)
      .def_readwrite("pdd", &wmr::TrajectoryPoint<double>::pdd);

  py::class_<wmr::Trajectory<double>>(m, "Trajectory",
                                      "The paper's paths (default parameters): trajectory(t) -> Reference.")
      .def(py::init([](const std::string& kind) { return wmr::Trajectory<double>::of(traj_kind(kind)); }),
           py::arg("kind") = "circle")
      .def(
          "__call__", [](const wmr::Trajectory<double>& tr, double t) { return tr(t); }, py::arg("t"));

  py::class_<PyAsmc>(m, "Asmc",
                     "The SRWNN ASMC (wmr::Asmc<double>, one product node) of wmr.run's scenario: the defaults (the "
                     "paper's gains, the robot's torque limit), the robot fitted as wmr_sim fits it, the any-start "
                     "supervisor; keywords K, Lambda, Gamma, sigma, dt, tau_max, lookahead, seed, input_scale, init "
                     "(or any scenario option) override them. robot: a dict (wmr.load_urdf) or None for Table 1.")
      .def(py::init(&make_asmc), py::arg("robot") = py::none(), py::arg("mhat_ratio") = 0.8,
           py::arg("supervisor") = true)
      .def(
          "step",
          [](PyAsmc& a, const wmr::Measurement<double>& meas, const wmr::TrajectoryPoint<double>& ref) {
            a.status = a.asmc.step(meas, ref, a.out);
            return Vec2(a.out.tau);
          },
          py::arg("measurement"), py::arg("ref"),
          "One control period: the torque [tau_R, tau_L] (N m) to hold until the next step.")
      .def(
          "reset", [](PyAsmc& a) { a.asmc.reset(); }, "Back to the initial weights, zero torque.")
      .def_property_readonly(
          "status", [](const PyAsmc& a) { return a.status.flags; },
          "the last step's status flags (the CSV's status column)")
      .def_property_readonly("status_names", [](const PyAsmc& a) { return status_names(a.status.flags); })
      .def_property_readonly("fhat", [](const PyAsmc& a) { return Vec2(a.out.fhat); })
      .def_property_readonly("weight_norm", [](const PyAsmc& a) { return a.asmc.weight_norm(); });

  using Sim = wmr::SlippingSimulator<double>;
  py::class_<Sim>(m, "Plant",
                  "The slipping robot (SlippingSimulator<double>, classic RK4 at dt) of wmr.run's scenario: the "
                  "paper's slips and disturbance by default, fitted to the robot and with its motors as wmr_sim "
                  "runs it; robot: a dict (wmr.load_urdf) or None for Table 1.")
      .def(py::init([](py::object robot, bool slip, bool disturbance, double dt, const Eigen::Vector3d& start) {
             // The plant of a run (tools::paper_plant), from the scenario the front end prepares
             // (which refuses a dt the option table refuses, as for wmr_sim --dt).
             const OptionItems items = {{"slip", py::str(slip ? "paper" : "none")},
                                        {"disturbance", py::str(disturbance ? "paper" : "none")},
                                        {"dt", py::float_(dt)},
                                        {"start_x", py::float_(start[0])},
                                        {"start_y", py::float_(start[1])},
                                        {"start_theta", py::float_(start[2])}};
             return wmr::tools::paper_plant(prepared_scenario(items, robot, "Plant: ").scenario);
           }),
           py::arg("robot") = py::none(), py::arg("slip") = true, py::arg("disturbance") = true,
           py::arg("dt") = wmr::paper::kDt, py::arg("start") = Eigen::Vector3d::Zero())
      .def("measure", &Sim::measure, "The sensors at t_k: a Measurement.")
      .def(
          "advance", [](Sim& p, const Vec2& tau) { p.advance(tau); }, py::arg("tau"),
          "Hold tau = [tau_R, tau_L] (N m) over one RK4 step to t_{k+1}.")
      .def_property_readonly(
          "state", [](const Sim& p) { return wmr::StateVector<double>(p.state()); },
          "x_M, y_M, theta, phidot_R, phidot_L, gamma_R, gamma_L, eta")
      .def_property_readonly("time", &Sim::time)
      .def_property_readonly("steps", &Sim::steps);
}
