// The exogenous signals' phases (slip.hpp SlipPhase, disturbance.hpp
// DisturbancePhase: every sin, cos and tanh the slips and tau_d need) that one
// SlippingWmr computed at each of its evaluations, in order, for others to
// replay (issue 27 item 2). The phases are functions of time and of the
// profiles' frequencies, windows and the RK4 stage shift alone, not of the
// robot's state, the amplitudes or the scales: every scenario of a Monte Carlo
// over start poses, noise and disturbance scales has the same ones. A plant
// that replays a recording made under the same ExogenousPhaseKey gets, bit for
// bit, what it would compute (the recording IS that computation, made once),
// and computes again from the first time that differs (an earlier end, a reset,
// another dt), from the state the recording had there: exact in every case.
// Storage is the caller's (no allocation here); the tools share one recording
// read-only between a batch's threads (src/wmr/tools/shared_exogenous.hpp).
#pragma once

#include <cstddef>
#include <cstring>

#include "wmr/disturbance.hpp"
#include "wmr/slip.hpp"

namespace wmr {

/// What a SlippingWmr's phases depend on (SlipProfile::phase_key,
/// Disturbance::phase_key, the stage shift h), compared by bits: two plants
/// with equal keys evaluated at the same times in the same order compute the
/// same phases.
template <class Scalar>
struct ExogenousPhaseKey {
  static constexpr int kSlip = 11, kDisturbance = 5, kSize = 1 + kSlip + kDisturbance;
  Scalar v[kSize]{};
  bool operator==(const ExogenousPhaseKey& o) const noexcept { return std::memcmp(v, o.v, sizeof v) == 0; }
  bool operator!=(const ExogenousPhaseKey& o) const noexcept { return !(*this == o); }
};

/// One evaluation: the time and the phases computed there.
template <class Scalar>
struct ExogenousPhases {
  Scalar t{};
  SlipPhase<Scalar> slip{};
  DisturbancePhase<Scalar> dist{};
};

/// A sequence of evaluations over caller-owned storage of `capacity` entries
/// (SlippingSimulator needs two a control step: RK4's mid-point and its end,
/// which is the next step's start). Filled by SlippingSimulator::record_exogenous,
/// then only read.
template <class Scalar>
class ExogenousRecording {
 public:
  using Entry = ExogenousPhases<Scalar>;
  ExogenousRecording() noexcept = default;
  ExogenousRecording(Entry* storage, std::size_t capacity) noexcept
      : data_(storage), capacity_(storage ? capacity : 0) {}

  const ExogenousPhaseKey<Scalar>& key() const noexcept { return key_; }
  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return capacity_; }
  const Entry& operator[](std::size_t i) const noexcept { return data_[i]; }

  /// Entry i when it was made at time t (the same bits), else null.
  const Entry* at(std::size_t i, Scalar t) const noexcept {
    if (i >= size_ || std::memcmp(&data_[i].t, &t, sizeof(Scalar)) != 0) return nullptr;
    return &data_[i];
  }

  // ---- for the recording plant (SlippingWmr) ----
  void start(const ExogenousPhaseKey<Scalar>& key) noexcept {
    key_ = key;
    size_ = 0;
  }
  /// Appends while there is room; a full recording ends there (replays compute on).
  void push(Scalar t, const SlipPhase<Scalar>& slip, const DisturbancePhase<Scalar>& dist) noexcept {
    if (size_ >= capacity_) return;
    data_[size_].t = t;
    data_[size_].slip = slip;
    data_[size_].dist = dist;
    ++size_;
  }

 private:
  Entry* data_ = nullptr;
  std::size_t capacity_ = 0, size_ = 0;
  ExogenousPhaseKey<Scalar> key_{};
};

}  // namespace wmr
