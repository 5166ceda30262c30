// The exact sum of linear components: elevation, wetted surface and
// kinematics with the four stretching options, and their spatial gradients.
//
// The depth functions of each component are those of depth_functions.h,
// applied here on SIMD vectors.
//
// The sums over components are the inner loop of the simulator, so they run
// on small SIMD vectors (GCC/Clang vector extensions: SSE2 on any x86-64,
// NEON on arm64), kLanes components at a time, with their own sin/cos and
// exp (accurate to ~2 ulp) since libm has no vector entry points we can rely
// on without -ffast-math.

#include <glog/logging.h>

#include <algorithm>
#include <complex>
#include <memory>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "hydrofit/waves.h"
#include "waves/depth_functions.h"

#if !defined(__GNUC__)
#error "linear_wave_field.cc needs the GCC/Clang vector extensions"
#endif

namespace hydrofit {

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- vectors

constexpr int kLanes = 2;
typedef double Vec __attribute__((vector_size(8 * kLanes)));
// bit patterns (unsigned: shifts and negation wrap, nothing undefined)
typedef std::uint64_t VecBits __attribute__((vector_size(8 * kLanes)));

template <typename To, typename From>
inline To BitCast(const From& from) {
  static_assert(sizeof(To) == sizeof(From), "BitCast: sizes differ");
  To to;
  std::memcpy(&to, &from, sizeof(To));
  return to;
}

inline Vec Splat(double x) { return Vec{} + x; }

inline double Sum(Vec v) {
  double s = 0.0;
  for (int l = 0; l < kLanes; ++l) s += v[l];
  return s;
}

// a where mask is all ones, b where it is zero
inline Vec Select(VecBits mask, Vec a, Vec b) {
  return BitCast<Vec>((mask & BitCast<VecBits>(a)) |
                      (~mask & BitCast<VecBits>(b)));
}

inline Vec Clamp(Vec x, double lo, double hi) {
  x = Select(BitCast<VecBits>(x < Splat(lo)), Splat(lo), x);
  return Select(BitCast<VecBits>(x > Splat(hi)), Splat(hi), x);
}

// adding 1.5 * 2^52 rounds to an integer (default rounding) and leaves it,
// modulo 2^51, in the low mantissa bits
constexpr double kRound = 0x1.8p52;

// sin(x) and cos(x) together. x is reduced by pi/2 in three parts
// (Cody-Waite; the first two with 33 significant bits, so j times them is
// exact for |j| < 2^20), then taylor series to r^17 / r^18 on |r| <= pi/4
// (truncation < 1e-19), evaluated by estrin's scheme for a short dependency
// chain. Lanes with |x| >= 1e6 (or nan) go to libm.
inline void SinCos(Vec x, Vec* sin_x, Vec* cos_x) {
  bool in_range = true;
  for (int l = 0; l < kLanes; ++l) in_range &= std::abs(x[l]) < 1.0e6;
  if (!in_range) {
    for (int l = 0; l < kLanes; ++l) {
      (*sin_x)[l] = std::sin(x[l]);
      (*cos_x)[l] = std::cos(x[l]);
    }
    return;
  }
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kHalfPi1 = 0x1.921fb544p+0;
  constexpr double kHalfPi2 = 0x1.0b4611a6p-34;
  constexpr double kHalfPi3 = 0x1.3198a2e037073p-69;
  const Vec t = x * kTwoOverPi + kRound;
  const Vec j = t - kRound;
  const VecBits quadrant = BitCast<VecBits>(t);
  const Vec r = ((x - j * kHalfPi1) - j * kHalfPi2) - j * kHalfPi3;
  const Vec u = r * r;
  const Vec u2 = u * u;
  const Vec u4 = u2 * u2;
  // sin r = r + r u (c3 + c5 u + ... + c17 u^7), c_n = (-1)^((n-1)/2) / n!
  const Vec ps =
      ((-1.0 / 6 + u * (1.0 / 120)) + u2 * (-1.0 / 5040 + u * (1.0 / 362880))) +
      u4 * ((-1.0 / 39916800 + u * (1.0 / 6227020800)) +
            u2 * (-1.0 / 1307674368000 + u * (1.0 / 355687428096000)));
  // cos r = 1 - u / 2 + u^2 (c4 + c6 u + ... + c18 u^7)
  const Vec pc =
      ((1.0 / 24 + u * (-1.0 / 720)) +
       u2 * (1.0 / 40320 + u * (-1.0 / 3628800))) +
      u4 * ((1.0 / 479001600 + u * (-1.0 / 87178291200)) +
            u2 * (1.0 / 20922789888000 + u * (-1.0 / 6402373705728000)));
  const Vec s = r + (r * u) * ps;
  const Vec c = (1.0 - 0.5 * u) + u2 * pc;
  // quadrant j mod 4: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s)
  const VecBits swap = -(quadrant & 1);
  const VecBits sin_sign = (quadrant & 2) << 62;
  const VecBits cos_sign = ((quadrant + 1) & 2) << 62;
  *sin_x = BitCast<Vec>(BitCast<VecBits>(Select(swap, c, s)) ^ sin_sign);
  *cos_x = BitCast<Vec>(BitCast<VecBits>(Select(swap, s, c)) ^ cos_sign);
}

// exp(x) for x clamped to [-700, 700] (the depth functions only need
// x <= 0; below -700 the result, ~1e-304, stands for zero). x = n ln2 + r
// with ln2 in two parts (the first with 42 bits: n ln2_hi exact), taylor to
// r^13 on |r| <= ln2 / 2 (truncation < 5e-18), times 2^n from its bits.
inline Vec Exp(Vec x) {
  constexpr double kLog2e = 0x1.71547652b82fep+0;
  constexpr double kLn2Hi = 0x1.62e42fefa38p-1;
  constexpr double kLn2Lo = 0x1.ef35793c7673p-45;
  x = Clamp(x, -700.0, 700.0);
  const Vec t = x * kLog2e + kRound;
  const Vec n = t - kRound;
  const VecBits n_int = BitCast<VecBits>(t) - BitCast<VecBits>(Splat(kRound));
  const Vec r = (x - n * kLn2Hi) - n * kLn2Lo;
  const Vec r2 = r * r;
  const Vec r4 = r2 * r2;
  const Vec r8 = r4 * r4;
  const Vec p = ((1.0 + r) + r2 * (1.0 / 2 + r * (1.0 / 6))) +
                r4 * ((1.0 / 24 + r * (1.0 / 120)) +
                      r2 * (1.0 / 720 + r * (1.0 / 5040))) +
                r8 * ((1.0 / 40320 + r * (1.0 / 362880)) +
                      r2 * (1.0 / 3628800 + r * (1.0 / 39916800)) +
                      r4 * (1.0 / 479001600 + r * (1.0 / 6227020800)));
  const Vec scale = BitCast<Vec>((n_int + 1023) << 52);
  return p * scale;
}

// ---------------------------------------------------------------- tables

// kLanes components with everything a call needs, time factors included
struct Block {
  Vec a;        // amplitude [m]
  Vec omega;    // [rad/s]
  Vec aw;       // a omega [m/s]
  Vec k;        // wave number [rad/m]
  Vec kx, ky;   // k cos(beta), k sin(beta)
  Vec cb, sb;   // cos(beta), sin(beta)
  Vec kxx;      // k cos^2(beta)
  Vec kxy;      // k cos(beta) sin(beta)
  Vec kyy;      // k sin^2(beta)
  Vec q;        // exp(-2 k h)
  Vec r_minus;  // 1 / (1 - q)
  Vec r_plus;   // 1 / (1 + q)
  Vec ct, st;   // cos(omega t - eps), sin(omega t - eps)
  Vec rr, ri;   // the horizontal acceleration's factor R (1, 0 without)
};

// the components in blocks; the last block is padded with zero amplitudes
std::vector<Block> MakeBlocks(const std::vector<WaveComponent>& components,
                              const std::vector<std::complex<double>>& factors,
                              double depth, double t) {
  const size_t n_blocks = (components.size() + kLanes - 1) / kLanes;
  std::vector<Block> blocks(n_blocks);
  for (size_t b = 0; b < n_blocks; ++b) {
    Block& m = blocks[b];
    for (int l = 0; l < kLanes; ++l) {
      const size_t n = b * kLanes + l;
      if (n >= components.size()) {
        // harmless padding: zero amplitude, finite everything
        m.a[l] = m.aw[l] = 0.0;
        m.omega[l] = m.k[l] = m.cb[l] = m.ct[l] = 1.0;
        m.kx[l] = m.ky[l] = m.sb[l] = m.kxx[l] = m.kxy[l] = m.kyy[l] = 0.0;
        m.q[l] = m.st[l] = 0.0;
        m.r_minus[l] = m.r_plus[l] = 1.0;
        m.rr[l] = 1.0;
        m.ri[l] = 0.0;
        continue;
      }
      const WaveComponent& c = components[n];
      m.a[l] = c.amplitude;
      m.omega[l] = c.omega;
      m.aw[l] = c.amplitude * c.omega;
      m.k[l] = c.k;
      const double cb = std::cos(c.heading);
      const double sb = std::sin(c.heading);
      m.cb[l] = cb;
      m.sb[l] = sb;
      m.kx[l] = c.k * cb;
      m.ky[l] = c.k * sb;
      m.kxx[l] = c.k * cb * cb;
      m.kxy[l] = c.k * cb * sb;
      m.kyy[l] = c.k * sb * sb;
      const internal::DepthFactors d = internal::DepthFactorsOf(c.k, depth);
      m.q[l] = d.q;
      m.r_minus[l] = d.r_minus;
      m.r_plus[l] = d.r_plus;
      const double tau = c.omega * t - c.phase;
      m.ct[l] = std::cos(tau);
      m.st[l] = std::sin(tau);
      m.rr[l] = factors.empty() ? 1.0 : factors[n].real();
      m.ri[l] = factors.empty() ? 0.0 : factors[n].imag();
    }
  }
  return blocks;
}

// cos(theta), sin(theta) at (x, y) for every component, theta = k.x - tau,
// by angle addition from cos/sin of k.x; returns the elevation sum (no ramp)
// and its horizontal gradient.
template <bool kCurvature>
double PhasesT(const std::vector<Block>& blocks, double x, double y, Vec* cth,
               Vec* sth, double* eta_x, double* eta_y, double* curvature) {
  Vec eta{}, ex{}, ey{}, exx{}, exy{}, eyy{};
  const size_t n_blocks = blocks.size();
  for (size_t b = 0; b < n_blocks; ++b) {
    const Block& m = blocks[b];
    Vec s, c;
    SinCos(m.kx * x + m.ky * y, &s, &c);
    const Vec ctn = c * m.ct + s * m.st;
    const Vec stn = s * m.ct - c * m.st;
    cth[b] = ctn;
    sth[b] = stn;
    const Vec ac = m.a * ctn;
    eta += ac;
    const Vec as = m.a * stn;
    ex -= as * m.kx;
    ey -= as * m.ky;
    if (kCurvature) {  // d2/dx_i dx_j of a cos(theta): -a cos(theta) k_i k_j
      exx -= ac * (m.kx * m.kx);
      exy -= ac * (m.kx * m.ky);
      eyy -= ac * (m.ky * m.ky);
    }
  }
  *eta_x = Sum(ex);
  *eta_y = Sum(ey);
  if (kCurvature) {
    curvature[0] = Sum(exx);
    curvature[1] = Sum(exy);
    curvature[2] = Sum(eyy);
  }
  return Sum(eta);
}

double Phases(const std::vector<Block>& blocks, double x, double y, Vec* cth,
              Vec* sth, double* eta_x, double* eta_y) {
  return PhasesT<false>(blocks, x, y, cth, sth, eta_x, eta_y, nullptr);
}

// sums of one point, before the ramp and rho g
struct Sums {
  // values: velocity, acceleration, pressure / (rho g)
  double u = 0, v = 0, w = 0, ax = 0, ay = 0, az = 0, p = 0;
  // horizontal derivatives, using the symmetries of a plane wave:
  // du/dx = -vxx, du/dy = dv/dx = -vxy, dv/dy = -vyy, and so on
  double vxx = 0, vxy = 0, vyy = 0, wx = 0, wy = 0;
  double axx = 0, axy = 0, ayy = 0, azx = 0, azy = 0;
  double px = 0, py = 0;
  // derivatives with respect to the evaluation height
  double u_z = 0, v_z = 0, w_z = 0, ax_z = 0, ay_z = 0, az_z = 0, p_z = 0;
};

// sums over the components at evaluation height ze. kTaylor: at ze = 0, the
// values f(0) + dz f'(0) (extrapolation above the SWL). Without it the
// z-derivatives follow from the horizontal ones (the linear field is a
// potential flow: du/dz = dw/dx, dw/dz = -du/dx - dv/dy, same for du/dt), so
// only the pressure needs its own. kFactor: each component's horizontal
// acceleration times its factor R (a sin(theta) -> Re R sin(theta) +
// Im R cos(theta)); its z-derivative then has its own sum too.
template <bool kGradient, bool kTaylor, bool kFactor>
void SumComponents(const std::vector<Block>& blocks, const Vec* cth,
                   const Vec* sth, double ze, double dz, Sums* out) {
  Vec u{}, v{}, w{}, ax{}, ay{}, az{}, p{};
  Vec vxx{}, vxy{}, vyy{}, wx{}, wy{};
  Vec axx{}, axy{}, ayy{}, azx{}, azy{}, px{}, py{};
  Vec u_z{}, v_z{}, w_z{}, ax_z{}, ay_z{}, az_z{}, p_z{};
  const size_t n_blocks = blocks.size();
  for (size_t b = 0; b < n_blocks; ++b) {
    const Block& m = blocks[b];
    // depth functions (one exp serves all of them)
    const Vec e1 = kTaylor ? Splat(1.0) : Exp(m.k * ze);
    const Vec e2 = m.q / e1;
    const Vec sum_e = e1 + e2;
    const Vec dif_e = e1 - e2;
    Vec fc = sum_e * m.r_minus;
    Vec fs = dif_e * m.r_minus;
    Vec fp = sum_e * m.r_plus;
    const Vec fp_z = m.k * dif_e * m.r_plus;
    Vec fc_z{}, fs_z{};
    if constexpr (kTaylor) {
      fc_z = m.k * fs;
      fs_z = m.k * fc;
      fc += dz * fc_z;
      fs += dz * fs_z;
      fp += dz * fp_z;
    }

    const Vec ctn = cth[b];
    const Vec stn = sth[b];
    const Vec hc = m.aw * fc * ctn;  // horizontal velocity amplitude
    const Vec hs = m.aw * fc * stn;
    const Vec vs = m.aw * fs * stn;  // vertical velocity
    const Vec vc = m.aw * fs * ctn;
    const Vec pc = m.a * fp * ctn;
    // horizontal acceleration amplitude (and, with a factor, the rotated
    // sine and cosine the factor gives)
    Vec sf = stn, cf = ctn;
    if constexpr (kFactor) {
      sf = stn * m.rr + ctn * m.ri;
      cf = ctn * m.rr - stn * m.ri;
    }
    const Vec ahs = kFactor ? m.omega * m.aw * fc * sf : m.omega * hs;
    u += hc * m.cb;
    v += hc * m.sb;
    w += vs;
    ax += ahs * m.cb;
    ay += ahs * m.sb;
    az -= m.omega * vc;
    p += pc;

    if constexpr (kGradient) {
      const Vec ahc = kFactor ? m.omega * m.aw * fc * cf : m.omega * hc;
      const Vec avs = m.omega * vs;
      const Vec ps = m.a * fp * stn;
      vxx += hs * m.kxx;
      vxy += hs * m.kxy;
      vyy += hs * m.kyy;
      wx += vc * m.kx;
      wy += vc * m.ky;
      axx += ahc * m.kxx;
      axy += ahc * m.kxy;
      ayy += ahc * m.kyy;
      azx += avs * m.kx;
      azy += avs * m.ky;
      px -= ps * m.kx;
      py -= ps * m.ky;
      p_z += m.a * fp_z * ctn;
      if constexpr (kFactor && !kTaylor) {
        // d/dze of a w^2 C(ze) (...) is a w^2 k S(ze) (...); the vertical
        // acceleration's, no longer minus the (factored) horizontal
        // divergence, is -a w^2 k C(ze) cos(theta)
        const Vec ahs_z = m.omega * m.aw * m.k * fs * sf;
        ax_z += ahs_z * m.cb;
        ay_z += ahs_z * m.sb;
        az_z -= m.omega * m.aw * m.k * fc * ctn;
      }
      if constexpr (kTaylor) {
        const Vec hc_z = m.aw * fc_z * ctn;
        const Vec ahs_z = m.omega * m.aw * fc_z * sf;
        u_z += hc_z * m.cb;
        v_z += hc_z * m.sb;
        w_z += m.aw * fs_z * stn;
        ax_z += ahs_z * m.cb;
        ay_z += ahs_z * m.sb;
        az_z -= m.omega * m.aw * fs_z * ctn;
      }
    }
  }

  Sums s;
  s.u = Sum(u);
  s.v = Sum(v);
  s.w = Sum(w);
  s.ax = Sum(ax);
  s.ay = Sum(ay);
  s.az = Sum(az);
  s.p = Sum(p);
  if constexpr (kGradient) {
    s.vxx = Sum(vxx);
    s.vxy = Sum(vxy);
    s.vyy = Sum(vyy);
    s.wx = Sum(wx);
    s.wy = Sum(wy);
    s.axx = Sum(axx);
    s.axy = Sum(axy);
    s.ayy = Sum(ayy);
    s.azx = Sum(azx);
    s.azy = Sum(azy);
    s.px = Sum(px);
    s.py = Sum(py);
    s.p_z = Sum(p_z);
    if constexpr (kTaylor) {
      s.u_z = Sum(u_z);
      s.v_z = Sum(v_z);
      s.w_z = Sum(w_z);
      s.ax_z = Sum(ax_z);
      s.ay_z = Sum(ay_z);
      s.az_z = Sum(az_z);
    } else {
      s.u_z = s.wx;
      s.v_z = s.wy;
      s.w_z = s.vxx + s.vyy;
      s.ax_z = kFactor ? Sum(ax_z) : s.azx;
      s.ay_z = kFactor ? Sum(ay_z) : s.azy;
      s.az_z = kFactor ? Sum(az_z) : -(s.axx + s.ayy);
    }
  }
  *out = s;
}

}  // namespace

