// The design job (include/hydrofit/design_job.h): the predicted standard
// errors of a planned set of records and the D-optimal ranking of
// candidate records, before any of them is made.

#include "hydrofit/design_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "app/fit_records.h"
#include "app/fit_setup.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/output.h"
#include "io/json.h"
#include "util/format.h"

namespace hydrofit {

namespace design_internal {

Eigen::MatrixXd Gram(const Eigen::MatrixXd& jacobian) {
  return jacobian.transpose() * jacobian;
}

Eigen::MatrixXd CorrelatedGram(const Eigen::MatrixXd& jacobian,
                               const std::vector<std::pair<int, int>>& segments,
                               double rho) {
  const Eigen::Index n = jacobian.cols();
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
  for (const auto& [first, size] : segments) {
    // h_t = sum_{s <= t} rho^(t - s) J_s, so that sum_{s <= t} rho^(t - s)
    // J_t^T J_s = J_t^T h_t; B = sum_t (J_t^T h_t + h_t^T J_t) - J_t^T J_t
    Eigen::RowVectorXd h = Eigen::RowVectorXd::Zero(n);
    for (int t = 0; t < size; ++t) {
      const Eigen::RowVectorXd j = jacobian.row(first + t);
      h = rho * h + j;
      const Eigen::MatrixXd jh = j.transpose() * h;
      b += jh + jh.transpose() - j.transpose() * j;
    }
  }
  return b;
}

DesignPrediction Predict(const Eigen::MatrixXd& gram,
                         const Eigen::MatrixXd& correlated,
                         const std::vector<double>& scales) {
  const Eigen::Index n = gram.rows();
  DesignPrediction out;
  out.std_error.assign(n, std::numeric_limits<double>::quiet_NaN());
  out.correlation = Eigen::MatrixXd::Constant(
      n, n, std::numeric_limits<double>::quiet_NaN());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  const Eigen::VectorXd lambda = eig.eigenvalues();  // ascending
  const Eigen::MatrixXd v = eig.eigenvectors();
  const double largest = n > 0 ? lambda(n - 1) : 0.0;
  // determined: eigenvalues above 1e-12 of the largest (singular values of
  // the weighted Jacobian above 1e-6 of its largest)
  std::vector<Eigen::Index> kept;
  std::vector<bool> determined(n, true);
  for (Eigen::Index k = 0; k < n; ++k) {
    if (largest > 0.0 && lambda(k) > 1e-12 * largest) {
      kept.push_back(k);
    } else {
      for (Eigen::Index i = 0; i < n; ++i) {
        if (std::abs(v(i, k)) > 1e-3) determined[i] = false;
      }
    }
  }
  out.rank = static_cast<int>(kept.size());
  // on the determined directions: cov = A^-1 B A^-1 (the least-squares
  // estimate's covariance under noise of correlation matrix Sigma, B =
  // J^T Sigma J; B = A for white noise), and the D-criterion
  // log det(cov^-1) = 2 log det A - log det B there
  Eigen::MatrixXd vd(n, out.rank);
  Eigen::VectorXd inverse(out.rank);
  for (int q = 0; q < out.rank; ++q) {
    vd.col(q) = v.col(kept[q]);
    inverse(q) = 1.0 / lambda(kept[q]);
    out.log_det += 2.0 * std::log(lambda(kept[q]));
  }
  const Eigen::MatrixXd bd = vd.transpose() * correlated * vd;
  if (out.rank > 0) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eb(bd);
    for (Eigen::Index q = 0; q < eb.eigenvalues().size(); ++q) {
      out.log_det -= std::log(std::max(eb.eigenvalues()(q), 1e-300));
    }
  }
  const Eigen::MatrixXd cov_d =
      inverse.asDiagonal() * bd * inverse.asDiagonal();
  const Eigen::MatrixXd cov = vd * cov_d * vd.transpose();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (determined[i]) out.std_error[i] = std::sqrt(cov(i, i)) * scales[i];
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (i == j) {
        out.correlation(i, j) = 1.0;
      } else if (determined[i] && determined[j]) {
        out.correlation(i, j) = cov(i, j) / std::sqrt(cov(i, i) * cov(j, j));
      }
    }
  }
  return out;
}

}  // namespace design_internal

namespace {

using app_internal::LoadedFit;
using app_internal::LoadFit;
using app_internal::LoadFitOptions;
using app_internal::ParameterUnit;
using app_internal::SimulateRecord;

std::string Num(double x) { return util::Num(x, 4); }

// A prediction's members: jacobian_rank, log_det, std_error by parameter,
// correlation.
json::Json PredictionJson(const DesignResult& d, const DesignPrediction& p) {
  return {{"jacobian_rank", p.rank},
          {"log_det", json::Number(p.log_det)},
          {"std_error", json::NamedNumbers(d.parameters, p.std_error)},
          {"correlation", json::Matrix(p.correlation)}};
}

}  // namespace

