// The sections of the report, one function per producing command, and the
// job that runs them. To add a section: write a function
// `void XSection(const Inputs&, ReportPage*)` below that reads its files,
// adds tables and figures, and add a row to kSections.

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/output.h"
#include "hydrofit/report.h"

namespace hydrofit {
namespace report {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
const char* const kDofs[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// What a section function reads from: the directory and the files in it.
struct Inputs {
  fs::path dir;
  bool Has(const std::string& name) const {
    return fs::is_regular_file(dir / name);
  }
  std::string Path(const std::string& name) const {
    return (dir / name).string();
  }
  // Files in dir named PREFIX*SUFFIX, sorted.
  std::vector<std::string> Glob(const std::string& prefix,
                                const std::string& suffix) const {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string n = e.path().filename().string();
      if (e.is_regular_file() && n.size() > prefix.size() + suffix.size() &&
          n.compare(0, prefix.size(), prefix) == 0 &&
          n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) {
        names.push_back(n);
      }
    }
    std::sort(names.begin(), names.end());
    return names;
  }
};

std::string Fmt(double x) {
  if (std::isnan(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", x);
  return buf;
}

std::string Text(const JsonValue* v) {
  return v == nullptr || v->is_null() ? "-" : v->ToText();
}

std::string TextAt(const JsonValue& j, const std::string& path) {
  return Text(j.At(path));
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot be read (" + std::strerror(errno) + ")");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The strings of a JSON array (warnings, notes); others as text.
std::vector<std::string> Strings(const JsonValue* v) {
  std::vector<std::string> out;
  if (v == nullptr || !v->is_array()) return out;
  for (const JsonValue& item : v->items()) out.push_back(item.ToText());
  return out;
}

// Entry (i, j) of a 6x6 (array of arrays), NaN when absent.
double MatrixEntry(const JsonValue* m, size_t i, size_t j) {
  if (m == nullptr || !m->is_array() || i >= m->items().size()) return kNaN;
  const JsonValue& row = m->items()[i];
  if (!row.is_array() || j >= row.items().size() ||
      !row.items()[j].is_number()) {
    return kNaN;
  }
  return row.items()[j].number();
}

// The numbers of a JSON array, NaN for null or other items.
std::vector<double> Numbers(const JsonValue* v) {
  std::vector<double> out;
  if (v == nullptr || !v->is_array()) return out;
  for (const JsonValue& item : v->items()) {
    out.push_back(item.is_number() ? item.number() : kNaN);
  }
  return out;
}

double VectorEntry(const JsonValue* v, size_t i) {
  if (v == nullptr || !v->is_array() || i >= v->items().size() ||
      !v->items()[i].is_number()) {
    return kNaN;
  }
  return v->items()[i].number();
}

// A readable scale for loads: N -> kN or MN, N m -> kN m or MN m.
struct Scaled {
  std::string unit;
  double factor = 1.0;
};

Scaled ScaleFor(const std::string& unit, double max_abs) {
  if (unit != "N" && unit != "N m") return {unit, 1.0};
  const std::string rest = unit.substr(1);
  if (max_abs >= 1e6) return {"MN" + rest, 1e-6};
  if (max_abs >= 1e3) return {"kN" + rest, 1e-3};
  return {unit, 1.0};
}

double MaxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) {
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  }
  return m;
}

std::vector<double> Times(const std::vector<double>& v, double factor) {
  std::vector<double> out(v);
  for (double& x : out) x *= factor;
  return out;
}

std::string WithUnit(const std::string& name, const std::string& unit) {
  return unit.empty() || unit == "-" ? name : name + " [" + unit + "]";
}

// A file-name-safe form of a record name.
std::string SafeName(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                    (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    out += ok ? c : '_';
  }
  return out.empty() ? "record" : out;
}

Series Line(const std::string& label, std::vector<double> x,
            std::vector<double> y, const std::string& style = "lines") {
  Series s;
  s.label = label;
  s.x = std::move(x);
  s.y = std::move(y);
  s.style = style;
  return s;
}

// ---------------------------------------------------------------------------
// hydrofit simulate: timeseries.csv, summary.json, case.resolved.yaml

void SimulateSection(const Inputs& in, ReportPage* page) {
  page->Section("simulate", "Simulation (hydrofit simulate)");
  JsonValue summary;
  const bool has_summary = in.Has("summary.json");
  if (has_summary) {
    summary = ReadJsonFile(in.Path("summary.json"));
    page->Table("Run", {"item", "value"},
                {{"case", summary.StringAt("case_name", "-")},
                 {"case file", summary.StringAt("case_file", "-")},
                 {"method", summary.StringAt("method", "-")},
                 {"waves", TextAt(summary, "waves.type") + " (" +
                               TextAt(summary, "waves.components") +
                               " components, stretching " +
                               TextAt(summary, "waves.stretching") + ")"},
                 {"duration [s]", TextAt(summary, "duration_s")},
                 {"time step [s]", TextAt(summary, "time_step_s")},
                 {"output step [s]", TextAt(summary, "output_step_s")},
                 {"samples", TextAt(summary, "samples")},
                 {"members / elements", TextAt(summary, "members") + " / " +
                                            TextAt(summary, "elements")},
                 {"started at", TextAt(summary, "started_at")},
                 {"wall time [s]", TextAt(summary, "wall_time_s")},
                 {"hydrofit version", TextAt(summary, "hydrofit_version")}});
    page->Subheading("Warnings");
    page->List(Strings(summary.Find("warnings")), "No warnings.");
  } else {
    page->Note("summary.json is missing from " + in.dir.string() +
               ": no run data, statistics or natural periods.");
  }

  if (in.Has("timeseries.csv")) {
    const CsvTable ts = ReadCsvTable(in.Path("timeseries.csv"));
    const std::vector<double>& t = ts.Column("time");
    Figure motions;
    motions.file = "motions.png";
    motions.caption =
        "Motions of the CG against time: surge, sway, heave [m] and the "
        "Euler angles roll, pitch, yaw [deg] (timeseries.csv).";
    motions.columns = 2;
    for (const char* dof : {"surge", "roll", "sway", "pitch", "heave", "yaw"}) {
      Panel p;
      p.title = dof;
      p.x_label = "time [s]";
      const int j = ts.Find(dof);
      if (j >= 0) {
        p.y_label = WithUnit(dof, ts.units[j]);
        p.series.push_back(Line("", t, ts.columns[j]));
      }
      // a nanometre or a nano-degree of a platform's motion is round-off
      // (a symmetric case's sway, roll and yaw)
      p.noise_floor = 1e-9;
      motions.panels.push_back(p);
    }
    page->Subheading("Time series");
    page->AddFigure(motions);

    Figure waves;
    waves.file = "waves.png";
    waves.caption =
        "Incident-wave elevation at the CG at rest, and at each probe, "
        "start-up ramp included (timeseries.csv).";
    Panel wp;
    wp.x_label = "time [s]";
    wp.y_label = "elevation [m]";
    for (size_t j = 0; j < ts.names.size(); ++j) {
      const std::string& n = ts.names[j];
      if (n == "wave_elevation" ||
          (n.rfind("probe_", 0) == 0 && n.size() > 16 &&
           n.compare(n.size() - 10, 10, "_elevation") == 0)) {
        wp.series.push_back(
            Line(n == "wave_elevation" ? "at the CG" : n, t, ts.columns[j]));
      }
    }
    if (!wp.series.empty()) {
      waves.panels.push_back(wp);
      waves.height_px = 380;
      page->AddFigure(waves);
    }

    Figure tendons;
    tendons.file = "tendons.png";
    Panel tp;
    tp.x_label = "time [s]";
    double max_tension = 0.0;
    std::vector<size_t> tension_columns;
    for (size_t j = 0; j < ts.names.size(); ++j) {
      const std::string& n = ts.names[j];
      if (n.rfind("tendon_", 0) == 0 && n.size() > 15 &&
          n.compare(n.size() - 8, 8, "_tension") == 0) {
        tension_columns.push_back(j);
        max_tension = std::max(max_tension, MaxAbs(ts.columns[j]));
      }
    }
    if (!tension_columns.empty()) {
      const Scaled s = ScaleFor(ts.units[tension_columns[0]], max_tension);
      tp.y_label = WithUnit("tension", s.unit);
      for (size_t j : tension_columns) {
        const std::string& n = ts.names[j];
        tp.series.push_back(Line(n.substr(7, n.size() - 15), t,
                                 Times(ts.columns[j], s.factor)));
      }
      tendons.panels.push_back(tp);
      tendons.height_px = 380;
      tendons.caption =
          "Tendon tensions against time, one curve per tendon "
          "(timeseries.csv, tendon_*_tension).";
      page->AddFigure(tendons);
    }
  } else {
    page->Note("timeseries.csv is missing from " + in.dir.string() +
               ": no time series plots.");
  }

  if (has_summary) {
    const JsonValue* channels = summary.Find("channels");
    if (channels != nullptr && channels->is_object()) {
      std::vector<std::vector<std::string>> main_rows, all_rows;
      for (const auto& m : channels->members()) {
        const std::string& n = m.first;
        std::vector<std::string> row = {n,
                                        m.second.StringAt("unit", "-"),
                                        Fmt(m.second.NumberAt("mean")),
                                        Fmt(m.second.NumberAt("std")),
                                        Fmt(m.second.NumberAt("min")),
                                        Fmt(m.second.NumberAt("max"))};
        all_rows.push_back(row);
        bool main = n == "wave_elevation" || (n.rfind("probe_", 0) == 0) ||
                    (n.rfind("tendon_", 0) == 0 &&
                     n.find("_tension") != std::string::npos);
        for (const char* d : kDofs) main = main || n == d;
        if (main) main_rows.push_back(row);
      }
      page->Subheading("Statistics");
      const std::vector<std::string> header = {"channel", "unit", "mean",
                                               "std",     "min",  "max"};
      page->Table(
          "Statistics of the motions, waves and tendon tensions over "
          "all rows (ramp included; summary.json)",
          header, main_rows);
      std::ostringstream all;
      char line[256];
      std::snprintf(line, sizeof(line), "%-24s %-10s %14s %14s %14s %14s\n",
                    "channel", "unit", "mean", "std", "min", "max");
      all << line;
      for (const auto& r : all_rows) {
        std::snprintf(line, sizeof(line), "%-24s %-10s %14s %14s %14s %14s\n",
                      r[0].c_str(), r[1].c_str(), r[2].c_str(), r[3].c_str(),
                      r[4].c_str(), r[5].c_str());
        all << line;
      }
      page->Preformatted("Statistics of every channel (" +
                             std::to_string(all_rows.size()) + ")",
                         all.str());
    }
    const JsonValue* np = summary.At("natural_periods_s");
    if (np != nullptr) {
      // The uncoupled periods belong to DOFs; the coupled ones to modes,
      // sorted (longest first), which are not the DOFs in order: two tables.
      const bool fd = np->Find("uncoupled_frequency_dependent") != nullptr;
      std::vector<std::vector<std::string>> rows;
      for (size_t k = 0; k < 6; ++k) {
        std::vector<std::string> row = {
            kDofs[k],
            Fmt(np->NumberAt(std::string("uncoupled.") + kDofs[k]))};
        if (fd) {
          row.push_back(Fmt(np->NumberAt(
              std::string("uncoupled_frequency_dependent.") + kDofs[k])));
        }
        rows.push_back(row);
      }
      std::vector<std::string> head = {"DOF", "uncoupled [s]"};
      if (fd) head.push_back("with A(2 pi / T) [s]");
      page->Subheading("Natural periods");
      page->Table(
          "Natural periods of the linearisation at rest, per degree of "
          "freedom [s] (uncoupled 2 pi sqrt(M_ii / K_ii); 0 where there is "
          "no restoring" +
              std::string(fd ? "; the potential method's with A_inf, and "
                               "with the added mass at the period's own "
                               "frequency"
                             : "") +
              ")",
          head, rows);
      const JsonValue* coupled = np->Find("coupled");
      const JsonValue* coupled_fd = np->Find("coupled_frequency_dependent");
      if (coupled != nullptr && coupled->is_array() &&
          !coupled->items().empty()) {
        std::vector<std::vector<std::string>> modes;
        for (size_t k = 0; k < coupled->items().size(); ++k) {
          std::vector<std::string> row = {std::to_string(k + 1),
                                          Fmt(VectorEntry(coupled, k))};
          if (coupled_fd != nullptr) {
            row.push_back(Fmt(VectorEntry(coupled_fd, k)));
          }
          modes.push_back(row);
        }
        std::vector<std::string> mode_head = {"mode", "coupled [s]"};
        if (coupled_fd != nullptr) mode_head.push_back("with A(2 pi / T) [s]");
        page->Table(
            "Coupled natural periods [s]: from the eigenvalues of M^-1 K "
            "over the free degrees of freedom, longest first (modes, not "
            "degrees of freedom)",
            mode_head, modes);
      }
    }
    const JsonValue* tendons = summary.Find("tendons");
    if (tendons != nullptr && tendons->is_array() &&
        !tendons->items().empty()) {
      std::vector<std::vector<std::string>> rows;
      for (const JsonValue& t : tendons->items()) {
        rows.push_back({t.StringAt("name", "-"), TextAt(t, "pretension_N"),
                        TextAt(t, "pretension_auto"),
                        TextAt(t, "stiffness_N_m"), TextAt(t, "slack_samples"),
                        TextAt(t, "first_slack_time_s")});
      }
      page->Table("Tendons",
                  {"tendon", "pretension [N]", "auto", "stiffness [N/m]",
                   "slack samples", "first slack [s]"},
                  rows);
    }
    const JsonValue* potential = summary.Find("potential");
    if (potential != nullptr && potential->is_object()) {
      std::vector<std::vector<std::string>> rows;
      for (const auto& m : potential->members()) {
        if (m.first.rfind("added_mass_infinite", 0) == 0) continue;
        rows.push_back({m.first, Text(&m.second)});
      }
      page->Table("Potential method (summary.json, potential)",
                  {"item", "value"}, rows);
    }
  }
  page->Subheading("Inputs");
  if (in.Has("case.resolved.yaml")) {
    page->Preformatted(
        "case.resolved.yaml: the case as simulated, every "
        "default filled in",
        ReadText(in.Path("case.resolved.yaml")), true);
  } else {
    page->Note("case.resolved.yaml is missing from " + in.dir.string() + ".");
  }
  if (has_summary) {
    page->Preformatted("summary.json", ReadText(in.Path("summary.json")));
  }
}

// ---------------------------------------------------------------------------
// hydrofit irf: kernel.csv, reconstruction.csv, irf.json

std::string Pair(size_t i, size_t j) {
  return std::to_string(i + 1) + std::to_string(j + 1);
}

void IrfSection(const Inputs& in, ReportPage* page) {
  page->Section("irf", "Radiation kernels (hydrofit irf)");
  JsonValue irf;
  const bool has_json = in.Has("irf.json");
  if (has_json) {
    irf = ReadJsonFile(in.Path("irf.json"));
    page->Table("Settings (irf.json)", {"item", "value"},
                {{"database", irf.StringAt("database", "-")},
                 {"files read", TextAt(irf, "files_read")},
                 {"rho [kg/m^3], g [m/s^2], ulen [m]",
                  TextAt(irf, "rho_kg_m3") + ", " + TextAt(irf, "g_m_s2") +
                      ", " + TextAt(irf, "ulen_m")},
                 {"reference point [m]", TextAt(irf, "point_m")},
                 {"kernel dt [s]", TextAt(irf, "kernel_dt_s")},
                 {"kernel extent [s]", TextAt(irf, "kernel_extent_s")},
                 {"integration", irf.StringAt("integration", "-")},
                 {"tail", irf.StringAt("tail", "-")},
                 {"low frequency", irf.StringAt("low_frequency", "-")}});
    std::vector<std::vector<std::string>> rows;
    const JsonValue* og = irf.Find("added_mass_infinite_ogilvie");
    const JsonValue* og_std = irf.Find("added_mass_infinite_ogilvie_std");
    const JsonValue* db = irf.Find("added_mass_infinite_database");
    const JsonValue* ea = irf.At("reconstruction_max_error.added_mass");
    const JsonValue* eb = irf.At("reconstruction_max_error.damping");
    for (size_t k = 0; k < 6; ++k) {
      rows.push_back(
          {Pair(k, k) + " (" + kDofs[k] + ")", Fmt(MatrixEntry(og, k, k)),
           Fmt(MatrixEntry(og_std, k, k)), Fmt(MatrixEntry(db, k, k)),
           Fmt(VectorEntry(irf.Find("tail_share"), k)),
           Fmt(MatrixEntry(ea, k, k)), Fmt(MatrixEntry(eb, k, k))});
    }
    page->Table(
        "Diagonal entries: A_inf by Ogilvie's relation (mean and spread over "
        "the frequencies) and the database's own, the share of int B dw in "
        "the extended tail, and the largest reconstruction errors of A and B "
        "(relative to each entry's largest value). kg, kg m^2 for rotations",
        {"entry", "A_inf Ogilvie", "spread", "A_inf database", "tail share",
         "max error A", "max error B"},
        rows);
    page->Subheading("Warnings");
    page->List(Strings(irf.Find("warnings")), "No warnings.");
  } else {
    page->Note("irf.json is missing from " + in.dir.string() + ".");
  }

  if (in.Has("kernel.csv")) {
    const CsvTable k = ReadCsvTable(in.Path("kernel.csv"));
    const std::vector<double>& tau = k.Column("tau");
    Figure diag;
    diag.file = "irf_kernels.png";
    diag.caption =
        "Retardation kernels L_ii(tau) of the diagonal entries "
        "against the lag (kernel.csv).";
    diag.columns = 2;
    std::vector<double> peak(6, 0.0);
    for (size_t i = 0; i < 6; ++i) {
      const int j = k.Find("L" + Pair(i, i));
      if (j < 0) continue;
      peak[i] = MaxAbs(k.columns[j]);
      Panel p;
      p.title = "L" + Pair(i, i) + " (" + kDofs[i] + ")";
      p.x_label = "tau [s]";
      p.y_label = WithUnit("L" + Pair(i, i), k.units[j]);
      p.series.push_back(Line("", tau, k.columns[j]));
      diag.panels.push_back(p);
    }
    if (!diag.panels.empty()) {
      page->Subheading("Kernels");
      page->AddFigure(diag);
    }
    // the off-diagonal pairs that matter, largest relative size first
    struct Coupling {
      size_t i, j;
      double ratio;
    };
    std::vector<Coupling> couplings;
    for (size_t i = 0; i < 6; ++i) {
      for (size_t j = i + 1; j < 6; ++j) {
        const int a = k.Find("L" + Pair(i, j)), b = k.Find("L" + Pair(j, i));
        if (a < 0 && b < 0) continue;
        const double m = std::max(a >= 0 ? MaxAbs(k.columns[a]) : 0.0,
                                  b >= 0 ? MaxAbs(k.columns[b]) : 0.0);
        const double scale = std::sqrt(peak[i] * peak[j]);
        if (scale > 0 && m > 1e-3 * scale)
          couplings.push_back({i, j, m / scale});
      }
    }
    std::sort(
        couplings.begin(), couplings.end(),
        [](const Coupling& x, const Coupling& y) { return x.ratio > y.ratio; });
    if (couplings.size() > 6) couplings.resize(6);
    if (!couplings.empty()) {
      Figure off;
      off.file = "irf_kernels_coupling.png";
      off.caption =
          "Coupling kernels L_ij(tau), i != j, of the pairs whose largest "
          "value exceeds 0.1 % of sqrt(max|L_ii| max|L_jj|), at most six, "
          "largest first; L_ij solid, L_ji dashed (kernel.csv).";
      off.columns = 2;
      for (const Coupling& c : couplings) {
        Panel p;
        p.title = "L" + Pair(c.i, c.j) + ", L" + Pair(c.j, c.i) + " (" +
                  kDofs[c.i] + "-" + kDofs[c.j] + ")";
        p.x_label = "tau [s]";
        const int a = k.Find("L" + Pair(c.i, c.j)),
                  b = k.Find("L" + Pair(c.j, c.i));
        p.y_label = WithUnit("L", k.units[a >= 0 ? a : b]);
        if (a >= 0)
          p.series.push_back(Line("L" + Pair(c.i, c.j), tau, k.columns[a]));
        if (b >= 0) {
          p.series.push_back(
              Line("L" + Pair(c.j, c.i), tau, k.columns[b], "dashed"));
        }
        off.panels.push_back(p);
      }
      page->AddFigure(off);
    }
  } else {
    page->Note("kernel.csv is missing from " + in.dir.string() + ".");
  }

  if (in.Has("reconstruction.csv")) {
    const CsvTable r = ReadCsvTable(in.Path("reconstruction.csv"));
    const std::vector<double>& w = r.Column("omega");
    const JsonValue* og =
        has_json ? irf.Find("added_mass_infinite_ogilvie") : nullptr;
    for (const char kind : {'A', 'B'}) {
      Figure f;
      f.file = kind == 'A' ? "irf_added_mass.png" : "irf_damping.png";
      f.caption =
          kind == 'A'
              ? "Added mass A_ii(omega): the database (points) and the "
                "reconstruction from the kernel (line), A_inf - (1/omega) "
                "int L sin(omega tau) dtau, with Ogilvie's A_inf dashed "
                "(reconstruction.csv, irf.json)."
              : "Radiation damping B_ii(omega): the database (points) and "
                "the reconstruction from the kernel (line), int L cos(omega "
                "tau) dtau (reconstruction.csv).";
      f.columns = 2;
      for (size_t i = 0; i < 6; ++i) {
        const std::string e = std::string(1, kind) + Pair(i, i);
        const int d = r.Find(e + "_database"), q = r.Find(e + "_kernel");
        if (d < 0 || q < 0) continue;
        Panel p;
        p.title = e + " (" + kDofs[i] + ")";
        p.x_label = "omega [rad/s]";
        p.y_label = WithUnit(e, r.units[d]);
        p.series.push_back(Line("database", w, r.columns[d], "points"));
        p.series.push_back(Line("from the kernel", w, r.columns[q]));
        const double a_inf = MatrixEntry(og, i, i);
        if (kind == 'A' && std::isfinite(a_inf) && !w.empty()) {
          const auto range = std::minmax_element(w.begin(), w.end());
          p.series.push_back(Line("A_inf (Ogilvie)",
                                  {*range.first, *range.second}, {a_inf, a_inf},
                                  "dashed"));
        }
        f.panels.push_back(p);
      }
      if (!f.panels.empty()) {
        if (kind == 'A')
          page->Subheading("Reconstruction of A(omega) and B(omega)");
        page->AddFigure(f);
      }
    }
  } else {
    page->Note("reconstruction.csv is missing from " + in.dir.string() + ".");
  }
  page->Subheading("Inputs");
  if (has_json) {
    page->Paragraph("Database " + irf.StringAt("database", "-") +
                    "; the settings are in the first table.");
    page->Preformatted("irf.json", ReadText(in.Path("irf.json")));
  }
}

// ---------------------------------------------------------------------------
// hydrofit fit: fit.json, comparison_<record>.csv, fitted_case*.yaml

// The solver's cost, gradient and step per iteration (fit.json,
// iterations_history), as a figure and a folded table.
void FitConvergence(const JsonValue& fit, ReportPage* page) {
  const JsonValue* history = fit.Find("iterations_history");
  if (history == nullptr || !history->is_array() ||
      history->items().empty()) {
    page->Note(
        "Convergence: this fit.json has no iterations_history (written by "
        "an older hydrofit fit), only the cost at the start and at the "
        "solution, so there is no convergence plot.");
    return;
  }
  // non-positive values have no place on a log axis: NaN leaves them out
  const auto positive = [](double x) { return x > 0.0 ? x : kNaN; };
  std::vector<double> it, cost, grad, step, rejected_it, rejected_cost;
  // the cost per noise pass (each pass weights the residuals anew)
  std::vector<std::vector<double>> pass_it, pass_cost;
  std::ostringstream text;
  char line[200];
  std::snprintf(line, sizeof(line), "%5s %4s %16s %12s %12s %12s %12s  %s\n",
                "iter", "pass", "cost", "cost change", "|gradient|", "|step|",
                "tr radius", "step");
  text << line;
  for (const JsonValue& h : history->items()) {
    const double k = h.NumberAt("iteration");
    const JsonValue* ok = h.Find("step_is_successful");
    const bool accepted = ok == nullptr || ok->bool_value();
    const JsonValue* pass_value = h.Find("pass");
    const int pass = pass_value != nullptr && pass_value->is_number()
                         ? static_cast<int>(pass_value->number())
                         : 0;
    if (pass >= static_cast<int>(pass_it.size())) {
      pass_it.resize(pass + 1);
      pass_cost.resize(pass + 1);
    }
    it.push_back(k);
    cost.push_back(positive(h.NumberAt("cost")));
    pass_it[pass].push_back(k);
    pass_cost[pass].push_back(cost.back());
    grad.push_back(positive(h.NumberAt("gradient_max_norm")));
    step.push_back(positive(h.NumberAt("step_norm")));
    if (!accepted) {
      rejected_it.push_back(k);
      rejected_cost.push_back(cost.back());
    }
    std::snprintf(line, sizeof(line), "%5s %4d %16s %12s %12s %12s %12s  %s\n",
                  Fmt(k).c_str(), pass, TextAt(h, "cost").c_str(),
                  Fmt(h.NumberAt("cost_change")).c_str(),
                  Fmt(h.NumberAt("gradient_max_norm")).c_str(),
                  Fmt(h.NumberAt("step_norm")).c_str(),
                  Fmt(h.NumberAt("trust_region_radius")).c_str(),
                  accepted ? "accepted" : "rejected");
    text << line;
  }
  Figure f;
  f.file = "fit_convergence.png";
  f.caption =
      "Convergence: the solver's cost 0.5 sum r^2 per iteration on a log "
      "axis (weighted residuals after the loss, priors included; iteration "
      "0 is the start; with noise-based weights one line per noise pass, "
      "each pass costing the residuals with its own weights), rejected "
      "steps marked; and the max norm of the "
      "gradient and the norm of the step, in the solver's scaled variables "
      "(fit.json, iterations_history).";
  f.columns = 2;
  Panel c;
  c.title = "cost";
  c.x_label = "iteration";
  c.y_label = "cost [-]";
  c.log_y = true;
  if (pass_it.size() <= 1) {
    c.series.push_back(Line("cost", it, cost, "linespoints"));
  } else {
    for (size_t p = 0; p < pass_it.size(); ++p) {
      c.series.push_back(Line("cost, noise pass " + std::to_string(p + 1),
                              pass_it[p], pass_cost[p], "linespoints"));
    }
  }
  if (!rejected_it.empty()) {
    c.series.push_back(
        Line("rejected step", rejected_it, rejected_cost, "points"));
  }
  Panel g;
  g.title = "gradient and step";
  g.x_label = "iteration";
  g.y_label = "norm (scaled variables)";
  g.log_y = true;
  g.series.push_back(Line("max |gradient|", it, grad, "linespoints"));
  g.series.push_back(Line("|step|", it, step, "linespoints"));
  f.panels = {c, g};
  f.height_px = 400;
  page->Subheading("Convergence");
  page->AddFigure(f);
  page->Preformatted("Iterations (" + std::to_string(it.size()) +
                         " rows; fit.json, iterations_history)",
                     text.str());
}

// The comparison_<record>.csv files of fit and compare as one figure per
// record: per channel the measured points and each simulated column of the
// channel (<channel>_before, _after of fit; _simulated, _at_lag of compare).
void ComparisonFigures(const Inputs& in,
                       const std::vector<std::string>& records,
                       const std::string& png_prefix, const std::string& what,
                       ReportPage* page) {
  struct Simulated {
    const char* suffix;
    const char* label;
    const char* style;
  };
  static const Simulated kSimulated[] = {
      {"_before", "start values", "dashed"},
      {"_after", "fitted", "lines"},
      {"_simulated", "simulated", "lines"},
      {"_at_lag", "simulated at the best lag", "dashed"}};
  bool first = true;
  for (const std::string& record : records) {
    const std::string file = "comparison_" + record + ".csv";
    if (!in.Has(file)) {
      page->Note(file + " is missing from " + in.dir.string() + ".");
      continue;
    }
    const CsvTable c = ReadCsvTable(in.Path(file));
    const std::vector<double>& t = c.Column("time");
    Figure f;
    f.file = png_prefix + SafeName(record) + ".png";
    f.caption = "Record '" + record + "': " + what + ", per channel (" +
                file + ").";
    for (size_t j = 0; j < c.names.size(); ++j) {
      const std::string& n = c.names[j];
      const std::string suffix = "_measured";
      if (n.size() <= suffix.size() ||
          n.compare(n.size() - suffix.size(), suffix.size(), suffix) != 0) {
        continue;
      }
      const std::string channel = n.substr(0, n.size() - suffix.size());
      std::vector<std::pair<const Simulated*, int>> sims;
      double m = MaxAbs(c.columns[j]);
      for (const Simulated& s : kSimulated) {
        const int k = c.Find(channel + s.suffix);
        if (k < 0) continue;
        sims.push_back({&s, k});
        m = std::max(m, MaxAbs(c.columns[k]));
      }
      const Scaled s = ScaleFor(c.units[j], m);
      Panel p;
      p.title = channel;
      p.key = "outside right top";
      p.x_label = "time [s]";
      p.y_label = WithUnit(channel, s.unit);
      p.series.push_back(
          Line("measured", t, Times(c.columns[j], s.factor), "points"));
      for (const auto& [sim, k] : sims) {
        p.series.push_back(
            Line(sim->label, t, Times(c.columns[k], s.factor), sim->style));
      }
      f.panels.push_back(p);
    }
    if (f.panels.empty()) {
      page->Note(file + " has no <channel>_measured columns to plot.");
      continue;
    }
    if (first) page->Subheading("Measured and simulated");
    first = false;
    page->AddFigure(f);
  }
}

// Per record, the residuals' spectrum against the measured one, a panel
// per time-series channel (fit.json, records[].channels[].residual_spectrum):
// a flat residual spectrum far below the measured one is what a good fit
// leaves; a peak is structure the model misses.
void ResidualSpectrumFigures(const JsonValue& records, ReportPage* page) {
  for (const JsonValue& r : records.items()) {
    const JsonValue* chans = r.Find("channels");
    if (chans == nullptr || !chans->is_array()) continue;
    Figure f;
    f.file = "fit_residual_spectrum_" + SafeName(r.StringAt("name", "record")) +
             ".png";
    for (const JsonValue& c : chans->items()) {
      const JsonValue* sp = c.Find("residual_spectrum");
      if (sp == nullptr || !sp->is_object()) continue;
      const std::vector<double> hz = Numbers(sp->Find("frequency_hz"));
      const std::vector<double> measured = Numbers(sp->Find("measured"));
      // up to twice the frequency below which 99.5 % of the measured power
      // lies (a record sampled at 200 Hz would squeeze a response below
      // 3 Hz into a few points), from the first frequency above zero (no
      // place on a log axis of densities)
      size_t last = hz.size();
      if (measured.size() == hz.size() && !hz.empty()) {
        double total = 0.0, sum = 0.0;
        for (double d : measured) total += std::isfinite(d) ? d : 0.0;
        for (size_t k = 0; k < hz.size(); ++k) {
          sum += std::isfinite(measured[k]) ? measured[k] : 0.0;
          if (sum >= 0.995 * total) {
            const double f_max = 2.0 * hz[k];
            last = k + 1;
            while (last < hz.size() && hz[last] <= f_max) ++last;
            break;
          }
        }
      }
      const size_t first = hz.empty() ? 0 : 1;
      last = std::max(last, std::min(hz.size(), first + 2));
      std::vector<double> x(hz.begin() + first, hz.begin() + last);
      auto tail = [&](const char* key) {
        std::vector<double> v = Numbers(sp->Find(key));
        v.resize(std::min(v.size(), last));
        if (!v.empty()) v.erase(v.begin());
        for (double& d : v) d = d > 0.0 ? d : kNaN;
        return v;
      };
      Panel p;
      p.title = c.StringAt("column", "?");
      p.x_label = "frequency [Hz]";
      p.y_label = "PSD [" + sp->StringAt("unit", "-") + "]";
      p.log_y = true;
      p.series.push_back(Line("measured", x, tail("measured")));
      p.series.push_back(Line("residual", x, tail("residual"), "linespoints"));
      f.panels.push_back(p);
    }
    if (f.panels.empty()) continue;
    f.columns = std::min<int>(2, static_cast<int>(f.panels.size()));
    f.caption =
        "Record " + r.StringAt("name", "?") +
        ": power spectral density of the residuals (fitted - measured) "
        "against that of the measured channel (Welch, 8 Hann segments; "
        "fit.json, residual_spectrum), up to twice the frequency below "
        "which 99.5 % of the measured power lies. White residuals give a "
        "flat line; a peak is structure the model misses at that "
        "frequency.";
    page->AddFigure(f);
  }
}

void FitSection(const Inputs& in, ReportPage* page) {
  page->Section("fit", "Fit (hydrofit fit)");
  JsonValue fit;
  const bool has_json = in.Has("fit.json");
  std::vector<std::string> records;
  if (has_json) {
    fit = ReadJsonFile(in.Path("fit.json"));
    page->Table("Solver (fit.json)", {"item", "value"},
                {{"fit file", fit.StringAt("fit_file", "-")},
                 {"name", fit.StringAt("name", "-")},
                 {"termination", fit.StringAt("termination", "-")},
                 {"interrupted", TextAt(fit, "interrupted")},
                 {"iterations", TextAt(fit, "iterations")},
                 {"cost before", TextAt(fit, "cost_before")},
                 {"cost after", TextAt(fit, "cost_after")},
                 {"residuals", TextAt(fit, "residuals")},
                 {"parameters", TextAt(fit, "parameters_count")},
                 {"residual variance s^2", TextAt(fit, "residual_variance")},
                 {"Jacobian rank", TextAt(fit, "jacobian_rank")},
                 {"derivatives", TextAt(fit, "derivatives")},
                 {"wall time [s]", TextAt(fit, "wall_time_s")}});
    FitConvergence(fit, page);
    const JsonValue* params = fit.Find("parameters");
    std::vector<std::string> names;
    std::vector<Panel> profile_panels;
    if (params != nullptr && params->is_array()) {
      std::vector<std::vector<std::string>> rows;
      for (const JsonValue& p : params->items()) {
        names.push_back(p.StringAt("name", "?"));
        const JsonValue* ci = p.Find("ci95");
        const JsonValue* profile = p.Find("profile");
        std::string profile_text = "-";
        if (profile != nullptr && profile->is_object()) {
          const JsonValue* pci = profile->Find("ci95");
          const JsonValue* lb = profile->Find("lower_at_bound");
          const JsonValue* ub = profile->Find("upper_at_bound");
          profile_text = Fmt(VectorEntry(pci, 0)) +
                         (lb != nullptr && lb->bool_value() ? " (bound)" : "") +
                         " .. " + Fmt(VectorEntry(pci, 1)) +
                         (ub != nullptr && ub->bool_value() ? " (bound)" : "");
          // D(t) over the points solved, in the order of t
          std::vector<std::pair<double, double>> pts;
          const JsonValue* points = profile->Find("points");
          if (points != nullptr && points->is_array()) {
            for (const JsonValue& q : points->items()) {
              pts.emplace_back(VectorEntry(&q, 0), VectorEntry(&q, 1));
            }
          }
          pts.emplace_back(p.NumberAt("value"), 0.0);
          std::sort(pts.begin(), pts.end());
          Panel pp;
          pp.title = p.StringAt("name", "?");
          pp.x_label = WithUnit(p.StringAt("name", "?"), p.StringAt("unit", ""));
          pp.y_label = "2 delta cost / s^2";
          std::vector<double> x, y;
          for (const auto& [t, d] : pts) {
            x.push_back(t);
            y.push_back(d);
          }
          pp.series.push_back(Line("profile", x, y, "points"));
          // the parabola the standard error stands for, ((t - value) / SE)^2
          const double se = p.NumberAt("std_error");
          if (std::isfinite(se) && se > 0.0) {
            std::vector<double> qx, qy;
            for (int k = 0; k <= 60; ++k) {
              const double t = x.front() + (x.back() - x.front()) * k / 60.0;
              qx.push_back(t);
              qy.push_back(std::pow((t - p.NumberAt("value")) / se, 2));
            }
            pp.series.push_back(Line("((t - value) / std error)^2", qx, qy));
          }
          pp.series.push_back(Line("95 % (3.84)", {x.front(), x.back()},
                                   {3.84, 3.84}, "dashed"));
          profile_panels.push_back(pp);
        }
        rows.push_back(
            {p.StringAt("name", "-"), p.StringAt("unit", "-"),
             TextAt(p, "start"), TextAt(p, "value"), TextAt(p, "std_error"),
             Fmt(VectorEntry(ci, 0)) + " .. " + Fmt(VectorEntry(ci, 1)),
             TextAt(p, "std_error_robust"), profile_text, TextAt(p, "lower"),
             TextAt(p, "upper")});
      }
      page->Subheading("Parameters");
      page->Table(
          "Parameters: start, fitted value, standard error and the "
          "95 % interval value +- 1.96 std_error (bounds ignored), the "
          "standard error robust to correlated residuals (Newey-West), the "
          "profile-likelihood 95 % interval where computed (--profile; it "
          "respects the bounds), in SI, angles in rad",
          {"parameter", "unit", "start", "value", "std error", "95 % interval",
           "robust std error", "profile 95 % interval", "lower", "upper"},
          rows);
      if (!profile_panels.empty()) {
        Figure f;
        f.file = "fit_profiles.png";
        f.caption =
            "Profile likelihood (hydrofit fit --profile): 2 (cost - the "
            "least cost) / s^2 with the parameter held at each value and the "
            "others solved for; the 95 % interval is where it stays below "
            "3.84 (dashed). The line is the parabola the standard error "
            "assumes; where the points leave it, the profile interval is the "
            "one to believe (fit.json, parameters[].profile).";
        f.panels = profile_panels;
        f.columns = std::min<int>(2, static_cast<int>(profile_panels.size()));
        page->AddFigure(f);
      }
    }
    const JsonValue* corr = fit.Find("correlation");
    if (corr != nullptr && corr->is_array() && !names.empty()) {
      std::vector<std::vector<std::string>> rows;
      HeatMap h;
      h.labels = names;
      for (size_t i = 0; i < names.size(); ++i) {
        std::vector<std::string> row = {names[i]};
        std::vector<double> values;
        for (size_t j = 0; j < names.size(); ++j) {
          const double c = MatrixEntry(corr, i, j);
          row.push_back(Fmt(c));
          values.push_back(c);
        }
        rows.push_back(row);
        h.values.push_back(values);
      }
      std::vector<std::string> header = {""};
      header.insert(header.end(), names.begin(), names.end());
      page->Table("Correlation of the estimates", header, rows);
      if (names.size() >= 2) {
        Figure f;
        f.file = "fit_correlation.png";
        f.caption =
            "Correlation matrix of the estimates as a heat map, from "
            "-1 (blue) to +1 (red) (fit.json, correlation).";
        f.has_heat_map = true;
        f.heat_map = h;
        const int side =
            std::min(900, 260 + 70 * static_cast<int>(names.size()));
        f.width_px = side + 120;
        f.height_px = side;
        page->AddFigure(f);
      } else {
        page->Paragraph("One parameter: no correlation matrix to draw.");
      }
    }
    const JsonValue* recs = fit.Find("records");
    if (recs != nullptr && recs->is_array()) {
      std::vector<std::vector<std::string>> rows;
      for (const JsonValue& r : recs->items()) {
        records.push_back(r.StringAt("name", "?"));
        const JsonValue* chans = r.Find("channels");
        if (chans == nullptr || !chans->is_array()) continue;
        for (const JsonValue& c : chans->items()) {
          rows.push_back({r.StringAt("name", "-"), r.StringAt("residual", "-"),
                          c.StringAt("column", "-"), TextAt(c, "weight"),
                          c.StringAt("weight_source", "-"),
                          TextAt(c, "noise_std") + " " + c.StringAt("unit", ""),
                          TextAt(c, "samples"),
                          TextAt(c, "rmse") + " " + c.StringAt("unit", ""),
                          TextAt(c, "nrmse"), TextAt(c, "r2"),
                          TextAt(c, "residual_lag1_autocorrelation"),
                          TextAt(c, "ljung_box.p_value")});
        }
      }
      page->Subheading("Fit quality");
      page->Table(
          "Per record and channel: weight and what it comes from, the "
          "noise std the residuals imply, samples in the window, rmse of "
          "fitted - measured, nrmse (rmse over the measured range), r^2, "
          "and the residuals' lag-1 autocorrelation and Ljung-Box p-value "
          "(about 0 and above 0.01 for white residuals)",
          {"record", "residual", "channel", "weight", "weight from",
           "noise std", "samples", "rmse", "nrmse", "r^2", "residual lag-1",
           "Ljung-Box p"},
          rows);
      ResidualSpectrumFigures(*recs, page);
    }
    page->Subheading("Warnings");
    page->List(Strings(fit.Find("warnings")), "No warnings.");
  } else {
    page->Note("fit.json is missing from " + in.dir.string() +
               ": only the comparisons are shown.");
    for (const std::string& f : in.Glob("comparison_", ".csv")) {
      records.push_back(f.substr(11, f.size() - 15));
    }
  }

  ComparisonFigures(in, records, "fit_comparison_",
                    "measured (points), simulated with the start values "
                    "(dashed) and with the fitted values (line)",
                    page);

  page->Subheading("Inputs");
  if (has_json) {
    const std::string fit_file = fit.StringAt("fit_file");
    // the path as given to hydrofit fit: relative to where it ran, which may
    // not be here; shown when it can be found
    if (!fit_file.empty() && fs::is_regular_file(fit_file)) {
      page->Preformatted(fit_file + " (the fit file)", ReadText(fit_file));
    } else if (!fit_file.empty()) {
      page->Paragraph("The fit file was " + fit_file +
                      " (not found from here, so not shown).");
    }
  }
  for (const std::string& name : in.Glob("fitted_case", ".yaml")) {
    page->Preformatted(name, ReadText(in.Path(name)));
  }
  if (has_json) page->Preformatted("fit.json", ReadText(in.Path("fit.json")));
}

// ---------------------------------------------------------------------------
// hydrofit compare: compare.json, comparison_<record>.csv, case_<record>.yaml

void CompareSection(const Inputs& in, ReportPage* page) {
  page->Section("compare", "Comparison with records (hydrofit compare)");
  const JsonValue cmp = ReadJsonFile(in.Path("compare.json"));
  page->Table("Comparison (compare.json)", {"item", "value"},
              {{"fit file", cmp.StringAt("fit_file", "-")},
               {"name", cmp.StringAt("name", "-")},
               {"values file", cmp.StringAt("values_file", "none: start values")},
               {"lag search bound [s]", TextAt(cmp, "max_lag_s")},
               {"wall time [s]", TextAt(cmp, "wall_time_s")}});
  const JsonValue* params = cmp.Find("parameters");
  if (params != nullptr && params->is_array() && !params->items().empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const JsonValue& p : params->items()) {
      rows.push_back({p.StringAt("name", "-"), p.StringAt("unit", "-"),
                      TextAt(p, "value"), TextAt(p, "start"),
                      p.StringAt("source", "-")});
    }
    page->Table("Parameter values used, in SI, angles in rad (source: "
                "values = --values, start = the fit file's start)",
                {"parameter", "unit", "value", "start", "source"}, rows);
  }
  const std::vector<std::string> missing = Strings(cmp.Find("not_in_values"));
  const std::vector<std::string> extra = Strings(cmp.Find("not_in_fit_file"));
  if (!missing.empty()) {
    page->Paragraph("Not in the values file (start value used):");
    page->List(missing, "");
  }
  if (!extra.empty()) {
    page->Paragraph("In the values file but not in the fit file (not used):");
    page->List(extra, "");
  }
  std::vector<std::string> records;
  const JsonValue* recs = cmp.Find("records");
  if (recs != nullptr && recs->is_array()) {
    std::vector<std::vector<std::string>> rows, lag_rows;
    for (const JsonValue& r : recs->items()) {
      records.push_back(r.StringAt("name", "?"));
      const JsonValue* lag = r.Find("lag");
      const bool has_lag = lag != nullptr && lag->is_object();
      const JsonValue* chans = r.Find("channels");
      if (chans == nullptr || !chans->is_array()) continue;
      const JsonValue* lag_chans = has_lag ? lag->Find("channels") : nullptr;
      for (size_t k = 0; k < chans->items().size(); ++k) {
        const JsonValue& c = chans->items()[k];
        const std::string unit = " " + c.StringAt("unit", "");
        rows.push_back({r.StringAt("name", "-"), c.StringAt("column", "-"),
                        c.StringAt("quantity", "-"), TextAt(c, "samples"),
                        TextAt(c, "rmse") + unit, TextAt(c, "nrmse"),
                        TextAt(c, "r2"), TextAt(c, "correlation"),
                        TextAt(c, "std_ratio"),
                        TextAt(c, "mean_error") + unit});
        if (lag_chans != nullptr && lag_chans->is_array() &&
            k < lag_chans->items().size()) {
          const JsonValue& l = lag_chans->items()[k];
          lag_rows.push_back(
              {r.StringAt("name", "-"), c.StringAt("column", "-"),
               TextAt(*lag, "best_lag_s"),
               lag->Find("at_bound") != nullptr &&
                       lag->Find("at_bound")->bool_value()
                   ? "yes"
                   : "no",
               TextAt(l, "rmse") + unit, TextAt(l, "nrmse"), TextAt(l, "r2")});
        }
      }
    }
    page->Subheading("Errors");
    page->Table(
        "Per record and channel, simulated - measured over the window: "
        "rmse, nrmse (rmse over the measured range), r^2, the correlation "
        "coefficient, std simulated / std measured, mean error",
        {"record", "channel", "quantity", "samples", "rmse", "nrmse", "r^2",
         "correlation", "std ratio", "mean error"},
        rows);
    if (!lag_rows.empty()) {
      page->Table(
          "At the best lag (the simulation at t + lag, the lag of the best "
          "mean r^2 of the record's channels; reported, not applied)",
          {"record", "channel", "best lag [s]", "at the bound", "rmse",
           "nrmse", "r^2"},
          lag_rows);
    }
  }
  page->Subheading("Warnings");
  page->List(Strings(cmp.Find("warnings")), "No warnings.");
  ComparisonFigures(in, records, "compare_comparison_",
                    "measured (points), simulated with the values used "
                    "(line) and, after a lag search, at the best lag "
                    "(dashed)",
                    page);
  page->Subheading("Inputs");
  for (const std::string& name : in.Glob("case_", ".yaml")) {
    page->Preformatted(name, ReadText(in.Path(name)));
  }
  page->Preformatted("compare.json", ReadText(in.Path("compare.json")));
}

// ---------------------------------------------------------------------------
// hydrofit spectrum: spectrum.csv, spectrum.json, rao.csv

void SpectrumSection(const Inputs& in, ReportPage* page) {
  page->Section("spectrum", "Spectra (hydrofit spectrum)");
  JsonValue spec;
  const bool has_json = in.Has("spectrum.json");
  if (has_json) {
    spec = ReadJsonFile(in.Path("spectrum.json"));
    page->Table(
        "Analysis (spectrum.json)", {"item", "value"},
        {{"record", spec.StringAt("record", "-")},
         {"window [s]", TextAt(spec, "window_s")},
         {"samples, time step [s]",
          TextAt(spec, "samples") + ", " + TextAt(spec, "time_step_s")},
         {"resampled", TextAt(spec, "resampled")},
         {"density", spec.StringAt("density", "-")},
         {"Welch window, detrend",
          TextAt(spec, "welch.window") + ", " + TextAt(spec, "welch.detrend")},
         {"segment [s], overlap, segments",
          TextAt(spec, "welch.segment_s") + ", " +
              TextAt(spec, "welch.overlap") + ", " +
              TextAt(spec, "welch.segments")},
         {"resolution [rad/s]", TextAt(spec, "welch.delta_omega_rad_s")}});
    const JsonValue* channels = spec.Find("channels");
    if (channels != nullptr && channels->is_object()) {
      std::vector<std::vector<std::string>> stats, moments;
      for (const auto& m : channels->members()) {
        const JsonValue& c = m.second;
        stats.push_back(
            {m.first, c.StringAt("unit", "-"), TextAt(c, "statistics.mean"),
             TextAt(c, "statistics.std"), TextAt(c, "statistics.min"),
             TextAt(c, "statistics.max"),
             TextAt(c, "statistics.zero_crossing_period_s"),
             TextAt(c, "statistics.significant_double_amplitude")});
        moments.push_back(
            {m.first, TextAt(c, "spectrum.m0"), TextAt(c, "spectrum.hs"),
             TextAt(c, "spectrum.tp_s"), TextAt(c, "spectrum.tz_s"),
             TextAt(c, "spectrum.tm01_s"), TextAt(c, "spectrum.bandwidth"),
             TextAt(c, "spectrum.m0_over_variance")});
      }
      page->Table(
          "Time-domain statistics, in each channel's unit",
          {"channel", "unit", "mean", "std", "min", "max",
           "zero-up-crossing period [s]", "significant double amplitude"},
          stats);
      page->Table("Spectral moments and parameters (hs = 4 sqrt(m0))",
                  {"channel", "m0", "hs", "Tp [s]", "Tz [s]", "Tm01 [s]",
                   "bandwidth", "m0 / variance"},
                  moments);
    }
    const JsonValue* rao = spec.Find("rao");
    if (rao != nullptr && rao->is_object()) {
      std::vector<std::vector<std::string>> rows;
      const JsonValue* rc = rao->Find("channels");
      if (rc != nullptr && rc->is_object()) {
        for (const auto& m : rc->members()) {
          const JsonValue& c = m.second;
          rows.push_back(
              {m.first, c.StringAt("unit", "-"), TextAt(c, "coherent_bins"),
               TextAt(c, "peak_amplitude"), TextAt(c, "omega_at_peak_rad_s"),
               TextAt(c, "phase_at_peak_deg")});
        }
      }
      page->Table("Transfer functions against " + rao->StringAt("input", "?") +
                      " (the largest |H| among the bins with coherence > " +
                      TextAt(*rao, "coherence_threshold") + ")",
                  {"channel", "unit", "coherent bins", "peak |H|",
                   "omega at peak [rad/s]", "phase at peak [deg]"},
                  rows);
    }
  } else {
    page->Note("spectrum.json is missing from " + in.dir.string() + ".");
  }
  if (in.Has("spectrum.csv")) {
    const CsvTable s = ReadCsvTable(in.Path("spectrum.csv"));
    const std::vector<double>& w = s.Column("omega");
    Figure f;
    f.file = "spectrum_psd.png";
    f.caption =
        "One-sided power spectral densities per rad/s, Welch's "
        "method, one panel per channel (spectrum.csv).";
    f.columns = 2;
    for (size_t j = 0; j < s.names.size(); ++j) {
      if (s.names[j].rfind("S_", 0) != 0) continue;
      Panel p;
      p.title = s.names[j].substr(2);
      p.x_label = "omega [rad/s]";
      p.y_label = WithUnit("S", s.units[j]);
      p.series.push_back(Line("", w, s.columns[j], "linespoints"));
      f.panels.push_back(p);
    }
    if (f.panels.size() == 1) f.columns = 1;
    if (!f.panels.empty()) page->AddFigure(f);
  }
  if (in.Has("rao.csv")) {
    const CsvTable r = ReadCsvTable(in.Path("rao.csv"));
    const std::vector<double>& w = r.Column("omega");
    Figure f;
    f.file = "spectrum_rao.png";
    const std::string input =
        has_json ? spec.StringAt("rao.input", "the input") : "the input";
    f.caption = "Transfer functions against " + input +
                ": amplitude |H|, phase and coherence gamma^2 (0.9 dashed), "
                "one row per channel (rao.csv).";
    f.columns = 3;
    for (size_t j = 0; j < r.names.size(); ++j) {
      if (r.names[j].rfind("rao_", 0) != 0) continue;
      const std::string n = r.names[j].substr(4);
      const int ph = r.Find("phase_" + n), co = r.Find("coherence_" + n);
      Panel a, p, c;
      a.title = n + ": |H|";
      a.x_label = p.x_label = c.x_label = "omega [rad/s]";
      a.y_label = WithUnit("|H|", r.units[j]);
      a.series.push_back(Line("", w, r.columns[j], "linespoints"));
      p.title = n + ": phase";
      p.y_label = "phase [deg]";
      if (ph >= 0) p.series.push_back(Line("", w, r.columns[ph], "points"));
      c.title = n + ": coherence";
      c.y_label = "gamma^2 [-]";
      if (co >= 0) {
        c.series.push_back(Line("", w, r.columns[co], "linespoints"));
        if (!w.empty()) {
          c.series.push_back(
              Line("", {w.front(), w.back()}, {0.9, 0.9}, "dashed"));
        }
      }
      f.panels.push_back(a);
      f.panels.push_back(p);
      f.panels.push_back(c);
    }
    if (!f.panels.empty()) page->AddFigure(f);
  }
  page->Subheading("Inputs");
  if (has_json) {
    page->Paragraph("Record " + spec.StringAt("record", "-") +
                    "; the settings are in the first table.");
    page->Preformatted("spectrum.json", ReadText(in.Path("spectrum.json")));
  }
}

// ---------------------------------------------------------------------------
// hydrofit decay: decay.json, decay_cycles.csv (and the record, if found)

void DecaySection(const Inputs& in, ReportPage* page) {
  page->Section("decay", "Free decay (hydrofit decay)");
  JsonValue d;
  const bool has_json = in.Has("decay.json");
  if (has_json) {
    d = ReadJsonFile(in.Path("decay.json"));
    const std::string q_unit = d.StringAt("pq.q_unit", "");
    page->Table(
        "Results (decay.json)", {"quantity", "value"},
        {{"record, channel",
          d.StringAt("record_file", "-") + ", " + d.StringAt("channel", "-")},
         {"window [s]", TextAt(d, "window_s")},
         {"equilibrium [" + d.StringAt("unit", "SI") + "]",
          TextAt(d, "equilibrium") + " (" + TextAt(d, "equilibrium_method") +
              ")"},
         {"extrema found / used",
          TextAt(d, "extrema_found") + " / " + TextAt(d, "extrema_used")},
         {"decrement rows", TextAt(d, "cycles_used")},
         {"damped period [s]", TextAt(d, "damped_period_s.mean") + " (std " +
                                   TextAt(d, "damped_period_s.std") + ")"},
         {"natural period [s]", TextAt(d, "natural_period_s")},
         {"mean damping ratio", TextAt(d, "damping_ratio_mean")},
         {"p", TextAt(d, "pq.p") + " +- " + TextAt(d, "pq.p_std_error")},
         {"q [" + q_unit + "]",
          TextAt(d, "pq.q") + " +- " + TextAt(d, "pq.q_std_error")},
         {"amplitude range of the fit", TextAt(d, "pq.amplitude_min") + " .. " +
                                            TextAt(d, "pq.amplitude_max")},
         {"rms residual of zeta", TextAt(d, "pq.rms_residual")}});
    const JsonValue* dim = d.Find("dimensional");
    if (dim != nullptr && dim->is_object()) {
      page->Table(
          "Dimensional damping", {"quantity", "value", "unit"},
          {{"m", TextAt(*dim, "mass"), dim->StringAt("mass_unit", "")},
           {"C", TextAt(*dim, "stiffness"),
            dim->StringAt("stiffness_unit", "")},
           {"B1", TextAt(*dim, "b1") + " +- " + TextAt(*dim, "b1_std_error"),
            dim->StringAt("b1_unit", "")},
           {"B2", TextAt(*dim, "b2") + " +- " + TextAt(*dim, "b2_std_error"),
            dim->StringAt("b2_unit", "")}});
    }
    page->Subheading("Warnings and notes");
    std::vector<std::string> items = Strings(d.Find("warnings"));
    for (const std::string& n : Strings(d.Find("notes"))) {
      items.push_back("note: " + n);
    }
    page->List(items, "No warnings.");
  } else {
    page->Note("decay.json is missing from " + in.dir.string() + ".");
  }
  if (in.Has("decay_cycles.csv")) {
    const CsvTable c = ReadCsvTable(in.Path("decay_cycles.csv"));
    const std::vector<double>& x = c.Column("amplitude");
    const std::string unit = c.units[c.Find("amplitude")];
    Figure f;
    f.file = "decay_damping.png";
    f.caption =
        "Damping ratio per decrement row against its amplitude X "
        "(points) with the fitted line zeta = p + q X, and the "
        "damped and natural periods per row (decay_cycles.csv, "
        "decay.json).";
    f.columns = 2;
    Panel z;
    z.title = "damping ratio";
    z.key = "top left";
    z.x_label = WithUnit("amplitude X", unit);
    z.y_label = "zeta [-]";
    z.series.push_back(Line("per row", x, c.Column("damping_ratio"), "points"));
    if (has_json) {
      const double p = d.NumberAt("pq.p"), q = d.NumberAt("pq.q");
      const double lo = d.NumberAt("pq.amplitude_min");
      const double hi = d.NumberAt("pq.amplitude_max");
      if (std::isfinite(p) && std::isfinite(q) && std::isfinite(lo) &&
          std::isfinite(hi)) {
        char label[96];
        std::snprintf(label, sizeof(label), "p + q X (p = %.4g, q = %.4g)", p,
                      q);
        z.series.push_back(Line(label, {lo, hi}, {p + q * lo, p + q * hi}));
      }
    }
    Panel t;
    t.title = "periods";
    t.x_label = z.x_label;
    t.y_label = "period [s]";
    t.series.push_back(
        Line("damped (crossings)", x, c.Column("period_crossings"), "points"));
    t.series.push_back(
        Line("natural", x, c.Column("natural_period"), "points"));
    f.panels = {z, t};
    f.height_px = 420;
    page->AddFigure(f);

    // the record itself, when its path (as given to hydrofit decay) can be
    // found from here and holds the channel
    const std::string record = has_json ? d.StringAt("record_file") : "";
    const std::string channel = has_json ? d.StringAt("channel") : "";
    const std::string time_column =
        has_json ? d.StringAt("settings.time_column", "time") : "time";
    if (!record.empty() && fs::is_regular_file(record)) {
      CsvTable r;
      bool ok = true;
      try {
        r = ReadCsvTable(record);
      } catch (const InputError& e) {
        ok = false;
        page->Note(std::string("the record could not be plotted: ") + e.what());
      }
      const int tj = ok ? r.Find(time_column) : -1;
      const int xj = ok ? r.Find(channel) : -1;
      if (tj >= 0 && xj >= 0) {
        // amplitudes are in SI; the record may be in deg
        const double to_record =
            r.units[xj] == "deg" && d.StringAt("unit") == "rad" ? 180.0 / kPi
                                                                : 1.0;
        const double eq = d.NumberAt("equilibrium") * to_record;
        Figure g;
        g.file = "decay_record.png";
        g.caption = "The record's " + channel + " (" + record +
                    ") with the extrema used (points) and the equilibrium "
                    "(dashed).";
        Panel p;
        p.x_label = "time [s]";
        p.y_label = WithUnit(channel, r.units[xj]);
        p.series.push_back(Line("record", r.columns[tj], r.columns[xj]));
        // the extrema, signed as the record is at their times
        std::vector<double> et, ex;
        const std::vector<double>& rt = r.columns[tj];
        const std::vector<double>& rx = r.columns[xj];
        auto add = [&](double time, double amplitude) {
          if (!std::isfinite(time) || rt.empty()) return;
          const size_t k = std::min<size_t>(
              rt.size() - 1,
              std::lower_bound(rt.begin(), rt.end(), time) - rt.begin());
          const double sign = rx[k] >= eq ? 1.0 : -1.0;
          et.push_back(time);
          ex.push_back(eq + sign * std::abs(amplitude) * to_record);
        };
        const std::vector<double>& t1 = c.Column("time_first");
        const std::vector<double>& a1 = c.Column("amplitude_first");
        const std::vector<double>& t2 = c.Column("time_second");
        const std::vector<double>& a2 = c.Column("amplitude_second");
        for (size_t k = 0; k < t1.size(); ++k) {
          if (k == 0 || t1[k] != t2[k - 1]) add(t1[k], a1[k]);
          add(t2[k], a2[k]);
        }
        p.series.push_back(Line("extrema used", et, ex, "points"));
        if (!rt.empty() && std::isfinite(eq)) {
          p.series.push_back(
              Line("equilibrium", {rt.front(), rt.back()}, {eq, eq}, "dashed"));
        }
        g.panels = {p};
        g.height_px = 380;
        page->AddFigure(g);
      }
    } else if (!record.empty()) {
      page->Paragraph("The record " + record +
                      " is not found from here, so it is not plotted.");
    }
  } else {
    page->Note("decay_cycles.csv is missing from " + in.dir.string() + ".");
  }
  page->Subheading("Inputs");
  if (has_json) {
    page->Preformatted("decay.json (settings under \"settings\")",
                       ReadText(in.Path("decay.json")));
  }
  if (in.Has("fit_seed.yaml")) {
    page->Preformatted("fit_seed.yaml", ReadText(in.Path("fit_seed.yaml")));
  }
}

// ---------------------------------------------------------------------------
// hydrofit sensitivity: sensitivity.json (sensitivity.csv and sweeps.csv
// hold the same numbers in tables)

void SensitivitySection(const Inputs& in, ReportPage* page) {
  page->Section("sensitivity", "Sensitivity (hydrofit sensitivity)");
  if (!in.Has("sensitivity.json")) {
    page->Note("sensitivity.json is missing from " + in.dir.string() +
               ": the section reads its derivatives, elasticities and "
               "sweeps from that file, so it shows nothing else.");
    return;
  }
  const JsonValue j = ReadJsonFile(in.Path("sensitivity.json"));
  page->Table(
      "Study (sensitivity.json)", {"item", "value"},
      {{"name", j.StringAt("name", "-")},
       {"case file", j.StringAt("case_file", "-")},
       {"parameters file", j.StringAt("params_file", "-")},
       {"derivatives", j.StringAt("derivatives", "-")},
       {"Jet runs, double runs",
        TextAt(j, "jet_passes") + ", " + TextAt(j, "double_runs")},
       {"Jet / double mismatch", TextAt(j, "jet_double_mismatch")},
       {"simulated duration [s], output step [s]",
        TextAt(j, "simulated_duration_s") + ", " + TextAt(j, "output_step_s")},
       {"swept", TextAt(j, "swept")},
       {"wall time [s]", TextAt(j, "wall_time_s")}});

  // the parameters: name -> nominal value and sweep factors
  struct Param {
    std::string name, unit;
    double nominal = kNaN;
    std::vector<double> factors;
  };
  std::vector<Param> params;
  const JsonValue* jp = j.Find("parameters");
  if (jp != nullptr && jp->is_array()) {
    std::vector<std::vector<std::string>> rows;
    for (const JsonValue& p : jp->items()) {
      Param q;
      q.name = p.StringAt("name", "?");
      q.unit = p.StringAt("unit", "-");
      q.nominal = p.NumberAt("nominal");
      const JsonValue* sw = p.Find("sweep");
      std::string sweep = "-";
      if (sw != nullptr && sw->is_object()) {
        q.factors = Numbers(sw->Find("factors"));
        const std::vector<double> v = Numbers(sw->Find("values"));
        if (!v.empty()) {
          sweep = Fmt(v.front()) + " .. " + Fmt(v.back()) + " (" +
                  std::to_string(v.size()) + " points)";
        }
      }
      rows.push_back({q.name, p.StringAt("kind", "-"), q.unit, Fmt(q.nominal),
                      p.StringAt("nominal_from", "-"), sweep});
      params.push_back(q);
    }
    page->Subheading("Parameters");
    page->Table("Parameters at the nominal point, and their sweeps (SI)",
                {"parameter", "kind", "unit", "nominal", "nominal from",
                 "sweep"},
                rows);
  }
  const auto param = [&](const std::string& name) -> const Param* {
    for (const Param& p : params) {
      if (p.name == name) return &p;
    }
    return nullptr;
  };

  const JsonValue* js = j.Find("statistics");
  if (js == nullptr || !js->is_array() || js->items().empty()) {
    page->Note("sensitivity.json has no statistics.");
  } else {
    std::vector<std::vector<std::string>> stat_rows, rows;
    Figure tornado;
    tornado.file = "sensitivity_tornado.png";
    tornado.caption =
        "Elasticities (p / S) dS/dp of each statistic, one panel per "
        "statistic, the most influential parameter (rank 1) on top; orange "
        "bars raise the statistic, blue bars lower it; an undefined "
        "elasticity has no bar (sensitivity.json).";
    Figure sweeps;
    sweeps.file = "sensitivity_sweeps.png";
    sweeps.caption =
        "Sweeps: each statistic against the factor p / p0 on one parameter "
        "at a time (points and line), with the tangent S0 + dS/dp p0 "
        "(f - 1) of the derivative at the nominal point (dashed, same "
        "colour) (sensitivity.json).";
    std::vector<std::string> left_out;
    for (const JsonValue& st : js->items()) {
      const std::string name = st.StringAt("name", "?");
      const std::string unit = st.StringAt("unit", "");
      const double nominal = st.NumberAt("nominal");
      const JsonValue* window = st.Find("window");
      std::string ranking;
      for (const std::string& r : Strings(st.Find("ranking"))) {
        ranking += (ranking.empty() ? "" : ", ") + r;
      }
      stat_rows.push_back({name, st.StringAt("channel", "-"),
                           st.StringAt("statistic", "-"), unit,
                           Fmt(VectorEntry(window, 0)) + " .. " +
                               Fmt(VectorEntry(window, 1)),
                           TextAt(st, "samples"), Fmt(nominal), ranking});
      const JsonValue* sens = st.Find("sensitivities");
      if (sens == nullptr || !sens->is_array()) continue;

      // tornado: bars ordered by rank, rank 1 at the top (largest y)
      std::vector<const JsonValue*> ranked;
      for (const JsonValue& e : sens->items()) ranked.push_back(&e);
      std::stable_sort(ranked.begin(), ranked.end(),
                       [](const JsonValue* a, const JsonValue* b) {
                         return a->NumberAt("rank") < b->NumberAt("rank");
                       });
      Panel t;
      t.title = WithUnit(name, unit);
      t.x_label = "elasticity [-]";
      t.key = "off";
      Series up = Line("raises S", {}, {}, "bars");
      Series down = Line("lowers S", {}, {}, "bars");
      up.colour = 1;
      down.colour = 0;
      const size_t n = ranked.size();
      t.y_tick_labels.resize(n);
      for (size_t k = 0; k < n; ++k) {
        const JsonValue& e = *ranked[k];
        const double el = e.NumberAt("elasticity");
        const double y = static_cast<double>(n - 1 - k);
        t.y_tick_labels[n - 1 - k] = e.StringAt("parameter", "?") +
                                     (std::isfinite(el) ? "" : " (undefined)");
        up.x.push_back(el >= 0.0 ? el : kNaN);
        up.y.push_back(y);
        down.x.push_back(el < 0.0 ? el : kNaN);
        down.y.push_back(y);
      }
      t.series = {up, down};
      tornado.panels.push_back(t);

      // sweeps and tangents
      // loads in kN or MN
      const Scaled sc = ScaleFor(unit, std::abs(nominal));
      Panel w;
      w.title = name;
      w.x_label = "factor p / p0 [-]";
      w.y_label = WithUnit(st.StringAt("statistic", "S"), sc.unit);
      w.key = "outside right top";
      int colour = 0;
      for (const JsonValue& e : sens->items()) {
        const std::string pname = e.StringAt("parameter", "?");
        const JsonValue* sw = e.Find("sweep");
        const double d = e.NumberAt("derivative");
        rows.push_back(
            {name, pname, TextAt(e, "derivative"),
             e.StringAt("derivative_unit", "-"),
             TextAt(e, "elasticity"), TextAt(e, "rank"),
             sw != nullptr && sw->is_object()
                 ? Fmt(sw->NumberAt("min")) + " .. " + Fmt(sw->NumberAt("max"))
                 : "-",
             sw != nullptr && sw->is_object() ? TextAt(*sw, "local_slope")
                                              : "-",
             sw != nullptr && sw->is_object() ? TextAt(*sw, "nonlinearity")
                                              : "-",
             sw != nullptr && sw->is_object()
                 ? sw->StringAt("assessment", "-")
                 : "-"});
        const Param* p = param(pname);
        if (sw == nullptr || !sw->is_object() || p == nullptr) continue;
        const std::vector<double> values = Numbers(sw->Find("statistic"));
        bool factors_ok = !p->factors.empty() &&
                          p->factors.size() == values.size();
        for (double f : p->factors) factors_ok = factors_ok && std::isfinite(f);
        if (!factors_ok) {
          left_out.push_back(name + " / " + pname);
          continue;
        }
        Series curve =
            Line(pname, p->factors, Times(values, sc.factor), "linespoints");
        curve.colour = colour;
        w.series.push_back(curve);
        const double lo = *std::min_element(p->factors.begin(),
                                            p->factors.end());
        const double hi = *std::max_element(p->factors.begin(),
                                            p->factors.end());
        if (std::isfinite(d) && std::isfinite(nominal) &&
            std::isfinite(p->nominal)) {
          Series tangent = Line(
              "", {lo, hi},
              Times({nominal + d * p->nominal * (lo - 1.0),
                     nominal + d * p->nominal * (hi - 1.0)},
                    sc.factor),
              "dashed");
          tangent.colour = colour;
          w.series.push_back(tangent);
        }
        ++colour;
      }
      if (!w.series.empty()) sweeps.panels.push_back(w);
    }
    page->Subheading("Statistics");
    page->Table("Statistics at the nominal point, and the parameters most "
                "influential first",
                {"statistic", "channel", "kind", "unit", "window [s]",
                 "samples", "nominal", "ranking"},
                stat_rows);
    page->Subheading("Derivatives, elasticities and ranks");
    page->Table(
        "Per statistic and parameter: the derivative dS/dp (automatic "
        "differentiation at the nominal point), the elasticity (p / S) "
        "dS/dp, the rank (1 = most influential), and over the sweep the "
        "range of S, the local slope, the nonlinearity and its assessment",
        {"statistic", "parameter", "dS/dp", "unit", "elasticity", "rank",
         "sweep min .. max", "local slope", "nonlinearity", "assessment"},
        rows);
    tornado.columns = tornado.panels.size() > 1 ? 2 : 1;
    page->Subheading("Tornado charts");
    page->AddFigure(tornado);
    if (!sweeps.panels.empty()) {
      sweeps.columns = 2;
      page->Subheading("Sweeps");
      page->AddFigure(sweeps);
    } else {
      page->Paragraph("No sweeps in sensitivity.json (--no-sweep), so no "
                      "sweep curves.");
    }
    if (!left_out.empty()) {
      std::string list;
      for (const std::string& s : left_out) {
        list += (list.empty() ? "" : "; ") + s;
      }
      page->Note("sweeps left out of the figure (no factor p / p0: the "
                 "nominal value is 0): " + list);
    }
  }
  page->Subheading("Warnings");
  page->List(Strings(j.Find("warnings")), "No warnings.");

  page->Subheading("Inputs");
  // the paths as given to hydrofit sensitivity: shown when found from here
  for (const char* key : {"case_file", "params_file"}) {
    const std::string path = j.StringAt(key);
    if (!path.empty() && fs::is_regular_file(path)) {
      page->Preformatted(path, ReadText(path));
    } else if (!path.empty()) {
      page->Paragraph("The " + std::string(key) + " was " + path +
                      " (not found from here, so not shown).");
    }
  }
  page->Preformatted("sensitivity.json",
                     ReadText(in.Path("sensitivity.json")));
}

// ---------------------------------------------------------------------------
// hydrofit batch: batch.json (batch.csv holds the same rows)

// The number a varied value's text is, or NaN ("jonswap").
double ValueNumber(const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' ? x : kNaN;
}

// Where the probability plot puts the i-th of n sorted extremes (Gringorten's
// plotting position is biased less for Gumbel, but Weibull's i / (n + 1) is
// what most guidance draws): the Gumbel reduced variate of its probability,
// for maxima -ln(-ln p), for minima ln(-ln(1 - p)).
double ReducedVariate(size_t i, size_t n, bool minima) {
  const double p = static_cast<double>(i + 1) / static_cast<double>(n + 1);
  return minima ? std::log(-std::log(1.0 - p)) : -std::log(-std::log(p));
}

void BatchSection(const Inputs& in, ReportPage* page) {
  page->Section("batch", "Batch (hydrofit batch)");
  if (!in.Has("batch.json")) {
    page->Note("batch.json is missing from " + in.dir.string() +
               ": the section reads the runs and their statistics from "
               "that file, so it shows nothing else.");
    return;
  }
  const JsonValue j = ReadJsonFile(in.Path("batch.json"));
  std::vector<std::string> keys;
  std::string vary_text;
  if (const JsonValue* vary = j.Find("vary"); vary && vary->is_object()) {
    for (const auto& [key, values] : vary->members()) {
      keys.push_back(key);
      vary_text += (vary_text.empty() ? "" : "; ") + key + " " +
                   values.ToText();
    }
  }
  // a table's keys come first (batch.json keys: every varied key in order)
  if (const JsonValue* all = j.Find("keys"); all && all->is_array()) {
    keys = Strings(all);
  }
  if (const JsonValue* table = j.Find("table"); table && table->is_object()) {
    vary_text = "the rows of " + table->StringAt("file", "?") + " (" +
                TextAt(*table, "rows") + ", keys " +
                TextAt(*table, "keys") + ")" +
                (vary_text.empty() ? "" : ", each with " + vary_text);
  }
  page->Table(
      "Batch (batch.json)", {"item", "value"},
      {{"name", j.StringAt("name", "-")},
       j.StringAt("fit_file").empty()
           ? std::vector<std::string>{"case file", j.StringAt("case_file", "-")}
           : std::vector<std::string>{"fit file", j.StringAt("fit_file")},
       {"varied", vary_text.empty() ? "-" : vary_text},
       {"combined", j.StringAt("combine", "-")},
       {"runs planned, finished, failed",
        TextAt(j, "runs_planned") + ", " + TextAt(j, "runs_finished") + ", " +
            TextAt(j, "runs_failed")},
       {"statistics from [s]", TextAt(j, "statistics_from_s")},
       {"ranks x threads", TextAt(j, "ranks") + " x " +
                               TextAt(j, "threads_per_rank")},
       {"wall time [s]", TextAt(j, "wall_time_s")}});
  const JsonValue* complete = j.Find("complete");
  if (complete == nullptr || !complete->bool_value()) {
    page->Note("The batch did not finish (complete: false): the statistics "
               "below are over the runs that did. 'hydrofit batch ... "
               "--resume' runs the rest.");
  }

  // the runs: their varied values and statistics
  struct Run {
    std::vector<std::string> values;  // in the order of keys
    std::string status, error;
    std::vector<double> stats;  // in the order of names
  };
  std::vector<std::string> names, units;
  std::vector<Run> runs;
  const JsonValue* jr = j.Find("runs");
  const JsonValue* jsum = j.Find("summary");
  if (jsum != nullptr && jsum->is_array() && !jsum->items().empty()) {
    if (const JsonValue* st = jsum->items()[0].Find("statistics");
        st && st->is_object()) {
      for (const auto& [name, v] : st->members()) {
        names.push_back(name);
        units.push_back(v.StringAt("unit", ""));
      }
    }
  }
  std::vector<std::vector<std::string>> failed;
  if (jr != nullptr && jr->is_array()) {
    for (const JsonValue& r : jr->items()) {
      Run run;
      run.status = r.StringAt("status", "?");
      run.error = r.StringAt("error", "");
      const JsonValue* v = r.Find("values");
      for (const std::string& k : keys) {
        const JsonValue* x = v != nullptr ? v->Find(k) : nullptr;
        run.values.push_back(x == nullptr ? "" : x->is_string() ? x->string()
                                                                : x->ToText());
      }
      const JsonValue* st = r.Find("statistics");
      for (const std::string& n : names) {
        const JsonValue* x = st != nullptr ? st->Find(n) : nullptr;
        run.stats.push_back(x != nullptr && x->is_number() ? x->number()
                                                           : kNaN);
      }
      if (run.status == "failed") {
        std::string values;
        for (size_t k = 0; k < keys.size(); ++k) {
          values += (k ? ", " : "") + keys[k] + " = " + run.values[k];
        }
        failed.push_back({TextAt(r, "run"), values, run.error});
      }
      runs.push_back(std::move(run));
    }
  }
  if (!failed.empty()) {
    page->Subheading("Failed runs");
    page->Table("Runs that failed, with their errors (batch.csv)",
                {"run", "values", "error"}, failed);
  }

  // per group (the varied values but the seed) and statistic: the spread
  std::vector<std::vector<std::string>> rows;
  if (jsum != nullptr && jsum->is_array()) {
    for (const JsonValue& g : jsum->items()) {
      std::string group;
      if (const JsonValue* v = g.Find("values"); v && v->is_object()) {
        for (const auto& [k, x] : v->members()) {
          group += (group.empty() ? "" : ", ") + k + " = " +
                   (x.is_string() ? x.string() : x.ToText());
        }
      }
      const JsonValue* st = g.Find("statistics");
      if (st == nullptr || !st->is_object()) continue;
      for (const auto& [name, v] : st->members()) {
        const JsonValue* ci = v.Find("ci95_of_mean");
        rows.push_back(
            {group.empty() ? "all runs" : group, WithUnit(name, v.StringAt("unit")),
             TextAt(v, "runs"), TextAt(v, "mean"), TextAt(v, "std"),
             TextAt(v, "min"), TextAt(v, "max"),
             ci != nullptr && ci->is_array()
                 ? Fmt(VectorEntry(ci, 0)) + " .. " + Fmt(VectorEntry(ci, 1))
                 : "-",
             v.Find("gumbel") != nullptr
                 ? TextAt(v, "gumbel.most_probable") + " (95 %: " +
                       Fmt(VectorEntry(v.At("gumbel.most_probable_ci95"), 0)) +
                       " .. " +
                       Fmt(VectorEntry(v.At("gumbel.most_probable_ci95"), 1)) +
                       "; scale " + TextAt(v, "gumbel.scale") + ")"
                 : "-"});
      }
    }
  }
  page->Subheading("Statistics over the runs");
  page->Paragraph(
      "Per group of runs that share every varied value but waves.seed, and "
      "per statistic: the mean over the runs that finished, their standard "
      "deviation (n - 1), the extremes, and the 95 % interval of the mean "
      "(Student's t, the runs taken as independent samples: where the mean "
      "of many more seeds would lie, not where one more run would). For a "
      "max or min over 3 runs or more, the Gumbel distribution fitted to "
      "them by moments: its mode is the most probable extreme of one run of "
      "this duration, given with its 95 % interval (the moment estimator's "
      "standard error sqrt(1.1678 / n) x scale, Student's t).");
  page->Table("Statistics by group (batch.json summary)",
              {"group", "statistic", "runs", "mean", "std", "min", "max",
               "95 % interval of the mean",
               "Gumbel most probable (95 % interval; scale)"},
              rows);
  if (names.empty() || runs.empty()) return;

  // the statistics against the varied values: x the first varied key but
  // the seed (the seed itself in a seed study), a series per combination
  // of the other keys but the seed; every run a point, each group's mean a
  // line through them
  int x_key = -1, seed_key = -1;
  for (size_t k = 0; k < keys.size(); ++k) {
    if (keys[k] == "waves.seed") {
      seed_key = static_cast<int>(k);
    } else if (x_key < 0) {
      x_key = static_cast<int>(k);
    }
  }
  const bool seeds_only = x_key < 0;
  if (seeds_only) x_key = seed_key;
  if (x_key < 0) return;
  bool numeric = true;
  std::vector<std::string> x_texts;  // the values of the x key, in order
  for (const Run& r : runs) {
    numeric = numeric && std::isfinite(ValueNumber(r.values[x_key]));
    if (std::find(x_texts.begin(), x_texts.end(), r.values[x_key]) ==
        x_texts.end()) {
      x_texts.push_back(r.values[x_key]);
    }
  }
  auto x_of = [&](const Run& r) {
    return numeric ? ValueNumber(r.values[x_key])
                   : static_cast<double>(std::find(x_texts.begin(),
                                                   x_texts.end(),
                                                   r.values[x_key]) -
                                         x_texts.begin());
  };
  // the series: the other keys' values but the seed
  auto series_of = [&](const Run& r) {
    std::string label;
    for (size_t k = 0; k < keys.size(); ++k) {
      if (static_cast<int>(k) == x_key || static_cast<int>(k) == seed_key) {
        continue;
      }
      label += (label.empty() ? "" : ", ") + keys[k] + " " + r.values[k];
    }
    return label;
  };
  std::vector<std::string> labels;
  for (const Run& r : runs) {
    const std::string l = series_of(r);
    if (std::find(labels.begin(), labels.end(), l) == labels.end()) {
      labels.push_back(l);
    }
  }
  auto usable = [](const Run& r, size_t s) {
    return (r.status == "ok" || r.status == "resumed") &&
           std::isfinite(r.stats[s]);
  };
  // loads in kN or MN
  std::vector<Scaled> scale(names.size());
  for (size_t s = 0; s < names.size(); ++s) {
    std::vector<double> v;
    for (const Run& r : runs) v.push_back(r.stats[s]);
    scale[s] = ScaleFor(units[s], MaxAbs(v));
  }
  auto y_of = [&](size_t s, double v) { return v * scale[s].factor; };
  Figure against;
  against.file = "batch_statistics.png";
  against.columns = names.size() > 1 ? 2 : 1;
  const std::string x_name = keys[x_key];
  if (seeds_only) {
    against.caption =
        "Each statistic per seed (points), with the mean over the seeds "
        "(solid), the 95 % interval of the mean (dashed) and, for a max or "
        "min, the Gumbel most probable extreme of one run (dashed, a colour "
        "of its own) (batch.json).";
  } else {
    against.caption =
        "Each statistic against " + x_name +
        (numeric ? "" : " (the values in order: " + [&] {
          std::string t;
          for (size_t i = 0; i < x_texts.size(); ++i) {
            t += (i ? ", " : "") + std::to_string(i) + " " + x_texts[i];
          }
          return t;
        }() + ")") +
        ": every run a point, " +
        (seed_key >= 0 ? "the mean over the seeds a line through them, "
                       : "a line through them, ") +
        (labels.size() > 1 ? "a colour per value of the other varied keys "
                           : "") +
        "(batch.json).";
  }
  for (size_t s = 0; s < names.size(); ++s) {
    Panel p;
    p.title = WithUnit(names[s], scale[s].unit);
    p.x_label = seeds_only ? "waves.seed" : x_name;
    p.y_label = "[" + (scale[s].unit.empty() ? "-" : scale[s].unit) + "]";
    p.key = "below";
    if (seeds_only) {
      Series points = Line("runs", {}, {}, "points");
      for (const Run& r : runs) {
        if (!usable(r, s)) continue;
        points.x.push_back(x_of(r));
        points.y.push_back(y_of(s, r.stats[s]));
      }
      if (points.x.empty()) continue;
      const double lo = *std::min_element(points.x.begin(), points.x.end());
      const double hi = *std::max_element(points.x.begin(), points.x.end());
      p.series.push_back(points);
      const JsonValue& g0 = jsum->items()[0];
      const JsonValue* st = g0.Find("statistics")->Find(names[s]);
      const double mean = st != nullptr ? st->NumberAt("mean") : kNaN;
      const JsonValue* ci = st != nullptr ? st->Find("ci95_of_mean") : nullptr;
      if (std::isfinite(mean)) {
        Series m = Line("mean", {lo, hi}, {y_of(s, mean), y_of(s, mean)});
        m.colour = 1;
        p.series.push_back(m);
      }
      if (ci != nullptr && ci->is_array()) {
        const double c0 = y_of(s, VectorEntry(ci, 0));
        const double c1 = y_of(s, VectorEntry(ci, 1));
        Series a = Line("95 % interval of the mean", {lo, hi}, {c0, c0},
                        "dashed");
        Series b = Line("", {lo, hi}, {c1, c1}, "dashed");
        a.colour = b.colour = 1;
        p.series.push_back(a);
        p.series.push_back(b);
      }
      const double mpm =
          st != nullptr ? st->NumberAt("gumbel.most_probable") : kNaN;
      if (std::isfinite(mpm)) {
        Series g = Line("Gumbel most probable", {lo, hi},
                        {y_of(s, mpm), y_of(s, mpm)}, "dashed");
        g.colour = 2;
        p.series.push_back(g);
      }
    } else {
      for (size_t l = 0; l < labels.size(); ++l) {
        Series points = Line(labels.size() > 1 ? labels[l] : "runs", {}, {},
                             "points");
        points.colour = static_cast<int>(l % 8);
        // the mean per x value of this series' runs
        std::vector<double> xs, sums, counts;
        for (const Run& r : runs) {
          if (!usable(r, s) || series_of(r) != labels[l]) continue;
          const double x = x_of(r);
          points.x.push_back(x);
          points.y.push_back(y_of(s, r.stats[s]));
          const size_t at = std::find(xs.begin(), xs.end(), x) - xs.begin();
          if (at == xs.size()) {
            xs.push_back(x);
            sums.push_back(0.0);
            counts.push_back(0.0);
          }
          sums[at] += r.stats[s];
          counts[at] += 1.0;
        }
        if (points.x.empty()) continue;
        std::vector<size_t> order(xs.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(),
                  [&](size_t a, size_t b) { return xs[a] < xs[b]; });
        Series line = Line("", {}, {});
        line.colour = points.colour;
        for (size_t i : order) {
          line.x.push_back(xs[i]);
          line.y.push_back(y_of(s, sums[i] / counts[i]));
        }
        p.series.push_back(points);
        p.series.push_back(line);
      }
      if (labels.size() <= 1) p.key = "off";
    }
    if (!p.series.empty()) against.panels.push_back(p);
  }
  if (!against.panels.empty()) page->AddFigure(against);

  // a seed study's maxima and minima on Gumbel probability paper: the
  // sorted extremes against the reduced variate of their plotting
  // position, and the fitted distribution, a straight line there
  if (!seeds_only) return;
  Figure paper;
  paper.file = "batch_gumbel.png";
  paper.caption =
      "The extremes over the seeds on Gumbel probability paper: the sorted "
      "values (points) at the reduced variate of their plotting position "
      "i / (n + 1) (maxima -ln(-ln p), minima ln(-ln(1 - p))), and the "
      "distribution fitted by moments (line): points along the line say the "
      "Gumbel model holds; its value at 0 is the most probable extreme "
      "(batch.json).";
  paper.columns = 2;
  for (size_t s = 0; s < names.size(); ++s) {
    const std::string kind = names[s].substr(names[s].rfind('.') + 1);
    if (kind != "max" && kind != "min") continue;
    const JsonValue* st = jsum->items()[0].Find("statistics")->Find(names[s]);
    const double mu = st != nullptr ? st->NumberAt("gumbel.most_probable") : kNaN;
    const double beta = st != nullptr ? st->NumberAt("gumbel.scale") : kNaN;
    if (!std::isfinite(mu) || !std::isfinite(beta)) continue;
    const bool minima = kind == "min";
    std::vector<double> x;
    for (const Run& r : runs) {
      if (usable(r, s)) x.push_back(r.stats[s]);
    }
    std::sort(x.begin(), x.end());
    Panel p;
    p.title = WithUnit(names[s], scale[s].unit);
    p.x_label = "Gumbel reduced variate [-]";
    p.y_label = "[" + (scale[s].unit.empty() ? "-" : scale[s].unit) + "]";
    p.key = "top left";
    Series points = Line("seeds", {}, {}, "points");
    for (size_t i = 0; i < x.size(); ++i) {
      points.x.push_back(ReducedVariate(i, x.size(), minima));
      points.y.push_back(y_of(s, x[i]));
    }
    const double y0 = points.x.front(), y1 = points.x.back();
    // maxima: x = mu + beta y; minima (y = ln(-ln(1 - p))): x = mu + beta y
    Series fit = Line("Gumbel fit", {y0, y1},
                      {y_of(s, mu + beta * y0), y_of(s, mu + beta * y1)});
    fit.colour = 1;
    p.series = {points, fit};
    paper.panels.push_back(p);
  }
  if (!paper.panels.empty()) {
    if (paper.panels.size() == 1) paper.columns = 1;
    page->AddFigure(paper);
  }
}

// ---------------------------------------------------------------------------

struct SectionKind {
  const char* id;
  /// Any of these files in DIR makes the section appear.
  std::vector<const char*> files;
  const char* comparison_prefix;  ///< or a file starting with this ("" none)
  void (*build)(const Inputs&, ReportPage*);
};

// The sections, in report order.
const std::vector<SectionKind>& Sections() {
  static const std::vector<SectionKind> kSections = {
      {"simulate", {"summary.json", "timeseries.csv"}, "", SimulateSection},
      {"irf", {"irf.json", "kernel.csv", "reconstruction.csv"}, "", IrfSection},
      {"fit", {"fit.json"}, "comparison_", FitSection},
      {"compare", {"compare.json"}, "", CompareSection},
      {"spectrum",
       {"spectrum.json", "spectrum.csv", "rao.csv"},
       "",
       SpectrumSection},
      {"decay", {"decay.json", "decay_cycles.csv"}, "", DecaySection},
      {"sensitivity",
       {"sensitivity.json", "sensitivity.csv", "sweeps.csv"},
       "",
       SensitivitySection},
      {"batch", {"batch.json", "batch.csv"}, "", BatchSection},
  };
  return kSections;
}

std::string NowUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string DefaultTitle(const Inputs& in,
                         const std::vector<std::string>& sections) {
  try {
    if (in.Has("summary.json")) {
      const std::string name =
          ReadJsonFile(in.Path("summary.json")).StringAt("case_name");
      if (!name.empty()) return "hydrofit report: " + name;
    }
    if (in.Has("sensitivity.json") && !in.Has("fit.json")) {
      const std::string name =
          ReadJsonFile(in.Path("sensitivity.json")).StringAt("name");
      if (!name.empty()) return "hydrofit report: sensitivity " + name;
    }
    if (in.Has("fit.json")) {
      const JsonValue f = ReadJsonFile(in.Path("fit.json"));
      const std::string name = f.StringAt("name");
      return "hydrofit report: fit " +
             (name.empty() ? f.StringAt("fit_file", "") : name);
    }
    if (in.Has("batch.json") && !in.Has("summary.json")) {
      const std::string name =
          ReadJsonFile(in.Path("batch.json")).StringAt("name");
      if (!name.empty()) return "hydrofit report: batch " + name;
    }
    if (in.Has("compare.json")) {
      const JsonValue f = ReadJsonFile(in.Path("compare.json"));
      const std::string name = f.StringAt("name");
      return "hydrofit report: compare " +
             (name.empty() ? f.StringAt("fit_file", "") : name);
    }
  } catch (const InputError&) {
    // the section reports the error; the title falls back to the directory
  }
  std::string words;
  for (const std::string& s : sections)
    words += (words.empty() ? "" : ", ") + s;
  return "hydrofit report: " + words + " in " + in.dir.string();
}

}  // namespace
}  // namespace report

