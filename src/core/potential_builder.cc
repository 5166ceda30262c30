// BuildPotentialModel: the potential-theory part of a model (THEORY.md
// sect. 5) from the case's hydrodynamic database: radiation kernel and
// infinite-frequency added mass about the CG, and the diffraction force
// precomputed on the half-step time grid (the sea is data). With
// potential.constant the "database" is one frequency and one heading made
// from the case's constant coefficients: A replaces A_inf, B is a constant
// damping (no kernel), and the excitation goes through the same transfer to
// the CG, Froude-Krylov subtraction and diffraction sum as a database's.

#include <algorithm>
#include <cmath>
#include <limits>
#include <complex>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "hydrofit/radiation.h"
#include "util/format.h"

namespace hydrofit {

namespace {

const char* const kDofNames[6] = {"surge", "sway", "heave",
                                  "roll",  "pitch", "yaw"};

constexpr double kPi = 3.14159265358979323846;
using Complex = std::complex<double>;

using util::Num;

// The line of the potential: key only for keys of that section (it may
// also come from a base file, so other keys get no line).
[[noreturn]] void Fail(const CaseConfig& c, const std::string& key,
                       const std::string& message) {
  std::string where = c.source_file.empty() ? "<case>" : c.source_file;
  if (c.potential.line > 0 && key.rfind("potential.", 0) == 0) {
    where += ":" + std::to_string(c.potential.line);
  }
  throw InputError(where + ": " + key + ": " + message);
}

// The members' linear Froude-Krylov force (dynamic part, at rest, linear
// kinematics up to the SWL) per unit wave amplitude, as a complex amplitude
// H with F(t) = Re{H e^{i(-w t)}} for a wave of phase 0 at g's origin.
Vector6cd MembersFroudeKrylov(const Model& model, double omega,
                              double heading) {
  Model one = model;
  one.potential = PotentialModel();
  one.config.current.speed = 0.0;
  WaveComponent wc;
  wc.amplitude = 1.0;
  wc.omega = omega;
  wc.k = WaveNumber(omega, model.sea.depth, model.sea.gravity);
  wc.heading = heading;
  Vector6d f[3];
  // phase 0, phase -pi/2 (F = Re H, Im H), and calm water (the hydrostatics)
  const double phases[3] = {0.0, -0.5 * kPi, 0.0};
  for (int i = 0; i < 3; ++i) {
    std::vector<WaveComponent> comps;
    if (i < 2) {
      wc.phase = phases[i];
      comps.push_back(wc);
    }
    one.linear_waves = std::make_shared<LinearWaveField>(
        comps, model.sea, Stretching::kNone, 0.0);
    one.waves = one.linear_waves;
    Parameters<double> p = Parameters<double>::FromModel(one);
    p.current_speed = 0.0;
    p.initial_displacement.setZero();
    p.initial_velocity.setZero();
    Dynamics<double> dyn(one, p);
    Details<double> d;
    Matrix6<double> a;
    dyn.ComputeLoads(0.0, dyn.InitialState(), &d, &a);
    f[i] = d.loads[kFroudeKrylov];
  }
  Vector6cd h;
  for (int j = 0; j < 6; ++j) h(j) = Complex(f[0](j) - f[2](j), f[1](j) - f[2](j));
  return h;
}

// The members' hydrostatic pressure load in calm water with the reference
// point (at `arm` from the CG in b) moved by xi (translation [m], Euler
// angles [rad]) from rest: force and moment about the reference point.
// Returns the load at rest and, by central differences, the stiffness
// -d(load)/d(xi) there.
void MembersHydrostatics(const Model& model, const Eigen::Vector3d& arm,
                         Vector6d* rest_load, Matrix6d* stiffness) {
  Model calm = CalmWaterCopy(model);
  calm.potential = PotentialModel();
  Parameters<double> p = Parameters<double>::FromModel(calm);
  p.current_speed = 0.0;
  Dynamics<double> dyn(calm, p);
  auto load_at = [&](const Vector6d& xi) {
    State<double> y = State<double>::Zero();
    const Eigen::Vector3d angles = xi.tail<3>();
    const Eigen::Matrix3d rot = RotationMatrix<double>(angles);
    y.segment<3>(kPos) = model.cog_g + arm + xi.head<3>() - rot * arm;
    y.segment<3>(kAngle) = angles;
    Details<double> d;
    Matrix6<double> a;
    dyn.ComputeLoads(0.0, y, &d, &a);
    const Vector6d& f = d.loads[kFroudeKrylov];
    Vector6d out;
    out.head<3>() = f.head<3>();
    out.tail<3>() = f.tail<3>() - (rot * arm).cross(f.head<3>());
    return out;
  };
  *rest_load = load_at(Vector6d::Zero());
  for (int j = 0; j < 6; ++j) {
    // the steps of ComputeNaturalPeriods: well inside the linear range of
    // a metre-sized body, far above round-off
    const double step = j < 3 ? 1e-3 : 1e-5;
    Vector6d plus = Vector6d::Zero(), minus = Vector6d::Zero();
    plus(j) = step;
    minus(j) = -step;
    stiffness->col(j) = -(load_at(plus) - load_at(minus)) / (2.0 * step);
  }
}

// Linear interpolation of per-frequency complex vectors; clamped outside.
Vector6cd InterpolateFrequency(const std::vector<double>& omega,
                               const std::vector<Vector6cd>& h, double w) {
  if (w <= omega.front()) return h.front();
  if (w >= omega.back()) return h.back();
  const size_t i =
      std::upper_bound(omega.begin(), omega.end(), w) - omega.begin() - 1;
  const double f = (w - omega[i]) / (omega[i + 1] - omega[i]);
  return (1.0 - f) * h[i] + f * h[i + 1];
}

// Degrees of an angle, for messages.
double Deg(double rad) { return rad * 180.0 / kPi; }

// potential.constant as a database of one frequency and one heading, in the
// reader's layout: about the reference point, WAMIT's excitation convention
// (X = |X| e^{i phase}, F = Re{a X e^{i w t}}). With excitation_kind
// scattering the given excitation is also the .3sc part (the "total" then
// holds the same numbers and is not used).
HydroDatabase ConstantDatabase(const ConstantCoefficientsConfig& cc,
                               double heading) {
  HydroDatabase db;
  db.source = "potential.constant";
  db.format = "constant";
  db.omega = {cc.Omega()};
  db.added_mass = {cc.added_mass};
  db.damping = {cc.damping};
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      db.pair_present[i][j] =
          cc.added_mass(i, j) != 0.0 || cc.damping(i, j) != 0.0;
      if (db.pair_present[i][j]) db.mode_present[i] = db.mode_present[j] = true;
    }
  }
  db.headings = {heading};
  Vector6cd x;
  for (int j = 0; j < 6; ++j) {
    x(j) = std::polar(cc.excitation_magnitude(j), cc.excitation_phase_rad(j));
    db.excitation_modes[j] = cc.excitation_magnitude(j) != 0.0;
  }
  db.excitation = {{x}};
  if (cc.excitation_kind == ConstantExcitationKind::kScattering) {
    db.excitation_scattering = db.excitation;
  }
  return db;
}

