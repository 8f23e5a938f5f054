// See waypoints.hpp.
#include "wmr/tools/waypoints.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <tuple>
#include <vector>

#include "wmr/spline_path.hpp"

namespace wmr {
namespace {

constexpr double kStep = 0.005;  ///< m of chord length between samples
constexpr std::size_t kMaxSamples = 200000;
constexpr double kKeepEvery = 0.01;  ///< s between the samples of the time spline
constexpr double kJerkWindow = 0.2;  ///< s: the speed's moving average (the jerk limit a / 0.2 s)

/// A cubic spline's second derivatives (moments) at both ends of each interval i (knots u[i],
/// u[i+1]): ml[i], mr[i]. Equal where the spline is C2 at a knot; apart at a knot with a heading,
/// where it is C1 (the given direction) and its curvature may jump.
struct Moments {
  std::vector<double> ml, mr;
};

/// x(u) on interval i of a cubic spline (knots u, values v, moments m), its first and second derivatives.
void eval(const std::vector<double>& u, const std::vector<double>& v, const Moments& m, std::size_t i, double uu,
          double& f, double& d1, double& d2) {
  const double h = u[i + 1] - u[i], a = (u[i + 1] - uu) / h, b = (uu - u[i]) / h;
  const double m0 = m.ml[i], m1 = m.mr[i];
  f = a * v[i] + b * v[i + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6;
  d1 = (v[i + 1] - v[i]) / h + (-(3 * a * a - 1) * m0 + (3 * b * b - 1) * m1) * h / 6;
  d2 = a * m0 + b * m1;
}

/// The spline of v in u through every knot: natural (zero moment) at the path's ends, and, where
/// `slope` is given (not NaN), clamped there to dv/du = slope: the path is split at those knots
/// into pieces, each a cubic spline C2 inside, with the given slope at its clamped ends. No slope
/// given anywhere: the natural spline (natural_spline_moments, the same bits).
Moments spline_moments(const std::vector<double>& u, const std::vector<double>& v, const std::vector<double>& slope) {
  const std::size_t n = u.size();
  Moments out{std::vector<double>(n - 1), std::vector<double>(n - 1)};
  if (std::all_of(slope.begin(), slope.end(), [](double d) { return std::isnan(d); })) {
    std::vector<double> M(n), scratch(n);
    natural_spline_moments(u.data(), v.data(), n, M.data(), scratch.data());
    for (std::size_t i = 0; i + 1 < n; ++i) {
      out.ml[i] = M[i];
      out.mr[i] = M[i + 1];
    }
    return out;
  }
  std::vector<double> lo(n), di(n), up(n), r(n), M(n);
  for (std::size_t a = 0; a + 1 < n;) {
    std::size_t b = a + 1;  // the piece [a, b]: up to the next knot with a slope, or the end
    while (b + 1 < n && std::isnan(slope[b])) ++b;
    for (std::size_t i = a; i <= b; ++i) {  // row i of the piece's tridiagonal system
      lo[i] = up[i] = 0;
      if (i == a || i == b) {
        const bool clamped = !std::isnan(slope[i]);
        const double h = i == a ? u[a + 1] - u[a] : u[b] - u[b - 1];
        const double chord = i == a ? (v[a + 1] - v[a]) / h : (v[b] - v[b - 1]) / h;
        di[i] = clamped ? 2 * h : 1;
        (i == a ? up[i] : lo[i]) = clamped ? h : 0;
        r[i] = clamped ? 6 * (i == a ? chord - slope[a] : slope[b] - chord) : 0;
      } else {
        const double h0 = u[i] - u[i - 1], h1 = u[i + 1] - u[i];
        lo[i] = h0;
        di[i] = 2 * (h0 + h1);
        up[i] = h1;
        r[i] = 6 * ((v[i + 1] - v[i]) / h1 - (v[i] - v[i - 1]) / h0);
      }
    }
    for (std::size_t i = a + 1; i <= b; ++i) {  // Thomas: diagonally dominant, no pivoting
      const double f = lo[i] / di[i - 1];
      di[i] -= f * up[i - 1];
      r[i] -= f * r[i - 1];
    }
    M[b] = r[b] / di[b];
    for (std::size_t i = b; i-- > a;) M[i] = (r[i] - up[i] * M[i + 1]) / di[i];
    for (std::size_t i = a; i < b; ++i) {
      out.ml[i] = M[i];
      out.mr[i] = M[i + 1];
    }
    a = b;
  }
  return out;
}

}  // namespace

Result<PathSamples> time_waypoints(const PathSamples& w, double v_max, double a_max, const std::string& where) {
  const std::size_t n = w.x.size();
  if (!w.waypoints || n < kWaypointMinRows) return Error(where + ": fewer than 2 waypoints");
  if (!(v_max > 0 && std::isfinite(v_max)) || !(a_max > 0 && std::isfinite(a_max)))
    return Error(where + ": --path-speed and --path-accel must be positive");
  // 1. Chord length and the spline in it.
  std::vector<double> u(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) u[i] = u[i - 1] + std::hypot(w.x[i] - w.x[i - 1], w.y[i] - w.y[i - 1]);
  // The heading column: the curve's unit tangent there (u is close to arc length).
  std::vector<double> sx(n, std::numeric_limits<double>::quiet_NaN()), sy(sx);
  for (std::size_t i = 0; i < n && i < w.heading.size(); ++i)
    if (!std::isnan(w.heading[i])) {
      sx[i] = std::cos(w.heading[i]);
      sy[i] = std::sin(w.heading[i]);
    }
  const Moments mx = spline_moments(u, w.x, sx), my = spline_moments(u, w.y, sy);
  const double total = u.back();
  const std::size_t m = std::min(kMaxSamples, std::max<std::size_t>(2 * n, static_cast<std::size_t>(total / kStep)));
  // 2. Samples: position, arc length, the speed cap.
  std::vector<double> px(m + 1), py(m + 1), uk(m + 1), ds(m + 1, 0.0), cap(m + 1, v_max);
  std::size_t seg = 0;
  for (std::size_t k = 0; k <= m; ++k) {
    const double uu = total * static_cast<double>(k) / static_cast<double>(m);
    while (seg + 2 < n && uu > u[seg + 1]) ++seg;
    double x, x1, x2, y, y1, y2;
    eval(u, w.x, mx, seg, uu, x, x1, x2);
    eval(u, w.y, my, seg, uu, y, y1, y2);
    px[k] = x;
    py[k] = y;
    uk[k] = uu;
    if (k > 0) ds[k] = std::hypot(px[k] - px[k - 1], py[k] - py[k - 1]);
    const double speed_u = std::hypot(x1, y1);
    const double kappa = speed_u > 1e-12 ? std::fabs(x1 * y2 - y1 * x2) / (speed_u * speed_u * speed_u) : 1e12;
    if (kappa > 0) cap[k] = std::min(cap[k], std::sqrt(a_max / kappa));
  }
  // The speed column: at the sample nearest each waypoint that gives one.
  for (std::size_t i = 0; i < n; ++i) {
    if (i >= w.speed.size() || std::isnan(w.speed[i])) continue;
    const std::size_t k = static_cast<std::size_t>(std::llround(u[i] / total * static_cast<double>(m)));
    cap[std::min(k, m)] = std::min(cap[std::min(k, m)], w.speed[i]);
  }
  // Each cap held over the distance the jerk limit's window spans (step 6):
  // the speed averaged there then stays within it. A sliding minimum over
  // +-R of arc length, R = v_max * kJerkWindow / 2.
  {
    std::vector<double> S(m + 1, 0.0);
    for (std::size_t k = 1; k <= m; ++k) S[k] = S[k - 1] + ds[k];
    const double R = v_max * kJerkWindow / 2;
    std::vector<double> held(m + 1);
    std::deque<std::size_t> q;  // indices of increasing cap within the window
    std::size_t hi = 0;
    for (std::size_t k = 0; k <= m; ++k) {
      while (hi <= m && S[hi] <= S[k] + R) {
        while (!q.empty() && cap[q.back()] >= cap[hi]) q.pop_back();
        q.push_back(hi++);
      }
      while (S[q.front()] < S[k] - R) q.pop_front();
      held[k] = cap[q.front()];
    }
    cap.swap(held);
  }
  // 3. The two passes, from rest to rest.
  std::vector<double> v(cap);
  v[0] = 0;
  for (std::size_t k = 1; k <= m; ++k) v[k] = std::min(v[k], std::sqrt(v[k - 1] * v[k - 1] + 2 * a_max * ds[k]));
  v[m] = 0;
  for (std::size_t k = m; k-- > 0;) v[k] = std::min(v[k], std::sqrt(v[k + 1] * v[k + 1] + 2 * a_max * ds[k + 1]));
  // 4. Times at the samples.
  std::vector<double> tk(m + 1, 0.0);
  for (std::size_t k = 1; k <= m; ++k) {
    const double vs = v[k - 1] + v[k];
    if (!(vs > 0)) return Error(where + ": the path stops between two samples (a cusp the timing cannot pass)");
    tk[k] = tk[k - 1] + 2 * ds[k] / vs;
  }
  // 5. The distance along the path every 10 ms (finer for a path shorter than
  // 30 ms): within a sample interval the acceleration is constant, so the
  // distance at time tau is v_k tau + a_k tau^2 / 2.
  const double total_t = tk[m];
  // Refused before anything that size is allocated: at most kPathMaxRows samples of 10 ms.
  if (!(total_t / kKeepEvery < static_cast<double>(kPathMaxRows) - kJerkWindow / kKeepEvery - 4))
    return Error(where + ": timed, the path takes " + std::to_string(static_cast<long long>(total_t)) +
                 " s, more than the 2,000,000 samples of 10 ms a path may have: raise --path-speed or shorten it");
  const std::size_t intervals = std::max<std::size_t>(3, static_cast<std::size_t>(std::ceil(total_t / kKeepEvery)));
  const double dt = total_t / static_cast<double>(intervals);
  std::vector<double> S(m + 1, 0.0);  // arc length at the samples
  for (std::size_t k = 1; k <= m; ++k) S[k] = S[k - 1] + ds[k];
  std::vector<double> dist(intervals + 1, 0.0);
  for (std::size_t j = 0, k = 0; j <= intervals; ++j) {
    const double t = j == intervals ? total_t : static_cast<double>(j) * dt;
    while (k + 1 < m && tk[k + 1] <= t) ++k;
    const double tau = t - tk[k], h = ds[k + 1];
    const double acc = h > 0 ? (v[k + 1] * v[k + 1] - v[k] * v[k]) / (2 * h) : 0;
    dist[j] = S[k] + std::clamp(v[k] * tau + 0.5 * acc * tau * tau, 0.0, h);
  }
  // 6. Jerk limited: the speed averaged over a moving window of kJerkWindow
  // (0.2 s; the rests before and after count as zero speed). An average of
  // speeds within [0, v] whose changes are at most a per second stays within
  // both bounds, and the acceleration's steps become ramps over the window
  // (jerk at most a / 0.2 s), so the time spline through the samples (C2)
  // meets a smooth profile instead of ringing at a trapezoid's corners. The
  // path takes one window longer (0.2 s).
  const std::size_t window = std::max<std::size_t>(
      1, std::min<std::size_t>(intervals / 3, static_cast<std::size_t>(std::llround(kJerkWindow / dt))));
  std::vector<double> speed(intervals);
  for (std::size_t j = 0; j < intervals; ++j) speed[j] = (dist[j + 1] - dist[j]) / dt;
  const std::size_t smoothed = intervals + window - 1;
  PathSamples out;
  double along = 0, sum = 0;
  std::size_t k = 0;
  for (std::size_t i = 0; i <= smoothed; ++i) {
    if (i > 0) {  // the window ending at interval i - 1
      const std::size_t last = i - 1;
      if (last < intervals) sum += speed[last];
      if (last >= window && last - window < intervals) sum -= speed[last - window];
      along = std::min(S[m], along + sum / static_cast<double>(window) * dt);
    }
    if (i == smoothed) along = S[m];
    // Arc length -> the curve's parameter u (linear between samples 5 mm apart), then the
    // curve itself (not the chord between samples: its kinks, microns apart, would become
    // the time spline's acceleration noise).
    while (k + 1 < m && S[k + 1] <= along) ++k;
    const double h = ds[k + 1];
    const double f = h > 0 ? std::clamp((along - S[k]) / h, 0.0, 1.0) : 0;
    const double uu = uk[k] + f * (uk[k + 1] - uk[k]);
    std::size_t seg_i = 0;
    while (seg_i + 2 < n && uu > u[seg_i + 1]) ++seg_i;
    double x, x1, x2, y, y1, y2;
    eval(u, w.x, mx, seg_i, uu, x, x1, x2);
    eval(u, w.y, my, seg_i, uu, y, y1, y2);
    out.t.push_back(static_cast<double>(i) * dt);
    out.x.push_back(x);
    out.y.push_back(y);
  }
  if (out.t.size() > kPathMaxRows)
    return Error(where + ": timed, the path takes " + std::to_string(static_cast<long long>(out.t.back())) +
                 " s, more than the 2,000,000 samples of 10 ms a path may have: raise --path-speed");
  for (std::size_t k = 1; k < out.t.size(); ++k) {
    const double sp = std::hypot(out.x[k] - out.x[k - 1], out.y[k] - out.y[k - 1]) / (out.t[k] - out.t[k - 1]);
    if (sp > out.peak_speed) {
      out.peak_speed = sp;
      out.peak_line = k;
    }
  }
  return out;
}

Result<std::shared_ptr<const PathSamples>> load_timed_path(const std::string& path, double v_max, double a_max) {
  Result<std::shared_ptr<const PathSamples>> raw = load_path_cached(path);
  if (!raw.ok() || !raw.value()->waypoints) return raw;
  struct Entry {
    std::shared_ptr<const PathSamples> raw, timed;  // timed from raw: a rewritten file is another raw
  };
  static std::mutex mu;
  static std::map<std::tuple<std::string, double, double>, Entry> timed;
  std::lock_guard<std::mutex> lock(mu);
  const auto key = std::make_tuple(path, v_max, a_max);
  if (const auto it = timed.find(key); it != timed.end() && it->second.raw == raw.value()) return it->second.timed;
  Result<PathSamples> r = time_waypoints(*raw.value(), v_max, a_max, "--traj file:" + path);
  if (!r.ok()) return r.error();
  auto p = std::make_shared<const PathSamples>(std::move(r).value());
  if (timed.size() > 256) timed.clear();
  timed[key] = Entry{raw.value(), p};
  return p;
}

}  // namespace wmr
