// The `hydrofit design` job: before a test is run, what a planned set of
// records would determine. The fit file's records (files optional) and its
// design.candidates are simulated from their cases at the parameters' start
// values; with the noise the design section states (a fraction of each
// channel's std, AR(1)-correlated or white), the information each record
// carries: A = J^T J and B = J^T Sigma J (J the Jacobian of its channels
// at the start values by automatic differentiation, weighted by 1 / the
// noise std; Sigma the noise's correlation, AR(1) within each channel).
// The predicted covariance is that of the least-squares estimate hydrofit
// fit computes, A^+ B A^+ over the planned records (A^+ for white noise);
// each candidate is ranked by how much it raises log det of the inverse
// covariance (D-optimality) when added to the planned ones.

#ifndef HYDROFIT_DESIGN_JOB_H_
#define HYDROFIT_DESIGN_JOB_H_

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "hydrofit/overrides.h"

namespace hydrofit {

/// Predicted uncertainty of the parameters from an information matrix (in
/// the parameters' scaled variables x_i / scale_i, then back to SI).
struct DesignPrediction {
  std::vector<double> std_error;  ///< SI; NaN along undetermined directions
  Eigen::MatrixXd correlation;    ///< NaN for undetermined parameters
  int rank = 0;
  /// log det of the inverse predicted covariance (scaled variables) over
  /// the determined directions, the D-criterion: log det of J^T J for white
  /// noise, 2 log det A - log det B with correlated noise.
  double log_det = 0.0;
};

struct DesignCandidate {
  std::string name;
  DesignPrediction with;  ///< planned records plus this one
  /// with.log_det - the planned records' log_det (at equal rank), the
  /// D-optimality gain; candidates are listed by rank, then by it.
  double log_det_gain = 0.0;
};

struct DesignResult {
  std::vector<std::string> parameters;
  std::vector<std::string> units;
  std::vector<double> start;  ///< SI, where the design is evaluated
  std::vector<std::string> planned;  ///< record names
  DesignPrediction prediction;       ///< planned records alone
  std::vector<DesignCandidate> candidates;  ///< best first
  std::vector<std::string> warnings;
  std::string design_json, design_csv;  ///< paths written
};

struct DesignJobOptions {
  bool progress = true;
  /// The command line's --set KEY.PATH=VALUE on the fit file's keys, in order
  /// (overrides.h).
  std::vector<KeyOverride> overrides;
};

/// Runs the design of fit_path into out_dir (DIR/design.json,
/// DIR/design.csv). Throws InputError for bad input (no design section, a
/// spectrum or statistics record).
DesignResult RunDesignJob(const std::string& fit_path,
                          const std::string& out_dir,
                          const DesignJobOptions& options);

namespace design_internal {

/// J^T J of the rows of `jacobian` (weighted residual derivatives: unit
/// noise variance after the weights).
Eigen::MatrixXd Gram(const Eigen::MatrixXd& jacobian);

/// J^T Sigma J with Sigma the AR(1) correlation, rho^|s - t| between rows
/// s and t of one segment [first, first + size) (a channel), 0 across
/// segments: by the recursion h_t = rho h_{t-1} + J_t, O(rows) work.
Eigen::MatrixXd CorrelatedGram(const Eigen::MatrixXd& jacobian,
                               const std::vector<std::pair<int, int>>& segments,
                               double rho);

/// The prediction for the least-squares estimate hydrofit fit computes
/// (which weights the samples as independent): covariance A^+ B A^+ with A
/// = J^T J and B = J^T Sigma J (B = A for white noise), in scaled
/// variables, mapped back to SI by the parameters' scales.
DesignPrediction Predict(const Eigen::MatrixXd& gram,
                         const Eigen::MatrixXd& correlated,
                         const std::vector<double>& scales);

}  // namespace design_internal
}  // namespace hydrofit

#endif  // HYDROFIT_DESIGN_JOB_H_
