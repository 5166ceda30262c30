// Reading a NEMOH run (v2 and v3): Nemoh.cal, Results/*.tec, Mesh/KH.dat.
//
// Nemoh.cal gives the environment (rho, g, depth, the wave measurement point)
// and the body's degrees of freedom and generalised forces: one line each,
// "type dx dy dz px py pz", type 1 a translation along (dx, dy, dz), type 2 a
// rotation about that axis through (px, py, pz). The .tec files are Tecplot
// ASCII: a VARIABLES header (column 1 in rad/s, Hz or s), then one zone per
// radiating DOF (RadiationCoefficients.tec: w, then A and B for each force)
// or per heading (ExcitationForce.tec, DiffractionForce.tec, FKForce.tec: w,
// then |F| and its phase in rad for each force). NEMOH's values are
// dimensional (rho and g of Nemoh.cal) and its time convention is
// e^{-i w t}: the phases are negated into WAMIT's.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <complex>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bem/bem_common.h"
#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using bem_internal::Num;

constexpr double kTwoPi = 6.283185307179586476925;
// files above this size are not NEMOH output (a 12-DOF, 500-frequency
// RadiationCoefficients.tec is 1.2 MB)
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{512} << 20;

struct Line {
  int number = 0;
  std::string text;
};

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<Line> ReadLines(const std::string& path, const std::string& what) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) {
    throw InputError(path + ": " + std::to_string(size >> 20) +
                     " MiB; expected " + what + " (at most " +
                     std::to_string(kMaxFileBytes >> 20) + " MiB)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path, ec)) {
    throw InputError(path + ": cannot open the file (" +
                     (fs::is_directory(path, ec) ? std::string("a folder")
                                                 : std::strerror(errno)) +
                     "); expected " + what);
  }
  std::vector<Line> lines;
  std::string text;
  int n = 0;
  while (std::getline(in, text)) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    lines.push_back({++n, text});
  }
  return lines;
}

[[noreturn]] void FailAt(const std::string& path, const Line& line,
                         const std::string& what, const std::string& expected) {
  throw InputError(path + ":" + std::to_string(line.number) + ": " + what +
                   " in \"" + Trim(line.text).substr(0, 120) + "\"; expected " +
                   expected);
}

// A real number (Fortran D exponents too); false when the text is not one.
bool ParseReal(const std::string& t, double* v) {
  std::string s = t;
  for (char& c : s) {
    if (c == 'D' || c == 'd') c = 'E';
  }
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, *v);
  return r.ec == std::errc() && r.ptr == e;
}

std::vector<std::string> Fields(const std::string& text) {
  std::vector<std::string> f;
  std::istringstream ss(text);
  std::string w;
  while (ss >> w) f.push_back(w);
  return f;
}

// The first name in `dir` equal to `name` ignoring case ("Results",
// "results"), or "".
std::string FindIgnoringCase(const std::string& dir, const std::string& name) {
  std::error_code ec;
  auto lower = [](std::string s) {
    for (char& c : s)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string want = lower(name);
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (lower(e.path().filename().string()) == want) {
      found.push_back(e.path().string());
    }
  }
  std::sort(found.begin(), found.end());
  return found.empty() ? "" : found.front();
}

// ---------------------------------------------------------------------------
// Nemoh.cal

struct Dof {
  int mode = -1;            // 0..5
  Eigen::Vector3d point{};  // of a rotation or moment
};

struct NemohCal {
  double rho = 0.0, g = 0.0, depth = 0.0;
  Eigen::Vector2d wave_point{0.0, 0.0};
  std::vector<Dof> dofs, forces;
};

