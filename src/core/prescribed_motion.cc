// Prescribed (forced) motion: the not-a-knot cubic spline through a motion
// record's samples, and its building from a case's motion section.

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "hydrofit/model.h"

namespace hydrofit {

void PrescribedSpline::Fit(std::vector<double> times,
                           std::vector<double> values) {
  const int n = static_cast<int>(times.size());
  if (n < 4 || values.size() != times.size()) {
    throw std::invalid_argument("a prescribed motion needs at least 4 samples");
  }
  for (int i = 1; i < n; ++i) {
    if (!(times[i] > times[i - 1])) {
      throw std::invalid_argument("the times must increase (sample " +
                                  std::to_string(i + 1) + ")");
    }
  }
  t = std::move(times);
  x = std::move(values);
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

void PrescribedSpline::Evaluate(double time, double* value, double* rate,
                                double* accel) const {
  const int n = static_cast<int>(t.size());
  int i = static_cast<int>(std::upper_bound(t.begin(), t.end(), time) -
                           t.begin()) - 1;
  i = std::clamp(i, 0, n - 2);
  const double h = t[i + 1] - t[i];
  const double a = t[i + 1] - time, b = time - t[i];
  const double ci = x[i] / h - m[i] * h / 6.0;
  const double cj = x[i + 1] / h - m[i + 1] * h / 6.0;
  *value = m[i] * a * a * a / (6.0 * h) + m[i + 1] * b * b * b / (6.0 * h) +
           ci * a + cj * b;
  *rate = -m[i] * a * a / (2.0 * h) + m[i + 1] * b * b / (2.0 * h) - ci + cj;
  *accel = (m[i] * a + m[i + 1] * b) / h;
}

}  // namespace hydrofit
