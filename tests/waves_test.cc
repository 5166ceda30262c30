// Tests of the incident-wave module: dispersion, spectra and their
// discretisation, the ramp, and the linear wave field with its stretching
// options and spatial gradients.

#include "hydrofit/waves.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace hydrofit {
namespace {

constexpr double kG = 9.80665;
constexpr double kRho = 1025.0;
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------- helpers

// integral of f over omega in (wp e^-3, wp e^7) by simpson's rule in
// s = ln(omega / wp); omega = wp is a node (where jonswap's sigma switches)
template <typename F>
double IntegrateSpectrum(F f, double wp) {
  const int n = 20000;  // even
  const double s0 = -3.0, s1 = 7.0;
  const double ds = (s1 - s0) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = wp * std::exp(s0 + i * ds);
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * f(w) * w;
  }
  return sum * ds / 3.0;
}

WaveComponent Component(double a, double omega, double depth, double heading,
                        double phase) {
  WaveComponent c;
  c.amplitude = a;
  c.omega = omega;
  c.k = WaveNumber(omega, depth, kG);
  c.heading = heading;
  c.phase = phase;
  return c;
}

// a steep wind sea and a crossing swell, so headings and y-derivatives matter
std::vector<WaveComponent> CrossingSea(double depth) {
  IrregularSeaOptions wind;
  wind.spectrum = {SpectrumType::kJonswap, 8.0, 10.0, 3.3};
  wind.n_components = 60;
  wind.seed = 7;
  wind.heading = 0.4;
  std::vector<WaveComponent> sea = DiscretiseSpectrum(wind, depth, kG, nullptr);
  IrregularSeaOptions swell;
  swell.spectrum = {SpectrumType::kBretschneider, 3.0, 14.0, 1.0};
  swell.n_components = 30;
  swell.seed = 11;
  swell.heading = -1.2;
  for (const WaveComponent& c : DiscretiseSpectrum(swell, depth, kG, nullptr)) {
    sea.push_back(c);
  }
  return sea;
}

// magnitudes against which absolute tolerances are set: the largest possible
// velocity, acceleration and dynamic pressure at the SWL
struct Scales {
  double velocity = 0, acceleration = 0, pressure = 0;
};

Scales ScalesOf(const std::vector<WaveComponent>& sea, double depth) {
  Scales s;
  for (const WaveComponent& c : sea) {
    const double coth = 1.0 / std::tanh(c.k * depth);
    s.velocity += std::abs(c.amplitude) * c.omega * coth;
    s.acceleration += std::abs(c.amplitude) * c.omega * c.omega * coth;
    s.pressure += kRho * kG * std::abs(c.amplitude);
  }
  return s;
}

SeaProperties Sea(double depth) {
  SeaProperties sea;
  sea.depth = depth;
  sea.density = kRho;
  sea.gravity = kG;
  return sea;
}

WaveKinematics KinematicsAt(const WaveField& field, double t,
                            const Eigen::Vector3d& p, bool gradient = false) {
  std::vector<WaveKinematics> out;
  field.Kinematics(t, {p}, gradient, &out);
  return out[0];
}

double EtaAt(const WaveField& field, double t, double x, double y) {
  std::vector<SurfaceSample> out;
  field.Elevation(t, {Eigen::Vector2d(x, y)}, false, &out);
  return out[0].height;
}

void ExpectKinematicsNear(const WaveKinematics& actual,
                          const WaveKinematics& expected, const Scales& scale,
                          double relative, const char* what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(actual.velocity(i), expected.velocity(i),
                relative * scale.velocity)
        << what << " velocity " << i;
    EXPECT_NEAR(actual.acceleration(i), expected.acceleration(i),
                relative * scale.acceleration)
        << what << " acceleration " << i;
  }
  EXPECT_NEAR(actual.dynamic_pressure, expected.dynamic_pressure,
              relative * scale.pressure)
      << what << " pressure";
}

void ExpectZero(const WaveKinematics& k, const char* what) {
  EXPECT_EQ(k.velocity.norm(), 0.0) << what;
  EXPECT_EQ(k.acceleration.norm(), 0.0) << what;
  EXPECT_EQ(k.dynamic_pressure, 0.0) << what;
  EXPECT_EQ(k.d_velocity.norm(), 0.0) << what;
  EXPECT_EQ(k.d_acceleration.norm(), 0.0) << what;
  EXPECT_EQ(k.d_dynamic_pressure.norm(), 0.0) << what;
}

// a time and horizontal position where the crossing sea has a crest
// (sign > 0) or trough (sign < 0) of at least 1 m
bool FindExtreme(const WaveField& field, double sign, double* t, double* x,
                 double* y) {
  for (int i = 0; i < 400; ++i) {
    *t = 5.0 + 0.37 * i;
    *x = 13.0 - 0.7 * i;
    *y = -4.0 + 0.3 * i;
    if (sign * EtaAt(field, *t, *x, *y) > 1.0) return true;
  }
  return false;
}

// ---------------------------------------------------------------- names

TEST(WavesNamesTest, StretchingRoundTrip) {
  for (Stretching s : {Stretching::kNone, Stretching::kVertical,
                       Stretching::kExtrapolation, Stretching::kWheeler}) {
    Stretching parsed = Stretching::kNone;
    ASSERT_TRUE(ParseStretching(StretchingName(s), &parsed));
    EXPECT_EQ(parsed, s);
  }
  EXPECT_EQ(StretchingName(Stretching::kWheeler), "wheeler");
  EXPECT_EQ(StretchingName(Stretching::kExtrapolation), "extrapolation");
  Stretching s = Stretching::kVertical;
  EXPECT_FALSE(ParseStretching("Wheeler ", &s));
  EXPECT_FALSE(ParseStretching("", &s));
  EXPECT_EQ(s, Stretching::kVertical);  // untouched on failure
}

TEST(WavesNamesTest, SpectrumRoundTrip) {
  for (SpectrumType s : {SpectrumType::kBretschneider, SpectrumType::kJonswap,
                         SpectrumType::kPiersonMoskowitz}) {
    SpectrumType parsed = SpectrumType::kBretschneider;
    ASSERT_TRUE(ParseSpectrum(SpectrumName(s), &parsed));
    EXPECT_EQ(parsed, s);
  }
  EXPECT_EQ(SpectrumName(SpectrumType::kPiersonMoskowitz), "pierson_moskowitz");
  SpectrumType s = SpectrumType::kJonswap;
  EXPECT_FALSE(ParseSpectrum("pm", &s));
  EXPECT_EQ(s, SpectrumType::kJonswap);
}

// ---------------------------------------------------------------- dispersion

TEST(WaveNumberTest, ResidualAtMachinePrecisionFromShallowToDeep) {
  // omega from a known kh, then k back: both the residual and k itself must
  // be at rounding level. 1e-12 leaves three orders of magnitude over the
  // ~1e-15 a correct solver reaches (a few roundings of omega^2, tanh).
  for (double depth : {0.5, 30.0, 200.0, 3000.0}) {
    for (int i = 0; i <= 120; ++i) {
      const double kh = std::pow(10.0, -3.0 + 6.0 * i / 120.0);
      const double k0 = kh / depth;
      const double omega = std::sqrt(kG * k0 * std::tanh(kh));
      const double k = WaveNumber(omega, depth, kG);
      const double residual =
          std::abs(omega * omega - kG * k * std::tanh(k * depth)) /
          (omega * omega);
      EXPECT_LT(residual, 1e-12) << "depth " << depth << " kh " << kh;
      EXPECT_NEAR(k, k0, 1e-12 * k0) << "depth " << depth << " kh " << kh;
    }
  }
}

TEST(WaveNumberTest, DeepWaterLimit) {
  for (double omega : {0.05, 0.3, 1.0, 4.0, 30.0}) {
    // infinite depth is the closed form itself
    EXPECT_EQ(WaveNumber(omega, kInf, kG), omega * omega / kG);
    // kh in the thousands: tanh(kh) == 1 in double, so k is omega^2 / g to
    // rounding (and nothing overflows)
    const double depth = 1e4 * kG / (omega * omega);
    EXPECT_NEAR(WaveNumber(omega, depth, kG), omega * omega / kG,
                1e-15 * omega * omega / kG);
  }
}

TEST(WaveNumberTest, ShallowWaterLimit) {
  // k = omega / sqrt(g h) (1 + (kh)^2 / 6 + ...): at kh ~ 1e-4 the relative
  // difference is ~2e-9, so 1e-8 tests the limit without the correction
  const double depth = 10.0;
  const double omega = 1e-4 * std::sqrt(kG * depth) / depth;  // kh ~ 1e-4
  const double k = WaveNumber(omega, depth, kG);
  const double k_shallow = omega / std::sqrt(kG * depth);
  EXPECT_NEAR(k, k_shallow, 1e-8 * k_shallow);
  // and the first correction is right to its own order ((kh)^4 ~ 1e-16)
  const double kh = k * depth;
  EXPECT_NEAR(k, k_shallow * (1.0 + kh * kh / 6.0), 1e-13 * k_shallow);
}

// ---------------------------------------------------------------- spectra

