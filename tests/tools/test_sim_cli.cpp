// wmr_sim's command line (src/wmr/tools/sim_cli.hpp): every refusal is one line
// naming the flag, a flag given twice is refused, a scenario file is read
// with the command line winning, and --help shows every option's default.
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "test_files.hpp"
#include "wmr/tools/options.hpp"
#include "wmr/tools/sim_cli.hpp"
#include "wmr/version.hpp"

using namespace wmr;

namespace {

struct Parsed {
  SimCliResult r;
  Scenario s;
  SimCliOptions o;
};

Parsed parse(std::vector<std::string> args) {
  args.insert(args.begin(), "wmr_sim");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  Parsed p;
  p.r = parse_sim_cli(static_cast<int>(args.size()), argv.data(), p.s, p.o);
  return p;
}

}  // namespace

TEST_CASE("sim cli: no flag is the paper's Example 2, every default from Scenario{}") {
  const Parsed p = parse({});
  REQUIRE(p.r.action == SimCliAction::Run);
  const Scenario d;
  for (const options::Option& o : options::table())
    CHECK(options::format(o, o.get(p.s)) == options::format(o, o.get(d)));
  CHECK(p.o.out.empty());
  CHECK(!p.o.realtime);
}

TEST_CASE("sim cli: every option is a flag of its own name, values as documented") {
  const Parsed p = parse({"--traj",
                          "line",
                          "--controller",
                          "fl",
                          "--gain-k",
                          "1",
                          "50",
                          "--lambda",
                          "3",
                          "--input-scale",
                          "1",
                          "1",
                          "0.01",
                          "0.01",
                          "--tau-max",
                          "inf",
                          "--seed",
                          "18446744073709551615",
                          "--product-nodes",
                          "4",
                          "--log-every",
                          "010",
                          "--duration=2.5",
                          "-o",
                          "x.csv",
                          "--realtime"});
  REQUIRE(p.r.action == SimCliAction::Run);
  CHECK(p.s.trajectory == TrajectoryKind::Line);
  CHECK(p.s.controller == "fl");
  CHECK(p.s.gain("gain-k", 0) == 1.0);
  CHECK(p.s.gain("gain-k", 1) == 50.0);
  CHECK(p.s.gain("lambda", 0) == 3.0);
  CHECK(p.s.gain("lambda", 1) == 3.0);
  CHECK(p.s.gain("input-scale", 2) == 0.01);
  CHECK(std::isinf(p.s.tau_max));
  CHECK(p.s.seed == 18446744073709551615ull);
  CHECK(p.s.product_nodes == 4);
  CHECK(p.s.log_every == 10);
  CHECK(p.s.duration == 2.5);
  CHECK(p.o.out == "x.csv");
  CHECK(p.o.realtime);
}

