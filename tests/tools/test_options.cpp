// The option table (src/wmr/tools/options.hpp) and scenario files
// (src/wmr/tools/config_file.hpp): every row reads back what it writes, its default
// is Scenario{}'s, its range refuses what it should, and a scenario written as
// TOML reads back bit for bit.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "test_files.hpp"
#include "wmr/friction_plant.hpp"
#include "wmr/paper.hpp"
#include "wmr/tools/config_file.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/random.hpp"

using namespace wmr;
using options::Kind;
using options::Option;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Every option's value of two scenarios, compared as the table reads them.
void require_same_options(const Scenario& a, const Scenario& b) {
  for (const Option& o : options::table()) {
    const options::Value x = o.get(a), y = o.get(b);
    INFO("option " << o.name);
    REQUIRE(x.text == y.text);
    REQUIRE(x.seed == y.seed);
    REQUIRE(x.n == y.n);
    for (int i = 0; i < x.n; ++i)
      REQUIRE(same_bits(x.num[static_cast<std::size_t>(i)], y.num[static_cast<std::size_t>(i)]));
  }
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

/// A scenario with every option set to a random valid value.
Scenario random_scenario(SplitMix64& rng) {
  Scenario s;
  for (const Option& o : options::table()) {
    options::Value v;
    switch (o.kind) {
      case Kind::Choice: v.text = o.choices[static_cast<std::size_t>(rng.next() % o.choices.size())]; break;
      case Kind::Path: v.text = "/tmp/some robot, \"quoted\".urdf"; break;
      case Kind::Names: v.text = rng.next() % 2 ? "wheel_a/back\\wheel_\"b\"" : "j"; break;
      case Kind::Seed: v.seed = rng.next(); break;
      case Kind::Count:
        if (!o.allowed.empty())
          v.num[0] = static_cast<double>(o.allowed[rng.next() % o.allowed.size()]);
        else
          v.num[0] = o.range.lo + std::floor(rng.uniform01() * 1000);
        v.n = 1;
        break;
      case Kind::Real:
        v.n = o.arity;
        for (int i = 0; i < o.arity; ++i) {
          const double lo = o.range.lo, hi = std::min(o.range.hi, lo + 50.0);
          double x = lo + (hi - lo) * rng.uniform01();
          if (!(x > lo)) x = hi;  // an open lower end
          v.num[static_cast<std::size_t>(i)] = x;
        }
        break;
    }
    REQUIRE(options::check(o, v).ok());
    o.set(s, v);
  }
  return s;
}

}  // namespace

TEST_CASE("option table: names are unique, flags, keys and summary columns follow from them") {
  std::set<std::string> names, cols;
  for (const Option& o : options::table()) {
    INFO(o.name);
    CHECK(names.insert(o.name).second);
    CHECK(options::find(o.name) == &o);
    CHECK(std::string(o.help).size() > 10);
    CHECK((o.arity == 1 || o.arity == 2 || o.arity == 4));
    for (const std::string& c : options::columns(o)) {
      CHECK(c.find('-') == std::string::npos);
      CHECK(cols.insert(c).second);
    }
  }
  CHECK(options::find("gain-k") != nullptr);
  CHECK(options::columns(*options::find("gain-k")) == std::vector<std::string>{"gain_k1", "gain_k2"});
  CHECK(options::columns(*options::find("input-scale")).size() == 4u);
  CHECK(options::find("bogus") == nullptr);
  CHECK(options::find("--gain-k") == nullptr);  // names have no dashes
}

TEST_CASE("option table: the defaults are Scenario{}'s and pass every check") {
  const Scenario d;
  CHECK(options::validate(d).ok());
  CHECK(options::default_text(*options::find("gain-k")) == "6 6");
  CHECK(options::default_text(*options::find("tau-max")) == "auto");  // issue 22: the robot's limit
  CHECK(options::default_text(*options::find("settle-threshold")) == "auto");
  CHECK(options::default_text(*options::find("traj")) == "circle");
  CHECK(options::default_text(*options::find("gamma")) == "0.005");
  CHECK(options::default_text(*options::find("seed")) == "1");
  // Each row's setter writes what its getter reads: set the default, nothing moves.
  Scenario s;
  for (const Option& o : options::table()) o.set(s, o.get(d));
  require_same_options(s, d);
}