TEST(SpectrumTest, BretschneiderVarianceIsHsSquaredOver16) {
  // the closed form integrates exactly to Hs^2/16; the quadrature (simpson,
  // 20000 steps in ln omega over wp (e^-3, e^7)) is good to ~1e-12 and the
  // tail above e^7 wp holds ~1e-13 of the variance
  for (double tp : {6.0, 15.0}) {
    SpectrumParameters p{SpectrumType::kBretschneider, 11.4, tp, 3.3};
    const double wp = 2.0 * kPi / tp;
    const double m0 = IntegrateSpectrum(
        [&](double w) { return SpectralDensity(p, w, kG); }, wp);
    EXPECT_NEAR(m0, 11.4 * 11.4 / 16.0, 1e-9 * 11.4 * 11.4 / 16.0);
  }
}

TEST(SpectrumTest, JonswapVarianceWithinFewPercent) {
  // (1 - 0.287 ln gamma) is an approximate normalisation (DNV-RP-C205 3.5.5,
  // meant for gamma in 1..7). Measured with this quadrature the error is
  // 0.0, -0.2, +0.2, 0.0 and -1.75 % for the gammas below; 2.5 % is the
  // "few percent" bound we hold it to.
  const double hs = 6.0, tp = 11.0, wp = 2.0 * kPi / tp;
  for (double gamma : {1.0, 2.0, 3.3, 5.0, 7.0}) {
    SpectrumParameters p{SpectrumType::kJonswap, hs, tp, gamma};
    const double m0 = IntegrateSpectrum(
        [&](double w) { return SpectralDensity(p, w, kG); }, wp);
    EXPECT_NEAR(m0, hs * hs / 16.0, 0.025 * hs * hs / 16.0)
        << "gamma " << gamma;
  }
  // gamma = 1 is bretschneider exactly (ln 1 = 0)
  SpectrumParameters j{SpectrumType::kJonswap, hs, tp, 1.0};
  SpectrumParameters b{SpectrumType::kBretschneider, hs, tp, 3.3};
  for (double w : {0.3, 0.57, 1.0, 2.0}) {
    EXPECT_DOUBLE_EQ(SpectralDensity(j, w, kG), SpectralDensity(b, w, kG));
  }
}

TEST(SpectrumTest, JonswapShapeMatchesDefinition) {
  // spot values against the formula written out independently
  const double hs = 6.0, tp = 11.0, gamma = 3.3, wp = 2.0 * kPi / tp;
  SpectrumParameters p{SpectrumType::kJonswap, hs, tp, gamma};
  for (double w : {0.3, 0.9 * wp, wp, 1.1 * wp, 1.5}) {
    const double sigma = w <= wp ? 0.07 : 0.09;
    const double expected =
        0.3125 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) *
        std::exp(-1.25 * std::pow(wp / w, 4)) *
        (1.0 - 0.287 * std::log(gamma)) *
        std::pow(gamma, std::exp(-std::pow(w - wp, 2) /
                                 (2.0 * sigma * sigma * wp * wp)));
    // same formula, different rounding order: a few ulps
    EXPECT_NEAR(SpectralDensity(p, w, kG), expected, 1e-13 * expected);
  }
  EXPECT_EQ(SpectralDensity(p, 0.0, kG), 0.0);
  EXPECT_EQ(SpectralDensity(p, -1.0, kG), 0.0);
}

TEST(SpectrumTest, PeakAtOmegaP) {
  // both shapes have dS/domega = 0 exactly at wp: the neighbours on either
  // side (0.1 % and 1 % away) must be lower
  const double tp = 12.0, wp = 2.0 * kPi / tp;
  for (SpectrumType type :
       {SpectrumType::kBretschneider, SpectrumType::kJonswap}) {
    SpectrumParameters p{type, 5.0, tp, 3.3};
    const double peak = SpectralDensity(p, wp, kG);
    for (double d : {1e-3, 1e-2}) {
      EXPECT_LT(SpectralDensity(p, wp * (1.0 - d), kG), peak);
      EXPECT_LT(SpectralDensity(p, wp * (1.0 + d), kG), peak);
    }
  }
}

TEST(SpectrumTest, PiersonMoskowitzFromHs) {
  const double hs = 9.0;
  const double tp = PiersonMoskowitzPeakPeriod(hs, kG);
  // omega_p = (3.2 alpha)^(1/4) sqrt(g / Hs) = 0.401244 sqrt(g / Hs) for
  // alpha = 0.0081 (1e-6: the digits quoted)
  EXPECT_NEAR(2.0 * kPi / tp, 0.401244 * std::sqrt(kG / hs),
              1e-6 * std::sqrt(kG / hs));
  // the classical wind-speed form, omega_p = 0.877 g / U19.5 with
  // Hs = 0.21 U^2 / g, gives 0.4019 sqrt(g / Hs): the same within the 0.2 %
  // rounding of its published constants
  EXPECT_NEAR(2.0 * kPi / tp, 0.877 * std::sqrt(0.21) * std::sqrt(kG / hs),
              2e-3 * std::sqrt(kG / hs));
  // the pierson-moskowitz spectrum is alpha g^2 w^-5 exp(-1.25 (wp/w)^4)
  SpectrumParameters pm{SpectrumType::kPiersonMoskowitz, hs, 0.0, 3.3};
  const double wp = 2.0 * kPi / tp;
  for (double w : {0.2, 0.4, 0.8, 1.6}) {
    const double expected = 0.0081 * kG * kG * std::pow(w, -5) *
                            std::exp(-1.25 * std::pow(wp / w, 4));
    // rounding of two equivalent forms: a few ulps
    EXPECT_NEAR(SpectralDensity(pm, w, kG), expected, 1e-13 * expected);
  }
  // and it is bretschneider at that peak period
  SpectrumParameters b{SpectrumType::kBretschneider, hs, tp, 3.3};
  EXPECT_DOUBLE_EQ(SpectralDensity(pm, 0.5, kG), SpectralDensity(b, 0.5, kG));
}

TEST(DiscretiseSpectrumTest, BandsAmplitudesAndInfo) {
  IrregularSeaOptions o;
  o.spectrum = {SpectrumType::kBretschneider, 11.4, 15.0, 3.3};
  o.n_components = 400;
  o.seed = 42;
  o.heading = 0.25;
  const double depth = 450.0;
  IrregularSeaInfo info;
  const std::vector<WaveComponent> sea =
      DiscretiseSpectrum(o, depth, kG, &info);
  ASSERT_EQ(sea.size(), 400u);

  const double wp = 2.0 * kPi / 15.0;
  EXPECT_DOUBLE_EQ(info.omega_min, 0.5 * wp);
  EXPECT_DOUBLE_EQ(info.omega_max, 4.0 * wp);
  EXPECT_DOUBLE_EQ(info.delta_omega, 3.5 * wp / 400);
  EXPECT_DOUBLE_EQ(info.repetition_period, 2.0 * kPi / info.delta_omega);
  EXPECT_DOUBLE_EQ(info.variance_target, 11.4 * 11.4 / 16.0);

  double variance = 0.0;
  for (int i = 0; i < 400; ++i) {
    const WaveComponent& c = sea[i];
    // inside its own band
    EXPECT_GE(c.omega, info.omega_min + i * info.delta_omega);
    EXPECT_LT(c.omega, info.omega_min + (i + 1) * info.delta_omega);
    EXPECT_GE(c.phase, 0.0);
    EXPECT_LT(c.phase, 2.0 * kPi);
    EXPECT_EQ(c.heading, 0.25);
    EXPECT_EQ(c.k, WaveNumber(c.omega, depth, kG));
    // a_n = sqrt(2 S dw), up to the rounding of the square root
    const double s = SpectralDensity(o.spectrum, c.omega, kG);
    EXPECT_NEAR(c.amplitude, std::sqrt(2.0 * s * info.delta_omega),
                1e-15 * c.amplitude + 1e-300);
    variance += 0.5 * c.amplitude * c.amplitude;
  }
  EXPECT_NEAR(info.variance_discrete, variance, 1e-12 * variance);

  // the band sum is a midpoint-like rule with random nodes: against the
  // exact integral over [0.5, 4] wp it is within ~0.1 % for 400 bands (we
  // allow 0.5 %); the range itself misses ~0.5 % of Hs^2/16 (the w^-5 tail
  // above 4 wp holds (5/64)(1/4)^4 Hs^2 = 0.49 % of it), hence 1 % overall.
  // The exact integral over the band range, by a fine midpoint rule:
  double m0_range = 0.0;
  const int n_fine = 200000;
  const double dw_fine = (info.omega_max - info.omega_min) / n_fine;
  for (int i = 0; i < n_fine; ++i) {
    m0_range +=
        SpectralDensity(o.spectrum, info.omega_min + (i + 0.5) * dw_fine, kG) *
        dw_fine;
  }
  EXPECT_NEAR(info.variance_discrete, m0_range, 5e-3 * m0_range);
  EXPECT_NEAR(info.variance_discrete, info.variance_target,
              1e-2 * info.variance_target);
  EXPECT_LT(info.variance_discrete, info.variance_target);
}

