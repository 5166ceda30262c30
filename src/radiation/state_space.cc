// State-space approximation of a radiation kernel by the eigensystem
// realization algorithm (Hankel SVD, balanced truncation); see
// include/hydrofit/radiation.h for the method, its bounds and its checks.

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "hydrofit/errors.h"
#include "hydrofit/radiation.h"
#include "util/format.h"

namespace hydrofit {
namespace {

constexpr double kPi = 3.14159265358979323846;
// An entry whose largest |L| is at most this fraction of the whole kernel's
// largest |L| (or of its diagonal scale) is taken as zero and not realised.
constexpr double kZeroEntry = 1e-9;
// Passivity: frequencies of the grid 0..pi/dt, and the negative damping, as a
// fraction of max_w |B_hat_ii|, below which a warning is given (above it the
// value is round-off).
constexpr int kPassivityFrequencies = 1001;
constexpr double kPassivityTolerance = 1e-9;

const char* const kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

std::string Num(double v, int significant = 4) {
  return util::Num(v, significant);
}

std::string Entry(int i, int j) {
  return "L" + std::to_string(i + 1) + std::to_string(j + 1);
}

double SpectralRadius(const Eigen::MatrixXd& a) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  if (es.info() != Eigen::Success) return std::numeric_limits<double>::max();
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

// Reflects the eigenvalues of a on or outside the unit circle inside it
// (lambda -> lambda / |lambda|^2, kept strictly inside). False when a is not
// diagonalisable numerically (the real part of the rebuilt matrix would not
// be a).
bool ReflectUnstable(Eigen::MatrixXd* a) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(*a, true);
  if (es.info() != Eigen::Success) return false;
  Eigen::VectorXcd lambda = es.eigenvalues();
  for (int k = 0; k < lambda.size(); ++k) {
    const double r = std::abs(lambda(k));
    if (r >= 1.0) lambda(k) *= (1.0 - 1e-6) / (r * r);
  }
  const Eigen::MatrixXcd v = es.eigenvectors();
  Eigen::FullPivLU<Eigen::MatrixXcd> lu(v);
  if (!lu.isInvertible()) return false;
  const Eigen::MatrixXcd rebuilt = v * lambda.asDiagonal() * lu.inverse();
  if (rebuilt.imag().cwiseAbs().maxCoeff() >
      1e-8 * std::max(1.0, rebuilt.real().cwiseAbs().maxCoeff())) {
    return false;
  }
  *a = rebuilt.real();
  return true;
}

// max_m |h(m) - c A^(m-1) b| over m = 1..n.
double MaxDeviation(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                    const Eigen::RowVectorXd& c, const std::vector<double>& h) {
  Eigen::VectorXd w = b;
  Eigen::VectorXd next(b.size());
  double worst = 0.0;
  for (size_t m = 1; m < h.size(); ++m) {
    worst = std::max(worst, std::abs(h[m] - c.dot(w)));
    next.noalias() = a * w;
    w.swap(next);
  }
  return worst;
}

}  // namespace

double RealizedDamping(const RealizedEntry& e, double l0, double dt,
                       double omega) {
  const std::complex<double> z = std::polar(1.0, omega * dt);
  const int r = e.order;
  if (r == 0) return dt * 0.5 * l0;
  const Eigen::MatrixXcd m =
      Eigen::MatrixXcd::Identity(r, r) - z * e.a.cast<std::complex<double>>();
  const Eigen::VectorXcd x =
      m.partialPivLu().solve(e.b.cast<std::complex<double>>());
  const std::complex<double> s = z * (e.c.cast<std::complex<double>>() * x)(0);
  return dt * (0.5 * l0 + s.real());
}

