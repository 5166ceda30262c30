// Tests of the Capytaine, NEMOH and BEMIO readers: the WEC-Sim sphere
// (r = 5 m, half immersed, 50 m depth, rotations about (0, 0, -2)), run by
// the WEC-Sim developers in WAMIT, NEMOH v2.3 and v3.0.2 and Capytaine on one
// frequency grid, read in all four formats must agree (A, B, excitation,
// hydrostatics, the radiation kernel and the heave RAO); where one run is
// written twice (NEMOH's .tec and its CA.dat / CM.dat; Capytaine's .nc and
// its KH.dat) the two agree to the files' printed precision; the BEMIO file
// of the WaveStar float against the WAMIT log it was made from; the
// refusals, each naming the file and what was expected.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/froude.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "hydrofit/hydro_database.h"
#include "hydrofit/radiation.h"
#include "hydrofit/waves.h"
#include "test_util.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using Complex = std::complex<double>;
using testing::ReadFile;
using testing::SourcePath;
constexpr double kPi = 3.14159265358979323846;

const std::string kSphere = "data/bem_formats/wecsim_sphere/";

// The sphere's runs used rho = 1000 kg/m^3, g = 9.81 m/s^2: read at those,
// the dimensional formats are not rescaled and WAMIT's nondimensional files
// are dimensionalised as WEC-Sim does.
WamitOptions RunOptions() {
  WamitOptions o;
  o.rho = 1000.0;
  o.g = 9.81;
  return o;
}

HydroDatabase Read(const std::string& relative) {
  return ReadHydroDatabase(SourcePath(kSphere + relative),
                           DatabaseFormat::kAuto, RunOptions());
}

// Index of omega in db (the grids are 0.02 : 0.02 : 8.40), or -1.
int IndexOf(const HydroDatabase& db, double w) {
  for (size_t f = 0; f < db.omega.size(); ++f) {
    if (std::abs(db.omega[f] - w) < 1e-6 * w) return static_cast<int>(f);
  }
  return -1;
}

TEST(BemFormats, FormatFromThePath) {
  EXPECT_EQ(InferDatabaseFormat("a/b/sphere.nc"), DatabaseFormat::kCapytaine);
  EXPECT_EQ(InferDatabaseFormat("wavestar.H5"), DatabaseFormat::kBemio);
  EXPECT_EQ(InferDatabaseFormat("x.hdf5"), DatabaseFormat::kBemio);
  EXPECT_EQ(InferDatabaseFormat("run/Nemoh.cal"), DatabaseFormat::kNemoh);
  EXPECT_EQ(InferDatabaseFormat(SourcePath(kSphere + "nemoh_v3.0.2")),
            DatabaseFormat::kNemoh);
  EXPECT_EQ(InferDatabaseFormat(SourcePath(kSphere + "wamit/sphere")),
            DatabaseFormat::kWamit);
  EXPECT_STREQ(DatabaseFormatName(DatabaseFormat::kCapytaine), "capytaine");
}

struct Sphere {
  HydroDatabase wamit, nemoh3, nemoh2, capytaine;
  std::vector<const HydroDatabase*> all() const {
    return {&wamit, &nemoh3, &nemoh2, &capytaine};
  }
};

const Sphere& TheSphere() {
  static const Sphere* s = new Sphere{
      Read("wamit/sphere"), Read("nemoh_v3.0.2"), Read("nemoh_v2.3/Nemoh.cal"),
      Read("capytaine/sphere_hydrodynamics.nc")};
  return *s;
}

std::string Name(const HydroDatabase& d) {
  return d.format + " (" + fs::path(d.source).filename().string() + ")";
}

// The band compared: 0.1-2 rad/s, below the sphere's first irregular
// frequencies, where the interior Dirichlet problem of a panel method
// without a lid has eigenvalues: k a = 2.405 (heave; 2.17 rad/s at a = 5 m,
// 50 m depth) and 3.832 (surge and pitch; 2.74 rad/s). Both NEMOH runs show
// spikes there (B33 at 2.24 rad/s 40 % off WAMIT's, X1 at 2.78 rad/s 20 %),
// which Capytaine's and WAMIT's runs remove.
bool InBand(double w) { return w >= 0.1 - 1e-9 && w <= 2.0 + 1e-9; }

// Different solvers on different meshes of one sphere: the data set's
// README finds WAMIT, NEMOH and Capytaine within 1-1.5 % at 1 rad/s; over
// the band A11 of NEMOH and Capytaine lies up to 2.2 % above WAMIT's (at
// 0.2-0.5 rad/s). So 3 % of the entry's largest magnitude over the band.
constexpr double kSolverTolerance = 0.03;

