#include "wmr/tune/search.hpp"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace wmr {
namespace tune {

const char* to_string(Phase p) noexcept {
  switch (p) {
    case Phase::Start: return "start";
    case Phase::Global: return "global";
    case Phase::Local: return "local";
  }
  return "?";
}

namespace {

/// A non-finite cost is the largest finite one: NLopt's algorithms need an order.
constexpr double kWorst = std::numeric_limits<double>::max();

struct Context {
  const Objective* f;
  Phase phase;
  SearchResult* result;
  nlopt_opt opt;
  long long left;  ///< evaluations this phase may still make
  std::vector<double> u;
};

double call(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only: never asked for
  Context& c = *static_cast<Context*>(data);
  if (c.left <= 0 || c.result->stopped) {  // NLopt's maxeval is the same bound; CRS2 fills its population unstopped
    nlopt_force_stop(c.opt);
    return kWorst;
  }
  c.u.assign(x, x + n);
  for (double& v : c.u) v = std::min(1.0, std::max(0.0, v));  // the bounds, exactly
  double cost = kWorst;
  if (!(*c.f)(c.u, c.phase, cost)) {
    c.result->stopped = true;
    nlopt_force_stop(c.opt);
    return kWorst;
  }
  if (!std::isfinite(cost)) cost = kWorst;
  --c.left;
  ++c.result->evaluations;
  if (cost < c.result->best_cost) {
    c.result->best_cost = cost;
    c.result->best_u = c.u;
  }
  return cost;
}

/// One NLopt phase from `x` with at most `evals` evaluations (or `seconds` > 0 of wall time).
void phase(nlopt_algorithm algo, Phase ph, std::vector<double> x, long long evals, double seconds, const Objective& f,
           SearchResult& r) {
  if (evals <= 0 || r.stopped) return;
  const unsigned n = static_cast<unsigned>(x.size());
  nlopt_opt opt = nlopt_create(algo, n);
  if (!opt) return;
  const std::vector<double> lo(n, 0.0), hi(n, 1.0);
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_maxeval(opt, static_cast<int>(std::min<long long>(evals, 1 << 30)));
  if (seconds > 0) nlopt_set_maxtime(opt, seconds);
  if (algo == NLOPT_LN_SBPLX) nlopt_set_initial_step1(opt, 0.05);  // 5% of each interval (a log interval's decade: 12%)
  Context c{&f, ph, &r, opt, evals, {}};
  nlopt_set_min_objective(opt, &call, &c);
  double value = 0;
  nlopt_optimize(opt, x.data(), &value);  // the result is in r (every evaluation is seen by call)
  nlopt_destroy(opt);
}

}  // namespace

SearchResult search(const std::vector<double>& u0, const SearchSettings& s, const Objective& f) {
  SearchResult r;
  r.best_cost = std::numeric_limits<double>::infinity();
  r.best_u = u0;
  // 1. The start point.
  {
    double cost = kWorst;
    if (!f(u0, Phase::Start, cost)) {
      r.stopped = true;
      return r;
    }
    r.evaluations = 1;
    r.best_cost = std::isfinite(cost) ? cost : kWorst;
  }
  const bool timed = s.budget_seconds > 0;
  const auto t0 = std::chrono::steady_clock::now();
  const long long total = timed ? (1LL << 40) : std::max(0LL, s.budget - 1);
  const long long global = timed ? total : static_cast<long long>(std::floor(s.global_share * double(total)));
  // 2. Global: CRS2-LM, seeded (NLopt's generator; nlopt_srand also stops it seeding from the clock).
  nlopt_srand(static_cast<unsigned long>(s.seed));
  phase(NLOPT_GN_CRS2_LM, Phase::Global, u0, global, timed ? s.global_share * s.budget_seconds : 0, f, r);
  // 3. Local: Sbplx from the best point, with what is left.
  const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long long local = timed ? total : total - (r.evaluations - 1);
  if (!timed || used < s.budget_seconds)
    phase(NLOPT_LN_SBPLX, Phase::Local, r.best_u, local, timed ? s.budget_seconds - used : 0, f, r);
  return r;
}

}  // namespace tune
}  // namespace wmr