KernelRealization RealizeKernel(const std::vector<Matrix6d>& kernel, double dt,
                                const RealizationOptions& o) {
  const std::string where = "RealizeKernel: ";
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance)) {
    throw InputError(where + "option tolerance = " + Num(o.tolerance, 6) +
                     "; expected a relative error > 0");
  }
  if (o.max_order < 1) {
    throw InputError(where + "option max_order = " +
                     std::to_string(o.max_order) + "; expected >= 1");
  }
  if (o.max_hankel < 2) {
    throw InputError(where + "option max_hankel = " +
                     std::to_string(o.max_hankel) + "; expected >= 2");
  }
  if (!(dt > 0.0)) {
    throw InputError(where + "dt = " + Num(dt, 6) +
                     "; expected a kernel step > 0 [s]");
  }
  KernelRealization out;
  out.dt = dt;
  out.tolerance = o.tolerance;
  out.max_order = o.max_order;
  if (kernel.empty()) return out;
  const int n = static_cast<int>(kernel.size()) - 1;  // lags 1..n

  // scales: the whole kernel's largest |L|, each entry's
  Matrix6d entry_max = Matrix6d::Zero();
  int last_nonzero = 0;
  for (int m = 1; m <= n; ++m) {
    const Matrix6d abs_m = kernel[m].cwiseAbs();
    entry_max = entry_max.cwiseMax(abs_m);
    if (abs_m.maxCoeff() > 0.0) last_nonzero = m;
  }
  const double global_max = entry_max.maxCoeff();
  if (!(global_max > 0.0)) return out;

  // the Hankel matrix's shape (the same for every entry)
  const int m_fit =
      std::min(n, static_cast<int>(std::ceil(1.25 * last_nonzero)) + 2);
  if (m_fit < 3) {
    out.warnings.push_back(
        "state-space realization: the kernel has only " +
        std::to_string(m_fit) +
        " non-zero lags, too few for a Hankel matrix; the memory is left out");
    return out;
  }
  const int p = std::max(1, std::min(o.max_hankel, (m_fit - 1) / 2));
  const int q = std::max(1, std::min(o.max_hankel, m_fit - p));
  const int d = q > 1 ? std::max(1, (m_fit - 1 - p) / (q - 1)) : 1;

  out.hankel_rows = p;
  out.hankel_cols = q;
  out.hankel_stride = d;
  out.markov_count = m_fit;

  std::vector<double> h(n + 1);
  Eigen::MatrixXd h0(p, q), h1(p, q);
  std::string above;  // the entries above the tolerance, in words
  int above_count = 0;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double diagonal =
          std::sqrt(entry_max(i, i) * entry_max(j, j));
      if (entry_max(i, j) <= kZeroEntry * global_max ||
          entry_max(i, j) <= kZeroEntry * diagonal) {
        continue;
      }
      for (int m = 0; m <= n; ++m) h[m] = kernel[m](i, j);
      for (int r = 0; r < p; ++r) {
        for (int k = 0; k < q; ++k) {
          h0(r, k) = h[1 + r + k * d];
          h1(r, k) = h[2 + r + k * d];
        }
      }
      const Eigen::BDCSVD<Eigen::MatrixXd> svd(
          h0, Eigen::ComputeThinU | Eigen::ComputeThinV);
      const Eigen::VectorXd& s = svd.singularValues();
      const Eigen::MatrixXd& u = svd.matrixU();
      const Eigen::MatrixXd& v = svd.matrixV();
      const int r_cap = std::min<int>(o.max_order, s.size());
      // U^T H1 V once; order r takes its leading r x r block
      const Eigen::MatrixXd g =
          u.leftCols(r_cap).transpose() * h1 * v.leftCols(r_cap);

      RealizedEntry e;
      e.row = i;
      e.col = j;
      e.scale = std::max(diagonal, entry_max(i, j));
      RealizedEntry best;
      best.error = std::numeric_limits<double>::infinity();
      bool met = false;
      for (int r = 1; r <= r_cap; ++r) {
        if (!(s(r - 1) > 1e-14 * s(0))) break;  // the Hankel's rank
        const Eigen::VectorXd root = s.head(r).cwiseSqrt();
        const Eigen::VectorXd inv_root = root.cwiseInverse();
        RealizedEntry cand = e;
        cand.order = r;
        cand.a = inv_root.asDiagonal() * g.topLeftCorner(r, r) *
                 inv_root.asDiagonal();
        cand.b = root.cwiseProduct(v.row(0).head(r).transpose());
        cand.c = u.row(0).head(r).cwiseProduct(root.transpose());
        cand.spectral_radius = SpectralRadius(cand.a);
        if (!(cand.spectral_radius < 1.0)) {
          if (!ReflectUnstable(&cand.a)) continue;
          cand.reflected = true;
          cand.spectral_radius = SpectralRadius(cand.a);
          if (!(cand.spectral_radius < 1.0)) continue;
        }
        cand.error = MaxDeviation(cand.a, cand.b, cand.c, h) / e.scale;
        if (cand.error < best.error) best = cand;
        if (cand.error <= o.tolerance) {
          best = cand;
          met = true;
          break;
        }
      }
      if (best.order == 0) {
        out.warnings.push_back(
            "state-space realization of " + Entry(i, j) +
            ": no stable realization up to order " + std::to_string(r_cap) +
            "; the entry is left out of the memory (max |" + Entry(i, j) +
            "| = " + Num(entry_max(i, j)) + ")");
        continue;
      }
      if (!met) {
        char buf[96];
        std::snprintf(buf, sizeof(buf), "%s%s (order %d, error %.3g)",
                      above.empty() ? "" : ", ", Entry(i, j).c_str(),
                      best.order, best.error);
        above += buf;
        ++above_count;
      }
      if (best.reflected) {
        out.warnings.push_back(
            "state-space realization of " + Entry(i, j) + ": order " +
            std::to_string(best.order) +
            " had eigenvalues on or outside the unit circle; they were "
            "reflected inside (error after reflection " + Num(best.error) +
            ")");
      }
      best.a2 = best.a * best.a;
      Eigen::RowVectorXd ca = best.c * best.a;
      for (int k = 0; k < 3; ++k) {
        best.c_stage[k] = ca;
        ca = ca * best.a;
      }
      out.orders(i, j) = best.order;
      out.errors(i, j) = best.error;
      out.total_order += best.order;
      out.max_error = std::max(out.max_error, best.error);
      out.entries.push_back(std::move(best));
    }
  }

  if (above_count > 0) {
    out.warnings.push_back(
        "state-space realization: " + std::to_string(above_count) + " of " +
        std::to_string(out.entries.size()) +
        " kernel entries stay above the tolerance " + Num(o.tolerance) +
        " (state_space_tolerance) up to the maximum order " +
        std::to_string(o.max_order) + ": " + above +
        " (error: max over the lags of |L - L_hat| over sqrt(max|L_ii| "
        "max|L_jj|)); the best order is used. A kernel still large where the "
        "taper cuts it (at tau_max) needs a high order; a larger tau_max, a "
        "larger tolerance or potential.memory: convolution");
  }

  // passivity of the diagonal on 0..pi/dt
  auto sampled_damping = [&](int i, double omega) {
    // the sampled kernel itself, by the same rule
    const std::complex<double> z = std::polar(1.0, omega * dt);
    std::complex<double> zm = 1.0;
    double sum = 0.5 * kernel[0](i, i);
    for (int m = 1; m <= n; ++m) {
      zm *= z;
      sum += kernel[m](i, i) * zm.real();
    }
    return dt * sum;
  };
  for (const RealizedEntry& e : out.entries) {
    if (e.row != e.col) continue;
    const int i = e.row;
    const double l0 = kernel[0](i, i);
    double lowest = std::numeric_limits<double>::infinity();
    double lowest_omega = 0.0, largest = 0.0;
    double lowest_exact = std::numeric_limits<double>::infinity();
    for (int f = 0; f < kPassivityFrequencies; ++f) {
      const double omega = kPi / dt * f / (kPassivityFrequencies - 1);
      const double b_hat = RealizedDamping(e, l0, dt, omega);
      largest = std::max(largest, std::abs(b_hat));
      if (b_hat < lowest) {
        lowest = b_hat;
        lowest_omega = omega;
      }
      lowest_exact = std::min(lowest_exact, sampled_damping(i, omega));
    }
    out.min_damping[i] = lowest;
    out.min_damping_omega[i] = lowest_omega;
    out.min_damping_exact[i] = lowest_exact;
    if (lowest < -kPassivityTolerance * largest) {
      const double there = sampled_damping(i, lowest_omega);
      out.warnings.push_back(
          std::string("state-space realization: the approximated ") +
          kDof[i] + " kernel implies negative damping B_hat" +
          std::to_string(i + 1) + std::to_string(i + 1) + " = " +
          Num(lowest) + " at " + Num(lowest_omega) + " rad/s (" +
          Num(lowest / largest) +
          " of its largest |B_hat|); the sampled kernel gives " + Num(there) +
          " there" +
          (there < 0.0
               ? " (negative in the kernel itself: the database's damping, "
                 "not the realization)"
               : " (the realization's error: a smaller "
                 "state_space_tolerance may help)") +
          "; the memory may feed energy into " + kDof[i] +
          " at that frequency");
    }
  }
  return out;
}

std::vector<Matrix6d> RealizedKernel(const KernelRealization& realization,
                                     const Matrix6d& kernel0, int count) {
  std::vector<Matrix6d> out(std::max(count, 0), Matrix6d::Zero());
  if (count <= 0) return out;
  out[0] = kernel0;
  for (const RealizedEntry& e : realization.entries) {
    Eigen::VectorXd w = e.b;
    Eigen::VectorXd next(w.size());
    for (int m = 1; m < count; ++m) {
      out[m](e.row, e.col) = e.c.dot(w);
      next.noalias() = e.a * w;
      w.swap(next);
    }
  }
  return out;
}

}  // namespace hydrofit
