// Reading a WAMIT-format database (.1, .3, .3fk, .3sc, .hst).
//
// Each file is read into numbered lines, split into whitespace fields and
// parsed into records; the records of .1 and .3 are grouped into frequency
// blocks (consecutive rows with the same column-1 value), the blocks are
// checked (order, duplicates, completeness), and the values are
// dimensionalised into a HydroDatabase. Every user mistake throws InputError
//   <file>:<line>: <what is wrong> in "<line text>"; got '<field>', expected
//   <...>

#include <algorithm>
#include <array>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"

namespace hydrofit {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;
// Relative tolerance when the .3 frequencies are matched to the .1 ones
// (WAMIT prints the .3fk and .3sc periods to 6 digits, the .1 to 7: WEC-Sim's
// sphere.3fk has 157.080 s for the .1's 157.0796 s, 2.6e-6 apart; distinct
// frequencies of a database are far more than 1e-5 apart), and when headings
// are compared across frequencies (absolute, in degrees).
constexpr double kFrequencyMatchTolerance = 1e-5;
constexpr double kHeadingMatchToleranceDeg = 1e-6;

// ---------------------------------------------------------------------------
// Lines, fields, numbers.

struct Line {
  int number = 0;  // 1-based
  std::string text;
  std::vector<std::string> fields;
};

std::string Trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string Location(const std::string& path, const Line& line) {
  return path + ":" + std::to_string(line.number) + ": ";
}

[[noreturn]] void FailAt(const std::string& path, const Line& line,
                         const std::string& what, const std::string& got,
                         const std::string& expected) {
  throw InputError(Location(path, line) + what + " in \"" + Trimmed(line.text) +
                   "\"; got '" + got + "', expected " + expected);
}

// Parses a real number (Fortran 'D' exponents accepted, one leading '+'),
// independent of the C locale (std::from_chars: a library's caller may have
// set a locale whose decimal point is a comma). Returns false when the text
// is not a number; *value may then be anything. Overflow gives +-inf, caught
// downstream as non-finite; underflow to a tiny number is harmless.
bool ParseNumber(const std::string& text, double* value) {
  std::string t = text;
  for (char& c : t) {
    if (c == 'D' || c == 'd') c = 'E';
  }
  const char* begin = t.data();
  const char* end = begin + t.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end || *begin == '+') return false;
  const auto result = std::from_chars(begin, end, *value);
  if (result.ptr != end) return false;
  if (result.ec == std::errc::result_out_of_range) {
    // from_chars leaves the value unset out of range: overflow is +-inf,
    // underflow 0
    const bool negative = *begin == '-';
    const bool tiny = t.find_first_of("Ee") != std::string::npos &&
                      t[t.find_first_of("Ee") + 1] == '-';
    *value = tiny ? 0.0
                  : (negative ? -std::numeric_limits<double>::infinity()
                              : std::numeric_limits<double>::infinity());
    return true;
  }
  return result.ec == std::errc();
}

// Reads the non-blank lines of a file; the first non-blank line is dropped
// when it starts with text (a header such as "WAMIT Numeric Output -- ...").
std::vector<Line> ReadLines(const std::string& path,
                            const std::string& what_file) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(path + ": cannot open the file (" +
                     std::string(std::strerror(errno)) + "); expected " +
                     what_file + " at this path");
  }
  std::vector<Line> lines;
  std::string text;
  int number = 0;
  bool first = true;
  while (std::getline(in, text)) {
    ++number;
    Line line;
    line.number = number;
    line.text = text;
    std::istringstream ss(text);
    std::string f;
    while (ss >> f) line.fields.push_back(f);
    if (line.fields.empty()) continue;
    // a header line starts with text ("WAMIT Numeric Output -- ..."); a row
    // that starts with a number is data even on the first line, so that a
    // bad field there is reported, not skipped
    double v;
    const bool text = !ParseNumber(line.fields[0], &v);
    if (first) {
      first = false;
      if (text) continue;  // the optional header line
    } else if (text) {
      FailAt(path, line, "a text line", line.fields[0],
             "numeric rows (only the first non-blank line may be a header)");
    }
    lines.push_back(std::move(line));
  }
  if (in.bad()) {
    throw InputError(path + ": read error after line " +
                     std::to_string(number) + "; expected " + what_file);
  }
  return lines;
}

