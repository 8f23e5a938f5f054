// The registry's law gains (src/wmr/tools/registry.hpp): each is a field a
// controller's config declares once (visit_gains, include/wmr/field.hpp), and
// the option table, the scenario's defaults and the run all come from that
// declaration.
#include "wmr/tools/registry.hpp"

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <iterator>
#include <string_view>

#include "wmr/tools/declared_fields.hpp"
#include "wmr/tools/options.hpp"

using namespace wmr;

namespace {
std::string str(const char* s) { return s ? s : ""; }
}  // namespace

TEST_CASE("every declared gain is one option row: its name, default, range and tuning interval") {
  const std::vector<tools::LawGain>& gains = tools::law_gains();
  REQUIRE(!gains.empty());
  CHECK(gains.size() <= static_cast<std::size_t>(LawGains::kMax));
  const Scenario defaults;
  int declared = 0;
  for (const tools::ControllerEntry& c : tools::controllers()) {
    for (const tools::DeclaredGain& d : c.declared) {
      ++declared;
      INFO(str(c.name) + " declares " + d.spec.name);
      const int slot = tools::law_gain_slot(d.spec.name);
      REQUIRE(slot >= 0);
      const tools::LawGain& g = gains[static_cast<std::size_t>(slot)];
      CHECK(g.default_value == d.default_value);  // one name declared twice: the same default
      CHECK(std::find(g.controllers.begin(), g.controllers.end(), c.name) != g.controllers.end());
      // The controller's traits list it among the gains wmr_tune tunes, and say it reads it.
      CHECK(std::find_if(c.traits.gains.begin(), c.traits.gains.end(),
                         [&](const char* n) { return std::string_view(n) == d.spec.name; }) != c.traits.gains.end());
      CHECK(c.traits.reads(d.spec.name));
      const options::Option* row = options::find(d.spec.name);
      REQUIRE(row != nullptr);
      CHECK(row->kind == options::Kind::Real);
      CHECK(row->arity == d.spec.arity);
      CHECK(row->batch_axis);
      CHECK(row->range.lo == d.spec.lo);
      CHECK(row->range.hi == d.spec.hi);
      CHECK(row->range.lo_open == d.spec.lo_open);
      CHECK(!row->range.inf_ok);
      CHECK(row->tune.lo == d.spec.typical_lo);
      CHECK(row->tune.hi == d.spec.typical_hi);
      CHECK(row->tune.log == d.spec.typical_log);
      CHECK(str(row->metavar) == d.spec.metavar);
      CHECK(std::string(row->help).find(d.spec.help) != std::string::npos);
      CHECK(std::string(row->help).find(d.spec.unit) != std::string::npos);
      // The default is the config's, read through the row, and lies in the range and the tuning interval.
      CHECK(row->get(defaults).num[0] == d.default_value);
      CHECK(defaults.gain(d.spec.name) == d.default_value);
      CHECK(options::check(*row, row->get(defaults)).ok());
      CHECK(d.default_value >= d.spec.typical_lo);
      CHECK(d.default_value <= d.spec.typical_hi);
    }
  }
  CHECK(declared >= static_cast<int>(gains.size()));
  // Another controller's row is not this one's: a law that does not declare a gain does not read it.
  for (const tools::LawGain& g : gains)
    for (const tools::ControllerEntry& c : tools::controllers()) {
      const bool declares = g.controllers.empty() ||  // the tracking output's: every controller's
                            std::find(g.controllers.begin(), g.controllers.end(), c.name) != g.controllers.end();
      INFO(str(c.name) + ", " + g.spec.name);
      CHECK(c.traits.reads(g.spec.name) == declares);
    }
}

