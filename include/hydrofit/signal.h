// Signal analysis of uniformly sampled records: Welch power and cross
// spectral densities, spectral moments and the sea-state parameters derived
// from them (Hs, Tp, Tz, Tm01), the transfer function (RAO) between an input
// and an output channel with its coherence, and time-domain statistics
// (extremes, zero-up-crossing period, significant double amplitude).
// Used by `hydrofit spectrum` (docs/spectrum.md) and meant for the fit,
// sensitivity and report modules.
//
// Conventions (docs/spectrum.md states them for users):
//  - Every density is ONE-SIDED and PER RAD/S, as the wave spectra of
//    hydrofit/waves.h: for a signal in unit u, S(omega) is in u^2 s/rad and
//    sum_k S(omega_k) delta_omega is the signal's variance. The density per
//    Hz is S(f) = 2 pi S(omega).
//  - Frequencies are angular, omega_k = k delta_omega [rad/s], k = 0 .. L/2,
//    delta_omega = 2 pi / (L dt) for segments of L samples.
//  - Fourier transforms use exp(-i omega t): X(omega) = sum_n x_n
//    exp(-i omega t_n). The cross-spectral density of a and b is
//    S_ab = <conj(A) B> (scaled as the auto-spectra), so that for an input
//    eta = cos(omega t) and the output x = |H| cos(omega t + phi) the transfer
//    function H = S_eta,x / S_eta,eta = |H| exp(i phi): a positive phase is
//    a response that leads the input.
//  - Units are whatever the caller's samples are in (SI inside hydrofit);
//    time in s.
// Everything here is double: signal analysis never carries derivatives.

#ifndef HYDROFIT_SIGNAL_H_
#define HYDROFIT_SIGNAL_H_