ReportResult RunReportJob(const std::string& dir,
                          const ReportOptions& options) {
  namespace fs = std::filesystem;
  using report::ReportPage;
  if (!fs::is_directory(dir)) {
    throw InputError(
        dir + ": " +
        (fs::exists(dir) ? "not a directory" : "no such directory") +
        "; expected the output directory of a hydrofit command "
        "(simulate, irf, fit, compare, spectrum, decay, sensitivity or "
        "batch)");
  }
  if (options.width_px < 300 || options.width_px > 4000) {
    throw InputError("--width: got " + std::to_string(options.width_px) +
                     ", expected a width in pixels from 300 to 4000");
  }
  report::Inputs in{fs::path(dir)};
  ReportPage page;
  ReportResult result;
  for (const report::SectionKind& s : report::Sections()) {
    bool present = false;
    for (const char* f : s.files) present = present || in.Has(f);
    if (*s.comparison_prefix != '\0') {
      present = present || !in.Glob(s.comparison_prefix, ".csv").empty();
    }
    // the comparison files of hydrofit compare belong to its section
    if (std::strcmp(s.id, "fit") == 0 && !in.Has("fit.json") &&
        in.Has("compare.json")) {
      present = false;
    }
    if (!present) continue;
    result.sections.push_back(s.id);
    s.build(in, &page);
  }
  if (result.sections.empty()) {
    throw InputError(
        dir +
        ": no hydrofit outputs found; expected timeseries.csv or "
        "summary.json (hydrofit simulate), kernel.csv, "
        "reconstruction.csv or irf.json (irf), fit.json or "
        "comparison_<record>.csv (fit), compare.json (compare), spectrum.csv, spectrum.json or "
        "rao.csv (spectrum), decay.json or decay_cycles.csv (decay), "
        "sensitivity.json, sensitivity.csv or sweeps.csv (sensitivity), "
        "batch.json or batch.csv (batch)");
  }
  result.notes = page.notes();

  result.report_path = options.out_path.empty()
                           ? (fs::path(dir) / "report.html").string()
                           : options.out_path;
  fs::path report_dir = fs::path(result.report_path).parent_path();
  if (report_dir.empty()) report_dir = ".";
  MakeDirectories(report_dir.string());
  // one run at a time in this directory (another is refused, not mixed in)
  const DirectoryLock directory_lock(report_dir.string());
  result.plots_dir = (report_dir / "plots").string();

  const std::vector<report::Figure>& figures = page.figures();
  std::vector<std::string> png(figures.size());
  std::string missing;
  if (!options.plots) {
    result.plots_note = "plots skipped: --no-plots";
    missing = "Figure not drawn (--no-plots).";
  } else {
    const std::string gnuplot = report::FindGnuplot(options.gnuplot);
    if (gnuplot.empty()) {
      result.plots_note =
          "plots skipped: gnuplot not found; install gnuplot-nox";
      const char* env = std::getenv("HYDROFIT_GNUPLOT");
      if (!options.gnuplot.empty()) {
        result.plots_note += " (looked for " + options.gnuplot + ")";
      } else if (env != nullptr && *env != '\0') {
        result.plots_note += std::string(" (HYDROFIT_GNUPLOT=") + env + ")";
      }
      missing =
          "Figure not drawn: gnuplot was not found (install the Debian "
          "package gnuplot-nox, or set HYDROFIT_GNUPLOT).";
    } else {
      report::RenderFigures(figures, gnuplot, result.plots_dir,
                            options.width_px / 900.0);
      for (size_t k = 0; k < figures.size(); ++k) {
        const std::string path =
            (fs::path(result.plots_dir) / figures[k].file).string();
        png[k] = report::ReadText(path);
        result.figures.push_back(path);
      }
    }
  }
  result.figures_skipped =
      static_cast<int>(figures.size() - result.figures.size());

  const std::string title = options.title.empty()
                                ? report::DefaultTitle(in, result.sections)
                                : options.title;
  std::string files;
  std::error_code ec;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file()) names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  for (const std::string& n : names) {
    if (n == fs::path(result.report_path).filename().string() ||
        n.find(".partial") != std::string::npos || n[0] == '.') {
      continue;
    }
    files += (files.empty() ? "" : ", ") + n;
  }
  const std::string footer =
      "Written by hydrofit report " HYDROFIT_VERSION " at " + report::NowUtc() +
      " from " + fs::absolute(dir).lexically_normal().string() + " (" + files +
      "). Figures drawn with gnuplot; the PNG files are also in plots/.";
  WriteFileAtomically(
      result.report_path,
      page.Html(title, png, missing, "plots", result.plots_note, footer));
  return result;
}

}  // namespace hydrofit