TEST(DiscretiseSpectrumTest, PortableDrawOrder) {
  // the documented generator: mt19937_64(seed), u = (gen() >> 11) 2^-53, one
  // frequency offset then one phase per band
  IrregularSeaOptions o;
  o.spectrum = {SpectrumType::kJonswap, 4.0, 9.0, 2.0};
  o.n_components = 5;
  o.omega_min = 0.3;
  o.omega_max = 1.8;
  o.seed = 123456789;
  IrregularSeaInfo info;
  const std::vector<WaveComponent> sea = DiscretiseSpectrum(o, 80.0, kG, &info);
  EXPECT_EQ(info.omega_min, 0.3);
  EXPECT_EQ(info.omega_max, 1.8);
  std::mt19937_64 gen(123456789);
  for (int i = 0; i < 5; ++i) {
    const double u1 = static_cast<double>(gen() >> 11) * 0x1.0p-53;
    const double u2 = static_cast<double>(gen() >> 11) * 0x1.0p-53;
    EXPECT_DOUBLE_EQ(sea[i].omega, 0.3 + (i + u1) * 0.3);
    EXPECT_DOUBLE_EQ(sea[i].phase, 2.0 * kPi * u2);
  }
}

TEST(DiscretiseSpectrumTest, SeedDeterminesSea) {
  IrregularSeaOptions o;
  o.spectrum = {SpectrumType::kPiersonMoskowitz, 5.0, 0.0, 3.3};
  o.n_components = 50;
  o.seed = 3;
  IrregularSeaInfo info;
  const auto a = DiscretiseSpectrum(o, 100.0, kG, &info);
  const auto b = DiscretiseSpectrum(o, 100.0, kG, nullptr);
  o.seed = 4;
  const auto c = DiscretiseSpectrum(o, 100.0, kG, nullptr);
  // pierson-moskowitz took its peak from hs
  const double wp = 2.0 * kPi / PiersonMoskowitzPeakPeriod(5.0, kG);
  EXPECT_DOUBLE_EQ(info.omega_min, 0.5 * wp);
  int same_omega = 0, same_phase = 0;
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(a[i].omega, b[i].omega);
    EXPECT_EQ(a[i].phase, b[i].phase);
    EXPECT_EQ(a[i].amplitude, b[i].amplitude);
    EXPECT_EQ(a[i].k, b[i].k);
    same_omega += a[i].omega == c[i].omega;
    same_phase += a[i].phase == c[i].phase;
  }
  EXPECT_EQ(same_omega, 0);
  EXPECT_EQ(same_phase, 0);
}

TEST(DiscretiseSpectrumTest, ElevationRecordHasTargetVariance) {
  // sample variance of a 3-hour record at one point: the cross terms between
  // bands average out to ~a_i a_j / (|w_i - w_j| T), about 1 % here with
  // dw T ~ 60 for neighbours; 5 % holds with margin
  IrregularSeaOptions o;
  o.spectrum = {SpectrumType::kBretschneider, 6.0, 10.0, 3.3};
  o.n_components = 100;
  o.seed = 5;
  IrregularSeaInfo info;
  LinearWaveField field(DiscretiseSpectrum(o, 200.0, kG, &info), Sea(200.0),
                        Stretching::kWheeler, 0.0);
  double sum = 0.0, sum2 = 0.0;
  const int n = 10800;
  for (int i = 0; i < n; ++i) {
    const double eta = EtaAt(field, 1.0 * i, 3.0, -2.0);
    sum += eta;
    sum2 += eta * eta;
  }
  const double variance = sum2 / n - (sum / n) * (sum / n);
  EXPECT_NEAR(variance, info.variance_discrete, 0.05 * info.variance_discrete);
}

// ---------------------------------------------------------------- ramp

TEST(RampFactorTest, HalfCosine) {
  EXPECT_EQ(RampFactor(0.0, 20.0), 0.0);
  EXPECT_EQ(RampFactor(-3.0, 20.0), 0.0);
  EXPECT_NEAR(RampFactor(10.0, 20.0), 0.5, 1e-15);
  EXPECT_NEAR(RampFactor(5.0, 20.0), 0.5 * (1.0 - std::sqrt(0.5)), 1e-15);
  EXPECT_EQ(RampFactor(20.0, 20.0), 1.0);
  EXPECT_EQ(RampFactor(1e4, 20.0), 1.0);
  EXPECT_EQ(RampFactor(0.0, 0.0), 1.0);
  EXPECT_EQ(RampFactor(-1.0, -5.0), 1.0);
}

// ---------------------------------------------------------------- field

TEST(LinearWaveFieldTest, AiryClosedFormsFiniteDepth) {
  const double a = 1.5, omega = 2.0 * kPi / 8.0, depth = 30.0;
  const double heading = 0.7, phase = 0.3;
  const WaveComponent c = Component(a, omega, depth, heading, phase);
  const double k = c.k;
  LinearWaveField field({c}, Sea(depth), Stretching::kNone, 0.0);
  const Scales scale = ScalesOf({c}, depth);
  EXPECT_EQ(field.MaxOmega(), omega);

  for (double t : {0.0, 1.3, 7.7}) {
    for (double x : {-20.0, 3.0}) {
      for (double z : {-30.0, -17.0, -2.5, 0.0}) {
        const double y = 0.5 * x + 4.0;
        const double theta =
            k * (x * std::cos(heading) + y * std::sin(heading)) - omega * t +
            phase;
        const double ch = std::cosh(k * (z + depth));
        const double sh = std::sinh(k * (z + depth));
        const double horizontal = a * omega * ch / std::sinh(k * depth);
        WaveKinematics expected;
        expected.velocity << horizontal * std::cos(theta) * std::cos(heading),
            horizontal * std::cos(theta) * std::sin(heading),
            a * omega * sh / std::sinh(k * depth) * std::sin(theta);
        expected.acceleration
            << omega * horizontal * std::sin(theta) * std::cos(heading),
            omega * horizontal * std::sin(theta) * std::sin(heading),
            -a * omega * omega * sh / std::sinh(k * depth) * std::cos(theta);
        expected.dynamic_pressure =
            kRho * kG * a * ch / std::cosh(k * depth) * std::cos(theta);
        // cosh/sinh and the exponential form agree to a few ulps of the
        // largest term; 1e-13 of the scale
        ExpectKinematicsNear(KinematicsAt(field, t, Eigen::Vector3d(x, y, z)),
                             expected, scale, 1e-13, "airy");
        EXPECT_NEAR(EtaAt(field, t, x, y), a * std::cos(theta), 1e-13 * a);
      }
    }
  }
}

TEST(LinearWaveFieldTest, DeepWaterDecaysAsExpKz) {
  // kh ~ 6000: cosh(kh) overflows, the field must still be e^{kz}
  const double a = 2.0, omega = 2.0 * kPi / 8.0;
  for (double depth : {1e5, kInf}) {
    const WaveComponent c = Component(a, omega, depth, 0.0, 0.0);
    const double k = omega * omega / kG;
    LinearWaveField field({c}, Sea(depth), Stretching::kNone, 0.0);
    for (double z : {0.0, -10.0, -80.0}) {
      const double x = 17.0, t = 2.1;
      const double theta = k * x - omega * t;
      const double e = std::exp(k * z);
      const WaveKinematics kin =
          KinematicsAt(field, t, Eigen::Vector3d(x, 0.0, z), true);
      // rounding only (kz computed once, exp to 1 ulp): 1e-13 of the scale
      const double tol_u = 1e-13 * a * omega;
      EXPECT_NEAR(kin.velocity.x(), a * omega * e * std::cos(theta), tol_u);
      EXPECT_NEAR(kin.velocity.y(), 0.0, tol_u);
      EXPECT_NEAR(kin.velocity.z(), a * omega * e * std::sin(theta), tol_u);
      EXPECT_NEAR(kin.acceleration.x(), a * omega * omega * e * std::sin(theta),
                  tol_u * omega);
      EXPECT_NEAR(kin.acceleration.z(),
                  -a * omega * omega * e * std::cos(theta), tol_u * omega);
      EXPECT_NEAR(kin.dynamic_pressure, kRho * kG * a * e * std::cos(theta),
                  1e-13 * kRho * kG * a);
      EXPECT_TRUE(kin.d_velocity.allFinite());
      EXPECT_NEAR(kin.d_velocity(2, 2), k * kin.velocity.z(), k * tol_u);
    }
  }
}

