// Self-recurrent wavelet neural network (SRWNN), eqs. (14)-(15):
//   z_jk = (x_k + rho_jk phi_jk(N-1) - beta_jk) / vs_jk,   phi(z) = -z exp(-z^2/2)
//   y    = sum_j v_j prod_k phi(z_jk) + sum_k a_k x_k
// with the weight vector w = [a, beta, vs, rho, v] (eq. 15) and the analytic
// Jacobian dy/dw used by the tuning law (30). phi(N-1) is the self-feedback
// memory: the wavelet values of the previous control step (0 at start). The
// Jacobian holds it constant (docs/MODEL.md).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "wmr/eigen_config.hpp"  // before Eigen: its asserts routed (Debug without a heap)
#include <Eigen/Core>

#include "wmr/types.hpp"
#include "wmr/random.hpp"

namespace wmr {

enum class WeightInit {
  /// a = 0, v = 0 (zero initial output), beta and vs U[0,1], rho = 0. Default:
  /// the paper's all-U[0,1] choice diverges for most seeds (docs/MODEL.md).
  ZeroOutput,
  /// The paper's choice: every weight U[0,1] except rho = 0. Known to diverge.
  Paper,
};

/// In float, values of magnitude below kFlushTinyFloat = 2^-96 (about 1.3e-29)
/// are set to 0 on the network's hot path (the wavelets, their products, the
/// Jacobian's products and, after each update, the weights): the
/// sigma-modification of eq. (30) drives unused weights toward 0 and the
/// wavelet products of far inputs underflow, and arithmetic on subnormals
/// (below 2^-126) is slow on many CPUs. 2^-96 leaves 30 bits of margin, so the
/// weight update's products (dt Gamma sigma |s| w, about 2^-20 w) stay normal
/// too; such values are below the resolution of any output of order 1e-22 or
/// more. Done in the core, not by the CPU's flush-to-zero mode, so the results
/// are the same on every platform (host and firmware) whatever that mode is.
/// A no-op in double: its results stay bit for bit as before.
constexpr float kFlushTinyFloat = 0x1p-96f;

/// e^x for float x <= 0, in the float core's own arithmetic (no libm): 0 below
/// x = -96 ln 2 (e^x < 2^-96; the caller's flush_tiny zeroes the few results
/// just above it that round below 2^-96). x = k ln 2 + r
/// with k = round(x log2 e) (to nearest even, by the 1.5 2^23 shift) and
/// ln 2 in two parts (the first has 9 significant bits, so k ln2_hi is exact
/// for the |k| <= 96 here): |r| <= ln 2 / 2; e^r by its Taylor polynomial to
/// r^7 (truncation below 0.1 ulp), times 2^k built in the exponent bits.
/// Only +, -, * and bit moves, so the bits are the same on every IEEE float
/// platform (host, Cortex-M with or without FPU); about 30 instructions on a
/// Cortex-M4F against newlib's expf's 61-85. Error: within 2 ulp of e^x
/// (tests/core/test_srwnn.cpp). NaN gives NaN; x > 0 is passed to std::exp.
inline float exp_nonpositive_flushed(float x) noexcept {
  if (!(x <= 0.0f)) return x > 0.0f ? std::exp(x) : x;  // NaN stays NaN
  if (x < -66.542129f) return 0.0f;                     // e^x < 2^-96 (also -inf)
  constexpr float kShift = 12582912.0f;                 // 1.5 2^23: adding it rounds to an integer
  const float kf = (x * 1.44269504088896341f + kShift) - kShift;
  const float r = (x - kf * 0.693359375f) - kf * -2.12194440e-4f;
  const float p =
      1.0f + r * (1.0f + r * (0.5f + r * (1.0f / 6 +
                                          r * (1.0f / 24 + r * (1.0f / 120 + r * (1.0f / 720 + r * (1.0f / 5040)))))));
  const std::int32_t k = static_cast<std::int32_t>(kf);  // -96..0
  const std::uint32_t bits = static_cast<std::uint32_t>(k + 127) << 23;
  float two_k;
  std::memcpy(&two_k, &bits, sizeof two_k);
  return p * two_k;
}

template <class Scalar>
inline Scalar flush_tiny(Scalar v) noexcept {
  if constexpr (std::is_same<Scalar, float>::value) {
    return (v < kFlushTinyFloat && v > -kFlushTinyFloat) ? 0.0f : v;
  } else {
    return v;
  }
}

template <class Scalar, int Inputs, int ProductNodes>
class Srwnn {
  static_assert(Inputs > 0 && ProductNodes > 0, "an SRWNN needs inputs and product nodes");

 public:
  static constexpr int kInputs = Inputs;
  static constexpr int kProductNodes = ProductNodes;
  /// N_i linear weights a, N_i N_v each of beta, vs, rho, and N_v output weights v.
  static constexpr int kWeights = Inputs + 3 * Inputs * ProductNodes + ProductNodes;

  using InputVector = Eigen::Matrix<Scalar, Inputs, 1>;
  using WeightVector = Eigen::Matrix<Scalar, kWeights, 1>;
  /// Row j = product node, column k = input.
  using WaveletMatrix = Eigen::Matrix<Scalar, ProductNodes, Inputs, Eigen::RowMajor>;

  // Offsets of each block in w = [a, beta, vs, rho, v].
  static constexpr int kA = 0;
  static constexpr int kBeta = Inputs;
  static constexpr int kDilation = Inputs + Inputs * ProductNodes;
  static constexpr int kRho = Inputs + 2 * Inputs * ProductNodes;
  static constexpr int kV = Inputs + 3 * Inputs * ProductNodes;