TEST_CASE("a law gain set through its row is held in its slot, read back bit for bit, and nowhere else") {
  for (const tools::LawGain& g : tools::law_gains()) {
    INFO(g.spec.name);
    const options::Option* row = options::find(g.spec.name);
    REQUIRE(row != nullptr);
    Scenario s;
    const Scenario before = s;
    const double x = g.default_value * 1.25 + 0.125;
    options::Value v;
    v.num[0] = x;
    v.n = 1;
    row->set(s, v);
    CHECK(row->get(s).n == g.size);
    for (int k = 0; k < g.size; ++k) {
      CHECK(s.gain(g.spec.name, k) == x);  // one value sets every component
      CHECK(row->get(s).num[static_cast<std::size_t>(k)] == x);
    }
    CHECK(std::isnan(s.gain(g.spec.name, g.size)));  // no component beyond its size
    for (const tools::LawGain& other : tools::law_gains())
      if (&other != &g)
        for (int k = 0; k < other.size; ++k) CHECK(s.gain(other.spec.name, k) == before.gain(other.spec.name, k));
    if (g.size > 1) {  // one number each: component k gets the k-th
      options::Value w;
      w.n = g.size;
      for (int k = 0; k < g.size; ++k) w.num[static_cast<std::size_t>(k)] = x + k;
      row->set(s, w);
      for (int k = 0; k < g.size; ++k) CHECK(s.gain(g.spec.name, k) == x + k);
    }
  }
  Scenario s;
  CHECK(std::isnan(s.gain("no-such-gain")));
  s.set_gain("no-such-gain", 1);  // no effect, no slot
  CHECK(tools::law_gain_slot("no-such-gain") == -1);
}

TEST_CASE("each declared gain reaches its law: doubling it changes the run of every controller that declares it") {
  for (const tools::LawGain& g : tools::law_gains()) {
    // The tracking output's gains (no names) are every controller's; the laws that use
    // Lambda beyond logging s list it among their gains (backstepping and pure pursuit do not).
    std::vector<const char*> tuned;
    for (const tools::ControllerEntry& c : tools::controllers())
      if (std::find_if(c.traits.gains.begin(), c.traits.gains.end(),
                       [&g](const char* n) { return std::string_view(n) == g.spec.name; }) != c.traits.gains.end())
        tuned.push_back(c.name);
    if (g.controllers.empty()) CHECK(tuned.size() >= 6u);
    for (const char* name : g.controllers.empty() ? tuned : g.controllers) {
      INFO(std::string(name) + ", " + g.spec.name);
      Scenario s;
      s.controller = name;
      s.duration = 0.3;
      s.tau_max = std::numeric_limits<double>::infinity();  // no clamp to hide a gain
      const Result<ScenarioResult> a = simulate(s, static_cast<io::CsvWriter*>(nullptr));
      s.set_gain(g.spec.name, 2 * g.default_value + 1);
      const Result<ScenarioResult> b = simulate(s, static_cast<io::CsvWriter*>(nullptr));
      REQUIRE(a.ok());
      REQUIRE(b.ok());
      CHECK((a.value().metrics.rms_error != b.value().metrics.rms_error ||
             a.value().max_abs_torque != b.value().max_abs_torque));
    }
  }
}

TEST_CASE("the law gains' rows keep their place in the table: between --gain-ki and --path-speed, as in 0.9") {
  // The table's order is the summary's columns and a random sample's draws: a row that moved
  // would change every earlier plan's sample. New law gains go at the end (options.cpp).
  const std::vector<options::Option>& t = options::table();
  const auto index = [&t](std::string_view name) {
    for (std::size_t i = 0; i < t.size(); ++i)
      if (name == t[i].name) return static_cast<long>(i);
    return -1L;
  };
  const char* in_place[] = {"gain-ki", "kanayama-kx", "kanayama-ky", "kanayama-ktheta", "wheel-kp",  "wheel-ki",
                            "smc-eta", "smc-phi",     "pursuit-kv",  "pursuit-kb",      "path-speed"};
  const long first = index("gain-ki");
  REQUIRE(first >= 0);
  for (std::size_t k = 0; k < std::size(in_place); ++k) CHECK(index(in_place[k]) == first + static_cast<long>(k));
  // The paper's gains (declared by the tracking output and the ASMC since 0.10) where their hand rows were.
  const char* paper_in_place[] = {"zeta-dot", "gain-k",        "lambda",      "gamma",
                                  "sigma",    "product-nodes", "input-scale", "tau-max"};
  const long zeta = index("zeta-dot");
  REQUIRE(zeta >= 0);
  for (std::size_t k = 0; k < std::size(paper_in_place); ++k)
    CHECK(index(paper_in_place[k]) == zeta + static_cast<long>(k));
  // Every law gain has exactly one row.
  for (const tools::LawGain& g : tools::law_gains()) {
    int rows = 0;
    for (const options::Option& o : t) rows += std::string_view(o.name) == g.spec.name ? 1 : 0;
    CHECK(rows == 1);
  }
}