NemohCal ReadCal(const std::string& path) {
  const std::vector<Line> all =
      ReadLines(path, "a NEMOH Nemoh.cal (the run's input)");
  // data lines: the text before '!', section rules (---) left out
  std::vector<Line> data;
  for (const Line& l : all) {
    std::string t = l.text.substr(0, l.text.find('!'));
    t = Trim(t);
    if (t.empty() || t.rfind("---", 0) == 0) continue;
    data.push_back({l.number, t});
  }
  size_t next = 0;
  auto take = [&](const std::string& what) -> const Line& {
    if (next >= data.size()) {
      throw InputError(path + ": ends before " + what +
                       "; expected a complete Nemoh.cal (environment, "
                       "bodies, load cases)");
    }
    return data[next++];
  };
  auto numbers = [&](const Line& l, size_t n, const std::string& what) {
    const std::vector<std::string> f = Fields(l.text);
    std::vector<double> v(n);
    if (f.size() < n) {
      FailAt(path, l, std::to_string(f.size()) + " fields for " + what,
             std::to_string(n) + " numbers");
    }
    for (size_t k = 0; k < n; ++k) {
      if (!ParseReal(f[k], &v[k]) || !std::isfinite(v[k])) {
        FailAt(path, l, "'" + f[k] + "' for " + what, "a finite number");
      }
    }
    return v;
  };
  auto count = [&](const Line& l, const std::string& what, int max) {
    const double v = numbers(l, 1, what)[0];
    if (v != std::floor(v) || v < 0 || v > max) {
      FailAt(path, l, "'" + Fields(l.text)[0] + "' for " + what,
             "a whole number 0.." + std::to_string(max));
    }
    return static_cast<int>(v);
  };
  NemohCal cal;
  const Line& rho_line = take("the density RHO");
  cal.rho = numbers(rho_line, 1, "the density RHO [kg/m^3]")[0];
  if (!(cal.rho > 0.0)) FailAt(path, rho_line, "RHO " + Num(cal.rho), "> 0");
  const Line& g_line = take("the gravity G");
  cal.g = numbers(g_line, 1, "the gravity G [m/s^2]")[0];
  if (!(cal.g > 0.0)) FailAt(path, g_line, "G " + Num(cal.g), "> 0");
  const Line& depth_line = take("the water DEPTH");
  cal.depth = numbers(depth_line, 1, "the water DEPTH [m] (0: deep water)")[0];
  if (cal.depth < 0.0) {
    FailAt(path, depth_line, "DEPTH " + Num(cal.depth),
           "a depth > 0, or 0 for deep water");
  }
  const std::vector<double> xy =
      numbers(take("the wave measurement point XEFF YEFF"), 2,
              "the wave measurement point XEFF YEFF [m]");
  cal.wave_point = {xy[0], xy[1]};
  const Line& bodies_line = take("the number of bodies");
  const int bodies = count(bodies_line, "the number of bodies", 1000);
  if (bodies != 1) {
    FailAt(path, bodies_line, std::to_string(bodies) + " bodies",
           "one body (hydrofit models one rigid body; a multibody run's "
           "coupling between bodies has no place in it)");
  }
  take("the body's mesh file");
  take("the mesh's numbers of points and panels");
  auto read_motions = [&](const std::string& what, std::vector<Dof>* out) {
    const Line& n_line = take("the number of " + what);
    const int n = count(n_line, "the number of " + what, 6);
    bool seen[6] = {};
    for (int k = 0; k < n; ++k) {
      const Line& l = take("a line of the " + what);
      const std::vector<double> v =
          numbers(l, 7, "a " + what + " line (type dx dy dz px py pz)");
      if (v[0] != 1.0 && v[0] != 2.0) {
        FailAt(path, l, "type " + Num(v[0]),
               "1 (a translation or force) or 2 (a rotation or moment)");
      }
      const Eigen::Vector3d axis(v[1], v[2], v[3]);
      int a = -1;
      for (int c = 0; c < 3; ++c) {
        if (std::abs(axis[c] - 1.0) < 1e-9 && axis.norm() < 1.0 + 1e-9) a = c;
      }
      if (a < 0) {
        FailAt(path, l,
               "the direction (" + Num(v[1]) + ", " + Num(v[2]) + ", " +
                   Num(v[3]) + ")",
               "a coordinate axis, (1, 0, 0), (0, 1, 0) or (0, 0, 1): "
               "hydrofit reads the six rigid-body modes");
      }
      Dof d;
      d.mode = (v[0] == 2.0 ? 3 : 0) + a;
      d.point = Eigen::Vector3d(v[4], v[5], v[6]);
      if (seen[d.mode]) {
        FailAt(path, l, "a second line for the same mode",
               "each of surge, sway, heave, roll, pitch, yaw once");
      }
      seen[d.mode] = true;
      out->push_back(d);
    }
  };
  read_motions("degrees of freedom", &cal.dofs);
  read_motions("generalised forces", &cal.forces);
  // one point for every rotation and moment: the reference point
  const Dof* first = nullptr;
  for (const std::vector<Dof>* list : {&cal.dofs, &cal.forces}) {
    for (const Dof& d : *list) {
      if (d.mode < 3) continue;
      if (first == nullptr) {
        first = &d;
      } else if ((d.point - first->point).norm() > 1e-9) {
        throw InputError(
            path + ": rotations or moments about (" + Num(first->point.x()) +
            ", " + Num(first->point.y()) + ", " + Num(first->point.z()) +
            ") and (" + Num(d.point.x()) + ", " + Num(d.point.y()) + ", " +
            Num(d.point.z()) +
            "); expected one point for all (the database's reference point)");
      }
    }
  }
  return cal;
}

