// Incident waves: linear (Airy) components with finite-depth dispersion,
// sea-state spectra, and the kinematics of the undisturbed wave field.
//
// The sea is data: wave kinematics do not depend on fitted parameters, so
// everything here is double. The physics core asks for kinematics only
// through the WaveField interface, in batches (all the points of one
// right-hand-side evaluation at one time), so a precomputed field (inverse
// FFT on a space-time grid, interpolated) can later serve the same calls.
//
// Conventions (THEORY.md sect. 1, 3): inertial frame g, origin on the
// still-water level (SWL), z up, sea bed at z = -h. A component is
//   eta = a cos(k (x cos(beta) + y sin(beta)) - omega t + eps).

#ifndef HYDROFIT_WAVES_H_
#define HYDROFIT_WAVES_H_

#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hydrofit {

/// How kinematics are evaluated above the still-water level and where the
/// wetted surface of a member ends (THEORY.md sect. 3).
enum class Stretching {
  /// Linear theory: members are wetted up to z = 0 only, kinematics at z.
  kNone,
  /// Wetted up to eta; above the SWL the kinematics are those at z = 0.
  kVertical,
  /// Wetted up to eta; above the SWL a first-order Taylor extrapolation of
  /// the linear kinematics from z = 0.
  kExtrapolation,
  /// Wetted up to eta; linear formulas at z' = h (z + h) / (h + eta) - h.
  kWheeler,
};

/// Name used in input files ("none", "vertical", "extrapolation", "wheeler").
std::string StretchingName(Stretching s);
/// Parses a stretching name; returns false when the name is unknown.
bool ParseStretching(const std::string& name, Stretching* s);

/// Where a point's kinematics are evaluated under a stretching (THEORY.md
/// sect. 3): the evaluation height ze, the Taylor step dz above the SWL
/// (extrapolation: f(0) + dz f'(0); 0 otherwise) and the chain factors
/// d ze / d(x, y, z).
struct EvaluationHeight {
  double ze = 0.0;
  double dz = 0.0;
  double ze_x = 0.0, ze_y = 0.0, ze_z = 1.0;
};

/// The evaluation height of a point at height z [m] below the wetted
/// surface, under the surface elevation eta [m] with horizontal gradient
/// (eta_x, eta_y) [m/m], in depth h [m] (infinite allowed): z as it is for
/// none (and below the SWL for vertical and extrapolation), 0 above the SWL
/// for vertical, f(0) + z f'(0) above it for extrapolation, Wheeler's
/// h (z - eta) / (h + eta) (z - eta in infinite depth); a point below the
/// bed is evaluated at -h. Returns false where the water column h + eta is
/// not positive (a trough below the bed: treated as dry). The one rule of
/// LinearWaveField and PrecomputedWaveField.
bool StretchedHeight(Stretching stretching, double z, double h, double eta,
                     double eta_x, double eta_y, EvaluationHeight* out);

/// One linear wave component.
struct WaveComponent {
  double amplitude = 0.0;  ///< a [m] (half the height)
  double omega = 0.0;      ///< angular frequency [rad/s], > 0
  double k = 0.0;          ///< wave number [rad/m], from the dispersion relation
  double heading = 0.0;    ///< propagation direction beta from g's x [rad]
  double phase = 0.0;      ///< eps [rad]
};

/// Solves omega^2 = g k tanh(k h) for k [rad/m], to machine precision (Newton
/// on a well-conditioned form, deep-water start). depth h > 0, omega > 0.
/// A depth of +infinity gives the deep-water k = omega^2 / g.
double WaveNumber(double omega, double depth, double gravity);

/// Sea-state spectra, one-sided, S(omega) in m^2 s / rad.
enum class SpectrumType { kBretschneider, kJonswap, kPiersonMoskowitz };

std::string SpectrumName(SpectrumType s);  ///< "bretschneider", ...
bool ParseSpectrum(const std::string& name, SpectrumType* s);

struct SpectrumParameters {
  SpectrumType type = SpectrumType::kBretschneider;
  double hs = 0.0;     ///< significant wave height [m]
  double tp = 0.0;     ///< peak period [s]; for Pierson-Moskowitz derived
                       ///< from hs when 0 (see PiersonMoskowitzPeakPeriod)
  double gamma = 3.3;  ///< JONSWAP peak enhancement [-] (ignored otherwise)
};

