// Figures drawn by gnuplot (Debian package gnuplot-nox, terminal pngcairo):
// the data of every curve goes into a file of its own in a temporary folder,
// one script draws every figure of the report, and one gnuplot run executes
// it. The PNGs are then moved into the plots folder under a temporary name
// and renamed.

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hydrofit/report.h"
#include "util/format.h"

namespace hydrofit {
namespace report {
namespace {

namespace fs = std::filesystem;

// More points than this in one curve are reduced, bucket by bucket, to the
// first, the minimum and the maximum of each bucket, which keeps the
// envelope of an oscillation that a plain stride would alias.
constexpr size_t kMaxPoints = 12000;

// A colour-blind-safe palette (Okabe and Ito), darkest first.
const char* const kColours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                "#e69f00", "#56b4e9", "#000000", "#f0e442"};

bool IsExecutableFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
         ::access(path.c_str(), X_OK) == 0;
}

// A string in gnuplot's single quotes: '' stands for ', no newlines.
std::string GpString(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "''";
    } else if (c == '\n' || c == '\r') {
      q += ' ';
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::string Num(double x) {
  if (!std::isfinite(x)) return "NaN";
  return util::Num(x, 9);
}

bool HasFinitePoint(const Series& s, bool log_x, bool log_y) {
  const size_t n = std::min(s.x.size(), s.y.size());
  for (size_t i = 0; i < n; ++i) {
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) &&
        (!log_x || s.x[i] > 0) && (!log_y || s.y[i] > 0)) {
      return true;
    }
  }
  return false;
}

void WriteSeries(const Series& s, const std::string& path) {
  std::ofstream out(path);
  const size_t n = std::min(s.x.size(), s.y.size());
  if (n <= kMaxPoints || s.style == "points" || s.style == "bars") {
    for (size_t i = 0; i < n; ++i)
      out << Num(s.x[i]) << ' ' << Num(s.y[i]) << '\n';
  } else {
    const size_t buckets = kMaxPoints / 3;
    for (size_t b = 0; b < buckets; ++b) {
      const size_t from = b * n / buckets, to = (b + 1) * n / buckets;
      size_t lo = from, hi = from;
      for (size_t i = from; i < to; ++i) {
        if (!std::isfinite(s.y[i])) continue;
        if (!std::isfinite(s.y[lo]) || s.y[i] < s.y[lo]) lo = i;
        if (!std::isfinite(s.y[hi]) || s.y[i] > s.y[hi]) hi = i;
      }
      std::vector<size_t> keep = {from, lo, hi};
      std::sort(keep.begin(), keep.end());
      keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
      for (size_t i : keep) out << Num(s.x[i]) << ' ' << Num(s.y[i]) << '\n';
    }
    out << Num(s.x[n - 1]) << ' ' << Num(s.y[n - 1]) << '\n';
  }
  if (!out) throw std::runtime_error(path + ": cannot be written");
}

std::string PlotClause(const Series& s, const std::string& file, int colour) {
  std::string c = GpString(file);
  const std::string lc = std::string(" lc rgb '") + kColours[colour % 8] + "'";
  if (s.style == "points") {
    c += " using 1:2 with points pt 7 ps 0.7" + lc;
  } else if (s.style == "linespoints") {
    c += " using 1:2 with linespoints pt 7 ps 0.6 lw 1.2" + lc;
  } else if (s.style == "dashed") {
    c += " using 1:2 with lines lw 1.5 dt 2" + lc;
  } else if (s.style == "bars") {
    c += " using ($1/2):2:(abs($1)/2):(0.35) with boxxyerror fs solid 0.7"
         " noborder" +
         lc;
  } else {
    c += " using 1:2 with lines lw 1.5" + lc;
  }
  c += s.label.empty() ? " notitle" : " title " + GpString(s.label);
  return c;
}