TEST_CASE("sim cli: bad flags are refused with one line naming the flag") {
  struct Bad {
    std::vector<std::string> args;
    const char* says;
  };
  const std::vector<Bad> bad = {
      {{"--bogus"}, "--bogus"},
      {{"--traj", "square"}, "--traj"},
      {{"--controller", "pid"}, "--controller"},
      {{"--duration", "-1"}, "--duration: must be positive"},
      {{"--duration", "0"}, "--duration: must be positive"},
      {{"--duration", "nan"}, "--duration: must be positive and at most 1e+07, got nan"},
      {{"--duration", "abc"}, "--duration: 'abc' is not a number"},
      {{"--duration", "1e400"}, "--duration: '1e400' overflows"},
      {{"--gain-k", "nan"}, "--gain-k: must be positive"},
      {{"--gain-k", "-6"}, "--gain-k: must be positive"},
      {{"--gain-k", "1e308"}, "--gain-k: must be positive and at most 1e+06, got 1e+308"},
      {{"--gain-k", "1", "2", "3"}, "--gain-k"},
      {{"--gain-k", "1", "--gain-k", "50"}, "--gain-k is given more than once"},
      {{"--duration", "1", "--duration=2"}, "--duration is given more than once"},
      {{"-o", "a.csv", "--out", "b.csv"}, "--out is given more than once"},
      {{"--lambda", "0"}, "--lambda: must be positive"},
      {{"--gamma", "-0.1"}, "--gamma: must be a number from 0"},
      {{"--gamma", "1e300"}, "--gamma: must be a number from 0 to 1e+06"},
      {{"--sigma", "nan"}, "--sigma: must be"},
      {{"--log-every", "0"}, "--log-every: must be a whole number from 1"},
      {{"--log-every", "0x10"}, "--log-every: '0x10' is not a whole number"},
      {{"--mhat-ratio", "0"}, "--mhat-ratio: must be in [0.01, 100], got 0"},
      {{"--slip", "wet"}, "--slip"},
      {{"--slip-scale", "-1"}, "--slip-scale: must be a number from 0 to 100"},
      {{"--init", "random"}, "--init"},
      {{"--product-nodes", "3"}, "--product-nodes: must be one of 1, 2, 4, 8, 16"},
      {{"--tau-max", "0"}, "--tau-max: must be in [0.001, 1e+06], or inf"},
      {{"--tau-max", "1e-300"}, "--tau-max: must be in [0.001, 1e+06], or inf, or auto, got 1e-300"},
      {{"--input-scale", "1", "2"}, "--input-scale: takes 1 or 4 values, got 2"},
      {{"--lookahead", "0.01"}, "--lookahead: must be in (0.05, 100]"},
      {{"--seed", "-1"}, "--seed: '-1' is not a whole number"},
      {{"--seed", "18446744073709551616"}, "--seed"},
      {{"--robot", ""}, "--robot: empty file name"},
      {{"--out", ""}, "--out: empty file name"},
      {{"--config", ""}, "--config: empty file name"},
      {{"--config", "/nonexistent/x.toml"}, "--config /nonexistent/x.toml: no such file"},
      {{"--traj", "line\nnext"}, "\\x0a"},
      {{"--duration", "5 "}, "--duration: '5 ' is not a number"},
      {{"--duration", "1e"}, "--duration: '1e' is not a number"},
      {{"--duration", "inf"}, "--duration: must be positive and at most 1e+07, got inf"},
      {{"extra"}, "extra"},
      {{"--traj"}, "--traj"},
      {{"--lambda", "1", "2", "3"}, "--lambda"},
      {{"--lambda", "2", "inf"}, "--lambda: must be positive"},
      {{"--input-scale", "1", "2", "3", "4", "5"}, "--input-scale"},
      {{"--input-scale", "-1", "1", "1", "1"}, "--input-scale: must be positive"},
      {{"--log-every", "1.5"}, "--log-every: '1.5' is not a whole number"},
      {{"--log-every", "-5"}, "--log-every: '-5' is not a whole number"},
      {{"--seed", "1.5"}, "--seed: '1.5' is not a whole number"},
      {{"--seed", "abc"}, "--seed"},
      {{"--product-nodes", "99999999999"}, "--product-nodes: must be one of"},
      {{"--product-nodes", "0x4"}, "--product-nodes: '0x4' is not a whole number"},
      {{"--zeta-dot", "foo"}, "--zeta-dot"},
      {{"--scalar", "long"}, "--scalar"},
      {{"--disturbance", "big"}, "--disturbance"},
      {{"--lookahead", "inf"}, "--lookahead: must be in (0.05, 100]"},
      {{"--lookahead", "-1"}, "--lookahead"},
      {{"--slip-scale", "inf"}, "--slip-scale: must be a number from 0 to 100"},
      {{"--mhat-ratio", "inf"}, "--mhat-ratio: must be in [0.01, 100], got inf"},
      {{"--gain-k", "1e400"}, "--gain-k: '1e400' overflows"},
      {{"--gain-k", "1e-400"}, "--gain-k: '1e-400' underflows to 0"},
      {{"--mhat-ratio", "1e-320"}, "--mhat-ratio: '1e-320' is subnormal"},
      {{"--sigma", "-4.9e-324"}, "--sigma: '-4.9e-324' is subnormal"},
      {{"--gain-k", "0x10"}, "--gain-k: '0x10' is not a number"},
      {{"--gain-k", "--5"}, "--gain-k: '--5' is not a number"},
      {{"--traj", "line", "--traj", "circle"}, "--traj is given more than once"},
      {{"--gain-k", std::string(100000, '7')}, "77777777...' is not a number"},
  };
  for (const Bad& b : bad) {
    const Parsed p = parse(b.args);
    INFO(b.args.front() << " -> " << p.r.error.message());
    REQUIRE(p.r.action == SimCliAction::Fail);
    CHECK(p.r.error.message().find(b.says) != std::string::npos);
    CHECK(p.r.error.message().find('\n') == std::string::npos);
    CHECK(p.r.error.message().size() < 1100);
  }
}

TEST_CASE("sim cli: --help lists every option with its default") {
  const Parsed p = parse({"--help"});
  REQUIRE(p.r.action == SimCliAction::PrintHelp);
  for (const options::Option& o : options::table()) {
    INFO(o.name);
    CHECK(p.r.help.find(std::string("--") + o.name) != std::string::npos);
  }
  CHECK(p.r.help.find("--gain-k K1 [K2]=6 6") != std::string::npos);
  CHECK(p.r.help.find("--tau-max N_M=auto") != std::string::npos);
  CHECK(p.r.help.find("one of 1, 2, 4, 8, 16") != std::string::npos);
  CHECK(p.r.help.find("--config") != std::string::npos);
  CHECK(p.r.help.find("--write-config") != std::string::npos);
}

