// Passivity of the radiation memory as a run uses it: the damping the
// tapered, sampled kernel implies, over the database's band and below it.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "hydrofit/model.h"
#include "hydrofit/radiation.h"
#include "util/format.h"

namespace hydrofit {

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
// a frequency step of pi / (8 tau_max): B_eff(w) of a kernel of support
// tau_max varies on the scale pi / tau_max, so eight points per half period
// resolve its lowest lobe to well under 1 %
constexpr double kStepsPerLobe = 8.0;
constexpr int kMaxFrequencies = 4001;
// tau_max candidates for the nearest passive value, over the kernel's extent
constexpr int kTauCandidates = 60;

std::string Num(double x) { return util::Num(x, 4); }

// The trapezoid weights of the convolution times the taper, one per lag
// (up to the last lag inside tau_max).
std::vector<double> Weights(size_t lags, double dt, double tau_max,
                            double taper_fraction) {
  std::vector<double> w;
  for (size_t m = 0; m < lags; ++m) {
    const double tau = m * dt;
    if (tau > tau_max * (1.0 + 1e-12)) break;
    w.push_back((m == 0 ? 0.5 : 1.0) * KernelTaper(tau, tau_max, taper_fraction));
  }
  return w;
}

int FrequencyCount(double omega_max, double tau_max) {
  const double step = kPi / (kStepsPerLobe * tau_max);
  const int n = static_cast<int>(std::ceil(omega_max / step)) + 1;
  return std::clamp(n, 2, kMaxFrequencies);
}

// The diagonal of B_eff on the grid: lowest value and where, per DOF, for
// the DOFs in `dofs`.
void DiagonalExtremes(const std::vector<Matrix6d>& kernel, double dt,
                      const std::vector<double>& w, double omega_max,
                      int frequencies, Vector6d* lowest, Vector6d* where,
                      Vector6d* largest) {
  lowest->setConstant(std::numeric_limits<double>::infinity());
  largest->setConstant(-std::numeric_limits<double>::infinity());
  where->setZero();
  for (int f = 0; f < frequencies; ++f) {
    const double omega = omega_max * f / (frequencies - 1);
    // cos(omega m dt) by the Chebyshev recurrence
    const double c1 = std::cos(omega * dt);
    double prev = c1, cur = 1.0;  // cos(-omega dt), cos(0)
    Vector6d b = Vector6d::Zero();
    for (size_t m = 0; m < w.size(); ++m) {
      b += (w[m] * cur) * kernel[m].diagonal();
      const double next = 2.0 * c1 * cur - prev;
      prev = cur;
      cur = next;
    }
    b *= dt;
    for (int i = 0; i < 6; ++i) {
      if (b(i) < (*lowest)(i)) {
        (*lowest)(i) = b(i);
        (*where)(i) = omega;
      }
      (*largest)(i) = std::max((*largest)(i), b(i));
    }
  }
}

bool AllPassive(const std::vector<Matrix6d>& kernel, double dt,
                double tau_max, double taper_fraction, double omega_max,
                const std::array<bool, 6>& has_kernel, double tolerance) {
  const std::vector<double> w =
      Weights(kernel.size(), dt, tau_max, taper_fraction);
  Vector6d lowest, where, largest;
  DiagonalExtremes(kernel, dt, w, omega_max, FrequencyCount(omega_max, tau_max),
                   &lowest, &where, &largest);
  for (int i = 0; i < 6; ++i) {
    if (has_kernel[i] && lowest(i) < -tolerance * std::abs(largest(i))) {
      return false;
    }
  }
  return true;
}

}  // namespace

