// A plain reference of `wmr_sim --traj circle --preset paper` (issue 27): the
// same scenario with the same equations, written as a careful engineer ports
// the paper's simulation to C: scalar code, fixed arrays, no Eigen, no wmr
// header, no allocation, no virtual call, no logging in the step. It is the
// "tight reference" that docs/PERFORMANCE.md compares the shipped wmr_sim's
// instructions per step with (scripts/perf-report.sh), and ctest checks that
// it tracks wmr_sim's trajectory (tests/cli/plain_reference.sh).
//
//   wmr_plain_reference DURATION_S [--csv]
//
// runs DURATION_S seconds at dt = 1 ms and prints one line: the last step's
// t, x_M, y_M, theta, tau_R, tau_L and |e| (%.17g; the values of the last
// row of wmr_sim's CSV). With --csv it prints, on stdout, a header and one
// row per step in the columns of wmr_sim's first 14 (t, x_D, y_D, x_P, y_P,
// x_M, y_M, theta, e1, e2, s1, s2, tau_R, tau_L), and the final line on stderr.
//
// The scenario (what `--preset paper` sets, src/wmr/tools/prepare.cpp): Table 1's
// robot, the "paper" slip profile and tau_d of Section 4, the circle of eq. (41),
// the ASMC of eq. (29)-(30) with K = diag(6, 6), Lambda = diag(2, 2), Gamma =
// 0.005, sigma = 0.15, one product node, Mhat = 0.8 M, zero-output initial
// weights from SplitMix64(1), no torque limit; the plant is eq. (5) and (13)
// with the corrections of docs/MODEL.md section 8 (C1-C5, C9), one classic RK4
// step per millisecond under a zero-order hold.
//
// What it mirrors of the library so that the trajectory is the same, bit for
// bit where the evaluation order allows it:
//  - t_k = k dt from the step count, RK4's last stage at (k + 1) dt (rk4.hpp);
//  - the slips and tau_d at RK4's mid-point reached from t_k by the addition
//    theorems, as are those at (k + 1) dt when it is the mid-point + dt/2 exactly
//    (plant.hpp, set_stage_shift); tau_d's sin/cos are the slip's of the same
//    frequency (0.5 and 0.4 rad/s);
//  - the dilation floor 1e-3 and the weight-norm bound 1e4 of docs/MODEL.md 9.4.
// What it leaves out: the CSV writer (--csv prints with printf, off in the
// measured runs), metrics and the outcome, the truth's second tracking
// computation (the controller's e and s are the truth's, bit for bit, with exact
// sensors), every fault check (finite inputs and outputs, stale input, the
// regularised h of MODEL.md 9.5), traction control, motors and the torque limit
// (none in the paper's run), and the any-start supervisor (recovery.hpp): the
// paper's run never leaves the law's domain, and the reference stops with an
// error (exit 3) if it ever does.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

// ---- the set-up (include/wmr/paper_values.hpp, robot_parameters.hpp) ----------

constexpr double kDt = 1e-3;  // control period = RK4 step (s)
constexpr double kTwoPi = 6.283185307179586476925286766559;

// Table 1.
constexpr double m_G = 10, I_G = 4, a_G = 0.2, m_W = 2, I_W = 0.1, I_D = 0.05, b_half = 0.3, r_wheel = 0.15;

// The tracking output and the ASMC (Section 4).
constexpr double kC = 0.5, kLambda = 2, kK = 6, kGamma = 0.005, kSigma = 0.15, kMhatRatio = 0.8;
constexpr double kDilationFloor = 1e-3, kWeightNormMax = 1e4;
// The law's domain (recovery.hpp's defaults): |bearing| <= 46 deg and zeta1 >= 0.6 C.
constexpr double kCosBearingIn = 0.69465837, kZeta1In = 0.6;

// The circle of eq. (41): x_D = 5 - 3 cos(0.25 t), y_D = 2 - 3 sin(0.25 t).
constexpr double kCx = 5, kCy = 2, kRadius = 3, kRate = 0.25;