// ---------------------------------------------------------------------------
// Tecplot files

struct Zone {
  const Line* header = nullptr;
  std::string title;
  std::vector<std::vector<double>> rows;  // w first
};

struct Tec {
  std::string path;
  std::string variables;  // the first line
  std::vector<Zone> zones;
};

// Reads the zones, each `columns` numbers a row (rows may wrap lines).
Tec ReadTec(const std::string& path, const std::string& what, size_t columns,
            std::vector<Line>* storage) {
  *storage = ReadLines(path, what);
  Tec tec;
  tec.path = path;
  std::vector<double> pending;
  Zone* zone = nullptr;
  auto flush = [&](const Line& where) {
    if (zone == nullptr) return;
    if (!pending.empty()) {
      FailAt(path, where,
             "a row of " + std::to_string(pending.size()) + " numbers",
             std::to_string(columns) +
                 " numbers a row (w, then two for each "
                 "of the Nemoh.cal generalised forces)");
    }
  };
  for (const Line& l : *storage) {
    const std::string t = Trim(l.text);
    if (t.empty()) continue;
    if (tec.variables.empty() && t.rfind("VARIABLES", 0) == 0) {
      tec.variables = t;
      continue;
    }
    if (t[0] == '"') continue;  // the variable names of the header
    if (t.size() >= 4 &&
        (t.compare(0, 4, "Zone") == 0 || t.compare(0, 4, "ZONE") == 0 ||
         t.compare(0, 4, "zone") == 0)) {
      flush(l);
      tec.zones.emplace_back();
      zone = &tec.zones.back();
      zone->header = &l;
      const size_t q1 = t.find('"');
      const size_t q2 = q1 == std::string::npos ? q1 : t.find('"', q1 + 1);
      zone->title = q2 == std::string::npos ? t : t.substr(q1 + 1, q2 - q1 - 1);
      continue;
    }
    if (zone == nullptr) {
      FailAt(path, l, "numbers before the first Zone line",
             "a Tecplot file: VARIABLES, the names, then Zone lines each "
             "followed by its rows");
    }
    for (const std::string& f : Fields(t)) {
      double v;
      if (!ParseReal(f, &v) || !std::isfinite(v)) {
        FailAt(path, l, "'" + f + "'", "a finite number");
      }
      pending.push_back(v);
      if (pending.size() == columns) {
        zone->rows.push_back(std::move(pending));
        pending.clear();
      }
    }
  }
  if (!storage->empty()) flush(storage->back());
  if (tec.zones.empty()) {
    throw InputError(path + ": no Zone line; expected " + what +
                     " (Tecplot zones written by NEMOH)");
  }
  return tec;
}

// Column 1 to omega [rad/s], from the VARIABLES line ("w (rad/s)", "f (Hz)",
// "T (s)").
double ToOmega(const Tec& tec, double v) {
  const std::string& h = tec.variables;
  if (h.find("rad/s") != std::string::npos) return v;
  if (h.find("(Hz)") != std::string::npos) return kTwoPi * v;
  if (h.find("(s)") != std::string::npos) return kTwoPi / v;
  throw InputError(tec.path + ": the first line \"" + h.substr(0, 80) +
                   "\" names no unit of column 1; expected VARIABLES=\"w "
                   "(rad/s)\", \"f (Hz)\" or \"T (s)\"");
}

// The number after `key` in a zone title ("DoF   1", "beta =   0.000").
bool NumberAfter(const std::string& title, const std::string& key, double* v) {
  const size_t at = title.find(key);
  if (at == std::string::npos) return false;
  std::string rest = title.substr(at + key.size());
  const size_t b = rest.find_first_not_of(" =");
  if (b == std::string::npos) return false;
  rest = rest.substr(b);
  const size_t e = rest.find_first_of(" ,\"");
  return ParseReal(rest.substr(0, e), v);
}

std::vector<double> ZoneOmegas(const Tec& tec, const Zone& z) {
  std::vector<double> w;
  for (const auto& row : z.rows) {
    const double o = ToOmega(tec, row[0]);
    if (!(o > 0.0) || !std::isfinite(o)) {
      FailAt(tec.path, *z.header,
             "a frequency " + Num(row[0]) + " in the zone below",
             "frequencies > 0");
    }
    w.push_back(o);
  }
  return w;
}