// Physical checks of potential.constant about the CG: the body's mass plus
// A (with potential.added_mass_scale) must be positive definite, else the
// accelerations are undefined or the motion unstable; the symmetric part of
// B must not have a negative eigenvalue (it would feed energy into the
// motion). A or B that are not symmetric (a zero-speed BEM's are) get a
// warning.
void CheckConstantCoefficients(Model& m, const Matrix6d& a, const Matrix6d& b) {
  const CaseConfig& c = m.config;
  Matrix6d scaled = a;
  const Vector6d& s = c.potential.added_mass_scale;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) scaled(i, j) *= std::sqrt(s(i) * s(j));
  }
  Matrix6d mass = Matrix6d::Zero();
  mass.topLeftCorner<3, 3>() = m.mass * Eigen::Matrix3d::Identity();
  mass.bottomRightCorner<3, 3>() = m.inertia_b;
  auto weakest = [&](const Matrix6d& x, double* value) {
    Eigen::SelfAdjointEigenSolver<Matrix6d> eig(0.5 * (x + x.transpose()));
    *value = eig.eigenvalues()(0);
    const Vector6d v = eig.eigenvectors().col(0);
    int k = 0;
    v.cwiseAbs().maxCoeff(&k);
    return std::string(kDofNames[k]);
  };
  double lowest = 0.0;
  const std::string mode = weakest(mass + scaled, &lowest);
  if (!(lowest > 0.0)) {
    Fail(c, "potential.constant.added_mass",
         "the body's mass and inertia plus A (times added_mass_scale) is not "
         "positive definite about the CG: its lowest eigenvalue is " + Num(lowest) +
             " (mostly " + mode + "); expected an added mass that leaves the "
             "total mass positive in every direction");
  }
  const std::string damped = weakest(b, &lowest);
  const double largest = b.cwiseAbs().maxCoeff();
  if (lowest < -1e-9 * largest) {
    Fail(c, "potential.constant.damping",
         "B about the CG has a negative eigenvalue, " + Num(lowest) + " (mostly " + damped +
             "): such a damping feeds energy into the motion; expected a "
             "positive semidefinite matrix (the off-diagonal entries no "
             "larger than the diagonal ones allow)");
  }
  for (const auto& [x, name] : {std::pair<const Matrix6d&, const char*>(a, "added_mass"),
                                std::pair<const Matrix6d&, const char*>(b, "damping")}) {
    const double asym = (x - x.transpose()).cwiseAbs().maxCoeff();
    const double size = x.cwiseAbs().maxCoeff();
    if (size > 0.0 && asym > 1e-6 * size) {
      m.warnings.push_back(std::string("potential.constant.") + name +
                           " is not symmetric (largest difference " +
                           Num(asym) + ", " + Num(100.0 * asym / size) +
                           " % of its largest entry); a zero-speed BEM gives "
                           "symmetric matrices");
    }
  }
}

}  // namespace

