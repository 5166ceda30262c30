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

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

NaturalPeriods ComputeNaturalPeriods(const Model& model) {
  // calm water, at rest
  const Model calm = CalmWaterCopy(model);
  Parameters<double> p = Parameters<double>::FromModel(calm);
  p.current_speed = 0.0;
  p.initial_displacement.setZero();
  p.initial_velocity.setZero();
  Dynamics<double> dyn(calm, p);
  // at rest, whatever a motion record says at t = 0
  State<double> rest = State<double>::Zero();
  rest.segment<3>(kPos) = model.cog_g;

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

  // the potential method's memory: the added mass at the period's own
  // frequency (the periods above take A_inf, the limit at infinite
  // frequency, and are short of the model's for slow modes)
  const PotentialModel& pm = model.potential;
  if (!pm.enabled || pm.constant_coefficients || pm.kernel.size() < 2 ||
      !(pm.tau_max > 0.0)) {
    return out;
  }
  out.frequency_dependent = true;
  const Matrix6d a_inf = pm.added_mass_infinite;
  auto mass_at = [&](double period) {
    return Matrix6d(out.mass - a_inf +
                    PotentialAddedMass(pm, 2.0 * kPi / period));
  };
  // T = 2 pi sqrt(M(2 pi / T) / K), by relaxed fixed-point iteration from
  // the A_inf period; 0 when it does not settle
  auto fixed_point = [&](double start, const auto& period_of) {
    double t = start;
    for (int it = 0; it < 200; ++it) {
      const double next = period_of(t);
      if (!(next > 0.0) || !std::isfinite(next)) return 0.0;
      if (std::abs(next - t) <= 1e-9 * t) return next;
      t = 0.5 * (t + next);
    }
    return 0.0;
  };
  for (int i : free) {
    const double k = out.stiffness(i, i);
    if (!(out.uncoupled(i) > 0.0)) continue;
    out.uncoupled_frequency_dependent(i) =
        fixed_point(out.uncoupled(i), [&](double t) {
          const double m = mass_at(t)(i, i);
          return m > 0.0 ? 2.0 * kPi * std::sqrt(m / k) : 0.0;
        });
  }
  if (n > 0) {
    Eigen::MatrixXd k_ff(n, n);
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) k_ff(a, b) = out.stiffness(free[a], free[b]);
    }
    // the real modes of M(w)^-1 K at the mass of a period: (period,
    // shape) pairs, longest first
    auto modes_at = [&](const Matrix6d& m) {
      Eigen::MatrixXd m_ff(n, n);
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) m_ff(a, b) = m(free[a], free[b]);
      }
      Eigen::EigenSolver<Eigen::MatrixXd> es(m_ff.inverse() * k_ff);
      std::vector<std::pair<double, Eigen::VectorXd>> modes;
      for (int i = 0; i < n; ++i) {
        const std::complex<double> lambda = es.eigenvalues()(i);
        if (!(lambda.real() > 0.0) ||
            std::abs(lambda.imag()) >= 1e-6 * std::abs(lambda.real())) {
          continue;
        }
        modes.emplace_back(2.0 * kPi / std::sqrt(lambda.real()),
                           es.eigenvectors().col(i).real().normalized());
      }
      std::sort(modes.begin(), modes.end(),
                [](const auto& x, const auto& y) { return x.first > y.first; });
      return modes;
    };
    // each mode followed by its shape (two modes of close periods, the
    // flume section's heave and roll, would swap if followed by period)
    for (const auto& mode : modes_at(out.mass)) {
      Eigen::VectorXd shape = mode.second;
      const double t = fixed_point(mode.first, [&](double period) {
        double best = 0.0, best_match = -1.0;
        Eigen::VectorXd best_shape = shape;
        for (const auto& m : modes_at(mass_at(period))) {
          const double match = std::abs(m.second.dot(shape));
          if (match > best_match) {
            best_match = match;
            best = m.first;
            best_shape = m.second;
          }
        }
        shape = best_shape;
        return best;
      });
      out.coupled_frequency_dependent.push_back(t);
    }
  }
  return out;
}

Matrix6d PotentialAddedMass(const PotentialModel& pm, double omega) {
  Matrix6d a = pm.added_mass_infinite;
  if (pm.kernel.size() < 2 || !(omega > 0.0) || !(pm.tau_max > 0.0)) {
    return a;
  }
  const double dt = pm.kernel_dt;
  Matrix6d integral = Matrix6d::Zero();
  const int last = std::min(static_cast<int>(pm.kernel.size()) - 1,
                            static_cast<int>(std::floor(pm.tau_max / dt)));
  for (int m = 0; m <= last; ++m) {
    const double tau = m * dt;
    // the run's taper (ConvolutionMemory)
    const double w = KernelTaper(tau, pm.tau_max, pm.taper_fraction);
    const double end = (m == 0 || m == last) ? 0.5 : 1.0;
    integral += (end * w * std::sin(omega * tau)) * pm.kernel[m];
  }
  a -= (dt / omega) * integral;
  return a;
}

}  // namespace hydrofit
