// A simulation case as read from its YAML file: plain structs with defaults.
//
// Every field is SI; angles that come from input keys ending in _deg are
// stored here already converted to radians (fields ending in _rad). The YAML
// key of each field is given in its comment; docs/case_reference.md documents
// them for users. Parsing and value checks live in src/io/case_reader.cc,
// cross-checks that need the physics (member above water, time step against
// the wave frequencies) in the model builder.

#ifndef HYDROFIT_CASE_CONFIG_H_
#define HYDROFIT_CASE_CONFIG_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydrofit/hydro_database.h"
#include "hydrofit/signal.h"
#include "hydrofit/waves.h"

namespace hydrofit {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// environment:
struct EnvironmentConfig {
  double water_depth = 0.0;        ///< water_depth [m], required, > 0
  double water_density = 1025.0;   ///< water_density [kg/m^3]
  double gravity = 9.80665;        ///< gravity [m/s^2]
};

/// platform:  Positions in the platform's own coordinates at rest, which
/// coincide with g at rest (origin on the SWL above the CG... in general the
/// platform's reference point on the SWL).
struct PlatformConfig {
  std::string name;                 ///< name (optional)
  double mass = 0.0;                ///< mass [kg], required, > 0
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();  ///< cog [m], required
  /// Exactly one of radii_of_gyration (3 values, about the CG, body axes)
  /// or inertia (3x3 about the CG) is required.
  std::optional<Eigen::Vector3d> radii_of_gyration;  ///< [m]
  std::optional<Eigen::Matrix3d> inertia;            ///< [kg m^2]
  /// restrained: [surge, sway, heave, roll, pitch, yaw] (any subset), all or
  /// none (default): degrees of freedom held at their initial value, as by a
  /// rig (a 2-D flume model free in sway, heave and roll only; all: a fixed
  /// model). Translations are held in g, rotations as Euler angles. The force
  /// the restraint exerts is the load kind "restraint". Order surge..yaw.
  std::array<bool, 6> restrained = {false, false, false, false, false, false};
};

enum class SectionType { kCircular, kRectangular };

/// members: [ ... ]   One slender member between two end points.
struct MemberConfig {
  std::string name;                       ///< name, required, unique
  std::string group = "default";          ///< group
  Eigen::Vector3d end_a = Eigen::Vector3d::Zero();  ///< end_a [m] (platform coords)
  Eigen::Vector3d end_b = Eigen::Vector3d::Zero();  ///< end_b [m]
  SectionType section = SectionType::kCircular;     ///< section: circular|rectangular
  double diameter = 0.0;   ///< diameter [m] (circular), > 0
  double width = 0.0;      ///< width [m] (rectangular) along the section's y axis
  double height = 0.0;     ///< height [m] (rectangular) along the section's z axis
  /// up: a vector [-] fixing the rectangular section's z axis (its component
  /// normal to the member axis); default global z, or global x for a vertical
  /// member.
  std::optional<Eigen::Vector3d> up;
  /// cd / ca: one number, or [y, z] per section direction (rectangular).
  /// Drag on direction y uses the reference width `height` (the dimension
  /// facing a flow along y), direction z uses `width`; circular uses the
  /// diameter for both. Added mass uses the section area as reference.
  std::array<double, 2> cd = {1.0, 1.0};  ///< cd [-], >= 0
  std::array<double, 2> ca = {1.0, 1.0};  ///< ca [-], >= 0
  /// Axial (end) coefficients at each submerged end that carries end loads:
  /// added mass rho end_ca (2/3) pi r^3 (r = sqrt(area/pi)) and drag
  /// 0.5 rho end_cd area |u_ax| u_ax. Default 0, as HydroDyn's defaults.
  double end_ca = 0.0;  ///< end_ca [-]
  double end_cd = 0.0;  ///< end_cd [-]
  /// end_loads: [a, b]: whether each end face carries pressure (and axial
  /// coefficients) when submerged. Default true for both: buoyancy is then
  /// exact for a closed member.
  std::array<bool, 2> end_loads = {true, true};
  /// mac_camy_fuchs: the inertia of a large vertical circular member by
  /// MacCamy and Fuchs' diffraction theory (the horizontal wave
  /// acceleration its Froude-Krylov and added-mass terms take, per
  /// component, times MacCamyFuchsFactor(k D / 2)); Morison method only.
  /// Default false (HydroDyn's MCF option).
  bool mac_camy_fuchs = false;
  /// Discretisation: elements (count) or element_length [m] (the count is
  /// then ceil(length / element_length)). Default element_length 1.0 m.
  int elements = 0;              ///< elements; 0 means use element_length
  double element_length = 1.0;   ///< element_length [m]
  int line = 0;                  ///< line in the case file (for messages)
};

/// tendons: [ ... ]  A tension-leg tendon (straight elastic bar).
struct TendonConfig {
  std::string name;                                     ///< name, required
  Eigen::Vector3d fairlead = Eigen::Vector3d::Zero();   ///< fairlead [m] (platform coords at rest)
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();     ///< anchor [m] (g)
  /// pretension [N] at rest, or "auto" (pretension_auto): all tendons marked
  /// auto share equally the vertical imbalance buoyancy - weight at rest.
  double pretension = 0.0;
  bool pretension_auto = false;
  /// Exactly one of stiffness (EA/L [N/m]) or ea (EA [N]).
  std::optional<double> stiffness;  ///< stiffness [N/m]
  std::optional<double> ea;         ///< ea [N]
  int line = 0;
};

/// One component given explicitly (waves.components).
struct WaveComponentConfig {
  double height = 0.0;     ///< height [m] (crest to trough, 2 a), >= 0
  double period = 0.0;     ///< period [s], > 0
  double phase_rad = 0.0;  ///< phase_deg [deg]
  std::optional<double> heading_rad;  ///< heading_deg [deg]; default the sea's
};

enum class WaveType {
  kNone,
  kRegular,
  kBichromatic,
  kComponents,
  kIrregular,
  kMeasured,
};
std::string WaveTypeName(WaveType t);          ///< "none", "regular", ...
bool ParseWaveType(const std::string& name, WaveType* t);

/// waves:
struct WavesConfig {
  WaveType type = WaveType::kNone;              ///< type
  double heading_rad = 0.0;                     ///< heading_deg [deg]
  Stretching stretching = Stretching::kWheeler; ///< stretching
  // regular:
  double height = 0.0;     ///< height [m]
  double period = 0.0;     ///< period [s]
  double phase_rad = 0.0;  ///< phase_deg [deg]
  // bichromatic (exactly 2) / components (>= 1):
  std::vector<WaveComponentConfig> components;  ///< components
  // irregular:
  SpectrumType spectrum = SpectrumType::kBretschneider;  ///< spectrum
  double hs = 0.0;          ///< hs [m]
  double tp = 0.0;          ///< tp [s] (not for pierson_moskowitz)
  double gamma = 3.3;       ///< gamma [-] (jonswap)
  int n_components = 200;   ///< n_components
  double omega_min = 0.0;   ///< omega_min [rad/s]; 0: 0.5 omega_p
  double omega_max = 0.0;   ///< omega_max [rad/s]; 0: 4.0 omega_p
  std::uint64_t seed = 1;   ///< seed
  // measured (an elevation record at a probe; omega_max as above, 0:
  // automatic, see MeasuredElevationOptions):
  std::string record;               ///< record: the record file (stored absolute)
  std::string column;               ///< column: the elevation column's name
  std::string time_column = "time"; ///< time_column
  Eigen::Vector2d probe = Eigen::Vector2d::Zero();  ///< probe [m] (x, y) in g
  /// window [s]: [t0, t1] of the record's time; t = 0 of the simulation is
  /// the first sample at or after t0. Default: the whole record.
  std::optional<std::array<double, 2>> window;
  double taper_fraction = 0.05;     ///< taper_fraction [-], in [0, 0.5)
  /// check_column / check_probe [m]: a second probe's column, compared with
  /// the sea propagated to its position (reported, not used).
  std::string check_column;
  Eigen::Vector2d check_probe = Eigen::Vector2d::Zero();
  /// scale, offset, lowpass_hz: the channel map of column and check_column
  /// (signal.h, ChannelMap): elevation = scale (lowpass(x) - offset); an
  /// offset {calm: [t0, t1]} is the mean of each column over that window.
  signal::ChannelMap map;
  int line = 0;  ///< line of the waves key (for messages)
};

enum class CurrentProfile { kUniform, kPowerLaw };

/// current:
struct CurrentConfig {
  double speed = 0.0;          ///< speed [m/s] (at the SWL), >= 0
  double direction_rad = 0.0;  ///< direction_deg [deg], direction the current flows to
  CurrentProfile profile = CurrentProfile::kUniform;  ///< profile: uniform|power_law
  /// exponent [-] of U(z) = speed ((z + h) / h)^exponent (power_law); above
  /// the SWL the current is the surface value.
  double exponent = 1.0 / 7.0;
};

/// Additional linear restoring and damping about the CG. The stiffness acts on
/// the displacement (surge, sway, heave [m] of the CG; roll, pitch, yaw
/// Euler angles [rad]); the damping on the velocity (of the CG [m/s]; the
/// angular velocity in g [rad/s]); both give a force [N] and a moment about
/// the CG [N m] in g.
struct RestoringConfig {
  Matrix6d stiffness = Matrix6d::Zero();          ///< stiffness_matrix
  Matrix6d linear_damping = Matrix6d::Zero();     ///< linear_damping
  Matrix6d quadratic_damping = Matrix6d::Zero();  ///< quadratic_damping
  Vector6d constant_force = Vector6d::Zero();     ///< constant_force [N, N m] in g
};

/// simulation:
/// simulation.kinematics.
enum class KinematicsMethod { kAuto, kPrecomputed, kDirect };
/// Components from which `auto` precomputes: below, the direct sum costs
/// less than the lattice's 64-sample interpolation and is exact.
inline constexpr int kPrecomputeFromComponents = 12;
inline std::string KinematicsMethodName(KinematicsMethod k) {
  return k == KinematicsMethod::kDirect
             ? "direct"
             : k == KinematicsMethod::kAuto ? "auto" : "precomputed";
}
inline bool ParseKinematicsMethod(const std::string& name,
                                  KinematicsMethod* k) {
  if (name == "auto") {
    *k = KinematicsMethod::kAuto;
  } else if (name == "precomputed") {
    *k = KinematicsMethod::kPrecomputed;
  } else if (name == "direct") {
    *k = KinematicsMethod::kDirect;
  } else {
    return false;
  }
  return true;
}

struct SimulationConfig {
  double duration = 0.0;     ///< duration [s], required, > 0
  double time_step = 0.0;    ///< time_step [s], required, > 0
  double output_step = 0.0;  ///< output_step [s]; 0: every time step
  double ramp_time = 0.0;    ///< ramp_time [s]: half-cosine start of waves and current
  /// initial_displacement: {surge, sway, heave [m], roll_deg, pitch_deg,
  /// yaw_deg}, stored as [m, m, m, rad, rad, rad].
  Vector6d initial_displacement = Vector6d::Zero();
  /// initial_velocity: {surge, sway, heave [m/s], roll_deg, pitch_deg,
  /// yaw_deg [deg/s]} (Euler-angle rates), stored in SI/rad.
  Vector6d initial_velocity = Vector6d::Zero();
  /// probes: [[x, y], ...] [m]: extra wave-elevation output points.
  std::vector<Eigen::Vector2d> probes;
  /// Divergence limits: |translation| > max_translation [m] (default: water
  /// depth), |roll|, |pitch| > max_angle_deg (default 80 deg).
  double max_translation = 0.0;
  double max_angle_rad = 80.0 * 3.14159265358979323846 / 180.0;
  /// kinematics: how the wave kinematics are evaluated, precomputed (the
  /// sea tabulated once and interpolated, waves.h PrecomputedWaveField),
  /// direct (every component summed at every point, the reference), or
  /// auto: precomputed from kPrecomputeFromComponents components, else
  /// direct.
  KinematicsMethod kinematics = KinematicsMethod::kAuto;
  /// kinematics_resolution [rad]: the precomputed lattice's steps times the
  /// sea's highest frequency and wave number (dt omega_max, dx k_max); 0:
  /// automatic (AutomaticResolution, waves.h).
  double kinematics_resolution = 0.0;
};

/// method: morison (THEORY.md sect. 4) or potential (sect. 5).
enum class Method { kMorison, kPotential };

/// How radiation forces are resolved (the paper's methods (1) and (2)).
enum class RadiationFormulation {
  kSmallRotations,  ///< small_rotations: velocities and forces in g (method 1)
  kBodyFrame,       ///< body_frame: resolved in b, rotated with R (method 2)
};

/// How the radiation memory integral is evaluated (potential.memory).
/// Where the potential method evaluates the diffraction force.
enum class DiffractionPosition {
  /// instantaneous: at the body's horizontal position (each component's
  /// phase moved by k . dx), where the members' Froude-Krylov is (default).
  kInstantaneous,
  /// mean: at the rest position (as before 2026-12-21; HydroDyn's
  /// ExctnDisp 0 for its whole excitation).
  kMean,
};

enum class RadiationMemory {
  /// convolution: the trapezoidal rule over the velocity history (default).
  kConvolution,
  /// state_space: a recursive filter identified from the tapered kernel
  /// (same discretisation; tau_max then cannot be fitted).
  kStateSpace,
};

/// Which excitation of the database the diffraction force uses.
enum class ExcitationSource {
  kAuto,          ///< auto: .3sc if the database has it, else total_minus_fk
  kScattering,    ///< scattering: the database's .3sc
  kTotalMinusFk,  ///< total_minus_fk: .3 minus the members' linear FK
  /// total: the database's .3 as it is (FK + scattering); only with
  /// potential.hydrostatics database, where the members' pressure is off.
  kTotal,
};

/// Where the potential method's hydrostatics and Froude-Krylov pressure come
/// from (potential.hydrostatics).
enum class HydrostaticsSource {
  /// members: the members' pressure integrated over the instantaneous wetted
  /// surface (nonlinear buoyancy and Froude-Krylov; default).
  kMembers,
  /// database: the members' buoyancy at rest plus the linear restoring
  /// -C xi of the database's .hst about the reference point, and the
  /// database's total excitation (.3) in place of members' FK + scattering
  /// (WEC-Sim's and HydroDyn's linear hydrostatics).
  kDatabase,
};

/// What the excitation of potential.constant is.
enum class ConstantExcitationKind {
  kTotal,       ///< total: the whole first-order excitation (FK + scattering)
  kScattering,  ///< scattering: the scattering (diffraction) part only
};
/// The case file's names of ConstantExcitationKind ("total", "scattering").
inline std::string ConstantExcitationKindName(ConstantExcitationKind k) {
  return k == ConstantExcitationKind::kScattering ? "scattering" : "total";
}
inline bool ParseConstantExcitationKind(const std::string& name,
                                        ConstantExcitationKind* k) {
  if (name == "total") {
    *k = ConstantExcitationKind::kTotal;
  } else if (name == "scattering") {
    *k = ConstantExcitationKind::kScattering;
  } else {
    return false;
  }
  return true;
}

/// potential.constant:  constant (one-frequency) hydrodynamic coefficients
/// instead of a database, for regular-wave tests where no BEM exists. All
/// about potential.reference_point, BEM-style axes parallel to g.
struct ConstantCoefficientsConfig {
  /// Exactly one of frequency [rad/s] or period [s] > 0: where A, B and the
  /// excitation hold. Both kept as given (the other 0) so the resolved case
  /// reads back bit for bit.
  double frequency = 0.0;  ///< frequency [rad/s]
  double period = 0.0;     ///< period [s]
  /// heading_deg: the wave heading the excitation holds for; default (unset)
  /// the sea's waves.heading_deg. Every wave component must come from it.
  std::optional<double> heading_rad;
  /// added_mass [kg, kg m, kg m^2], damping [kg/s, kg m/s, kg m^2/s]: 6x6
  /// on (surge .. yaw) accelerations / velocities; required. Read as a list
  /// of 6 rows or as a symmetric map {heave: .., sway_roll: ..}.
  Matrix6d added_mass = Matrix6d::Zero();
  Matrix6d damping = Matrix6d::Zero();
  /// excitation: {DOF: {magnitude, phase_deg}}: per unit wave amplitude
  /// [N/m, N m/m], WAMIT's convention (F = a |X| cos(w t + phase) for the
  /// elevation a cos(w t) at the reference point: the force leads the
  /// elevation by the phase). Missing DOFs are 0; excitation_given: the key
  /// was there (it is required for a sea with waves).
  Vector6d excitation_magnitude = Vector6d::Zero();
  Vector6d excitation_phase_rad = Vector6d::Zero();
  bool excitation_given = false;
  /// excitation_kind: total (default; the members' linear Froude-Krylov
  /// force is subtracted) or scattering.
  ConstantExcitationKind excitation_kind = ConstantExcitationKind::kTotal;
  /// The angular frequency the coefficients hold at [rad/s].
  double Omega() const {
    return frequency > 0.0 ? frequency
                           : 2.0 * 3.14159265358979323846 / period;
  }
};

/// potential:  (method potential only)
struct PotentialConfig {
  /// database [path]: WAMIT-format files without extension (.1 .3 .hst,
  /// .3sc optional), a Capytaine .nc, a NEMOH run's folder (or its
  /// Nemoh.cal) or a BEMIO .h5, relative to the case file that names it;
  /// stored absolute (so a resolved case written elsewhere still finds it).
  /// Empty when `constant` is given (exactly one of the two).
  std::string database;
  /// database_format: auto (from the path, InferDatabaseFormat), wamit,
  /// capytaine, nemoh, bemio.
  DatabaseFormat database_format = DatabaseFormat::kAuto;
  /// The format the database is read in: database_format, or the path's.
  DatabaseFormat EffectiveDatabaseFormat() const {
    return database_format == DatabaseFormat::kAuto
               ? InferDatabaseFormat(database)
               : database_format;
  }
  /// constant: constant coefficients instead of a database; the keys that
  /// configure a database's kernel and excitation (frequency_column, ulen,
  /// tau_max, taper_fraction, kernel_extent, cutoff_factor, memory,
  /// state_space_tolerance, excitation, added_mass_infinite) are then not
  /// allowed and keep their defaults.
  std::optional<ConstantCoefficientsConfig> constant;
  /// reference_point [m]: the database's reference point in platform
  /// coordinates (the BEM frame is taken parallel to g).
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();
  bool frequency_is_period = true;  ///< frequency_column: period|omega
  double ulen = 1.0;                ///< ulen [m]: WAMIT's length scale
  double tau_max = 30.0;            ///< tau_max [s]: memory truncation
  /// taper_fraction [-]: the kernel is multiplied by a half-cosine taper from
  /// (1 - taper_fraction) tau_max to tau_max, where it reaches zero.
  double taper_fraction = 0.2;
  /// kernel_extent [s]: how far the kernel is computed (the largest tau_max a
  /// fit may reach); 0 means 2 tau_max.
  double kernel_extent = 0.0;
  /// cutoff_factor [-]: B is extended to zero at cutoff_factor x the last
  /// database frequency.
  double cutoff_factor = 1.5;
  RadiationFormulation radiation = RadiationFormulation::kSmallRotations;  ///< radiation
  /// memory: convolution (default) or state_space (the memory by a
  /// realization of the tapered kernel at tau_max; docs/physics.md).
  RadiationMemory memory = RadiationMemory::kConvolution;
  /// state_space_tolerance [-]: the realization's largest error per kernel
  /// entry, max over the lags of |L_ij - L_hat_ij| over
  /// sqrt(max|L_ii| max|L_jj|); > 0 and < 1.
  double state_space_tolerance = 1e-3;
  ExcitationSource excitation = ExcitationSource::kAuto;  ///< excitation
  /// hydrostatics: members (default) or database (HydrostaticsSource).
  HydrostaticsSource hydrostatics = HydrostaticsSource::kMembers;
  /// diffraction_position: instantaneous (default) or mean.
  DiffractionPosition diffraction_position =
      DiffractionPosition::kInstantaneous;
  /// added_mass_infinite: ogilvie (the paper's: A_inf from the kernel,
  /// averaged over frequency) or database (the database's limit row).
  bool use_database_added_mass_infinite = false;
  /// added_mass_scale [-]: 6 factors s_i on A_inf, A_ij -> sqrt(s_i s_j)
  /// A_ij (what a fit of the A_inf scale writes back); default all 1.
  Vector6d added_mass_scale = Vector6d::Ones();
  int line = 0;  ///< line of the potential: key
};

/// conventions:  Which of two modelling conventions the members' loads
/// follow: hydrofit's (the default, the more exact) or OpenFAST HydroDyn's,
/// so that a HydroDyn model can be reproduced. Either the word `hydrodyn`
/// (both below) or `hydrofit` (neither), or a map of the two keys.
struct ConventionsConfig {
  /// hydrostatics: free_surface (default: the hydrostatic pressure
  /// integrated with the Froude-Krylov pressure over the wetted surface up
  /// to the instantaneous free surface) or still_water (HydroDyn's HstMod 0:
  /// the displaced members' hydrostatics cut by the still-water plane z = 0,
  /// and the dynamic Froude-Krylov pressure on the strips up to the free
  /// surface, without the waterplane correction).
  bool still_water_hydrostatics = false;
  /// member_axes: displaced (default: drag, added mass, Froude-Krylov and
  /// end-face loads normal and along the members' displaced axes) or
  /// undisplaced (HydroDyn v5: along the axes at rest; positions and lever
  /// arms stay displaced).
  bool undisplaced_axes = false;
  int line = 0;  ///< line of the conventions key (for messages)
};

/// The whole case.
/// motion:  A prescribed motion (forced-oscillation tests): the degrees of
/// freedom named in `dofs` follow a record's columns instead of the
/// equations of motion; the rest move freely (or are restrained). The loads
/// by kind are then the hydrodynamic loads of that motion, and the
/// "restraint" kind is what the actuator exerts.
struct MotionConfig {
  std::string record;                ///< record: the file (stored absolute)
  std::string time_column = "time";  ///< time_column
  /// dofs: {surge: COLUMN, ..., yaw: COLUMN}: displacement of the CG from
  /// its rest position [m] (g) and Euler angles [rad] (a [deg] column is
  /// converted). Empty: no prescribed motion. Each entry may instead be a
  /// map {column, velocity, acceleration, scale, offset, lowpass_hz}.
  std::array<std::string, 6> dofs;
  /// velocity / acceleration: optional columns of the DOF's rate [m/s,
  /// rad/s] and acceleration [m/s^2, rad/s^2]. With neither, both come from
  /// the not-a-knot cubic spline through the displacements; with the
  /// velocity, from the cubic Hermite interpolant of (x, v) (or, with the
  /// acceleration too, the quintic Hermite of (x, v, a)); with the
  /// acceleration only, the spline's rates at the samples and the quintic
  /// Hermite. Either way value, rate and acceleration are those of one
  /// interpolant, so they are consistent (PrescribedSpline).
  std::array<std::string, 6> velocities;
  std::array<std::string, 6> accelerations;
  /// scale, offset, lowpass_hz per DOF: the channel map of its column
  /// (signal.h); velocity and acceleration columns get the scale and the
  /// low-pass, not the offset.
  std::array<signal::ChannelMap, 6> maps;
  int line = 0;  ///< line of the motion key (for messages)
  bool Any() const {
    for (const std::string& d : dofs) {
      if (!d.empty()) return true;
    }
    return false;
  }
};

struct CaseConfig {
  std::string source_file;   ///< the YAML file it came from (for messages)
  std::string name;          ///< name
  Method method = Method::kMorison;  ///< method: morison
  EnvironmentConfig environment;
  PlatformConfig platform;
  std::vector<MemberConfig> members;
  std::vector<TendonConfig> tendons;
  WavesConfig waves;
  CurrentConfig current;
  RestoringConfig restoring;   ///< key: restoring
  PotentialConfig potential;   ///< key: potential (method potential)
  SimulationConfig simulation;
  MotionConfig motion;         ///< key: motion (optional)
  ConventionsConfig conventions;  ///< key: conventions (optional)
};

}  // namespace hydrofit

#endif  // HYDROFIT_CASE_CONFIG_H_
