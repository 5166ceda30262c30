// Frequency-domain hydrodynamic database of a rigid floating body (the input
// of the potential-theory method, THEORY.md sect. 5), and its readers: WAMIT-
// format output files (WAMIT itself, HAMS, and other codes that write the
// same files), Capytaine NetCDF, NEMOH output folders and WEC-Sim BEMIO HDF5
// (ReadHydroDatabase picks one by the path; docs/bem_formats.md states each
// format's units, DOF order and phase convention).
//
// Everything here is double and dimensional SI once read. Frames: the body
// frame of the BEM run, x forward, z up, origin at the BEM reference point
// (typically on the still-water line); modes 1..6 = surge, sway, heave, roll,
// pitch, yaw; in code the index is the mode minus one.
//
// WAMIT files read (ULEN = L, density rho, gravity g; a bar marks WAMIT's
// nondimensional values; k = 3, 4 or 5 when both, one or none of i, j are
// translational (1..3); m = 2 for i <= 3, 3 for i >= 4; n = 2, 3, 4 by the
// same count as k):
//   .1    PER  i  j  Abar_ij  Bbar_ij     A = Abar rho L^k, B = Bbar rho w L^k
//         (the limit rows PER = -1 and PER = 0 carry Abar only)
//   .3    PER  beta_deg  i  |Xbar|  phase_deg  Re Xbar  Im Xbar
//         X = Xbar rho g L^m per unit wave amplitude
//   .3fk, .3sc  the same for the Froude-Krylov and the scattering parts
//   .hst  i  j  Cbar_ij                  C = Cbar rho g L^n
// Column 1 (PER) is the period T [s] unless WamitOptions says it is the
// angular frequency w [rad/s]. Special values (WAMIT's): with periods,
// PER < 0 (written -1) is the zero-frequency limit and PER = 0 the infinite-
// frequency limit; with angular frequencies, w = 0 is the zero-frequency limit
// and w < 0 (written -1) the infinite-frequency one (negative means "infinite
// of the variable written", zero means "zero of it").
//
// In the shipped data: HAMS files (issc_tlp, hams_cylinder) carry both limits
// (PER -1 then 0, at the top); the WAMIT hemisphere (sphere.1) carries only the
// PER = 0 rows, which are the infinite-frequency limit (Abar33 = 1.040, close
// to 0.5 (2/3) pi = 1.047; the zero-frequency value would be about
// 0.831 (2/3) pi = 1.74, which is what its longest period, 125.7 s, shows);
// the NTNU section (shared/data/ntnu_2d_section/bem) carries only PER = 0.
//
// Excitation: WAMIT's time convention, force = Re{a X e^{i w t}} for the
// incident elevation Re{a e^{i w t}} at the origin of the BEM frame (THEORY.md
// sect. 5 explains the conjugation needed for the phase k x - w t + eps).

#ifndef HYDROFIT_HYDRO_DATABASE_H_
#define HYDROFIT_HYDRO_DATABASE_H_