TEST(BemFormats, SphereRadiationAgreesAcrossFormats) {
  const Sphere& s = TheSphere();
  const int pairs[][2] = {{0, 0}, {2, 2}, {4, 4}, {0, 4}, {1, 1}, {3, 3}};
  for (const auto& p : pairs) {
    for (int kind = 0; kind < 2; ++kind) {
      double peak = 0.0;
      for (size_t f = 0; f < s.wamit.omega.size(); ++f) {
        if (!InBand(s.wamit.omega[f])) continue;
        const Matrix6d& m =
            kind == 0 ? s.wamit.added_mass[f] : s.wamit.damping[f];
        peak = std::max(peak, std::abs(m(p[0], p[1])));
      }
      double worst = 0.0;
      for (const HydroDatabase* d : s.all()) {
        for (size_t f = 0; f < s.wamit.omega.size(); ++f) {
          const double w = s.wamit.omega[f];
          const int g = IndexOf(*d, w);
          if (!InBand(w) || g < 0) continue;
          const double a = (kind == 0 ? s.wamit.added_mass[f]
                                      : s.wamit.damping[f])(p[0], p[1]);
          const double b =
              (kind == 0 ? d->added_mass[g] : d->damping[g])(p[0], p[1]);
          worst = std::max(worst, std::abs(a - b) / peak);
          EXPECT_LE(std::abs(a - b), kSolverTolerance * peak)
              << (kind == 0 ? "A" : "B") << p[0] + 1 << p[1] + 1 << " at "
              << w << " rad/s: WAMIT " << a << ", " << Name(*d) << " " << b;
        }
      }
      std::printf("%s%d%d: largest difference from WAMIT %.2f %% of its "
                  "peak %.4g\n",
                  kind == 0 ? "A" : "B", p[0] + 1, p[1] + 1, 100.0 * worst,
                  peak);
    }
  }
}

TEST(BemFormats, SphereExcitationAgreesAcrossFormats) {
  // The phases compared too (as the complex difference): NEMOH's and
  // Capytaine's e^{-i w t} values conjugated agree with WAMIT's in sign.
  const Sphere& s = TheSphere();
  for (int mode : {0, 2, 4}) {
    double peak = 0.0;
    for (size_t f = 0; f < s.wamit.omega.size(); ++f) {
      if (InBand(s.wamit.omega[f])) {
        peak = std::max(peak, std::abs(s.wamit.excitation[0][f](mode)));
      }
    }
    double worst = 0.0;
    for (const HydroDatabase* d : s.all()) {
      ASSERT_EQ(d->headings.size(), 1u) << Name(*d);
      EXPECT_EQ(d->headings[0], 0.0);
      for (const auto* part :
           {&d->excitation_froude_krylov, &d->excitation_scattering}) {
        ASSERT_TRUE(part->has_value()) << Name(*d);
      }
      for (size_t f = 0; f < s.wamit.omega.size(); ++f) {
        const double w = s.wamit.omega[f];
        const int g = IndexOf(*d, w);
        if (!InBand(w) || g < 0) continue;
        const Complex a = s.wamit.excitation[0][f](mode);
        const Complex b = d->excitation[0][g](mode);
        worst = std::max(worst, std::abs(a - b) / peak);
        EXPECT_LE(std::abs(a - b), kSolverTolerance * peak)
            << "X" << mode + 1 << " at " << w << " rad/s: WAMIT " << a << ", "
            << Name(*d) << " " << b;
        // the parts add up to the total (NEMOH writes all three; Capytaine
        // too): to the files' printed precision, 1e-5 of the peak
        const Complex sum = (**&d->excitation_froude_krylov)[0][g](mode) +
                            (**&d->excitation_scattering)[0][g](mode);
        EXPECT_LE(std::abs(sum - b), 1e-5 * peak) << Name(*d) << " at " << w;
      }
    }
    std::printf("X%d: largest difference from WAMIT %.2f %% of its peak "
                "%.4g N/m\n",
                mode + 1, 100.0 * worst, peak);
  }
}

TEST(BemFormats, SphereHydrostaticsAgreeAcrossFormats) {
  // rho g A_wp = 7.705e5 N/m for the exact circle (r = 5 m); the meshes'
  // waterplanes are within 0.1 %, and so are C44 = C55 (about (0, 0, -2))
  const Sphere& s = TheSphere();
  for (const HydroDatabase* d : s.all()) {
    ASSERT_TRUE(d->has_hydrostatic) << Name(*d);
    EXPECT_NEAR(d->hydrostatic(2, 2), 1000.0 * 9.81 * kPi * 25.0,
                1e-3 * 7.705e5)
        << Name(*d);
    for (int i : {2, 3, 4}) {
      EXPECT_NEAR(d->hydrostatic(i, i), s.wamit.hydrostatic(i, i),
                  1e-3 * s.wamit.hydrostatic(i, i))
          << Name(*d) << " C" << i + 1 << i + 1;
    }
  }
}

