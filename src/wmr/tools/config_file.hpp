// Scenario files: the options of the option table (options.hpp) as TOML,
// keys the long option names:
//
//   traj = "line"
//   duration = 2
//   gain-k = [24, 24]        # wmr_sim: the value's components
//   robot = "robots/r.urdf"  # relative to this file
//
// wmr_batch reads lists: an array is a list of values, an inner array one
// value's components, a string may be a range ("0.001:0.1:log", "1..10"):
//
//   traj = ["line", "circle"]
//   gain-k = [3, [6, 12]]     # two scenarios: K = 3 and K = diag(6, 12)
//
// Parsed with toml++ (Debian's libtomlplusplus-dev): a file that is not TOML,
// an unknown key, a table or a wrong type is refused with the file, line and
// key. What the values mean is checked by the caller (the option table, the
// batch plan), which adds the same file:line: key prefix (ConfigEntry::where).
#pragma once

#include <string>
#include <vector>

#include "wmr/io/error.hpp"
#include "wmr/tools/scenario.hpp"

namespace wmr {
namespace config {

/// The largest scenario file read (bytes).
inline constexpr std::size_t kMaxFileBytes = 1 << 20;

struct Entry {
  std::string key;
  /// wmr_sim: one value (values.size() == 1) of 1..4 components; wmr_batch:
  /// the list of values. Each component as text ("6", "inf", "line").
  std::vector<std::vector<std::string>> values;
  std::string where;  ///< "FILE:LINE: key"
};

enum class Shape {
  Scalar,  ///< wmr_sim: a value or an array of components
  Lists,   ///< wmr_batch: a value or an array of values (an inner array: components)
};

/// Read `path`. Keys must be option names of the table or in `extra_keys`
/// (the app's own options, e.g. wmr_batch's "sample"). Path options (robot)
/// come back resolved against the file's folder.
Result<std::vector<Entry>> read(const std::string& path, Shape shape, const std::vector<std::string>& extra_keys = {});
/// The same on a file's text already read (`path` names it in messages and is
/// the folder relative file names resolve against): the fuzz harness's entry.
Result<std::vector<Entry>> read_text(const std::string& text, const std::string& path, Shape shape,
                                     const std::vector<std::string>& extra_keys = {});

/// The complete scenario as a TOML file's text: every option of the table,
/// defaults included, each value written so that it reads back bit for bit.
std::string write(const Scenario& s, const std::string& header_comment);

/// The options named in `keys` only (in the table's order; every option when
/// `keys` is empty), written as write() writes them: a partial scenario file
/// (wmr_tune's best settings), read over the defaults or another file. In a
/// partial file a vector of equal components is one number (read alike by
/// wmr_sim and by wmr_batch, for which an array is a list of values).
std::string write_keys(const Scenario& s, const std::vector<std::string>& keys, const std::string& header_comment);

}  // namespace config
}  // namespace wmr