#include <Eigen/Core>
#include <array>
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace hydrofit {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
/// A complex 6-vector: generalised force per unit wave amplitude.
using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

/// Frequency-domain coefficients of one rigid body, dimensional SI.
///
/// Units by entry (i, j) of a 6x6 matrix: translational-translational
/// [kg] (A), [kg/s] (B), [N/m] (C); one rotational index multiplies by m;
/// both rotational by m^2. Excitation: [N/m] for forces and [N m/m] for
/// moments, per metre of wave amplitude.
struct HydroDatabase {
  /// Base path the database was read from (WAMIT: no extension; else the
  /// file or folder named).
  std::string source;
  /// Its format: "wamit", "capytaine", "nemoh", "bemio" (or "constant").
  std::string format = "wamit";
  /// The files actually read, in order.
  std::vector<std::string> files_read;
  /// Density and gravity of the BEM run, when its files state them
  /// (Capytaine, NEMOH, BEMIO); NaN for WAMIT, whose files are
  /// nondimensional. The coefficients are rescaled from these to rho and g.
  double bem_rho = std::numeric_limits<double>::quiet_NaN();
  double bem_g = std::numeric_limits<double>::quiet_NaN();
  /// Water depth of the BEM run [m] (infinity: deep water), when its files
  /// state it; NaN for WAMIT.
  double water_depth = std::numeric_limits<double>::quiet_NaN();
  /// What the reader did that a user should know (frequencies dropped,
  /// coefficients rescaled, phases moved), one sentence each.
  std::vector<std::string> notes;
  double rho = 1025.0;  ///< water density used to dimensionalise [kg/m^3]
  double g = 9.80665;   ///< gravity used to dimensionalise [m/s^2]
  double ulen = 1.0;    ///< WAMIT length scale ULEN used [m]

  /// Point about which A, B, X (and the limits) are expressed, from the BEM
  /// reference point, in the BEM frame [m]. Zero as read; TransferToPoint adds
  /// its offset. The hydrostatic matrix stays about the BEM reference point.
  Eigen::Vector3d p_ref = Eigen::Vector3d::Zero();

  /// Finite angular frequencies, strictly ascending [rad/s], size F.
  std::vector<double> omega;
  /// Added mass A(omega), one per omega (size F).
  std::vector<Matrix6d> added_mass;
  /// Radiation damping B(omega), one per omega (size F).
  std::vector<Matrix6d> damping;
  /// A at zero frequency (WAMIT PER = -1 rows), when the file has them.
  std::optional<Matrix6d> added_mass_zero;
  /// A at infinite frequency (WAMIT PER = 0 rows), when the file has them.
  std::optional<Matrix6d> added_mass_infinite;

  /// mode_present[i]: some pair (i, j) or (j, i) is in the .1 file.
  std::array<bool, 6> mode_present{};
  /// pair_present[i][j]: the .1 file gives (i+1, j+1); absent pairs are zero.
  std::array<std::array<bool, 6>, 6> pair_present{};

  /// Wave headings of the excitation, ascending [rad], size H (empty when no
  /// .3 file was read). Heading beta: waves travelling towards
  /// (cos beta, sin beta) in the BEM frame.
  std::vector<double> headings;
  /// Total excitation (.3): excitation[h][f] for headings[h], omega[f].
  std::vector<std::vector<Vector6cd>> excitation;
  /// Froude-Krylov part (.3fk), same layout, when the file exists.
  std::optional<std::vector<std::vector<Vector6cd>>> excitation_froude_krylov;
  /// Scattering part (.3sc), same layout, when the file exists.
  std::optional<std::vector<std::vector<Vector6cd>>> excitation_scattering;
  /// excitation_modes[i]: the .3 file gives mode i+1 (absent modes are zero).
  std::array<bool, 6> excitation_modes{};

  /// Hydrostatic restoring C from .hst, about the BEM reference point, as the
  /// file gives it (WAMIT: buoyancy and waterplane terms only; the gravity
  /// term -m g z_G is the caller's). Zero when no .hst was read.
  Matrix6d hydrostatic = Matrix6d::Zero();
  /// Whether a .hst file was read.
  bool has_hydrostatic = false;
};

/// What column 1 of the WAMIT files holds.
enum class WamitFrequencyColumn {
  kPeriod,            ///< period T [s] (WAMIT's default, IPEROUT = 1)
  kAngularFrequency,  ///< angular frequency w [rad/s] (IPEROUT = 2)
};

/// How to read and dimensionalise a WAMIT database.
struct WamitOptions {
  double rho = 1025.0;  ///< density [kg/m^3] of the BEM run (WAMIT files
                        ///< are nondimensional: the user supplies it)
  double g = 9.80665;   ///< gravity [m/s^2]
  double ulen = 1.0;    ///< WAMIT ULEN [m]
  WamitFrequencyColumn frequency_column = WamitFrequencyColumn::kPeriod;
  /// The dimensional formats (Capytaine, NEMOH, BEMIO) only: keep their
  /// run's rho and g (rho and g above are then not used for them).
  bool keep_bem_rho_g = false;
  bool require_excitation = true;    ///< the .3 file must exist
  bool require_hydrostatics = true;  ///< the .hst file must exist
};

/// Reads `<base_path>.1` (always required), `.3` and `.hst` (required unless
/// the options say otherwise), and `.3fk` / `.3sc` when they exist, and
/// dimensionalises them (see the file comment).
///
/// Layout rules checked (each violation throws InputError naming the file,
/// the line, the offending text and what was expected):
///  - one optional header line: the first non-blank line when its first
///    field is not a number; blank lines are skipped; any other line that
///    starts with text is an error;
///  - field counts: .1 finite-frequency rows 5, limit rows 4 (or 5, the
///    damping then ignored); .3 rows 7; .hst rows 3;
///  - numbers finite; mode indices integers 1..6;
///  - rows come in blocks of one frequency (consecutive rows with the same
///    column-1 value). "Sorted" means: the finite frequencies' column-1 values,
///    in file order, are strictly monotonic, in either direction (WAMIT writes
///    periods descending, i.e. frequencies ascending; the reverse is accepted
///    too); the limit blocks may stand anywhere. A value met again is a
///    duplicated frequency; an entry (frequency, i, j) or (frequency, heading,
///    i) given twice is a duplicate;
///  - every frequency (limits included) has every mode pair that any
///    frequency of the file has; in .3 every (frequency, heading) has every
///    mode, and every frequency the same headings;
///  - the .3 (.3fk, .3sc) finite frequencies equal the .1 finite frequencies
///    (relative tolerance 1e-5 on column 1: files print 6 or 7 digits); their limit rows, if any, are
///    ignored.
HydroDatabase ReadWamit(const std::string& base_path,
                        const WamitOptions& options = WamitOptions());

/// The formats ReadHydroDatabase reads.
enum class DatabaseFormat {
  kAuto,       ///< from the path (InferDatabaseFormat)
  kWamit,      ///< WAMIT .1 .3 .hst (.3fk .3sc): ReadWamit
  kCapytaine,  ///< Capytaine's NetCDF dataset (.nc): ReadCapytaine
  kNemoh,      ///< a NEMOH run's folder (Nemoh.cal, Results/, Mesh/): ReadNemoh
  kBemio,      ///< WEC-Sim BEMIO's HDF5 file (.h5): ReadBemio
};

/// "auto", "wamit", "capytaine", "nemoh", "bemio".
const char* DatabaseFormatName(DatabaseFormat format);
/// The format of one of those names; false for any other text.
bool ParseDatabaseFormat(const std::string& name, DatabaseFormat* format);

/// The format of a database path: a name ending in .nc is Capytaine's, in
/// .h5 or .hdf5 BEMIO's; a folder, or a file named Nemoh.cal, is a NEMOH
/// run; anything else is a WAMIT base path (files `<path>.1` ...).
DatabaseFormat InferDatabaseFormat(const std::string& path);

/// Reads a database in any of the formats (kAuto: InferDatabaseFormat).
/// options.rho and options.g are the density and gravity the coefficients
/// are dimensionalised to: WAMIT's nondimensional values by them, the
/// dimensional formats' values rescaled from their own run's rho and g (A
/// and B by the ratio of densities, excitation and restoring by the ratio of
/// rho g; a note says so). ulen and frequency_column apply to WAMIT only.
/// Every format's excitation is returned in WAMIT's convention (see the
/// file comment), about the reference point of the BEM run (the point its
/// rotations and moments are about) and with the phase of the incident
/// elevation at that point's horizontal position.
HydroDatabase ReadHydroDatabase(const std::string& path,
                                DatabaseFormat format,
                                const WamitOptions& options = WamitOptions());

/// Capytaine's NetCDF dataset (`cpt.assemble_dataset(...)` written by
/// `to_netcdf`, with `separate_complex_values`): added_mass and
/// radiation_damping (omega, radiating_dof, influenced_dof), the excitation
/// (excitation_force, or diffraction_force + Froude_Krylov_force; complex,
/// omega, wave_direction, influenced_dof) and hydrostatic_stiffness when
/// present; the six rigid-body DOFs of one body. Capytaine's e^{-i w t}
/// convention is conjugated to WAMIT's. Frequencies whose coefficients are
/// all NaN (not computed) are dropped with a note; omega = 0 and omega =
/// infinity become the limits.
HydroDatabase ReadCapytaine(const std::string& path,
                            const WamitOptions& options = WamitOptions());

/// A NEMOH (v2 or v3) run: `path` is its folder or its Nemoh.cal. Reads
/// rho, g, depth, the bodies and DOFs, the wave measurement point from
/// Nemoh.cal; RadiationCoefficients.tec, ExcitationForce.tec and, when they
/// exist, DiffractionForce.tec and FKForce.tec from Results/ (or results/);
/// the hydrostatic matrix from Mesh/KH.dat when it exists. One body with
/// the six rigid-body DOFs, rotations about one point (the reference
/// point); NEMOH's e^{-i w t} phases conjugated to WAMIT's, and moved from
/// the wave measurement point to the reference point.
HydroDatabase ReadNemoh(const std::string& path,
                        const WamitOptions& options = WamitOptions());

/// WEC-Sim BEMIO's HDF5 file (Write_H5 / writeBEMIOH5): /simulation_
/// parameters (w, rho, g, water_depth, wave_dir, scaled), and for the one
/// body /body1/hydro_coeffs: added_mass (components and inf_freq),
/// radiation_damping, excitation (re, im; scattering, froude-krylov),
/// linear_restoring_stiffness. Values stored normalised (scaled = 0:
/// A / rho, B / (rho w), X and C / (rho g), as BEMIO keeps them) are
/// dimensionalised with the file's rho and g.
HydroDatabase ReadBemio(const std::string& path,
                        const WamitOptions& options = WamitOptions());

/// Writes `db` as WAMIT-format files `<base>.1` (with the limits it has),
/// `.3`, `.3fk`, `.3sc` (those it has) and `.hst` (when it has one),
/// nondimensionalised with db.rho, db.g and `ulen` as ReadWamit
/// dimensionalises them, column 1 the period, one header line, 10
/// significant digits: ReadWamit(base) with the same rho, g and ULEN gives
/// the database back (the pairs it writes are those pair_present marks).
/// Each file is written atomically.
void WriteWamitDatabase(const HydroDatabase& db, const std::string& base,
                        double ulen = 1.0);

/// The rigid-body transformation matrix T(r) with xi_O = T xi_P for the
/// motions xi = (translation; rotation) of the reference point O and of a
/// point P = O + r: T = [I S(r); 0 I], S(r) w = r x w.
Matrix6d RigidBodyTransfer(const Eigen::Vector3d& r);

/// Moves the coefficients to the point P = p_ref + r (r in the BEM frame [m],
/// e.g. the CG from the current reference point). With T = T(r) above, forces
/// transform as f_P = T^T f_O (F_P = F_O, M_P = M_O - r x F_O), so
///   A_P = T^T A_O T,  B_P = T^T B_O T  (each frequency and both limits),
///   X_P = T^T X_O      (each heading and frequency, .3, .3fk and .3sc).
/// The wave-phase origin is not moved: X stays relative to the incident
/// elevation at the BEM origin. pair_present / mode_present are updated to
/// the entries that can now be non-zero. The hydrostatic matrix is NOT moved:
/// restoring is not a congruence of the reference point alone (moving it
/// mixes in the weight and buoyancy moments, -m g z_G and rho g V z_B terms,
/// and the body's mass distribution), so the caller assembles C about the
/// point it needs from the BEM's terms about the BEM origin. p_ref is
/// incremented by r.
HydroDatabase TransferToPoint(const HydroDatabase& db,
                              const Eigen::Vector3d& r);

}  // namespace hydrofit

#endif  // HYDROFIT_HYDRO_DATABASE_H_
