// The immutable description of a simulation: geometry, mass, tendons, sea and
// options, built once from a CaseConfig and validated. Everything here is
// double; what a fit may change lives in Parameters<T> (parameters.h).
//
// Frames (docs/conventions.md): g is the platform's input coordinate system,
// origin on the still-water level, z up; b is fixed in the body with its
// origin at the CG and axes parallel to g at rest. Member nodes, fairleads
// and section axes are stored in b, anchors in g.

#ifndef HYDROFIT_MODEL_H_
#define HYDROFIT_MODEL_H_

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydrofit/case_config.h"
#include "hydrofit/radiation.h"
#include "hydrofit/waves.h"

namespace hydrofit {

/// One slender member, discretised into equal elements.
struct MemberModel {
  std::string name;
  std::string group;
  int group_index = 0;                       ///< index into Model::groups
  Eigen::Vector3d p_a_b = Eigen::Vector3d::Zero();  ///< end A from the CG, b [m]
  Eigen::Vector3d p_b_b = Eigen::Vector3d::Zero();  ///< end B from the CG, b [m]
  Eigen::Vector3d axis_b = Eigen::Vector3d::UnitX();  ///< unit vector A -> B, b
  /// Section axes (unit, normal to the axis), b: e1 = local y, e2 = local z.
  Eigen::Vector3d e1_b = Eigen::Vector3d::UnitY();
  Eigen::Vector3d e2_b = Eigen::Vector3d::UnitZ();
  double length = 0.0;                        ///< [m]
  double area = 0.0;                          ///< section area [m^2]
  std::array<double, 2> drag_width = {0, 0};  ///< drag reference width along e1, e2 [m]
  /// The section: a circle of radius half_extent[0], or a rectangle of
  /// half-widths half_extent[0] along e1 and half_extent[1] along e2 [m]
  /// (for the exact cut at the waterplane).
  bool circular = true;
  std::array<double, 2> half_extent = {0, 0};
  double end_volume = 0.0;   ///< (2/3) pi r^3, r = sqrt(area / pi) [m^3]
  std::array<bool, 2> end_loads = {true, true};
  int n_elements = 1;
  int first_node = 0;        ///< index of node 0 (end A) in Model::nodes_b
  /// mac_camy_fuchs: the index into Model::mac_camy_fuchs_seas of the sea
  /// whose horizontal acceleration its elements take; -1 without.
  int mac_camy_fuchs_sea = -1;
};

/// The sea as a MacCamy-Fuchs member of one diameter sees it: the model's
/// sea with each component's horizontal acceleration times
/// MacCamyFuchsFactor(k_n D / 2), served like the model's (direct or
/// precomputed on the same lattice).
struct DiffractedSea {
  double diameter = 0.0;  ///< D [m]
  std::shared_ptr<const LinearWaveField> direct;
  std::shared_ptr<const WaveField> field;
};

/// One tension-leg tendon.
struct TendonModel {
  std::string name;
  Eigen::Vector3d fairlead_b = Eigen::Vector3d::Zero();  ///< from the CG, b [m]
  Eigen::Vector3d anchor_g = Eigen::Vector3d::Zero();    ///< g [m]
  double pretension = 0.0;   ///< T0 [N] at rest
  double stiffness = 0.0;    ///< EA / L0 [N/m]
  double rest_length = 0.0;  ///< L0 [m], fairlead to anchor at rest
};

/// Divergence limits checked after every step.
struct DivergenceLimits {
  double max_translation = 0.0;  ///< [m]
  double max_angle = 0.0;        ///< roll, pitch [rad]
  double max_speed = 100.0;      ///< [m/s]
  double max_angular_rate = 10.0;  ///< [rad/s]
};

/// Small-motion natural periods about the rest position in still water:
/// mass = rigid body + the members' added mass at rest; stiffness = minus the
/// derivative of the static loads (central differences of 1 mm / 1e-5 rad).
/// The potential-theory part of a model (method potential, THEORY.md sect. 5):
/// radiation kernel, infinite-frequency added mass and the diffraction force,
/// all about the CG, built once from the hydrodynamic database (or from the
/// constant coefficients of potential.constant: A in place of A_inf, a
/// constant damping B and no memory).
struct PotentialModel {
  bool enabled = false;
  RadiationFormulation radiation = RadiationFormulation::kSmallRotations;
  std::string database;  ///< base path of the database read ("": constant)
  /// its format: wamit, capytaine, nemoh, bemio ("constant" with constant)
  std::string database_format;
  /// potential.constant: the radiation force is -A a - B V with A in
  /// added_mass_infinite and B below (a delta kernel); the kernel is one zero
  /// sample, so there is no memory and tau_max is 0.
  bool constant_coefficients = false;
  double constant_omega = 0.0;  ///< where the constant ones hold [rad/s]
  /// Constant radiation damping about the CG on the radiation velocity V
  /// (g, or b with body_frame) [kg/s, kg m/s, kg m^2/s]; zero with a database.
  Matrix6d radiation_damping = Matrix6d::Zero();
  double tau_max = 30.0;       ///< the case's memory truncation [s]
  double taper_fraction = 0.2;
  /// Kernel L(m kernel_dt), m = 0..M, about the CG, g axes, sampled at half
  /// the time step (RK4's stages fall on that grid) [kg/s^2 ...].
  double kernel_dt = 0.0;
  std::vector<Matrix6d> kernel;
  /// The (row, column) entries of `kernel` not zero at every lag, row by
  /// row (a 2D section's sway, heave and roll: 5 of 36); a run with
  /// derivatives convolves only these (empty: all 36). KernelEntries below.
  std::vector<std::array<int, 2>> kernel_entries;
  /// potential.memory: convolution (the trapezoidal rule over the history
  /// with the taper at the parameter tau_max) or state_space (the recursive
  /// filter of `realization`).
  RadiationMemory memory = RadiationMemory::kConvolution;
  /// state_space: the realization of the tapered kernel w(m kernel_dt)
  /// kernel[m] at the case's tau_max, sampled at kernel_dt, and that tapered
  /// kernel's first three samples (m = 0, 1, 2: the trapezoid's node at
  /// tau = 0 and the stage's first interval use them as they are).
  KernelRealization realization;
  std::array<Matrix6d, 3> tapered_kernel_head{};
  /// A_inf used (potential.constant: its A), about the CG [kg, kg m, kg m^2].
  Matrix6d added_mass_infinite = Matrix6d::Zero();
  Matrix6d added_mass_infinite_ogilvie = Matrix6d::Zero();
  bool has_database_added_mass_infinite = false;
  Matrix6d added_mass_infinite_database = Matrix6d::Zero();
  /// Diffraction (scattering) force and moment about the CG in g, per unit of
  /// nothing: the force itself, ramped, at t = m kernel_dt [N, N m].
  std::vector<Vector6d> diffraction;
  /// potential.diffraction_position: instantaneous evaluates the force at
  /// the CG's horizontal displacement d from rest, per component
  /// f_n = Re{c_n e^{i(k_n (d_x cos b_n + d_y sin b_n) - w_n t + eps_n)}},
  /// ramped (then `diffraction` serves only the report); mean uses
  /// `diffraction`. c_n = a_n H_n [N, N m], stored as real and imaginary
  /// parts, 6 rows per component.
  bool diffraction_follows_body = false;
  std::vector<double> diffraction_kx, diffraction_ky, diffraction_omega,
      diffraction_phase;
  std::vector<Vector6d> diffraction_re, diffraction_im;
  /// What the diffraction force was made from, in words, and the share the
  /// subtracted members' linear FK had: max over frequency of |X_FK| over max
  /// over frequency of |X_total|, per mode, worst heading (0 when the
  /// scattering file was used).
  std::string excitation_used;
  Vector6d froude_krylov_share = Vector6d::Zero();
  std::vector<std::string> notes;  ///< kernel metadata, in words
  /// KernelDecayAtTauMax of the kernel at the case's tau_max (NaN where it
  /// does not apply: constant coefficients, a DOF without damping).
  Vector6d kernel_decay =
      Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// The database's highest frequency [rad/s] (0: constant coefficients).
  double database_omega_max = 0.0;
  /// CheckKernelPassivity of the kernel at the case's tau_max over
  /// [0, database_omega_max] (checked false with constant coefficients).
  KernelPassivity passivity;
  /// potential.hydrostatics database: the members' pressure loads are off;
  /// the "fk" load is then the members' load at rest plus -C xi about the
  /// reference point (xi: its displacement from rest and the Euler angles),
  /// moved to the CG, and `diffraction` holds the database's total
  /// excitation.
  bool linear_hydrostatics = false;
  /// The reference point less the CG at rest, in b (= g at rest) [m].
  Eigen::Vector3d reference_arm = Eigen::Vector3d::Zero();
  /// The members' hydrostatic load at rest in calm water, force and moment
  /// about the reference point [N, N m].
  Vector6d hydrostatic_rest_load = Vector6d::Zero();
  /// The members' hydrostatic stiffness at rest about the reference point,
  /// -d(load)/d(xi) by central differences [N/m, N, N m/rad].
  Matrix6d members_hydrostatic_stiffness = Matrix6d::Zero();
  /// The database's .hst C about the reference point, dimensional (zero
  /// without a .hst), and whether one was read.
  bool has_database_hydrostatics = false;
  Matrix6d database_hydrostatic_stiffness = Matrix6d::Zero();
};

struct NaturalPeriods {
  /// Per DOF, 2 pi sqrt(M_ii / K_ii) [s]; 0 where K_ii <= 0 (no restoring)
  /// and for restrained DOFs.
  Eigen::Matrix<double, 6, 1> uncoupled = Eigen::Matrix<double, 6, 1>::Zero();
  /// Coupled: 2 pi / sqrt(lambda) for the real positive eigenvalues of
  /// M^-1 K over the free (unrestrained) DOFs, longest first [s].
  std::vector<double> coupled;
  Matrix6d mass = Matrix6d::Zero();       ///< [kg, kg m, kg m^2]
  Matrix6d stiffness = Matrix6d::Zero();  ///< [N/m, N/rad, N m/rad]
  /// The potential method with a memory kernel: the same periods with the
  /// added mass at their own frequency, A(2 pi / T) of the kernel the run
  /// uses (tapered at tau_max), solved as fixed points (0 where there is
  /// no restoring or no fixed point was found), the coupled ones in the
  /// order of `coupled`'s modes (each followed by its shape, so the list
  /// need not be sorted). `uncoupled` and `coupled` above use A_inf.
  bool frequency_dependent = false;
  Eigen::Matrix<double, 6, 1> uncoupled_frequency_dependent =
      Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<double> coupled_frequency_dependent;
};

/// The potential method's added mass about the CG at frequency omega > 0
/// from its A_inf and the kernel as the run uses it (tapered at tau_max):
/// A(w) = A_inf - (1/w) int_0^tau_max w(tau) L(tau) sin(w tau) dtau, by the
/// trapezoidal rule on the kernel's samples [kg, kg m, kg m^2].
struct PotentialModel;
Matrix6d PotentialAddedMass(const PotentialModel& potential, double omega);

/// A prescribed degree of freedom's history through samples (t_i, x_i), with
/// its first and second derivatives, all of one interpolant: the cubic
/// spline (not-a-knot) through x; or, with rates v_i given, the cubic
/// Hermite interpolant of (x, v), with accelerations a_i too the quintic
/// Hermite of (x, v, a) (each piece matches x, v, a at both its knots).
struct PrescribedSpline {
  std::vector<double> t;   ///< knots [s], increasing
  std::vector<double> x;   ///< values [m or rad]
  std::vector<double> m;   ///< second derivatives at the knots (the spline)
  std::vector<double> v;   ///< given rates at the knots (Hermite), or empty
  std::vector<double> a;   ///< given accelerations (quintic), or empty
  /// Builds the spline (at least 4 samples, increasing times).
  void Fit(std::vector<double> times, std::vector<double> values);
  /// Builds the Hermite interpolant: rates given (one per sample), and
  /// accelerations given or empty. With accelerations but no rates, pass the
  /// spline's rates (Fit, then RatesAtKnots).
  void FitHermite(std::vector<double> times, std::vector<double> values,
                  std::vector<double> rates, std::vector<double> accels);
  /// The rates of the current interpolant at its knots.
  std::vector<double> RatesAtKnots() const;
  /// Value, rate and acceleration at `time` (inside [t.front(), t.back()]).
  void Evaluate(double time, double* value, double* rate, double* accel) const;
};

struct Model {
  CaseConfig config;                ///< the case as read (defaults filled)
  SeaProperties sea;
  /// The sea the core evaluates: linear_waves itself (simulation.kinematics
  /// direct, or calm water), or a PrecomputedWaveField of it.
  std::shared_ptr<const WaveField> waves;
  /// The sea's components, summed directly (the reference path).
  std::shared_ptr<const LinearWaveField> linear_waves;
  bool irregular_sea = false;
  IrregularSeaInfo irregular_info;  ///< valid when irregular_sea
  /// waves type measured: the decomposition's metadata; the record's time of
  /// the simulation's t = 0 [s]; the RMS error at waves.check_probe relative
  /// to that record's RMS (-1 without a check probe).
  bool measured_sea = false;
  MeasuredElevationInfo measured_info;
  double measured_time_origin = 0.0;
  double measured_check_rms_error = -1.0;
  /// Time left out of the check at each end [s] (beyond the taper): 1.2 x the
  /// probes' distance over the group velocity at MeasuredElevationInfo's
  /// omega_99.
  double measured_check_excluded = 0.0;