// tau_d = [3 + sin(0.5 t), 2.5 + cos(0.4 t)] (Section 4).
constexpr double kTauD0 = 3, kTauD1 = 2.5;

// The "paper" slip profile (slip.hpp, docs/MODEL.md 9.8), per channel [gamma_R, gamma_L, eta]:
//   c'(t) = A0 sin(w0 t) + W(t) (A + B sin(w1 t)),  W = 0.5 [tanh((t - 5)/0.5) - tanh((t - 15)/0.5)].
constexpr double kA0[3] = {0.02, 0.02, 0.01}, kW0[3] = {0.5, 0.4, 0.3};
constexpr double kA[3] = {-0.15, -0.08, 0.05}, kB[3] = {-0.05, -0.04, 0.05}, kW1[3] = {1.5, 1.2, 0.8};
constexpr double kTOn = 5, kTOff = 15, kInvWidth = 2;

// ---- the coefficients of eq. (13), corrected (robot_parameters.hpp, MODEL.md C1, C2) ----

struct Dynamics {
  double m11, m12, Q1, Q2, Bc, Cc, Gc, inv_r;
  double Minv[2][2];  // M^-1
  double Mhat[2][2];  // Mhat = 0.8 M
  double half_r, r_over_2b, inv_2b;
};

Dynamics make_dynamics() {
  Dynamics d;
  const double r = r_wheel, b = b_half, a = a_G;
  const double r2 = r * r, b2 = b * b, a2 = a * a;
  const double Iyaw = I_G + 2.0 * I_D;
  d.m11 = m_G * (r2 / 4 + a2 * r2 / (4 * b2)) + r2 / (4 * b2) * Iyaw + m_W * r2 + I_W;
  d.m12 = m_G * (r2 / 4 - a2 * r2 / (4 * b2)) - r2 / (4 * b2) * Iyaw;
  d.Q1 = m_G * r / 4 * (1 + a2 / b2) + r / (4 * b2) * Iyaw;  // C1: r/(4 b^2), not r/(4b)
  d.Q2 = m_G * r / 4 * (1 - a2 / b2) - r / (4 * b2) * Iyaw;
  d.Bc = m_G * a * r2 / (2 * b);
  d.Cc = -m_G * r / 2;  // C2: the paper's sign is wrong
  d.Gc = m_G * a * r / (2 * b);
  d.inv_r = 1.0 / r;
  const double det = d.m11 * d.m11 - d.m12 * d.m12, id = 1.0 / det;
  d.Minv[0][0] = d.m11 * id;
  d.Minv[0][1] = -d.m12 * id;
  d.Minv[1][0] = -d.m12 * id;
  d.Minv[1][1] = d.m11 * id;
  d.Mhat[0][0] = kMhatRatio * d.m11;
  d.Mhat[0][1] = kMhatRatio * d.m12;
  d.Mhat[1][0] = kMhatRatio * d.m12;
  d.Mhat[1][1] = kMhatRatio * d.m11;
  d.half_r = r / 2;
  d.r_over_2b = r / (2 * b);
  d.inv_2b = 1.0 / (2 * b);
  return d;
}

// ---- the slips and tau_d (slip.hpp, disturbance.hpp) ---------------------------

/// The transcendental part at one instant: tanh of the window's edges, sin/cos
/// of every channel's phases w0 t and w1 t.
struct Phase {
  double tw, u1, u2, s0[3], c0[3], s1[3], c1[3];
};

/// The slips (rates, accelerations) and tau_d at one instant.
struct Exo {
  double rate[3], accel[3], tau_d[2];
};

/// The constants that move a Phase by h = dt/2 (addition theorems).
struct Shift {
  double h, th, sh0[3], ch0[3], sh1[3], ch1[3];
};

Shift make_shift(double h) {
  Shift s;
  s.h = h;
  s.th = std::tanh(h * kInvWidth);
  for (int i = 0; i < 3; ++i) {
    s.sh0[i] = std::sin(kW0[i] * h);
    s.ch0[i] = std::cos(kW0[i] * h);
    s.sh1[i] = std::sin(kW1[i] * h);
    s.ch1[i] = std::cos(kW1[i] * h);
  }
  return s;
}