#include <complex>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hydrofit {
namespace signal {

/// The taper applied to each Welch segment before its FFT.
enum class Window {
  kHann,         ///< w_n = 0.5 (1 - cos(2 pi n / L)), n = 0 .. L-1 (periodic)
  kHamming,      ///< w_n = 0.54 - 0.46 cos(2 pi n / L) (periodic)
  kRectangular,  ///< w_n = 1 (no taper)
};

/// "hann", "hamming", "rectangular".
std::string WindowName(Window w);
/// Parses a window name (exact, lower case); false when unknown.
bool ParseWindow(const std::string& name, Window* w);
/// The names ParseWindow accepts, for messages: "hann, hamming, rectangular".
std::string WindowNames();
/// The L window coefficients w_n [-] (periodic form, as above).
std::vector<double> WindowCoefficients(Window w, int length);

/// What is removed from each Welch segment before the taper.
enum class Detrend {
  kNone,    ///< nothing
  kMean,    ///< the segment's mean
  kLinear,  ///< the segment's least-squares straight line
};

/// "none", "mean", "linear".
std::string DetrendName(Detrend d);
/// Parses a detrend name; false when unknown.
bool ParseDetrend(const std::string& name, Detrend* d);

/// Checks that `time` [s] ascends strictly and uniformly and returns the
/// step dt = (t_last - t_first) / (n - 1) [s]. Uniform means every step is
/// within relative_tolerance of dt. Throws InputError naming `what` (e.g.
/// "rec.csv: column 'time'"), the first offending data row (1-based, among
/// the samples), its times and step, dt and the tolerance, with the hint to
/// resample (ResampleLinear, `hydrofit spectrum --resample`). Needs at least
/// two samples.
double UniformTimeStep(const std::vector<double>& time,
                       double relative_tolerance = 1e-2,
                       const std::string& what = "signal");

/// A uniformly sampled record: the times and, per channel, the samples.
struct UniformRecord {
  std::vector<double> time;                   ///< t_0 + i dt [s]
  double dt = 0.0;                            ///< step [s]
  std::vector<std::vector<double>> channels;  ///< [channel][i], caller units
};

/// Resamples channels given at strictly ascending (possibly uneven) times
/// onto t_0 + i dt, i = 0 .. floor((t_last - t_0) / dt), by linear
/// interpolation between the neighbouring samples. dt [s] > 0; dt <= 0 means
/// the mean step (t_last - t_0) / (n - 1). Each channel has time.size()
/// samples. Throws InputError naming `what` for times that do not ascend,
/// fewer than two samples or channels of the wrong length.
UniformRecord ResampleLinear(const std::vector<double>& time,
                             const std::vector<std::vector<double>>& channels,
                             double dt = 0.0,
                             const std::string& what = "signal");

/// Welch's method: the record is cut into segments of L samples that start
/// every L - round(overlap L) samples (samples after the last whole segment
/// are not used), each detrended, tapered, transformed; the densities are
/// the averages over the segments of the scaled periodograms.
struct WelchOptions {
  Window window = Window::kHann;
  /// Segment length in samples; 0 means: given by segment_duration, or if
  /// that is 0 too, the longest segment that gives 8 segments at `overlap`
  /// (DefaultSegmentSamples).
  int segment_samples = 0;
  double segment_duration = 0.0;  ///< [s]; used when segment_samples == 0
  double overlap = 0.5;  ///< fraction of L shared by neighbours, [0, 0.95]
  Detrend detrend = Detrend::kMean;
};

/// The default segment length for n samples: floor(n / (1 + 7 (1 - overlap)))
/// (8 segments), at least min(n, 16) samples.
int DefaultSegmentSamples(std::size_t n, double overlap);

/// The segment length [samples] the options give for n samples of step dt
/// [s] (segment_duration is rounded to the nearest number of samples).
/// Throws InputError for a bad overlap, a segment shorter than 4 samples or
/// longer than the record.
int SegmentSamples(const WelchOptions& options, std::size_t n, double dt);

/// How the densities were estimated.
struct WelchInfo {
  Window window = Window::kHann;
  Detrend detrend = Detrend::kMean;
  int segment_samples = 0;        ///< L
  double segment_duration = 0.0;  ///< L dt [s]
  double overlap = 0.5;           ///< as asked [-]
  int step_samples = 0;  ///< L - round(overlap L), the segment start step
  int segments = 0;      ///< number of segments averaged, K
  std::size_t samples_used = 0;  ///< (K - 1) step + L of the n given
  double dt = 0.0;               ///< sampling step [s]
  double delta_omega = 0.0;      ///< frequency resolution 2 pi / (L dt) [rad/s]
  /// Equivalent noise bandwidth of the window, L sum w^2 / (sum w)^2, times
  /// delta_omega [rad/s]: 1.5 delta_omega for Hann, 1.36 for Hamming, 1 for
  /// rectangular.
  double noise_bandwidth = 0.0;
};

/// One-sided auto-spectral density of a channel.
struct PowerSpectrum {
  std::vector<double> omega;    ///< k delta_omega, k = 0 .. L/2 [rad/s]
  std::vector<double> density;  ///< S(omega_k) [u^2 s/rad], same size
  WelchInfo info;
};

/// Welch PSD of x sampled every dt [s]:
///   S(omega_k) = c_k dt / (pi U) < |sum_n w_n x_n exp(-i 2 pi k n / L)|^2 >,
/// U = sum_n w_n^2, c_k = 1/2 for k = 0 and for k = L/2 (L even), else 1;
/// < > the mean over the segments. Throws InputError (see SegmentSamples;
/// also for dt <= 0 or a non-finite sample).
PowerSpectrum WelchPsd(const std::vector<double>& x, double dt,
                       const WelchOptions& options = WelchOptions());

/// Auto- and cross-spectral densities of an input a and an output b (same
/// length, same step), by the same segments and scaling as WelchPsd.
struct CrossSpectrum {
  std::vector<double> omega;               ///< [rad/s]
  std::vector<double> s_aa;                ///< [ua^2 s/rad]
  std::vector<double> s_bb;                ///< [ub^2 s/rad]
  std::vector<std::complex<double>> s_ab;  ///< <conj(A) B> [ua ub s/rad]
  WelchInfo info;
};

/// Cross-spectral densities of a and b. Throws InputError as WelchPsd, and
/// for channels of different lengths.
CrossSpectrum WelchCrossSpectrum(const std::vector<double>& a,
                                 const std::vector<double>& b, double dt,
                                 const WelchOptions& options = WelchOptions());

/// The transfer function from an input (eta) to an output (x) at each
/// frequency, by the H1 estimator (unbiased by noise on the output).
struct TransferFunction {
  std::vector<double> omega;            ///< [rad/s]
  std::vector<std::complex<double>> h;  ///< S_eta,x / S_eta,eta [ux/ueta]
  std::vector<double> amplitude;        ///< |h| [ux/ueta]
  std::vector<double> phase;            ///< arg h [rad], in (-pi, pi]
  /// gamma^2 = |S_eta,x|^2 / (S_eta,eta S_xx) [-], in [0, 1]; 0 where either
  /// auto-spectrum is 0.
  std::vector<double> coherence;
  WelchInfo info;
};

/// H1 transfer function and coherence from a cross spectrum (a = input).
/// Where S_aa = 0, h is NaN.
TransferFunction TransferFromCrossSpectrum(const CrossSpectrum& cross);

/// Transfer function of output x for input eta (same length and step).
TransferFunction EstimateTransferFunction(
    const std::vector<double>& eta, const std::vector<double>& x, double dt,
    const WelchOptions& options = WelchOptions());

/// Moments of a one-sided density and the parameters derived from them.
/// m_n = sum_k omega_k^n S(omega_k) delta_omega (the rectangle rule, which
/// Parseval's theorem makes exact for m0 of a Welch estimate). The periods
/// are NaN when the moments they need are 0.
struct SpectralMoments {
  double m0 = 0.0;  ///< [u^2], the variance in the spectrum
  double m1 = 0.0;  ///< [u^2 rad/s]
  double m2 = 0.0;  ///< [u^2 (rad/s)^2]
  double m4 = 0.0;  ///< [u^2 (rad/s)^4]
  double hs = 0.0;  ///< 4 sqrt(m0) [u]: significant wave height (elevation)
  /// Peak: the largest density among k >= 1, refined by the vertex of the
  /// parabola through it and its two neighbours (omega_p = (k + d)
  /// delta_omega, d = (S_{k-1} - S_{k+1}) / (2 (S_{k-1} - 2 S_k + S_{k+1})),
  /// |d| <= 1/2); no refinement at the ends of the range.
  double omega_peak = 0.0;      ///< [rad/s]
  double omega_peak_bin = 0.0;  ///< omega_k of the largest density [rad/s]
  double tp = 0.0;              ///< 2 pi / omega_peak [s]
  double tz = 0.0;    ///< 2 pi sqrt(m0 / m2) [s], mean zero-up-crossing period
  double tm01 = 0.0;  ///< 2 pi m0 / m1 [s], mean period
  /// Cartwright and Longuet-Higgins bandwidth sqrt(1 - m2^2 / (m0 m4)) [-].
  double bandwidth = 0.0;
};

/// Moments of density S(omega_k) at omega_k = k delta_omega [rad/s].
SpectralMoments ComputeSpectralMoments(const std::vector<double>& omega,
                                       const std::vector<double>& density);
/// Moments of a Welch estimate.
SpectralMoments ComputeSpectralMoments(const PowerSpectrum& psd);

/// Time-domain statistics of a sampled signal.
struct SignalStatistics {
  std::size_t samples = 0;
  double mean = 0.0;         ///< [u]
  double std = 0.0;          ///< population standard deviation [u]
  double min = 0.0;          ///< [u]
  double max = 0.0;          ///< [u]
  double time_of_min = 0.0;  ///< first time of the minimum [s]
  double time_of_max = 0.0;  ///< first time of the maximum [s]
  /// Up-crossings of the mean: x_{i-1} < mean <= x_i, each at the time
  /// linearly interpolated between the two samples.
  int up_crossings = 0;
  /// (t_last crossing - t_first crossing) / (up_crossings - 1) [s]; NaN with
  /// fewer than two crossings.
  double zero_crossing_period = 0.0;
  /// Waves: from one up-crossing to the next; height = max - min of the
  /// samples inside it [u].
  int waves = 0;
  double max_wave_height = 0.0;  ///< [u]; NaN without waves
  /// Mean height of the highest third of the waves (at least one) [u]: the
  /// significant double amplitude (H1/3 of an elevation); NaN without waves.
  double significant_double_amplitude = 0.0;
};

/// Statistics of x at times t [s] (same size, at least one sample; the
/// times need not be uniform).
SignalStatistics ComputeStatistics(const std::vector<double>& time,
                                   const std::vector<double>& x);

/// Whiteness of a series (a fit's residuals, in sample order): its sample
/// autocorrelations r_k = sum (x_i - m)(x_{i+k} - m) / sum (x_i - m)^2,
/// and the Ljung-Box portmanteau Q = n (n + 2) sum_{k=1..lags} r_k^2 / (n - k)
/// with its p-value against chi-square(lags) (no degrees of freedom taken
/// for fitted parameters: a slightly conservative test). White noise: r_1
/// about 0 (standard deviation 1 / sqrt(n)), p uniform on (0, 1).
struct Whiteness {
  int samples = 0;
  int lags = 0;                   ///< used by Q
  double lag1_autocorrelation = 0.0;
  double ljung_box_q = 0.0;
  double p_value = 1.0;           ///< P(chi2(lags) > Q)
};
/// With lags <= 0: min(20, n / 5) lags (at least 1). Needs n >= 3 samples
/// and a non-constant x (else all zero and p 1).
Whiteness WhitenessOf(const std::vector<double>& x, int lags = 0);

/// Zero-phase low-pass filter of a uniformly sampled signal (step dt [s]):
/// the line through its end samples is removed (and added back after), the
/// rest extended at both ends by its odd reflection (so that the periodic
/// FFT sees neither a jump nor a kink), transformed, multiplied by a real gain
/// (1 up to cutoff_hz, a half-cosine roll-off to 0 at 1.5 cutoff_hz, 0
/// above) and transformed back. Real gain: no phase shift, no delay. A
/// linear trend passes unchanged. The reflection pins the end samples, so
/// fast content there spreads over the first and last few 1 / cutoff_hz
/// seconds: filter the whole record and fit a window inside it. cutoff_hz > 0; a cut-off above
/// the Nyquist frequency returns the signal unchanged.
std::vector<double> LowPassZeroPhase(const std::vector<double>& x, double dt,
                                     double cutoff_hz);

/// The map from a record's column x (SI, after its header unit) to a model
/// quantity: q = scale (lowpass(x) - offset). Fit channels, measured-wave
/// columns and motion columns use it alike.
struct ChannelMap {
  /// scale [-]: a factor; -1 flips a sign convention. Not 0.
  double scale = 1.0;
  /// offset [SI unit of the column]: a number, or (offset_calm) the column's
  /// mean over the record times [t0, t1] [s] (after the low-pass), e.g. the
  /// calm water before the waves arrive.
  double offset = 0.0;
  std::optional<std::pair<double, double>> offset_calm;
  /// lowpass_hz [Hz]: zero-phase low-pass cut-off (LowPassZeroPhase) applied
  /// to the whole column; needs uniform sampling. None by default.
  std::optional<double> lowpass_hz;
  bool IsIdentity() const {
    return scale == 1.0 && offset == 0.0 && !offset_calm && !lowpass_hz;
  }
};

/// Applies `map` to the column x sampled at `time` [s] (strictly ascending).
/// Throws InputError whose message starts with `what` (file, key) and names
/// the key at fault: ".lowpass_hz" on uneven sampling, ".offset.calm" for a
/// calm window without samples.
std::vector<double> ApplyChannelMap(const ChannelMap& map,
                                    const std::vector<double>& time,
                                    std::vector<double> x,
                                    const std::string& what);

/// The discrete Fourier transform X_k = sum_j x_j e^{-2 pi i j k / n} of a
/// real signal, every k = 0..n-1, in O(n log n) for any n (Bluestein's
/// algorithm where n has a prime factor above 5, which Eigen's FFT would
/// take in O(n p)).
std::vector<std::complex<double>> Dft(const std::vector<double>& x);

/// The real part of the inverse transform, x_j = (1/n) sum_k X_k
/// e^{2 pi i j k / n}, in O(n log n) for any n.
std::vector<double> InverseDftReal(
    const std::vector<std::complex<double>>& spectrum);

}  // namespace signal
}  // namespace hydrofit

#endif  // HYDROFIT_SIGNAL_H_
