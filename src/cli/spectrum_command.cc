// `hydrofit spectrum`: Welch spectra, spectral moments, sea-state
// parameters, statistics and RAOs of a record's channels
// (include/hydrofit/spectrum_job.h, docs/spectrum.md).

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_registry.h"
#include "cli/report_after.h"
#include "hydrofit/signal.h"
#include "hydrofit/spectrum_job.h"

namespace {

const char kSpectrumHelp[] =
    "usage: hydrofit spectrum RECORD --out DIR [--channels A,B,...]\n"
    "                         [--segment SECONDS | --segment-samples N]\n"
    "                         [--overlap F] [--window "
    "hann|hamming|rectangular]\n"
    "                         [--detrend none|mean|linear] [--rao-input NAME]\n"
    "                         [--from T0] [--to T1] [--time-column NAME]\n"
    "                         [--resample] [--quiet]\n"
    "\n"
    "Welch power spectral densities of a record's channels (one-sided,\n"
    "per rad/s: S(omega) in unit^2 s/rad as the wave spectra; per Hz\n"
    "multiply by 2 pi), their moments m0, m1, m2, m4, Hs = 4 sqrt(m0),\n"
    "Tp (peak, parabolic refinement), Tz, Tm01, and time-domain statistics\n"
    "(mean, std, extremes and their times, zero-up-crossing period,\n"
    "significant double amplitude). With --rao-input, the transfer function\n"
    "(RAO: amplitude and phase) and coherence of every other channel\n"
    "against that input. Outputs are in each channel's unit as in the record.\n"
    "\n"
    "arguments:\n"
    "  RECORD             a record file (the CSV of hydrofit simulate or\n"
    "                     record, or a measured record: "
    "docs/fit_reference.md)\n"
    "  --out DIR          output directory (created if missing)\n"
    "  --channels A,B     the columns analysed (default: all but time)\n"
    "  --segment SECONDS  Welch segment length (default: 8 segments)\n"
    "  --segment-samples N  the same in samples\n"
    "  --overlap F        fraction shared by neighbouring segments, 0 to 0.95\n"
    "                     (0.5)\n"
    "  --window W         hann (default), hamming or rectangular\n"
    "  --detrend D        removed from each segment: none, mean (default),\n"
    "                     linear\n"
    "  --rao-input NAME   the input channel of the RAOs (e.g. the wave\n"
    "                     elevation); writes DIR/rao.csv\n"
    "  --from T0, --to T1 analyse only the samples with T0 <= time <= T1 [s]\n"
    "  --time-column NAME the column of times (time)\n"
    "  --resample         resample linearly onto the mean step if the\n"
    "                     sampling is not uniform (otherwise an error)\n"
    "  --quiet            no progress line on stderr\n"
    "  --report           also write DIR/report.html and DIR/plots/*.png (as\n"
    "                     'hydrofit report DIR'; plots need gnuplot)\n"
    "\n"
    "outputs (docs/spectrum.md explains every column and key):\n"
    "  DIR/spectrum.csv   omega [rad/s], frequency [Hz], S_<name> per channel\n"
    "  DIR/spectrum.json  per channel statistics and spectral parameters; the\n"
    "                     Welch settings, segments and resolution used\n"
    "  DIR/rao.csv        with --rao-input: omega, frequency, rao_<name>,\n"
    "                     phase_<name> [deg], coherence_<name> per channel\n";

bool ParseNumber(const std::string& flag, const std::string& text, double* x) {
  try {
    size_t used = 0;
    *x = std::stod(text, &used);
    if (used == text.size() && std::isfinite(*x)) return true;
  } catch (const std::exception&) {
  }
  std::fprintf(stderr, "hydrofit spectrum: %s: got '%s', expected a number\n",
               flag.c_str(), text.c_str());
  return false;
}

std::vector<std::string> SplitList(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    out.push_back(list.substr(
        start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

int Spectrum(const std::vector<std::string>& args) {
  std::string record, out_dir;
  bool report = false;
  hydrofit::SpectrumJobOptions o;
  bool quiet = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string* v) {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "hydrofit spectrum: %s needs a value\n",
                     a.c_str());
        return false;
      }
      *v = args[++i];
      return true;
    };
    std::string v;
    double x = 0.0;
    if (a == "--help" || a == "-h") {
      std::fputs(kSpectrumHelp, stdout);
      return 0;
    } else if (a == "--out") {
      if (!value(&out_dir)) return 1;
    } else if (a.rfind("--out=", 0) == 0) {
      out_dir = a.substr(6);
    } else if (a == "--channels") {
      if (!value(&v)) return 1;
      o.channels = SplitList(v);
      for (const std::string& c : o.channels) {
        if (c.empty()) {
          std::fprintf(stderr,
                       "hydrofit spectrum: --channels: got '%s', "
                       "expected column names separated by commas\n",
                       v.c_str());
          return 1;
        }
      }
    } else if (a == "--segment") {
      if (!value(&v) || !ParseNumber(a, v, &x)) return 1;
      if (!(x > 0.0)) {
        std::fprintf(stderr,
                     "hydrofit spectrum: --segment: got %s, expected "
                     "a duration > 0 [s]\n",
                     v.c_str());
        return 1;
      }
      o.welch.segment_duration = x;
      o.welch.segment_samples = 0;
    } else if (a == "--segment-samples") {
      if (!value(&v) || !ParseNumber(a, v, &x)) return 1;
      if (!(x >= 4.0 && x == std::floor(x) && x <= 1e9)) {
        std::fprintf(stderr,
                     "hydrofit spectrum: --segment-samples: got %s, "
                     "expected a whole number >= 4\n",
                     v.c_str());
        return 1;
      }
      o.welch.segment_samples = static_cast<int>(x);
      o.welch.segment_duration = 0.0;
    } else if (a == "--overlap") {
      if (!value(&v) || !ParseNumber(a, v, &x)) return 1;
      if (!(x >= 0.0 && x <= 0.95)) {
        std::fprintf(stderr,
                     "hydrofit spectrum: --overlap: got %s, expected "
                     "a fraction from 0 to 0.95\n",
                     v.c_str());
        return 1;
      }
      o.welch.overlap = x;
    } else if (a == "--window") {
      if (!value(&v)) return 1;
      if (!hydrofit::signal::ParseWindow(v, &o.welch.window)) {
        std::fprintf(stderr,
                     "hydrofit spectrum: --window: got '%s', expected "
                     "one of %s\n",
                     v.c_str(), hydrofit::signal::WindowNames().c_str());
        return 1;
      }
    } else if (a == "--detrend") {
      if (!value(&v)) return 1;
      if (!hydrofit::signal::ParseDetrend(v, &o.welch.detrend)) {
        std::fprintf(stderr,
                     "hydrofit spectrum: --detrend: got '%s', "
                     "expected none, mean or linear\n",
                     v.c_str());
        return 1;
      }
    } else if (a == "--rao-input") {
      if (!value(&o.rao_input)) return 1;
    } else if (a == "--from" || a == "--to") {
      if (!value(&v) || !ParseNumber(a, v, &x)) return 1;
      (a == "--from" ? o.from : o.to) = x;
    } else if (a == "--time-column") {
      if (!value(&o.time_column)) return 1;
    } else if (a == "--resample") {
      o.resample = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--report") {
      report = true;
    } else if (!hydrofit::cli::TakePositional("spectrum", a, "record", &record)) {
      return 1;
    }
  }
  if (record.empty() || out_dir.empty()) {
    std::fprintf(stderr,
                 "hydrofit spectrum: expected a record file and --out "
                 "DIR; see 'hydrofit spectrum --help'\n");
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
    {"spectrum", "spectrum RECORD --out DIR [--channels A,B] [--rao-input N]",
     "Welch spectra, Hs, Tp, Tz, statistics, RAOs\nand coherence; "
     "DIR/spectrum.csv,\nDIR/spectrum.json, DIR/rao.csv",
     Spectrum}};

}  // namespace
