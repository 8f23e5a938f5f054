// The tracking output shared by both controllers (Section 3): the point P at
// distance C ahead of M follows the target D.
//   zeta = R^T (p_D - p_M)                                    eq. (16)
//   zeta_dd = h v' + Psi1 + Psi2                              eq. (17), h as corrected
//   e = zeta - [C; 0],  s = edot + Lambda e                   eq. (18)
//   kappa = h^-1 (Lambda edot + Psi1)                         eq. (19)
//   Psi1 = mu J (zeta_dot + R^T pD_dot) + R^T pD_dd,  mu = r (v1 - v2)/(2b)   (known part)
// det h = -zeta1 r^2/(2b): h is singular at zeta1 = 0 (Remark 2).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "wmr/config_error.hpp"
#include "wmr/field.hpp"
#include "wmr/paper_values.hpp"
#include "wmr/status.hpp"
#include "wmr/trajectory.hpp"
#include "wmr/types.hpp"

namespace wmr {

/// What the controller measures (docs/MODEL.md, "Measurements"): the pose of M,
/// its rate (e.g. differentiated localisation: it contains the slip), and the
/// wheel rates from the encoders. Never the slips or tau_d.
template <class Scalar>
struct Measurement {
  Vector3<Scalar> pose = Vector3<Scalar>::Zero();       ///< x_M, y_M, theta
  Vector3<Scalar> pose_rate = Vector3<Scalar>::Zero();  ///< x_M', y_M', theta'
  WheelRates<Scalar> wheel_rates = WheelRates<Scalar>::Zero();
  /// Optional: (cos, sin) of the heading `heading_of`, from a producer that has
  /// them already (SlippingSimulator::measure()). compute_tracking() takes them
  /// only while pose[2] has exactly the bits of heading_of (a filter that
  /// changes the heading makes it compute its own), so they never change a result.
  Vector2<Scalar> heading_cs = Vector2<Scalar>(Scalar(1), Scalar(0));
  Scalar heading_of{0};
  bool has_heading{false};
};

/// Where the controller takes zeta_dot from.
enum class ZetaDotSource {
  PoseRate,  ///< zeta_dot = w J zeta + R^T (pD_dot - pM_dot) from the measured pose rate (default)
  Encoders,  ///< zeta_dot = h v + R^T pD_dot: encoders only, blind to slip
};

/// The reaching gain K = diag(K1, K2) of s' = -K s, eq. (29): declared alike by
/// every law that has one (the ASMC, FL, FL-I, the boundary-layer SMC), one
/// option for all of them (field.hpp).
inline constexpr FieldSpec kGainKSpec{
    "gain-k", "K1 [K2]", "K", "1/s", "K = diag(K1, K2) of eq. (29)", 0, 1e6, true, 0.6, 600, true, nullptr, 2};

/// Geometry and gains of the tracking output.
template <class Scalar>
struct TrackingConfig {
  Scalar r{Scalar(0.15)};                                                    ///< wheel radius (m)
  Scalar b{Scalar(0.3)};                                                     ///< half wheel separation (m)
  Scalar C{Scalar(paper::kC)};                                               ///< look-ahead distance of P (m)
  Vector2<Scalar> Lambda = Vector2<Scalar>(paper::kLambda, paper::kLambda);  ///< diag(Lambda), eq. (18)
  ZetaDotSource zeta_dot_source = ZetaDotSource::PoseRate;
  Scalar zeta1_floor{Scalar(0.05)};  ///< |zeta1| below this regularises h (sign kept)

  /// Its declared field (field.hpp), read by every controller: Lambda of the
  /// sliding surface (the tools' --lambda; r, b and C come from the robot and the run).
  template <class Self, class Visit>
  static void visit_fields(Self& c, Visit&& visit) {
    visit(c.Lambda,
          FieldSpec{"lambda", "L1 [L2]", "L", "1/s", "Lambda = diag(L1, L2) of the surface s = e' + Lambda e, eq. (18)",
                    0, 1e4, true, 0.2, 50, true, nullptr, 2});
  }

