// What the BEM readers share, and the format dispatch.

#include "bem/bem_common.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"
#include "hydrofit/waves.h"

namespace hydrofit {
namespace bem_internal {

std::string Num(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "infinity" : "-infinity";
  // the shortest text that reads back the same, locale-independent
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v + 0.0);
  return std::string(buf, r.ptr);
}

void CheckDensityAndGravity(const WamitOptions& o, const std::string& where) {
  if (o.keep_bem_rho_g) return;
  if (!(o.rho > 0.0) || !std::isfinite(o.rho)) {
    throw InputError(where + ": option rho = " + Num(o.rho) +
                     "; expected a density > 0 [kg/m^3]");
  }
  if (!(o.g > 0.0) || !std::isfinite(o.g)) {
    throw InputError(where + ": option g = " + Num(o.g) +
                     "; expected gravity > 0 [m/s^2]");
  }
}

void SortFrequencies(HydroDatabase* db, const std::string& where) {
  const size_t n = db->omega.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return db->omega[a] < db->omega[b];
  });
  for (size_t k = 1; k < n; ++k) {
    if (db->omega[order[k]] == db->omega[order[k - 1]]) {
      throw InputError(where + ": the frequency " + Num(db->omega[order[k]]) +
                       " rad/s is given twice; expected each frequency once");
    }
  }
  auto permute = [&](auto* v) {
    if (v->size() != n) return;
    auto copy = *v;
    for (size_t k = 0; k < n; ++k) (*v)[k] = copy[order[k]];
  };
  permute(&db->omega);
  permute(&db->added_mass);
  permute(&db->damping);
  for (auto& h : db->excitation) permute(&h);
  if (db->excitation_froude_krylov) {
    for (auto& h : *db->excitation_froude_krylov) permute(&h);
  }
  if (db->excitation_scattering) {
    for (auto& h : *db->excitation_scattering) permute(&h);
  }
}

void MarkPresentEntries(HydroDatabase* db) {
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      bool any = false;
      for (size_t f = 0; f < db->omega.size() && !any; ++f) {
        any = db->added_mass[f](i, j) != 0.0 || db->damping[f](i, j) != 0.0;
      }
      if (db->added_mass_zero) any = any || (*db->added_mass_zero)(i, j) != 0.0;
      if (db->added_mass_infinite) {
        any = any || (*db->added_mass_infinite)(i, j) != 0.0;
      }
      db->pair_present[i][j] = any;
    }
  }
  for (int i = 0; i < 6; ++i) {
    db->mode_present[i] = false;
    for (int j = 0; j < 6; ++j) {
      if (db->pair_present[i][j] || db->pair_present[j][i]) {
        db->mode_present[i] = true;
      }
    }
    bool any = false;
    for (const auto& h : db->excitation) {
      for (const Vector6cd& x : h) any = any || x(i) != 0.0;
    }
    db->excitation_modes[i] = any;
  }
}

void RescaleToCase(HydroDatabase* db, const WamitOptions& o) {
  if (o.keep_bem_rho_g) {
    db->rho = db->bem_rho;
    db->g = db->bem_g;
    return;
  }
  const double r = o.rho / db->bem_rho;
  const double rg = (o.rho * o.g) / (db->bem_rho * db->bem_g);
  if (r != 1.0) {
    for (Matrix6d& a : db->added_mass) a *= r;
    for (Matrix6d& b : db->damping) b *= r;
    if (db->added_mass_zero) *db->added_mass_zero *= r;
    if (db->added_mass_infinite) *db->added_mass_infinite *= r;
  }
  if (rg != 1.0) {
    auto scale = [&](std::vector<std::vector<Vector6cd>>* x) {
      for (auto& h : *x) {
        for (Vector6cd& v : h) v *= rg;
      }
    };
    scale(&db->excitation);
    if (db->excitation_froude_krylov) scale(&*db->excitation_froude_krylov);
    if (db->excitation_scattering) scale(&*db->excitation_scattering);
    db->hydrostatic *= rg;
  }
  if (r != 1.0 || rg != 1.0) {
    db->notes.push_back("the BEM run's rho = " + Num(db->bem_rho) +
                        " kg/m^3 and g = " + Num(db->bem_g) +
                        " m/s^2 differ from those asked for, " + Num(o.rho) +
                        " and " + Num(o.g) +
                        ": added mass and damping scaled by " + Num(r) +
                        ", excitation and restoring by " + Num(rg));
  }
  db->rho = o.rho;
  db->g = o.g;
}

