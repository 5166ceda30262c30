// Radiation memory of a floating body for the potential-theory method
// (THEORY.md sect. 5; Cummins 1962, Ogilvie 1964): the retardation kernel
//   L_jk(tau) = (2/pi) int_0^inf B_jk(w) cos(w tau) dw
// from the frequency-domain damping of a HydroDatabase, the infinite-frequency
// added mass by Ogilvie's relation
//   A_inf = A(s) + (1/s) int_0^inf L(tau) sin(s tau) dtau      (any s > 0),
// and the check that (A_inf, L) give back A(w) and B(w):
//   A(w) = A_inf - (1/w) int_0^tmax L sin(w tau) dtau,
//   B(w) = int_0^tmax L cos(w tau) dtau.
//
// Numerics (all double; the kernel is data, built once):
//  - Filon's method for the cosine transform of B: B is interpolated on the
//    database frequencies (piecewise linearly by default, or by quadratics
//    through pairs of intervals) and each piece's polynomial x cos(w tau) is
//    integrated exactly; the moments int_0^1 v^n {cos, sin}(x v) dv are
//    summed as Taylor series for x < 2 (no cancellation at small w tau) and by
//    the closed-form recurrence above. Linear is the default because it keeps
//    B >= 0 between non-negative samples (a passive radiation force) and does
//    not overshoot at the sharp, coarsely sampled peaks of real databases
//    (the ISSC TLP's heave damping between 0.6 and 1.0 rad/s); quadratic is
//    an order more accurate for smooth, well-sampled damping (error ~ h^3
//    against h^2).
//  - A sampled B resolves the kernel only up to tau ~ 2 pi / dw (dw the
//    frequency spacing; pi / dw for the quadratic pairs): later, the
//    interpolation error's periodicity shows as echoes. The metadata give
//    2 pi / max dw and warn when tau_extent exceeds it.
//  - Below the first frequency: B(0) = 0 and a straight line to B(w_1).
//    WAMIT gives no damping at zero frequency; for a floating body in 3D the
//    radiated wave vanishes as w -> 0, so B(w) -> 0 (the hemisphere's
//    B33 ~ w^3). Quasi-2D sections do not have this limit: a warning says so
//    when B_jj(w_1) is more than 10 % of its maximum.
//  - Above the last frequency w_N, B is extended to zero by a cubic (Hermite)
//    that matches B(w_N) and the interpolant's slope there and reaches zero
//    with zero slope at the cut-off w_c = cutoff_factor * w_N (default 1.5),
//    the paper's cubic cut-off. The slope is limited (Fritsch-Carlson: same
//    sign as the secant -B(w_N)/(w_c - w_N), at most three times it) so the
//    tail is monotone between B(w_N) and 0 and never changes sign. Why this
//    and not a w^-n law: it has compact support, so the kernel is an exact
//    Filon sum with no infinite-range quadrature; it makes no claim about the
//    decay law, which differs by mode and body; and for a database that
//    reaches the frequencies where B has decayed (as a BEM database for the
//    simulation must) the tail is a small share of int B dw, which the
//    metadata reports per mode (tail_share) so the user can judge.
//  - The sine and cosine transforms of L (Ogilvie, reconstruction) are Filon
//    integrals of L interpolated piecewise quadratically on the uniform tau
//    grid (the classical Filon rule; a last odd interval linearly), truncated
//    at tau_extent.
//  - Slightly negative damping (BEM noise where B is nearly zero) is used as
//    given, not clipped; the metadata counts the negative diagonal values and
//    names the most negative.

#ifndef HYDROFIT_RADIATION_H_
#define HYDROFIT_RADIATION_H_

#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hydrofit/hydro_database.h"

