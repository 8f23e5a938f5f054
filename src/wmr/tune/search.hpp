// The search of wmr_tune: a bounded derivative-free minimisation of a cost
// over the unit cube u in [0, 1]^n (the tuned options, each mapped to its
// interval by tuning.hpp), with NLopt (Debian's libnlopt-dev, through its C
// interface: no exception crosses it, the objective returns a status):
//
//   1. the start point (the settings the user has, or the defaults) first, so
//      that the result is never worse than what the user had;
//   2. a global phase, CRS2 with local mutation (NLOPT_GN_CRS2_LM; Kaelo and
//      Ali 2006): a population of 10 (n + 1) points, the start among them, that
//      contracts towards the best while mutating around it. It needs no
//      gradient, no smoothness, and survives the cost's steps where a run
//      turns from ok to lost; its randomness is NLopt's own Mersenne twister
//      seeded by --seed (nlopt_srand), so a search is a pure function of the
//      seed and the costs;
//   3. a local phase from the best point, Sbplx (NLOPT_LN_SBPLX; Rowan's
//      subplex, Nelder-Mead on subspaces): it compares costs only, so the
//      steps cannot mislead it as they would BOBYQA's quadratic models.
// The budget (evaluations, or seconds) is shared: a fraction to the global
// phase, the rest to the local one.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace wmr {
namespace tune {

enum class Phase { Start, Global, Local };
const char* to_string(Phase p) noexcept;

struct SearchSettings {
  long long budget = 200;     ///< evaluations in all, the start point's included (>= 1)
  double budget_seconds = 0;  ///< > 0: stop after this much wall time instead (not reproducible)
  std::uint64_t seed = 1;     ///< NLopt's random numbers (CRS2's population)
  double global_share = 0.6;  ///< of the budget, to the global phase
};

/// The cost at `u` (each component in [0, 1]) in phase `phase`; a non-finite
/// cost counts as the largest. Returning false stops the search (interrupted).
using Objective = std::function<bool(const std::vector<double>& u, Phase phase, double& cost)>;

struct SearchResult {
  std::vector<double> best_u;
  double best_cost = 0;
  long long evaluations = 0;
  bool stopped = false;  ///< the objective asked to stop
};

/// Minimise `f` from `u0` (n = u0.size() >= 1 components, each in [0, 1]).
SearchResult search(const std::vector<double>& u0, const SearchSettings& settings, const Objective& f);

}  // namespace tune
}  // namespace wmr