void PanelScript(const Panel& p, const std::string& stem,
                 const std::string& work_dir, std::ostream& gp) {
  gp << "unset label\nunset logscale\nunset arrow\nset autoscale\n"
        "set xtics autofreq\nset ytics autofreq\nset grid\n"
        "set key samplen 2 opaque font ',9'\n";
  // the position as words of gnuplot's `set key`: letters and blanks only
  std::string key;
  for (char c : p.key) {
    if ((c >= 'a' && c <= 'z') || c == ' ') key += c;
  }
  if (key.empty()) key = "top right";
  const bool outside = key.find("outside") != std::string::npos ||
                       key.find("below") != std::string::npos ||
                       key.find("above") != std::string::npos;
  gp << "set key " << (outside ? "" : "inside ") << key << "\n";
  gp << "set title " << GpString(p.title) << "\n";
  gp << "set xlabel " << GpString(p.x_label) << "\n";
  gp << "set ylabel " << GpString(p.y_label) << "\n";
  std::vector<std::string> clauses;
  bool log_x = p.log_x, log_y = p.log_y;
  // a log axis needs a positive value somewhere; else it stays linear
  for (bool* log : {&log_x, &log_y}) {
    if (!*log) continue;
    bool any = false;
    for (const Series& s : p.series) {
      any = any || HasFinitePoint(s, log == &log_x, log == &log_y);
    }
    if (!any) *log = false;
  }
  if (log_x) gp << "set logscale x\n";
  if (log_y) gp << "set logscale y\n";
  if (!p.y_tick_labels.empty()) {
    gp << "set ytics (";
    for (size_t k = 0; k < p.y_tick_labels.size(); ++k) {
      gp << (k ? ", " : "") << GpString(p.y_tick_labels[k]) << " " << k;
    }
    gp << ")\nset yrange [-0.6:" << p.y_tick_labels.size() - 0.4 << "]\n"
       << "set grid noytics\n";
  }
  bool bars = false;
  for (size_t k = 0; k < p.series.size(); ++k) {
    const Series& s = p.series[k];
    if (!HasFinitePoint(s, log_x, log_y)) continue;
    const std::string file =
        (fs::path(work_dir) / (stem + "_s" + std::to_string(k) + ".dat"))
            .string();
    WriteSeries(s, file);
    clauses.push_back(
        PlotClause(s, file, s.colour >= 0 ? s.colour : static_cast<int>(k)));
    bars = bars || s.style == "bars";
  }
  if (bars) gp << "set arrow from 0, graph 0 to 0, graph 1 nohead lw 1\n";
  // round-off drawn as round-off: a flat axis about 0 or the constant
  if (!log_y && p.y_tick_labels.empty() && !bars) {
    double lo = INFINITY, hi = -INFINITY, size = 0.0;
    for (const Series& s : p.series) {
      for (size_t i = 0; i < s.y.size(); ++i) {
        if (!std::isfinite(s.y[i])) continue;
        if (i < s.x.size() && log_x && !(s.x[i] > 0.0)) continue;
        lo = std::min(lo, s.y[i]);
        hi = std::max(hi, s.y[i]);
        size = std::max(size, std::abs(s.y[i]));
      }
    }
    if (lo <= hi) {
      const bool zero = size <= p.noise_floor;
      const bool constant = !zero && hi - lo <= 1e-9 * size;
      if (zero || constant) {
        const double c = zero ? 0.0 : 0.5 * (lo + hi);
        const double half = zero ? 1.0 : 0.05 * std::abs(c);
        gp << "set yrange [" << Num(c - half) << ":" << Num(c + half) << "]\n";
        const std::string what =
            zero ? "all within " + Num(p.noise_floor) + " of 0 (round-off)"
                 : "constant " + Num(c) + " (variation " + Num(hi - lo) +
                       ", round-off)";
        gp << "set label " << GpString(what)
           << " at graph 0.5, graph 0.85 center\n";
      }
    }
  }
  if (clauses.empty()) {
    gp << "set xrange [0:1]\nset yrange [0:1]\nunset xtics\nunset ytics\n"
          "set label 'no data' at graph 0.5, 0.5 center\n"
          "plot 2 notitle\n";
    return;
  }
  gp << "plot ";
  for (size_t k = 0; k < clauses.size(); ++k) {
    gp << (k ? ", \\\n     " : "") << clauses[k];
  }
  gp << "\n";
}

void HeatMapScript(const HeatMap& h, const std::string& stem,
                   const std::string& work_dir, std::ostream& gp) {
  const size_t n = h.labels.size();
  const std::string matrix =
      (fs::path(work_dir) / (stem + "_matrix.dat")).string();
  const std::string labels =
      (fs::path(work_dir) / (stem + "_labels.dat")).string();
  {
    std::ofstream m(matrix), l(labels);
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = 0; j < n; ++j) {
        const double v = i < h.values.size() && j < h.values[i].size()
                             ? h.values[i][j]
                             : NAN;
        m << (j ? " " : "") << Num(v);
        char text[32];
        std::snprintf(text, sizeof(text), std::isfinite(v) ? "%.2f" : "-", v);
        l << j << ' ' << i << " \"" << text << "\"\n";
      }
      m << '\n';
    }
    if (!m || !l) throw std::runtime_error(matrix + ": cannot be written");
  }
  gp << "unset label\nunset logscale\nunset grid\nunset key\nset autoscale\n";
  gp << "set xrange [-0.5:" << n - 0.5 << "]\nset yrange [" << n - 0.5
     << ":-0.5]\n";
  gp << "set cbrange [" << Num(h.min) << ":" << Num(h.max) << "]\n";
  gp << "set palette defined (0 '#2166ac', 0.5 '#f7f7f7', 1 '#b2182b')\n";
  gp << "set size ratio -1\nset tics scale 0\n";
  for (const char* axis : {"xtics", "ytics"}) {
    gp << "set " << axis << " (";
    for (size_t k = 0; k < n; ++k) {
      gp << (k ? ", " : "") << GpString(h.labels[k]) << " " << k;
    }
    gp << ")" << (axis[0] == 'x' ? " rotate by 30 right" : "") << "\n";
  }
  gp << "set title ''\nset xlabel ''\nset ylabel ''\n";
  gp << "plot " << GpString(matrix) << " matrix with image notitle, \\\n     "
     << GpString(labels) << " using 1:2:3 with labels font ',10' notitle\n";
  gp << "set size noratio\nset tics scale default\n";
}

}  // namespace