std::string StretchingName(Stretching s) {
  switch (s) {
    case Stretching::kNone:
      return "none";
    case Stretching::kVertical:
      return "vertical";
    case Stretching::kExtrapolation:
      return "extrapolation";
    case Stretching::kWheeler:
      return "wheeler";
  }
  LOG(FATAL) << "StretchingName: unknown stretching " << static_cast<int>(s);
  return "";
}

bool ParseStretching(const std::string& name, Stretching* s) {
  CHECK(s != nullptr);
  if (name == "none") {
    *s = Stretching::kNone;
  } else if (name == "vertical") {
    *s = Stretching::kVertical;
  } else if (name == "extrapolation") {
    *s = Stretching::kExtrapolation;
  } else if (name == "wheeler") {
    *s = Stretching::kWheeler;
  } else {
    return false;
  }
  return true;
}

bool StretchedHeight(Stretching stretching, double z, double h, double eta,
                     double eta_x, double eta_y, EvaluationHeight* out) {
  return internal::StretchedHeightOf(stretching, z, h, eta, eta_x, eta_y, out);
}

double RampFactor(double t, double ramp_time) {
  if (ramp_time <= 0.0 || t >= ramp_time) return 1.0;
  // before the start the sea is calm
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(kPi * t / ramp_time));
}

