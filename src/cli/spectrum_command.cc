// `hydrofit spectrum`: Welch spectra, spectral moments, sea-state
// parameters, statistics and RAOs of a record's channels
// (include/hydrofit/spectrum_job.h, docs/spectrum.md).

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "cli/report_after.h"
#include "hydrofit/signal.h"
#include "hydrofit/spectrum_job.h"

namespace {

int Spectrum(const std::vector<std::string>& args) {
  hydrofit::cli::CommandLine cl(
      "spectrum",
      "Welch power spectral densities of a record's channels (one-sided, per "
      "rad/s: S(omega) in unit^2 s/rad as the wave spectra; per Hz multiply "
      "by 2 pi), their moments m0, m1, m2, m4, Hs = 4 sqrt(m0), Tp (peak, "
      "parabolic refinement), Tz, Tm01, and time-domain statistics (mean, "
      "std, extremes and their times, zero-up-crossing period, significant "
      "double amplitude). With --rao-input, the transfer function (RAO: "
      "amplitude and phase) and coherence of every other channel against "
      "that input. Outputs are in each channel's unit as in the record.");
  std::string record, out_dir;
  bool report = false, quiet = false;
  hydrofit::SpectrumJobOptions o;
  cl.Positional("RECORD", "record file",
                "a record file (the CSV of hydrofit simulate or record, or a "
                "measured record: docs/fit_reference.md)",
                &record);
  cl.Out(&out_dir, "DIR", "output directory (created if missing)");
  cl.List("--channels", "A,B,...",
          "the columns analysed (default: all but time)", &o.channels);
  bool segment_seconds = false, segment_samples = false;
  cl.Option("--segment", "SECONDS",
            "Welch segment length (default: 8 segments)",
            [&o, &segment_seconds](const std::string& v) {
              segment_seconds = true;
              double x = 0.0;
              if (!hydrofit::cli::ParseNumber(v, &x)) {
                return "got '" + v + "', expected a duration > 0 [s]";
              }
              if (!(x > 0.0)) return "got " + v + ", expected a duration > 0 [s]";
              o.welch.segment_duration = x;
              o.welch.segment_samples = 0;
              return std::string();
            });
  cl.Option("--segment-samples", "N",
            "the segment length in samples (instead of --segment)",
            [&o, &segment_samples](const std::string& v) {
              segment_samples = true;
              double x = 0.0;
              if (!hydrofit::cli::ParseNumber(v, &x)) {
                return "got '" + v + "', expected a whole number >= 4";
              }
              if (!(x >= 4.0 && x == std::floor(x) && x <= 1e9)) {
                return "got " + v + ", expected a whole number >= 4";
              }
              o.welch.segment_samples = static_cast<int>(x);
              o.welch.segment_duration = 0.0;
              return std::string();
            });
  cl.Number("--overlap", "F",
            "fraction shared by neighbouring segments, 0 to 0.95 (0.5)",
            &o.welch.overlap, [](double x) {
              return x >= 0.0 && x <= 0.95 ? std::string()
                                           : "a fraction from 0 to 0.95";
            });
  cl.Option("--window", "W", "hann (default), hamming or rectangular",
            [&o](const std::string& v) {
              return hydrofit::signal::ParseWindow(v, &o.welch.window)
                         ? std::string()
                         : "got '" + v + "', expected one of " +
                               hydrofit::signal::WindowNames();
            });
  cl.Option("--detrend", "D",
            "removed from each segment: none, mean (default) or linear",
            [&o](const std::string& v) {
              return hydrofit::signal::ParseDetrend(v, &o.welch.detrend)
                         ? std::string()
                         : "got '" + v + "', expected none, mean or linear";
            });
  cl.Text("--rao-input", "NAME",
          "the input channel of the RAOs (e.g. the wave elevation); writes "
          "DIR/rao.csv",
          &o.rao_input);
  cl.Number("--from", "T0", "analyse only the samples with time >= T0 [s]",
            &o.from, hydrofit::cli::AnyNumber());
  cl.Number("--to", "T1", "analyse only the samples with time <= T1 [s]",
            &o.to, hydrofit::cli::AnyNumber());
  cl.Text("--time-column", "NAME", "the column of times (time)",
          &o.time_column);
  cl.Flag("--resample",
          "resample linearly onto the mean step if the sampling is not "
          "uniform (otherwise an error)",
          &o.resample);
  cl.Quiet(&quiet);
  cl.Report(&report);
  cl.Epilog(
      "outputs (docs/spectrum.md explains every column and key):\n"
      "  DIR/spectrum.csv   omega [rad/s], frequency [Hz], S_<name> per channel\n"
      "  DIR/spectrum.json  per channel statistics and spectral parameters; the\n"
      "                     Welch settings, segments and resolution used\n"
      "  DIR/rao.csv        with --rao-input: omega, frequency, rao_<name>,\n"
      "                     phase_<name> [deg], coherence_<name> per channel\n");
  if (const auto status = cl.Parse(args)) return *status;
  if (segment_seconds && segment_samples) {
    std::fprintf(stderr, "hydrofit spectrum: --segment and --segment-samples "
                 "both given; expected one of them\n");
    return 1;
  }
  o.progress = !quiet;
  const hydrofit::SpectrumJobResult r =
      hydrofit::RunSpectrumJob(record, out_dir, o);
  std::printf(
      "hydrofit spectrum: %zu samples at %g s%s; %d segments of %g s, "
      "resolution %.4g rad/s\n",
      r.samples, r.dt, r.resampled ? " (resampled)" : "", r.welch.segments,
      r.welch.segment_duration, r.welch.delta_omega);
  std::printf("  %-24s %-8s %12s %12s %10s %10s\n", "channel", "unit", "std",
              "4 sqrt(m0)", "Tp [s]", "Tz [s]");
  for (size_t c = 0; c < r.channels.size(); ++c) {
    std::printf(
        "  %-24s %-8s %12.5g %12.5g %10.4g %10.4g\n", r.channels[c].c_str(),
        r.units[c].empty() ? "-" : r.units[c].c_str(), r.statistics[c].std,
        r.moments[c].hs, r.moments[c].tp, r.moments[c].tz);
  }
  std::printf("  spectrum: %s\n  summary:  %s\n", r.spectrum_csv.c_str(),
              r.spectrum_json.c_str());
  if (!r.rao_csv.empty()) std::printf("  rao:      %s\n", r.rao_csv.c_str());
  if (report) hydrofit::cli::ReportAfter("spectrum", out_dir);
  return 0;
}

const hydrofit::cli::Registrar kSpectrum{
    {"spectrum",
     "Welch spectra, Hs, Tp, Tz, statistics, RAOs\nand coherence; "
     "DIR/spectrum.csv,\nDIR/spectrum.json, DIR/rao.csv",
     Spectrum}};

}  // namespace