// Components that are not laws declare their fields the same way (visit_fields, field.hpp):
// the Scenario holds the component whole and its rows are generated from the declaration.
namespace {
template <class Config, class Get>
void check_component_rows(Get member) {
  const Config defaults{};
  Scenario s;
  std::size_t i = 0;
  Config::visit_fields(defaults, [&](const auto& field, const FieldSpec& spec) {
    INFO(spec.name);
    const options::Option* row = options::find(spec.name);
    REQUIRE(row != nullptr);
    CHECK(row->get(Scenario{}).num[0] == field_value(field));  // the default is the component's
    CHECK(row->range.lo == spec.lo);
    CHECK(row->range.hi == spec.hi);
    CHECK(row->range.lo_open == spec.lo_open);
    CHECK(std::string(row->help).find(spec.help) != std::string::npos);
    if (spec.note) CHECK(std::string(row->help).find(spec.note) != std::string::npos);
    CHECK(options::check(*row, row->get(Scenario{})).ok());
    // Set through the row: that field of the Scenario's component, and no other.
    options::Value v;
    v.num[0] = spec.hi;
    v.n = 1;
    row->set(s, v);
    std::size_t j = 0;
    Config::visit_fields(member(s), [&](const auto& f, const FieldSpec&) {
      if (j == i)
        CHECK(field_value(f) == spec.hi);
      else
        CHECK(field_value(f) != spec.hi);
      ++j;
    });
    row->set(s, row->get(Scenario{}));
    ++i;
  });
  CHECK(i > 0);
}
}  // namespace

TEST_CASE(
    "component rows: the path, the bearing friction, the pose-rate estimator and the floor declare their options") {
  check_component_rows<TrajectoryParams<double>>([](Scenario& s) -> TrajectoryParams<double>& { return s.traj; });
  check_component_rows<MotorLimits<double>>([](Scenario& s) -> MotorLimits<double>& { return s.motor; });
  check_component_rows<tools::SensorNoise>([](Scenario& s) -> tools::SensorNoise& { return s.sensors; });
  CHECK(options::find("encoder-counts")->kind == options::Kind::Count);  // a whole number
  CHECK(options::find("delay")->kind == options::Kind::Count);
  CHECK(options::find("pose-noise")->kind == options::Kind::Real);
  CHECK(options::find("pose-noise")->arity == 2);
  CHECK(options::find("motor-stall-torque")->range.inf_ok);  // inf: no motor model
  CHECK(!options::find("line-start")->range.inf_ok);
  CHECK(options::find("line-start")->arity == 2);
  CHECK(std::string(options::find("line-start")->help).find("-1e4 to 1e4") != std::string::npos);
  check_component_rows<FrictionFloor<double>>([](Scenario& s) -> FrictionFloor<double>& { return s.floor; });
  CHECK(std::string(options::find("floor-friction")->help).rfind("friction, mujoco: ", 0) == 0);
  check_component_rows<BearingFriction<double>>(
      [](Scenario& s) -> BearingFriction<double>& { return s.bearing_friction; });
  check_component_rows<PoseRateEstimatorConfig<double>>(
      [](Scenario& s) -> PoseRateEstimatorConfig<double>& { return s.pose_rate_estimator; });
}