/// The fully developed (Pierson-Moskowitz, alpha = 0.0081) sea's peak period
/// for a given Hs: omega_p = (3.2 alpha)^(1/4) sqrt(g / Hs).
double PiersonMoskowitzPeakPeriod(double hs, double gravity);

/// S(omega) [m^2 s/rad]. Bretschneider:
///   S = (5/16) Hs^2 wp^4 w^-5 exp(-(5/4)(wp/w)^4);
/// JONSWAP: Bretschneider times (1 - 0.287 ln gamma) gamma^r,
///   r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)), sigma = 0.07 (w <= wp), 0.09;
/// Pierson-Moskowitz: Bretschneider with Tp from PiersonMoskowitzPeakPeriod.
double SpectralDensity(const SpectrumParameters& p, double omega,
                       double gravity);

/// Options for discretising a spectrum into components.
struct IrregularSeaOptions {
  SpectrumParameters spectrum;
  int n_components = 200;  ///< number of equal frequency bands
  double omega_min = 0.0;  ///< [rad/s]; 0 means 0.5 omega_p
  double omega_max = 0.0;  ///< [rad/s]; 0 means 4.0 omega_p
  std::uint64_t seed = 1;  ///< same seed, same sea
  double heading = 0.0;    ///< [rad]
};

/// What DiscretiseSpectrum did, for the run metadata.
struct IrregularSeaInfo {
  double omega_min = 0.0;         ///< band range used [rad/s]
  double omega_max = 0.0;
  double delta_omega = 0.0;       ///< band width [rad/s]
  double repetition_period = 0.0; ///< 2 pi / delta_omega [s]: an equally
                                  ///< spaced sea repeats after this; the random
                                  ///< offsets inside each band break the repeat
  double variance_target = 0.0;   ///< Hs^2 / 16 [m^2]
  double variance_discrete = 0.0; ///< sum a_n^2 / 2 [m^2]
};

/// Components a_n = sqrt(2 S(w_n) dw), w_n uniformly random inside band n,
/// phases uniform in [0, 2 pi), from a 64-bit Mersenne twister seeded with
/// options.seed and a portable mapping to [0, 1) (the same seed gives the same
/// sea on every platform). k from WaveNumber.
std::vector<WaveComponent> DiscretiseSpectrum(const IrregularSeaOptions& options,
                                              double depth, double gravity,
                                              IrregularSeaInfo* info);

/// A measured elevation record as the incident sea: the record (after the
/// window's mean is removed and a cosine (Tukey) taper applied at each end)
/// is decomposed by FFT into components at omega_n = n 2 pi / T_w (T_w the
/// window's length), which are propagated from the probe by linear
/// dispersion in the case's depth along `heading`. Time t = 0 of the
/// components is the window's first sample; the sea repeats after T_w.
struct MeasuredElevationOptions {
  Eigen::Vector2d probe = Eigen::Vector2d::Zero();  ///< probe (x, y) in g [m]
  double heading = 0.0;         ///< direction the waves travel to [rad]
  double taper_fraction = 0.05;  ///< [0, 0.5): tapered share at each end
  /// Components above are dropped [rad/s]; 0: the lowest frequency below
  /// which the components hold all but 2.5e-5 of the tapered record's
  /// variance (the cut then costs at most 0.5 % RMS).
  double omega_max = 0.0;
};

/// What DecomposeElevation did, for the run metadata.
struct MeasuredElevationInfo {
  int samples = 0;              ///< samples in the window
  double time_step = 0.0;       ///< [s]
  double window = 0.0;          ///< T_w = samples x time_step [s]: the sea repeats after it
  double delta_omega = 0.0;     ///< 2 pi / T_w [rad/s]
  double omega_max = 0.0;       ///< highest component kept [rad/s]
  int n_components = 0;         ///< components kept (zero amplitudes dropped)
  double mean_omega = 0.0;      ///< variance-weighted mean frequency [rad/s]
  double omega_99 = 0.0;        ///< below it 99 % of the kept variance [rad/s]
  double mean_removed = 0.0;    ///< the window's mean elevation [m]
  double variance_record = 0.0;   ///< of the untapered record, mean removed [m^2]
  double variance_retained = 0.0; ///< sum a_n^2 / 2 of the kept components [m^2]
  /// RMS of (reconstruction - record) at the probe over the untapered part
  /// of the window, relative to the record's RMS there [-].
  double probe_rms_error = 0.0;
};