TEST(LinearWaveFieldTest, PhasesOverAWideRangeOfArguments) {
  // three components (an odd count, so one padded lane), positions from 0 to
  // 2e7 m: phases k.x up to ~1e7 rad, past the range where the field's own
  // sin/cos hands over to libm (1e6). The field forms k.x as kx x + ky y,
  // the reference as k (x cos + y sin): they differ by a few ulps of the
  // phase, so the tolerance is 1e-15 (|phase| + 1) per unit amplitude (4.5
  // ulps), plus 1e-15 for the sum.
  const double depth = 100.0;
  const std::vector<WaveComponent> sea = {Component(0.7, 0.4, depth, 0.3, 1.0),
                                          Component(1.1, 0.9, depth, -2.0, 4.0),
                                          Component(0.2, 2.5, depth, 1.7, 0.5)};
  LinearWaveField field(sea, Sea(depth), Stretching::kNone, 0.0);
  const double t = 1234.5;
  for (int i = -60; i <= 60; ++i) {
    const double r =
        i == 0 ? 0.0 : std::copysign(std::pow(10.0, std::abs(i) / 8.5), i);
    const double x = r, y = -0.37 * r + 3.0;
    double expected = 0.0, expected_x = 0.0, tol = 1e-15;
    for (const WaveComponent& c : sea) {
      const double theta =
          c.k * (x * std::cos(c.heading) + y * std::sin(c.heading)) -
          c.omega * t + c.phase;
      expected += c.amplitude * std::cos(theta);
      expected_x -= c.amplitude * c.k * std::cos(c.heading) * std::sin(theta);
      tol += 1e-15 * (std::abs(theta) + 1.0) * c.amplitude * (1.0 + c.k);
    }
    std::vector<SurfaceSample> out;
    field.Elevation(t, {Eigen::Vector2d(x, y)}, true, &out);
    EXPECT_NEAR(out[0].height, expected, tol) << "x " << x;
    EXPECT_NEAR(out[0].gradient.x(), expected_x, tol) << "x " << x;
  }
}

TEST(LinearWaveFieldTest, DepthDecayAccurateToTinyValues) {
  // deep water (kh ~ 6000): the velocity amplitude is a w e^{kz} to the
  // last digits even where e^{kz} is 1e-270 (kz = -620); 1e-13 relative to
  // the value itself. Below kz = -700 the field's exp stops at e^-700
  // (~1e-304, zero for any use), so the check stops there.
  const double a = 2.0, omega = 2.0 * kPi / 8.0, depth = 1e5;
  const WaveComponent c = Component(a, omega, depth, 0.0, 0.0);
  LinearWaveField field({c}, Sea(depth), Stretching::kNone, 0.0);
  for (double kz = 0.0; kz > -700.0; kz -= 7.3) {
    const double z = kz / c.k;
    const WaveKinematics kin =
        KinematicsAt(field, 3.0, Eigen::Vector3d(0.0, 0.0, z));
    const double expected = a * omega * std::exp(c.k * z);
    // hypot: the squares in norm() would underflow
    EXPECT_NEAR(std::hypot(kin.velocity.x(), kin.velocity.z()), expected,
                1e-13 * expected)
        << "kz " << kz;
  }
  EXPECT_LT(KinematicsAt(field, 3.0, Eigen::Vector3d(0.0, 0.0, -800.0 / c.k))
                .velocity.norm(),
            1e-300);
}

TEST(LinearWaveFieldTest, BatchEqualsSinglePoints) {
  // one call for many points (columns of points at the same x, y, dry and
  // below-bed points among them) gives what one call per point gives
  const double depth = 60.0;
  const std::vector<WaveComponent> sea = CrossingSea(depth);
  for (Stretching stretching :
       {Stretching::kNone, Stretching::kVertical, Stretching::kExtrapolation,
        Stretching::kWheeler}) {
    LinearWaveField field(sea, Sea(depth), stretching, 0.0);
    std::vector<Eigen::Vector3d> points;
    for (int j = 0; j < 4; ++j) {
      for (double z : {-70.0, -60.0, -31.0, -2.0, 0.0, 0.8, 2.5, 5.0}) {
        points.emplace_back(3.0 * j, -2.0 * j, z);
      }
      points.emplace_back(3.0 * j + 0.5, 1.0, -1.0);
    }
    for (bool gradient : {false, true}) {
      std::vector<WaveKinematics> batch;
      field.Kinematics(17.0, points, gradient, &batch);
      ASSERT_EQ(batch.size(), points.size());
      for (size_t i = 0; i < points.size(); ++i) {
        const WaveKinematics one =
            KinematicsAt(field, 17.0, points[i], gradient);
        EXPECT_EQ(batch[i].velocity, one.velocity);
        EXPECT_EQ(batch[i].acceleration, one.acceleration);
        EXPECT_EQ(batch[i].dynamic_pressure, one.dynamic_pressure);
        EXPECT_EQ(batch[i].d_velocity, one.d_velocity);
        EXPECT_EQ(batch[i].d_acceleration, one.d_acceleration);
        EXPECT_EQ(batch[i].d_dynamic_pressure, one.d_dynamic_pressure);
        if (!gradient) {
          EXPECT_EQ(batch[i].d_velocity.norm(), 0.0);
        }
      }
    }
  }
}

TEST(LinearWaveFieldTest, CalmWaterAndRamp) {
  LinearWaveField calm({}, Sea(50.0), Stretching::kWheeler, 0.0);
  EXPECT_EQ(calm.MaxOmega(), 0.0);
  ExpectZero(KinematicsAt(calm, 3.0, Eigen::Vector3d(1, 2, -3), true), "calm");
  EXPECT_EQ(EtaAt(calm, 3.0, 1.0, 2.0), 0.0);

  // with linear (no) stretching every output scales with the ramp exactly
  const double depth = 60.0;
  const std::vector<WaveComponent> sea = CrossingSea(depth);
  LinearWaveField ramped(sea, Sea(depth), Stretching::kNone, 30.0);
  LinearWaveField full(sea, Sea(depth), Stretching::kNone, 0.0);
  EXPECT_EQ(ramped.stretching(), Stretching::kNone);
  const double t = 9.0, r = RampFactor(t, 30.0);
  const Eigen::Vector3d p(4.0, -3.0, -6.0);
  const WaveKinematics a = KinematicsAt(ramped, t, p, true);
  const WaveKinematics b = KinematicsAt(full, t, p, true);
  EXPECT_TRUE(a.velocity.isApprox(r * b.velocity, 1e-14));
  EXPECT_TRUE(a.acceleration.isApprox(r * b.acceleration, 1e-14));
  EXPECT_NEAR(a.dynamic_pressure, r * b.dynamic_pressure,
              1e-14 * std::abs(b.dynamic_pressure));
  EXPECT_TRUE(a.d_velocity.isApprox(r * b.d_velocity, 1e-14));
  EXPECT_NEAR(EtaAt(ramped, t, 4.0, -3.0), r * EtaAt(full, t, 4.0, -3.0),
              1e-14);
  ExpectZero(KinematicsAt(ramped, 0.0, p, true), "t = 0");
}

TEST(LinearWaveFieldTest, LinearFieldIsIncompressibleAndIrrotational) {
  // below the SWL the linear field is a potential flow: div u = 0 and
  // du_i/dx_j symmetric, to rounding of the sum (1e-12 of k * velocity scale)
  const double depth = 60.0;
  const std::vector<WaveComponent> sea = CrossingSea(depth);
  LinearWaveField field(sea, Sea(depth), Stretching::kNone, 0.0);
  const double tol = 1e-12 * ScalesOf(sea, depth).velocity;
  for (double z : {-59.0, -30.0, -3.0, 0.0}) {
    const WaveKinematics kin =
        KinematicsAt(field, 12.0, Eigen::Vector3d(5.0, 8.0, z), true);
    EXPECT_NEAR(kin.d_velocity.trace(), 0.0, tol);
    EXPECT_LT((kin.d_velocity - kin.d_velocity.transpose()).norm(), tol);
  }
}

TEST(LinearWaveFieldTest, WheelerAtSurfaceEqualsLinearAtSwl) {
  // at z = eta the stretched coordinate is exactly 0: the same sums as the
  // linear field at z = 0; the rounding of eta and of h (z - eta)/(h + eta)
  // leaves ~1e-15 relative, we ask 1e-12. One time is inside the ramp, where
  // the stretching must use the ramped surface. At the bed, z' = -h always.
  const double depth = 60.0;
  const std::vector<WaveComponent> sea = CrossingSea(depth);
  const Scales scale = ScalesOf(sea, depth);
  for (double depth_used : {depth, kInf}) {
    LinearWaveField wheeler(sea, Sea(depth_used), Stretching::kWheeler, 20.0);
    LinearWaveField linear(sea, Sea(depth_used), Stretching::kNone, 20.0);
    for (double t : {7.0, 23.5, 61.25, 140.0}) {
      for (int j = 0; j < 6; ++j) {
        const double x = -40.0 + 17.0 * j, y = 11.0 - 5.0 * j;
        const double eta = EtaAt(wheeler, t, x, y);
        ExpectKinematicsNear(
            KinematicsAt(wheeler, t, Eigen::Vector3d(x, y, eta)),
            KinematicsAt(linear, t, Eigen::Vector3d(x, y, 0.0)), scale, 1e-12,
            "wheeler at eta");
        if (std::isfinite(depth_used)) {
          ExpectKinematicsNear(
              KinematicsAt(wheeler, t, Eigen::Vector3d(x, y, -depth)),
              KinematicsAt(linear, t, Eigen::Vector3d(x, y, -depth)), scale,
              1e-12, "wheeler at bed");
        }
        ExpectZero(
            KinematicsAt(wheeler, t, Eigen::Vector3d(x, y, eta + 1e-9), true),
            "wheeler above eta");
      }
    }
  }
}