// The heave RAO of the free sphere, mass rho V (V from C33-consistent
// displacement of the data set, 261.36 m^3), from one database.
Complex HeaveRao(const HydroDatabase& d, size_t f,
                 double mass = 1000.0 * 261.36) {
  const double w = d.omega[f];
  return d.excitation[0][f](2) /
         Complex(d.hydrostatic(2, 2) - w * w * (mass + d.added_mass[f](2, 2)),
                 w * d.damping[f](2, 2));
}

TEST(BemFormats, SphereKernelAndRaoAgreeAcrossFormats) {
  // The radiation kernel L33(tau) that the simulation convolves, from each
  // database (Capytaine's without its three lowest frequencies), and the
  // heave RAO: the RAO within 3 % of its peak (the solvers' spread above);
  // the kernel integrates B33 over all frequencies, where the runs differ
  // more above 2 rad/s (NEMOH's irregular-frequency spikes, the meshes'
  // short waves): 4 % of its peak (measured 3.0-3.4 %).
  const Sphere& s = TheSphere();
  KernelOptions ko;
  ko.dt = 0.05;
  ko.tau_extent = 30.0;
  const RadiationKernel ref = ComputeRadiationKernel(s.wamit, ko);
  double peak = 0.0;
  for (const Matrix6d& l : ref.kernel) peak = std::max(peak, std::abs(l(2, 2)));
  double rao_peak = 0.0;
  for (size_t f = 0; f < s.wamit.omega.size(); ++f) {
    if (InBand(s.wamit.omega[f])) {
      rao_peak = std::max(rao_peak, std::abs(HeaveRao(s.wamit, f)));
    }
  }
  for (const HydroDatabase* d : s.all()) {
    const RadiationKernel k = ComputeRadiationKernel(*d, ko);
    ASSERT_EQ(k.kernel.size(), ref.kernel.size());
    double worst = 0.0;
    for (size_t n = 0; n < k.kernel.size(); ++n) {
      worst = std::max(worst, std::abs(k.kernel[n](2, 2) - ref.kernel[n](2, 2)));
    }
    EXPECT_LE(worst, 0.04 * peak) << Name(*d);
    EXPECT_NEAR(k.added_mass_infinite(2, 2), ref.added_mass_infinite(2, 2),
                kSolverTolerance * ref.added_mass_infinite(2, 2))
        << Name(*d);
    double rao_worst = 0.0;
    for (size_t f = 0; f < s.wamit.omega.size(); ++f) {
      const double w = s.wamit.omega[f];
      const int g = IndexOf(*d, w);
      if (!InBand(w) || g < 0) continue;
      const double e = std::abs(HeaveRao(*d, g) - HeaveRao(s.wamit, f));
      rao_worst = std::max(rao_worst, e);
      EXPECT_LE(e, kSolverTolerance * rao_peak) << Name(*d) << " at " << w;
    }
    std::printf("%s: L33 within %.2f %% of WAMIT's peak, A33(inf) %.5g "
                "(WAMIT's %.5g), heave RAO within %.2f %% of its peak\n",
                Name(*d).c_str(), 100.0 * worst / peak,
                k.added_mass_infinite(2, 2), ref.added_mass_infinite(2, 2),
                100.0 * rao_worst / rao_peak);
  }
}

// Reads NEMOH's CA.dat or CM.dat: per frequency an omega line and 6 rows of
// 6; row r is the motion of DOF r, column c the force in DOF c.
std::vector<std::pair<double, Matrix6d>> ReadNemohDat(const std::string& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // "Nb de frequency : 420"
  std::vector<std::pair<double, Matrix6d>> out;
  double w;
  while (in >> w) {
    Matrix6d m;
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) in >> m(r, c);
    }
    out.emplace_back(w, m);
  }
  return out;
}

TEST(BemFormats, NemohTecAgreesWithItsDatFiles) {
  // One NEMOH run written twice: RadiationCoefficients.tec (7 digits) and
  // CA.dat (damping) / CM.dat (added mass) (6 digits, the transpose: row =
  // motion). Agreement to the coarser print: 1e-5 of each matrix's largest
  // entry at that frequency.
  const HydroDatabase& d = TheSphere().nemoh3;
  const std::string dir = SourcePath(kSphere + "nemoh_v3.0.2/Results/");
  const auto ca = ReadNemohDat(dir + "CA.dat");
  const auto cm = ReadNemohDat(dir + "CM.dat");
  ASSERT_EQ(ca.size(), d.omega.size());
  ASSERT_EQ(cm.size(), d.omega.size());
  for (size_t f = 0; f < d.omega.size(); ++f) {
    EXPECT_NEAR(ca[f].first, d.omega[f], 1e-4);
    const Matrix6d b = ca[f].second.transpose();
    const Matrix6d a = cm[f].second.transpose();
    EXPECT_LE((b - d.damping[f]).cwiseAbs().maxCoeff(),
              1e-5 * d.damping[f].cwiseAbs().maxCoeff())
        << d.omega[f];
    EXPECT_LE((a - d.added_mass[f]).cwiseAbs().maxCoeff(),
              1e-5 * d.added_mass[f].cwiseAbs().maxCoeff())
        << d.omega[f];
  }
}

