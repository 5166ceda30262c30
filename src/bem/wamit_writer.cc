// Writing a database as WAMIT-format files (.1, .3, .3fk, .3sc, .hst): the
// dimensional coefficients nondimensionalised as WAMIT does (see
// hydro_database.h), so that ReadWamit with the same rho, g and ULEN gives
// them back.

#include <cmath>
#include <complex>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"
#include "hydrofit/output.h"

namespace hydrofit {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;

// L^k of entry (i, j): k = 3, 4, 5 for none, one, two rotational indices,
// from `base` (3 for A and B, 2 for C)
double LengthPower(double ulen, int base, int i, int j) {
  return std::pow(ulen, base + (i >= 3) + (j >= 3));
}

}  // namespace

void WriteWamitDatabase(const HydroDatabase& db, const std::string& base,
                        double ulen) {
  if (!(ulen > 0.0) || !std::isfinite(ulen)) {
    throw InputError("WriteWamitDatabase(" + base + "): ulen = " +
                     std::to_string(ulen) + "; expected a length > 0 [m]");
  }
  const std::string header = " hydrofit " + std::string(HYDROFIT_VERSION) +
                             ": WAMIT-format copy of " + db.source + " (" +
                             db.format + ")\n";
  const double rho = db.rho, g = db.g;
  // .1: the limits (PER -1: zero frequency, PER 0: infinite), then the
  // frequencies as WAMIT writes them, periods descending
  std::string one = header;
  auto limit = [&](const std::optional<Matrix6d>& a, double per) {
    if (!a) return;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (!db.pair_present[i][j]) continue;
        char line[96];
        std::snprintf(line, sizeof line, "%16.9E %5d %5d %17.9E\n", per, i + 1,
                      j + 1, (*a)(i, j) / (rho * LengthPower(ulen, 3, i, j)));
        one += line;
      }
    }
  };
  limit(db.added_mass_zero, -1.0);
  limit(db.added_mass_infinite, 0.0);
  for (size_t f = 0; f < db.omega.size(); ++f) {
    const double w = db.omega[f];
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (!db.pair_present[i][j]) continue;
        const double l = LengthPower(ulen, 3, i, j);
        char line[128];
        std::snprintf(line, sizeof line, "%16.9E %5d %5d %17.9E %17.9E\n",
                      kTwoPi / w, i + 1, j + 1,
                      db.added_mass[f](i, j) / (rho * l),
                      db.damping[f](i, j) / (rho * w * l));
        one += line;
      }
    }
  }
  WriteFileAtomically(base + ".1", one);
  // .3, .3fk, .3sc: PER, heading [deg], mode, |X|, phase [deg], Re, Im
  auto excitation = [&](const std::vector<std::vector<Vector6cd>>& x,
                        const std::string& ext) {
    std::string t = header;
    for (size_t f = 0; f < db.omega.size(); ++f) {
      for (size_t h = 0; h < db.headings.size(); ++h) {
        for (int i = 0; i < 6; ++i) {
          if (!db.excitation_modes[i]) continue;
          const std::complex<double> v =
              x[h][f](i) / (rho * g * std::pow(ulen, i < 3 ? 2 : 3));
          char line[160];
          std::snprintf(line, sizeof line,
                        "%16.9E %16.9E %5d %17.9E %17.9E %17.9E %17.9E\n",
                        kTwoPi / db.omega[f], db.headings[h] * 360.0 / kTwoPi,
                        i + 1, std::abs(v), std::arg(v) * 360.0 / kTwoPi,
                        v.real(), v.imag());
          t += line;
        }
      }
    }
    WriteFileAtomically(base + ext, t);
  };
  if (!db.headings.empty()) {
    excitation(db.excitation, ".3");
    if (db.excitation_froude_krylov) {
      excitation(*db.excitation_froude_krylov, ".3fk");
    }
    if (db.excitation_scattering) excitation(*db.excitation_scattering, ".3sc");
  }
  if (db.has_hydrostatic) {
    std::string t = header;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        char line[80];
        std::snprintf(
            line, sizeof line, "%5d %5d %17.9E\n", i + 1, j + 1,
            db.hydrostatic(i, j) / (rho * g * LengthPower(ulen, 2, i, j)));
        t += line;
      }
    }
    WriteFileAtomically(base + ".hst", t);
  }
}

}  // namespace hydrofit
