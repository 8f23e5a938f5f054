#include "wmr/tools/shared_exogenous.hpp"

#include <new>

namespace wmr {
namespace tools {

namespace {
thread_local SharedExogenous* t_current = nullptr;
}

SharedExogenous* SharedExogenous::current() noexcept { return t_current; }

SharedExogenous::Scope::Scope(SharedExogenous* share) noexcept : previous_(t_current) { t_current = share; }
SharedExogenous::Scope::~Scope() { t_current = previous_; }

std::size_t SharedExogenous::recordings() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return recordings_;
}

std::size_t SharedExogenous::replays() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return replays_;
}

void SharedExogenous::attach(SlippingSimulator<double>& plant, std::int64_t steps) noexcept {
  attach_impl(double_, plant, steps);
}

void SharedExogenous::attach(SlippingSimulator<float>& plant, std::int64_t steps) noexcept {
  attach_impl(float_, plant, steps);
}

template <class Scalar>
void SharedExogenous::attach_impl(std::vector<std::unique_ptr<Slot<Scalar>>>& slots, SlippingSimulator<Scalar>& plant,
                                  std::int64_t steps) noexcept {
  if (steps <= 0) return;
  const ExogenousPhaseKey<Scalar> key = plant.model().phase_key();
  std::lock_guard<std::mutex> lock(mutex_);
  Slot<Scalar>* slot = nullptr;
  for (const std::unique_ptr<Slot<Scalar>>& s : slots)
    if (s->key == key) {
      slot = s.get();
      break;
    }
  if (!slot) {  // the first sighting: noted (while there is room for keys), nothing recorded
    if (double_.size() + float_.size() >= kMaxKeys) return;
    try {
      slots.push_back(std::make_unique<Slot<Scalar>>());
    } catch (const std::bad_alloc&) {
      return;
    }
    slots.back()->key = key;
    return;
  }
  if (slot->refused) return;
  if (!slot->storage) {  // the second: record (this run's length), within the budget
    // Two evaluations a step (RK4's mid-point and end) and the start.
    const std::size_t entries = 2 * static_cast<std::size_t>(steps) + 1;
    const std::size_t bytes = entries * sizeof(ExogenousPhases<Scalar>);
    if (static_cast<std::uint64_t>(steps) > kBudgetBytes || bytes > kBudgetBytes - bytes_) {
      slot->refused = true;
      return;
    }
    slot->storage.reset(new (std::nothrow) ExogenousPhases<Scalar>[entries]);
    if (!slot->storage) {
      slot->refused = true;
      return;
    }
    bytes_ += bytes;
    slot->recording = ExogenousRecording<Scalar>(slot->storage.get(), entries);
    plant.record_exogenous(slot->recording, steps);
    ++recordings_;
  }
  if (plant.replay_exogenous(&slot->recording)) ++replays_;
}

}  // namespace tools
}  // namespace wmr