void CheckFieldCount(const std::string& path, const Line& line,
                     const std::vector<size_t>& allowed,
                     const std::string& layout) {
  for (size_t n : allowed) {
    if (line.fields.size() == n) return;
  }
  std::string counts;
  for (size_t k = 0; k < allowed.size(); ++k) {
    if (k > 0) counts += k + 1 == allowed.size() ? " or " : ", ";
    counts += std::to_string(allowed[k]);
  }
  FailAt(path, line, "wrong number of fields",
         std::to_string(line.fields.size()) + " fields",
         counts + " fields (" + layout + ")");
}

double Real(const std::string& path, const Line& line, size_t index,
            const std::string& meaning) {
  const std::string& f = line.fields[index];
  double v = 0.0;
  if (!ParseNumber(f, &v)) {
    FailAt(path, line,
           "field " + std::to_string(index + 1) + " is not a number", f,
           meaning + " (a real number)");
  }
  if (!std::isfinite(v)) {
    FailAt(path, line, "field " + std::to_string(index + 1) + " is not finite",
           f, meaning + " (a finite real number)");
  }
  return v;
}

// A mode index 1..6; returns it 0-based.
int Mode(const std::string& path, const Line& line, size_t index,
         const std::string& meaning) {
  const std::string& f = line.fields[index];
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(f.c_str(), &end, 10);
  if (f.empty() || end != f.c_str() + f.size() || errno != 0 || v < 1 ||
      v > 6) {
    FailAt(
        path, line,
        "field " + std::to_string(index + 1) + " is not a mode index", f,
        meaning + " (an integer 1..6: surge, sway, heave, roll, pitch, yaw)");
  }
  return static_cast<int>(v) - 1;
}

// ---------------------------------------------------------------------------
// Frequencies and blocks.

enum class FrequencyKind { kFinite, kZero, kInfinite };

struct Frequency {
  FrequencyKind kind = FrequencyKind::kFinite;
  double omega = 0.0;  // [rad/s], finite kind only
};

Frequency Classify(double col1, WamitFrequencyColumn column) {
  Frequency f;
  if (column == WamitFrequencyColumn::kPeriod) {
    if (col1 < 0.0) {
      f.kind = FrequencyKind::kZero;
    } else if (col1 == 0.0) {
      f.kind = FrequencyKind::kInfinite;
    } else {
      f.omega = kTwoPi / col1;
    }
  } else {
    if (col1 < 0.0) {
      f.kind = FrequencyKind::kInfinite;
    } else if (col1 == 0.0) {
      f.kind = FrequencyKind::kZero;
    } else {
      f.omega = col1;
    }
  }
  return f;
}

std::string FormatNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.7g", v);
  return buf;
}

std::string Describe(double col1, WamitFrequencyColumn column) {
  const Frequency f = Classify(col1, column);
  const std::string name =
      column == WamitFrequencyColumn::kPeriod ? "period " : "frequency ";
  const std::string unit =
      column == WamitFrequencyColumn::kPeriod ? " s" : " rad/s";
  switch (f.kind) {
    case FrequencyKind::kZero:
      return name + FormatNumber(col1) + " (the zero-frequency limit)";
    case FrequencyKind::kInfinite:
      return name + FormatNumber(col1) + " (the infinite-frequency limit)";
    case FrequencyKind::kFinite:
      break;
  }
  if (column == WamitFrequencyColumn::kPeriod) {
    return name + FormatNumber(col1) + unit + " (omega " +
           FormatNumber(f.omega) + " rad/s)";
  }
  return name + FormatNumber(col1) + unit;
}

