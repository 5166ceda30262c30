// What a fit may change: the coefficients and conditions that take the
// scalar T (double, or Jet when differentiating). Built from a Model with the
// case's values; the fitting layer overwrites the entries it frees.

#ifndef HYDROFIT_PARAMETERS_H_
#define HYDROFIT_PARAMETERS_H_

#include <array>
#include <vector>

#include <Eigen/Core>

#include "hydrofit/model.h"

namespace hydrofit {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vector6 = Eigen::Matrix<T, 6, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Matrix6 = Eigen::Matrix<T, 6, 6>;

template <typename T>
struct Parameters {
  /// Per member: drag and added-mass coefficients along the section axes
  /// e1, e2 [-]; axial (end) coefficients [-].
  std::vector<std::array<T, 2>> cd;
  std::vector<std::array<T, 2>> ca;
  std::vector<T> end_cd;
  std::vector<T> end_ca;
  T current_speed = T(0.0);      ///< at the SWL [m/s]
  T current_direction = T(0.0);  ///< direction it flows to, from g's x [rad]
  /// Additional damping about the CG on (v, omega in g):
  /// F = -B_lin nu - B_quad (|nu| nu) [N, N m].
  Matrix6<T> linear_damping = Matrix6<T>::Zero();
  Matrix6<T> quadratic_damping = Matrix6<T>::Zero();
  /// Initial displacement of the CG [m] and Euler angles [rad]; initial
  /// velocity [m/s] and Euler-angle rates [rad/s].
  Vector6<T> initial_displacement = Vector6<T>::Zero();
  Vector6<T> initial_velocity = Vector6<T>::Zero();
  /// Potential method: memory truncation [s]; scale s_i of the
  /// infinite-frequency added mass, A_ij -> sqrt(s_i s_j) A_ij [-].
  T tau_max = T(30.0);
  Vector6<T> added_mass_scale = Vector6<T>::Ones();

  /// The case's values.
  static Parameters FromModel(const Model& model) {
    Parameters p;
    const CaseConfig& c = model.config;
    for (const MemberConfig& m : c.members) {
      p.cd.push_back({T(m.cd[0]), T(m.cd[1])});
      p.ca.push_back({T(m.ca[0]), T(m.ca[1])});
      p.end_cd.push_back(T(m.end_cd));
      p.end_ca.push_back(T(m.end_ca));
    }
    p.current_speed = T(c.current.speed);
    p.current_direction = T(c.current.direction_rad);
    p.linear_damping = c.restoring.linear_damping.cast<T>();
    p.quadratic_damping = c.restoring.quadratic_damping.cast<T>();
    p.initial_displacement = c.simulation.initial_displacement.cast<T>();
    p.initial_velocity = c.simulation.initial_velocity.cast<T>();
    p.tau_max = T(c.potential.tau_max);
    p.added_mass_scale = c.potential.added_mass_scale.cast<T>();
    return p;
  }
};

}  // namespace hydrofit

#endif  // HYDROFIT_PARAMETERS_H_
