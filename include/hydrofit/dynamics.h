// The Morison-method rigid-body dynamics (THEORY.md sect. 2, 4, 6) and the
// fixed-step RK4 simulator (sect. 7), templated on the scalar T and compiled
// for double and Jet (src/core/instantiate_*.cc).
//
// State (12): CG position x and velocity v in g; Euler angles
// (roll, pitch, yaw) with R = Rz(yaw) Ry(pitch) Rx(roll); body angular
// velocity omega in b.

#ifndef HYDROFIT_DYNAMICS_H_
#define HYDROFIT_DYNAMICS_H_

#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "hydrofit/scalar.h"
#include "hydrofit/waves.h"

namespace hydrofit {

template <typename T>
using State = Eigen::Matrix<T, 12, 1>;

/// Indices into State.
enum StateIndex { kPos = 0, kVel = 3, kAngle = 6, kOmega = 9 };

/// Load kinds of the breakdown (output channels use these names).
enum LoadKind {
  kFroudeKrylov = 0,  ///< "fk": FK + hydrostatic pressure of the undisturbed wave
  kInertia,           ///< "inertia": added mass on the relative acceleration
  kDrag,              ///< "drag": relative-velocity drag
  kTendon,            ///< "tendon": tension-leg tendons
  kDamping,           ///< "damping": additional linear + quadratic damping
  kStiffness,         ///< "stiffness": linear stiffness matrix
  kConstant,          ///< "constant": constant force
  kRadiation,         ///< "radiation": -A_inf a - memory (potential method)
  kDiffraction,       ///< "diffraction": scattering force (potential method)
  kGravity,           ///< "gravity": weight
  /// "restraint": what platform.restrained's rig exerts on the body to hold
  /// its restrained degrees of freedom (zero without restraints).
  kRestraint,
  kNumLoadKinds
};
const char* LoadKindName(int kind);

struct Model;
/// The load kinds a model's time series carries (and a fit may compare):
/// fk, inertia, drag, tendon, damping, stiffness, constant; radiation and
/// diffraction with the potential method; restraint with restrained or
/// prescribed DOFs. (Gravity is the constant -m g and is not written.)
std::vector<int> OutputLoadKinds(const Model& model);

/// What one evaluation of the right-hand side found, beyond the derivative.
template <typename T>
struct Details {
  /// Per kind: force [N] and moment about the CG [N m], both in g. The inertia
  /// entry includes the body-acceleration (left-hand side) part.
  std::array<Vector6<T>, kNumLoadKinds> loads;
  /// Instantaneous added-mass matrix on (dv/dt in g, domega/dt in b)
  /// [kg, kg m, kg m^2].
  Matrix6<T> added_mass = Matrix6<T>::Zero();
  /// Accelerations: dv/dt (g) [m/s^2], domega/dt (b) [rad/s^2].
  Vector6<T> acceleration = Vector6<T>::Zero();
  std::vector<T> tendon_tension;   ///< [N]
  std::vector<bool> tendon_slack;  ///< tension clipped to zero
  T wetted_volume = T(0.0);        ///< sum of wetted element volumes [m^3]
};

/// Velocity history for the radiation memory: V = (v, omega_g) (small
/// rotations) or (R^T v, omega_b) (body frame) at the step points, newest
/// first. Velocities before t = 0 are zero (the body was at rest).
/// A ring buffer of twice the capacity, each value written twice (at head
/// and head + capacity), so that history[0..size-1] is contiguous (data())
/// and indexing needs no modulo.
template <typename T>
class RadiationHistory {
 public:
  explicit RadiationHistory(int capacity = 0)
      : capacity_(capacity), buffer_(2 * static_cast<size_t>(capacity)) {}
  void Push(const Vector6<T>& v) {
    if (capacity_ == 0) return;
    head_ = head_ == 0 ? capacity_ - 1 : head_ - 1;
    buffer_[head_] = v;
    buffer_[head_ + capacity_] = v;
    if (size_ < capacity_) ++size_;
  }
  /// j = 0: the newest (the last step point); j < size().
  const Vector6<T>& operator[](int j) const { return buffer_[head_ + j]; }
  /// The points j = 0..size()-1, contiguous.
  const Vector6<T>* data() const { return buffer_.data() + head_; }
  int size() const { return size_; }
  int capacity() const { return capacity_; }