std::string ColumnName(WamitFrequencyColumn column) {
  return column == WamitFrequencyColumn::kPeriod ? "periods"
                                                 : "angular frequencies";
}

// A run of consecutive rows with the same column-1 value.
struct Block {
  double col1 = 0.0;
  Frequency frequency;
  size_t begin = 0, end = 0;  // record range [begin, end)
  const Line* first_line = nullptr;
};

// Groups records (each with a col1 and a line) into blocks and checks their
// order: finite blocks strictly monotonic in column 1 (direction set by the
// first two), no value repeated, at most one block per limit.
template <typename Record>
std::vector<Block> GroupBlocks(const std::string& path,
                               const std::vector<Record>& records,
                               WamitFrequencyColumn column) {
  std::vector<Block> blocks;
  for (size_t r = 0; r < records.size(); ++r) {
    if (blocks.empty() || records[r].col1 != blocks.back().col1) {
      Block b;
      b.col1 = records[r].col1;
      b.frequency = Classify(b.col1, column);
      b.begin = r;
      b.first_line = records[r].line;
      blocks.push_back(b);
    }
    blocks.back().end = r + 1;
  }
  const std::string sorted_rule =
      "the finite " + ColumnName(column) +
      " strictly monotonic in file order, in the direction of the first two "
      "(WAMIT writes periods descending), each frequency once";
  int direction = 0;  // +1 ascending col1, -1 descending
  const Block* previous_finite = nullptr;
  for (size_t k = 0; k < blocks.size(); ++k) {
    const Block& b = blocks[k];
    // a value seen before (any kind) is a duplicated frequency
    for (size_t e = 0; e < k; ++e) {
      if (blocks[e].col1 == b.col1 ||
          (b.frequency.kind != FrequencyKind::kFinite &&
           blocks[e].frequency.kind == b.frequency.kind)) {
        FailAt(path, *b.first_line, "duplicated frequency",
               Describe(b.col1, column) + ", already given from line " +
                   std::to_string(blocks[e].first_line->number),
               sorted_rule);
      }
    }
    if (b.frequency.kind != FrequencyKind::kFinite) continue;
    if (previous_finite != nullptr) {
      const int step = b.col1 > previous_finite->col1 ? 1 : -1;
      if (direction == 0) {
        direction = step;
      } else if (step != direction) {
        FailAt(path, *b.first_line, "frequencies out of order",
               Describe(b.col1, column) + " after " +
                   Describe(previous_finite->col1, column) + " (line " +
                   std::to_string(previous_finite->first_line->number) + ")",
               sorted_rule + " (here " +
                   (direction < 0 ? std::string("descending")
                                  : std::string("ascending")) +
                   ")");
      }
    }
    previous_finite = &b;
  }
  return blocks;
}

int LengthExponent(int base, int i, int j) {
  return base + (i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0);
}

std::string PairName(int i, int j) {
  return "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
}

// ---------------------------------------------------------------------------
// .1: added mass and damping.

struct RadiationRecord {
  const Line* line = nullptr;
  double col1 = 0.0;
  int i = 0, j = 0;
  double a = 0.0, b = 0.0;
};

