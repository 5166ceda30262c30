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

}  // namespace hydrofit

#endif  // HYDROFIT_RADIATION_H_
