// The cross consumer linked as a board links it: no start files, none of the C
// library's system calls, no heap (tests/consumer/run.cmake, route cross). The
// entry runs consumer_step (step.cpp) at 1 kHz on a crude stand-in for the
// robot; the static constructors that init() and reset() the controller are
// kept by the link (.init_array). A reference to _sbrk, _exit, _write or
// __assert_func (a heap, an exit, stdio, the C library's assert) leaves an
// undefined symbol and fails the link; the test then reads the image's symbols.
extern "C" int consumer_step(const float pose[3], const float pose_rate[3], const float wheel_rates[2], float t,
                             float tau[2]);

extern "C" [[noreturn]] void consumer_reset() {
  float pose[3] = {0.0f, 0.0f, 0.0f};
  float pose_rate[3] = {0.0f, 0.0f, 0.0f};
  float wheel_rates[2] = {0.0f, 0.0f};
  float tau[2] = {0.0f, 0.0f};
  for (unsigned k = 0;; ++k) {
    consumer_step(pose, pose_rate, wheel_rates, static_cast<float>(k) * 1e-3f, tau);
    wheel_rates[0] += 1e-3f * tau[0];  // a wheel of unit inertia
    wheel_rates[1] += 1e-3f * tau[1];
    pose_rate[0] = 0.075f * (wheel_rates[0] + wheel_rates[1]);
    pose[0] += 1e-3f * pose_rate[0];
  }
}