void ReadRadiation(const std::string& path, const WamitOptions& o,
                   HydroDatabase* db) {
  const std::vector<Line> lines =
      ReadLines(path, "a WAMIT .1 file (added mass and damping)");
  const std::string layout_finite =
      "PER i j Abar_ij Bbar_ij; the limit rows PER = -1 and 0: PER i j Abar_ij";
  std::vector<RadiationRecord> records;
  records.reserve(lines.size());
  for (const Line& line : lines) {
    CheckFieldCount(path, line, {4, 5}, layout_finite);
    RadiationRecord r;
    r.line = &line;
    r.col1 = Real(path, line, 0,
                  o.frequency_column == WamitFrequencyColumn::kPeriod
                      ? "the period PER [s]"
                      : "the angular frequency [rad/s]");
    r.i = Mode(path, line, 1, "the mode i");
    r.j = Mode(path, line, 2, "the mode j");
    r.a = Real(path, line, 3, "the nondimensional added mass Abar_ij");
    const Frequency f = Classify(r.col1, o.frequency_column);
    if (f.kind == FrequencyKind::kFinite) {
      if (line.fields.size() != 5) {
        CheckFieldCount(path, line, {5},
                        "PER i j Abar_ij Bbar_ij at a finite frequency");
      }
      r.b = Real(path, line, 4, "the nondimensional damping Bbar_ij");
    } else if (line.fields.size() == 5) {
      Real(path, line, 4, "the nondimensional damping Bbar_ij (ignored)");
    }
    records.push_back(r);
  }
  if (records.empty()) {
    throw InputError(path +
                     ": no data rows; expected rows PER i j Abar_ij Bbar_ij");
  }
  const std::vector<Block> blocks =
      GroupBlocks(path, records, o.frequency_column);

  // pairs: union over the file, each block complete and without duplicates
  std::array<std::array<const Line*, 6>, 6> example{};
  for (const RadiationRecord& r : records) {
    if (example[r.i][r.j] == nullptr) example[r.i][r.j] = r.line;
  }
  int pair_count = 0;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      db->pair_present[i][j] = example[i][j] != nullptr;
      if (example[i][j] != nullptr) {
        ++pair_count;
        db->mode_present[i] = db->mode_present[j] = true;
      }
    }
  }

  struct FiniteEntry {
    double omega;
    Matrix6d a, b;
  };
  std::vector<FiniteEntry> finite;
  const double rho = o.rho, L = o.ulen;
  for (const Block& block : blocks) {
    std::array<std::array<const Line*, 6>, 6> seen{};
    Matrix6d a = Matrix6d::Zero(), b = Matrix6d::Zero();
    for (size_t r = block.begin; r < block.end; ++r) {
      const RadiationRecord& rec = records[r];
      if (seen[rec.i][rec.j] != nullptr) {
        FailAt(path, *rec.line, "duplicate entry",
               "mode pair " + PairName(rec.i, rec.j) + " at " +
                   Describe(block.col1, o.frequency_column) +
                   " again (first on line " +
                   std::to_string(seen[rec.i][rec.j]->number) + ")",
               "each (frequency, i, j) once (a duplicated frequency block?)");
      }
      seen[rec.i][rec.j] = rec.line;
      const double scale = rho * std::pow(L, LengthExponent(3, rec.i, rec.j));
      a(rec.i, rec.j) = rec.a * scale;
      if (block.frequency.kind == FrequencyKind::kFinite) {
        b(rec.i, rec.j) = rec.b * scale * block.frequency.omega;
      }
    }
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (example[i][j] != nullptr && seen[i][j] == nullptr) {
          FailAt(path, *block.first_line, "incomplete frequency block",
                 Describe(block.col1, o.frequency_column) +
                     " has no mode pair " + PairName(i, j) +
                     ", which other frequencies have (e.g. line " +
                     std::to_string(example[i][j]->number) + ")",
                 "the same " + std::to_string(pair_count) +
                     " mode pairs at every frequency (a deleted line?)");
        }
      }
    }
    switch (block.frequency.kind) {
      case FrequencyKind::kZero:
        db->added_mass_zero = a;
        break;
      case FrequencyKind::kInfinite:
        db->added_mass_infinite = a;
        break;
      case FrequencyKind::kFinite:
        finite.push_back({block.frequency.omega, a, b});
        break;
    }
  }
  std::sort(finite.begin(), finite.end(),
            [](const FiniteEntry& x, const FiniteEntry& y) {
              return x.omega < y.omega;
            });
  for (const FiniteEntry& e : finite) {
    db->omega.push_back(e.omega);
    db->added_mass.push_back(e.a);
    db->damping.push_back(e.b);
  }
}

