// Self-describing config fields (include/wmr/field.hpp): every gain a law's
// config declares has its default inside its declared range and tuning
// interval, and the declared range is the one the config's own check()
// enforces (a value just outside it is refused, the bounds inside accepted).
#include "wmr/field.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>

#include "wmr/backstepping.hpp"
#include "wmr/boundary_layer_smc.hpp"
#include "wmr/pure_pursuit.hpp"

using namespace wmr;

namespace {

/// The config of the Table 1 robot, as the tools build it, with the declared field `name` at `value`.
template <class Config>
ConfigError check_with(const char* name, double value) {
  Config c = Config::from_robot(RobotParameters<double>::table1(), 0.5, 0.9);
  Config::visit_gains(c, [&](auto& field, const FieldSpec& spec) {
    if (std::string(spec.name) == name) assign_field(field, value);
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
  Config::visit_gains(defaults, [&](const auto& field, const FieldSpec& spec) {
    ++n;
    INFO(spec.name);
    CHECK(names.insert(spec.name).second);  // one declaration a name
    const double d = field_value(field);
    CHECK(std::isfinite(d));
    CHECK((spec.lo_open ? d > spec.lo : d >= spec.lo));
    CHECK(d <= spec.hi);
    CHECK(spec.typical_lo < spec.typical_hi);
    CHECK(d >= spec.typical_lo);
    CHECK(d <= spec.typical_hi);
    CHECK(std::string(spec.help).size() > 5);
    CHECK(std::string(spec.unit).size() > 0);
    // The declared range is the check()'s: the bounds inside, just outside below refused.
    if (!spec.lo_open) CHECK(check_with<Config>(spec.name, spec.lo) == ConfigError::None);
    CHECK(check_with<Config>(spec.name, spec.hi) == ConfigError::None);
    const double below = spec.lo_open ? spec.lo : std::nextafter(spec.lo, -1.0);
    CHECK(check_with<Config>(spec.name, below) != ConfigError::None);
    CHECK(check_with<Config>(spec.name, std::nan("")) != ConfigError::None);
  });
  CHECK(n > 0);
}

}  // namespace

TEST_CASE("declared gains: defaults inside the declared range, the range the config's check() enforces") {
  check_declarations<BacksteppingConfig<double>>("backstepping");
  check_declarations<BoundaryLayerSmcConfig<double>>("smc");
  check_declarations<PurePursuitConfig<double>>("pure-pursuit");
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