LinearWaveField::LinearWaveField(std::vector<WaveComponent> components,
                                 SeaProperties sea, Stretching stretching,
                                 double ramp_time)
    : components_(std::move(components)),
      sea_(sea),
      stretching_(stretching),
      ramp_time_(ramp_time) {
  CHECK_GT(sea_.depth, 0.0) << "LinearWaveField: depth must be positive";
  CHECK(!std::isnan(sea_.depth));
  CHECK_GT(sea_.density, 0.0) << "LinearWaveField: density must be positive";
  CHECK_GT(sea_.gravity, 0.0) << "LinearWaveField: gravity must be positive";
  CHECK(std::isfinite(sea_.density) && std::isfinite(sea_.gravity));
  CHECK(std::isfinite(ramp_time_)) << "LinearWaveField: ramp_time";
  CHECK(stretching_ == Stretching::kNone ||
        stretching_ == Stretching::kVertical ||
        stretching_ == Stretching::kExtrapolation ||
        stretching_ == Stretching::kWheeler);
  for (size_t n = 0; n < components_.size(); ++n) {
    const WaveComponent& c = components_[n];
    CHECK(std::isfinite(c.amplitude)) << "component " << n << ": amplitude";
    CHECK(c.omega > 0.0 && std::isfinite(c.omega))
        << "component " << n << ": omega = " << c.omega;
    CHECK(c.k > 0.0 && std::isfinite(c.k))
        << "component " << n << ": k = " << c.k;
    CHECK(std::isfinite(c.heading)) << "component " << n << ": heading";
    CHECK(std::isfinite(c.phase)) << "component " << n << ": phase";
  }
}

