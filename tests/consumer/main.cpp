// Runs one second of the paper's Example 2 through the installed headers.
#include <cstdio>

#include <wmr/wmr.hpp>

int main() {
  using namespace wmr;
  const auto p = RobotParameters<float>::table1();
  ClosedLoop<float, Asmc<float>> loop(SlippingWmr<float>(p, SlipProfile<float>::paper(), Disturbance<float>::paper()),
                                      Asmc<float>(AsmcConfig<float>::from_robot(p)), Trajectory<float>::circle());
  for (int k = 0; k < 1000; ++k) loop.step();
  const float e = loop.last().e.norm();
  std::printf("consumer: |e| after 1 s = %g m\n", static_cast<double>(e));
  return (e > 0.0f && e < 2.5f) ? 0 : 1;
}