void MovePhaseOrigin(HydroDatabase* db, const Eigen::Vector2d& d, double g) {
  if (d.isZero(0.0) || db->headings.empty()) return;
  const double depth = db->water_depth;
  if (!(depth > 0.0)) {
    throw InputError(db->source + ": the water depth " + Num(depth) +
                     " m; expected a depth > 0 (or infinity) to move the "
                     "excitation's phase origin by (" +
                     Num(d.x()) + ", " + Num(d.y()) + ") m");
  }
  auto move = [&](std::vector<std::vector<Vector6cd>>* x) {
    for (size_t h = 0; h < db->headings.size(); ++h) {
      const double along =
          d.x() * std::cos(db->headings[h]) + d.y() * std::sin(db->headings[h]);
      for (size_t f = 0; f < db->omega.size(); ++f) {
        const double k = WaveNumber(db->omega[f], depth, g);
        (*x)[h][f] *= std::polar(1.0, k * along);
      }
    }
  };
  move(&db->excitation);
  if (db->excitation_froude_krylov) move(&*db->excitation_froude_krylov);
  if (db->excitation_scattering) move(&*db->excitation_scattering);
  db->notes.push_back("the excitation phases were moved by (" + Num(d.x()) +
                      ", " + Num(d.y()) +
                      ") m, from the file's phase origin to the point its "
                      "moments are about");
}

int ModeOfDofName(const std::string& name) {
  static const char* const kNames[6] = {"surge", "sway",  "heave",
                                        "roll",  "pitch", "yaw"};
  std::string lower;
  for (char c : name) {
    if (c == '\0') break;
    lower.push_back(
        static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  while (!lower.empty() && lower.back() == ' ') lower.pop_back();
  for (int i = 0; i < 6; ++i) {
    if (lower == kNames[i]) return i;
  }
  return -1;
}

}  // namespace bem_internal

const char* DatabaseFormatName(DatabaseFormat format) {
  switch (format) {
    case DatabaseFormat::kAuto:
      return "auto";
    case DatabaseFormat::kWamit:
      return "wamit";
    case DatabaseFormat::kCapytaine:
      return "capytaine";
    case DatabaseFormat::kNemoh:
      return "nemoh";
    case DatabaseFormat::kBemio:
      return "bemio";
  }
  return "auto";
}

bool ParseDatabaseFormat(const std::string& name, DatabaseFormat* format) {
  for (DatabaseFormat f :
       {DatabaseFormat::kAuto, DatabaseFormat::kWamit,
        DatabaseFormat::kCapytaine, DatabaseFormat::kNemoh,
        DatabaseFormat::kBemio}) {
    if (name == DatabaseFormatName(f)) {
      *format = f;
      return true;
    }
  }
  return false;
}

namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t k = 0; k < suffix.size(); ++k) {
    const char a = static_cast<char>(std::tolower(
        static_cast<unsigned char>(s[s.size() - suffix.size() + k])));
    if (a != suffix[k]) return false;
  }
  return true;
}

}  // namespace

DatabaseFormat InferDatabaseFormat(const std::string& path) {
  if (EndsWith(path, ".nc")) return DatabaseFormat::kCapytaine;
  if (EndsWith(path, ".h5") || EndsWith(path, ".hdf5")) {
    return DatabaseFormat::kBemio;
  }
  if (EndsWith(path, "nemoh.cal")) return DatabaseFormat::kNemoh;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return DatabaseFormat::kNemoh;
  return DatabaseFormat::kWamit;
}

HydroDatabase ReadHydroDatabase(const std::string& path, DatabaseFormat format,
                                const WamitOptions& options) {
  if (format == DatabaseFormat::kAuto) format = InferDatabaseFormat(path);
  switch (format) {
    case DatabaseFormat::kCapytaine:
      return ReadCapytaine(path, options);
    case DatabaseFormat::kNemoh:
      return ReadNemoh(path, options);
    case DatabaseFormat::kBemio:
      return ReadBemio(path, options);
    case DatabaseFormat::kAuto:
    case DatabaseFormat::kWamit:
      break;
  }
  HydroDatabase db = ReadWamit(path, options);
  db.format = "wamit";
  return db;
}

}  // namespace hydrofit