  /// The first problem, or ConfigError::None: r, b > 0, Lambda > 0,
  /// 0 < zeta1_floor < C, all finite.
  ConfigError check() const noexcept {
    const Scalar all[] = {r, b, C, Lambda[0], Lambda[1], zeta1_floor};
    for (Scalar p : all)
      if (!std::isfinite(p)) return ConfigError::NonFinite;
    if (!(r > 0 && b > 0)) return ConfigError::NonPositiveLength;
    if (!(Lambda[0] > 0 && Lambda[1] > 0)) return ConfigError::NonPositiveGain;
    if (!(zeta1_floor > 0)) return ConfigError::NonPositiveBound;
    if (!(C > zeta1_floor)) return ConfigError::LookaheadBelowFloor;
    return ConfigError::None;
  }
};

template <class Scalar>
struct TrackingState {
  Vector2<Scalar> zeta = Vector2<Scalar>::Zero();
  Vector2<Scalar> zeta_dot = Vector2<Scalar>::Zero();
  Vector2<Scalar> e = Vector2<Scalar>::Zero();
  Vector2<Scalar> s = Vector2<Scalar>::Zero();
  Vector2<Scalar> kappa = Vector2<Scalar>::Zero();
  Vector2<Scalar> Psi1 = Vector2<Scalar>::Zero();
  Vector2<Scalar> RT_pD_dot = Vector2<Scalar>::Zero();  ///< R^T pD_dot
  Matrix2<Scalar> h = Matrix2<Scalar>::Zero();
  Matrix2<Scalar> h_inv = Matrix2<Scalar>::Zero();
  Scalar mu{};  ///< r (v1 - v2)/(2b)
};

namespace detail {

/// float(2 pi) = kTwoPiMantissa * 2^-21 (6.28318548f); the mantissa is odd, so
/// no float lies exactly half-way between two multiples of it (no ties).
inline constexpr std::uint32_t kTwoPiMantissa = 0xC90FDBu;

/// 2^(8a) mod kTwoPiMantissa for a = 0..17: with a shift of at most 7 bits
/// (a product below 2^31) they give 2^d mod M for every exponent difference
/// d + 8 i (d <= 125, i <= 2) the reduction below needs (72 bytes of table).
struct Pow256ModTwoPi {
  std::uint32_t v[18];
};
constexpr Pow256ModTwoPi make_pow256_mod_two_pi() noexcept {
  Pow256ModTwoPi t{};
  std::uint64_t p = 1;
  for (int a = 0; a < 18; ++a) {
    t.v[a] = static_cast<std::uint32_t>(p);
    p = (p * 256) % kTwoPiMantissa;
  }
  return t;
}
inline constexpr Pow256ModTwoPi kPow256ModTwoPi = make_pow256_mod_two_pi();

/// std::remainder(x, float(2 pi)) bit for bit, for finite |x| >= 64, in the
/// same dozen integer operations whatever x is: x = m 2^e with m < 2^24, so
/// x mod (M 2^-21) = ((m 2^(e+21)) mod M) 2^-21 (M = kTwoPiMantissa), with m
/// split into bytes so that every product fits 32 bits:
///   m 2^d mod M = sum_i ((m_i (2^(d+8i) mod M)) mod M), i = 0, 1, 2,
/// and 2^(d+8i) mod M from the 18-entry table of 2^(8a) mod M and a shift.
/// newlib's remainderf instead loops over the exponent difference: ~2,850
/// instructions for a heading of FLT_MAX on a Cortex-M4F (docs/EMBEDDED.md).
inline float remainder_two_pi_far(float x) noexcept {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const std::uint32_t biased = (bits >> 23) & 0xFFu;  // 133..254 here
  const std::uint32_t m = (bits & 0x7FFFFFu) | 0x800000u;
  const int d = static_cast<int>(biased) - 150 + 21;  // 4..125: x = m 2^(biased-150), 2 pi = M 2^-21
  const std::uint32_t* t = kPow256ModTwoPi.v + ((d >> 3) & 15);
  const unsigned sh = static_cast<unsigned>(d) & 7u;
  const std::uint32_t p0 = (t[0] << sh) % kTwoPiMantissa, p1 = (t[1] << sh) % kTwoPiMantissa,
                      p2 = (t[2] << sh) % kTwoPiMantissa;  // 2^d, 2^(d+8), 2^(d+16) mod M
  std::uint32_t r = (m & 0xFFu) * p0 % kTwoPiMantissa + ((m >> 8) & 0xFFu) * p1 % kTwoPiMantissa +
                    (m >> 16) * p2 % kTwoPiMantissa;  // each product < 2^8 M < 2^32, the sum < 3 M
  r %= kTwoPiMantissa;
  // The nearest multiple: r in [0, M); beyond M/2 the next one is nearer.
  const std::int32_t n =
      static_cast<std::int32_t>(r) - (2 * r > kTwoPiMantissa ? static_cast<std::int32_t>(kTwoPiMantissa) : 0);
  const float y = static_cast<float>(n) * 0x1p-21f;  // |n| < 2^23: exact
  return (bits >> 31) ? -y : y;
}

}  // namespace detail

/// An unwrapped heading far from 0 (a robot that has turned many times) makes
/// sin/cos slow on a microcontroller (newlib's float sinf/cosf switch to the
/// long argument reduction above ~201 rad: ~5,900 instead of ~1,800
/// instructions per controller step, see docs/EMBEDDED.md). Headings beyond
/// 32 pi are brought back to [-pi, pi] (the exact remainder by the Scalar's 2 pi,
/// std::remainder's result); smaller ones are left untouched, bit for bit, so
/// results within 16 turns do not change. In float the remainder takes a
/// bounded number of operations for any finite heading, up to FLT_MAX
/// (detail::remainder_two_pi_far); a non-finite heading gives NaN.
template <class Scalar>
inline Scalar wrap_heading(Scalar th) noexcept {
  const Scalar two_pi = Scalar(6.283185307179586476925286766559);
  if (th > Scalar(16) * two_pi || th < Scalar(-16) * two_pi) {
    if constexpr (std::is_same<Scalar, float>::value) {
      return std::isfinite(th) ? detail::remainder_two_pi_far(th) : th - th;  // inf - inf = NaN, as remainder gives
    } else {
      return std::remainder(th, two_pi);
    }
  }
  return th;
}

/// True when every entry of the measurement and the reference is finite.
template <class Scalar>
WMR_INLINE bool all_finite(const Measurement<Scalar>& m, const TrajectoryPoint<Scalar>& ref) noexcept {
  return finite_all(m.pose) && finite_all(m.pose_rate) && finite_all(m.wheel_rates) && finite_all(ref.p) &&
         finite_all(ref.pd) && finite_all(ref.pdd);
}

/// The target seen from the robot: zeta (eq. 16), R^T p_D' and e (eq. 18);
/// the other members are left as they are. The first part of
/// compute_tracking(), and all the any-start supervisor reads (recovery.hpp)
/// for a law that needs no more (backstepping, pure pursuit). `c`, `s`
/// are cos and sin of the heading.
template <class Scalar>
WMR_INLINE void set_target_view(const TrackingConfig<Scalar>& cfg, const Measurement<Scalar>& m,
                                const TrajectoryPoint<Scalar>& ref, TrackingState<Scalar>& ts, Scalar c,
                                Scalar s) noexcept {
  const Scalar dx = ref.p[0] - m.pose[0], dy = ref.p[1] - m.pose[1];
  ts.zeta << c * dx + s * dy, -s * dx + c * dy;
  ts.RT_pD_dot << c * ref.pd[0] + s * ref.pd[1], -s * ref.pd[0] + c * ref.pd[1];
  ts.e << ts.zeta[0] - cfg.C, ts.zeta[1];
}

/// Compute zeta, h, Psi1, s and kappa. Sets Fault::SingularH when |zeta1| is
/// below its floor (h is then built with zeta1 = +-floor, so h^-1 stays bounded).
/// `c`, `s` are cos and sin of m.pose[2] (callers that have them already).
template <class Scalar>
inline void compute_tracking(const TrackingConfig<Scalar>& cfg, const Measurement<Scalar>& m,
                             const TrajectoryPoint<Scalar>& ref, TrackingState<Scalar>& ts, StepStatus& status,
                             Scalar c, Scalar s) noexcept {
  set_target_view(cfg, m, ref, ts, c, s);  // zeta of eq. (16), R^T p_D', e of eq. (18)
  const Vector2<Scalar> RT_pD_dd(c * ref.pdd[0] + s * ref.pdd[1], -s * ref.pdd[0] + c * ref.pdd[1]);
  const Scalar v1 = m.wheel_rates[0], v2 = m.wheel_rates[1];
  const Scalar half_r = cfg.r / Scalar(2), inv_b = Scalar(1) / cfg.b;
  ts.mu = cfg.r * (v1 - v2) / (Scalar(2) * cfg.b);

  // h of eq. (17), corrected: h = [[(z2/b - 1) r/2, -(z2/b + 1) r/2], [-z1 r/(2b), z1 r/(2b)]]
  const Scalar z2b = ts.zeta[1] * inv_b;
  ts.h(0, 0) = (z2b - Scalar(1)) * half_r;
  ts.h(0, 1) = -(z2b + Scalar(1)) * half_r;
  ts.h(1, 0) = -ts.zeta[0] * half_r * inv_b;
  ts.h(1, 1) = ts.zeta[0] * half_r * inv_b;

  if (cfg.zeta_dot_source == ZetaDotSource::PoseRate) {
    const Vector2<Scalar> RT_pM_dot(c * m.pose_rate[0] + s * m.pose_rate[1], -s * m.pose_rate[0] + c * m.pose_rate[1]);
    ts.zeta_dot = m.pose_rate[2] * apply_J(ts.zeta) + ts.RT_pD_dot - RT_pM_dot;
  } else {
    ts.zeta_dot = ts.h * m.wheel_rates + ts.RT_pD_dot;
  }

  // h^-1 in closed form; det h = -zeta1 r^2/(2b). Regularise near zeta1 = 0.
  Scalar z1 = ts.zeta[0];
  if (!(z1 >= cfg.zeta1_floor || z1 <= -cfg.zeta1_floor)) {
    z1 = (z1 < Scalar(0)) ? -cfg.zeta1_floor : cfg.zeta1_floor;
    status.set(Fault::SingularH);
  }
  const Scalar h10 = -z1 * half_r * inv_b, h11 = z1 * half_r * inv_b;
  const Scalar inv_det = Scalar(1) / (ts.h(0, 0) * h11 - ts.h(0, 1) * h10);
  ts.h_inv(0, 0) = h11 * inv_det;
  ts.h_inv(0, 1) = -ts.h(0, 1) * inv_det;
  ts.h_inv(1, 0) = -h10 * inv_det;
  ts.h_inv(1, 1) = ts.h(0, 0) * inv_det;

  ts.Psi1 = ts.mu * apply_J(Vector2<Scalar>(ts.zeta_dot + ts.RT_pD_dot)) + RT_pD_dd;
  const Vector2<Scalar> Le = cfg.Lambda.cwiseProduct(ts.e);
  const Vector2<Scalar> Led = cfg.Lambda.cwiseProduct(ts.zeta_dot);  // edot = zeta_dot
  ts.s = ts.zeta_dot + Le;
  ts.kappa = ts.h_inv * (Led + ts.Psi1);  // eq. (19)
}

template <class Scalar>
WMR_INLINE void compute_tracking(const TrackingConfig<Scalar>& cfg, const Measurement<Scalar>& m,
                                 const TrajectoryPoint<Scalar>& ref, TrackingState<Scalar>& ts,
                                 StepStatus& status) noexcept {
  const Scalar th = wrap_heading(m.pose[2]);
  if (m.has_heading && std::memcmp(&th, &m.heading_of, sizeof(Scalar)) == 0) {  // the producer's cos/sin of th
    compute_tracking(cfg, m, ref, ts, status, m.heading_cs[0], m.heading_cs[1]);
    return;
  }
  compute_tracking(cfg, m, ref, ts, status, Scalar(std::cos(th)), Scalar(std::sin(th)));
}

}  // namespace wmr
