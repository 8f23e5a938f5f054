// libFuzzer harness for wmr_sim's command line: wmr::parse_sim_cli()
// (src/wmr/tools/sim_cli.hpp, the parsing factored out of apps/wmr_sim.cpp) on
// arbitrary argument vectors. The input is split at NUL bytes into at most
// 64 arguments after argv[0] = "wmr_sim". Must never crash, hang or trip a
// sanitizer; a Fail is one printable line; a Run must hold only values that
// wmr::options::validate() and the controller can take -- then validate() is run
// and, for a short valid scenario (at most 200 steps), the run itself, so
// that the values that slip through reach the controller (e.g. huge gains
// cast to float).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "wmr/tools/options.hpp"
#include "wmr/tools/sim_cli.hpp"

namespace {
[[noreturn]] void contract(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_sim_cli: contract broken: %s: %s\n", what, detail.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return -1;
  std::vector<std::string> args{"wmr_sim"};
  std::string cur;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(cur);
      cur.clear();
      if (args.size() > 65) return -1;
    } else {
      cur.push_back(static_cast<char>(data[i]));
    }
  }
  if (!cur.empty()) args.push_back(cur);
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);

  wmr::Scenario s;
  wmr::SimCliOptions o;
  const wmr::SimCliResult r = wmr::parse_sim_cli(static_cast<int>(args.size()), argv.data(), s, o);
  switch (r.action) {
    case wmr::SimCliAction::PrintHelp:
      // --help's text names every option; --version's is the one line "wmr_sim X.Y.Z".
      if (r.help.find("--duration") == std::string::npos && r.help.rfind("wmr_sim ", 0) != 0)
        contract("help without --duration", r.help);
      return 0;
    case wmr::SimCliAction::Fail: {
      const std::string& text = r.error.message();
      if (text.empty()) contract("failure without a message", "");
      if (text.find('\n') != std::string::npos) contract("error of more than one line", text);
      if (text.rfind("internal error", 0) == 0) contract("internal error", text);  // not quoted input
      if (text.size() > 4096) contract("error line longer than 4 KB", text.substr(0, 200));
      for (char c : text)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) contract("control character in the error", text);
      return 0;
    }
    case wmr::SimCliAction::Run: break;
  }
  // What the CLI let through must be what the controller can take.
  auto finite_pos = [](double v) { return std::isfinite(v) && v > 0; };
  if (!finite_pos(s.duration) || !finite_pos(s.C) || !finite_pos(s.mhat_ratio) || !finite_pos(s.gain("gain-k", 0)) ||
      !finite_pos(s.gain("gain-k", 1)) || !finite_pos(s.gain("lambda", 0)) || !finite_pos(s.gain("lambda", 1)) ||
      !(s.torque_limit() > 0) || !(std::isfinite(s.gain("gamma")) && s.gain("gamma") >= 0) ||
      !(std::isfinite(s.gain("sigma")) && s.gain("sigma") >= 0) ||
      !(std::isfinite(s.slip_scale) && s.slip_scale >= 0) || s.log_every < 1)
    contract("a non-finite or out-of-range value was accepted", "");
  for (int k = 0; k < 4; ++k)
    if (!finite_pos(s.gain("input-scale", k))) contract("a non-finite or non-positive input scale was accepted", "");
  // A user's path file is read by the app before it runs (wmr_sim's main); not here.
  if (wmr::options::validate(s).ok() && s.duration / s.dt <= 200 && s.trajectory != wmr::TrajectoryKind::Spline) {
    const wmr::Result<wmr::ScenarioResult> res = wmr::simulate(s, nullptr);
    if (!res.ok()) contract("simulate refused a scenario validate() accepted", res.error().message());
    if (res.value().steps < 1) contract("a valid scenario ran no step", "");
  }
  return 0;
}
