// Self-describing config fields (include/wmr/field.hpp): every gain a law's
// config declares has its default inside its declared range and tuning
// interval, and the declared range is the one the config's own check()
// enforces (a value just outside it is refused, the bounds inside accepted).
#include "wmr/field.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "wmr/asmc.hpp"
#include "wmr/backstepping.hpp"
#include "wmr/feedback_linearization.hpp"
#include "wmr/feedback_linearization_integral.hpp"
#include "wmr/boundary_layer_smc.hpp"
#include "wmr/pure_pursuit.hpp"

using namespace wmr;

namespace {

/// How a config declares its fields: a law's visit_gains, on the Table 1 robot's config as
/// the tools build it; the tracking output's visit_fields.
template <class Config>
struct Declared {
  static Config make() { return Config::from_robot(RobotParameters<double>::table1(), 0.5, 0.9); }
  template <class C, class V>
  static void visit(C& c, V&& v) {
    Config::visit_gains(c, v);
  }
};
template <>
struct Declared<TrackingConfig<double>> {
  static TrackingConfig<double> make() { return {}; }
  template <class C, class V>
  static void visit(C& c, V&& v) {
    TrackingConfig<double>::visit_fields(c, v);
  }
};

/// The config with the declared field `name` at `value` (every component), or its
/// component `k` alone at `value` (k >= 0).
template <class Config>
ConfigError check_with(const char* name, double value, int k = -1) {
  Config c = Declared<Config>::make();
  Declared<Config>::visit(c, [&](auto& field, const FieldSpec& spec) {
    if (std::string(spec.name) != name) return;
    if (k < 0) {
      assign_field(field, value);
    } else {
      double v[8];
      for (int i = 0; i < field_size(field); ++i) v[i] = field_value(field, i);
      v[k] = value;
      assign_field(field, static_cast<const double*>(v));
    }
  });
  return c.check();
}

template <class Config>
void check_declarations(const char* law) {
  INFO(law);
  REQUIRE(check_with<Config>("", 0) == ConfigError::None);  // the robot's config, every gain at its default
  const Config defaults{};
  std::set<std::string> names;
  int n = 0;
  Declared<Config>::visit(defaults, [&](const auto& field, const FieldSpec& spec) {
    ++n;
    INFO(spec.name);
    CHECK(names.insert(spec.name).second);  // one declaration a name
    CHECK((spec.arity == 1 || spec.arity == field_size(field)));
    const double d = field_value(field);
    for (int k = 1; k < field_size(field); ++k) CHECK(field_value(field, k) == d);  // one default for all
    CHECK(std::isfinite(d));
    CHECK((spec.lo_open ? d > spec.lo : d >= spec.lo));
    CHECK(d <= spec.hi);
    CHECK(spec.typical_lo < spec.typical_hi);
    CHECK(d >= spec.typical_lo);
    CHECK(d <= spec.typical_hi);
    CHECK(std::string(spec.help).size() > 5);
    CHECK(spec.unit != nullptr);  // "" for a gain of mixed units (Gamma, the input scales)
    // The declared range is the check()'s: the bounds inside, just outside below refused.
    if (!spec.lo_open) CHECK(check_with<Config>(spec.name, spec.lo) == ConfigError::None);
    CHECK(check_with<Config>(spec.name, spec.hi) == ConfigError::None);
    const double below = spec.lo_open ? spec.lo : std::nextafter(spec.lo, -1.0);
    CHECK(check_with<Config>(spec.name, below) != ConfigError::None);
    CHECK(check_with<Config>(spec.name, std::nan("")) != ConfigError::None);
    // Each component on its own: one below the range is refused, the others at their default.
    for (int k = 0; k < field_size(field); ++k) {
      CHECK(check_with<Config>(spec.name, spec.hi, k) == ConfigError::None);
      CHECK(check_with<Config>(spec.name, below, k) != ConfigError::None);
    }
  });
  CHECK(n > 0);
}

}  // namespace

TEST_CASE("declared gains: defaults inside the declared range, the range the config's check() enforces") {
  check_declarations<BacksteppingConfig<double>>("backstepping");
  check_declarations<BoundaryLayerSmcConfig<double>>("smc");
  check_declarations<PurePursuitConfig<double>>("pure-pursuit");
  check_declarations<AsmcConfig<double>>("asmc");
  check_declarations<FeedbackLinearizationConfig<double>>("fl");
  check_declarations<FeedbackLinearizationIntegralConfig<double>>("fl-i");
  check_declarations<TrackingConfig<double>>("the tracking output");
}

TEST_CASE("the reaching gain K is one declaration, shared by every law that has one") {
  const auto k_spec = [](auto config) {
    const FieldSpec* found = nullptr;
    decltype(config)::visit_gains(config, [&](const auto&, const FieldSpec& spec) {
      if (std::string(spec.name) == "gain-k") found = &spec;
    });
    return found;
  };
  CHECK(k_spec(AsmcConfig<double>{}) == &kGainKSpec);
  CHECK(k_spec(FeedbackLinearizationConfig<double>{}) == &kGainKSpec);
  CHECK(k_spec(FeedbackLinearizationIntegralConfig<double>{}) == &kGainKSpec);
  CHECK(k_spec(BoundaryLayerSmcConfig<double>{}) == &kGainKSpec);
  CHECK(k_spec(BacksteppingConfig<double>{}) == nullptr);  // Kanayama's law has no K
}

TEST_CASE("declared gains: the same names and bits from a float config, visited const or not") {
  PurePursuitConfig<float> f;
  const PurePursuitConfig<double> d;
  std::vector<std::string> fn, dn;
  std::vector<double> fv, dv;
  PurePursuitConfig<float>::visit_gains(f, [&](auto& field, const FieldSpec& spec) {
    fn.push_back(spec.name);
    fv.push_back(field_value(field));
  });
  PurePursuitConfig<double>::visit_gains(d, [&](const auto& field, const FieldSpec& spec) {
    dn.push_back(spec.name);
    dv.push_back(field_value(field));
  });
  CHECK(fn == dn);
  REQUIRE(fv.size() == dv.size());
  for (std::size_t i = 0; i < fv.size(); ++i) CHECK(fv[i] == double(float(dv[i])));
}

TEST_CASE("a count field saturates instead of an undefined conversion, and an array takes one value or one each") {
  long long n = 5;
  assign_field(n, 1e300);
  CHECK(n == std::numeric_limits<long long>::max());
  assign_field(n, -1e300);
  CHECK(n == std::numeric_limits<long long>::min());
  assign_field(n, std::nan(""));
  CHECK(n == 0);
  int d = 0;
  assign_field(d, 7.0);
  CHECK(d == 7);
  double a[2] = {0, 0};
  assign_field(a, 3.0);
  CHECK((a[0] == 3 && a[1] == 3));
  const double v[2] = {1, 2};
  assign_field(a, v);
  CHECK((field_value(a, 0) == 1 && field_value(a, 1) == 2));
  CHECK(field_size(a) == 2);
}