/// The phases at t, evaluated directly: 6 sin/cos pairs and 2 tanh.
void phase_at(double t, Phase& p) {
  p.tw = t;
  p.u1 = std::tanh((t - kTOn) * kInvWidth);
  p.u2 = std::tanh((t - kTOff) * kInvWidth);
  for (int i = 0; i < 3; ++i) {
    p.s0[i] = std::sin(kW0[i] * t);
    p.c0[i] = std::cos(kW0[i] * t);
    p.s1[i] = std::sin(kW1[i] * t);
    p.c1[i] = std::cos(kW1[i] * t);
  }
}

/// The phases moved by s.h: sin(a + b) = sin a cos b + cos a sin b, cos(a + b) =
/// cos a cos b - sin a sin b, tanh(a + b) = (tanh a + tanh b)/(1 + tanh a tanh b).
void advance(Phase& p, const Shift& s) {
  p.tw = p.tw + s.h;
  p.u1 = (p.u1 + s.th) / (1.0 + p.u1 * s.th);
  p.u2 = (p.u2 + s.th) / (1.0 + p.u2 * s.th);
  for (int i = 0; i < 3; ++i) {
    const double s0 = p.s0[i], c0 = p.c0[i], s1 = p.s1[i], c1 = p.c1[i];
    p.s0[i] = s0 * s.ch0[i] + c0 * s.sh0[i];
    p.c0[i] = c0 * s.ch0[i] - s0 * s.sh0[i];
    p.s1[i] = s1 * s.ch1[i] + c1 * s.sh1[i];
    p.c1[i] = c1 * s.ch1[i] - s1 * s.sh1[i];
  }
}

/// Slip rates, accelerations (dW/dt = 0.5/width (u2^2 - u1^2)) and tau_d from the phases.
void sample(const Phase& p, Exo& e) {
  const double W = 0.5 * (p.u1 - p.u2);
  const double Wd = 0.5 * kInvWidth * (p.u2 * p.u2 - p.u1 * p.u1);
  for (int i = 0; i < 3; ++i) {
    const double patch = kA[i] + kB[i] * p.s1[i];
    e.rate[i] = kA0[i] * p.s0[i] + W * patch;
    e.accel[i] = kA0[i] * kW0[i] * p.c0[i] + Wd * patch + W * kB[i] * kW1[i] * p.c1[i];
  }
  e.tau_d[0] = kTauD0 + p.s0[0];  // sin(0.5 t): slip channel 0's w0 t
  e.tau_d[1] = kTauD1 + p.c0[1];  // cos(0.4 t): slip channel 1's w0 t
}

/// The exogenous signals with the last evaluation kept: a time equal to the kept
/// one is not evaluated again; the kept one + h is reached by advance().
struct ExoCache {
  Shift shift;
  Phase phase;
  Exo exo;
  double t;
  bool valid;

  const Exo& at(double tq) {
    if (valid && tq == t) return exo;
    if (valid && tq == t + shift.h)
      advance(phase, shift);
    else
      phase_at(tq, phase);
    sample(phase, exo);
    t = tq;
    valid = true;
    return exo;
  }
};

// ---- the plant: eq. (5) and (13) (plant.hpp) -----------------------------------
// State x = [x_M, y_M, theta, phidot_R, phidot_L, gamma_R, gamma_L, eta].

/// The pose rate (x_M', y_M', theta') at state x, with c, s = cos, sin of x[2]: eq. (5).
inline void pose_rate(const Dynamics& d, const double* x, const Exo& e, double c, double s, double* dx) {
  const double v1 = x[3], v2 = x[4];
  const double gdR = e.rate[0], gdL = e.rate[1], etad = e.rate[2];
  const double Omega = d.half_r * (v1 + v2) + 0.5 * (gdR + gdL);      // eq. (3)
  const double w = d.r_over_2b * (v1 - v2) + d.inv_2b * (gdR - gdL);  // eq. (4)
  dx[0] = Omega * c - etad * s;                                       // eq. (5) with the slip rate (MODEL.md C4)
  dx[1] = Omega * s + etad * c;
  dx[2] = w;
}