  Srwnn() noexcept {
    weights_.setZero();
    z_.setZero();
    dphi_.setZero();
    reset_memory();
  }

  /// Draw the initial weights from `rng` (in weight-vector order) and clear the memory.
  void initialise(WeightInit scheme, SplitMix64& rng) noexcept {
    weights_.setZero();
    for (int i = kBeta; i < kRho; ++i) weights_[i] = rng.template uniform01<Scalar>();  // beta, vs
    if (scheme == WeightInit::Paper) {
      for (int k = 0; k < Inputs; ++k) weights_[kA + k] = rng.template uniform01<Scalar>();
      for (int j = 0; j < ProductNodes; ++j) weights_[kV + j] = rng.template uniform01<Scalar>();
    }
    reset_memory();
  }

  void reset_memory() noexcept {
    phi_prev_.setZero();
    phi_.setZero();
  }

  /// Eq. (14): output for input x; caches the wavelet layer for gradient().
  WMR_INLINE Scalar forward(const InputVector& x) noexcept {
    x_ = x;
    Scalar y = Scalar(0);
    for (int k = 0; k < Inputs; ++k) y += weights_[kA + k] * x[k];
    for (int j = 0; j < ProductNodes; ++j) {
      Scalar prod = Scalar(1);
      for (int k = 0; k < Inputs; ++k) {
        const int i = j * Inputs + k;
        const Scalar z = (x[k] + weights_[kRho + i] * phi_prev_(j, k) - weights_[kBeta + i]) / weights_[kDilation + i];
        Scalar g;
        if constexpr (std::is_same<Scalar, float>::value)
          g = flush_tiny(exp_nonpositive_flushed(-0.5f * z * z));  // the core's own float exp (above)
        else
          g = std::exp(Scalar(-0.5) * z * z);
        z_(j, k) = z;
        // With g flushed, phi and phi' need none: g >= 2^-96 makes |phi| = |z| g >= 2^-96 unless
        // |z| < 1 (then g > 0.6 and phi is tiny only for a tiny z), and z^2 - 1 is 0 or >= 2^-24.
        phi_(j, k) = -z * g;                    // mother wavelet phi(z) = -z exp(-z^2/2)
        dphi_(j, k) = (z * z - Scalar(1)) * g;  // phi'(z)
        prod = flush_tiny(Scalar(prod * phi_(j, k)));
      }
      P_[j] = prod;
      y += weights_[kV + j] * prod;
    }
    return y;
  }

  /// dy/dw at the point of the last forward() (phi(N-1) held constant):
  ///   dy/da_k = x_k, dy/dv_j = P_j, dy/dbeta_jk = -D_jk/vs_jk,
  ///   dy/dvs_jk = -D_jk z_jk/vs_jk, dy/drho_jk = D_jk phi_jk(N-1)/vs_jk,
  ///   D_jk = v_j phi'(z_jk) prod_{l != k} phi_jl.
  void gradient(WeightVector& g) const noexcept {
    for (int k = 0; k < Inputs; ++k) g[kA + k] = x_[k];
    for (int j = 0; j < ProductNodes; ++j) {
      g[kV + j] = P_[j];
      // prod_{l != k} phi_jl by prefix/suffix products (no division: phi may be 0).
      Scalar prefix[Inputs];
      Scalar run = Scalar(1);
      for (int k = 0; k < Inputs; ++k) {
        prefix[k] = run;
        run = flush_tiny(Scalar(run * phi_(j, k)));
      }
      Scalar suffix = Scalar(1);
      for (int k = Inputs - 1; k >= 0; --k) {
        const int i = j * Inputs + k;
        const Scalar inv_vs = Scalar(1) / weights_[kDilation + i];
        const Scalar D = flush_tiny(Scalar(weights_[kV + j] * prefix[k] * suffix * dphi_(j, k)));
        g[kBeta + i] = -D * inv_vs;
        g[kDilation + i] = -D * z_(j, k) * inv_vs;
        g[kRho + i] = D * phi_prev_(j, k) * inv_vs;
        suffix = flush_tiny(Scalar(suffix * phi_(j, k)));
      }
    }
  }

  /// Float: every weight below kFlushTinyFloat in magnitude to 0 (flush_tiny; call it
  /// after a weight update). Double: nothing.
  void flush_tiny_weights() noexcept {
    if constexpr (std::is_same<Scalar, float>::value)
      for (int i = 0; i < kWeights; ++i) weights_[i] = flush_tiny(weights_[i]);
  }

  /// End of a control step: the wavelet values become the self-feedback memory.
  void commit_memory() noexcept { phi_prev_ = phi_; }

  /// Keep every dilation at least `floor` away from 0 (sign kept; 0 goes to +floor).
  /// Returns true if any dilation was moved.
  bool project_dilations(Scalar floor) noexcept {
    bool moved = false;
    for (int i = kDilation; i < kRho; ++i) {
      const Scalar d = weights_[i];
      if (!(d >= floor || d <= -floor)) {
        weights_[i] = (d < Scalar(0)) ? -floor : floor;
        moved = true;
      }
    }
    return moved;
  }

  const WeightVector& weights() const noexcept { return weights_; }
  WeightVector& weights() noexcept { return weights_; }
  const WaveletMatrix& memory() const noexcept { return phi_prev_; }
  const WaveletMatrix& wavelets() const noexcept { return phi_; }

 private:
  WeightVector weights_;
  WaveletMatrix phi_prev_, phi_, z_, dphi_;
  Eigen::Matrix<Scalar, ProductNodes, 1> P_ = Eigen::Matrix<Scalar, ProductNodes, 1>::Zero();
  InputVector x_ = InputVector::Zero();
};

}  // namespace wmr
