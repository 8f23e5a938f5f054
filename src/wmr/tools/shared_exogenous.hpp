// The exogenous phases a batch's scenarios have in common (issue 27 item 2):
// the slips' and tau_d's sin, cos and tanh are functions of time and of the
// profiles' frequencies and windows only (include/wmr/exogenous_recording.hpp),
// so every scenario of a plan that varies start poses, noise, gains or
// disturbance scales evaluates the same ones. SharedExogenous records them once
// per phase key, when a key is seen the second time (a key met once costs
// nothing; the recording costs about what one run's slips and tau_d cost, so a
// key seen twice breaks even), and hands the recording read-only to every later
// paper-plant run of that key on any thread. A replaying run is bit for bit the
// run that computes (tests/tools/test_batch.cpp compares whole batches with and
// without); no result of one scenario is reused for another: only the phases,
// which are the same computation.
// Memory: at most kBudgetBytes of recordings in all (two entries a control step,
// 160 B each in double: 12.8 MB for 40 s at 1 kHz) and kMaxKeys keys; past
// them, runs compute as without. A recording is made outside the lock (other
// runs of its key compute meanwhile). tools::run (batch.cpp) owns one per call
// and names it for its worker threads (Scope).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "wmr/exogenous_recording.hpp"
#include "wmr/simulator.hpp"

namespace wmr {
namespace tools {

class SharedExogenous {
 public:
  static constexpr std::size_t kBudgetBytes = std::size_t(64) << 20;
  static constexpr std::size_t kMaxKeys = 4096;

  SharedExogenous() = default;
  SharedExogenous(const SharedExogenous&) = delete;
  SharedExogenous& operator=(const SharedExogenous&) = delete;

  /// Give `plant`, made for a run of `steps` steps from k = 0, the recording
  /// of its phase key: made now if the key was seen before and the budget
  /// allows (under the lock, once), replayed from its first evaluation on.
  /// Never fails: without a recording the plant computes its phases itself.
  void attach(SlippingSimulator<double>& plant, std::int64_t steps) noexcept;
  void attach(SlippingSimulator<float>& plant, std::int64_t steps) noexcept;

  /// Recordings made, and runs given one (for tests and the report).
  std::size_t recordings() const noexcept;
  std::size_t replays() const noexcept;

  /// The share the runs on this thread use (null: none, every run computes).
  static SharedExogenous* current() noexcept;
  /// Names `share` for this thread's runs while it lives (tools::run's workers).
  class Scope {
   public:
    explicit Scope(SharedExogenous* share) noexcept;
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    SharedExogenous* previous_;
  };

 private:
  enum class State { Seen, Recording, Ready, Refused };  // Refused: over the budget, or no memory
  template <class Scalar>
  struct Slot {
    ExogenousPhaseKey<Scalar> key{};
    State state = State::Seen;  // seen once; recorded on the second sighting
    std::unique_ptr<ExogenousPhases<Scalar>[]> storage;
    ExogenousRecording<Scalar> recording;  // read only once Ready
  };
  template <class Scalar>
  void attach_impl(std::vector<std::unique_ptr<Slot<Scalar>>>& slots, SlippingSimulator<Scalar>& plant,
                   std::int64_t steps) noexcept;

  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<Slot<double>>> double_;
  std::vector<std::unique_ptr<Slot<float>>> float_;
  std::size_t bytes_ = 0, recordings_ = 0, replays_ = 0;
};

}  // namespace tools
}  // namespace wmr