/// Decomposes a uniformly sampled elevation record (time [s], eta [m], at
/// least 8 samples; steps equal within 1 %, else std::invalid_argument with
/// the offending sample) into components (k from WaveNumber).
std::vector<WaveComponent> DecomposeElevation(
    const std::vector<double>& time, const std::vector<double>& eta,
    const MeasuredElevationOptions& options, double depth, double gravity,
    MeasuredElevationInfo* info);

/// Kinematics of the undisturbed incident wave at one point, in g.
struct WaveKinematics {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< u [m/s]
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< du/dt [m/s^2]
  double dynamic_pressure = 0.0;  ///< p_d [Pa]; total p = -rho g z + p_d
  /// Spatial gradients, filled only when requested (with_gradient): the
  /// derivative of each quantity with respect to the point's x, y, z,
  /// d_velocity(i, j) = d u_i / d x_j, including the dependence through
  /// eta(x, y) of the stretched coordinate. Used to carry derivatives of the
  /// body position through the (double) sea under automatic differentiation.
  Eigen::Matrix3d d_velocity = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d d_acceleration = Eigen::Matrix3d::Zero();
  Eigen::Vector3d d_dynamic_pressure = Eigen::Vector3d::Zero();  ///< [Pa/m]
};

/// Surface height at one horizontal position, with its horizontal gradient.
struct SurfaceSample {
  double height = 0.0;                                  ///< [m]
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();   ///< [m/m], if asked
  /// Second derivatives d2 eta / dx_i dx_j [1/m], with the gradient.
  Eigen::Matrix2d curvature = Eigen::Matrix2d::Zero();
};

/// The interface through which the core sees the sea. All results include the
/// start-up ramp factor. Implementations are immutable after construction and
/// safe to call from several threads.
class WaveField {
 public:
  virtual ~WaveField() = default;

  /// True incident-wave elevation eta(x, y, t) at each point (for outputs and
  /// probes). points: (x, y) [m].
  virtual void Elevation(double t, const std::vector<Eigen::Vector2d>& points,
                         bool with_gradient,
                         std::vector<SurfaceSample>* out) const = 0;

  /// Height up to which a member is wetted: eta for vertical, extrapolation
  /// and Wheeler stretching; 0 (the SWL) for kNone.
  virtual void WettedSurface(double t,
                             const std::vector<Eigen::Vector2d>& points,
                             bool with_gradient,
                             std::vector<SurfaceSample>* out) const = 0;

  /// Kinematics at each point (x, y, z) [m]. A point above the wetted surface
  /// gets zeros (the caller integrates only the wetted part); a point below
  /// the sea bed is evaluated at z = -h.
  virtual void Kinematics(double t, const std::vector<Eigen::Vector3d>& points,
                          bool with_gradient,
                          std::vector<WaveKinematics>* out) const = 0;

  /// Highest component frequency [rad/s] (0 for calm water), for the time-step
  /// check.
  virtual double MaxOmega() const = 0;
  virtual Stretching stretching() const = 0;

  /// A hint that points (x, y, z) [m] are about to be asked for: a
  /// precomputed field fills what they need now, on `threads` threads.
  virtual void Prefetch(const std::vector<Eigen::Vector3d>& points,
                        int threads) const {}
};

/// Environment constants the wave field needs.
struct SeaProperties {
  double depth = 0.0;         ///< h [m], > 0
  double density = 1025.0;    ///< rho [kg/m^3]
  double gravity = 9.80665;   ///< g [m/s^2]
};

/// Half-cosine start-up ramp: 0.5 (1 - cos(pi t / ramp_time)) for
/// t < ramp_time, 1 after; 1 everywhere when ramp_time <= 0.
double RampFactor(double t, double ramp_time);

/// The slow, exact path: sums every component at every point. Time-dependent
/// factors cos(omega t - eps), sin(omega t - eps) are computed once per call.
class LinearWaveField final : public WaveField {
 public:
  LinearWaveField(std::vector<WaveComponent> components, SeaProperties sea,
                  Stretching stretching, double ramp_time);

