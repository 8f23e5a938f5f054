// The command line of a plan (a batch of scenarios), shared by every app that
// runs one: wmr_batch (the plan is the batch) and wmr_tune (the plan is the
// training set of every evaluation). One place registers the option table's
// scenario options (a list each for the batch axes, one value for the others),
// --config FILE (the same lists as TOML), --sample and --sample-seed, and
// builds the plan after CLI11 has parsed: the file's keys under the flags, the
// single values through the table's parser, the robot loaded once, every list
// checked. The apps keep their own flags (outputs, threads, shards).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "wmr/io/error.hpp"
#include "wmr/io/file_claims.hpp"
#include "wmr/tools/batch.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace wmr {
namespace tools {

class PlanCli {
 public:
  /// Register the plan's options on `app`. `sample_help`: the --sample line of
  /// this app's --help.
  void add_options(CLI::App& app, const std::string& sample_help);

  /// After app.parse(): build `plan` (its base holds the loaded robot) and add
  /// the robot's warnings to `warnings`. `extra_keys` are the app's own TOML
  /// keys (wmr_batch's "tag"): their values in `extras` unless the app's flag
  /// of the same name was given. The error is one line naming the flag or the
  /// file:line: key.
  Error build(const CLI::App& app, batch::Plan& plan, std::vector<std::string>& warnings,
              const std::vector<std::string>& extra_keys = {}, std::map<std::string, std::string>* extras = nullptr);

  /// The --config file given ("" if none).
  const std::string& config_path() const noexcept { return config_path_; }

 private:
  std::map<std::string, std::string> specs_;    ///< the batch axes' lists, as given
  std::map<std::string, std::string> singles_;  ///< the other scenario options' one value
  std::string config_path_;
  CLI::Option* config_opt_ = nullptr;
  unsigned long long sample_ = 0, sample_seed_ = 1;
};

/// Parse an app's command line with CLI11, a flag given twice refused first
/// (repeated_flag): -1 to go on, or the exit code to return (0 after --help or
/// --version; 2 after one line "PROG: error: ... (see PROG --help)" on stderr).
int parse_command_line(CLI::App& app, int argc, char** argv, const char* prog);

/// An app's main(): standard descriptors opened (io::open_standard_fds), then
/// `run`; no exception leaves it: one line "PROG: error: ..." and exit 2 (the
/// AtomicOutputs' destructors remove their temporaries on the way out).
int guarded_main(const char* prog, int (*run)(int, char**), int argc, char** argv);

/// Claims the plan's inputs (io/file_claims.hpp): the --robot file, the
/// --config file, and every file an axis names (--robot, --traj file:...).
void claim_inputs(io::FileClaims& claims, const batch::Plan& plan, const std::string& config);

/// The trace of one of `range`'s scenarios in `trace_dir` that `path` is, or
/// would be once written ("the trace of scenario 3 (--trace-dir)"; links
/// followed), or "": no input and no summary may be a trace the run writes.
std::string trace_named_by(const std::string& path, const std::string& trace_dir,
                           std::pair<std::uint64_t, std::uint64_t> range);

/// Every claimed input and output checked against the traces (--trace-dir) of
/// `range`: an error naming both, or none.
Error refuse_traces(const io::FileClaims& claims, const std::string& trace_dir,
                    std::pair<std::uint64_t, std::uint64_t> range);

}  // namespace tools
}  // namespace wmr