double KernelTaper(double tau, double tau_max, double taper_fraction) {
  const double start = (1.0 - taper_fraction) * tau_max;
  if (tau <= start) return 1.0;
  if (tau >= tau_max) return 0.0;
  return 0.5 * (1.0 + std::cos(kPi * (tau - start) / (tau_max - start)));
}

Vector6d KernelDecayAtTauMax(const std::vector<Matrix6d>& kernel, double dt,
                             double tau_max, double taper_fraction) {
  Vector6d out = Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
  if (kernel.empty() || !(dt > 0.0) ||
      tau_max > (kernel.size() - 1) * dt * (1.0 + 1e-12)) {
    return out;
  }
  const double start = (1.0 - taper_fraction) * tau_max;
  for (int i = 0; i < 6; ++i) {
    const double l0 = std::abs(kernel[0](i, i));
    if (!(l0 > 0.0)) continue;
    double largest = 0.0;
    for (size_t s = 0; s < kernel.size(); ++s) {
      const double tau = s * dt;
      if (tau < start - 1e-12 * tau_max) continue;
      if (tau > tau_max * (1.0 + 1e-12)) break;
      largest = std::max(largest, std::abs(kernel[s](i, i)));
    }
    out(i) = largest / l0;
  }
  return out;
}

std::vector<std::string> KernelDecayNotes(const Vector6d& decay,
                                          double tau_max,
                                          double taper_fraction,
                                          double share) {
  std::vector<std::string> notes;
  for (int i = 0; i < 6; ++i) {
    if (!(decay(i) > share)) continue;
    notes.push_back(
        std::string("kernel not decayed by tau_max: ") + kDofNames[i] + " L" +
        std::to_string(i + 1) + std::to_string(i + 1) + " still reaches " +
        Num(std::round(1000.0 * decay(i)) / 10.0) + " % of L" +
        std::to_string(i + 1) + std::to_string(i + 1) + "(0) over [" +
        Num((1.0 - taper_fraction) * tau_max) + ", " + Num(tau_max) +
        "] s, where the taper cuts it; the truncated memory may be active " +
        "in that DOF (a free decay can grow); raise tau_max if the kernel's " +
        "extent allows");
  }
  return notes;
}