TEST_CASE("option table: parse and format round-trip every value bit for bit") {
  SplitMix64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Scenario s = random_scenario(rng);
    Scenario t;
    for (const Option& o : options::table()) {
      const options::Value v = o.get(s);
      const std::string text = options::format(o, v, ' ');
      std::vector<std::string> comps;
      if (o.kind == Kind::Real || o.kind == Kind::Count || o.kind == Kind::Names) {
        std::size_t start = 0;
        for (;;) {
          const std::size_t sp = text.find(' ', start);
          comps.push_back(text.substr(start, sp == std::string::npos ? std::string::npos : sp - start));
          if (sp == std::string::npos) break;
          start = sp + 1;
        }
      } else {
        comps.push_back(text);
      }
      const Result<options::Value> back = options::parse(o, comps);
      INFO(o.name << " '" << text << "'");
      REQUIRE(back.ok());
      o.set(t, back.value());
    }
    require_same_options(s, t);
  }
}

TEST_CASE("option table: one value sets every component, a wrong count is refused") {
  const Option& k = *options::find("gain-k");
  Scenario s;
  k.set(s, options::parse(k, {"24"}).value());
  CHECK(s.gain("gain-k", 0) == 24.0);
  CHECK(s.gain("gain-k", 1) == 24.0);
  k.set(s, options::parse(k, {"1", "50"}).value());
  CHECK(s.gain("gain-k", 0) == 1.0);
  CHECK(s.gain("gain-k", 1) == 50.0);
  CHECK(options::parse(k, {"1", "2", "3"}).error().message() == "takes 1 or 2 values, got 3");
  const Option& in = *options::find("input-scale");
  CHECK(!options::parse(in, {"1", "2"}).ok());
  CHECK(options::parse(in, {"1", "2", "3", "4"}).ok());
  CHECK(!options::parse(*options::find("gamma"), {"1", "2"}).ok());
}