 private:
  int capacity_ = 0;
  std::vector<Vector6<T>> buffer_;
  int head_ = 0;
  int size_ = 0;
};

/// The state of the state-space radiation memory (potential.memory
/// state_space) of one simulation: per realised kernel entry (i, j) of
/// PotentialModel::realization (order r, L_ij(m dt/2) ~ c A^(m-1) b) the
/// filter state
///   x_n = sum_{k >= 1} A^(2k-2) b V_j(t_n - k dt),   x_(n+1) = A^2 x_n + b V_j(t_n),
/// updated once per step by Push, and the newest step point's velocity.
/// Of the scalar T (driven by the velocities); the realization is double.
template <typename T>
class StateSpaceState {
 public:
  StateSpaceState() = default;
  /// realization must outlive this object.
  explicit StateSpaceState(const KernelRealization& realization);
  /// The velocity of the new step point t_(n+1); the state moves from x_n to
  /// x_(n+1) with the previous newest velocity V(t_n).
  void Push(const Vector6<T>& v);
  /// The newest step point's velocity (zero before the first Push).
  const Vector6<T>& newest() const { return newest_; }
  /// x of realised entry e (an index into realization.entries), its order
  /// long.
  const T* state(int e) const { return x_.data() + offset_[e]; }
  const KernelRealization* realization() const { return realization_; }

 private:
  const KernelRealization* realization_ = nullptr;
  std::vector<int> offset_;
  std::vector<T> x_, next_;
  Vector6<T> newest_ = Vector6<T>::Zero();
  bool has_newest_ = false;
};

/// The memory integral int_0^tau_max w(tau) L(tau) V(t - tau) dtau by the
/// trapezoidal rule on the history's step points at RK4 stage c in
/// (0, 0.5, 1) time steps after the newest point, with the stage velocity
/// v_stage at tau = 0 (see dynamics-inl.h); dt is the time step.
template <typename T>
Vector6<T> ConvolutionMemory(const PotentialModel& pm, double dt,
                             const T& tau_max,
                             const RadiationHistory<T>& history, double c,
                             const Vector6<T>& v_stage);

/// The same sum by the state-space filter: the nodes tau = 0 and the first
/// interval (c > 0) with the tapered kernel as it is, the rest
/// dt sum_ij c A^(1 + 2c) x_ij. Equal to ConvolutionMemory to round-off when
/// the realization reproduces the tapered kernel exactly.
template <typename T>
Vector6<T> StateSpaceMemory(const PotentialModel& pm, double dt,
                            const StateSpaceState<T>& state, double c,
                            const Vector6<T>& v_stage);

/// The right-hand side dy/dt = f(t, y). Holds workspaces: not thread-safe;
/// use one per thread.
template <typename T>
class Dynamics {
 public:
  /// Both must outlive this object.
  Dynamics(const Model& model, const Parameters<T>& params);

  /// dy/dt at (t, y). details may be null.
  void Evaluate(double t, const State<T>& y, State<T>* ydot,
                Details<T>* details);

  /// The state at rest displaced by the parameters' initial conditions.
  State<T> InitialState() const;
  /// That state with the prescribed degrees of freedom (motion.dofs) at
  /// their record's value and rate at time t [s]: the whole state when no
  /// degree of freedom is free.
  State<T> StateOfRecord(double t) const;

  /// Force and moment (g) at (t, y) excluding the acceleration-dependent
  /// part, with zero body accelerations assumed: the static loads when the
  /// velocities are zero and the sea calm.
  Vector6<T> ExternalLoads(double t, const State<T>& y);

  /// The load breakdown at (t, y) with zero body accelerations (what a body
  /// held at that state feels; the inertia entry then has no body-acceleration
  /// part), and the generalised added mass on (dv/dt, domega/dt), both in g.
  /// details->added_mass and ->acceleration are not filled.
  void ComputeLoads(double t, const State<T>& y, Details<T>* details,
                    Matrix6<T>* added_mass_g);

  const Model& model() const { return model_; }

  /// Potential method: the velocity history the memory integral reads, and
  /// the stage's offset c in (0, 0.5, 1) time steps after the newest history
  /// point (RK4's stages); with potential.memory state_space the filter state
  /// instead of the history. Without them the memory term is zero.
  void SetRadiationStage(const RadiationHistory<T>* history, double c,
                         const StateSpaceState<T>* state_space = nullptr) {
    history_ = history;
    stage_offset_ = c;
    state_space_ = state_space;
  }
  /// The velocity the history stores for state y.
  Vector6<T> RadiationVelocity(const State<T>& y) const;

