// wmr_tune's tuning: what is tuned (--tune), how a point of the search's unit
// cube becomes settings of the training set (a batch plan, batch.hpp), one
// evaluation (the plan run on the batch threads, summarised by cost.hpp), the
// trial log (CSV, the resume's input) and the best settings (a TOML scenario
// file). apps/wmr_tune.cpp keeps the command line and the outputs' files.
//
//   --tune gain-k,lambda=0.5:8:log,gamma     every option row with a tuning range
//                                             (options.hpp, Option::tune) by name;
//                                             NAME=LO:HI[:log|:lin] another interval
//   --tune gain-k1,gain-k2                    a vector's components apart
//                                             (gain-k alone: one value for both)
// Default: the controller's gains (registry.hpp, ControllerTraits::gains).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "wmr/io/error.hpp"
#include "wmr/tools/batch.hpp"
#include "wmr/tune/cost.hpp"
#include "wmr/tune/search.hpp"

namespace wmr {
namespace tune {

/// One tuned value: an option (all its components, or one) over [lo, hi].
struct Param {
  std::size_t option = 0;  ///< row of options::table()
  int component = -1;      ///< -1: every component takes the value; else that component alone
  std::string name;        ///< as the log's columns name it: "gain-k", "gain-k1"
  double lo = 0, hi = 0;
  bool log = false;  ///< searched on a log scale
  double start = 0;  ///< where the search starts: the training set's value (its first scenario's), in [lo, hi]
  double value(double u) const noexcept;  ///< u in [0, 1] -> [lo, hi]
  double unit(double v) const noexcept;   ///< the inverse, clamped to [0, 1]
};

/// The training sets' largest size: every evaluation runs each scenario.
inline constexpr std::uint64_t kMaxTrainingScenarios = 100000;

/// Parse `spec` (empty: the controller's gains) for the plan's one controller.
/// A tuned option given one value (`--gain-k 12`, a list of one) is where the
/// search starts: it moves from the plan's axes to its common settings.
/// Refused with a line naming --tune: an unknown name, an option that is not
/// a real number or that the controller does not use, an option also listed
/// as a plan axis with several values, an interval outside the option's range
/// or empty, a log interval that is not positive, a name given twice (or an
/// option with one of its components).
Result<std::vector<Param>> parse_params(std::string_view spec, batch::Plan& plan);

/// The plan with the values set on every scenario (and marked given, so that
/// the fit and the preset keep them).
batch::Plan with_values(const batch::Plan& plan, const std::vector<Param>& params, const std::vector<double>& values);

/// One evaluation of the search.
struct Trial {
  long long index = 0;
  Phase phase = Phase::Start;
  std::vector<double> u, values;
  Summary summary;
};

/// The trial log's columns: trial, phase, each value, each u, the summary, the best cost so far, the fingerprint.
std::vector<std::string> log_columns(const std::vector<Param>& params);
/// One row of the log (every number in the shortest form that reads back to the same bits).
std::string log_row(const Trial& t, double best_cost, std::uint64_t fingerprint);

/// A hash (FNV-1a, 64 bits) of what decides the search: every scenario of the
/// plan (as its complete scenario file), the parameters and their intervals,
/// the search's settings. A log is replayed only into the search it came from.
std::uint64_t fingerprint(const batch::Plan& plan, const std::vector<Param>& params, const SearchSettings& s);

/// The trials of a log written by log_row for these params and fingerprint;
/// the error names the file and the line.
Result<std::vector<Trial>> read_log(const std::string& path, const std::vector<Param>& params,
                                    std::uint64_t fingerprint);

/// The best settings as a TOML scenario file: the controller and each tuned option.
std::string best_settings(const batch::Plan& plan, const std::vector<Param>& params, const Trial& best,
                          const std::string& header_comment);

}  // namespace tune
}  // namespace wmr