TEST_CASE("option table: ranges refuse what would make the model meaningless, with the value") {
  struct Case {
    const char* name;
    const char* value;
    const char* says;  // empty: accepted
  };
  const Case cases[] = {
      {"gain-k", "6", ""},
      {"gain-k", "0", "must be positive and at most 1e+06, got 0"},
      {"gain-k", "-6", "must be positive"},
      {"gain-k", "nan", "got nan"},
      {"gain-k", "inf", "got inf"},
      {"gain-k", "1e308", "at most 1e+06, got 1e+308"},
      {"gain-k", "0x10", "is not a number"},
      {"gain-k", "6abc", "is not a number"},
      {"gain-k", "", "is not a number"},
      {"tau-max", "inf", ""},
      {"tau-max", "1e-300", "must be in [0.001, 1e+06], or inf, or auto, got 1e-300"},
      {"tau-max", "nan", "or auto, got nan"},  // NaN holds auto: the text "nan" is not auto
      {"tau-max", "auto", ""},
      {"settle-threshold", "auto", ""},
      {"gain-k", "auto", "is not a number"},
      {"tau-max", "0", "got 0"},
      {"gamma", "0", ""},
      {"gamma", "1e300", "must be a number from 0 to 1e+06"},
      {"sigma", "-0.1", "must be a number from 0 to 1e+06, got -0.1"},
      {"lookahead", "0.05", "must be in (0.05, 100]"},
      {"lookahead", "0.0500001", ""},
      {"duration", "0", "must be positive"},
      {"duration", "1e8", "at most 1e+07"},
      {"slip-scale", "0", ""},
      {"slip-scale", "101", "from 0 to 100"},
      {"mhat-ratio", "0", "must be in [0.01, 100], got 0"},
      {"mhat-ratio", "1e-320", "'1e-320' is subnormal"},
      {"gain-k", "2e-310", "'2e-310' is subnormal"},
      {"gamma", "1e-999", "'1e-999' underflows to 0"},
      {"product-nodes", "16", ""},
      {"product-nodes", "3", "must be one of 1, 2, 4, 8, 16, got 3"},
      {"product-nodes", "2.5", "is not a whole number"},
      {"product-nodes", "-1", "is not a whole number"},
      {"log-every", "010", ""},
      {"log-every", "0", "a whole number from 1 to 1e+09, got 0"},
      {"seed", "18446744073709551615", ""},
      {"seed", "18446744073709551616", "is not a whole number"},
      {"seed", "-1", "is not a whole number"},
      {"traj", "square", "'square' is not one of line, circle, figure8"},
      {"robot", "", "empty file name"},
      {"caster-front", "0", ""},
      {"caster-front", "0.45", ""},
      {"caster-front", "-0.1", "must be a number from 0 to 100, got -0.1"},
      {"caster-front", "101", "from 0 to 100"},
      {"caster-front", "nan", "got nan"},
      {"caster-front", "inf", "got inf"},
      {"caster-back", "-0.2", ""},
      {"caster-back", "0", ""},
      {"caster-back", "0.1", "must be in [-100, 0], got 0.1"},
      {"caster-back", "-inf", "got -inf"},
  };
  for (const Case& c : cases) {
    const Option& o = *options::find(c.name);
    const Result<options::Value> r = options::parse(o, {c.value});
    INFO(c.name << " '" << c.value << "' -> " << r.error().message());
    if (std::string(c.says).empty()) {
      CHECK(r.ok());
    } else {
      REQUIRE(!r.ok());
      CHECK(r.error().message().find(c.says) != std::string::npos);
      CHECK(r.error().message().find('\n') == std::string::npos);
    }
  }
  // "010" is decimal ten, not octal eight.
  CHECK(options::parse(*options::find("log-every"), {"010"}).value().num[0] == 10.0);
}

TEST_CASE("option table: validate names the option of the first bad value") {
  Scenario s;
  s.set_gain("gain-k", 1, -1);
  CHECK(options::validate(s).message() == "--gain-k: must be positive and at most 1e+06, got -1");
  s = Scenario{};
  s.tau_max = -1;
  CHECK(options::validate(s).message().rfind("--tau-max: ", 0) == 0);
  s = Scenario{};
  s.tau_max = Scenario::kAuto;  // auto is a value, not an error
  CHECK(options::validate(s).ok());
  s = Scenario{};
  s.product_nodes = 3;
  CHECK(options::validate(s).message().rfind("--product-nodes: must be one of", 0) == 0);
  s = Scenario{};
  s.robot.r = -1;
  CHECK(options::validate(s).message().find("robot parameters") != std::string::npos);
  s = Scenario{};
  s.robot.caster_back = 0.2;  // a scenario file or a batch axis sets the robot's caster too
  CHECK(options::validate(s).message() == "--caster-back: must be in [-100, 0], got 0.2");
}

TEST_CASE("scenario files: a written scenario reads back bit for bit, defaults included") {
  wmr_test::TempDir dir;
  SplitMix64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Scenario s = random_scenario(rng);
    const std::string path = dir / "s.toml";
    write_text(path, config::write(s, "a test\nof two lines"));
    const Result<std::vector<config::Entry>> r = config::read(path, config::Shape::Scalar);
    INFO(wmr_test::read_file(path));
    REQUIRE(r.ok());
    REQUIRE(r.value().size() == options::table().size());  // every option, defaults included
    Scenario t;
    for (const config::Entry& e : r.value()) {
      const Option& o = *options::find(e.key);
      const Result<options::Value> v = options::parse(o, e.values.front());
      REQUIRE(v.ok());
      o.set(t, v.value());
    }
    require_same_options(s, t);
  }
}