std::shared_ptr<const LinearWaveField>
LinearWaveField::WithHorizontalAccelerationFactors(
    std::vector<std::complex<double>> factors) const {
  CHECK_EQ(factors.size(), components_.size())
      << "LinearWaveField: one factor per component";
  for (const std::complex<double>& f : factors) {
    CHECK(std::isfinite(f.real()) && std::isfinite(f.imag()));
  }
  auto out = std::make_shared<LinearWaveField>(components_, sea_, stretching_,
                                               ramp_time_);
  out->factors_ = std::move(factors);
  return out;
}

std::complex<double> MacCamyFuchsFactor(double ka) {
  CHECK(ka >= 0.0 && std::isfinite(ka)) << "MacCamyFuchsFactor: ka = " << ka;
  // below, R = 1 + i pi x^2 / 4 to 1e-11 (the real part's next term is
  // -(x^2 / 2) ln(x / 2))
  if (ka < 1e-6) return {1.0, 0.25 * M_PI * ka * ka};
  const double j1p = std::cyl_bessel_j(0.0, ka) - std::cyl_bessel_j(1.0, ka) / ka;
  const double y1p = std::cyl_neumann(0.0, ka) - std::cyl_neumann(1.0, ka) / ka;
  return std::complex<double>(0.0, 2.0) /
         (M_PI * ka * ka * std::complex<double>(j1p, y1p));
}