void CheckSameOmegas(const Tec& tec, const Zone& z,
                     const std::vector<double>& got,
                     const std::vector<double>& want,
                     const std::string& want_from) {
  bool same = got.size() == want.size();
  for (size_t f = 0; same && f < got.size(); ++f) {
    same = std::abs(got[f] - want[f]) <= 1e-6 * want[f];
  }
  if (!same) {
    FailAt(tec.path, *z.header,
           std::to_string(got.size()) + " frequencies in this zone",
           "the " + std::to_string(want.size()) + " frequencies of " +
               want_from + " in the same order");
  }
}

struct Excitation {
  std::vector<double> headings;  // rad
  std::vector<std::vector<Vector6cd>> values;
};

Excitation ReadExcitationTec(const std::string& path, const std::string& what,
                             const NemohCal& cal,
                             const std::vector<double>& omega,
                             const std::string& omega_from) {
  std::vector<Line> storage;
  const Tec tec = ReadTec(path, what, 1 + 2 * cal.forces.size(), &storage);
  Excitation ex;
  for (const Zone& z : tec.zones) {
    double beta_deg;
    if (!NumberAfter(z.title, "beta", &beta_deg)) {
      FailAt(path, *z.header, "a zone title without 'beta = ...'",
             "one zone a heading, \"... beta = <deg> deg\"");
    }
    CheckSameOmegas(tec, z, ZoneOmegas(tec, z), omega, omega_from);
    ex.headings.push_back(beta_deg * kTwoPi / 360.0);
    std::vector<Vector6cd> per_f(omega.size(), Vector6cd::Zero());
    for (size_t f = 0; f < z.rows.size(); ++f) {
      for (size_t k = 0; k < cal.forces.size(); ++k) {
        // e^{-i w t} (NEMOH) to e^{i w t} (WAMIT): the conjugate
        per_f[f](cal.forces[k].mode) =
            std::polar(z.rows[f][1 + 2 * k], -z.rows[f][2 + 2 * k]);
      }
    }
    ex.values.push_back(std::move(per_f));
  }
  for (size_t h = 1; h < ex.headings.size(); ++h) {
    if (!(ex.headings[h] > ex.headings[h - 1])) {
      FailAt(path, *tec.zones[h].header, "a heading not above the one before",
             "zones in ascending heading");
    }
  }
  return ex;
}

}  // namespace

