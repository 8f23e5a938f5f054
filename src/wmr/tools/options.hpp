// The scenario options: one table, one row an option. Every tool reads it:
// wmr_sim's flags and --help, wmr_batch's axes, scenario files (--config,
// --write-config), validate(), and the summary CSV's columns. A row holds the
// option's long name (the flag `--name`, the TOML key `name`, the summary
// column `name` with '-' as '_' and a component number for vectors), its help
// (with units), kind, number of components, choices or range, and how it is
// read from and written to a Scenario. The default is what Scenario{} holds.
//
// Adding an option: a field in Scenario (scenario.hpp), one row in
// options.cpp, and its use where the run is built (registry.cpp, scenario_loop.hpp).
// A controller's own gain is none of these: its config declares it
// (visit_gains, include/wmr/field.hpp) and the rows are generated from that.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "wmr/io/error.hpp"
#include "wmr/tools/scenario.hpp"

namespace wmr {
namespace options {

enum class Kind {
  Choice,  ///< one of `choices` (text)
  Real,    ///< 1..4 real components, in `range`
  Count,   ///< a whole number in `range` (or one of `allowed`)
  Seed,    ///< a whole number 0 .. 2^64 - 1
  Path,    ///< a file name (relative names in a scenario file are relative to the file)
  Names,   ///< 1..arity names (URDF joints), held in `text` joined by '/'; "" (the default): none given
};

/// The allowed interval of a Real or Count option, [lo, hi] with open ends as
/// marked; `inf_ok`: +infinity is allowed too ("no limit"); `auto_ok` (a
/// one-component Real): the word "auto" too, held as NaN (Scenario::kAuto):
/// the value is then worked out from the rest of the scenario where it is used.
struct Range {
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
  bool inf_ok = false;
  bool auto_ok = false;
};

/// One value of an option: a text (Choice, Path), up to 4 numbers (Real,
/// Count) or a seed. `n` numbers were given; one number sets every component.
struct Value {
  std::string text;
  std::array<double, 4> num{};
  int n = 0;
  std::uint64_t seed = 0;
};

/// The interval wmr_tune searches for an option by default (issue 23), distinct
/// from its validity range: about a decade either side of the default (wider
/// where good values are known to lie further off: the ASMC's gamma, sigma,
/// input-scale; docs/TUNING.md); `log`: searched on a log scale. hi <= lo: not
/// a tuning candidate.
struct Tune {
  double lo = 0, hi = 0;
  bool log = false;
  bool tunable() const noexcept { return hi > lo; }
};

struct Option {
  const char* name;     ///< long name: flag --name, TOML key, summary column
  const char* metavar;  ///< the value's name in --help ("K1 [K2]")
  const char* help;     ///< what it sets, with units
  Kind kind;
  int arity;                         ///< components of a value (1, 2 or 4)
  std::vector<const char*> choices;  ///< Choice
  Range range;                       ///< Real, Count
  std::vector<long long> allowed;    ///< Count: if not empty, only these
  bool batch_axis;                   ///< may take a list of values in wmr_batch
  void (*set)(Scenario&, const Value&);
  Value (*get)(const Scenario&);
  const char* prefix = nullptr;  ///< Choice: a value "<prefix>TEXT" is accepted too (traj = "file:PATH")
  Tune tune{};                   ///< wmr_tune's default search interval (not tunable unless set)
};

/// Every scenario option, in the order of wmr_batch's grid (first varies
/// slowest) and of the summary CSV's columns.
const std::vector<Option>& table();

/// The row named `name` (without dashes), or null.
const Option* find(std::string_view name);

/// Parse one value from its components as written ("6", "inf", "auto", "line"; 1 or
/// `arity` components). The error says what is wrong without naming the
/// option ("must be positive, got -1"); callers add where it came from.
Result<Value> parse(const Option& o, const std::vector<std::string>& components);

/// The value's range/choice check (parse() calls it too).
Error check(const Option& o, const Value& v);

/// A value written so that parse() reads back the same bits: numbers in the
/// shortest round-trip form, "inf", "auto" (NaN of an auto_ok option); components joined by `sep`.
std::string format(const Option& o, const Value& v, char sep = ' ');

/// The help text as --help and the README show it (with the allowed values of a Count).
std::string help_text(const Option& o);

/// A real number in the shortest form that reads back to the same bits
/// ("0.005", "1e+06", "inf", "-0"): every number the tools write as text.
std::string number_text(double x);

/// The default as --help shows it ("6 6", "circle", "inf", "auto").

/// True when `v` is the word "auto" of an option that allows it.
bool is_auto(const Option& o, const Value& v) noexcept;
std::string default_text(const Option& o);

/// The summary CSV's column names of one option (gain-k -> gain_k1, gain_k2).
std::vector<std::string> columns(const Option& o);

/// Every option and the checks between options: the first problem, naming
/// the option ("--gain-k must be positive, got -1"), or success.
Error validate(const Scenario& s);

}  // namespace options
}  // namespace wmr