TEST(BemFormats, CapytaineHydrostaticsEqualItsKhDat) {
  // hydrostatic_stiffness of the .nc and the KH.dat Capytaine exported
  // beside it: 7 significant digits, so 1e-6 of C44
  const HydroDatabase& d = TheSphere().capytaine;
  std::ifstream in(SourcePath(kSphere + "capytaine/KH.dat"));
  Matrix6d kh;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) in >> kh(i, j);
  }
  ASSERT_TRUE(in);
  EXPECT_LE((kh - d.hydrostatic).cwiseAbs().maxCoeff(),
            1e-6 * kh(3, 3));
}

TEST(BemFormats, CapytaineNotComputedFrequenciesAreLeftOut) {
  // the file's added mass and damping are NaN at 0.02, 0.04, 0.06 rad/s
  const HydroDatabase& d = TheSphere().capytaine;
  EXPECT_EQ(d.omega.size(), 417u);
  EXPECT_NEAR(d.omega.front(), 0.08, 1e-12);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].find("3 frequencies whose added mass and damping are "
                            "all NaN (not computed) were left out: 0.02, "
                            "0.04, 0.06 rad/s"),
            std::string::npos)
      << d.notes[0];
  EXPECT_EQ(d.water_depth, 50.0);
  EXPECT_EQ(d.bem_rho, 1000.0);
  EXPECT_EQ(d.bem_g, 9.81);
}

TEST(BemFormats, DimensionalFormatsAreRescaledToTheCasesDensity) {
  // at rho = 1025, g = 9.80665: A and B x 1.025, X and C x 1.025 x
  // 9.80665 / 9.81, with a note; WAMIT's are dimensionalised directly
  WamitOptions o;
  o.rho = 1025.0;
  o.g = 9.80665;
  const HydroDatabase& at_run = TheSphere().capytaine;
  const HydroDatabase d = ReadHydroDatabase(
      SourcePath(kSphere + "capytaine/sphere_hydrodynamics.nc"),
      DatabaseFormat::kCapytaine, o);
  const double r = 1.025, rg = 1.025 * 9.80665 / 9.81;
  const size_t f = 100;
  EXPECT_NEAR(d.added_mass[f](2, 2), r * at_run.added_mass[f](2, 2),
              1e-12 * d.added_mass[f](2, 2));
  EXPECT_NEAR(d.damping[f](2, 2), r * at_run.damping[f](2, 2),
              1e-12 * d.damping[f](2, 2));
  EXPECT_NEAR(std::abs(d.excitation[0][f](2) - rg * at_run.excitation[0][f](2)),
              0.0, 1e-12 * std::abs(d.excitation[0][f](2)));
  EXPECT_NEAR(d.hydrostatic(2, 2), rg * at_run.hydrostatic(2, 2),
              1e-9 * d.hydrostatic(2, 2));
  EXPECT_EQ(d.rho, 1025.0);
  ASSERT_EQ(d.notes.size(), 2u);
  EXPECT_NE(d.notes[1].find("the BEM run's rho = 1000 kg/m^3 and g = 9.81 "
                            "m/s^2 differ from those asked for, 1025 and 9.80665"),
            std::string::npos)
      << d.notes[1];
}