DesignResult RunDesignJob(const std::string& fit_path,
                          const std::string& out_dir,
                          const DesignJobOptions& options) {
  FitReadOptions read;
  read.allow_no_file = true;
  read.overrides = options.overrides;
  FitConfig fc = ReadFitConfig(fit_path, read);
  if (!fc.design) {
    throw InputError(fit_path +
                     ": design: missing; expected a design section {noise, "
                     "noise_correlation, candidates} saying what noise the "
                     "planned records will carry (docs/design.md)");
  }
  const FitDesignConfig design = *fc.design;
  const size_t planned = fc.records.size();
  fc.records.insert(fc.records.end(), design.candidates.begin(),
                    design.candidates.end());
  for (const FitRecordConfig& rc : fc.records) {
    if (rc.residual != ResidualKind::kTimeSeries) {
      throw InputError(fit_path + ":" + std::to_string(rc.line) + ": record '" +
                       rc.name + "': residual " +
                       (rc.residual == ResidualKind::kSpectrum ? "spectrum"
                                                               : "statistics") +
                       "; expected time_series records (the design's noise "
                       "model is one of samples)");
    }
  }
  MakeDirectories(out_dir);
  // one run at a time in this directory (another is refused, not mixed in)
  DirectoryLock directory_lock(out_dir, "design");
  LoadFitOptions lo;
  lo.fit = false;  // no weights from the (absent) measurements
  LoadedFit lf = LoadFit(fc, lo);
  const std::vector<FitParameter>& params = lf.parameters;
  const size_t n = params.size();

  DesignResult out;
  for (const FitParameter& p : params) {
    out.parameters.push_back(p.name);
    out.units.push_back(ParameterUnit(p));
    out.start.push_back(p.start);
  }
  for (size_t r = 0; r < planned; ++r) out.planned.push_back(fc.records[r].name);

  // the responses at the start values, and the weights 1 / noise std
  for (size_t r = 0; r < lf.records.size(); ++r) {
    if (options.progress) {
      std::fprintf(stderr, "design: simulating %s\n", lf.records[r].name.c_str());
    }
    std::vector<std::vector<double>> sim;
    SimulateRecord(lf, static_cast<int>(r), out.start, lf.records[r].channels,
                   &sim);
    for (size_t c = 0; c < sim.size(); ++c) {
      RecordChannel& ch = lf.records[r].channels[c];
      ch.value = sim[c];
      const FitChannelConfig& cc = fc.records[r].channels[c];
      double sigma = 0.0;
      if (cc.noise_std) {
        sigma = *cc.noise_std;
      } else {
        ChannelStats stats;
        for (double v : sim[c]) stats.Add(v);
        // a response below 1e-9 (SI) of max(1, |mean|) is round-off (the
        // TLP's sway in head seas, 1e-14 m), whose "noise" would pretend to
        // determine the parameters
        if (!(stats.std() > 1e-9 * std::max(1.0, std::abs(stats.mean())))) {
          throw InputError(
              fit_path + ":" + std::to_string(cc.line) + ": record '" +
              fc.records[r].name + "', channel '" + cc.column +
              "': the response simulated at the start values does not move "
              "in the window (std " + Num(stats.std()) +
              " SI: round-off), so noise as a fraction of its std means "
              "nothing; expected a channel that moves, or noise: {std: V} "
              "for it");
        }
        sigma = design.noise * stats.std();
      }
      ch.weight = 1.0 / sigma;
    }
  }
  if (options.progress) {
    std::fprintf(stderr, "design: the Jacobian of %zu records at the start "
                 "values\n", lf.records.size());
  }
  Eigen::MatrixXd jac =
      FitJacobian(lf.records, params, out.start, /*numeric=*/false);
  const std::vector<double> scales = ParameterScales(params);
  for (size_t i = 0; i < n; ++i) jac.col(i) *= scales[i];
  // per record, J^T J and J^T Sigma J of its channels (records are
  // independent, so both add over records)
  std::vector<Eigen::MatrixXd> gram, correlated;
  int row = 0;
  for (const FitRecord& fr : lf.records) {
    std::vector<std::pair<int, int>> segments;
    int first = 0;
    for (const RecordChannel& ch : fr.channels) {
      segments.emplace_back(first, static_cast<int>(ch.time.size()));
      first += static_cast<int>(ch.time.size());
    }
    const Eigen::MatrixXd j = jac.middleRows(row, first);
    gram.push_back(design_internal::Gram(j));
    correlated.push_back(
        design.noise_correlation > 0.0
            ? design_internal::CorrelatedGram(j, segments,
                                              design.noise_correlation)
            : gram.back());
    row += first;
  }
  Eigen::MatrixXd planned_info = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd planned_b = Eigen::MatrixXd::Zero(n, n);
  for (size_t r = 0; r < planned; ++r) {
    planned_info += gram[r];
    planned_b += correlated[r];
  }
  out.prediction = design_internal::Predict(planned_info, planned_b, scales);
  for (size_t r = planned; r < gram.size(); ++r) {
    DesignCandidate c;
    c.name = fc.records[r].name;
    c.with = design_internal::Predict(planned_info + gram[r],
                                      planned_b + correlated[r], scales);
    c.log_det_gain = c.with.rank == out.prediction.rank
                         ? c.with.log_det - out.prediction.log_det
                         : std::numeric_limits<double>::quiet_NaN();
    out.candidates.push_back(c);
  }
  std::stable_sort(out.candidates.begin(), out.candidates.end(),
                   [](const DesignCandidate& a, const DesignCandidate& b) {
                     if (a.with.rank != b.with.rank) return a.with.rank > b.with.rank;
                     return a.with.log_det > b.with.log_det;
                   });

  // in words
  const DesignPrediction& p = out.prediction;
  if (p.rank < static_cast<int>(n)) {
    // no effect at all (a zero column of the information), or only in
    // combination with others
    const double largest = planned_info.diagonal().maxCoeff();
    std::string none, combined;
    for (size_t i = 0; i < n; ++i) {
      if (!std::isnan(p.std_error[i])) continue;
      std::string& list = planned_info(i, i) <= 1e-12 * largest ? none : combined;
      list += (list.empty() ? "" : ", ") + params[i].name;
    }
    std::string what;
    if (!none.empty()) what += none + " no effect on the planned channels";
    if (!combined.empty()) {
      what += (what.empty() ? "" : "; ") + combined + " only in combination";
    }
    out.warnings.push_back(
        "the planned records cannot determine every parameter (Jacobian rank " +
        std::to_string(p.rank) + " of " + std::to_string(n) + "): " + what +
        "; add a record or channel that separates them" +
        (out.candidates.empty() ? "" : " (see the candidates' ranks)"));
  }
  for (size_t i = 0; i < n; ++i) {
    if (std::isfinite(p.std_error[i]) &&
        1.96 * p.std_error[i] > std::abs(out.start[i])) {
      out.warnings.push_back(
          params[i].name + ": predicted 95 % interval +-" +
          Num(1.96 * p.std_error[i]) + " " + out.units[i] +
          " is wider than its start value " + Num(out.start[i]) +
          ": the planned records would not determine it well");
    }
    for (size_t j = i + 1; j < n; ++j) {
      if (std::abs(p.correlation(i, j)) > 0.95) {
        out.warnings.push_back(
            params[i].name + " and " + params[j].name +
            " would be correlated (" + Num(p.correlation(i, j)) +
            "): the planned records would hardly tell them apart");
      }
    }
  }

  // design.json
  const std::filesystem::path dir(out_dir);
  json::Json parameters = json::Json::array();
  for (size_t i = 0; i < n; ++i) {
    parameters.push_back({{"name", params[i].name},
                          {"unit", out.units[i]},
                          {"start", json::Number(out.start[i])},
                          {"predicted_std_error", json::Number(p.std_error[i])}});
  }
  // the planned records, then the prediction's members
  json::Json planned_json = {{"records", json::Json(out.planned)}};
  planned_json.update(PredictionJson(out, p));
  json::Json candidates = json::Json::array();
  for (size_t k = 0; k < out.candidates.size(); ++k) {
    const DesignCandidate& c = out.candidates[k];
    candidates.push_back({{"rank", k + 1},
                          {"name", c.name},
                          {"log_det_gain", json::Number(c.log_det_gain)},
                          {"with", PredictionJson(out, c.with)}});
  }
  const json::Json js = {{"hydrofit_version", HYDROFIT_VERSION},
                         {"fit_file", fit_path},
                         {"overrides", json::Overrides(options.overrides)},
                         {"noise", json::Number(design.noise)},
                         {"noise_correlation",
                          json::Number(design.noise_correlation)},
                         {"parameters", parameters},
                         {"planned", planned_json},
                         {"candidates", candidates},
                         {"warnings", json::Json(out.warnings)}};
  out.design_json = (dir / "design.json").string();
  WriteFileAtomically(out.design_json, json::Dump(js));

  // design.csv: the planned set, then each candidate added to it
  std::ostringstream csv;
  csv << std::setprecision(8);
  csv << "rank,set,jacobian_rank,log_det_gain [-]";
  for (size_t i = 0; i < n; ++i) {
    csv << ",se_" << params[i].name << " [" << out.units[i] << "]";
  }
  csv << "\n";
  auto row_of = [&](const std::string& rank, const std::string& set,
                    const DesignPrediction& q, double gain) {
    csv << rank << "," << set << "," << q.rank << ","
        << (std::isfinite(gain) ? json::NumberText(gain) : "");
    for (size_t i = 0; i < n; ++i) {
      csv << "," << (std::isfinite(q.std_error[i]) ? json::NumberText(q.std_error[i]) : "");
    }
    csv << "\n";
  };
  row_of("0", "planned", p, 0.0);
  for (size_t k = 0; k < out.candidates.size(); ++k) {
    row_of(std::to_string(k + 1), "planned + " + out.candidates[k].name,
           out.candidates[k].with, out.candidates[k].log_det_gain);
  }
  out.design_csv = (dir / "design.csv").string();
  WriteFileAtomically(out.design_csv, csv.str());
  directory_lock.Publish();  // the set is complete
  return out;
}

}  // namespace hydrofit
