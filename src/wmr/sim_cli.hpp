// wmr_sim's command line, parsed without side effects: the option set, the
// CLI11 parse and the per-flag range checks, apart from apps/wmr_sim.cpp's
// main() so that they can be unit-tested and fuzzed (tests/fuzz/
// fuzz_sim_cli.cpp). parse_sim_cli() never prints, never reads or writes a
// file and never throws; main() keeps the robot loading, the output and the run:
//
//   wmr::Scenario s;
//   wmr::SimCliOptions o;
//   const wmr::SimCliResult p = wmr::parse_sim_cli(argc, argv, s, o);
//   if (p.action == wmr::SimCliAction::PrintHelp) { std::fputs(p.text.c_str(), stdout); return 0; }
//   if (p.action == wmr::SimCliAction::Fail) return fail(p.text);
//   ... load the robot into s.robot, validate(s), the default output name,
//   --realtime pacing when o.realtime, run.
//
// Beyond CLI11's own checks:
//   * whole-number options (--seed, --log-every, --product-nodes) take a
//     decimal number that fits their type (wmr/cli_numbers.hpp): "-1" for the
//     seed (which CLI11 2.1 turns into 2^64 - 1), overflow, "0x10" are refused
//     and "010" is 10, not octal 8;
//   * an explicitly empty --robot or -o/--out ("") is refused instead of
//     silently meaning the default;
//   * control characters of the arguments quoted in an error message are
//     written as \xNN (a newline in an argument would split the one-line message).
#pragma once

#include <string>

#include "wmr/scenario.hpp"

namespace wmr {

/// What parse_sim_cli() leaves for main(): paths, not yet opened.
struct SimCliOptions {
  std::string robot;  ///< --robot; empty: the project's data/wmr.urdf
  std::string out;    ///< -o/--out; empty: <traj>_<controller>.csv; "-": stdout
  bool realtime = false;  ///< --realtime: pace the loop on CLOCK_MONOTONIC deadlines
};

enum class SimCliAction {
  Run,        ///< the scenario and options are filled; s.robot is still the default
  PrintHelp,  ///< print `text` to stdout, exit 0
  Fail,       ///< `text` is the one-line error (without the "wmr_sim: error: " prefix), exit 2
};

struct SimCliResult {
  SimCliAction action = SimCliAction::Fail;
  std::string text;
};

/// Parse wmr_sim's arguments (argv[0] is the program name) into `s` and `o`.
/// Never prints, never touches a file, never throws.
SimCliResult parse_sim_cli(int argc, const char* const* argv, Scenario& s, SimCliOptions& o) noexcept;

/// `s` with control characters (a newline would split a one-line message, ESC
/// would reach the terminal) written as \xNN; idempotent. For every error
/// message that quotes user input (wmr_sim, wmr_batch).
std::string printable(const std::string& s);

}  // namespace wmr