// ---------------------------------------------------------------------------
// .3, .3fk, .3sc: excitation.

struct ExcitationRecord {
  const Line* line = nullptr;
  double col1 = 0.0;
  double heading_deg = 0.0;
  int mode = 0;
  double re = 0.0, im = 0.0;
};

struct ExcitationTable {
  std::vector<double> headings_deg;            // ascending
  std::vector<std::vector<Vector6cd>> values;  // [heading][omega]
  std::array<bool, 6> modes{};
};

std::string HeadingList(const std::vector<double>& h) {
  std::string s = "{";
  for (size_t k = 0; k < h.size(); ++k) {
    if (k > 0) s += ", ";
    if (k == 8 && h.size() > 10) {
      s += "... " + std::to_string(h.size() - 9) + " more";
      break;
    }
    s += FormatNumber(h[k]);
  }
  return s + "} deg";
}

// Reads one excitation file against the .1 frequencies (col1 values of the
// .1 finite blocks, sorted like db->omega).
ExcitationTable ReadExcitation(const std::string& path,
                               const std::string& what_file,
                               const std::string& radiation_path,
                               const WamitOptions& o,
                               const std::vector<double>& omega) {
  const std::vector<Line> lines = ReadLines(path, what_file);
  const std::string layout =
      "PER beta_deg i |Xbar_i| phase_deg Re(Xbar_i) Im(Xbar_i)";
  std::vector<ExcitationRecord> records;
  records.reserve(lines.size());
  for (const Line& line : lines) {
    CheckFieldCount(path, line, {7}, layout);
    ExcitationRecord r;
    r.line = &line;
    r.col1 = Real(path, line, 0,
                  o.frequency_column == WamitFrequencyColumn::kPeriod
                      ? "the period PER [s]"
                      : "the angular frequency [rad/s]");
    r.heading_deg = Real(path, line, 1, "the wave heading beta [deg]");
    r.mode = Mode(path, line, 2, "the mode i");
    Real(path, line, 3, "the modulus |Xbar_i|");
    Real(path, line, 4, "the phase [deg]");
    r.re = Real(path, line, 5, "the real part of Xbar_i");
    r.im = Real(path, line, 6, "the imaginary part of Xbar_i");
    records.push_back(r);
  }
  if (records.empty()) {
    throw InputError(path + ": no data rows; expected rows " + layout);
  }
  const std::vector<Block> blocks =
      GroupBlocks(path, records, o.frequency_column);

  ExcitationTable table;
  std::array<const Line*, 6> mode_example{};
  for (const ExcitationRecord& r : records) {
    if (mode_example[r.mode] == nullptr) mode_example[r.mode] = r.line;
  }
  int mode_count = 0;
  for (int i = 0; i < 6; ++i) {
    table.modes[i] = mode_example[i] != nullptr;
    mode_count += table.modes[i] ? 1 : 0;
  }

  const Block* reference = nullptr;  // first finite block: defines headings
  std::vector<int> block_of_omega(omega.size(), -1);
  for (size_t k = 0; k < blocks.size(); ++k) {
    const Block& block = blocks[k];
    if (block.frequency.kind != FrequencyKind::kFinite) continue;  // ignored
    // distinct headings of this block, in order of appearance
    std::vector<double> headings;
    for (size_t r = block.begin; r < block.end; ++r) {
      const double h = records[r].heading_deg;
      if (std::find(headings.begin(), headings.end(), h) == headings.end()) {
        headings.push_back(h);
      }
    }
    std::sort(headings.begin(), headings.end());
    if (reference == nullptr) {
      reference = &block;
      table.headings_deg = headings;
      table.values.assign(
          headings.size(),
          std::vector<Vector6cd>(omega.size(), Vector6cd::Zero()));
    } else {
      bool same = headings.size() == table.headings_deg.size();
      for (size_t h = 0; same && h < headings.size(); ++h) {
        same = std::abs(headings[h] - table.headings_deg[h]) <=
               kHeadingMatchToleranceDeg;
      }
      if (!same) {
        FailAt(path, *block.first_line, "inconsistent headings",
               Describe(block.col1, o.frequency_column) + " has headings " +
                   HeadingList(headings),
               "the headings of the first frequency (line " +
                   std::to_string(reference->first_line->number) + "), " +
                   HeadingList(table.headings_deg) + ", at every frequency");
      }
    }
    // match to a .1 frequency
    int match = -1;
    for (size_t f = 0; f < omega.size(); ++f) {
      if (std::abs(block.frequency.omega - omega[f]) <=
          kFrequencyMatchTolerance * omega[f]) {
        match = static_cast<int>(f);
        break;
      }
    }
    if (match < 0) {
      FailAt(path, *block.first_line, "frequency not in the .1 file",
             Describe(block.col1, o.frequency_column),
             "the same finite frequencies as " + radiation_path);
    }
    block_of_omega[match] = static_cast<int>(k);
    // entries: no duplicates, every (heading, mode)
    std::vector<std::array<const Line*, 6>> seen(headings.size());
    for (size_t r = block.begin; r < block.end; ++r) {
      const ExcitationRecord& rec = records[r];
      const size_t h =
          std::lower_bound(headings.begin(), headings.end(), rec.heading_deg) -
          headings.begin();
      if (seen[h][rec.mode] != nullptr) {
        FailAt(path, *rec.line, "duplicate entry",
               "mode " + std::to_string(rec.mode + 1) + ", heading " +
                   FormatNumber(rec.heading_deg) + " deg at " +
                   Describe(block.col1, o.frequency_column) +
                   " again (first on line " +
                   std::to_string(seen[h][rec.mode]->number) + ")",
               "each (frequency, heading, mode) once (a duplicated frequency "
               "block?)");
      }
      seen[h][rec.mode] = rec.line;
      const int m = rec.mode < 3 ? 2 : 3;
      const double scale = o.rho * o.g * std::pow(o.ulen, m);
      table.values[h][match](rec.mode) =
          std::complex<double>(rec.re * scale, rec.im * scale);
    }
    for (size_t h = 0; h < headings.size(); ++h) {
      for (int i = 0; i < 6; ++i) {
        if (mode_example[i] != nullptr && seen[h][i] == nullptr) {
          FailAt(path, *block.first_line, "incomplete frequency block",
                 Describe(block.col1, o.frequency_column) + ", heading " +
                     FormatNumber(headings[h]) + " deg has no mode " +
                     std::to_string(i + 1) +
                     ", which other rows have (e.g. line " +
                     std::to_string(mode_example[i]->number) + ")",
                 "the same " + std::to_string(mode_count) +
                     " modes at every frequency and heading (a deleted "
                     "line?)");
        }
      }
    }
  }
  for (size_t f = 0; f < omega.size(); ++f) {
    if (block_of_omega[f] < 0) {
      const double col1 = o.frequency_column == WamitFrequencyColumn::kPeriod
                              ? kTwoPi / omega[f]
                              : omega[f];
      throw InputError(path + ": no rows for " +
                       Describe(col1, o.frequency_column) + ", which " +
                       radiation_path +
                       " has; expected the same finite frequencies in both "
                       "files");
    }
  }
  return table;
}

