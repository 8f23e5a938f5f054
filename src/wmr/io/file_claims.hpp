// wmr-asmc -- one rule, for every app, on the files a run reads and writes:
// no output is one of the run's inputs, and no two outputs are one file.
//
// Before anything is written, an app claims every file of the run: each input
// (the robot, the path CSV, the scenario or plan file, a resumed log) and each
// output (the CSV, --write-config, the summary, the tuner's best settings and
// log, a plot). A claimed output that is the same file as an earlier claim is
// refused with one line naming both (issue 26 C):
//   -o 'x.csv' and --write-config 'x.csv' are the same file: choose another for one of them
//
// "The same file" (FileId):
//   * a file that exists: the same device and inode, reached through any
//     symbolic links or hard links (stat(2) follows links);
//   * a file not yet there: the same absolute path once the folder's links are
//     resolved (realpath of the folder, then the name), so out/../x.csv and
//     ./x.csv are one file;
//   * "-": standard output for an output (fd 1, so -o - and --log - collide, and
//     so do -o - and --write-config /dev/stdout), standard input for an input;
//   * /dev/null may be claimed by any number of outputs (nothing is kept there).
// An input whose file does not exist is not claimed (its loader names it).
//
// The check is made on paths before the files are opened; AtomicOutput then
// writes each output through a temporary renamed over the file the link names
// (atomic_output.hpp), and checks again just before the rename that the link
// still names that file and that no input (input_ids, OpenOptions::keep) has
// come to stand at the name: a link swapped while the run wrote is refused.
// What remains is the window of microseconds between that check and rename(2).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "wmr/io/error.hpp"

namespace wmr::io {

struct FileId {
  bool exists = false;
  unsigned long long dev = 0, ino = 0;
  bool null_device = false;  ///< /dev/null: outputs may share it
  std::string path;          ///< absolute, links of the folder resolved (a file not yet there)
};

/// The identity of `path`; `output` picks fd 1 or fd 0 for "-". A path whose
/// folder does not exist gets an identity of its own text (it cannot be written
/// anyway; its open names the folder).
FileId identify(const std::string& path, bool output);

/// True when two identities are one file (two /dev/null are not: see above).
bool same(const FileId& a, const FileId& b) noexcept;

class FileClaims {
 public:
  struct Claim {
    FileId id;
    std::string path, what;
    bool output;
  };
  /// `what` names the input in a message: "the --robot file".
  void input(const std::string& path, const std::string& what);
  /// Refused when `path` is a claimed input or output; claimed otherwise.
  /// `what` names the output: "-o", "--write-config", "--log".
  Error output(const std::string& path, const std::string& what);
  const std::vector<Claim>& claims() const noexcept { return claims_; }
  /// The inputs' (device, inode): OpenOptions::keep, checked again at each output's commit().
  std::vector<std::pair<unsigned long long, unsigned long long>> input_ids() const {
    std::vector<std::pair<unsigned long long, unsigned long long>> out;
    for (const Claim& c : claims_)
      if (!c.output && c.id.exists) out.emplace_back(c.id.dev, c.id.ino);
    return out;
  }

 private:
  std::vector<Claim> claims_;
};

}  // namespace wmr::io
