// Runs one second of the paper's Example 2 through the installed headers, and
// checks the version header against the version the test expects.
#include <cstdio>
#include <cstring>

#include <wmr/version.hpp>
#include <wmr/wmr.hpp>

int main(int argc, char** argv) {
  using namespace wmr;
  if (argc > 1 && std::strcmp(argv[1], wmr::version()) != 0) {
    std::fprintf(stderr, "consumer: wmr::version() is %s, expected %s\n", wmr::version(), argv[1]);
    return 1;
  }
  const auto p = RobotParameters<float>::table1();
  ClosedLoop<float, Asmc<float>> loop(SlippingWmr<float>(p, SlipProfile<float>::paper(), Disturbance<float>::paper()),
                                      Asmc<float>(AsmcConfig<float>::from_robot(p)), Trajectory<float>::circle());
  for (int k = 0; k < 1000; ++k) loop.step();
  const float e = loop.last().e.norm();
  std::printf("consumer: wmr %s, |e| after 1 s = %g m\n", WMR_VERSION_STRING, static_cast<double>(e));
  return (e > 0.0f && e < 2.5f) ? 0 : 1;
}
