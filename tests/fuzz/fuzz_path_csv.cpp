// libFuzzer harness for the path CSV reader (--traj file:PATH, issue 26):
// wmr::read_path_text() on arbitrary bytes never crashes, hangs or trips a
// sanitizer, and keeps its contract (src/wmr/tools/path_file.hpp): either ok
// with at least kPathMinRows samples, strictly increasing t at least
// kPathMinSpacing apart, finite coordinates within 1e6 m and no segment
// faster than kPathMaxSpeed; or one printable line naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "wmr/tools/path_file.hpp"

namespace {
[[noreturn]] void contract(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_path_csv: contract broken: %s: %s\n", what, detail.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256 * 1024) return -1;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const wmr::Result<wmr::PathSamples> r = wmr::read_path_text(text, "fuzz.csv");
  if (!r.ok()) {
    const std::string& e = r.error().message();
    if (e.find("fuzz.csv") == std::string::npos) contract("error does not name the file", e);
    if (e.find('\n') != std::string::npos) contract("error of more than one line", e);
    return 0;
  }
  const wmr::PathSamples& s = r.value();
  if (s.t.size() < wmr::kPathMinRows) contract("ok with too few samples", std::to_string(s.t.size()));
  if (s.x.size() != s.t.size() || s.y.size() != s.t.size()) contract("columns of different lengths", "");
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (!std::isfinite(s.t[i]) || !(std::fabs(s.x[i]) <= 1e6) || !(std::fabs(s.y[i]) <= 1e6))
      contract("a sample out of bounds", std::to_string(i));
    if (i == 0) continue;
    const double dt = s.t[i] - s.t[i - 1];
    if (!(dt >= wmr::kPathMinSpacing)) contract("samples too close", std::to_string(i));
    if (std::hypot(s.x[i] - s.x[i - 1], s.y[i] - s.y[i - 1]) / dt > wmr::kPathMaxSpeed)
      contract("a segment too fast", std::to_string(i));
  }
  return 0;
}