 private:
  Vector6<T> RestrainedAccelerations(double t, const Matrix6<T>& lhs,
                                     const Vector6<T>& rhs,
                                     const Vector3<T>& angles,
                                     const Vector3<T>& omega_b,
                                     Vector6<T>* restraint) const;
  Vector6<T> MemoryForce(const Vector6<T>& v_now) const;
  const RadiationHistory<T>* history_ = nullptr;
  double stage_offset_ = 0.0;
  const StateSpaceState<T>* state_space_ = nullptr;


  const Model& model_;
  const Parameters<T>& params_;
  bool with_gradient_;
  // workspaces
  std::vector<Vector3<T>> node_g_;
  std::vector<Eigen::Vector2d> xy_;
  // adds to queries_ (kind 3) the members the surface plane cuts otherwise
  // than across the axis (cuts_)
  void AddWaterplaneCuts(const Matrix3<T>& rot);
  std::vector<SurfaceSample> surface_;
  std::vector<T> depth_;  // wetted surface minus z at each node
  struct Query {
    int member = 0;
    int element = 0;  // global element index (kind 0)
    int kind = 0;  // 0: element, 1: end A, 2: end B, 3: waterplane cut
    int cut = -1;  // kind 3: index into cuts_
    T s_lo = T(0.0), s_hi = T(0.0);
    Vector3<T> p_g = Vector3<T>::Zero();
  };
  // A member near the surface: the exact part of its elements below the
  // local surface plane minus the strip cut's (across the axis where the
  // axis meets the surface), as a volume [m^3] and a first moment about
  // its query point [m^4] (waterplane_cut.h)
  struct WaterplaneCut {
    T volume = T(0.0);
    Vector3<T> moment = Vector3<T>::Zero();
  };
  std::vector<WaterplaneCut> cuts_;
  std::vector<Query> queries_;
  std::vector<Eigen::Vector3d> query_points_;
  std::vector<WaveKinematics> kinematics_;
  // conventions.hydrostatics still_water: the still-water model's dynamics,
  // evaluated at the same state for its hydrostatic load
  std::unique_ptr<Dynamics<T>> still_water_;
  Details<T> still_water_details_;
  Matrix6<T> still_water_added_mass_;
  // the MacCamy-Fuchs members' element queries of one diffracted sea:
  // their indices into queries_, points and kinematics
  std::vector<size_t> diffracted_index_;
  std::vector<Eigen::Vector3d> diffracted_points_;
  std::vector<WaveKinematics> diffracted_kinematics_;
  Matrix6<T> radiation_added_mass_g_ = Matrix6<T>::Zero();
  std::vector<std::array<Vector3<T>, 3>> member_axes_;  // axis, e1, e2 in g
  // Morison added mass in b per unit coefficient (upper triangles): of each
  // fully wet element along e1, e2; of each member's end faces (2 per
  // member); and per member the sums of one evaluation (wet elements, ends)
  std::vector<std::array<std::array<double, 21>, 2>> element_added_mass_b_;
  std::vector<std::array<double, 21>> end_added_mass_b_;
  struct WetSums {
    bool touched = false;
    std::array<double, 21> e1{}, e2{}, ends{};
  };
  std::vector<WetSums> wet_sums_;
  // a member's sums, zeroed on its first use in an evaluation
  WetSums& TouchWetSums(int member) {
    WetSums& w = wet_sums_[member];
    if (!w.touched) {
      w.touched = true;
      w.e1.fill(0.0);
      w.e2.fill(0.0);
      w.ends.fill(0.0);
    }
    return w;
  }
};

/// One output sample.
template <typename T>
struct StepRecord {
  double time = 0.0;  ///< [s]
  State<T> state;
  Details<T> details;
  double wave_elevation = 0.0;       ///< at the CG's rest position [m]
  std::vector<double> probe_elevation;  ///< at Model::probes [m]
};

/// Fixed-step RK4. Throws DivergenceError when the state becomes non-finite or
/// exceeds the model's limits.
template <typename T>
class Simulator {
 public:
  /// `model` is referenced and must outlive the simulator; `params` is
  /// copied (a temporary, Parameters<T>::FromModel(model), may be passed).
  Simulator(const Model& model, const Parameters<T>& params);