TEST_CASE("scenario files: large seeds, negative zero and infinity survive TOML") {
  wmr_test::TempDir dir;
  Scenario s;
  s.seed = 18446744073709551615ull;  // above TOML's int64: written as a string
  s.tau_max = std::numeric_limits<double>::infinity();
  s.set_gain("gamma", 0.1 + 0.2);  // not a short decimal
  const std::string text = config::write(s, "");
  CHECK(text.find("seed = \"18446744073709551615\"") != std::string::npos);
  CHECK(text.find("tau-max = inf") != std::string::npos);
  CHECK(text.find("gain-k = [6.0, 6.0]") != std::string::npos);
  write_text(dir / "s.toml", text);
  const auto r = config::read(dir / "s.toml", config::Shape::Scalar);
  REQUIRE(r.ok());
  Scenario t;
  for (const config::Entry& e : r.value())
    options::find(e.key)->set(t, options::parse(*options::find(e.key), e.values.front()).value());
  require_same_options(s, t);
}

TEST_CASE("scenario files: bad files are refused with the file, the line and the key") {
  wmr_test::TempDir dir;
  struct Bad {
    const char* text;
    const char* says;
  };
  const Bad bad[] = {
      {"traj = \"line\"\nbogus = 3\n", ":2: bogus: unknown key"},
      {"traj = \"line\n", ":1: not valid TOML"},
      {"traj = 5\n", ":1: traj: must be a string"},
      {"duration = \"2\"\n", ":1: duration: must be a number"},
      {"product-nodes = 2.0\n", ":1: product-nodes: must be a whole number"},
      {"gain-k = [1, \"x\"]\n", ":1: gain-k: must be a number"},
      {"gain-k = []\n", ":1: gain-k: empty array"},
      {"gain-k = [[1, 2]]\n", ":1: gain-k: an array nested too deep"},
      {"[section]\nduration = 2\n", ":1: section: a table is not an option value"},
      {"duration = 2\nduration = 3\n", ":2: not valid TOML"},
      {"\n\n\nstart = 1979-05-27\n", ":4: start: unknown key"},
      {"traj = \"line\"\x01\n", "not valid TOML"},
  };
  for (const Bad& b : bad) {
    write_text(dir / "bad.toml", b.text);
    const auto r = config::read(dir / "bad.toml", config::Shape::Scalar);
    INFO(b.text << " -> " << r.error().message());
    REQUIRE(!r.ok());
    CHECK(r.error().message().find(dir / "bad.toml") == 0);
    CHECK(r.error().message().find(b.says) != std::string::npos);
    CHECK(r.error().message().find('\n') == std::string::npos);
  }
  CHECK(config::read(dir / "missing.toml", config::Shape::Scalar).error().message().find("no such file") !=
        std::string::npos);
  CHECK(config::read(dir.path, config::Shape::Scalar).error().message().find("not a regular file") !=
        std::string::npos);
  write_text(dir / "big.toml", std::string(config::kMaxFileBytes + 1, '#'));
  CHECK(config::read(dir / "big.toml", config::Shape::Scalar).error().message().find("larger than") !=
        std::string::npos);
}

TEST_CASE("scenario files: batch lists, inner arrays as components, paths relative to the file") {
  wmr_test::TempDir dir;
  write_text(dir / "b.toml",
             "traj = [\"line\", \"circle\"]\ngain-k = [3, [6, 12]]\nseed = \"1..10\"\nrobot = \"r.urdf\"\n");
  const auto r = config::read(dir / "b.toml", config::Shape::Lists);
  REQUIRE(r.ok());
  REQUIRE(r.value().size() == 4u);
  CHECK(r.value()[0].values == std::vector<std::vector<std::string>>{{"line"}, {"circle"}});
  CHECK(r.value()[1].values == std::vector<std::vector<std::string>>{{"3"}, {"6", "12"}});
  CHECK(r.value()[2].values == std::vector<std::vector<std::string>>{{"1..10"}});
  CHECK(r.value()[3].values.front().front() == dir / "r.urdf");
  // In a wmr_sim file an array is one value's components.
  const auto s = config::read(dir / "b.toml", config::Shape::Scalar);
  CHECK(!s.ok());  // gain-k = [3, [6, 12]] is nested too deep for one value
  // An extra key of the app is accepted only when the app names it.
  write_text(dir / "e.toml", "sample = 200\n");
  CHECK(!config::read(dir / "e.toml", config::Shape::Lists).ok());
  CHECK(config::read(dir / "e.toml", config::Shape::Lists, {"sample"}).ok());
}