  void Elevation(double t, const std::vector<Eigen::Vector2d>& points,
                 bool with_gradient,
                 std::vector<SurfaceSample>* out) const override;
  void WettedSurface(double t, const std::vector<Eigen::Vector2d>& points,
                     bool with_gradient,
                     std::vector<SurfaceSample>* out) const override;
  void Kinematics(double t, const std::vector<Eigen::Vector3d>& points,
                  bool with_gradient,
                  std::vector<WaveKinematics>* out) const override;
  double MaxOmega() const override;
  Stretching stretching() const override { return stretching_; }

  const std::vector<WaveComponent>& components() const { return components_; }
  const SeaProperties& sea() const { return sea_; }
  double ramp_time() const { return ramp_time_; }

  /// The same sea with each component's horizontal acceleration (and its
  /// gradient) multiplied by a complex factor R_n, one per component:
  /// a_h,n = Re{R_n A_n e^{i theta_n}} for the component's own complex
  /// amplitude A_n. Elevation, wetted surface (so the stretching),
  /// velocity, vertical acceleration and pressure are unchanged. The
  /// diffraction-corrected inertia of a large cylinder (MacCamyFuchsFactor).
  std::shared_ptr<const LinearWaveField> WithHorizontalAccelerationFactors(
      std::vector<std::complex<double>> factors) const;
  /// The factors (empty: none).
  const std::vector<std::complex<double>>& horizontal_acceleration_factors()
      const {
    return factors_;
  }

 private:
  std::vector<WaveComponent> components_;
  SeaProperties sea_;
  Stretching stretching_;
  double ramp_time_;
  std::vector<std::complex<double>> factors_;
};

/// MacCamy and Fuchs' (1954) diffraction factor of a vertical circular
/// cylinder of radius a in a wave of number k: the linear horizontal force
/// per unit length on it over the Morison inertia force with C_m = 2 of the
/// same undisturbed acceleration at its axis,
///   R(ka) = 2 i / (pi (ka)^2 H1'(ka)),  H1' = J1' + i Y1',
/// in the e^{-i omega t} convention (the force is Re{R F_M e^{-i omega t}}).
/// R -> 1 as ka -> 0; abs(R) = 0.907 at ka 0.69, 0.686 at 1.0; its phase
/// is a lead of atan(J1'(ka) / Y1'(ka)) (20.5 deg at ka 1). ka >= 0.
std::complex<double> MacCamyFuchsFactor(double ka);

/// How PrecomputedWaveField fills a tile's time series.
enum class SeaFill {
  /// the inverse FFT when the frequencies allow it and it is the cheaper
  kAuto,
  /// each component's phase advanced sample by sample (any frequencies)
  kRecurrence,
  /// an inverse FFT per lattice point over the sea's period; only for
  /// commensurate frequencies (omega_n = j_n d_omega: measured waves, a
  /// DFT's bins), else the recurrence
  kFft,
};

/// Where and how finely PrecomputedWaveField tabulates the sea. The lattice
/// is, per wave heading, the distance xi = x cos(beta) + y sin(beta) along
/// the heading, the evaluation height ze (the stretched coordinate of the
/// chosen stretching; the depth for none and vertical) and time.
struct PrecomputedSeaGrid {
  double resolution = 0.0;  ///< the steps times omega_max, k_max [rad]
  double dt = 0.0;     ///< time spacing [s], > 0
  double dx = 0.0;     ///< spacing along each heading [m], > 0
  double dz = 0.0;     ///< spacing of the evaluation height [m], > 0
  double t_end = 0.0;  ///< times served: [0, t_end] [s]
  double z_min = 0.0;  ///< lowest evaluation height tabulated [m] (>= -h)
  /// The horizontal box (x, y) [m] the points are expected in; each heading
  /// tabulates the xi range the box spans.
  Eigen::Vector2d box_min = Eigen::Vector2d::Zero();
  Eigen::Vector2d box_max = Eigen::Vector2d::Zero();
  /// How tiles are filled. With the FFT, dt is shortened (never lengthened)
  /// to divide the sea's period 2 pi / d_omega into a whole number of
  /// samples.
  SeaFill fill = SeaFill::kAuto;
};