bool FileExists(const std::string& path) {
  std::ifstream in(path);
  return static_cast<bool>(in);
}

// ---------------------------------------------------------------------------
// .hst: hydrostatics.

Matrix6d ReadHydrostatics(const std::string& path, const WamitOptions& o) {
  const std::vector<Line> lines =
      ReadLines(path, "a WAMIT .hst file (hydrostatic restoring)");
  Matrix6d c = Matrix6d::Zero();
  std::array<std::array<const Line*, 6>, 6> seen{};
  for (const Line& line : lines) {
    CheckFieldCount(path, line, {3}, "i j Cbar_ij");
    const int i = Mode(path, line, 0, "the mode i");
    const int j = Mode(path, line, 1, "the mode j");
    const double v =
        Real(path, line, 2, "the nondimensional restoring Cbar_ij");
    if (seen[i][j] != nullptr) {
      FailAt(path, line, "duplicate entry",
             "mode pair " + PairName(i, j) + " again (first on line " +
                 std::to_string(seen[i][j]->number) + ")",
             "each pair (i, j) once");
    }
    seen[i][j] = &line;
    c(i, j) = v * o.rho * o.g * std::pow(o.ulen, LengthExponent(2, i, j));
  }
  return c;
}

void CheckOptions(const WamitOptions& o, const std::string& base) {
  auto bad = [&](const std::string& name, double v, const std::string& exp) {
    throw InputError("ReadWamit(" + base + "): option " + name + " = " +
                     FormatNumber(v) + "; expected " + exp);
  };
  if (!(o.rho > 0.0) || !std::isfinite(o.rho)) {
    bad("rho", o.rho, "a density > 0 [kg/m^3]");
  }
  if (!(o.g > 0.0) || !std::isfinite(o.g)) bad("g", o.g, "gravity > 0 [m/s^2]");
  if (!(o.ulen > 0.0) || !std::isfinite(o.ulen)) {
    bad("ulen", o.ulen, "WAMIT's length scale ULEN > 0 [m]");
  }
}

}  // namespace

