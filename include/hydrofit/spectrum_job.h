// The `hydrofit spectrum` job: read a record (a measured record or the
// DIR/timeseries.csv of `hydrofit simulate`), and for the chosen channels
// write the Welch power spectral densities (DIR/spectrum.csv), their
// moments, sea-state parameters and the time-domain statistics
// (DIR/spectrum.json) and, with an input channel, the transfer functions
// (RAOs) and coherences of the others against it (DIR/rao.csv).
// docs/spectrum.md documents every option, column and key.
//
// Units: the record reader converts every column to SI; the outputs of a
// channel are in the unit its header gives (`pitch [deg]` gives a density
// in deg^2 s/rad and statistics in deg), so that they read like the record.

#ifndef HYDROFIT_SPECTRUM_JOB_H_
#define HYDROFIT_SPECTRUM_JOB_H_

#include <optional>
#include <string>
#include <vector>

#include "hydrofit/signal.h"

namespace hydrofit {

struct SpectrumJobOptions {
  /// Channels to analyse, by column name (without unit); empty: every
  /// column but the time column, in file order.
  std::vector<std::string> channels;
  std::string time_column = "time";  ///< the column of times
  signal::WelchOptions welch;        ///< window, segment, overlap, detrend
  std::optional<double> from;        ///< first time analysed [s]
  std::optional<double> to;          ///< last time analysed [s]
  /// The input channel of the transfer functions (e.g. a wave elevation);
  /// empty: no DIR/rao.csv. It must be one of the record's columns; it is
  /// analysed as a channel too.
  std::string rao_input;
  /// Resample linearly onto the mean step when the sampling is not
  /// uniform; otherwise such a record is an error.
  bool resample = false;
  /// Steps within this fraction of the mean step count as uniform.
  double uniform_tolerance = 1e-2;
  bool progress = true;  ///< one line on stderr before the analysis
};

/// What the job computed and wrote, per analysed channel (in order).
struct SpectrumJobResult {
  std::string spectrum_csv;           ///< DIR/spectrum.csv
  std::string spectrum_json;          ///< DIR/spectrum.json
  std::string rao_csv;                ///< DIR/rao.csv, or "" without rao_input
  std::vector<std::string> channels;  ///< names analysed
  std::vector<std::string> units;     ///< their units as in the record
  std::size_t samples = 0;            ///< samples analysed (after from/to)
  double dt = 0.0;                    ///< sampling step [s]
  bool resampled = false;             ///< the record was resampled
  signal::WelchInfo welch;            ///< the Welch settings used
  /// Per channel, in the channel's record unit.
  std::vector<signal::SpectralMoments> moments;
  std::vector<signal::SignalStatistics> statistics;
};

/// Runs the analysis of record_path into out_dir (created if missing); the
/// files are written under temporary names and renamed when complete.
/// Throws InputError naming the file, the option or column, the value and
/// what was expected: unreadable record, unknown channel or time column,
/// times that do not ascend, non-uniform sampling (without resample), a
/// from/to window with too few samples, a segment longer than the window,
/// a constant RAO input.
SpectrumJobResult RunSpectrumJob(const std::string& record_path,
                                 const std::string& out_dir,
                                 const SpectrumJobOptions& options);

}  // namespace hydrofit

#endif  // HYDROFIT_SPECTRUM_JOB_H_
