// The radiation kernel L(tau) from the damping of a hydrodynamic database,
// and the infinite-frequency added mass by Ogilvie's relation (see
// include/hydrofit/radiation.h for the method and its assumptions).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/radiation.h"
#include "radiation/filon.h"
#include "util/format.h"

namespace hydrofit {
namespace {

using radiation_internal::KernelTransforms;
using radiation_internal::Moments;
using radiation_internal::SymmetricMoments;

constexpr double kPi = 3.14159265358979323846;
// A warning is raised when the tail carries more than this share of
// int B_jj dw, and when B_jj(w_1) exceeds this fraction of its maximum
// (the ramp from B(0) = 0 then matters).
constexpr double kTailShareWarning = 0.01;
constexpr double kLowFrequencyWarning = 0.10;

std::string Num(double v, int significant = 4) {
  return util::Num(v, significant);
}

std::string Entry(const char* name, int i, int j) {
  return std::string(name) + std::to_string(i + 1) + std::to_string(j + 1);
}

void CheckInputs(const HydroDatabase& db, const KernelOptions& o) {
  const std::string where = "ComputeRadiationKernel(" + db.source + "): ";
  auto bad = [&](const std::string& what, double v, const std::string& exp) {
    throw InputError(where + what + " = " + Num(v, 6) + "; expected " +
                     exp);
  };
  if (!(o.dt > 0.0) || !std::isfinite(o.dt)) {
    bad("option dt", o.dt, "a time step > 0 [s]");
  }
  if (!(o.tau_extent >= o.dt) || !std::isfinite(o.tau_extent)) {
    bad("option tau_extent", o.tau_extent, "an extent >= dt [s]");
  }
  // the lag count in double first: --extent 1e9 overflowed it ("2 lags"),
  // and 1e6 / 1e-7 took gigabytes
  constexpr double kMaxLags = 1e5;
  if (!(o.tau_extent / o.dt <= kMaxLags)) {
    throw InputError(where + "option tau_extent / dt = " +
                     Num(o.tau_extent, 6) + " s / " + Num(o.dt, 6) +
                     " s = " + Num(o.tau_extent / o.dt, 6) +
                     " lags; expected at most " + Num(kMaxLags, 6) +
                     " (a shorter extent or a longer step: irf --extent, "
                     "--dt; potential.kernel_extent, kernel_dt)");
  }
  if (!(o.cutoff_factor > 1.0) || !std::isfinite(o.cutoff_factor)) {
    bad("option cutoff_factor", o.cutoff_factor,
        "a factor > 1 (cut-off frequency over the last database frequency)");
  }
  if (db.omega.empty()) {
    throw InputError(where +
                     "the database has no finite frequencies; expected the "
                     "damping at one or more frequencies");
  }
  if (db.damping.size() != db.omega.size() ||
      db.added_mass.size() != db.omega.size()) {
    throw InputError(where + "the database has " +
                     std::to_string(db.omega.size()) + " frequencies but " +
                     std::to_string(db.added_mass.size()) + " added-mass and " +
                     std::to_string(db.damping.size()) +
                     " damping matrices; expected one of each per frequency");
  }
  for (size_t f = 0; f < db.omega.size(); ++f) {
    const bool ascending = f == 0 || db.omega[f] > db.omega[f - 1];
    if (!(db.omega[f] > 0.0) || !std::isfinite(db.omega[f]) || !ascending) {
      bad("omega[" + std::to_string(f) + "]", db.omega[f],
          "finite frequencies > 0 [rad/s], strictly ascending");
    }
    if (!db.damping[f].allFinite() || !db.added_mass[f].allFinite()) {
      bad("a non-finite coefficient at omega", db.omega[f],
          "finite added mass and damping");
    }
  }
}

// B(w) as Filon pieces: linear segments from (0, 0) through the database
// frequencies, then the cubic tail; each piece a polynomial in u = w - c.
struct Piece {
  double center = 0.0, half_width = 0.0;
  Matrix6d p0 = Matrix6d::Zero(), p1 = Matrix6d::Zero(), p2 = Matrix6d::Zero(),
           p3 = Matrix6d::Zero();
  bool higher_order = false;  // p2, p3 used
};

}  // namespace

RadiationKernel ComputeRadiationKernel(const HydroDatabase& db,
                                       const KernelOptions& o) {
  CheckInputs(db, o);
  const size_t nf = db.omega.size();
  RadiationKernel out;
  KernelMetadata& meta = out.metadata;
  meta.source = db.source;

  // nodes: (0, 0), then the database
  std::vector<double> w(nf + 1, 0.0);
  std::vector<Matrix6d> b(nf + 1, Matrix6d::Zero());
  for (size_t f = 0; f < nf; ++f) {
    w[f + 1] = db.omega[f];
    b[f + 1] = db.damping[f];
  }
  std::vector<Piece> pieces;
  Matrix6d last_slope;  // dB/dw at w_N of the interpolant
  if (o.interpolation == DampingInterpolation::kLinear || nf < 2) {
    for (size_t k = 0; k < nf; ++k) {
      Piece p;
      p.center = 0.5 * (w[k] + w[k + 1]);
      p.half_width = 0.5 * (w[k + 1] - w[k]);
      p.p0 = 0.5 * (b[k] + b[k + 1]);
      p.p1 = (b[k + 1] - b[k]) / (w[k + 1] - w[k]);
      pieces.push_back(p);
    }
    last_slope = pieces.back().p1;
  } else {
    // quadratics through nodes (k, k+1, k+2) on [w_k, w_k+2], k even; a last
    // odd interval [w_N-1, w_N] takes the quadratic through (N-2, N-1, N)
    auto quadratic = [&](size_t n0, double lo, double hi) {
      const double x0 = w[n0], x1 = w[n0 + 1], x2 = w[n0 + 2];
      const Matrix6d f01 = (b[n0 + 1] - b[n0]) / (x1 - x0);
      const Matrix6d f12 = (b[n0 + 2] - b[n0 + 1]) / (x2 - x1);
      const Matrix6d f012 = (f12 - f01) / (x2 - x0);
      Piece p;
      p.center = 0.5 * (lo + hi);
      p.half_width = 0.5 * (hi - lo);
      const double u0 = x0 - p.center, u1 = x1 - p.center;
      // p = b0 + f01 (u - u0) + f012 (u - u0) (u - u1)
      p.p0 = b[n0] - u0 * f01 + (u0 * u1) * f012;
      p.p1 = f01 - (u0 + u1) * f012;
      p.p2 = f012;
      p.higher_order = true;
      pieces.push_back(p);
      const double un = w[nf] - p.center;
      return Matrix6d(p.p1 + (2.0 * un) * p.p2);
    };
    size_t k = 0;
    for (; k + 2 <= nf; k += 2) last_slope = quadratic(k, w[k], w[k + 2]);
    if (k < nf) last_slope = quadratic(nf - 2, w[nf - 1], w[nf]);
  }

  // the tail: Hermite cubic from (w_N, B_N, m) to (w_c, 0, 0), m limited
  const double wn = w[nf], wc = o.cutoff_factor * wn, hc = wc - wn;
  meta.omega_first = db.omega.front();
  meta.omega_last = wn;
  meta.omega_cutoff = wc;
  Matrix6d tail_integral = Matrix6d::Zero();
  {
    Piece p;
    p.higher_order = true;
    p.center = 0.5 * (wn + wc);
    p.half_width = 0.5 * hc;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const double y0 = b[nf](i, j);
        double m = last_slope(i, j);
        const double secant = -y0 / hc;
        if (y0 == 0.0) {
          m = 0.0;
        } else if (m * secant <= 0.0) {
          if (m != 0.0) ++meta.tail_slopes_limited;
          if (i == j && m * y0 > 0.0) {
            meta.warnings.push_back(
                Entry("B", i, j) +
                " is still moving away from zero at the "
                "last frequency " +
                Num(wn) + " rad/s (slope " + Num(m) +
                "): the database does not resolve its decay, the tail to " +
                Num(wc) + " rad/s is a guess");
          }
          m = 0.0;
        } else if (std::abs(m) > 3.0 * std::abs(secant)) {
          ++meta.tail_slopes_limited;
          m = 3.0 * secant;
        }
        // p(t) = a0 + a1 t + a2 t^2 + a3 t^3, t = (w - w_N) / hc
        const double a0 = y0, a1 = hc * m, a2 = -3.0 * y0 - 2.0 * hc * m,
                     a3 = 2.0 * y0 + hc * m;
        // in v = t - 1/2, then u = hc v
        const double b0 = a0 + a1 / 2.0 + a2 / 4.0 + a3 / 8.0;
        const double b1 = a1 + a2 + 0.75 * a3;
        const double b2 = a2 + 1.5 * a3;
        const double b3 = a3;
        p.p0(i, j) = b0;
        p.p1(i, j) = b1 / hc;
        p.p2(i, j) = b2 / (hc * hc);
        p.p3(i, j) = b3 / (hc * hc * hc);
        tail_integral(i, j) = hc * (y0 / 2.0 + hc * m / 12.0);
      }
    }
    pieces.push_back(p);
  }
  // resolution in lag of the sampled damping
  double spacing_lo = 0.0;
  for (size_t k = 1; k < nf; ++k) {
    const double dw = db.omega[k] - db.omega[k - 1];
    if (dw > meta.max_frequency_spacing) {
      meta.max_frequency_spacing = dw;
      spacing_lo = db.omega[k - 1];
    }
  }
  if (meta.max_frequency_spacing > 0.0) {
    meta.tau_resolved = 2.0 * kPi / meta.max_frequency_spacing;
    const double resolved = o.interpolation == DampingInterpolation::kQuadratic
                                ? 0.5 * meta.tau_resolved
                                : meta.tau_resolved;
    if (o.tau_extent > resolved) {
      meta.warnings.push_back(
          "the database frequencies are " + Num(meta.max_frequency_spacing) +
          " rad/s apart between " + Num(spacing_lo) + " and " +
          Num(spacing_lo + meta.max_frequency_spacing) +
          " rad/s: the kernel past " + Num(resolved) + " s (< tau_extent " +
          Num(o.tau_extent) + " s) may hold interpolation echoes");
    }
  }
  if (meta.tail_slopes_limited > 0) {
    meta.warnings.push_back(
        std::to_string(meta.tail_slopes_limited) +
        " entries had their tail slope limited to keep the cubic tail "
        "monotone between B(w_N) and 0");
  }

  // scales, negative damping, tail shares, the low-frequency ramp
  Matrix6d b_max = Matrix6d::Zero(), a_max = Matrix6d::Zero();
  for (size_t f = 0; f < nf; ++f) {
    b_max = b_max.cwiseMax(db.damping[f].cwiseAbs());
    a_max = a_max.cwiseMax(db.added_mass[f].cwiseAbs());
  }
  for (int j = 0; j < 6; ++j) {
    int count = 0;
    double worst = 0.0, worst_w = 0.0;
    for (size_t f = 0; f < nf; ++f) {
      const double v = db.damping[f](j, j);
      if (v < 0.0) {
        ++count;
        if (v < worst) {
          worst = v;
          worst_w = db.omega[f];
        }
      }
    }
    if (count > 0) {
      meta.negative_damping_count += count;
      const double rel = b_max(j, j) > 0.0 ? worst / b_max(j, j) : 0.0;
      // modes have different units: the worst is the most negative fraction
      if (meta.most_negative_mode == 0 ||
          rel < meta.most_negative_damping_relative) {
        meta.most_negative_damping = worst;
        meta.most_negative_damping_relative = rel;
        meta.most_negative_mode = j + 1;
        meta.most_negative_omega = worst_w;
      }
      meta.warnings.push_back(
          Entry("B", j, j) + " < 0 at " + std::to_string(count) + " of " +
          std::to_string(nf) + " frequencies (most negative " + Num(worst) +
          " at " + Num(worst_w) + " rad/s, " + Num(100.0 * rel, 3) +
          " % of max |" + Entry("B", j, j) +
          "|); used as given (BEM noise where the damping is nearly zero)");
    }
    if (b_max(j, j) > 0.0) {
      double body = 0.0;  // trapezoid = exact integral of the linear pieces
      for (size_t k = 0; k < nf; ++k) {
        body += 0.5 * (b[k](j, j) + b[k + 1](j, j)) * (w[k + 1] - w[k]);
      }
      const double total = body + tail_integral(j, j);
      meta.tail_share[j] =
          total != 0.0 ? std::abs(tail_integral(j, j) / total) : 0.0;
      if (meta.tail_share[j] > kTailShareWarning) {
        meta.warnings.push_back(
            "the tail past w_N = " + Num(wn) + " rad/s carries " +
            Num(100.0 * meta.tail_share[j], 3) + " % of int " +
            Entry("B", j, j) +
            " dw: the database may end before the damping has decayed");
      }
      const double first = std::abs(db.damping.front()(j, j));
      if (first > kLowFrequencyWarning * b_max(j, j)) {
        meta.warnings.push_back(
            Entry("B", j, j) + "(w_1 = " + Num(meta.omega_first) +
            " rad/s) is " + Num(100.0 * first / b_max(j, j), 3) +
            " % of its maximum: the straight line from B(0) = 0 matters (a "
            "3D floating body has B -> 0 as w -> 0; a 2D section does not)");
      }
    }
  }

  meta.integration =
      std::string("Filon: B piecewise ") +
      (o.interpolation == DampingInterpolation::kQuadratic
           ? "quadratic (pairs of intervals)"
           : "linear") +
      " in omega on the database frequencies, each piece times cos(omega "
      "tau) integrated exactly (series moments for small omega tau); "
      "transforms of L by the classical Filon rule (piecewise quadratic on "
      "the tau grid), truncated at tau_max = " +
      Num(o.tau_extent) + " s";
  meta.tail =
      "cubic Hermite from B(w_N) with the interpolant's slope there (limited "
      "to keep it monotone) to B = 0 with zero slope at w_c = " +
      Num(o.cutoff_factor) + " w_N = " + Num(wc) + " rad/s; B = 0 beyond";
  meta.low_frequency =
      "B(0) = 0 (WAMIT gives no zero-frequency damping; B -> 0 as w -> 0 for "
      "a floating body in 3D), straight line to B(w_1 = " +
      Num(meta.omega_first) + " rad/s)";

  // the kernel
  const int n_tau =
      std::max(1, static_cast<int>(std::lround(o.tau_extent / o.dt)));
  out.dt = o.dt;
  out.tau.resize(n_tau + 1);
  out.kernel.assign(n_tau + 1, Matrix6d::Zero());
  for (int n = 0; n <= n_tau; ++n) {
    const double tau = n * o.dt;
    out.tau[n] = tau;
    Matrix6d sum = Matrix6d::Zero();
    for (const Piece& p : pieces) {
      const SymmetricMoments m = Moments(tau, p.half_width);
      const double cs = std::cos(tau * p.center), sn = std::sin(tau * p.center);
      if (p.higher_order) {
        sum +=
            cs * (m.c0 * p.p0 + m.c2 * p.p2) - sn * (m.s1 * p.p1 + m.s3 * p.p3);
      } else {
        sum += (cs * m.c0) * p.p0 - (sn * m.s1) * p.p1;
      }
    }
    out.kernel[n] = (2.0 / kPi) * sum;
  }

  // Ogilvie at every database frequency
  out.ogilvie_omega = db.omega;
  out.added_mass_infinite_per_frequency.resize(nf);
  Matrix6d mean = Matrix6d::Zero();
  for (size_t f = 0; f < nf; ++f) {
    Matrix6d cos_part, sin_over_s;
    KernelTransforms(out.kernel, o.dt, db.omega[f], &cos_part, &sin_over_s);
    out.added_mass_infinite_per_frequency[f] = db.added_mass[f] + sin_over_s;
    mean += out.added_mass_infinite_per_frequency[f];
  }
  mean /= static_cast<double>(nf);
  Matrix6d var = Matrix6d::Zero();
  for (size_t f = 0; f < nf; ++f) {
    const Matrix6d d = out.added_mass_infinite_per_frequency[f] - mean;
    var += d.cwiseProduct(d);
  }
  out.added_mass_infinite = mean;
  out.added_mass_infinite_std = (var / static_cast<double>(nf)).cwiseSqrt();
  if (db.added_mass_infinite) {
    out.added_mass_infinite_database = *db.added_mass_infinite;
    Matrix6d rel = Matrix6d::Zero();
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (a_max(i, j) > 0.0) {
          rel(i, j) =
              (mean(i, j) - (*db.added_mass_infinite)(i, j)) / a_max(i, j);
        }
      }
    }
    out.added_mass_infinite_relative_difference = rel;
  }
  return out;
}

}  // namespace hydrofit