KernelPassivity CheckKernelPassivity(const std::vector<Matrix6d>& kernel,
                                     double dt, double tau_max,
                                     double taper_fraction, double omega_max,
                                     bool search) {
  KernelPassivity p;
  p.tau_max = tau_max;
  p.taper_fraction = taper_fraction;
  p.omega_max = omega_max;
  const double extent = kernel.empty() ? 0.0 : (kernel.size() - 1) * dt;
  // (a tau_max past the kernel's extent would check the kernel cut at the
  // extent instead: not checked, as KernelDecayAtTauMax)
  if (kernel.empty() || !(dt > 0.0) || !(tau_max > 0.0) ||
      !(omega_max > 0.0) || tau_max > extent * (1.0 + 1e-12)) {
    return p;
  }
  p.checked = true;
  for (int i = 0; i < 6; ++i) {
    p.has_kernel[i] = kernel[0](i, i) != 0.0;
  }
  const std::vector<double> w =
      Weights(kernel.size(), dt, tau_max, taper_fraction);
  p.frequencies = FrequencyCount(omega_max, tau_max);
  Vector6d lowest, where, largest;
  DiagonalExtremes(kernel, dt, w, omega_max, p.frequencies, &lowest, &where,
                   &largest);
  // the whole matrix over the DOFs with a kernel: B_eff(w) positive
  // semi-definite, its lowest eigenvalue
  std::vector<int> dofs;
  for (int i = 0; i < 6; ++i) {
    if (p.has_kernel[i]) dofs.push_back(i);
  }
  const int nd = static_cast<int>(dofs.size());
  double low_eig = std::numeric_limits<double>::infinity(), low_eig_omega = 0.0;
  double high_eig = 0.0;
  for (int f = 0; f < p.frequencies && nd > 0; ++f) {
    const double omega = omega_max * f / (p.frequencies - 1);
    const double c1 = std::cos(omega * dt);
    double prev = c1, cur = 1.0;
    Matrix6d b = Matrix6d::Zero();
    for (size_t m = 0; m < w.size(); ++m) {
      b += (w[m] * cur) * kernel[m];
      const double next = 2.0 * c1 * cur - prev;
      prev = cur;
      cur = next;
    }
    Eigen::MatrixXd sub(nd, nd);
    for (int a = 0; a < nd; ++a) {
      for (int c = 0; c < nd; ++c) {
        sub(a, c) = 0.5 * dt * (b(dofs[a], dofs[c]) + b(dofs[c], dofs[a]));
      }
    }
    const Eigen::VectorXd ev =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sub,
                                                       Eigen::EigenvaluesOnly)
            .eigenvalues();
    if (ev(0) < low_eig) {
      low_eig = ev(0);
      low_eig_omega = omega;
    }
    high_eig = std::max(high_eig, ev(nd - 1));
  }
  for (int i = 0; i < 6; ++i) {
    if (!p.has_kernel[i]) continue;
    p.min_damping(i) = lowest(i);
    p.min_damping_omega(i) = where(i);
    p.max_damping(i) = largest(i);
    p.active[i] = lowest(i) < -kPassivityShare * std::abs(largest(i));
  }
  if (nd > 0) {
    p.min_eigenvalue = low_eig;
    p.min_eigenvalue_omega = low_eig_omega;
    p.coupled_active = low_eig < -kPassivityShare * high_eig;
  }
  const bool any = p.coupled_active ||
                   std::any_of(p.active.begin(), p.active.end(),
                               [](bool a) { return a; });
  if (!any || !search) return p;
  // the nearest passive tau_max above, on a grid over the kernel's extent
  // (the diagonal only: the DOFs named). A shorter one can be passive too
  // (a memory of a few seconds smooths the damping), but it drops the
  // memory the case asked for, so it is not offered.
  p.search_extent = extent;
  for (int k = 1; k <= kTauCandidates; ++k) {
    const double tau = extent * k / kTauCandidates;
    if (tau <= tau_max * (1.0 + 1e-9)) continue;
    if (AllPassive(kernel, dt, tau, taper_fraction, omega_max, p.has_kernel,
                   kPassivityShare)) {
      p.passive_tau_max_above = tau;
      break;
    }
  }
  // or a longer taper at this tau_max
  for (const double f : {0.3, 0.5, 0.75, 1.0}) {
    if (f <= taper_fraction) continue;
    if (AllPassive(kernel, dt, tau_max, f, omega_max, p.has_kernel,
                   kPassivityShare)) {
      p.passive_taper_fraction = f;
      break;
    }
  }
  return p;
}

std::vector<std::string> KernelPassivityWarnings(const KernelPassivity& p) {
  std::vector<std::string> out;
  if (!p.checked) return out;
  const std::string band = "[0, " + Num(p.omega_max) + "] rad/s";
  std::string remedy;
  const bool longer = !std::isnan(p.passive_tau_max_above);
  const bool taper = !std::isnan(p.passive_taper_fraction);
  if (longer || taper) {
    remedy = "; passive in every DOF with ";
    if (longer) remedy += "tau_max " + Num(p.passive_tau_max_above) + " s";
    if (longer && taper) remedy += " or ";
    if (taper) {
      remedy += "taper_fraction " + Num(p.passive_taper_fraction) +
                " at this tau_max";
    }
    remedy += " (the nearest tried, tau_max on a grid up to the kernel's "
              "extent, " + Num(p.search_extent) + " s)";
  } else {
    remedy = "; no tau_max up to the kernel's extent (" +
             Num(p.search_extent) + " s, on a grid) and no taper_fraction up "
             "to 1 is passive in every DOF: lengthen potential.kernel_extent "
             "to look further, or the database's damping may itself be "
             "negative there";
  }
  std::string list;
  for (int i = 0; i < 6; ++i) {
    if (!p.active[i]) continue;
    list += std::string(list.empty() ? "" : "; ") + kDof[i] + " B" +
            std::to_string(i + 1) + std::to_string(i + 1) + " = " +
            Num(p.min_damping(i)) + " at " + Num(p.min_damping_omega(i)) +
            " rad/s (" + Num(p.min_damping(i) / p.max_damping(i)) +
            " of its largest, " + Num(p.max_damping(i)) + ")";
  }
  const std::string truncated = "the kernel truncated at tau_max " +
                                Num(p.tau_max) + " s (taper_fraction " +
                                Num(p.taper_fraction) + ")";
  if (!list.empty()) {
    out.push_back("radiation memory active: " + truncated +
                  " implies negative damping over " + band + ": " + list +
                  ". The memory feeds energy into these DOFs at those "
                  "frequencies, and a free decay can grow" + remedy);
  } else if (p.coupled_active) {
    out.push_back("radiation memory active through coupling: " + truncated +
                  " implies a damping matrix with a negative eigenvalue, " +
                  Num(p.min_eigenvalue) + " at " +
                  Num(p.min_eigenvalue_omega) + " rad/s over " + band +
                  ", although every diagonal entry is passive" + remedy);
  }
  return out;
}

}  // namespace hydrofit