/// The rest of dx/dt under the held torque tau, with w = dx[2] from pose_rate():
/// eq. (13), corrected (MODEL.md C1-C3, C9), solved with M^-1:
///   M v' = tau - Bc w J (v + gd/r) - Q gdd - Cc w etad [1; 1] - Gc etadd [1; -1] - tau_d,
/// and the slip coordinates' rates.
inline void wheel_rates(const Dynamics& d, const double* x, const Exo& e, const double* tau, double* dx) {
  const double w = dx[2];
  const double Bw = d.Bc * w;
  const double q0 = x[3] + d.inv_r * e.rate[0], q1 = x[4] + d.inv_r * e.rate[1];
  const double B0 = Bw * q1, B1 = Bw * -q0;  // J u = [u2, -u1]
  const double gdd0 = e.accel[0], gdd1 = e.accel[1];
  const double Qg0 = d.Q1 * gdd0 + d.Q2 * gdd1, Qg1 = d.Q2 * gdd0 + d.Q1 * gdd1;
  const double Ct = d.Cc * w * e.rate[2];
  const double Gt = d.Gc * e.accel[2];
  const double h0 = tau[0] - B0 - Qg0 - Ct - Gt - e.tau_d[0];
  const double h1 = tau[1] - B1 - Qg1 - Ct + Gt - e.tau_d[1];
  dx[3] = d.Minv[0][0] * h0 + d.Minv[0][1] * h1;
  dx[4] = d.Minv[1][0] * h0 + d.Minv[1][1] * h1;
  dx[5] = e.rate[0];
  dx[6] = e.rate[1];
  dx[7] = e.rate[2];
}

/// dx/dt at state x (an RK4 stage) under the held torque tau.
inline void rhs(const Dynamics& d, const double* x, const Exo& e, const double* tau, double* dx) {
  pose_rate(d, x, e, std::cos(x[2]), std::sin(x[2]), dx);
  wheel_rates(d, x, e, tau, dx);
}

// ---- the SRWNN, eq. (14)-(15) (srwnn.hpp): 4 inputs, one product node --------
// Weights w = [a(4), beta(4), vs(4), rho(4), v(1)].

constexpr int kIn = 4, kWeights = 17, kBeta = 4, kVs = 8, kRho = 12, kV = 16;

struct Net {
  double w[kWeights];
  double phi_prev[kIn], phi[kIn], z[kIn], dphi[kIn], x[kIn], P;
};

/// Eq. (14): z_k = (x_k + rho_k phi_k(N-1) - beta_k)/vs_k, phi(z) = -z exp(-z^2/2),
/// y = v prod_k phi(z_k) + sum_k a_k x_k.
inline double forward(Net& n, const double* x) {
  double y = 0;
  for (int k = 0; k < kIn; ++k) {
    n.x[k] = x[k];
    y += n.w[k] * x[k];
  }
  double prod = 1;
  for (int k = 0; k < kIn; ++k) {
    const double z = (x[k] + n.w[kRho + k] * n.phi_prev[k] - n.w[kBeta + k]) / n.w[kVs + k];
    const double g = std::exp(-0.5 * z * z);
    n.z[k] = z;
    n.phi[k] = -z * g;
    n.dphi[k] = (z * z - 1) * g;  // phi'(z)
    prod = prod * n.phi[k];
  }
  n.P = prod;
  y += n.w[kV] * prod;
  return y;
}

/// dy/dw at the last forward() (phi(N-1) held), D_k = v phi'(z_k) prod_{l != k} phi_l:
/// dy/da_k = x_k, dy/dbeta_k = -D_k/vs_k, dy/dvs_k = -D_k z_k/vs_k, dy/drho_k = D_k phi_k(N-1)/vs_k, dy/dv = P.
inline void gradient(const Net& n, double* g) {
  for (int k = 0; k < kIn; ++k) g[k] = n.x[k];
  g[kV] = n.P;
  double prefix[kIn], run = 1;
  for (int k = 0; k < kIn; ++k) {
    prefix[k] = run;
    run = run * n.phi[k];
  }
  double suffix = 1;
  for (int k = kIn - 1; k >= 0; --k) {
    const double inv_vs = 1.0 / n.w[kVs + k];
    const double D = n.w[kV] * prefix[k] * suffix * n.dphi[k];
    g[kBeta + k] = -D * inv_vs;
    g[kVs + k] = -D * n.z[k] * inv_vs;
    g[kRho + k] = D * n.phi_prev[k] * inv_vs;
    suffix = suffix * n.phi[k];
  }
}