/// What a PrecomputedWaveField holds and did, for the run metadata.
struct PrecomputedSeaStats {
  int headings = 0;          ///< distinct wave headings (one lattice each)
  int xi_points = 0;         ///< lattice points along the headings, summed
  int z_levels = 0;          ///< evaluation heights per lattice column
  int time_samples = 0;      ///< per lattice point
  /// tiles (8 x 8 lattice points, every time; and per 8 columns one of the
  /// surface) the box could need, all headings
  int tiles_total = 0;
  int tiles_filled = 0;      ///< computed so far (on first use)
  double memory_mb = 0.0;    ///< held by the filled tiles [MB]
  double fill_seconds = 0.0; ///< CPU time spent filling tiles [s]
  /// Points outside the lattice (a body beyond the box, a node below z_min,
  /// a time past t_end), answered by the direct sum instead.
  long long fallback_points = 0;
  /// Tiles filled by the inverse FFT (else by the recurrence), its length
  /// (samples per period) and the sea's period 2 pi / d_omega [s].
  bool fft_fill = false;
  int fft_samples = 0;
  double fft_period = 0.0;
};

/// The fast path: the same sea as a LinearWaveField, tabulated once on a
/// lattice in (xi, ze, t) per heading, filled tile by tile (8 columns x 8
/// heights, every time) on first use and kept for every later run, and
/// served by cubic (Lagrange) interpolation in the three coordinates;
/// gradients are those of the interpolant. Stretching is applied at the
/// query by the direct sum's rule (StretchedHeight; the lattice holds the
/// field at the evaluation height, the surface separately). Each thread
/// interpolates a tile in time once per time asked. Points outside the
/// lattice are summed directly (counted in stats()). Thread-safe.
class PrecomputedWaveField final : public WaveField {
 public:
  PrecomputedWaveField(std::shared_ptr<const LinearWaveField> direct,
                       const PrecomputedSeaGrid& grid);
  ~PrecomputedWaveField() override;

  void Elevation(double t, const std::vector<Eigen::Vector2d>& points,
                 bool with_gradient,
                 std::vector<SurfaceSample>* out) const override;
  void WettedSurface(double t, const std::vector<Eigen::Vector2d>& points,
                     bool with_gradient,
                     std::vector<SurfaceSample>* out) const override;
  void Kinematics(double t, const std::vector<Eigen::Vector3d>& points,
                  bool with_gradient,
                  std::vector<WaveKinematics>* out) const override;
  double MaxOmega() const override { return direct_->MaxOmega(); }
  Stretching stretching() const override { return direct_->stretching(); }

  const PrecomputedSeaGrid& grid() const { return grid_; }
  const LinearWaveField& direct() const { return *direct_; }
  PrecomputedSeaStats stats() const;
  /// Fills now, on `threads` threads, the tiles that points (x, y, z) [m]
  /// and their neighbourhood need, instead of one by one on first use.
  void Prefetch(const std::vector<Eigen::Vector3d>& points,
                int threads) const override;

 private:
  struct Impl;
  std::shared_ptr<const LinearWaveField> direct_;
  PrecomputedSeaGrid grid_;
  std::unique_ptr<Impl> impl_;
};

/// The resolution (lattice step times the highest frequency or wave number,
/// [rad]) that gives a sea about the error cubic interpolation makes on a
/// single component at 0.25 rad, (3/128) 0.25^4 = 9e-5 per coordinate:
/// 0.25 / W^(1/4), at most 0.6, with W the acceleration-variance weighted
/// mean of (omega / omega_max)^4 (1 for one component; about 0.1 for a
/// broad spectrum, whose short components, where the error is, carry little).
double AutomaticResolution(const LinearWaveField& field);

/// The lattice for a sea: dt = resolution / omega_max, dx = dz =
/// resolution / k_max (the sea's highest frequency and wave number);
/// resolution <= 0: AutomaticResolution. Cubic interpolation errs by at most
/// (3/128) resolution^4 per coordinate on the shortest component. Times
/// [0, t_end]; the box and z_min as given.
PrecomputedSeaGrid AutomaticSeaGrid(const LinearWaveField& field,
                                    double resolution, double t_end,
                                    const Eigen::Vector2d& box_min,
                                    const Eigen::Vector2d& box_max,
                                    double z_min);

}  // namespace hydrofit

#endif  // HYDROFIT_WAVES_H_