TEST(LinearWaveFieldTest, StretchingBranches) {
  const double depth = 60.0;
  const std::vector<WaveComponent> sea = CrossingSea(depth);
  const Scales scale = ScalesOf(sea, depth);
  LinearWaveField none(sea, Sea(depth), Stretching::kNone, 0.0);
  LinearWaveField vertical(sea, Sea(depth), Stretching::kVertical, 0.0);
  LinearWaveField extrapolation(sea, Sea(depth), Stretching::kExtrapolation,
                                0.0);
  LinearWaveField wheeler(sea, Sea(depth), Stretching::kWheeler, 0.0);

  // the wetted surface: 0 for none, eta for the others
  {
    const std::vector<Eigen::Vector2d> xy = {{0.0, 0.0}, {13.0, -7.0}};
    std::vector<SurfaceSample> eta, wet;
    none.Elevation(4.0, xy, true, &eta);
    none.WettedSurface(4.0, xy, true, &wet);
    for (const SurfaceSample& s : wet) {
      EXPECT_EQ(s.height, 0.0);
      EXPECT_EQ(s.gradient.norm(), 0.0);
    }
    for (const LinearWaveField* f : {&vertical, &extrapolation, &wheeler}) {
      f->WettedSurface(4.0, xy, true, &wet);
      for (size_t i = 0; i < xy.size(); ++i) {
        EXPECT_EQ(wet[i].height, eta[i].height);
        EXPECT_EQ(wet[i].gradient, eta[i].gradient);
      }
    }
  }

  // under a crest
  double t, x, y;
  ASSERT_TRUE(FindExtreme(none, 1.0, &t, &x, &y));
  const double crest = EtaAt(none, t, x, y);
  const Eigen::Vector3d half(x, y, 0.5 * crest);
  const Eigen::Vector3d swl(x, y, 0.0);
  const Eigen::Vector3d above(x, y, crest + 0.01);
  const Eigen::Vector3d below(x, y, -7.0);
  const WaveKinematics at_swl = KinematicsAt(none, t, swl, true);

  // none: zero above the SWL, linear below
  ExpectZero(KinematicsAt(none, t, half, true), "none above SWL");
  // vertical: the SWL values above it, linear below, zero above eta
  ExpectKinematicsNear(KinematicsAt(vertical, t, half), at_swl, scale, 1e-14,
                       "vertical at eta/2");
  ExpectKinematicsNear(KinematicsAt(vertical, t, below),
                       KinematicsAt(none, t, below), scale, 1e-14,
                       "vertical below SWL");
  ExpectZero(KinematicsAt(vertical, t, above, true), "vertical above eta");
  // extrapolation: f(0) + z df/dz(0), df/dz from the linear gradient (itself
  // checked against differences below); rounding only, 1e-13
  {
    const double dz = half.z();
    WaveKinematics expected = at_swl;
    expected.velocity += dz * at_swl.d_velocity.col(2);
    expected.acceleration += dz * at_swl.d_acceleration.col(2);
    expected.dynamic_pressure += dz * at_swl.d_dynamic_pressure(2);
    ExpectKinematicsNear(KinematicsAt(extrapolation, t, half), expected, scale,
                         1e-13, "extrapolation at eta/2");
    // the pressure grows above the SWL (d p_d / dz > 0 under a crest) and
    // the result differs from vertical stretching
    EXPECT_GT(at_swl.d_dynamic_pressure(2), 0.0);
    EXPECT_GT(KinematicsAt(extrapolation, t, half).dynamic_pressure,
              at_swl.dynamic_pressure);
  }
  ExpectKinematicsNear(KinematicsAt(extrapolation, t, below),
                       KinematicsAt(none, t, below), scale, 1e-14,
                       "extrapolation below SWL");
  ExpectZero(KinematicsAt(extrapolation, t, above, true),
             "extrapolation above eta");
  // wheeler at eta/2: the linear formulas at h (eta/2 - eta) / (h + eta)
  {
    const double z_stretched = depth * (0.5 * crest - crest) / (depth + crest);
    ExpectKinematicsNear(
        KinematicsAt(wheeler, t, half),
        KinematicsAt(none, t, Eigen::Vector3d(x, y, z_stretched)), scale, 1e-13,
        "wheeler at eta/2");
  }

  // in a trough, points between eta and the SWL are dry except for none
  ASSERT_TRUE(FindExtreme(none, -1.0, &t, &x, &y));
  const double trough = EtaAt(none, t, x, y);
  const Eigen::Vector3d in_trough(x, y, 0.5 * trough);
  for (const LinearWaveField* f : {&vertical, &extrapolation, &wheeler}) {
    ExpectZero(KinematicsAt(*f, t, in_trough, true), "dry in trough");
  }
  EXPECT_GT(KinematicsAt(none, t, in_trough).velocity.norm(), 0.0);

  // below the sea bed: the values at z = -h, no z-dependence
  for (const LinearWaveField* f :
       {&none, &vertical, &extrapolation, &wheeler}) {
    const WaveKinematics deep =
        KinematicsAt(*f, t, Eigen::Vector3d(x, y, -depth - 5.0), true);
    const WaveKinematics bed =
        KinematicsAt(*f, t, Eigen::Vector3d(x, y, -depth), true);
    ExpectKinematicsNear(deep, bed, scale, 0.0, "below bed");
    EXPECT_EQ(deep.d_velocity.col(2).norm(), 0.0);
    EXPECT_EQ(deep.d_acceleration.col(2).norm(), 0.0);
    EXPECT_EQ(deep.d_dynamic_pressure(2), 0.0);
    EXPECT_NEAR(deep.velocity.z(), 0.0, 1e-15 * scale.velocity);  // w(-h) = 0
  }
}

// the quantities returned at a point as 7 numbers (u, du/dt, p_d)
Eigen::Matrix<double, 7, 1> Values(const WaveKinematics& k) {
  Eigen::Matrix<double, 7, 1> v;
  v << k.velocity, k.acceleration, k.dynamic_pressure;
  return v;
}

// MacCamyFuchsFactor of every component of a sea for a cylinder of this
// diameter
std::vector<std::complex<double>> MacCamyFuchsFactors(
    const std::vector<WaveComponent>& sea, double diameter) {
  std::vector<std::complex<double>> f;
  for (const WaveComponent& c : sea) {
    f.push_back(MacCamyFuchsFactor(0.5 * c.k * diameter));
  }
  return f;
}

TEST(LinearWaveFieldTest, GradientsMatchCentralDifferences) {
  // central differences with step 1e-4 m: truncation ~ (k step)^2 / 6 <
  // 1e-9 relative for k < 0.7 rad/m, rounding ~ 1e-16 / 1e-4 = 1e-12; the
  // gradients must agree to 1e-6 of the largest entry of each quantity's
  // gradient (any missing term, e.g. the eta-dependence of the wheeler
  // coordinate, is orders of magnitude larger). Points stay more than 1e-3 m
  // from the branch boundaries (SWL, eta, bed) so the differences never
  // straddle one.
  const double depth = 60.0, step = 1e-4, margin = 1e-3;
  const std::vector<WaveComponent> sea = CrossingSea(depth);
  const Scales scale = ScalesOf(sea, depth);
  int checked = 0;
  // the plain sea, and the sea with the MacCamy-Fuchs factors of a 12 m
  // cylinder on the horizontal acceleration (its own z-derivative sums)
  for (int variant = 0; variant < 8; ++variant) {
    const Stretching stretching =
        std::array<Stretching, 4>{Stretching::kNone, Stretching::kVertical,
                                  Stretching::kExtrapolation,
                                  Stretching::kWheeler}[variant % 4];
    const bool factored = variant >= 4;
    const auto plain =
        std::make_shared<LinearWaveField>(sea, Sea(depth), stretching, 25.0);
    const std::shared_ptr<const LinearWaveField> chosen =
        factored ? plain->WithHorizontalAccelerationFactors(
                       MacCamyFuchsFactors(sea, 12.0))
                 : plain;
    const LinearWaveField& field = *chosen;
    int above_swl = 0;
    for (double t : {9.0, 33.3, 71.9}) {  // the first inside the ramp
      for (int j = 0; j < 6; ++j) {
        const double x = -35.0 + 14.0 * j, y = 20.0 - 9.0 * j;
        // surface gradient
        std::vector<SurfaceSample> s;
        field.Elevation(t, {Eigen::Vector2d(x, y)}, true, &s);
        const double eta = s[0].height;
        const double slope_x =
            (EtaAt(field, t, x + step, y) - EtaAt(field, t, x - step, y)) /
            (2 * step);
        const double slope_y =
            (EtaAt(field, t, x, y + step) - EtaAt(field, t, x, y - step)) /
            (2 * step);
        const double slope_scale =
            std::max({std::abs(slope_x), std::abs(slope_y), 1e-3});
        EXPECT_NEAR(s[0].gradient.x(), slope_x, 1e-6 * slope_scale);
        EXPECT_NEAR(s[0].gradient.y(), slope_y, 1e-6 * slope_scale);

        std::vector<double> heights = {-depth - 3.0, -0.8 * depth, -21.0,
                                       -4.0,         -0.3,         eta - 0.05,
                                       0.5 * eta,    0.95 * eta,   0.3};
        for (double z : heights) {
          const double surface = stretching == Stretching::kNone ? 0.0 : eta;
          if (z > surface - margin) continue;  // dry, or at the surface
          if (std::abs(z) < margin || std::abs(z + depth) < margin) continue;
          const Eigen::Vector3d p(x, y, z);
          const WaveKinematics kin = KinematicsAt(field, t, p, true);
          Eigen::Matrix<double, 7, 3> fd;
          for (int axis = 0; axis < 3; ++axis) {
            Eigen::Vector3d dp = Eigen::Vector3d::Zero();
            dp(axis) = step;
            fd.col(axis) = (Values(KinematicsAt(field, t, p + dp)) -
                            Values(KinematicsAt(field, t, p - dp))) /
                           (2 * step);
          }
          Eigen::Matrix<double, 7, 3> analytic;
          analytic.topRows<3>() = kin.d_velocity;
          analytic.middleRows<3>(3) = kin.d_acceleration;
          analytic.bottomRows<1>() = kin.d_dynamic_pressure.transpose();
          // per quantity: velocity, acceleration, pressure rows; the floor
          // (1e-9 of the field scale per metre) only matters where a whole
          // gradient vanishes
          const int first[3] = {0, 3, 6}, rows[3] = {3, 3, 1};
          const double floor[3] = {1e-9 * scale.velocity,
                                   1e-9 * scale.acceleration,
                                   1e-9 * scale.pressure};
          for (int q = 0; q < 3; ++q) {
            const auto a = analytic.middleRows(first[q], rows[q]);
            const auto f = fd.middleRows(first[q], rows[q]);
            const double tol =
                1e-6 * std::max(f.cwiseAbs().maxCoeff(), floor[q]);
            EXPECT_LE((a - f).cwiseAbs().maxCoeff(), tol)
                << StretchingName(stretching) << (factored ? " factored" : "")
                << " t " << t << " p " << p.transpose() << " quantity " << q
                << "\nanalytic\n"
                << a << "\nfd\n"
                << f;
          }
          ++checked;
          above_swl += z > 0.0;
        }
      }
    }
    // the branches above the SWL were exercised too
    if (stretching != Stretching::kNone) {
      EXPECT_GE(above_swl, 10) << StretchingName(stretching);
    }
  }
  EXPECT_GT(checked, 2 * 4 * 3 * 6 * 4);
}