std::string FindGnuplot(const std::string& requested) {
  std::string program = requested;
  if (program.empty()) {
    const char* env = std::getenv("HYDROFIT_GNUPLOT");
    program = env != nullptr && *env != '\0' ? env : "gnuplot";
  }
  if (program.find('/') != std::string::npos) {
    return IsExecutableFile(program) ? program : "";
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path
                                         : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string candidate = (fs::path(dir) / program).string();
    if (IsExecutableFile(candidate)) return candidate;
  }
  return "";
}

std::string WriteGnuplotInputs(const std::vector<Figure>& figures,
                               const std::string& work_dir, double scale) {
  std::ostringstream gp;
  gp << "# written by hydrofit report; run with gnuplot\n"
        "set encoding utf8\n";
  for (size_t f = 0; f < figures.size(); ++f) {
    const Figure& fig = figures[f];
    const int columns = std::max(1, fig.columns);
    const int panels =
        fig.has_heat_map ? 1 : static_cast<int>(fig.panels.size());
    const int rows = std::max(1, (panels + columns - 1) / columns);
    const int width = static_cast<int>(
        std::lround(scale * (fig.width_px > 0 ? fig.width_px : 900)));
    const int height = static_cast<int>(std::lround(
        scale *
        (fig.height_px > 0 ? fig.height_px : std::max(380, 60 + 250 * rows))));
    const std::string stem = "f" + std::to_string(f);
    gp << "\n# " << fig.file << "\nreset\n";
    gp << "set terminal pngcairo size " << width << "," << height
       << " noenhanced font 'sans,10'\n";
    gp << "set output " << GpString((fs::path(work_dir) / fig.file).string())
       << "\n";
    gp << "set border lw 1\nset style fill solid 0.7\n";
    if (fig.has_heat_map) {
      HeatMapScript(fig.heat_map, stem, work_dir, gp);
    } else {
      gp << "set multiplot layout " << rows << "," << columns << "\n";
      for (size_t p = 0; p < fig.panels.size(); ++p) {
        PanelScript(fig.panels[p], stem + "_p" + std::to_string(p), work_dir,
                    gp);
      }
      gp << "unset multiplot\n";
    }
    gp << "set output\n";
  }
  return gp.str();
}

void RenderFigures(const std::vector<Figure>& figures,
                   const std::string& gnuplot, const std::string& out_dir,
                   double scale) {
  if (figures.empty()) return;
  std::string tmpl =
      (fs::temp_directory_path() / "hydrofit_report_XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) {
    throw std::runtime_error(
        "cannot create a temporary folder for gnuplot "
        "in " +
        fs::temp_directory_path().string());
  }
  struct Cleanup {
    std::string dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{tmpl};
  const std::string work = tmpl;
  const std::string script = (fs::path(work) / "report.gp").string();
  const std::string log = (fs::path(work) / "gnuplot.log").string();
  {
    std::ofstream gp(script);
    gp << WriteGnuplotInputs(figures, work, scale);
    if (!gp) throw std::runtime_error(script + ": cannot be written");
  }
  const std::string command = ShellQuote(gnuplot) + " " + ShellQuote(script) +
                              " < /dev/null > " + ShellQuote(log) + " 2>&1";
  const int status = std::system(command.c_str());
  std::string messages;
  {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    messages = ss.str();
    if (messages.size() > 4000) {
      messages = messages.substr(0, 4000) + "\n[...]";
    }
  }
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how =
        status == -1 ? "could not be started"
        : WIFEXITED(status)
            ? "exited with status " + std::to_string(WEXITSTATUS(status))
            : "was killed by signal " + std::to_string(WTERMSIG(status));
    throw std::runtime_error("plots: " + gnuplot + " " + how +
                             " drawing the figures; its messages:\n" +
                             messages);
  }
  fs::create_directories(out_dir);
  for (const Figure& fig : figures) {
    const fs::path made = fs::path(work) / fig.file;
    std::ifstream png(made, std::ios::binary);
    char magic[8] = {0};
    png.read(magic, 8);
    if (!png || std::string(magic, 8) != std::string("\x89PNG\r\n\x1a\n", 8)) {
      throw std::runtime_error("plots: " + gnuplot + " did not write the PNG " +
                               fig.file + "; its messages:\n" + messages);
    }
    png.close();
    const fs::path target = fs::path(out_dir) / fig.file;
    const fs::path partial = target.string() + ".partial";
    fs::copy_file(made, partial, fs::copy_options::overwrite_existing);
    fs::rename(partial, target);
  }
}

}  // namespace report
}  // namespace hydrofit
