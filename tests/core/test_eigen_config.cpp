// eigen_config.hpp: with the hook on (WMR_EIGEN_ASSERT_HOOK=1 forces it on
// this host, as bare metal has it by default) and NDEBUG off, a failed Eigen
// assertion reaches WMR_ASSERT_FAILED with the expression, the file and the
// line, and nothing else does. Here the hook records and throws (a test may;
// a board's hook resets or traps).
#undef NDEBUG
#define WMR_EIGEN_ASSERT_HOOK 1
#include <stdexcept>
#include <string>

namespace {
struct AssertFailed : std::runtime_error {
  AssertFailed(const char* expr, const char* file, int line)
      : std::runtime_error(std::string(expr) + " at " + file + ":" + std::to_string(line)) {}
};
int g_hook_calls = 0;
[[noreturn]] void on_assert(const char* expr, const char* file, int line) {
  ++g_hook_calls;
  throw AssertFailed(expr, file, line);
}
}  // namespace
#define WMR_ASSERT_FAILED(expr, file, line) on_assert(expr, file, line)
#include "wmr/types.hpp"

#include <catch2/catch.hpp>

#include "wmr/asmc.hpp"
#include "wmr/paper.hpp"

TEST_CASE("with the hook, Eigen's failed asserts call WMR_ASSERT_FAILED (expression and file given)") {
  STATIC_REQUIRE(WMR_EIGEN_ASSERT_HOOKED == 1);
  wmr::Vector2<double> v(1.0, 2.0);
  volatile int i = 2;  // out of range: Eigen's index check
  g_hook_calls = 0;
  try {
    v(i) = 3.0;
    FAIL("an index out of range passed Eigen's assert");
  } catch (const AssertFailed& e) {
    const std::string what = e.what();
    CHECK(what.find("index") != std::string::npos);  // Eigen's own condition, as written
    CHECK(what.find("Eigen") != std::string::npos);  // the header it stands in
    CHECK(g_hook_calls == 1);
  }
  CHECK(v(0) == 1.0);  // nothing was written
  CHECK(v(1) == 2.0);
}

TEST_CASE("a whole ASMC run with asserts on never calls the hook") {
  g_hook_calls = 0;
  wmr::Asmc<float> asmc(wmr::paper::asmc_config<float>());
  auto plant = wmr::paper::plant<float>();
  const auto target = wmr::paper::example2<float>();
  wmr::ControlOutput<float> out;
  for (int k = 0; k < 2000; ++k) {
    (void)asmc.step(plant.measure(), target(float(k) * 1e-3f), out);
    plant.advance(out.tau);
  }
  CHECK(g_hook_calls == 0);
  CHECK(std::isfinite(out.tau[0]));
  CHECK(std::isfinite(out.tau[1]));
}