HydroDatabase ReadNemoh(const std::string& path, const WamitOptions& options) {
  bem_internal::CheckDensityAndGravity(options, "ReadNemoh(" + path + ")");
  std::error_code ec;
  std::string dir = path;
  std::string cal_path;
  if (fs::is_directory(path, ec)) {
    cal_path = FindIgnoringCase(path, "Nemoh.cal");
    if (cal_path.empty()) {
      throw InputError(path +
                       ": a folder without Nemoh.cal; expected a NEMOH "
                       "run's folder (Nemoh.cal, Results/, Mesh/)");
    }
  } else {
    cal_path = path;
    dir = fs::path(path).parent_path().string();
    if (dir.empty()) dir = ".";
  }
  const NemohCal cal = ReadCal(cal_path);
  if (cal.dofs.empty()) {
    throw InputError(cal_path +
                     ": no degrees of freedom; expected the "
                     "body's rigid-body modes");
  }
  HydroDatabase db;
  db.format = "nemoh";
  db.source = path;
  db.files_read.push_back(cal_path);
  db.bem_rho = cal.rho;
  db.bem_g = cal.g;
  db.water_depth =
      cal.depth == 0.0 ? std::numeric_limits<double>::infinity() : cal.depth;

  const std::string results = FindIgnoringCase(dir, "Results");
  if (results.empty()) {
    throw InputError(dir + ": no Results folder beside " + cal_path +
                     "; expected NEMOH's output in Results/ (or results/)");
  }
  // radiation: one zone per DOF, (A, B) for each force
  const std::string rad_path = [&] {
    const std::string p =
        FindIgnoringCase(results, "RadiationCoefficients.tec");
    return p.empty() ? results + "/RadiationCoefficients.tec" : p;
  }();
  std::vector<Line> storage;
  const Tec rad = ReadTec(rad_path, "NEMOH's RadiationCoefficients.tec",
                          1 + 2 * cal.forces.size(), &storage);
  db.files_read.push_back(rad_path);
  if (rad.zones.size() != cal.dofs.size()) {
    throw InputError(rad_path + ": " + std::to_string(rad.zones.size()) +
                     " zones; expected one for each of the " +
                     std::to_string(cal.dofs.size()) +
                     " degrees of freedom of " + cal_path);
  }
  db.omega = ZoneOmegas(rad, rad.zones[0]);
  if (db.omega.empty()) {
    throw InputError(rad_path + ": no rows; expected at least one frequency");
  }
  db.added_mass.assign(db.omega.size(), Matrix6d::Zero());
  db.damping.assign(db.omega.size(), Matrix6d::Zero());
  for (size_t j = 0; j < rad.zones.size(); ++j) {
    const Zone& z = rad.zones[j];
    double dof_number;
    if (NumberAfter(z.title, "DoF", &dof_number) &&
        dof_number != static_cast<double>(j + 1)) {
      FailAt(rad_path, *z.header,
             "DoF " + Num(dof_number) + " as zone " + std::to_string(j + 1),
             "the zones in the order of the degrees of freedom");
    }
    CheckSameOmegas(rad, z, ZoneOmegas(rad, z), db.omega, "the first zone");
    const int mj = cal.dofs[j].mode;
    for (size_t f = 0; f < z.rows.size(); ++f) {
      for (size_t k = 0; k < cal.forces.size(); ++k) {
        const int mi = cal.forces[k].mode;
        db.added_mass[f](mi, mj) = z.rows[f][1 + 2 * k];
        db.damping[f](mi, mj) = z.rows[f][2 + 2 * k];
      }
    }
  }
  // excitation, and its parts when NEMOH wrote them
  const std::string ex_path = [&] {
    const std::string p = FindIgnoringCase(results, "ExcitationForce.tec");
    return p.empty() ? results + "/ExcitationForce.tec" : p;
  }();
  if (options.require_excitation || fs::exists(ex_path, ec)) {
    const Excitation ex = ReadExcitationTec(
        ex_path, "NEMOH's ExcitationForce.tec", cal, db.omega, rad_path);
    db.files_read.push_back(ex_path);
    db.headings = ex.headings;
    db.excitation = ex.values;
    struct Part {
      const char* file;
      std::optional<std::vector<std::vector<Vector6cd>>>* target;
    };
    for (const Part& part :
         {Part{"FKForce.tec", &db.excitation_froude_krylov},
          Part{"DiffractionForce.tec", &db.excitation_scattering}}) {
      const std::string p = FindIgnoringCase(results, part.file);
      if (p.empty()) continue;
      const Excitation e = ReadExcitationTec(
          p, std::string("NEMOH's ") + part.file, cal, db.omega, rad_path);
      if (e.headings != ex.headings) {
        throw InputError(p + ": " + std::to_string(e.headings.size()) +
                         " headings; expected those of " + ex_path);
      }
      *part.target = e.values;
      db.files_read.push_back(p);
    }
  }
  // hydrostatics: Mesh/KH.dat, six rows of six
  const std::string mesh = FindIgnoringCase(dir, "Mesh");
  const std::string kh = mesh.empty() ? "" : FindIgnoringCase(mesh, "KH.dat");
  if (!kh.empty()) {
    const std::vector<Line> lines =
        ReadLines(kh, "NEMOH's KH.dat (6 x 6 hydrostatic stiffness)");
    std::vector<double> v;
    for (const Line& l : lines) {
      for (const std::string& f : Fields(l.text)) {
        double x;
        if (!ParseReal(f, &x) || !std::isfinite(x)) {
          FailAt(kh, l, "'" + f + "'", "a finite number");
        }
        v.push_back(x);
      }
    }
    if (v.size() != 36) {
      throw InputError(kh + ": " + std::to_string(v.size()) +
                       " numbers; expected the 36 of a 6 x 6 matrix (one "
                       "body)");
    }
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) db.hydrostatic(i, j) = v[6 * i + j];
    }
    db.has_hydrostatic = true;
    db.files_read.push_back(kh);
  } else if (options.require_hydrostatics) {
    throw InputError(dir +
                     ": no Mesh/KH.dat; expected NEMOH's hydrostatic "
                     "stiffness there");
  }
  bem_internal::SortFrequencies(&db, rad_path);
  // phases from the wave measurement point to the reference point
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  for (const Dof& d : cal.dofs) {
    if (d.mode >= 3) reference = d.point;
  }
  bem_internal::MovePhaseOrigin(
      &db, Eigen::Vector2d(reference.x(), reference.y()) - cal.wave_point,
      cal.g);
  if (reference.norm() > 0.0) {
    db.notes.push_back("NEMOH's rotations and moments are about (" +
                       Num(reference.x()) + ", " + Num(reference.y()) + ", " +
                       Num(reference.z()) +
                       ") in its mesh's coordinates: potential.reference_point "
                       "is that point");
  }
  bem_internal::RescaleToCase(&db, options);
  bem_internal::MarkPresentEntries(&db);
  return db;
}

}  // namespace hydrofit