// MacCamy-Fuchs: the factor from tabulated Bessel values at ka = 1
// (Abramowitz & Stegun table 9.1: J0 0.7651976866, J1 0.4400505857,
// Y0 0.0882569642, Y1 -0.7812128213), so J1' = J0 - J1 = 0.3251471009 and
// Y1' = Y0 - Y1 = 0.8694697855: abs(R) = 2 / (pi abs(H1')) and a lead of
// atan(J1' / Y1'); its limit 1 + i pi x^2 / 4 at small ka; and the issue's
// Morison excess 1 / abs(R) - 1 of 10 % at ka 0.69 and 46 % at 1.0.
TEST(MacCamyFuchsTest, FactorAgainstTabulatedBesselFunctions) {
  const double j1p = 0.3251471009, y1p = 0.8694697855;
  const std::complex<double> r = MacCamyFuchsFactor(1.0);
  EXPECT_NEAR(std::abs(r), 2.0 / (kPi * std::hypot(j1p, y1p)), 1e-9);
  EXPECT_NEAR(std::arg(r), std::atan(j1p / y1p), 1e-9);
  EXPECT_NEAR(std::arg(r) * 180.0 / kPi, 20.50, 0.01);
  for (double x : {1e-7, 1e-3, 1e-2}) {
    const std::complex<double> rx = MacCamyFuchsFactor(x);
    // Y1' = 2 / (pi x^2) + ln(x / 2) / pi + O(1): the real part is
    // 1 - (x^2 / 2) (ln(x / 2) + c) + ..., the imaginary part
    // pi x^2 / 4 (1 + O(x^2 ln x))
    EXPECT_NEAR(rx.real(), 1.0, x * x * (1.0 - std::log(x)));
    EXPECT_GE(rx.real(), 1.0);
    EXPECT_NEAR(rx.imag(), 0.25 * kPi * x * x,
                5.0 * std::pow(x, 4) * (1.0 - std::log(x)));
  }
  EXPECT_NEAR(1.0 / std::abs(MacCamyFuchsFactor(0.69)) - 1.0, 0.10, 0.005);
  EXPECT_NEAR(1.0 / std::abs(MacCamyFuchsFactor(1.0)) - 1.0, 0.458, 0.005);
}

// The factors act on the horizontal acceleration only: with linear
// kinematics (no stretching) a component with factor R has the horizontal
// acceleration and gradient of the same component with amplitude a abs(R)
// and phase eps + arg R, and every other quantity of the plain field.
TEST(LinearWaveFieldTest, HorizontalAccelerationFactorsActOnlyThere) {
  const double depth = 60.0;
  const std::vector<WaveComponent> sea = CrossingSea(depth);
  const std::vector<std::complex<double>> factors =
      MacCamyFuchsFactors(sea, 20.0);
  std::vector<WaveComponent> rotated = sea;
  for (size_t n = 0; n < sea.size(); ++n) {
    rotated[n].amplitude *= std::abs(factors[n]);
    rotated[n].phase += std::arg(factors[n]);
  }
  for (Stretching st : {Stretching::kNone, Stretching::kWheeler}) {
    const auto plain =
        std::make_shared<LinearWaveField>(sea, Sea(depth), st, 5.0);
    const auto factored = plain->WithHorizontalAccelerationFactors(factors);
    EXPECT_EQ(factored->horizontal_acceleration_factors().size(), sea.size());
    const LinearWaveField equivalent(rotated, Sea(depth), st, 5.0);
    const Scales scale = ScalesOf(sea, depth);
    for (double t : {3.0, 17.5}) {
      std::vector<Eigen::Vector3d> points;
      for (int i = 0; i < 12; ++i) {
        points.emplace_back(-30.0 + 5.0 * i, 4.0 - i, -1.0 - 3.5 * i);
      }
      std::vector<WaveKinematics> kp, kf, ke;
      plain->Kinematics(t, points, true, &kp);
      factored->Kinematics(t, points, true, &kf);
      equivalent.Kinematics(t, points, true, &ke);
      std::vector<SurfaceSample> sp, sf;
      std::vector<Eigen::Vector2d> xy;
      for (const Eigen::Vector3d& p : points) xy.emplace_back(p.head<2>());
      plain->WettedSurface(t, xy, true, &sp);
      factored->WettedSurface(t, xy, true, &sf);
      for (size_t i = 0; i < points.size(); ++i) {
        EXPECT_EQ(sf[i].height, sp[i].height);
        EXPECT_EQ(kf[i].velocity, kp[i].velocity);
        EXPECT_EQ(kf[i].acceleration.z(), kp[i].acceleration.z());
        EXPECT_EQ(kf[i].dynamic_pressure, kp[i].dynamic_pressure);
        EXPECT_EQ(kf[i].d_velocity, kp[i].d_velocity);
        // d az/dz: a sum of its own with factors, -(d ax/dx + d ay/dy)
        // without; equal to round-off
        EXPECT_LE((kf[i].d_acceleration.row(2) - kp[i].d_acceleration.row(2))
                      .cwiseAbs()
                      .maxCoeff(),
                  1e-12 * scale.acceleration);
        if (st != Stretching::kNone) continue;
        // round-off of sums of 90 terms
        const double tol = 1e-12 * scale.acceleration;
        EXPECT_NEAR(kf[i].acceleration.x(), ke[i].acceleration.x(), tol);
        EXPECT_NEAR(kf[i].acceleration.y(), ke[i].acceleration.y(), tol);
        EXPECT_LE((kf[i].d_acceleration.topRows<2>() -
                   ke[i].d_acceleration.topRows<2>())
                      .cwiseAbs()
                      .maxCoeff(),
                  tol);
        // and the factors do change it (a 20 m cylinder in this sea)
        EXPECT_GT(std::abs(kf[i].acceleration.x() - kp[i].acceleration.x()),
                  1e-3 * std::abs(kp[i].acceleration.x()));
      }
    }
  }
}

// ------------------------------------------------- the precomputed sea

// RMS of the difference over RMS of the reference, accumulated sample by
// sample.
struct RelativeRms {
  double diff2 = 0.0, ref2 = 0.0;
  template <typename V>
  void Add(const V& a, const V& ref) {
    diff2 += (a - ref).squaredNorm();
    ref2 += ref.squaredNorm();
  }
  double value() const { return std::sqrt(diff2 / ref2); }
};