/// |vs_k| >= the floor (sign kept, 0 to +floor): docs/MODEL.md 9.4.
inline void project_dilations(Net& n) {
  for (int k = kVs; k < kRho; ++k) {
    const double d = n.w[k];
    if (!(d >= kDilationFloor || d <= -kDilationFloor)) n.w[k] = d < 0 ? -kDilationFloor : kDilationFloor;
  }
}

/// SplitMix64, uniform in [0, 1) from the top 53 bits (random.hpp).
struct SplitMix64 {
  unsigned long long state;
  double uniform01() {
    unsigned long long z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return static_cast<double>(static_cast<long long>(z >> 11)) * 0x1p-53;
  }
};
static_assert(sizeof(unsigned long long) == 8, "SplitMix64 needs 64-bit arithmetic");

/// Zero-output initial weights (docs/MODEL.md 9.3): a = v = rho = 0, beta and vs U[0, 1).
void init_net(Net& n, SplitMix64& rng) {
  std::memset(&n, 0, sizeof n);
  for (int i = kBeta; i < kRho; ++i) n.w[i] = rng.uniform01();
  project_dilations(n);
}

// ---- one run ----------------------------------------------------------------------

struct Row {  // what a CSV row and the final line need of step k
  double t, pD[2], x[3], c, s, e[2], sv[2], tau[2];
};

[[noreturn]] void left_domain(double t) {
  std::fprintf(stderr,
               "wmr_plain_reference: at t = %.17g s the target left the law's domain (|bearing| <= 46 deg, "
               "zeta1 >= 0.6 C): wmr_sim's any-start supervisor would act, which this reference does not implement\n",
               t);
  std::exit(3);
}

__attribute__((noinline)) void print_row(const Row& r) {
  std::printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r.t, r.pD[0],
              r.pD[1], r.x[0] + kC * r.c, r.x[1] + kC * r.s, r.x[0], r.x[1], r.x[2], r.e[0], r.e[1], r.sv[0], r.sv[1],
              r.tau[0], r.tau[1]);
}

