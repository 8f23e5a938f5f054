// libFuzzer harness for the URDF loader: wmr::io::load_urdf_string() on
// arbitrary bytes must never crash, hang, leak or trip a sanitizer, and must
// keep its contract (src/wmr/io/urdf.hpp): either ok with valid parameters and
// two named wheel joints, or not ok with ONE line starting with the source
// name and a default robot. A broken contract aborts (a "crash" to libFuzzer).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "wmr/io/urdf.hpp"

namespace {
[[noreturn]] void contract(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_urdf: contract broken: %s: %s\n", what, detail.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256 * 1024) return -1;  // keep runs fast; URDFs are small
  const std::string xml(reinterpret_cast<const char*>(data), size);
  const wmr::io::UrdfLoadResult r = wmr::io::load_urdf_string(xml, "fuzz.urdf");
  if (r.ok) {
    if (!r.error.empty()) contract("ok with an error message", r.error);
    if (!r.robot.params.valid()) contract("ok with invalid parameters", "");
    if (r.robot.left_wheel_joint.empty() || r.robot.right_wheel_joint.empty())
      contract("ok without wheel joint names", "");
    if (r.robot.left_wheel_joint == r.robot.right_wheel_joint) contract("one joint is both wheels", r.robot.left_wheel_joint);
  } else {
    if (r.error.rfind("fuzz.urdf: ", 0) != 0) contract("error not prefixed by the source name", r.error);
    if (r.error.find('\n') != std::string::npos) contract("error of more than one line", r.error);
    for (char c : r.error)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) contract("control character in the error", r.error);
    // The loader's own "internal error" (an exception it caught), not input quoted in a message.
    if (r.error.rfind("fuzz.urdf: internal error", 0) == 0) contract("internal error", r.error);
    if (!r.robot.warnings.empty()) contract("failed load with warnings", r.robot.warnings.front());
  }
  return 0;
}