double LinearWaveField::MaxOmega() const {
  double w = 0.0;
  for (const WaveComponent& c : components_) w = std::max(w, c.omega);
  return w;
}

void LinearWaveField::Elevation(double t,
                                const std::vector<Eigen::Vector2d>& points,
                                bool with_gradient,
                                std::vector<SurfaceSample>* out) const {
  CHECK(out != nullptr);
  out->assign(points.size(), SurfaceSample());
  const double ramp = RampFactor(t, ramp_time_);
  if (components_.empty() || ramp == 0.0) return;

  const std::vector<Block> blocks = MakeBlocks(components_, {}, sea_.depth, t);
  std::vector<Vec> cth(blocks.size()), sth(blocks.size());
  for (size_t i = 0; i < points.size(); ++i) {
    double eta_x, eta_y, h[3];
    SurfaceSample& sample = (*out)[i];
    if (with_gradient) {
      const double eta =
          PhasesT<true>(blocks, points[i].x(), points[i].y(), cth.data(),
                        sth.data(), &eta_x, &eta_y, h);
      sample.height = ramp * eta;
      sample.gradient = Eigen::Vector2d(eta_x, eta_y) * ramp;
      sample.curvature << h[0], h[1], h[1], h[2];
      sample.curvature *= ramp;
    } else {
      sample.height = ramp * Phases(blocks, points[i].x(), points[i].y(),
                                    cth.data(), sth.data(), &eta_x, &eta_y);
    }
  }
}