TEST(BemFormats, BemioWavestarAgainstItsWamitLog) {
  // wavestar.h5 was made by BEMIO from the WAMIT v7.201 log wavestar.out
  // (shared/data/bem_formats/wecsim_applications_wavestar/wamit), whose
  // nondimensional heave-heave values at w = 20.2 rad/s (period 0.311049 s)
  // are Abar33 1.826098e-3 and Bbar33 1.426531e-4 (ULEN 1): the file keeps
  // them normalised (scaled = 0) and the reader dimensionalises with its
  // rho = 1000 and g = 9.80665 (read at those: no rescaling). 5 digits in
  // the .h5's print, so 1e-5.
  WamitOptions o;
  o.rho = 1000.0;
  o.g = 9.80665;
  const HydroDatabase d = ReadHydroDatabase(
      SourcePath("data/bem_formats/wavestar/wavestar.h5"),
      DatabaseFormat::kAuto, o);
  EXPECT_EQ(d.format, "bemio");
  EXPECT_EQ(d.omega.size(), 420u);
  EXPECT_EQ(d.water_depth, 0.65);
  const int f = IndexOf(d, 20.2);
  ASSERT_GE(f, 0);
  EXPECT_NEAR(d.added_mass[f](2, 2), 1000.0 * 1.826098e-3, 1e-5 * 1.826);
  EXPECT_NEAR(d.damping[f](2, 2), 1000.0 * 20.2 * 1.426531e-4,
              1e-5 * 1000.0 * 20.2 * 1.4265e-4);
  ASSERT_TRUE(d.added_mass_infinite.has_value());
  ASSERT_TRUE(d.has_hydrostatic);
  // C33bar 0.051648 of the file: rho g 0.051648 (a waterplane of 0.0516 m^2)
  EXPECT_NEAR(d.hydrostatic(2, 2), 1000.0 * 9.80665 * 0.051648, 1e-3);
  ASSERT_EQ(d.headings.size(), 1u);
  // the file's Froude-Krylov and scattering parts are NaN (the WAMIT log
  // had none): left out, with a note each
  EXPECT_FALSE(d.excitation_froude_krylov.has_value());
  EXPECT_FALSE(d.excitation_scattering.has_value());
  ASSERT_EQ(d.notes.size(), 2u);
  EXPECT_NE(d.notes[0].find("froude-krylov holds NaN (not computed) and was "
                            "left out"),
            std::string::npos);
}

