// Sea-state spectra and their discretisation into linear components.

#include <glog/logging.h>

#include <cmath>
#include <random>

#include "hydrofit/waves.h"

namespace hydrofit {

namespace {

constexpr double kPi = 3.14159265358979323846;

// the peak period actually used: pierson-moskowitz derives it from hs when
// none is given, the others take it as is.
double EffectivePeakPeriod(const SpectrumParameters& p, double gravity) {
  if (p.type == SpectrumType::kPiersonMoskowitz && p.tp <= 0.0) {
    return PiersonMoskowitzPeakPeriod(p.hs, gravity);
  }
  return p.tp;
}

// uniform in [0, 1) from the top 53 bits, the same on every platform (the
// std distributions are not specified bit for bit).
double Uniform01(std::mt19937_64* gen) {
  return static_cast<double>((*gen)() >> 11) * 0x1.0p-53;
}

}  // namespace

std::string SpectrumName(SpectrumType s) {
  switch (s) {
    case SpectrumType::kBretschneider:
      return "bretschneider";
    case SpectrumType::kJonswap:
      return "jonswap";
    case SpectrumType::kPiersonMoskowitz:
      return "pierson_moskowitz";
  }
  LOG(FATAL) << "SpectrumName: unknown spectrum " << static_cast<int>(s);
  return "";
}

bool ParseSpectrum(const std::string& name, SpectrumType* s) {
  CHECK(s != nullptr);
  if (name == "bretschneider") {
    *s = SpectrumType::kBretschneider;
  } else if (name == "jonswap") {
    *s = SpectrumType::kJonswap;
  } else if (name == "pierson_moskowitz") {
    *s = SpectrumType::kPiersonMoskowitz;
  } else {
    return false;
  }
  return true;
}

double PiersonMoskowitzPeakPeriod(double hs, double gravity) {
  CHECK_GT(hs, 0.0) << "PiersonMoskowitzPeakPeriod: hs must be positive";
  CHECK_GT(gravity, 0.0);
  constexpr double kAlpha = 0.0081;
  const double omega_p = std::pow(3.2 * kAlpha, 0.25) * std::sqrt(gravity / hs);
  return 2.0 * kPi / omega_p;
}

double SpectralDensity(const SpectrumParameters& p, double omega,
                       double gravity) {
  CHECK_GE(p.hs, 0.0);
  if (omega <= 0.0 || p.hs == 0.0) return 0.0;
  const double tp = EffectivePeakPeriod(p, gravity);
  CHECK_GT(tp, 0.0) << "SpectralDensity: peak period must be positive";
  const double wp = 2.0 * kPi / tp;

  // bretschneider, also the shape of pierson-moskowitz
  const double ratio = wp / omega;
  const double ratio4 = (ratio * ratio) * (ratio * ratio);
  double s =
      (5.0 / 16.0) * p.hs * p.hs * ratio4 / omega * std::exp(-1.25 * ratio4);

  if (p.type == SpectrumType::kJonswap) {
    CHECK_GT(p.gamma, 0.0) << "SpectralDensity: JONSWAP gamma must be > 0";
    const double log_gamma = std::log(p.gamma);
    const double normalisation = 1.0 - 0.287 * log_gamma;
    CHECK_GT(normalisation, 0.0)
        << "SpectralDensity: JONSWAP gamma " << p.gamma << " too large";
    const double sigma = omega <= wp ? 0.07 : 0.09;
    const double d = (omega - wp) / (sigma * wp);
    const double r = std::exp(-0.5 * d * d);
    s *= normalisation * std::exp(r * log_gamma);
  }
  return s;
}

std::vector<WaveComponent> DiscretiseSpectrum(
    const IrregularSeaOptions& options, double depth, double gravity,
    IrregularSeaInfo* info) {
  CHECK_GT(options.n_components, 0);
  CHECK_GT(depth, 0.0);
  CHECK_GT(gravity, 0.0);
  const double tp = EffectivePeakPeriod(options.spectrum, gravity);
  CHECK_GT(tp, 0.0) << "DiscretiseSpectrum: peak period must be positive";
  const double wp = 2.0 * kPi / tp;

  const double omega_min =
      options.omega_min == 0.0 ? 0.5 * wp : options.omega_min;
  const double omega_max =
      options.omega_max == 0.0 ? 4.0 * wp : options.omega_max;
  CHECK_GT(omega_min, 0.0);
  CHECK_GT(omega_max, omega_min);
  const int n = options.n_components;
  const double d_omega = (omega_max - omega_min) / n;

  // one frequency offset, then one phase, per band, in band order
  std::mt19937_64 gen(options.seed);
  std::vector<WaveComponent> components(n);
  double variance = 0.0;
  for (int i = 0; i < n; ++i) {
    WaveComponent& c = components[i];
    c.omega = omega_min + (i + Uniform01(&gen)) * d_omega;
    c.phase = 2.0 * kPi * Uniform01(&gen);
    const double s = SpectralDensity(options.spectrum, c.omega, gravity);
    c.amplitude = std::sqrt(2.0 * s * d_omega);
    c.k = WaveNumber(c.omega, depth, gravity);
    c.heading = options.heading;
    variance += 0.5 * c.amplitude * c.amplitude;
  }

  if (info != nullptr) {
    info->omega_min = omega_min;
    info->omega_max = omega_max;
    info->delta_omega = d_omega;
    info->repetition_period = 2.0 * kPi / d_omega;
    info->variance_target = options.spectrum.hs * options.spectrum.hs / 16.0;
    info->variance_discrete = variance;
  }
  return components;
}

}  // namespace hydrofit