void run(long long steps, bool csv) {
  const Dynamics d = make_dynamics();
  ExoCache ex{};
  ex.shift = make_shift(kDt / 2);
  ex.valid = false;

  Net nets[2];
  SplitMix64 rng{1};
  init_net(nets[0], rng);
  init_net(nets[1], rng);

  // Tracking output constants (tracking.hpp): the controller's r, b.
  const double half_r = r_wheel / 2, inv_b = 1.0 / b_half;
  const double zeta1_min = kZeta1In * kC, cos2_in = kCosBearingIn * kCosBearingIn;

  double x[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // M at the origin, theta = 0, wheels at rest
  double k1[8], k2[8], k3[8], k4[8], tmp[8];
  double grad[kWeights];
  Row row{};
  if (csv) std::printf("t,x_D,y_D,x_P,y_P,x_M,y_M,theta,e1,e2,s1,s2,tau_R,tau_L\n");

  for (long long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * kDt;  // t_k = k dt from the step count

    // Sensors (exact): the pose, its rate (eq. 5, with the slip), the wheel rates.
    // The pose rate is RK4's first stage's too (k1[0..2], the same function of the same values).
    const Exo& e0 = ex.at(t);
    const double cp = std::cos(x[2]), sp = std::sin(x[2]);
    pose_rate(d, x, e0, cp, sp, k1);
    const double prx = k1[0], pry = k1[1], prth = k1[2];
    const double v1 = x[3], v2 = x[4];
    // The controller's heading: theta itself within 16 turns, else its remainder by 2 pi
    // (tracking.hpp, wrap_heading: never in a 40 s run).
    double c = cp, s = sp;
    if (x[2] > 16 * kTwoPi || x[2] < -16 * kTwoPi) {
      const double thw = std::remainder(x[2], kTwoPi);
      c = std::cos(thw);
      s = std::sin(thw);
    }

    // The target, eq. (41).
    const double wt = kRate * t;
    const double cr = std::cos(wt), sr = std::sin(wt);
    const double pD0 = kCx - kRadius * cr, pD1 = kCy - kRadius * sr;
    const double pd0 = kRadius * kRate * sr, pd1 = -kRadius * kRate * cr;
    const double pdd0 = kRadius * kRate * kRate * cr, pdd1 = kRadius * kRate * kRate * sr;

    // Tracking output, eq. (16)-(19) (tracking.hpp): zeta = R^T (p_D - p_M), e = zeta - [C; 0].
    const double dxD = pD0 - x[0], dyD = pD1 - x[1];
    const double z0 = c * dxD + s * dyD, z1 = -s * dxD + c * dyD;
    if (!(z0 >= zeta1_min && z0 * z0 >= cos2_in * (z0 * z0 + z1 * z1))) left_domain(t);
    const double RTpd0 = c * pd0 + s * pd1, RTpd1 = -s * pd0 + c * pd1;
    const double e1 = z0 - kC, e2 = z1;
    const double RTpdd0 = c * pdd0 + s * pdd1, RTpdd1 = -s * pdd0 + c * pdd1;
    const double mu = r_wheel * (v1 - v2) / (2.0 * b_half);  // MODEL.md C5: /(2b)
    // h of eq. (17), corrected: [[(z2/b - 1) r/2, -(z2/b + 1) r/2], [-z1 r/(2b), z1 r/(2b)]]
    const double z2b = z1 * inv_b;
    const double h00 = (z2b - 1) * half_r, h01 = -(z2b + 1) * half_r;
    const double h10 = -z0 * half_r * inv_b, h11 = z0 * half_r * inv_b;
    // zeta' = theta' J zeta + R^T (p_D' - p_M') from the measured pose rate.
    const double RTpm0 = c * prx + s * pry, RTpm1 = -s * prx + c * pry;
    const double zd0 = prth * z1 + RTpd0 - RTpm0, zd1 = prth * -z0 + RTpd1 - RTpm1;
    // h^-1 in closed form (det h = -zeta1 r^2/(2b), Remark 2; zeta1 >= 0.6 C here).
    const double inv_det = 1.0 / (h00 * h11 - h01 * h10);
    const double hi00 = h11 * inv_det, hi01 = -h01 * inv_det, hi10 = -h10 * inv_det, hi11 = h00 * inv_det;
    // Psi1 = mu J (zeta' + R^T p_D') + R^T p_D''; s = e' + Lambda e; kappa = h^-1 (Lambda e' + Psi1).
    const double Psi0 = mu * (zd1 + RTpd1) + RTpdd0, Psi1 = mu * -(zd0 + RTpd0) + RTpdd1;
    const double sv0 = zd0 + kLambda * e1, sv1 = zd1 + kLambda * e2;
    const double q0 = kLambda * zd0 + Psi0, q1 = kLambda * zd1 + Psi1;
    const double kap0 = hi00 * q0 + hi01 * q1, kap1 = hi10 * q0 + hi11 * q1;

    // The networks' estimate of f, eq. (14), inputs [v1, v2, kappa1, kappa2].
    const double xin[kIn] = {v1, v2, kap0, kap1};
    const double f0 = forward(nets[0], xin), f1 = forward(nets[1], xin);

    // Eq. (29): tau = Mhat h^-1 (-K s - fhat).
    const double u0 = -(kK * sv0) - f0, u1 = -(kK * sv1) - f1;
    const double hu0 = hi00 * u0 + hi01 * u1, hu1 = hi10 * u0 + hi11 * u1;
    const double tau[2] = {d.Mhat[0][0] * hu0 + d.Mhat[0][1] * hu1, d.Mhat[1][0] * hu0 + d.Mhat[1][1] * hu1};

    // Eq. (30), forward Euler over dt: w += dt Gamma (s_i dy_i/dw - sigma ||s|| w), then the
    // projections of MODEL.md 9.4; phi becomes the self-feedback memory.
    const double s_norm = std::sqrt(sv0 * sv0 + sv1 * sv1);
    const double sv[2] = {sv0, sv1};
    for (int i = 0; i < 2; ++i) {
      Net& n = nets[i];
      gradient(n, grad);
      for (int j = 0; j < kWeights; ++j) n.w[j] += (kDt * kGamma) * (sv[i] * grad[j] - (kSigma * s_norm) * n.w[j]);
      project_dilations(n);
      double n2 = 0;
      for (int j = 0; j < kWeights; ++j) n2 += n.w[j] * n.w[j];
      if (!(n2 <= kWeightNormMax * kWeightNormMax)) {
        const double scale = kWeightNormMax / std::sqrt(n2);
        for (int j = 0; j < kWeights; ++j) n.w[j] *= scale;
      }
      for (int j = 0; j < kIn; ++j) n.phi_prev[j] = n.phi[j];
    }

    if (csv || k + 1 == steps) {
      row.t = t;
      row.pD[0] = pD0;
      row.pD[1] = pD1;
      row.x[0] = x[0];
      row.x[1] = x[1];
      row.x[2] = x[2];
      row.c = c;
      row.s = s;
      row.e[0] = e1;
      row.e[1] = e2;
      row.sv[0] = sv0;
      row.sv[1] = sv1;
      row.tau[0] = tau[0];
      row.tau[1] = tau[1];
      if (csv) print_row(row);
    }

    // Hold tau over one classic RK4 step from t_k to t_{k+1} = (k + 1) dt (rk4.hpp).
    const double half = kDt / 2, th = t + half, t_next = static_cast<double>(k + 1) * kDt;
    wheel_rates(d, x, e0, tau, k1);  // k1[0..2]: the measured pose rate
    for (int j = 0; j < 8; ++j) tmp[j] = x[j] + half * k1[j];
    const Exo& e2m = ex.at(th);  // t_k + dt/2: by the addition theorems
    rhs(d, tmp, e2m, tau, k2);
    for (int j = 0; j < 8; ++j) tmp[j] = x[j] + half * k2[j];
    rhs(d, tmp, e2m, tau, k3);
    for (int j = 0; j < 8; ++j) tmp[j] = x[j] + kDt * k3[j];
    const Exo& e4 = ex.at(t_next);  // kept for the next step's t_k
    rhs(d, tmp, e4, tau, k4);
    for (int j = 0; j < 8; ++j) x[j] += (kDt / 6) * (k1[j] + 2 * (k2[j] + k3[j]) + k4[j]);
  }

  std::fprintf(csv ? stderr : stdout, "t %.17g x_M %.17g y_M %.17g theta %.17g tau_R %.17g tau_L %.17g |e| %.17g\n",
               row.t, row.x[0], row.x[1], row.x[2], row.tau[0], row.tau[1],
               std::sqrt(row.e[0] * row.e[0] + row.e[1] * row.e[1]));
}

}  // namespace

int main(int argc, char** argv) {
  bool csv = false;
  const char* dur = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--csv") == 0)
      csv = true;
    else if (!dur)
      dur = argv[i];
    else
      dur = "";  // a second duration: refused below
  }
  char* end = nullptr;
  const double duration = dur ? std::strtod(dur, &end) : 0;
  if (!dur || end == dur || *end != '\0' || !(duration > 0) || !(duration <= 1e6)) {
    std::fprintf(stderr, "usage: wmr_plain_reference DURATION_S [--csv]   (0 < DURATION_S <= 1e6)\n");
    return 2;
  }
  const long long steps = std::llround(duration / kDt);
  if (steps < 1) {
    std::fprintf(stderr, "wmr_plain_reference: DURATION_S is less than one step (1 ms)\n");
    return 2;
  }
  run(steps, csv);
  return 0;
}
