// libFuzzer harness for the scenario and plan TOML reader (--config, issue
// 26): wmr::config::read_text() on arbitrary bytes, in both shapes (wmr_sim's
// scenario, wmr_batch's lists), never crashes, hangs or trips a sanitizer;
// each entry it accepts names a key of the option table, and then the table's
// own parse either takes each value or refuses it with one line; a refusal of
// the file is one line naming it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "wmr/tools/config_file.hpp"
#include "wmr/tools/options.hpp"

namespace {
[[noreturn]] void contract(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scenario_toml: contract broken: %s: %s\n", what, detail.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (wmr::config::Shape shape : {wmr::config::Shape::Scalar, wmr::config::Shape::Lists}) {
    const auto r = wmr::config::read_text(text, "fuzz.toml", shape, {"sample", "sample-seed", "tag"});
    if (!r.ok()) {
      const std::string& e = r.error().message();
      if (e.find("fuzz.toml") == std::string::npos) contract("error does not name the file", e);
      if (e.find('\n') != std::string::npos) contract("error of more than one line", e);
      continue;
    }
    for (const wmr::config::Entry& e : r.value()) {
      const wmr::options::Option* o = wmr::options::find(e.key);
      if (o == nullptr) {
        if (e.key != "sample" && e.key != "sample-seed" && e.key != "tag") contract("an unknown key accepted", e.key);
        continue;
      }
      for (const auto& comps : e.values) {
        const auto v = wmr::options::parse(*o, comps);
        if (!v.ok() && v.error().message().find('\n') != std::string::npos)
          contract("a value's error of more than one line", v.error().message());
      }
    }
  }
  return 0;
}