void LinearWaveField::WettedSurface(double t,
                                    const std::vector<Eigen::Vector2d>& points,
                                    bool with_gradient,
                                    std::vector<SurfaceSample>* out) const {
  if (stretching_ == Stretching::kNone) {
    CHECK(out != nullptr);
    out->assign(points.size(), SurfaceSample());
    return;
  }
  Elevation(t, points, with_gradient, out);
}

void LinearWaveField::Kinematics(double t,
                                 const std::vector<Eigen::Vector3d>& points,
                                 bool with_gradient,
                                 std::vector<WaveKinematics>* out) const {
  CHECK(out != nullptr);
  out->assign(points.size(), WaveKinematics());
  const double ramp = RampFactor(t, ramp_time_);
  if (components_.empty() || ramp == 0.0) return;

  const double h = sea_.depth;
  const double rho_g = sea_.density * sea_.gravity;
  const std::vector<Block> blocks = MakeBlocks(components_, factors_, h, t);
  std::vector<Vec> cth(blocks.size()), sth(blocks.size());
  double eta = 0.0, eta_x = 0.0, eta_y = 0.0;

  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& point = points[i];
    const double z = point.z();

    // phases, and the (ramped) surface the stretching refers to; a point
    // straight above or below the previous one keeps those of the previous
    const bool same_column = i > 0 && point.x() == points[i - 1].x() &&
                             point.y() == points[i - 1].y();
    if (!same_column) {
      eta = Phases(blocks, point.x(), point.y(), cth.data(), sth.data(), &eta_x,
                   &eta_y);
      eta *= ramp;
      eta_x *= ramp;
      eta_y *= ramp;
    }
    const double surface = stretching_ == Stretching::kNone ? 0.0 : eta;
    // above the wetted surface: zeros
    if (z > surface) continue;

    // evaluation height ze, and the chain factors d ze / d(x, y, z)
    EvaluationHeight eh;
    if (!StretchedHeight(stretching_, z, h, eta, eta_x, eta_y, &eh)) continue;
    const double ze = eh.ze, dz = eh.dz;
    const double ze_x = eh.ze_x, ze_y = eh.ze_y, ze_z = eh.ze_z;

    Sums s;
    const bool taylor = dz != 0.0;
    const int variant = (with_gradient ? 4 : 0) + (taylor ? 2 : 0) +
                        (factors_.empty() ? 0 : 1);
    switch (variant) {
#define HYDROFIT_SUM_CASE(V, G, T, F)                                    \
  case V:                                                               \
    SumComponents<G, T, F>(blocks, cth.data(), sth.data(), ze, dz, &s); \
    break;
      HYDROFIT_SUM_CASE(0, false, false, false)
      HYDROFIT_SUM_CASE(1, false, false, true)
      HYDROFIT_SUM_CASE(2, false, true, false)
      HYDROFIT_SUM_CASE(3, false, true, true)
      HYDROFIT_SUM_CASE(4, true, false, false)
      HYDROFIT_SUM_CASE(5, true, false, true)
      HYDROFIT_SUM_CASE(6, true, true, false)
      HYDROFIT_SUM_CASE(7, true, true, true)
#undef HYDROFIT_SUM_CASE
    }

    WaveKinematics& kin = (*out)[i];
    kin.velocity = ramp * Eigen::Vector3d(s.u, s.v, s.w);
    kin.acceleration = ramp * Eigen::Vector3d(s.ax, s.ay, s.az);
    kin.dynamic_pressure = ramp * rho_g * s.p;
    if (!with_gradient) continue;

    // d/dx_j = partial at fixed ze + (d/dze) (d ze / d x_j)
    const Eigen::Vector3d chain(ze_x, ze_y, ze_z);
    const Eigen::Vector3d u_ze(s.u_z, s.v_z, s.w_z);
    const Eigen::Vector3d a_ze(s.ax_z, s.ay_z, s.az_z);
    // clang-format off
    Eigen::Matrix3d du;
    du << -s.vxx, -s.vxy, 0.0,
          -s.vxy, -s.vyy, 0.0,
          s.wx, s.wy, 0.0;
    du += u_ze * chain.transpose();
    Eigen::Matrix3d da;
    da << s.axx, s.axy, 0.0,
          s.axy, s.ayy, 0.0,
          s.azx, s.azy, 0.0;
    // clang-format on
    da += a_ze * chain.transpose();
    const Eigen::Vector3d dp = Eigen::Vector3d(s.px, s.py, 0.0) + s.p_z * chain;
    kin.d_velocity = ramp * du;
    kin.d_acceleration = ramp * da;
    kin.d_dynamic_pressure = (ramp * rho_g) * dp;
  }
}

}  // namespace hydrofit
