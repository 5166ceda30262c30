// A measured elevation record decomposed into linear components by FFT
// (waves.h, MeasuredElevationOptions).

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>


#include "hydrofit/signal.h"
#include "hydrofit/waves.h"

namespace hydrofit {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

std::vector<WaveComponent> DecomposeElevation(
    const std::vector<double>& time, const std::vector<double>& eta,
    const MeasuredElevationOptions& o, double depth, double gravity,
    MeasuredElevationInfo* info) {
  const int n = static_cast<int>(time.size());
  if (n < 8 || eta.size() != time.size()) {
    throw std::invalid_argument("expected at least 8 samples of time and "
                                "elevation; got " + std::to_string(n));
  }
  const double dt = (time.back() - time.front()) / (n - 1);
  if (!(dt > 0.0)) {
    throw std::invalid_argument("the times do not increase");
  }
  for (int i = 1; i < n; ++i) {
    const double step = time[i] - time[i - 1];
    if (std::abs(step - dt) > 0.01 * dt) {
      throw std::invalid_argument(
          "uneven sampling: the step before sample " + std::to_string(i) +
          " (t = " + std::to_string(time[i]) + " s) is " +
          std::to_string(step) + " s against the mean " + std::to_string(dt) +
          " s; expected steps equal within 1 %");
    }
  }
  if (!(o.taper_fraction >= 0.0 && o.taper_fraction < 0.5)) {
    throw std::invalid_argument("taper fraction outside [0, 0.5)");
  }
  MeasuredElevationInfo in;
  in.samples = n;
  in.time_step = dt;
  in.window = n * dt;
  in.delta_omega = 2.0 * kPi / in.window;

  double mean = 0.0;
  for (double v : eta) mean += v / n;
  in.mean_removed = mean;
  // Tukey taper: cosine ramps over `m` samples at each end
  const int m = static_cast<int>(std::floor(o.taper_fraction * n));
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) {
    double w = 1.0;
    if (m > 0 && i < m) w = 0.5 * (1.0 - std::cos(kPi * (i + 0.5) / m));
    if (m > 0 && i >= n - m) w = 0.5 * (1.0 - std::cos(kPi * (n - i - 0.5) / m));
    x[i] = w * (eta[i] - mean);
  }
  // (any record length in O(n log n): a probe record of a prime number of
  // samples took kissfft's O(n^2) path)
  const std::vector<std::complex<double>> spectrum = signal::Dft(x);

  // one-sided amplitudes c_j cos(omega_j tau - theta_j), tau from the
  // window's first sample: X_j = (n c_j / 2) exp(-i theta_j)
  const int half = n / 2;
  std::vector<double> amplitude(half + 1, 0.0), theta(half + 1, 0.0);
  double variance_all = 0.0;
  for (int j = 1; j <= half; ++j) {
    const double scale = (2 * j == n) ? 1.0 / n : 2.0 / n;
    amplitude[j] = scale * std::abs(spectrum[j]);
    theta[j] = -std::arg(spectrum[j]);
    variance_all += 0.5 * amplitude[j] * amplitude[j];
  }
  double omega_max = o.omega_max;
  if (omega_max <= 0.0) {
    double cumulative = 0.0;
    omega_max = half * in.delta_omega;
    for (int j = 1; j <= half; ++j) {
      cumulative += 0.5 * amplitude[j] * amplitude[j];
      // the dropped variance below (0.5 %)^2 of the whole: an RMS error of
      // the reconstruction below 0.5 % from the cut
      if (cumulative >= (1.0 - 2.5e-5) * variance_all) {
        omega_max = j * in.delta_omega;
        break;
      }
    }
  }
  in.omega_max = 0.0;
  std::vector<WaveComponent> out;
  const double s_probe =
      o.probe.x() * std::cos(o.heading) + o.probe.y() * std::sin(o.heading);
  for (int j = 1; j <= half; ++j) {
    const double omega = j * in.delta_omega;
    if (omega > omega_max * (1.0 + 1e-12)) break;
    if (amplitude[j] == 0.0) continue;
    WaveComponent c;
    c.amplitude = amplitude[j];
    c.omega = omega;
    c.k = WaveNumber(omega, depth, gravity);
    c.heading = o.heading;
    // a cos(k s - omega t + eps) = c cos(omega t - theta) at s = s_probe
    c.phase = theta[j] - c.k * s_probe;
    out.push_back(c);
    in.omega_max = omega;
    in.variance_retained += 0.5 * c.amplitude * c.amplitude;
  }
  in.n_components = static_cast<int>(out.size());
  {
    double cumulative = 0.0;
    for (const WaveComponent& c : out) {
      cumulative += 0.5 * c.amplitude * c.amplitude;
      in.omega_99 = c.omega;
      if (cumulative >= 0.99 * in.variance_retained) break;
    }
  }
  double weighted = 0.0;
  for (const WaveComponent& c : out) weighted += c.amplitude * c.amplitude * c.omega;
  in.mean_omega =
      in.variance_retained > 0.0 ? 0.5 * weighted / in.variance_retained : 0.0;

  double var = 0.0, err = 0.0, ref = 0.0;
  for (int i = 0; i < n; ++i) var += (eta[i] - mean) * (eta[i] - mean) / n;
  in.variance_record = var;
  // the reconstruction by the sea the model will use (no ramp)
  SeaProperties sea;
  sea.depth = depth;
  sea.gravity = gravity;
  const LinearWaveField field(out, sea, Stretching::kNone, 0.0);
  const std::vector<Eigen::Vector2d> at = {o.probe};
  std::vector<SurfaceSample> surface;
  for (int i = m; i < n - m; ++i) {
    const double rec = eta[i] - mean;
    field.Elevation(i * dt, at, false, &surface);
    const double e = surface[0].height - rec;
    err += e * e;
    ref += rec * rec;
  }
  in.probe_rms_error = ref > 0.0 ? std::sqrt(err / ref) : 0.0;
  if (info != nullptr) *info = in;
  return out;
}

}  // namespace hydrofit