TEST_CASE("sim cli: --version prints the project's version") {
  const Parsed p = parse({"--version"});
  REQUIRE(p.r.action == SimCliAction::PrintHelp);
  CHECK(p.r.help == std::string("wmr_sim ") + wmr::version() + "\n");
  CHECK(std::string(wmr::version()) == WMR_VERSION_STRING);
}

TEST_CASE("sim cli: a scenario file sets options, the command line wins, errors name file, line and key") {
  wmr_test::TempDir dir;
  {
    std::ofstream f(dir / "s.toml");
    f << "# a scenario\ntraj = \"line\"\nduration = 2\ngain-k = [24, 12]\ntau-max = 20\nrobot = \"robots/r.urdf\"\n";
  }
  Parsed p = parse({"--config", dir / "s.toml"});
  REQUIRE(p.r.action == SimCliAction::Run);
  CHECK(p.s.trajectory == TrajectoryKind::Line);
  CHECK(p.s.duration == 2.0);
  CHECK(p.s.gain("gain-k", 0) == 24.0);
  CHECK(p.s.gain("gain-k", 1) == 12.0);
  CHECK(p.s.tau_max == 20.0);
  CHECK(p.s.robot_file == dir / "robots/r.urdf");  // relative to the file
  CHECK(p.o.config == dir / "s.toml");

  p = parse({"--duration", "5", "--config", dir / "s.toml", "--gain-k", "3"});
  REQUIRE(p.r.action == SimCliAction::Run);
  CHECK(p.s.duration == 5.0);  // the command line wins
  CHECK(p.s.gain("gain-k", 0) == 3.0);
  CHECK(p.s.gain("gain-k", 1) == 3.0);
  CHECK(p.s.trajectory == TrajectoryKind::Line);  // the file still sets the rest

  {
    std::ofstream f(dir / "bad.toml");
    f << "traj = \"line\"\n\ngain-k = -1\n";
  }
  p = parse({"--config", dir / "bad.toml"});
  REQUIRE(p.r.action == SimCliAction::Fail);
  CHECK(p.r.error.message() == dir / "bad.toml" + ":3: gain-k: must be positive and at most 1e+06, got -1");
  // A bad value in the file that the command line replaces is never read as a value.
  p = parse({"--config", dir / "bad.toml", "--gain-k", "6"});
  CHECK(p.r.action == SimCliAction::Run);
}

TEST_CASE("sim cli: --fsync is off by default, on when given, once only") {
  const Parsed d = parse({});
  REQUIRE(d.r.action == SimCliAction::Run);
  CHECK(!d.o.fsync);
  const Parsed p = parse({"--fsync", "-o", "x.csv"});
  REQUIRE(p.r.action == SimCliAction::Run);
  CHECK(p.o.fsync);
  CHECK(p.o.out == "x.csv");
  CHECK(parse({"--fsync", "--fsync"}).r.action == SimCliAction::Fail);
  CHECK(parse({"--help"}).r.help.find("--fsync") != std::string::npos);
}

TEST_CASE("printable(): one line on every terminal and line splitter, valid UTF-8 kept, cut on a character") {
  CHECK(printable("a\nb\x1b[2J") == "a\\x0ab\\x1b[2J");
  CHECK(printable("caf\xc3\xa9 \xe2\x82\xac \xc2\xb5") == "caf\xc3\xa9 \xe2\x82\xac \xc2\xb5");  // é € µ kept
  CHECK(printable("x\xc2\x85y") == "x\\u0085y");  // NEL: a line break to Python's splitlines
  CHECK(printable("\xc2\x9b"
                  "2J") == "\\u009b2J");  // CSI
  CHECK(printable("a\xe2\x80\xa8"
                  "b\xe2\x80\xa9") == "a\\u2028b\\u2029");
  CHECK(printable("\xff\xfe a \xc3") == "\\xff\\xfe a \\xc3");                // not UTF-8 (a cut sequence too)
  CHECK(printable("\xc0\xaf \xed\xa0\x80") == "\\xc0\\xaf \\xed\\xa0\\x80");  // overlong, surrogate
  // Cut on a character's boundary: 40 euro signs (3 bytes each) at 100 bytes keep 34 whole.
  std::string euros;
  for (int i = 0; i < 40; ++i) euros += "\xe2\x82\xac";
  const std::string cut = printable(euros, 100);
  CHECK(cut == euros.substr(0, 102) + "... (cut)");
  for (const std::string& s : {std::string("a\nb\xc2\x85\xff"), euros, cut})
    CHECK(printable(printable(s)) == printable(s));  // idempotent
}
