// What `hydrofit fit` and `hydrofit compare` share between a fit file and
// the identification layer (fit.h): each record's case and model, its
// measured channels after the channel maps (in SI, inside the window), the
// parameters checked against the models; one simulation of a record at
// given values (the path the fit's residuals take); the case with values
// written in; the errors of a channel; the comparison CSV. Internal to
// src/app (fit_job.cc defines them, compare_job.cc uses them).

#ifndef HYDROFIT_APP_FIT_RECORDS_H_
#define HYDROFIT_APP_FIT_RECORDS_H_

#include <memory>
#include <functional>
#include <string>
#include <vector>

#include "app/fit_setup.h"
#include "hydrofit/case_config.h"
#include "hydrofit/fit.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/model.h"

namespace hydrofit {
namespace app_internal {

/// A record's case and model, and per channel what names it.
struct LoadedRecord {
  std::string name;
  CaseConfig case_config;               ///< as read (bases merged)
  std::unique_ptr<Model> model;         ///< built from case_config
  std::vector<QuantityInfo> quantities;  ///< per channel: spec, display unit
  std::vector<std::string> columns;     ///< per channel: the record column
  /// per channel, what its weight comes from: residuals (weight auto: the
  /// noise estimated by the fit), signal, given, noise.std, noise.calm,
  /// noise.highpass_hz, spectrum (1), none (compare)
  std::vector<std::string> weight_sources;
};

/// A fit file turned into the identification layer's types.
struct LoadedFit {
  FitConfig config;
  std::vector<LoadedRecord> loaded;      ///< per record
  std::vector<FitRecord> records;        ///< per record; models in `loaded`
  std::vector<FitParameter> parameters;  ///< in the file's order, records set
};

struct LoadFitOptions {
  /// true (hydrofit fit): the weights (weight auto needs a channel that is
  /// not constant) and the spectrum records' checks (uniform sampling,
  /// bands that hold a frequency) are done. false (hydrofit compare, which
  /// uses neither): skipped, every weight 1.
  bool fit = true;
};

/// Reads every record's case (ReadCase, BuildModel) and record file, maps
/// and windows its channels, and makes the parameters, checked against
/// every model they apply to. Throws InputError naming the fit file, the
/// line and the key path (`records[i] ('name')`, `parameters[i] ('name')`).
LoadedFit LoadFit(const FitConfig& config,
                  const LoadFitOptions& options = LoadFitOptions());

/// One simulation (double) of record `r` with the parameter values `values`
/// (SI, one per parameter), sampled at the times of `channels` plus the
/// record's time shift: the same ApplyFitParameters and SimulateChannels the
/// fit's residuals use. Throws DivergenceError.
void SimulateRecord(const LoadedFit& fit, int r,
                    const std::vector<double>& values,
                    const std::vector<RecordChannel>& channels,
                    std::vector<std::vector<double>>* simulated,
                    const std::function<void(double)>* progress = nullptr);

/// The case of record `r` with the values of the parameters that apply to
/// it written in (cd/ca of a group, a damping entry, the current, tau_max,
/// the A_inf scales, an initial displacement; a time shift is not a
/// property of the case).
CaseConfig CaseWithValues(CaseConfig c,
                          const std::vector<FitParameter>& parameters,
                          const std::vector<double>& values, int r);

/// The errors of a simulated channel against the measured one, over the
/// samples (both SI, the same length >= 1).
struct ChannelErrors {
  int samples = 0;
  double rmse = 0.0;        ///< sqrt(mean (sim - meas)^2) [SI]
  double nrmse = 0.0;       ///< rmse / (max - min of meas); 0 for a constant meas
  double r2 = 0.0;          ///< 1 - sum (sim - meas)^2 / sum (meas - mean)^2; 0 for a constant meas
  double correlation = 0.0;  ///< Pearson's r; NaN when either is constant
  double std_ratio = 0.0;   ///< std(sim) / std(meas) (population); NaN for a constant meas
  double mean_error = 0.0;  ///< mean (sim - meas) [SI]
};
ChannelErrors CompareChannel(const std::vector<double>& measured,
                             const std::vector<double>& simulated);

/// One group of simulated columns of a comparison CSV: `<column><suffix>`.
struct ComparisonSeries {
  std::string suffix;                               ///< "_before", "_simulated"
  const std::vector<std::vector<double>>* values;  ///< per channel, SI
};

/// comparison_<record>.csv: `time [s]`, then per channel
/// `<column>_measured [unit]` and one column per series, in display units
/// (deg for angles), 9 significant digits, one row per record time.
std::string ComparisonCsv(const FitRecord& record, const LoadedRecord& loaded,
                          const std::vector<ComparisonSeries>& series);

}  // namespace app_internal
}  // namespace hydrofit

#endif  // HYDROFIT_APP_FIT_RECORDS_H_