  CurrentProfile current_profile = CurrentProfile::kUniform;
  double current_exponent = 1.0 / 7.0;

  double mass = 0.0;                                       ///< [kg]
  Eigen::Matrix3d inertia_b = Eigen::Matrix3d::Zero();     ///< about the CG, b [kg m^2]
  Eigen::Vector3d cog_g = Eigen::Vector3d::Zero();         ///< CG at rest, g [m]
  /// Degrees of freedom held at their initial value (surge..yaw; rotations as
  /// Euler angles), from platform.restrained; none by default.
  std::array<bool, 6> restrained = {false, false, false, false, false, false};
  /// The subset of `restrained` that follows motion.dofs (forced motion):
  /// displacement of the CG from cog_g [m] in g, Euler angles [rad], against
  /// time [s] (the record's time = the simulation's).
  std::array<bool, 6> prescribed = {false, false, false, false, false, false};
  std::array<PrescribedSpline, 6> motion;
  bool AnyRestrained() const {
    for (bool r : restrained) {
      if (r) return true;
    }
    return false;
  }

  std::vector<std::string> groups;  ///< member groups, in order of appearance
  std::vector<MemberModel> members;
  /// One per distinct diameter of the mac_camy_fuchs members.
  std::vector<DiffractedSea> mac_camy_fuchs_seas;
  /// conventions.member_axes undisplaced: the members' axes at rest for
  /// the projections of drag, added mass, Froude-Krylov and end loads.
  bool undisplaced_axes = false;
  /// conventions.hydrostatics still_water: a calm copy of this model with
  /// hydrofit's own conventions (no potential part), whose "fk" load at the
  /// body's position is the displaced members' hydrostatics cut by z = 0;
  /// this model then keeps only the dynamic pressure. Null otherwise.
  std::shared_ptr<const Model> still_water;
  std::vector<Eigen::Vector3d> nodes_b;  ///< all element nodes, b [m]
  std::vector<TendonModel> tendons;
  bool pretension_auto = false;

