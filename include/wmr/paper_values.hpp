// The paper's numbers, each written once (Section 4, Table 1): the control
// period, the run's length, the look-ahead C, Mhat's ratio and the gains of
// eq. (14), (18), (29) and (30). Every config's default reads them (asmc.hpp,
// tracking.hpp, the baselines' K, every control period), as do the tools'
// Scenario defaults; paper.hpp builds the paper's whole set-up from them. A
// plain header of numbers, so that any header can include it.
#pragma once

namespace wmr {
namespace paper {

inline constexpr double kDt = 1e-3;        ///< control period = RK4 step (s)
inline constexpr double kDuration = 40.0;  ///< length of a run (s)
inline constexpr double kC = 0.5;          ///< look-ahead of P (m), Table 1
inline constexpr double kMhatRatio = 0.8;  ///< Mhat = 0.8 M
inline constexpr double kK = 6.0;          ///< K = diag(6, 6), eq. (29)
inline constexpr double kLambda = 2.0;     ///< Lambda = diag(2, 2), eq. (18)
inline constexpr double kGamma = 0.005;    ///< tuning gain, eq. (30)
inline constexpr double kSigma = 0.15;     ///< sigma-modification, eq. (30)
inline constexpr int kProductNodes = 1;    ///< N_v of eq. (14)

}  // namespace paper
}  // namespace wmr