// n random points of the lattice tests' box (x, y in [-10, 10] m, z in
// [-22, 4] m), and their horizontal positions
void RandomPoints(std::mt19937_64* rng, int n,
                  std::vector<Eigen::Vector3d>* points,
                  std::vector<Eigen::Vector2d>* xy) {
  std::uniform_real_distribution<double> ux(-10, 10), uz(-22, 4);
  points->clear();
  xy->clear();
  for (int i = 0; i < n; ++i) {
    // drawn x, y, z in this order (as arguments of one call their order
    // would be unspecified)
    const double x = ux(*rng), y = ux(*rng), z = uz(*rng);
    points->emplace_back(x, y, z);
    xy->emplace_back(x, y);
  }
}

// The lattice against the direct sum it tabulates, for every stretching, in
// finite and infinite depth, on a crossing sea of two headings (so both
// lattices and their sum are exercised), at random points of the box and
// times. A lattice of resolution 0.35 rad errs by at most
// (3/128) 0.35^4 = 3.5e-4 per coordinate on the shortest component and
// much less on the energetic ones; three coordinates and the acceleration's
// weighting of the short waves (omega^2) make a few 1e-4 the expected RMS:
// measured (Release) at most 1.4e-4 for values (tolerance 5e-4). The
// gradients are those of the interpolant, one order less accurate
// ((kh)^3 / 12 per coordinate, 3.6e-3 on the shortest): measured at most
// 1.2e-3 (tolerance 4e-3).
TEST(PrecomputedWaveFieldTest, MatchesTheDirectSumItTabulates) {
  for (double depth : {70.0, kInf}) {
    for (Stretching st : {Stretching::kNone, Stretching::kVertical,
                          Stretching::kExtrapolation, Stretching::kWheeler}) {
      auto direct = std::make_shared<LinearWaveField>(CrossingSea(depth),
                                                      Sea(depth), st, 5.0);
      const PrecomputedSeaGrid grid = AutomaticSeaGrid(
          *direct, 0.35, 30.0, Eigen::Vector2d(-10, -10),
          Eigen::Vector2d(10, 10), -25.0);
      const PrecomputedWaveField pre(direct, grid);
      std::mt19937_64 rng(3);
      std::uniform_real_distribution<double> ut(0, 30);
      RelativeRms vel, acc, pres, eta, d_vel, d_acc, d_pres, d_eta;
      std::vector<WaveKinematics> kd, kp;
      std::vector<SurfaceSample> ed, ep;
      int compared = 0;
      for (int it = 0; it < 40; ++it) {
        const double t = ut(rng);
        std::vector<Eigen::Vector3d> points;
        std::vector<Eigen::Vector2d> xy;
        RandomPoints(&rng, 60, &points, &xy);
        direct->Kinematics(t, points, true, &kd);
        pre.Kinematics(t, points, true, &kp);
        direct->Elevation(t, xy, true, &ed);
        pre.Elevation(t, xy, true, &ep);
        for (size_t i = 0; i < points.size(); ++i) {
          eta.Add(Eigen::Matrix<double, 1, 1>(ep[i].height),
                  Eigen::Matrix<double, 1, 1>(ed[i].height));
          d_eta.Add(ep[i].gradient, ed[i].gradient);
          // a point within 1 cm of the surface may be wet in one and dry
          // in the other (the surfaces differ by ~1e-4 of the amplitude)
          if (std::abs(points[i].z() - ed[i].height) < 0.01) continue;
          vel.Add(kp[i].velocity, kd[i].velocity);
          acc.Add(kp[i].acceleration, kd[i].acceleration);
          pres.Add(Eigen::Matrix<double, 1, 1>(kp[i].dynamic_pressure),
                   Eigen::Matrix<double, 1, 1>(kd[i].dynamic_pressure));
          d_vel.Add(kp[i].d_velocity, kd[i].d_velocity);
          d_acc.Add(kp[i].d_acceleration, kd[i].d_acceleration);
          d_pres.Add(kp[i].d_dynamic_pressure, kd[i].d_dynamic_pressure);
          if (kd[i].velocity.squaredNorm() > 0.0) ++compared;
        }
      }
      SCOPED_TRACE("depth " + std::to_string(depth) + ", stretching " +
                   StretchingName(st));
      EXPECT_GT(compared, 1000);
      EXPECT_LT(eta.value(), 5e-4);
      EXPECT_LT(vel.value(), 5e-4);
      EXPECT_LT(acc.value(), 5e-4);
      EXPECT_LT(pres.value(), 5e-4);
      EXPECT_LT(d_eta.value(), 4e-3);
      EXPECT_LT(d_vel.value(), 4e-3);
      EXPECT_LT(d_acc.value(), 4e-3);
      EXPECT_LT(d_pres.value(), 4e-3);
      // in infinite depth Wheeler's evaluation height is z - eta: under a
      // crest a point near the box's bottom falls below z_min, and is
      // summed directly
      if (st == Stretching::kWheeler && std::isinf(depth)) {
        EXPECT_LT(pre.stats().fallback_points, 24);  // 1 % of the points
      } else {
        EXPECT_EQ(pre.stats().fallback_points, 0);
      }
      EXPECT_EQ(pre.stats().headings, 2);
      std::printf("depth %g %-13s eta %.1e vel %.1e acc %.1e p %.1e | grad "
                  "eta %.1e vel %.1e acc %.1e p %.1e | %.1f MB\n",
                  depth, StretchingName(st).c_str(), eta.value(), vel.value(),
                  acc.value(), pres.value(), d_eta.value(), d_vel.value(),
                  d_acc.value(), d_pres.value(), pre.stats().memory_mb);
    }
  }
}

// The crossing sea with its frequencies moved to whole multiples of
// 2 pi / period, as a DFT's bins or HydroDyn's WaveMod 2 sea have them, and
// given as periods rounded to 10 significant digits (as a case file would
// carry them: each frequency then is off its multiple by ~1e-11).
std::vector<WaveComponent> CommensurateSea(double depth, double period) {
  std::vector<WaveComponent> sea = CrossingSea(depth);
  const double d_omega = 2.0 * M_PI / period;
  for (WaveComponent& c : sea) {
    const double j = std::max(1.0, std::round(c.omega / d_omega));
    char text[32];
    std::snprintf(text, sizeof(text), "%.10g", period / j);
    c.omega = 2.0 * M_PI / std::atof(text);
    c.k = WaveNumber(c.omega, depth, kG);
  }
  return sea;
}

// Tiles filled by the inverse FFT hold what the recurrence puts there: on a
// commensurate crossing sea (two headings, bins shared by several
// components), every stretching, served past one period (the series wraps
// around), both lattices on the same samples (the FFT's dt, which divides
// the period). Both sum in float: the recurrence's terms carry ~6e-8
// relative each and its double phases drift by ~1e-13 per step; the FFT's
// rounding grows as log2 M: measured RMS differences below 2e-7 of the
// values (tolerance 1e-5, an order below the lattice's interpolation error
// against the direct sum) and 7e-6 of the gradients, whose interpolation
// weights (~1 / dx) amplify the rounding (tolerance 5e-5). The FFT lattice
// also meets the direct-sum tolerance of the test above.
TEST(PrecomputedWaveFieldTest, FftFillEqualsTheRecurrence) {
  const double depth = 70.0, period = 40.0, t_end = 95.0;
  for (Stretching st : {Stretching::kNone, Stretching::kExtrapolation,
                        Stretching::kWheeler}) {
    auto direct = std::make_shared<LinearWaveField>(
        CommensurateSea(depth, period), Sea(depth), st, 5.0);
    PrecomputedSeaGrid grid = AutomaticSeaGrid(
        *direct, 0.35, t_end, Eigen::Vector2d(-10, -10),
        Eigen::Vector2d(10, 10), -25.0);
    grid.fill = SeaFill::kFft;
    const PrecomputedWaveField fft(direct, grid);
    const PrecomputedSeaStats fs = fft.stats();
    ASSERT_TRUE(fs.fft_fill);
    EXPECT_NEAR(fs.fft_period, period, 1e-9);
    EXPECT_NEAR(fs.fft_samples * fft.grid().dt, period, 1e-9);
    EXPECT_LE(fft.grid().dt, grid.dt);  // shortened, never lengthened
    int r = fs.fft_samples;
    for (int p : {2, 3, 5, 7}) {
      while (r % p == 0) r /= p;
    }
    EXPECT_EQ(r, 1) << fs.fft_samples << " is not 7-smooth";
    PrecomputedSeaGrid same = fft.grid();
    same.fill = SeaFill::kRecurrence;
    const PrecomputedWaveField rec(direct, same);
    EXPECT_FALSE(rec.stats().fft_fill);
    EXPECT_EQ(rec.grid().dt, fft.grid().dt);

    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> ut(0, t_end);
    RelativeRms vel, acc, pres, eta, d_vel, vs_direct;
    std::vector<WaveKinematics> kf, kr, kd;
    std::vector<SurfaceSample> ef, er;
    for (int it = 0; it < 30; ++it) {
      const double t = ut(rng);
      std::vector<Eigen::Vector3d> points;
      std::vector<Eigen::Vector2d> xy;
      RandomPoints(&rng, 40, &points, &xy);
      fft.Kinematics(t, points, true, &kf);
      rec.Kinematics(t, points, true, &kr);
      direct->Kinematics(t, points, false, &kd);
      fft.Elevation(t, xy, true, &ef);
      rec.Elevation(t, xy, true, &er);
      for (size_t i = 0; i < points.size(); ++i) {
        eta.Add(Eigen::Matrix<double, 1, 1>(ef[i].height),
                Eigen::Matrix<double, 1, 1>(er[i].height));
        if (std::abs(points[i].z() - er[i].height) < 0.01) continue;
        vel.Add(kf[i].velocity, kr[i].velocity);
        acc.Add(kf[i].acceleration, kr[i].acceleration);
        pres.Add(Eigen::Matrix<double, 1, 1>(kf[i].dynamic_pressure),
                 Eigen::Matrix<double, 1, 1>(kr[i].dynamic_pressure));
        d_vel.Add(kf[i].d_velocity, kr[i].d_velocity);
        vs_direct.Add(kf[i].acceleration, kd[i].acceleration);
      }
    }
    SCOPED_TRACE(StretchingName(st));
    EXPECT_LT(eta.value(), 1e-5);
    EXPECT_LT(vel.value(), 1e-5);
    EXPECT_LT(acc.value(), 1e-5);
    EXPECT_LT(pres.value(), 1e-5);
    EXPECT_LT(d_vel.value(), 5e-5);
    EXPECT_LT(vs_direct.value(), 5e-4);
    EXPECT_EQ(fft.stats().fallback_points, 0);
    std::printf("%-13s fft vs recurrence: eta %.1e vel %.1e acc %.1e p %.1e "
                "grad %.1e | vs direct acc %.1e | M %d\n",
                StretchingName(st).c_str(), eta.value(), vel.value(),
                acc.value(), pres.value(), d_vel.value(), vs_direct.value(),
                fs.fft_samples);
  }
}

