// Linearised natural periods of a model at rest in still water.

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "hydrofit/dynamics.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"

namespace hydrofit {

NaturalPeriods ComputeNaturalPeriods(const Model& model) {
  // calm water, at rest
  const Model calm = CalmWaterCopy(model);
  Parameters<double> p = Parameters<double>::FromModel(calm);
  p.current_speed = 0.0;
  p.initial_displacement.setZero();
  p.initial_velocity.setZero();
  Dynamics<double> dyn(calm, p);
  const State<double> rest = dyn.InitialState();

  NaturalPeriods out;
  State<double> ydot;
  Details<double> d;
  dyn.Evaluate(0.0, rest, &ydot, &d);
  out.mass = d.added_mass;
  for (int i = 0; i < 3; ++i) out.mass(i, i) += model.mass;
  out.mass.block<3, 3>(3, 3) += model.inertia_b;

  for (int j = 0; j < 6; ++j) {
    const double step = j < 3 ? 1e-3 : 1e-5;
    State<double> plus = rest, minus = rest;
    const int index = j < 3 ? kPos + j : kAngle + (j - 3);
    plus(index) += step;
    minus(index) -= step;
    out.stiffness.col(j) =
        -(dyn.ExternalLoads(0.0, plus) - dyn.ExternalLoads(0.0, minus)) /
        (2.0 * step);
  }
  // restrained degrees of freedom have no period; the coupled periods are
  // those of the free ones
  std::vector<int> free;
  for (int i = 0; i < 6; ++i) {
    if (!model.restrained[i]) free.push_back(i);
  }
  for (int i : free) {
    const double k = out.stiffness(i, i);
    out.uncoupled(i) =
        k > 0.0 ? 2.0 * 3.14159265358979323846 * std::sqrt(out.mass(i, i) / k)
                : 0.0;
  }
  const int n = static_cast<int>(free.size());
  if (n > 0) {
    Eigen::MatrixXd m_ff(n, n), k_ff(n, n);
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        m_ff(a, b) = out.mass(free[a], free[b]);
        k_ff(a, b) = out.stiffness(free[a], free[b]);
      }
    }
    Eigen::EigenSolver<Eigen::MatrixXd> es(m_ff.inverse() * k_ff);
    for (int i = 0; i < n; ++i) {
      const std::complex<double> lambda = es.eigenvalues()(i);
      if (lambda.real() > 0.0 &&
          std::abs(lambda.imag()) < 1e-6 * std::abs(lambda.real())) {
        out.coupled.push_back(2.0 * 3.14159265358979323846 /
                              std::sqrt(lambda.real()));
      }
    }
  }
  std::sort(out.coupled.rbegin(), out.coupled.rend());
  return out;
}

}  // namespace hydrofit