// The option reference (every option, its default and meaning) is docs/CLI.md, generated from
// the table by tests/docs/gen_reference.cpp and checked by the docs tests (tests/docs.cmake).

// Issue 21 item 1: a default is written once, in the core where it is physics.
// The tools' Scenario takes each from the core's config (or paper_values.hpp),
// so a literal written again in one place shows here as a mismatch.
TEST_CASE("Scenario's defaults are the core configs' own") {
  const Scenario s;
  const AsmcConfig<double> asmc;
  const TrackingConfig<double> tracking;
  CHECK(s.dt == asmc.dt);
  CHECK(s.C == tracking.C);
  for (int i = 0; i < 2; ++i) {
    CHECK(s.gain("gain-k", i) == asmc.K[i]);
    CHECK(s.gain("gain-k", i) == FeedbackLinearizationConfig<double>{}.K[i]);
    CHECK(s.gain("gain-k", i) == FeedbackLinearizationIntegralConfig<double>{}.K[i]);
    CHECK(s.gain("gain-k", i) == BoundaryLayerSmcConfig<double>{}.K[i]);
    CHECK(s.gain("lambda", i) == tracking.Lambda[i]);
  }
  CHECK(s.gain("gamma") == asmc.Gamma);
  CHECK(s.gain("sigma") == asmc.sigma);
  CHECK(s.mhat_ratio == paper::kMhatRatio);
  CHECK(s.duration == paper::kDuration);
  const BacksteppingConfig<double> bs;
  const PurePursuitConfig<double> pp;
  CHECK(s.gain("kanayama-kx") == bs.k_x);
  CHECK(s.gain("kanayama-ky") == bs.k_y);
  CHECK(s.gain("kanayama-ktheta") == bs.k_theta);
  CHECK(s.gain("wheel-kp") == bs.K_p[0]);
  CHECK(s.gain("wheel-kp") == pp.K_p[1]);
  CHECK(s.gain("wheel-ki") == bs.K_i[1]);
  CHECK(s.gain("wheel-ki") == pp.K_i[0]);
  CHECK(s.gain("pursuit-kv") == pp.k_v);
  CHECK(s.gain("pursuit-kb") == pp.k_b);
  CHECK(s.gain("smc-eta") == BoundaryLayerSmcConfig<double>{}.eta[0]);
  CHECK(s.gain("smc-phi") == BoundaryLayerSmcConfig<double>{}.phi[1]);
  CHECK(s.pose_rate_estimator.bandwidth == PoseRateEstimatorConfig<double>{}.bandwidth);
  const FrictionFloor<double> floor;
  CHECK(s.floor.floor_friction == floor.floor_friction);
  CHECK(s.floor.patch_friction == floor.patch_friction);
  CHECK(s.floor.floor_friction == kNominalFriction);  // the default torque limit's floor is the plants' floor
  // Every control period's default is the paper's 1 ms.
  CHECK(BacksteppingConfig<double>{}.dt == s.dt);
  CHECK(PurePursuitConfig<double>{}.dt == s.dt);
  CHECK(BoundaryLayerSmcConfig<double>{}.dt == s.dt);
  CHECK(FrictionPlantConfig<double>{}.dt == s.dt);
  CHECK(PoseRateEstimatorConfig<double>{}.dt == s.dt);
}