  /// Runs from t = 0 to the model's duration, calling observer at every
  /// output step (t = 0 included) and progress(t) every progress_every steps.
  void Run(const std::function<void(const StepRecord<T>&)>& observer,
           const std::function<void(double)>& progress = {},
           int progress_every = 100);

  /// Threads for a run with no free degree of freedom (every one prescribed
  /// or held): its output steps depend on the record alone, so they are
  /// shared out in time over `threads` threads (0: all cores), the observer
  /// still called in time order on the calling thread, the records identical
  /// to one thread's to the last bit. A run with a free DOF is integrated
  /// step after step on one thread whatever this says. The same threads
  /// fill a precomputed sea's tiles before the run. Not called: the output
  /// steps on one thread, the fill on all cores.
  void SetThreads(int threads) { threads_ = std::max(threads, 0); }

 private:
  void CheckState(double t, const State<T>& y, const State<T>& ydot) const;
  // the record at output step `step` of a run with no free DOF, evaluated
  // by dyn (whose radiation history is set to the step)
  void OutputRecord(Dynamics<T>& dyn, int step, const State<T>& y,
                    StepRecord<T>* rec) const;
  // an output record's time, state and wave elevations (its details are
  // the evaluation's)
  void SetRecordState(int step, const State<T>& y, StepRecord<T>* rec) const;
  // Run for no free DOF on more than one thread
  void RunRecordStates(
      const std::function<void(const StepRecord<T>&)>& observer,
      const std::function<void(double)>& progress, int progress_every,
      int threads);
  // fills a precomputed sea's tiles along the run before it starts
  void PrefetchSea(bool free_dof, int threads) const;

  const Model& model_;
  const Parameters<T> params_;
  int threads_ = -1;  // -1: SetThreads not called
  Dynamics<T> dynamics_;
  RadiationHistory<T> history_;
  StateSpaceState<T> state_space_;  // potential.memory state_space only
};

/// Euler-angle rates (roll, pitch, yaw) from the body angular velocity.
template <typename T>
Vector3<T> EulerRates(const Vector3<T>& angles, const Vector3<T>& omega_b);

/// R = Rz(yaw) Ry(pitch) Rx(roll), body to g.
template <typename T>
Matrix3<T> RotationMatrix(const Vector3<T>& angles);

extern template class StateSpaceState<double>;
extern template Vector6<double> ConvolutionMemory(
    const PotentialModel&, double, const double&,
    const RadiationHistory<double>&, double, const Vector6<double>&);
extern template Vector6<double> StateSpaceMemory(
    const PotentialModel&, double, const StateSpaceState<double>&, double,
    const Vector6<double>&);
extern template class Dynamics<double>;
extern template class Simulator<double>;
extern template Vector3<double> EulerRates(const Vector3<double>&,
                                           const Vector3<double>&);
extern template Matrix3<double> RotationMatrix(const Vector3<double>&);
#define HYDROFIT_EXTERN_CORE(N)                                         \
  extern template class StateSpaceState<JetN<N>>;                       \
  extern template Vector6<JetN<N>> ConvolutionMemory(                   \
      const PotentialModel&, double, const JetN<N>&,                    \
      const RadiationHistory<JetN<N>>&, double, const Vector6<JetN<N>>&); \
  extern template Vector6<JetN<N>> StateSpaceMemory(                    \
      const PotentialModel&, double, const StateSpaceState<JetN<N>>&,   \
      double, const Vector6<JetN<N>>&);                                 \
  extern template class Dynamics<JetN<N>>;                              \
  extern template class Simulator<JetN<N>>;                             \
  extern template Vector3<JetN<N>> EulerRates(const Vector3<JetN<N>>&,  \
                                              const Vector3<JetN<N>>&); \
  extern template Matrix3<JetN<N>> RotationMatrix(const Vector3<JetN<N>>&);
HYDROFIT_FOR_EACH_JET_WIDTH(HYDROFIT_EXTERN_CORE)
#undef HYDROFIT_EXTERN_CORE

}  // namespace hydrofit

#endif  // HYDROFIT_DYNAMICS_H_