HydroDatabase ReadWamit(const std::string& base_path,
                        const WamitOptions& options) {
  CheckOptions(options, base_path);
  HydroDatabase db;
  db.source = base_path;
  db.rho = options.rho;
  db.g = options.g;
  db.ulen = options.ulen;

  const std::string path1 = base_path + ".1";
  ReadRadiation(path1, options, &db);
  db.files_read.push_back(path1);
  if (db.omega.empty()) {
    throw InputError(path1 +
                     ": only limit rows (PER = -1, 0); expected at least one "
                     "finite frequency");
  }

  const std::string path3 = base_path + ".3";
  if (options.require_excitation || FileExists(path3)) {
    const ExcitationTable t = ReadExcitation(
        path3, "a WAMIT .3 file (wave excitation)", path1, options, db.omega);
    db.files_read.push_back(path3);
    for (double h : t.headings_deg) db.headings.push_back(h * kTwoPi / 360.0);
    db.excitation = t.values;
    db.excitation_modes = t.modes;
    struct Part {
      const char* extension;
      const char* what;
      std::optional<std::vector<std::vector<Vector6cd>>>* target;
    };
    for (const Part& part :
         {Part{".3fk", "a WAMIT .3fk file (Froude-Krylov excitation)",
               &db.excitation_froude_krylov},
          Part{".3sc", "a WAMIT .3sc file (scattering excitation)",
               &db.excitation_scattering}}) {
      const std::string path = base_path + part.extension;
      if (!FileExists(path)) continue;
      const ExcitationTable p =
          ReadExcitation(path, part.what, path1, options, db.omega);
      bool same = p.headings_deg.size() == t.headings_deg.size();
      for (size_t h = 0; same && h < p.headings_deg.size(); ++h) {
        same = std::abs(p.headings_deg[h] - t.headings_deg[h]) <=
               kHeadingMatchToleranceDeg;
      }
      if (!same) {
        throw InputError(path + ": headings " + HeadingList(p.headings_deg) +
                         "; expected those of " + path3 + ", " +
                         HeadingList(t.headings_deg));
      }
      *part.target = p.values;
      db.files_read.push_back(path);
    }
  }

  const std::string path_hst = base_path + ".hst";
  if (options.require_hydrostatics || FileExists(path_hst)) {
    db.hydrostatic = ReadHydrostatics(path_hst, options);
    db.has_hydrostatic = true;
    db.files_read.push_back(path_hst);
  }
  return db;
}

}  // namespace hydrofit
