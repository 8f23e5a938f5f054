#include "wmr/tools/shared_exogenous.hpp"

#include <cstdint>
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
  constexpr std::uint64_t kEntryBytes = sizeof(ExogenousPhases<Scalar>);
  const ExogenousPhaseKey<Scalar> key = plant.model().phase_key();
  Slot<Scalar>* slot = nullptr;
  std::size_t entries = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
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
    if (slot->state == State::Ready) {
      if (plant.replay_exogenous(&slot->recording)) ++replays_;
      return;
    }
    if (slot->state != State::Seen) return;  // being recorded by another run, or refused: compute
    // The second sighting: this run records (two evaluations a step and the start), within the budget,
    // counted in 64 bits whatever size_t is.
    const std::uint64_t n = 2 * static_cast<std::uint64_t>(steps) + 1;  // steps < 2^63
    if (static_cast<std::uint64_t>(steps) > kBudgetBytes || n > (kBudgetBytes - bytes_) / kEntryBytes) {
      slot->state = State::Refused;
      return;
    }
    entries = static_cast<std::size_t>(n);
    bytes_ += entries * kEntryBytes;  // reserved now: two recordings at once never pass the budget together
    slot->state = State::Recording;
  }
  // Outside the lock: the other threads go on (their runs of this key compute meanwhile).
  std::unique_ptr<ExogenousPhases<Scalar>[]> storage(new (std::nothrow) ExogenousPhases<Scalar>[entries]);
  ExogenousRecording<Scalar> recording(storage.get(), storage ? entries : 0);
  if (storage) plant.record_exogenous(recording, steps);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!storage) {
    bytes_ -= entries * kEntryBytes;
    slot->state = State::Refused;
    return;
  }
  slot->storage = std::move(storage);
  slot->recording = recording;  // the same storage: the entries stay where they were written
  slot->state = State::Ready;
  ++recordings_;
  if (plant.replay_exogenous(&slot->recording)) ++replays_;
}

}  // namespace tools
}  // namespace wmr