// The error of reading `path` (fails the test when none is thrown).
std::string ErrorOf(const std::string& path, DatabaseFormat format) {
  try {
    ReadHydroDatabase(path, format, RunOptions());
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

TEST(BemFormats, BrokenFilesAreRefusedNamingWhatWasExpected) {
  const fs::path dir = testing::ScratchDir("bem_formats_broken");
  // a NetCDF name that is not NetCDF
  const std::string not_nc = (dir / "text.nc").string();
  std::ofstream(not_nc) << "not a dataset\n";
  EXPECT_NE(ErrorOf(not_nc, DatabaseFormat::kAuto)
                .find("text.nc: cannot be read as NetCDF"),
            std::string::npos);
  const std::string not_h5 = (dir / "text.h5").string();
  std::ofstream(not_h5) << "not hdf5\n";
  EXPECT_NE(ErrorOf(not_h5, DatabaseFormat::kAuto)
                .find("text.h5: cannot be read as HDF5"),
            std::string::npos);
  // a NEMOH folder without Nemoh.cal
  const fs::path empty = dir / "empty_run";
  fs::create_directories(empty);
  EXPECT_NE(ErrorOf(empty.string(), DatabaseFormat::kAuto)
                .find("a folder without Nemoh.cal; expected a NEMOH run's "
                      "folder"),
            std::string::npos);
  // a NEMOH run with two bodies, and one with a truncated radiation file
  const fs::path run = dir / "run";
  fs::remove_all(run);
  fs::copy(SourcePath(kSphere + "nemoh_v2.3"), run,
           fs::copy_options::recursive);
  {
    std::ifstream in(run / "Nemoh.cal");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const size_t at = text.find("1\t\t\t\t! Number of bodies");
    ASSERT_NE(at, std::string::npos);
    std::string two = text;
    two[at] = '2';
    std::ofstream(run / "Nemoh.cal") << two;
    const std::string e = ErrorOf(run.string(), DatabaseFormat::kNemoh);
    EXPECT_NE(e.find("Nemoh.cal:7: 2 bodies in \"2\"; expected one body"),
              std::string::npos)
        << e;
    std::ofstream(run / "Nemoh.cal") << text;
  }
  {
    const fs::path rad = run / "Results" / "RadiationCoefficients.tec";
    std::ifstream in(rad);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    const size_t cut = text.find('\n', text.size() / 2);
    std::ofstream(rad) << text.substr(0, cut) << " 0.5\n";
    const std::string e = ErrorOf(run.string(), DatabaseFormat::kNemoh);
    EXPECT_NE(e.find("RadiationCoefficients.tec:"), std::string::npos) << e;
    EXPECT_NE(e.find("a row of 1 numbers"), std::string::npos) << e;
    EXPECT_NE(e.find("expected 13 numbers a row"), std::string::npos) << e;
  }
  // a WAMIT base path named as Capytaine
  const std::string e = ErrorOf(SourcePath(kSphere + "wamit/sphere.1"),
                                DatabaseFormat::kCapytaine);
  EXPECT_NE(e.find("sphere.1: cannot be read as NetCDF"), std::string::npos)
      << e;
}

TEST(BemFormats, NemohPhasesMoveFromTheWaveMeasurementPoint) {
  // The same run with XEFF = 3 m: NEMOH's phases then refer to (3, 0); the
  // reader moves them to the rotation point (0, 0): X e^{i k (0 - 3)} in
  // WAMIT's convention for waves along x (heading 0), k = the 50 m depth's.
  const fs::path run = testing::ScratchDir("bem_formats_xeff") / "run";
  fs::remove_all(run);
  fs::copy(SourcePath(kSphere + "nemoh_v2.3"), run,
           fs::copy_options::recursive);
  std::ifstream in(run / "Nemoh.cal");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  in.close();
  const size_t at = text.find("0.\t0.              \t\t! XEFF");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 2, "3.");
  std::ofstream(run / "Nemoh.cal") << text;
  const HydroDatabase moved =
      ReadHydroDatabase(run.string(), DatabaseFormat::kNemoh, RunOptions());
  const HydroDatabase& d = TheSphere().nemoh2;
  for (size_t f : {10u, 50u, 100u}) {
    const double k = WaveNumber(d.omega[f], 50.0, 9.81);
    const Complex expected = d.excitation[0][f](2) * std::polar(1.0, -3.0 * k);
    EXPECT_LE(std::abs(moved.excitation[0][f](2) - expected),
              1e-12 * std::abs(expected));
  }
  bool noted = false;
  for (const std::string& n : moved.notes) {
    noted = noted || n.find("the excitation phases were moved by (-3, 0) m") !=
                         std::string::npos;
  }
  EXPECT_TRUE(noted);
}


TEST(BemFormats, DeepWaterEllipsoidAgreesAcrossFormats) {
  // The WEC-Sim ellipsoid in deep water (WAMIT HBOT 0, NEMOH DEPTH 0,
  // Capytaine water_depth inf), 308 frequencies 0.03-9.24 rad/s: the depth
  // read as infinity, and heave A33, B33 and X3 of NEMOH v3.0.2 and
  // Capytaine within 3 % of the WAMIT run's peaks over 0.1-2 rad/s (the
  // same solvers' spread as on the sphere; measured printed below).
  const std::string dir = "data/bem_formats/wecsim_ellipsoid/";
  auto read = [&](const std::string& rel) {
    return ReadHydroDatabase(SourcePath(dir + rel), DatabaseFormat::kAuto,
                             RunOptions());
  };
  const HydroDatabase wamit = read("wamit/ellipsoid");
  const HydroDatabase nemoh = read("nemoh_v3.0.2");
  const HydroDatabase capy = read("capytaine/ellipsoid_hydrodynamics.nc");
  EXPECT_TRUE(std::isinf(nemoh.water_depth));
  EXPECT_TRUE(std::isinf(capy.water_depth));
  EXPECT_TRUE(std::isnan(wamit.water_depth));
  double peak_a = 0.0, peak_b = 0.0, peak_x = 0.0;
  for (size_t f = 0; f < wamit.omega.size(); ++f) {
    if (!InBand(wamit.omega[f])) continue;
    peak_a = std::max(peak_a, std::abs(wamit.added_mass[f](2, 2)));
    peak_b = std::max(peak_b, std::abs(wamit.damping[f](2, 2)));
    peak_x = std::max(peak_x, std::abs(wamit.excitation[0][f](2)));
  }
  for (const HydroDatabase* d : {&nemoh, &capy}) {
    double wa = 0.0, wb = 0.0, wx = 0.0;
    for (size_t f = 0; f < wamit.omega.size(); ++f) {
      const double w = wamit.omega[f];
      const int g = IndexOf(*d, w);
      if (!InBand(w) || g < 0) continue;
      wa = std::max(wa, std::abs(d->added_mass[g](2, 2) -
                                 wamit.added_mass[f](2, 2)) / peak_a);
      wb = std::max(wb, std::abs(d->damping[g](2, 2) -
                                 wamit.damping[f](2, 2)) / peak_b);
      wx = std::max(wx, std::abs(d->excitation[0][g](2) -
                                 wamit.excitation[0][f](2)) / peak_x);
    }
    EXPECT_LE(wa, kSolverTolerance) << Name(*d);
    EXPECT_LE(wb, kSolverTolerance) << Name(*d);
    EXPECT_LE(wx, kSolverTolerance) << Name(*d);
    std::printf("ellipsoid, %s against WAMIT: A33 %.2f %%, B33 %.2f %%, X3 "
                "%.2f %% of their peaks\n",
                Name(*d).c_str(), 100.0 * wa, 100.0 * wb, 100.0 * wx);
  }
}

TEST(BemFormats, ResolvedCaseKeepsTheFormat) {
  // case.resolved.yaml of a Capytaine case: no WAMIT-only keys (they would
  // be refused on reading it back), database_format only when given; it
  // reads back to the same database and format
  CaseConfig c = ReadCase(SourcePath("docs/examples/sphere_capytaine.yaml"));
  std::string yaml = WriteCaseYaml(c);
  EXPECT_EQ(yaml.find("frequency_column"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("ulen"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("database_format"), std::string::npos) << yaml;
  CaseConfig back = ParseCase(yaml, "resolved.yaml");
  EXPECT_EQ(back.potential.database, c.potential.database);
  EXPECT_EQ(back.potential.EffectiveDatabaseFormat(),
            DatabaseFormat::kCapytaine);
  c.potential.database_format = DatabaseFormat::kCapytaine;
  yaml = WriteCaseYaml(c);
  EXPECT_NE(yaml.find("  database_format: capytaine\n"), std::string::npos)
      << yaml;
  back = ParseCase(yaml, "resolved.yaml");
  EXPECT_EQ(back.potential.database_format, DatabaseFormat::kCapytaine);
  // a WAMIT case keeps writing them
  const CaseConfig w = ReadCase(SourcePath("docs/examples/sphere_wamit.yaml"));
  EXPECT_NE(WriteCaseYaml(w).find("  frequency_column: period\n"),
            std::string::npos);
}

TEST(BemFormats, WamitCopyReadsBackTheDatabase) {
  // WriteWamitDatabase of the Capytaine sphere, read back by ReadWamit at
  // the same rho and g: A, B, the limits, X (total and parts) and C within
  // the 10 printed digits (1e-9 of each matrix's or vector's largest entry)
  const HydroDatabase& d = TheSphere().capytaine;
  const std::string base =
      (testing::ScratchDir("bem_formats_wamit_copy") / "sphere").string();
  WriteWamitDatabase(d, base);
  const HydroDatabase w = ReadWamit(base, RunOptions());
  ASSERT_EQ(w.omega.size(), d.omega.size());
  ASSERT_EQ(w.headings.size(), d.headings.size());
  for (size_t f = 0; f < d.omega.size(); ++f) {
    EXPECT_NEAR(w.omega[f], d.omega[f], 1e-9 * d.omega[f]);
    EXPECT_LE((w.added_mass[f] - d.added_mass[f]).cwiseAbs().maxCoeff(),
              1e-9 * d.added_mass[f].cwiseAbs().maxCoeff());
    EXPECT_LE((w.damping[f] - d.damping[f]).cwiseAbs().maxCoeff(),
              1e-9 * d.damping[f].cwiseAbs().maxCoeff());
    EXPECT_LE((w.excitation[0][f] - d.excitation[0][f]).cwiseAbs().maxCoeff(),
              1e-9 * d.excitation[0][f].cwiseAbs().maxCoeff());
    EXPECT_LE(((*w.excitation_scattering)[0][f] -
               (*d.excitation_scattering)[0][f]).cwiseAbs().maxCoeff(),
              1e-9 * d.excitation[0][f].cwiseAbs().maxCoeff());
  }
  EXPECT_TRUE(w.has_hydrostatic);
  EXPECT_LE((w.hydrostatic - d.hydrostatic).cwiseAbs().maxCoeff(),
            1e-9 * d.hydrostatic.cwiseAbs().maxCoeff());
}

// The heave record of a case, after t0.
std::vector<double> HeaveAfter(const CaseConfig& c, double t0,
                               std::vector<double>* t) {
  const Model model = BuildModel(c);
  std::vector<double> heave;
  const Parameters<double> p = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, p);
  sim.Run([&](const StepRecord<double>& r) {
    if (r.time < t0 - 1e-9) return;
    t->push_back(r.time);
    heave.push_back(r.state(kPos + 2) - model.cog_g(2));
  });
  return heave;
}

TEST(BemFormats, ScalingACapytaineCaseWritesAWamitCopy) {
  // hydrofit scale of the Capytaine sphere case to 1:10 model scale: the
  // database is written as WAMIT files beside the scaled case, which names
  // them; simulated, the model's heave times 10 is the full scale's, its
  // times times sqrt(10) (a Froude-similar system, the kernel sampled at the
  // scaled step: 1e-6 of the amplitude)
  const fs::path dir = testing::ScratchDir("bem_formats_scale");
  FroudeScale s;
  s.factor = 10.0;
  s.rho_model = 1000.0;
  s.rho_full = 1000.0;
  s.direction = ScaleDirection::kToModel;
  const ScaleResult r = RunScale(
      SourcePath("docs/examples/sphere_capytaine.yaml"),
      (dir / "model.yaml").string(), s);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("was written as WAMIT-format files"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "model.bem.1"));
  EXPECT_TRUE(fs::exists(dir / "model.bem.hst"));
  EXPECT_FALSE(fs::exists(dir / "model.bem.unscaled.1"));
  const CaseConfig model = ReadCase((dir / "model.yaml").string());
  EXPECT_EQ(model.potential.EffectiveDatabaseFormat(), DatabaseFormat::kWamit);
  EXPECT_DOUBLE_EQ(model.potential.ulen, 0.1);
  const CaseConfig full =
      ReadCase(SourcePath("docs/examples/sphere_capytaine.yaml"));
  std::vector<double> tm, tf;
  const std::vector<double> hm = HeaveAfter(model, 100.0 / std::sqrt(10.0), &tm);
  const std::vector<double> hf = HeaveAfter(full, 100.0, &tf);
  ASSERT_EQ(hm.size(), hf.size());
  double amplitude = 0.0, worst = 0.0;
  for (size_t i = 0; i < hf.size(); ++i) {
    amplitude = std::max(amplitude, std::abs(hf[i]));
    worst = std::max(worst, std::abs(10.0 * hm[i] - hf[i]));
    EXPECT_NEAR(tm[i] * std::sqrt(10.0), tf[i], 1e-9 * tf[i]);
  }
  EXPECT_LE(worst, 1e-6 * amplitude);
  std::printf("model heave x 10 against full scale: %.2e of the amplitude "
              "%.4f m\n", worst / amplitude, amplitude);
  // the WAMIT case, whose real files start with a header line, scales too
  const ScaleResult rw = RunScale(
      SourcePath("docs/examples/sphere_wamit.yaml"),
      (dir / "model_wamit.yaml").string(), s);
  EXPECT_TRUE(rw.notes.empty());
  EXPECT_EQ(ReadFile(dir / "model_wamit.bem.1").substr(0, 30),
            ReadFile(SourcePath(kSphere + "wamit/sphere.1")).substr(0, 30));
}

// a cos(w t) + b sin(w t) + c fitted to x(t) by least squares: the complex
// amplitude a - i b (x = Re{(a - i b) e^{i w t}})
Complex Harmonic(const std::vector<double>& t, const std::vector<double>& x,
                 double w) {
  Eigen::MatrixXd m(t.size(), 3);
  Eigen::VectorXd y(t.size());
  for (size_t k = 0; k < t.size(); ++k) {
    m(k, 0) = std::cos(w * t[k]);
    m(k, 1) = std::sin(w * t[k]);
    m(k, 2) = 1.0;
    y(k) = x[k];
  }
  const Eigen::Vector3d c = m.colPivHouseholderQr().solve(y);
  return Complex(c(0), -c(1));
}

TEST(BemFormats, SphereSimulatedHeaveAgreesAcrossFormats) {
  // docs/examples/sphere_capytaine.yaml (free in heave, a 0.2 m wave of
  // 1 rad/s, hydrostatics from the database) with each of the four
  // databases: the steady heave amplitude against that database's own
  // frequency-domain RAO within 0.5 % (what is left: the kernel's
  // reconstruction of A33 and B33 at 1 rad/s, RK4 at 126 steps a period,
  // the 0.2 m wave's second-order terms: measured within 0.3 %), and the four
  // runs within 3 % of the WAMIT run (the solvers' spread above).
  const CaseConfig base =
      ReadCase(SourcePath("docs/examples/sphere_capytaine.yaml"));
  double wamit_amplitude = 0.0;
  for (const char* db :
       {"wamit/sphere", "capytaine/sphere_hydrodynamics.nc", "nemoh_v3.0.2",
        "nemoh_v2.3/Nemoh.cal"}) {
    CaseConfig c = base;
    c.potential.database = SourcePath(kSphere + db);
    const Model model = BuildModel(c);
    EXPECT_EQ(model.potential.database_format,
              DatabaseFormatName(InferDatabaseFormat(c.potential.database)));
    std::vector<double> t, heave;
    const Parameters<double> p = Parameters<double>::FromModel(model);
    Simulator<double> sim(model, p);
    sim.Run([&](const StepRecord<double>& r) {
      if (r.time < 100.0) return;
      t.push_back(r.time);
      heave.push_back(r.state(kPos + 2) - model.cog_g(2));
    });
    const double td = std::abs(Harmonic(t, heave, 1.0));
    const HydroDatabase d = Read(db);
    const int f = IndexOf(d, 1.0);
    ASSERT_GE(f, 0);
    // the case's rho (1000) and g (9.80665) against the runs' 9.81: the
    // restoring and excitation of the model are the database's rescaled
    WamitOptions o;
    o.rho = 1000.0;
    o.g = c.environment.gravity;
    const HydroDatabase dc = ReadHydroDatabase(c.potential.database,
                                               DatabaseFormat::kAuto, o);
    const double fd = 0.1 * std::abs(HeaveRao(dc, f, model.mass));
    EXPECT_NEAR(td, fd, 0.005 * fd) << db;
    if (wamit_amplitude == 0.0) wamit_amplitude = td;
    EXPECT_NEAR(td, wamit_amplitude, kSolverTolerance * wamit_amplitude) << db;
    std::printf("%-36s heave amplitude %.5f m, its database's RAO x a %.5f m "
                "(%+.3f %%)\n",
                db, td, fd, 100.0 * (td / fd - 1.0));
  }
}

}  // namespace
}  // namespace hydrofit
