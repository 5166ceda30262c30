// The `hydrofit design` job: before a test is run, what a planned set of
// records would determine. The fit file's records (files optional) and its
// design.candidates are simulated from their cases at the parameters' start
// values; with the noise the design section states (a fraction of each
// channel's std, AR(1)-correlated or white), the information each record
// carries about the parameters is J^T Sigma^-1 J (J the Jacobian of its
// channels at the start values by automatic differentiation, Sigma the
// noise covariance: Prais-Winsten prewhitening of each channel for AR(1)).
// Its pseudo-inverse over the planned records is the predicted covariance;
// each candidate is ranked by how much it raises log det of the
// information (D-optimality) when added to the planned ones.

#ifndef HYDROFIT_DESIGN_JOB_H_
#define HYDROFIT_DESIGN_JOB_H_

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace hydrofit {

/// Predicted uncertainty of the parameters from an information matrix (in
/// the parameters' scaled variables x_i / scale_i, then back to SI).
struct DesignPrediction {
  std::vector<double> std_error;  ///< SI; NaN along undetermined directions
  Eigen::MatrixXd correlation;    ///< NaN for undetermined parameters
  int rank = 0;
  /// log det of the scaled information over its determined directions (the
  /// D-criterion; the log of the product of the nonzero eigenvalues).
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
};

/// Runs the design of fit_path into out_dir (DIR/design.json,
/// DIR/design.csv). Throws InputError for bad input (no design section, a
/// spectrum or statistics record).
DesignResult RunDesignJob(const std::string& fit_path,
                          const std::string& out_dir,
                          const DesignJobOptions& options);

namespace design_internal {

/// The information J'^T J' of the rows of `jacobian` (weighted residual
/// derivatives, white noise of unit variance after the weights) whose noise
/// is AR(1) with correlation rho within each segment [first, first + size)
/// of rows: the Prais-Winsten prewhitened rows J'_0 = J_0, J'_t = (J_t - rho
/// J_{t-1}) / sqrt(1 - rho^2).
Eigen::MatrixXd Information(const Eigen::MatrixXd& jacobian,
                            const std::vector<std::pair<int, int>>& segments,
                            double rho);

/// The prediction from an information matrix in scaled variables and the
/// parameters' scales (SI = scaled x scale).
DesignPrediction Predict(const Eigen::MatrixXd& information,
                         const std::vector<double>& scales);

}  // namespace design_internal
}  // namespace hydrofit

#endif  // HYDROFIT_DESIGN_JOB_H_