  Matrix6d stiffness = Matrix6d::Zero();       ///< [N/m, N m/rad ...]
  Vector6d constant_force = Vector6d::Zero();  ///< [N, N m], g

  double time_step = 0.0;   ///< [s]
  double duration = 0.0;    ///< [s]
  int n_steps = 0;
  int output_every = 1;     ///< output every n-th step
  double ramp_time = 0.0;   ///< [s]
  std::vector<Eigen::Vector2d> probes;
  DivergenceLimits limits;

  /// Smoothing speed in |u| = sqrt(u.u + eps^2) of the drag term [m/s]: keeps
  /// derivatives finite at zero relative velocity; its effect on the force is
  /// below eps^2 / (2|u|) relative.
  double drag_smoothing = 1e-6;

  PotentialModel potential;

  /// Linearised natural periods at rest, computed by BuildModel.
  NaturalPeriods natural_periods;
  /// Warnings found while building (also written to summary.json).
  std::vector<std::string> warnings;
};

/// The (row, column) entries, row by row, of a sampled kernel that are not
/// zero at some lag (PotentialModel::kernel_entries).
std::vector<std::array<int, 2>> KernelEntries(
    const std::vector<Matrix6d>& kernel);

/// Builds and validates the model. Throws InputError (naming the case file
/// and key path) for inconsistencies that need the physics: a member entirely
/// above water, a time step too large for the shortest wave period, tendons
/// that cannot be pretensioned (buoyancy below weight), etc.
Model BuildModel(const CaseConfig& config);

/// The fast sea of a model: model.linear_waves tabulated over the box its
/// nodes can reach within the divergence limits, to the end of the run, at
/// simulation.kinematics_resolution (BuildModel calls it for
/// simulation.kinematics precomputed).
std::shared_ptr<const PrecomputedWaveField> MakePrecomputedSea(
    const Model& model);

/// A copy of the model in calm water: no waves, no current, no diffraction.
Model CalmWaterCopy(const Model& model);

/// Builds model->potential from the case's potential section (called by
/// BuildModel after the members; throws InputError for database problems).
void BuildPotentialModel(Model* model);

/// Half-cosine taper of the radiation kernel: 1 up to (1 - f) tau_max, then
/// 0.5 (1 + cos(pi (tau - (1 - f) tau_max) / (f tau_max))) down to 0 at
/// tau_max, 0 beyond. Smooth in tau_max, so tau_max can be fitted.
double KernelTaper(double tau, double tau_max, double taper_fraction);

/// How far each diagonal kernel entry has decayed by tau_max: per DOF i, the
/// largest |L_ii| over the taper's window [(1 - f) tau_max, tau_max] over
/// L_ii(0) (the kernel sampled at dt, lag m at m dt). What the truncation
/// cuts off: a few per cent means a kernel still ringing there, whose
/// truncation can make the memory active. NaN where L_ii(0) is 0 (no
/// damping in that DOF) or tau_max is past the kernel's extent.
Vector6d KernelDecayAtTauMax(const std::vector<Matrix6d>& kernel, double dt,
                             double tau_max, double taper_fraction);

/// A note for each DOF whose KernelDecayAtTauMax exceeds `share` (empty when
/// none does), naming the DOF, the share, the window and what to do.
std::vector<std::string> KernelDecayNotes(const Vector6d& decay,
                                          double tau_max,
                                          double taper_fraction,
                                          double share = 0.02);

/// Small-motion natural periods about the rest position in still water.
NaturalPeriods ComputeNaturalPeriods(const Model& model);

/// Static force and moment about the CG in still water at the rest position
/// (g) [N, N m], with the tendons' pretension: zero for a body in equilibrium.
Vector6d StaticImbalance(const Model& model);

}  // namespace hydrofit

#endif  // HYDROFIT_MODEL_H_