void BuildPotentialModel(Model* model) {
  Model& m = *model;
  const CaseConfig& c = m.config;
  if (c.method != Method::kPotential) return;
  const PotentialConfig& pc = c.potential;
  PotentialModel& pm = m.potential;
  pm = PotentialModel();
  pm.radiation = pc.radiation;
  pm.database = pc.database;
  pm.tau_max = pc.tau_max;
  pm.taper_fraction = pc.taper_fraction;
  const bool constant = pc.constant.has_value();
  // the heading the constant excitation holds for
  const double constant_heading =
      constant ? pc.constant->heading_rad.value_or(c.waves.heading_rad) : 0.0;

  WamitOptions options;
  options.rho = m.sea.density;
  options.g = m.sea.gravity;
  options.ulen = pc.ulen;
  options.frequency_column = pc.frequency_is_period
                                 ? WamitFrequencyColumn::kPeriod
                                 : WamitFrequencyColumn::kAngularFrequency;
  const bool linear_hydrostatics =
      pc.hydrostatics == HydrostaticsSource::kDatabase;
  if (linear_hydrostatics && constant) {
    Fail(c, "potential.hydrostatics",
         "'database' with potential.constant; expected a database (its .hst "
         "holds the restoring) or hydrostatics: members");
  }
  options.require_hydrostatics = false;
  // the excitation file is needed only for a sea with waves
  options.require_excitation = !m.linear_waves->components().empty();
  HydroDatabase db;
  if (constant) {
    db = ConstantDatabase(*pc.constant,
                          std::remainder(constant_heading, 2.0 * kPi));
  } else {
    try {
      db = ReadHydroDatabase(pc.database, pc.database_format, options);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + " (the database of " +
                       (c.source_file.empty() ? "<case>" : c.source_file) +
                       ", potential.database)");
    }
  }
  if (linear_hydrostatics && !db.has_hydrostatic) {
    Fail(c, "potential.hydrostatics",
         "'database' but " +
             (db.format == "wamit"
                  ? pc.database + ".hst does not exist; expected a WAMIT "
                                  ".hst file beside the database's .1"
                  : "the " + db.format + " database " + pc.database +
                        " has no hydrostatic stiffness; expected one in it") +
             " (or hydrostatics: members, the members' buoyancy)");
  }
  pm.database_format = db.format;
  if (!constant) {
    for (const std::string& n : db.notes) {
      pm.notes.push_back("database (" + db.format + "): " + n);
    }
    // the BEM run's depth against the case's: the coefficients hold for
    // the depth they were computed at
    const double h_bem = db.water_depth;
    const double h = c.environment.water_depth;
    if (!std::isnan(h_bem) && !db.omega.empty()) {
      // a deep-water run stands for the case's depth where the longest
      // database wave feels no bottom there (k h > 3: tanh within 0.5 %)
      const double k_min = db.omega.front() * db.omega.front() / db.g;
      const bool differ = std::isinf(h_bem) ? k_min * h < 3.0
                                            : std::abs(h_bem - h) > 0.01 * h;
      if (differ) {
        m.warnings.push_back(
            "potential.database " + pc.database + " was computed for a water "
            "depth of " + Num(h_bem) + " m, the case's is " + Num(h) +
            " m: its coefficients hold for its own depth (the sea's "
            "kinematics use the case's)");
      }
    }
  }
  // coefficients about the CG; the BEM frame is parallel to g
  const Eigen::Vector3d r_cg = m.cog_g - pc.reference_point;
  const HydroDatabase at_cg = TransferToPoint(db, r_cg);

  if (constant) {
    // -A a - B V: A in place of A_inf (so added_mass_scale acts on it), B a
    // delta kernel applied by the dynamics; the kernel is one zero sample
    // (no memory, tau_max 0)
    pm.constant_coefficients = true;
    pm.constant_omega = at_cg.omega[0];
    pm.tau_max = 0.0;
    pm.kernel_dt = 0.5 * m.time_step;
    pm.kernel.assign(1, Matrix6d::Zero());
    pm.added_mass_infinite = at_cg.added_mass[0];
    pm.radiation_damping = at_cg.damping[0];
    CheckConstantCoefficients(m, pm.added_mass_infinite, pm.radiation_damping);
    pm.notes.push_back(
        "constant coefficients (potential.constant) at " +
        Num(pm.constant_omega) + " rad/s (T = " +
        Num(2.0 * kPi / pm.constant_omega) + " s), heading " +
        Num(Deg(constant_heading)) +
        " deg: radiation -A a - B V about the CG, no memory; "
        "added_mass_infinite_used is A, moved to the CG");
  } else {
    // radiation kernel on the half-step grid
    KernelOptions ko;
    ko.dt = 0.5 * m.time_step;
    ko.tau_extent =
        pc.kernel_extent > 0.0 ? pc.kernel_extent : 2.0 * pc.tau_max;
    ko.cutoff_factor = pc.cutoff_factor;
    const RadiationKernel kernel = ComputeRadiationKernel(at_cg, ko);
    pm.kernel_dt = ko.dt;
    pm.kernel = kernel.kernel;
    pm.kernel_entries = KernelEntries(pm.kernel);
    pm.added_mass_infinite_ogilvie = kernel.added_mass_infinite;
    if (kernel.added_mass_infinite_database) {
      pm.has_database_added_mass_infinite = true;
      pm.added_mass_infinite_database = *kernel.added_mass_infinite_database;
    }
    if (pc.use_database_added_mass_infinite) {
      if (!pm.has_database_added_mass_infinite) {
        Fail(c, "potential.added_mass_infinite",
             "'database' but the database " + pc.database +
                 " has no infinite-frequency rows; expected ogilvie, or a "
                 "database with the limit (WAMIT period 0 rows)");
      }
      pm.added_mass_infinite = pm.added_mass_infinite_database;
    } else {
      pm.added_mass_infinite = pm.added_mass_infinite_ogilvie;
    }
    pm.notes.push_back("kernel: " + kernel.metadata.integration + "; " +
                       kernel.metadata.tail + "; " +
                       kernel.metadata.low_frequency);
    for (const std::string& w : kernel.metadata.warnings) {
      m.warnings.push_back("radiation kernel of " + pc.database + ": " + w);
    }
    pm.kernel_decay = KernelDecayAtTauMax(pm.kernel, pm.kernel_dt, pm.tau_max,
                                          pm.taper_fraction);
    for (const std::string& n :
         KernelDecayNotes(pm.kernel_decay, pm.tau_max, pm.taper_fraction)) {
      pm.notes.push_back(n);
    }
    // is the memory passive as the run truncates it?
    pm.database_omega_max =
        at_cg.omega.empty()
            ? 0.0
            : *std::max_element(at_cg.omega.begin(), at_cg.omega.end());
    pm.passivity = CheckKernelPassivity(pm.kernel, pm.kernel_dt, pm.tau_max,
                                        pm.taper_fraction,
                                        pm.database_omega_max);
    for (const std::string& w : KernelPassivityWarnings(pm.passivity)) {
      m.warnings.push_back(w);
    }
    pm.memory = pc.memory;
    if (pc.memory == RadiationMemory::kStateSpace) {
      // the kernel the convolution uses at the case's tau_max, tapered
      std::vector<Matrix6d> tapered(pm.kernel.size());
      for (size_t s = 0; s < pm.kernel.size(); ++s) {
        tapered[s] = KernelTaper(s * pm.kernel_dt, pm.tau_max,
                                 pm.taper_fraction) *
                     pm.kernel[s];
      }
      for (int s = 0; s < 3; ++s) {
        pm.tapered_kernel_head[s] = s < static_cast<int>(tapered.size())
                                        ? tapered[s]
                                        : Matrix6d::Zero();
      }
      RealizationOptions ro;
      ro.tolerance = pc.state_space_tolerance;
      pm.realization = RealizeKernel(tapered, pm.kernel_dt, ro);
      const KernelRealization& r = pm.realization;
      pm.notes.push_back(
          "memory: state space (potential.memory), " +
          std::to_string(r.entries.size()) + " kernel entries realised, "
          "total order " + std::to_string(r.total_order) +
          ", max relative error " + Num(r.max_error) + " (tolerance " +
          Num(r.tolerance) + "), Hankel " + std::to_string(r.hankel_rows) +
          " x " + std::to_string(r.hankel_cols) + " with column stride " +
          std::to_string(r.hankel_stride) + " over " +
          std::to_string(r.markov_count) + " lags; order (error) per entry:" +
          [&r] {
            std::string list;
            for (const RealizedEntry& e : r.entries) {
              list += " L" + std::to_string(e.row + 1) +
                      std::to_string(e.col + 1) + " " +
                      std::to_string(e.order) + " (" + Num(e.error) + ")";
            }
            return list;
          }());
      for (const std::string& w : r.warnings) {
        m.warnings.push_back("radiation memory of " + pc.database + ": " + w);
      }
    }
  }

  // hydrostatics: the members' at rest about the reference point, always
  // (reported beside the database's .hst); with hydrostatics: database the
  // run uses the members' rest load and the .hst's linear restoring
  pm.reference_arm = pc.reference_point - m.cog_g;
  MembersHydrostatics(m, pm.reference_arm, &pm.hydrostatic_rest_load,
                      &pm.members_hydrostatic_stiffness);
  pm.has_database_hydrostatics = db.has_hydrostatic;
  pm.database_hydrostatic_stiffness = db.hydrostatic;
  pm.linear_hydrostatics = linear_hydrostatics;
  if (db.has_hydrostatic) {
    // heave, roll and pitch as a note; a warning when the run uses the .hst
    // and it disagrees with the geometry whose buoyancy holds it at rest
    // what the database's stiffness is called: WAMIT's .hst file, or the
    // other formats' matrix in the named file or folder
    const std::string hst = db.format == "wamit"
                                ? pc.database + ".hst"
                                : "the hydrostatic stiffness of " + pc.database;
    std::string note = "hydrostatic stiffness at the reference point, " + hst +
                       " against the members':";
    std::string disagree;
    for (int i = 2; i < 5; ++i) {
      const double a = db.hydrostatic(i, i);
      const double b = pm.members_hydrostatic_stiffness(i, i);
      const double scale = std::max(std::abs(a), std::abs(b));
      const double diff = scale > 0.0 ? (a - b) / scale : 0.0;
      const std::string name = "C" + std::to_string(i + 1) +
                               std::to_string(i + 1);
      note += " " + name + " " + Num(a) + " and " + Num(b) + " (" +
              Num(std::round(1000.0 * diff) / 10.0) + " %)";
      if (std::abs(diff) > 0.05) {
        disagree += (disagree.empty() ? "" : ", ") + name + " " + Num(a) +
                    " against " + Num(b) + " (" +
                    Num(std::round(1000.0 * diff) / 10.0) + " %)";
      }
    }
    pm.notes.push_back(note);
    if (linear_hydrostatics && !disagree.empty()) {
      m.warnings.push_back(
          "potential.hydrostatics database: " + hst +
          " differs by more than 5 % from the members' hydrostatic "
          "stiffness at rest (" + disagree +
          "); the run takes its restoring from the database and its "
          "buoyancy at rest from the members, so check that both describe "
          "the same hull about the same reference point");
    }
  }

  // the sea's components
  const std::vector<WaveComponent>& components =
      m.linear_waves->components();

  // scattering transfer functions (our convention, phase at the database
  // reference point): H = conj(X_sc), or conj(X_total) - members' FK
  const size_t n_head = at_cg.headings.size();
  const size_t n_freq = at_cg.omega.size();
  if (!components.empty() && n_head == 0) {
    Fail(c, "potential.database",
         "the database " + pc.database +
             (db.format == "wamit" ? std::string(" has no excitation (.3) file")
                                   : " has no wave excitation") +
             "; expected one for a sea with waves");
  }
  if (constant && !components.empty() && !pc.constant->excitation_given) {
    Fail(c, "potential.constant.excitation",
         "missing, and the sea has " + std::to_string(components.size()) +
             " wave component(s); expected the excitation per unit wave "
             "amplitude by degree of freedom, e.g. {heave: {magnitude: "
             "2.4e5, phase_deg: 0}} [N/m, N m/m] ({} for none)");
  }
  bool use_scattering = false;
  if (linear_hydrostatics) {
    // the members' pressure is off: the excitation is the total (.3)
  } else if (constant) {
    use_scattering = pc.constant->excitation_kind ==
                     ConstantExcitationKind::kScattering;
  } else if (pc.excitation == ExcitationSource::kScattering) {
    if (!at_cg.excitation_scattering) {
      Fail(c, "potential.excitation",
           "'scattering' but " +
               (db.format == "wamit"
                    ? pc.database + ".3sc does not exist"
                    : "the " + db.format + " database " + pc.database +
                          " has no scattering (diffraction) force") +
               "; expected total_minus_fk or auto");
    }
    use_scattering = true;
  } else if (pc.excitation == ExcitationSource::kAuto) {
    use_scattering = at_cg.excitation_scattering.has_value();
  }
  std::vector<std::vector<Vector6cd>> h_sc(n_head,
                                           std::vector<Vector6cd>(n_freq));
  if (!components.empty()) {
    const Eigen::Vector2d xr = pc.reference_point.head<2>();
    std::vector<Vector6d> max_fk(n_head, Vector6d::Zero());
    std::vector<Vector6d> max_total(n_head, Vector6d::Zero());
    for (size_t ih = 0; ih < n_head; ++ih) {
      const double beta = at_cg.headings[ih];
      for (size_t f = 0; f < n_freq; ++f) {
        if (use_scattering) {
          h_sc[ih][f] = (*at_cg.excitation_scattering)[ih][f].conjugate();
          continue;
        }
        const Vector6cd total = at_cg.excitation[ih][f].conjugate();
        if (linear_hydrostatics) {
          h_sc[ih][f] = total;
          continue;
        }
        const double k = WaveNumber(at_cg.omega[f], m.sea.depth, m.sea.gravity);
        // members' FK with the phase moved from g's origin to the reference
        const Complex shift = std::exp(
            Complex(0.0, -k * (xr.x() * std::cos(beta) + xr.y() * std::sin(beta))));
        const Vector6cd fk =
            MembersFroudeKrylov(m, at_cg.omega[f], beta) * shift;
        h_sc[ih][f] = total - fk;
        for (int j = 0; j < 6; ++j) {
          max_fk[ih][j] = std::max(max_fk[ih][j], std::abs(fk(j)));
          max_total[ih][j] = std::max(max_total[ih][j], std::abs(total(j)));
        }
      }
    }
    // how large the subtracted part was: max over frequency of |FK| against
    // max over frequency of |total|, per mode, worst heading
    for (size_t ih = 0; ih < n_head && !use_scattering && !linear_hydrostatics;
         ++ih) {
      for (int j = 0; j < 6; ++j) {
        if (max_total[ih](j) > 0.0) {
          pm.froude_krylov_share(j) = std::max(
              pm.froude_krylov_share(j), max_fk[ih](j) / max_total[ih](j));
        }
      }
    }
    if (constant) {
      pm.excitation_used =
          use_scattering
              ? "scattering: potential.constant.excitation (excitation_kind "
                "scattering), the same for every wave component"
              : "total_minus_fk: potential.constant.excitation "
                "(excitation_kind total) minus the members' linear Froude-Krylov force at the "
                "mean position at " +
                    Num(pm.constant_omega) +
                    " rad/s; that scattering part is the same for every wave "
                    "component";
    } else {
      // WAMIT's files by name, the other formats' by what they hold
      const std::string total_name =
          db.format == "wamit" ? ".3" : db.format + " excitation";
      const std::string scattering_name =
          db.format == "wamit" ? ".3sc" : db.format + " diffraction force";
      pm.excitation_used =
          linear_hydrostatics
              ? "total: the database's total excitation (" + total_name +
                    "), as potential.hydrostatics is database (the members' "
                    "pressure is off)"
          : use_scattering
              ? "scattering: the database's " + scattering_name
              : "total_minus_fk: the database's total excitation (" +
                    total_name +
                    ") minus the members' linear Froude-Krylov force at the "
                    "mean position";
    }
  } else {
    pm.excitation_used = "none (calm water)";
  }

  // per component: H interpolated in frequency and heading, with the phase
  // moved back to g's origin
  std::vector<Vector6cd> h_comp(components.size());
  int outside = 0;
  for (size_t n = 0; n < components.size(); ++n) {
    const WaveComponent& wc = components[n];
    double beta = std::remainder(wc.heading, 2.0 * kPi);
    const double lo = at_cg.headings.front(), hi = at_cg.headings.back();
    for (double shift : {0.0, 2.0 * kPi, -2.0 * kPi}) {
      if (beta + shift >= lo - 1e-9 && beta + shift <= hi + 1e-9) {
        beta += shift;
        break;
      }
    }
    if (constant && (beta < lo - 1e-9 || beta > hi + 1e-9)) {
      const bool own = pc.constant->heading_rad.has_value();
      Fail(c, "waves.heading_deg",
           "a wave heading of " + Num(Deg(wc.heading)) +
               " deg differs from the heading the constant excitation holds "
               "for, " +
               Num(Deg(constant_heading)) + " deg (" +
               (own ? std::string("potential.constant.heading_deg")
                    : std::string("the sea's waves.heading_deg, as "
                                  "potential.constant.heading_deg is not "
                                  "given")) +
               "); expected every wave component from that heading (constant "
               "coefficients hold for one heading)");
    }
    if (beta < lo - 1e-9 || beta > hi + 1e-9) {
      Fail(c, "waves.heading_deg",
           "a wave heading of " + Num(wc.heading * 180.0 / kPi) +
               " deg is outside the database's headings [" +
               Num(lo * 180.0 / kPi) + ", " + Num(hi * 180.0 / kPi) +
               "] deg (" + pc.database +
               ".3); expected a heading within them (hydrofit does not "
               "assume a symmetry of the body)");
    }
    if (wc.omega < at_cg.omega.front() || wc.omega > at_cg.omega.back()) {
      ++outside;
    }
    size_t i0 = 0;
    double fh = 0.0;
    if (n_head > 1) {
      i0 = std::min<size_t>(
          std::upper_bound(at_cg.headings.begin(), at_cg.headings.end(), beta) -
              at_cg.headings.begin() - 1,
          n_head - 2);
      fh = (beta - at_cg.headings[i0]) /
           (at_cg.headings[i0 + 1] - at_cg.headings[i0]);
      fh = std::min(std::max(fh, 0.0), 1.0);
    }
    Vector6cd h = (1.0 - fh) * InterpolateFrequency(at_cg.omega, h_sc[i0], wc.omega);
    if (n_head > 1) {
      h += fh * InterpolateFrequency(at_cg.omega, h_sc[i0 + 1], wc.omega);
    }
    const Eigen::Vector2d xr = pc.reference_point.head<2>();
    h *= std::exp(Complex(0.0, wc.k * (xr.x() * std::cos(wc.heading) +
                                       xr.y() * std::sin(wc.heading))));
    h_comp[n] = h;
  }
  if (constant && !components.empty()) {
    // constant coefficients are right near their frequency only: warn when
    // more than kFarShare of the sea's variance lies farther than kBand
    // (relative) from it
    constexpr double kBand = 0.1, kFarShare = 0.1;
    double total = 0.0, far = 0.0;
    for (const WaveComponent& wc : components) {
      const double v = 0.5 * wc.amplitude * wc.amplitude;
      total += v;
      if (std::abs(wc.omega - pm.constant_omega) > kBand * pm.constant_omega) {
        far += v;
      }
    }
    if (total > 0.0 && far > kFarShare * total) {
      m.warnings.push_back(
          "potential.constant: " +
          Num(std::round(1000.0 * far / total) / 10.0) +
          " % of the sea's variance lies more than 10 % away from the "
          "coefficients' frequency " +
          Num(pm.constant_omega) + " rad/s (T = " +
          Num(2.0 * kPi / pm.constant_omega) +
          " s); constant added mass, damping and excitation hold near that "
          "frequency only (a database, potential.database, covers a band)");
    }
    outside = 0;  // one frequency: every component is "outside" it
  }
  if (outside > 0) {
    m.warnings.push_back(
        std::to_string(outside) + " of " + std::to_string(components.size()) +
        " wave components lie outside the database's frequency range [" +
        Num(at_cg.omega.front()) + ", " + Num(at_cg.omega.back()) +
        "] rad/s; their diffraction force uses the nearest database "
        "frequency");
  }

  // the diffraction force on the half-step grid, ramped like the waves
  if (!components.empty()) {
    const int n_samples = 2 * m.n_steps + 1;
    pm.diffraction.assign(n_samples, Vector6d::Zero());
    for (int s = 0; s < n_samples; ++s) {
      const double t = s * pm.kernel_dt;
      Vector6d f = Vector6d::Zero();
      for (size_t n = 0; n < components.size(); ++n) {
        const WaveComponent& wc = components[n];
        const Complex e = std::exp(Complex(0.0, -wc.omega * t + wc.phase));
        f += wc.amplitude * (h_comp[n] * e).real();
      }
      pm.diffraction[s] = RampFactor(t, m.ramp_time) * f;
    }
    // following the body: each component's complex amplitude, its phase
    // moved by k . d at the CG's displacement d (Dynamics)
    pm.diffraction_follows_body =
        pc.diffraction_position == DiffractionPosition::kInstantaneous;
    if (pm.diffraction_follows_body) {
      for (size_t n = 0; n < components.size(); ++n) {
        const WaveComponent& wc = components[n];
        const Vector6cd cn = wc.amplitude * h_comp[n];
        if (cn.cwiseAbs().maxCoeff() == 0.0) continue;
        pm.diffraction_kx.push_back(wc.k * std::cos(wc.heading));
        pm.diffraction_ky.push_back(wc.k * std::sin(wc.heading));
        pm.diffraction_omega.push_back(wc.omega);
        pm.diffraction_phase.push_back(wc.phase);
        pm.diffraction_re.push_back(cn.real());
        pm.diffraction_im.push_back(cn.imag());
      }
    }
  }
  pm.enabled = true;
}

std::vector<std::array<int, 2>> KernelEntries(
    const std::vector<Matrix6d>& kernel) {
  std::vector<std::array<int, 2>> out;
  for (int i = 0; i < 6; ++i) {
    for (int c = 0; c < 6; ++c) {
      for (const Matrix6d& k : kernel) {
        if (k(i, c) != 0.0) {
          out.push_back({i, c});
          break;
        }
      }
    }
  }
  return out;
}

}  // namespace hydrofit