// The FFT needs commensurate frequencies: random frequencies within bins
// (the spectra's discretisation) keep the recurrence even when the FFT is
// asked for, and leave dt as given; so does a sea whose frequencies drift
// off their multiples by more than the tolerance over the run. Automatic
// choice: the FFT for a broad commensurate sea over several periods, the
// recurrence for a single component (one product a sample).
// A factored sea (MacCamy-Fuchs of a 12 m cylinder) tabulated: the lattice
// against its direct sum, by the recurrence and by the FFT, with the
// bounds of MatchesTheDirectSumItTabulates (the factors have abs <= 1 and
// change the phases only: the interpolation error is the plain sea's).
TEST(PrecomputedWaveFieldTest, FactoredSeaMatchesItsDirectSum) {
  const double depth = 70.0, period = 40.0, t_end = 60.0;
  for (SeaFill fill : {SeaFill::kRecurrence, SeaFill::kFft}) {
    for (Stretching st : {Stretching::kNone, Stretching::kExtrapolation,
                          Stretching::kWheeler}) {
      const std::vector<WaveComponent> sea = CommensurateSea(depth, period);
      const auto direct =
          std::make_shared<LinearWaveField>(sea, Sea(depth), st, 5.0)
              ->WithHorizontalAccelerationFactors(MacCamyFuchsFactors(sea, 12.0));
      PrecomputedSeaGrid grid = AutomaticSeaGrid(
          *direct, 0.35, t_end, Eigen::Vector2d(-10, -10),
          Eigen::Vector2d(10, 10), -25.0);
      grid.fill = fill;
      const PrecomputedWaveField pre(direct, grid);
      EXPECT_EQ(pre.stats().fft_fill, fill == SeaFill::kFft);
      std::mt19937_64 rng(9);
      std::uniform_real_distribution<double> ut(0, t_end);
      RelativeRms acc, d_acc, vel;
      std::vector<WaveKinematics> kd, kp;
      std::vector<SurfaceSample> ed;
      for (int it = 0; it < 20; ++it) {
        const double t = ut(rng);
        std::vector<Eigen::Vector3d> points;
        std::vector<Eigen::Vector2d> xy;
        RandomPoints(&rng, 40, &points, &xy);
        direct->Kinematics(t, points, true, &kd);
        pre.Kinematics(t, points, true, &kp);
        direct->Elevation(t, xy, false, &ed);
        for (size_t i = 0; i < points.size(); ++i) {
          if (std::abs(points[i].z() - ed[i].height) < 0.01) continue;
          acc.Add(kp[i].acceleration, kd[i].acceleration);
          vel.Add(kp[i].velocity, kd[i].velocity);
          d_acc.Add(kp[i].d_acceleration, kd[i].d_acceleration);
        }
      }
      SCOPED_TRACE(StretchingName(st) + (fill == SeaFill::kFft ? " fft" : " recurrence"));
      EXPECT_LT(acc.value(), 5e-4);
      EXPECT_LT(vel.value(), 5e-4);
      EXPECT_LT(d_acc.value(), 4e-3);
      std::printf("factored %-13s %-10s acc %.1e vel %.1e grad acc %.1e\n",
                  StretchingName(st).c_str(),
                  fill == SeaFill::kFft ? "fft" : "recurrence", acc.value(),
                  vel.value(), d_acc.value());
    }
  }
}

TEST(PrecomputedWaveFieldTest, FftFillOnlyForCommensurateFrequencies) {
  const double depth = 70.0;
  auto random = std::make_shared<LinearWaveField>(
      CrossingSea(depth), Sea(depth), Stretching::kNone, 0.0);
  PrecomputedSeaGrid grid = AutomaticSeaGrid(
      *random, 0.35, 60.0, Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5),
      -10.0);
  grid.fill = SeaFill::kFft;
  const PrecomputedWaveField a(random, grid);
  EXPECT_FALSE(a.stats().fft_fill);
  EXPECT_EQ(a.grid().dt, grid.dt);

  std::vector<WaveComponent> off = CommensurateSea(depth, 40.0);
  off[3].omega *= 1.0 + 1e-7;  // 4e-6 rad of drift per second at 0.5 rad/s
  auto drifting = std::make_shared<LinearWaveField>(off, Sea(depth),
                                                    Stretching::kNone, 0.0);
  const PrecomputedWaveField b(drifting, grid);
  EXPECT_FALSE(b.stats().fft_fill);

  auto commensurate = std::make_shared<LinearWaveField>(
      CommensurateSea(depth, 40.0), Sea(depth), Stretching::kNone, 0.0);
  grid.fill = SeaFill::kAuto;
  grid.t_end = 200.0;
  const PrecomputedWaveField c(commensurate, grid);
  EXPECT_TRUE(c.stats().fft_fill);
  EXPECT_NEAR(c.stats().fft_period, 40.0, 1e-9);

  std::vector<WaveComponent> one = {CommensurateSea(depth, 40.0)[10]};
  auto single = std::make_shared<LinearWaveField>(one, Sea(depth),
                                                  Stretching::kNone, 0.0);
  const PrecomputedWaveField d(single, grid);
  EXPECT_FALSE(d.stats().fft_fill);
}

// Outside its lattice (beyond the box, below z_min, past t_end) the field
// answers with the direct sum itself, and counts the points.
TEST(PrecomputedWaveFieldTest, OutsideTheLatticeIsTheDirectSum) {
  auto direct = std::make_shared<LinearWaveField>(
      CrossingSea(70.0), Sea(70.0), Stretching::kWheeler, 0.0);
  const PrecomputedSeaGrid grid =
      AutomaticSeaGrid(*direct, 0.35, 20.0, Eigen::Vector2d(-5, -5),
                       Eigen::Vector2d(5, 5), -10.0);
  const PrecomputedWaveField pre(direct, grid);
  const std::vector<Eigen::Vector3d> outside = {
      {200.0, 0.0, -3.0}, {0.0, 0.0, -40.0}};
  std::vector<WaveKinematics> kd, kp;
  direct->Kinematics(7.3, outside, true, &kd);
  pre.Kinematics(7.3, outside, true, &kp);
  for (size_t i = 0; i < outside.size(); ++i) {
    EXPECT_EQ(kp[i].velocity, kd[i].velocity);
    EXPECT_EQ(kp[i].acceleration, kd[i].acceleration);
    EXPECT_EQ(kp[i].dynamic_pressure, kd[i].dynamic_pressure);
    EXPECT_EQ(kp[i].d_velocity, kd[i].d_velocity);
  }
  EXPECT_EQ(pre.stats().fallback_points, 2);
  // past t_end: the whole call
  const std::vector<Eigen::Vector3d> inside = {{1.0, 1.0, -2.0}};
  direct->Kinematics(25.0, inside, false, &kd);
  pre.Kinematics(25.0, inside, false, &kp);
  EXPECT_EQ(kp[0].velocity, kd[0].velocity);
  EXPECT_EQ(pre.stats().fallback_points, 3);
  // inside: interpolated (not bit-equal), and no fallback
  direct->Kinematics(10.0, inside, false, &kd);
  pre.Kinematics(10.0, inside, false, &kp);
  EXPECT_NEAR((kp[0].velocity - kd[0].velocity).norm(), 0.0,
              1e-3 * kd[0].velocity.norm());
  EXPECT_EQ(pre.stats().fallback_points, 3);
}

}  // namespace
}  // namespace hydrofit
