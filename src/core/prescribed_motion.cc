// Prescribed (forced) motion: the not-a-knot cubic spline through a motion
// record's samples, or the cubic / quintic Hermite interpolant of given
// displacements, rates and accelerations (model.h, PrescribedSpline).

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "hydrofit/model.h"

namespace hydrofit {

namespace {

void CheckSamples(const std::vector<double>& times, size_t n_values) {
  const int n = static_cast<int>(times.size());
  if (n < 4 || n_values != times.size()) {
    throw std::invalid_argument("a prescribed motion needs at least 4 samples");
  }
  for (int i = 1; i < n; ++i) {
    if (!(times[i] > times[i - 1])) {
      throw std::invalid_argument("the times must increase (sample " +
                                  std::to_string(i + 1) + ")");
    }
  }
}

}  // namespace

void PrescribedSpline::Fit(std::vector<double> times,
                           std::vector<double> values) {
  const int n = static_cast<int>(times.size());
  CheckSamples(times, values.size());
  t = std::move(times);
  x = std::move(values);
  v.clear();
  a.clear();
  // M (second derivatives): interior rows
  //   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),
  // d_i = (x_{i+1} - x_i) / h_i; not-a-knot ends (third derivative
  // continuous at t_1 and t_{n-2}):
  //   h_1 M_0 - (h_0 + h_1) M_1 + h_0 M_2 = 0, and the mirror at the end.
  std::vector<double> h(n - 1), d(n - 1);
  for (int i = 0; i < n - 1; ++i) {
    h[i] = t[i + 1] - t[i];
    d[i] = (x[i + 1] - x[i]) / h[i];
  }
  std::vector<Eigen::Triplet<double>> a;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  a.emplace_back(0, 0, h[1]);
  a.emplace_back(0, 1, -(h[0] + h[1]));
  a.emplace_back(0, 2, h[0]);
  for (int i = 1; i < n - 1; ++i) {
    a.emplace_back(i, i - 1, h[i - 1]);
    a.emplace_back(i, i, 2.0 * (h[i - 1] + h[i]));
    a.emplace_back(i, i + 1, h[i]);
    b(i) = 6.0 * (d[i] - d[i - 1]);
  }
  a.emplace_back(n - 1, n - 3, h[n - 2]);
  a.emplace_back(n - 1, n - 2, -(h[n - 3] + h[n - 2]));
  a.emplace_back(n - 1, n - 1, h[n - 3]);
  Eigen::SparseMatrix<double> mat(n, n);
  mat.setFromTriplets(a.begin(), a.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(mat);
  if (lu.info() != Eigen::Success) {
    throw std::invalid_argument("the spline system is singular");
  }
  const Eigen::VectorXd sol = lu.solve(b);
  m.assign(sol.data(), sol.data() + n);
}

void PrescribedSpline::FitHermite(std::vector<double> times,
                                  std::vector<double> values,
                                  std::vector<double> rates,
                                  std::vector<double> accels) {
  CheckSamples(times, values.size());
  if (rates.size() != times.size() ||
      (!accels.empty() && accels.size() != times.size())) {
    throw std::invalid_argument(
        "the rates and accelerations need one value per sample");
  }
  t = std::move(times);
  x = std::move(values);
  v = std::move(rates);
  a = std::move(accels);
  m.clear();
}

std::vector<double> PrescribedSpline::RatesAtKnots() const {
  std::vector<double> out(t.size());
  double value, accel;
  for (size_t i = 0; i < t.size(); ++i) Evaluate(t[i], &value, &out[i], &accel);
  return out;
}

void PrescribedSpline::Evaluate(double time, double* value, double* rate,
                                double* accel) const {
  const int n = static_cast<int>(t.size());
  int i = static_cast<int>(std::upper_bound(t.begin(), t.end(), time) -
                           t.begin()) - 1;
  i = std::clamp(i, 0, n - 2);
  const double h = t[i + 1] - t[i];
  if (!v.empty()) {
    const double s = (time - t[i]) / h, s2 = s * s, s3 = s2 * s;
    const double s4 = s3 * s, s5 = s4 * s;
    const double x0 = x[i], x1 = x[i + 1], v0 = v[i], v1 = v[i + 1];
    if (a.empty()) {  // cubic Hermite of (x, v)
      *value = (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * h * v0 +
               (-2 * s3 + 3 * s2) * x1 + (s3 - s2) * h * v1;
      *rate = ((6 * s2 - 6 * s) * x0 + (-6 * s2 + 6 * s) * x1) / h +
              (3 * s2 - 4 * s + 1) * v0 + (3 * s2 - 2 * s) * v1;
      *accel = ((12 * s - 6) * x0 + (-12 * s + 6) * x1) / (h * h) +
               ((6 * s - 4) * v0 + (6 * s - 2) * v1) / h;
      return;
    }
    // quintic Hermite of (x, v, a): the basis H0 (x0), H1 (h v0), H2 (h^2
    // a0), H3 (x1), H4 (h v1), H5 (h^2 a1) and its derivatives in s
    const double a0 = a[i], a1 = a[i + 1];
    const double H0 = 1 - 10 * s3 + 15 * s4 - 6 * s5;
    const double H1 = s - 6 * s3 + 8 * s4 - 3 * s5;
    const double H2 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5);
    const double H3 = 10 * s3 - 15 * s4 + 6 * s5;
    const double H4 = -4 * s3 + 7 * s4 - 3 * s5;
    const double H5 = 0.5 * (s3 - 2 * s4 + s5);
    const double D0 = -30 * s2 + 60 * s3 - 30 * s4;
    const double D1 = 1 - 18 * s2 + 32 * s3 - 15 * s4;
    const double D2 = 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4);
    const double D3 = -D0;
    const double D4 = -12 * s2 + 28 * s3 - 15 * s4;
    const double D5 = 0.5 * (3 * s2 - 8 * s3 + 5 * s4);
    const double E0 = -60 * s + 180 * s2 - 120 * s3;
    const double E1 = -36 * s + 96 * s2 - 60 * s3;
    const double E2 = 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3);
    const double E3 = -E0;
    const double E4 = -24 * s + 84 * s2 - 60 * s3;
    const double E5 = 0.5 * (6 * s - 24 * s2 + 20 * s3);
    *value = x0 * H0 + h * v0 * H1 + h * h * a0 * H2 + x1 * H3 + h * v1 * H4 +
             h * h * a1 * H5;
    *rate = (x0 * D0 + x1 * D3) / h + v0 * D1 + v1 * D4 +
            h * (a0 * D2 + a1 * D5);
    *accel = (x0 * E0 + x1 * E3) / (h * h) + (v0 * E1 + v1 * E4) / h +
             a0 * E2 + a1 * E5;
    return;
  }
  const double a = t[i + 1] - time, b = time - t[i];
  const double ci = x[i] / h - m[i] * h / 6.0;
  const double cj = x[i + 1] / h - m[i + 1] * h / 6.0;
  *value = m[i] * a * a * a / (6.0 * h) + m[i + 1] * b * b * b / (6.0 * h) +
           ci * a + cj * b;
  *rate = -m[i] * a * a / (2.0 * h) + m[i + 1] * b * b / (2.0 * h) - ci + cj;
  *accel = (m[i] * a + m[i + 1] * b) / h;
}

}  // namespace hydrofit