namespace hydrofit {

/// How B is interpolated between the database frequencies.
enum class DampingInterpolation {
  kLinear,     ///< straight lines between nodes
  kQuadratic,  ///< quadratics through pairs of intervals (Filon-Simpson)
};

/// How the kernel is sampled and how B is extended.
struct KernelOptions {
  DampingInterpolation interpolation = DampingInterpolation::kLinear;
  double dt = 0.05;            ///< kernel time step [s], > 0
  double tau_extent = 60.0;    ///< kernel extent tau_max [s], >= dt
  double cutoff_factor = 1.5;  ///< w_c / w_N of the cubic tail, > 1
};

/// What was assumed and found while building a kernel.
struct KernelMetadata {
  std::string source;         ///< the database's source path
  std::string integration;    ///< the quadrature, in words
  std::string tail;           ///< the extension of B past w_N, in words
  std::string low_frequency;  ///< the assumption below w_1, in words
  double omega_first = 0.0;   ///< w_1, first database frequency [rad/s]
  double omega_last = 0.0;    ///< w_N, last database frequency [rad/s]
  double omega_cutoff = 0.0;  ///< w_c, where the tail reaches zero [rad/s]
  /// Largest spacing of the database frequencies, dw_max [rad/s], and the
  /// lag 2 pi / dw_max up to which the sampled damping resolves the kernel
  /// [s].
  double max_frequency_spacing = 0.0;
  double tau_resolved = 0.0;
  /// Entries (i, j) whose tail slope was limited to keep the tail monotone.
  int tail_slopes_limited = 0;
  /// Per mode j: share of int_0^inf B_jj dw carried by the tail (0 when
  /// B_jj is zero).
  std::array<double, 6> tail_share{};
  /// Diagonal damping values B_jj(w) < 0 in the database, over all j and w.
  int negative_damping_count = 0;
  /// The most negative of them, chosen by its fraction of max_w |B_jj| (the
  /// modes have different units) [kg/s or kg m^2/s]; 0 when there is none.
  double most_negative_damping = 0.0;
  /// ... as a fraction of max_w |B_jj| of its mode.
  double most_negative_damping_relative = 0.0;
  int most_negative_mode = 0;        ///< its mode j (1..6), 0 when none
  double most_negative_omega = 0.0;  ///< its frequency [rad/s]
  /// Human-readable warnings (negative damping, large tails, ...).
  std::vector<std::string> warnings;
};

/// A radiation kernel with its infinite-frequency added mass.
struct RadiationKernel {
  double dt = 0.0;          ///< [s]
  std::vector<double> tau;  ///< tau_n = n dt, n = 0..N [s]
  /// L(tau_n) per tau [kg/s^2, kg m/s^2, kg m^2/s^2 by entry].
  std::vector<Matrix6d> kernel;
  /// A_inf used (the mean over the database frequencies of the Ogilvie
  /// values) [kg, kg m, kg m^2].
  Matrix6d added_mass_infinite = Matrix6d::Zero();
  /// The frequencies of the Ogilvie values (the database's) [rad/s].
  std::vector<double> ogilvie_omega;
  /// A(s) + (1/s) int L sin(s tau) at each s of ogilvie_omega.
  std::vector<Matrix6d> added_mass_infinite_per_frequency;
  /// Their standard deviation over frequency, entry by entry.
  Matrix6d added_mass_infinite_std = Matrix6d::Zero();
  /// The database's own infinite-frequency limit, when it has one.
  std::optional<Matrix6d> added_mass_infinite_database;
  /// (estimate - database) / scale_ij entry by entry, scale_ij =
  /// max_w |A_ij(w)| of the database (0 where the scale is 0); when the
  /// database has the limit.
  std::optional<Matrix6d> added_mass_infinite_relative_difference;
  KernelMetadata metadata;
};

/// Builds L on tau_n = n dt (N = round(tau_extent / dt)), and A_inf by
/// Ogilvie's relation at every database frequency (see the file comment).
/// Throws InputError for invalid options or a database without frequencies.
RadiationKernel ComputeRadiationKernel(
    const HydroDatabase& db, const KernelOptions& options = KernelOptions());

/// Frequency-domain coefficients at a list of frequencies.
struct FrequencyCoefficients {
  std::vector<double> omega;         ///< [rad/s]
  std::vector<Matrix6d> added_mass;  ///< A(w) [kg, kg m, kg m^2]
  std::vector<Matrix6d> damping;     ///< B(w) [kg/s, kg m/s, kg m^2/s]
};

/// A(w) = A_inf - (1/w) int_0^tmax L sin(w tau) dtau and
/// B(w) = int_0^tmax L cos(w tau) dtau at the given frequencies (>= 0; at
/// w = 0 the first is the limit A_inf - int L tau dtau).
FrequencyCoefficients Reconstruct(const Matrix6d& added_mass_infinite,
                                  const RadiationKernel& kernel,
                                  const std::vector<double>& omega);
/// The same with the kernel's own A_inf estimate.
FrequencyCoefficients Reconstruct(const RadiationKernel& kernel,
                                  const std::vector<double>& omega);

/// The reconstruction beside the database, at the database frequencies.
struct ReconstructionCheck {
  FrequencyCoefficients database;
  FrequencyCoefficients reconstructed;
  /// max_w |A_ij(w)|, max_w |B_ij(w)| of the database: the error scales.
  Matrix6d added_mass_scale = Matrix6d::Zero();
  Matrix6d damping_scale = Matrix6d::Zero();
  /// (reconstructed - database) / scale_ij per frequency (0 where the scale
  /// is 0), so that entries crossing zero do not blow up.
  std::vector<Matrix6d> added_mass_error;
  std::vector<Matrix6d> damping_error;
  /// max over frequency of |error|, entry by entry.
  Matrix6d added_mass_max_error = Matrix6d::Zero();
  Matrix6d damping_max_error = Matrix6d::Zero();
};

/// Reconstructs A and B from the kernel (with its A_inf) at the database's
/// frequencies and compares them with the database.
ReconstructionCheck CheckReconstruction(const HydroDatabase& db,
                                        const RadiationKernel& kernel);

// ---------------------------------------------------------------------------
// State-space (recursive) approximation of the memory (potential.memory
// state_space; Kung 1978, Juang & Pappa 1985: the eigensystem realization
// algorithm). Per entry L_ij of a kernel sampled every dt, a discrete-time
// realization (A, b, c) of order r with
//   L_ij(m dt) ~= c A^(m-1) b,   m >= 1
// (the usual Markov-parameter convention; it is C_d A_d^m B_d with
// B_d = A^-1 b, stored without the inverse). L(0) is kept exactly by the
// simulation and not realised.
//
// Identification, per entry (the kernel is data: all double):
//  - Markov parameters h_m = L_ij(m dt), m = 1..M_fit, with M_fit = 1.25 x
//    the last lag where any entry of the kernel is non-zero (the tapered
//    kernel is zero past tau_max; the zeros after it tell the realization to
//    have decayed there), at most the kernel's length.
//  - A Hankel matrix of bounded size: rows at lags 0..p-1 (consecutive),
//    columns at lags 0, d, 2d, ..., (q-1) d (a stride d so that the columns
//    reach M_fit), H0(i, k) = h(1 + i + k d), and the once-shifted H1(i, k) =
//    h(2 + i + k d); p, q <= max_hankel (default 200, so at most 200 x 200).
//    Since H0 = O K and H1 = O A K (O: rows c A^i; K: columns A^(k d) b) for
//    any set of lags, the strided columns cover the whole kernel without a
//    bigger SVD and without decimating the time step.
//  - SVD H0 = U S V^T (Eigen's BDCSVD), truncated at r: the balanced
//    realization A = S^-1/2 U_r^T H1 V_r S^-1/2, b = S^1/2 V_r^T e_1,
//    c = e_1^T U_r S^1/2.
//  - The order is the smallest r <= max_order whose error, max over all the
//    kernel's lags m >= 1 of |L_ij(m dt) - c A^(m-1) b| divided by the
//    entry's scale sqrt(max|L_ii| max|L_jj|) (a coupling measured against
//    its two diagonal entries, so that the error is dimensionless and the
//    same for every unit: the brief's "relative to the largest entry of the
//    whole kernel" would let a heave error pass that is smaller only than
//    the pitch kernel, which is ~l^2 larger), is at most the tolerance.
//  - Stability: an order whose A has an eigenvalue on or outside the unit
//    circle has those eigenvalues reflected inside (lambda -> lambda /
//    |lambda|^2, the same frequency, the inverse growth) and is accepted if
//    it then meets the tolerance; otherwise the next order is tried. When no
//    order up to max_order meets the tolerance, the stable order with the
//    smallest error is used and a warning says so.
//  - Entries that are ~0 (max |L_ij| at most 1e-9 of the largest |L| of the
//    whole kernel, or of their diagonal scale) are skipped (order 0).
//  - Passivity: the damping the approximated diagonal implies, by the same
//    trapezoidal rule the memory uses,
//      B_hat_ii(w) = dt (L_ii(0) / 2 + sum_m>=1 c A^(m-1) b cos(w m dt))
//                  = dt (L_ii(0) / 2 + Re[c z (I - z A)^-1 b]), z = e^(i w dt),
//    on a grid of 2001 frequencies from 0 to pi / dt; a value below
//    -1e-9 max_w |B_hat_ii| gives a warning naming the DOF, the frequency and
//    the value.

/// Options of the identification.
struct RealizationOptions {
  double tolerance = 1e-3;  ///< max relative error per entry, > 0
  int max_order = 20;       ///< per entry, >= 1
  int max_hankel = 200;     ///< rows and columns of the Hankel matrix, >= 2
};

/// One realised kernel entry L_ij (i: force DOF, j: velocity DOF, 0..5).
struct RealizedEntry {
  int row = 0;
  int col = 0;
  int order = 0;
  Eigen::MatrixXd a;      ///< A (order x order), spectral radius < 1
  Eigen::VectorXd b;      ///< b (order)
  Eigen::RowVectorXd c;   ///< c (order)
  double scale = 0.0;     ///< sqrt(max|L_ii| max|L_jj|), the error scale
  double error = 0.0;     ///< max_m |L - L_hat| / scale, m >= 1
  double spectral_radius = 0.0;  ///< max |eigenvalue of A|
  bool reflected = false;        ///< unstable eigenvalues were reflected
  /// For the simulation at half-step sampling (the kernel at dt / 2 of the
  /// time step, RK4's stages c = 0, 0.5, 1): A^2, and c A^(1 + 2c).
  Eigen::MatrixXd a2;
  std::array<Eigen::RowVectorXd, 3> c_stage;
};

/// The realization of a whole 6x6 kernel.
struct KernelRealization {
  double dt = 0.0;         ///< sample step of the kernel [s]
  double tolerance = 0.0;  ///< the options' tolerance
  int max_order = 0;
  int hankel_rows = 0;     ///< p (the last entry's; all use the same)
  int hankel_cols = 0;     ///< q
  int hankel_stride = 1;   ///< d, the column stride [samples]
  int markov_count = 0;    ///< M_fit, Markov parameters used
  std::vector<RealizedEntry> entries;  ///< the non-zero entries only
  Eigen::Matrix<int, 6, 6> orders = Eigen::Matrix<int, 6, 6>::Zero();
  Matrix6d errors = Matrix6d::Zero();  ///< per entry (0 where skipped)
  int total_order = 0;     ///< sum of the orders
  double max_error = 0.0;  ///< max over the entries
  /// Passivity of the diagonal: per DOF the smallest B_hat_ii(w) over the
  /// grid and where [kg/s, kg m/s, kg m^2/s; rad/s], and the same for the
  /// exact (sampled) kernel by the trapezoidal rule, for comparison; 0 for a
  /// DOF without kernel.
  std::array<double, 6> min_damping{};
  std::array<double, 6> min_damping_omega{};
  std::array<double, 6> min_damping_exact{};
  std::vector<std::string> warnings;
};

/// Realises every non-zero entry of `kernel` (L(m dt), m = 0..N; use the
/// tapered kernel the simulation convolves with). Throws InputError for
/// invalid options.
KernelRealization RealizeKernel(const std::vector<Matrix6d>& kernel, double dt,
                                const RealizationOptions& options);

/// The approximated kernel at m = 0..count-1: L(0) as given, c A^(m-1) b
/// after.
std::vector<Matrix6d> RealizedKernel(const KernelRealization& realization,
                                     const Matrix6d& kernel0, int count);

/// Damping of a realised entry by the trapezoidal rule of the sampled
/// approximation, dt (l0 / 2 + Re[c z (I - z A)^-1 b]), z = e^(i w dt).
double RealizedDamping(const RealizedEntry& entry, double l0, double dt,
                       double omega);

// ---- Passivity of the memory as a run uses it ----
//
// The convolution's damping at frequency w is that of the tapered, sampled
// kernel by the same trapezoidal rule the run uses,
//   B_eff(w) = dt (L(0) / 2 + sum_{m >= 1} w(m dt) L(m dt) cos(w m dt)),
// w(tau) the taper at tau_max (KernelTaper). The memory is passive (takes
// energy out of every motion) when B_eff(w) is positive semi-definite at
// every w. A kernel truncated where it still rings can make it negative,
// most often below the database's first frequency, and then a free decay
// grows. CheckKernelPassivity samples [0, omega_max] (the database's band
// and below it) every pi / (8 tau_max) rad/s.

/// A DOF is active when its lowest B_eff_ii over the band is below
/// -kPassivityShare times its largest (the coupled check likewise with the
/// eigenvalues): a relative level, so that round-off and the last digits of
/// a database do not count, while a negative lobe of 0.1 % of the damping
/// peak (enough to grow a lightly damped surge decay) does.
constexpr double kPassivityShare = 1e-3;

struct KernelPassivity {
  /// false: no kernel, tau_max 0 or past the kernel's extent, or no band
  bool checked = false;
  double tau_max = 0.0;   ///< [s]
  double taper_fraction = 0.0;
  double omega_max = 0.0;  ///< the band checked, [0, omega_max] [rad/s]
  int frequencies = 0;     ///< grid points over the band
  std::array<bool, 6> has_kernel{};  ///< L_ii(0) != 0
  /// Per DOF the lowest and the largest B_eff_ii over the band and where the
  /// lowest is [kg/s, kg m/s, kg m^2/s; rad/s]; NaN for a DOF without kernel.
  Vector6d min_damping =
      Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
  Vector6d min_damping_omega =
      Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
  Vector6d max_damping =
      Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::array<bool, 6> active{};  ///< per DOF, by kPassivityShare
  /// The lowest eigenvalue of B_eff(w) over the DOFs with a kernel (mixed
  /// units: a sign check) and where; coupled_active by kPassivityShare of
  /// the largest eigenvalue.
  double min_eigenvalue = std::numeric_limits<double>::quiet_NaN();
  double min_eigenvalue_omega = std::numeric_limits<double>::quiet_NaN();
  bool coupled_active = false;
  /// With an active DOF and the search on: the nearest tau_max above this
  /// one, on a grid of 60 over the kernel's extent (search_extent), at
  /// which every diagonal entry is passive (NaN: none), and the shortest of
  /// the taper fractions 0.3, 0.5, 0.75, 1 above this one that is passive at
  /// this tau_max (NaN: none).
  double search_extent = 0.0;  ///< [s]
  double passive_tau_max_above = std::numeric_limits<double>::quiet_NaN();
  double passive_taper_fraction = std::numeric_limits<double>::quiet_NaN();
};

/// The passivity of `kernel` (L(m dt), m = 0..N, about the CG) tapered at
/// tau_max over [0, omega_max]; `search` also looks for the nearest passive
/// tau_max and taper fraction when a DOF is active.
KernelPassivity CheckKernelPassivity(const std::vector<Matrix6d>& kernel,
                                     double dt, double tau_max,
                                     double taper_fraction, double omega_max,
                                     bool search = true);

/// A warning in words when the memory is active (empty when passive): each
/// active DOF with B_eff's lowest value and frequency, the band, and the
/// nearest passive tau_max or taper (or, with every diagonal passive, the
/// coupling's negative eigenvalue).
std::vector<std::string> KernelPassivityWarnings(const KernelPassivity& p);

}  // namespace hydrofit


#endif  // HYDROFIT_RADIATION_H_
