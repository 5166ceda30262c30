// Tests of the WAMIT reader and of the rigid-body transfer of coefficients:
// every shipped database read with spot values dimensionalised by hand from
// the file lines (quoted beside them) and against the READMEs' dimensional
// values; a hand-made fixture that exercises every length exponent, the
// angular-frequency column and the .3fk/.3sc files; broken copies made here
// in a temporary directory, each error naming file, line, text and the
// expectation; TransferToPoint against a point-mass hand computation.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

std::string Source(const std::string& relative) {
  return std::string(HYDROFIT_SOURCE_DIR) + "/" + relative;
}

// The files print 7 significant digits; a value dimensionalised from them by
// hand agrees to rounding of the product, so 1e-12 relative.
void ExpectRel(double actual, double expected, double tol = 1e-12) {
  EXPECT_NEAR(actual, expected, tol * std::abs(expected))
      << "actual " << actual << ", expected " << expected;
}

// --------------------------------------------------------------- the data

TEST(ReadWamit, IsscTlpH450SpotValues) {
  const std::string base = Source("data/issc_tlp/issc_tlp_h450");
  const HydroDatabase db = ReadWamit(base);
  ASSERT_EQ(db.omega.size(), 41u);  // README: 41 frequencies
  EXPECT_NEAR(db.omega.front(), 0.05, 1e-6);
  EXPECT_NEAR(db.omega.back(), 3.0, 1e-6);
  for (size_t f = 1; f < db.omega.size(); ++f) {
    EXPECT_GT(db.omega[f], db.omega[f - 1]);
  }
  ASSERT_TRUE(db.added_mass_zero.has_value());
  ASSERT_TRUE(db.added_mass_infinite.has_value());
  EXPECT_EQ(db.files_read.size(), 3u);  // .1 .3 .hst (no .3fk/.3sc)
  EXPECT_FALSE(db.excitation_froude_krylov.has_value());
  EXPECT_FALSE(db.excitation_scattering.has_value());
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(db.mode_present[i]);
    for (int j = 0; j < 6; ++j) EXPECT_TRUE(db.pair_present[i][j]);
  }
  // line 1:  -1.000000E+00  1  1  4.861625E+04      (zero frequency)
  ExpectRel((*db.added_mass_zero)(0, 0), 4.861625e4 * kRho);
  // line 73:  1.256637E+02  1  1  4.866622E+04  1.814969E+00   (w = 0.05)
  const double w0 = 2.0 * kPi / 1.256637e2;
  EXPECT_DOUBLE_EQ(db.omega[0], w0);
  ExpectRel(db.added_mass[0](0, 0), 4.866622e4 * kRho);
  ExpectRel(db.damping[0](0, 0), 1.814969 * kRho * w0);
  // line 75:  1.256637E+02  1  3  2.167406E-03  1.162741E-04
  ExpectRel(db.added_mass[0](0, 2), 2.167406e-3 * kRho);
  ExpectRel(db.damping[0](0, 2), 1.162741e-4 * kRho * w0);
  // line 101: 1.256637E+02  5  5  5.954281E+07  5.224990E+01
  ExpectRel(db.added_mass[0](4, 4), 5.954281e7 * kRho);
  // .3 line 3: 1.256637E+02 0.0 3 8.639612E+02 7.543252E-03 8.639612E+02
  //            1.137444E-01
  ASSERT_EQ(db.headings.size(), 2u);
  EXPECT_DOUBLE_EQ(db.headings[0], 0.0);
  EXPECT_NEAR(db.headings[1], kPi / 4.0, 1e-15);
  ExpectRel(db.excitation[0][0](2).real(), 8.639612e2 * kRho * kG);
  ExpectRel(db.excitation[0][0](2).imag(), 1.137444e-1 * kRho * kG);
  // .3 line 11: 1.256637E+02 45.0 5 ... -7.130126E-03 -2.989864E+02
  ExpectRel(db.excitation[1][0](4).real(), -7.130126e-3 * kRho * kG);
  ExpectRel(db.excitation[1][0](4).imag(), -2.989864e2 * kRho * kG);
  // .hst line 15: 3 3 8.951477E+02; README: C33 = rho g A_wp = 8.998e6 N/m
  ASSERT_TRUE(db.has_hydrostatic);
  ExpectRel(db.hydrostatic(2, 2), 8.951477e2 * kRho * kG);
  EXPECT_NEAR(db.hydrostatic(2, 2), 8.998e6, 0.0005e6);
  // README: the zero- and infinite-frequency surge limits 4.98e7, 4.20e7 kg
  EXPECT_NEAR((*db.added_mass_zero)(0, 0), 4.98e7, 0.005e7);
  EXPECT_NEAR((*db.added_mass_infinite)(0, 0), 4.20e7, 0.005e7);
}

TEST(ReadWamit, IsscTlpDeepReadmeValues) {
  const HydroDatabase db = ReadWamit(Source("data/issc_tlp/issc_tlp"));
  ASSERT_EQ(db.omega.size(), 59u);  // README: 59 frequencies 0.05-3.0
  EXPECT_NEAR(db.omega.front(), 0.05, 1e-6);
  EXPECT_NEAR(db.omega.back(), 3.0, 1e-6);
  // README, deep water: A11 = 4.98e7 kg (w -> 0), 6.07e7 kg at 0.75 rad/s,
  // 4.20e7 kg (w -> inf); A33 ~ 3.0e7 kg; A55 ~ 6.1e10 kg m^2;
  // C33 = 8.998e6 N/m; B33 = -383 kg/s at 3.0 rad/s.
  EXPECT_NEAR((*db.added_mass_zero)(0, 0), 4.98e7, 0.005e7);
  EXPECT_NEAR((*db.added_mass_infinite)(0, 0), 4.20e7, 0.005e7);
  size_t f075 = 0;
  for (size_t f = 0; f < db.omega.size(); ++f) {
    if (std::abs(db.omega[f] - 0.75) < 1e-6) f075 = f;
  }
  ASSERT_GT(f075, 0u);
  EXPECT_NEAR(db.added_mass[f075](0, 0), 6.07e7, 0.005e7);
  for (size_t f = 0; f < db.omega.size(); ++f) {
    EXPECT_NEAR(db.added_mass[f](2, 2), 3.0e7, 0.2e7) << db.omega[f];
    EXPECT_NEAR(db.added_mass[f](4, 4), 6.1e10, 0.35e10) << db.omega[f];
  }
  EXPECT_NEAR(db.hydrostatic(2, 2), 8.998e6, 0.0005e6);
  // line 2175: 2.094395E+00 3 3 2.857862E+04 -1.246490E-01   (w = 3.0)
  ExpectRel(db.damping.back()(2, 2),
            -1.246490e-1 * kRho * (2 * kPi / 2.094395));
  EXPECT_NEAR(db.damping.back()(2, 2), -383.0, 0.5);
}

TEST(ReadWamit, HemisphereHeaderAndInfiniteFrequencyRows) {
  const std::string base = Source("data/hemisphere_r1_wamit/sphere");
  const HydroDatabase db = ReadWamit(base);
  // one header line, then the PER = 0 rows (the infinite-frequency limit)
  // and 200 finite frequencies 0.05 .. 10 rad/s; no zero-frequency rows
  ASSERT_EQ(db.omega.size(), 200u);
  EXPECT_NEAR(db.omega.front(), 0.05, 1e-6);
  EXPECT_NEAR(db.omega.back(), 10.0, 1e-4);  // 2 pi / 0.6283173
  EXPECT_FALSE(db.added_mass_zero.has_value());
  ASSERT_TRUE(db.added_mass_infinite.has_value());
  // line 6:  0.000000E+00  3  3  1.039994E+00
  ExpectRel((*db.added_mass_infinite)(2, 2), 1.039994 * kRho);
  // that is the infinite-frequency limit: Hulme's a33(inf) = 0.5, a33(0) =
  // 0.831 with A33 = a33 (2/3) pi rho a^3, a = 1 m
  const double m0 = 2.0 / 3.0 * kPi * kRho;
  EXPECT_NEAR((*db.added_mass_infinite)(2, 2) / m0, 0.5, 0.005);
  // line 16: 1.256637E+02  3  3  1.733281E+00  1.246852E-03   (w = 0.05)
  ExpectRel(db.added_mass[0](2, 2), 1.733281 * kRho);
  ExpectRel(db.damping[0](2, 2), 1.246852e-3 * kRho * 0.05, 1e-6);
  EXPECT_NEAR(db.added_mass[0](2, 2) / m0, 0.831, 0.005);
  // .3 line 4: 1.256637E+02 0.0 3 3.127612E+00 5.822961E-06 3.127612E+00
  //            3.178587E-07
  ASSERT_EQ(db.headings.size(), 1u);
  ExpectRel(db.excitation[0][0](2).real(), 3.127612 * kRho * kG);
  // .hst: C33 = 3.128583 rho g, within 0.5 % of rho g pi a^2
  ExpectRel(db.hydrostatic(2, 2), 3.128583 * kRho * kG);
  EXPECT_NEAR(db.hydrostatic(2, 2) / (kRho * kG * kPi), 1.0, 0.005);
}

TEST(ReadWamit, HamsCylinderBothLimitsAndManyHeadings) {
  const HydroDatabase db = ReadWamit(Source("data/hams_cylinder/Buoy"));
  ASSERT_EQ(db.omega.size(), 30u);
  ASSERT_TRUE(db.added_mass_zero.has_value());
  ASSERT_TRUE(db.added_mass_infinite.has_value());
  // PER -1: A33 = 2.428173, PER 0: A33 = 1.817945: the zero-frequency value
  // is the larger, as it must be for heave near the sea bed
  ExpectRel((*db.added_mass_zero)(2, 2), 2.428173 * kRho);
  ExpectRel((*db.added_mass_infinite)(2, 2), 1.817945 * kRho);
  // line 87: 6.344823E+00  3  3  2.400746E+00  3.771555E-01
  const double w0 = 2.0 * kPi / 6.344823;
  EXPECT_DOUBLE_EQ(db.omega[0], w0);
  ExpectRel(db.damping[0](2, 2), 3.771555e-1 * kRho * w0);
  // 36 headings 0, 10, ..., 350 deg, ascending in radians
  ASSERT_EQ(db.headings.size(), 36u);
  for (size_t h = 0; h < 36; ++h) {
    EXPECT_NEAR(db.headings[h], h * 10.0 * kPi / 180.0, 1e-12);
  }
  // .3 line 8: 6.344823E+00 10.0 2 ... -5.714040E-03  4.485413E-02
  ExpectRel(db.excitation[1][0](1).real(), -5.714040e-3 * kRho * kG);
  ExpectRel(db.excitation[1][0](1).imag(), 4.485413e-2 * kRho * kG);
  // .3 line 6479: 1.158401E+00 350.0 5 ... 8.907115E-02 -4.573768E-02
  ExpectRel(db.excitation[35][29](4).real(), 8.907115e-2 * kRho * kG);
  ExpectRel(db.excitation[35][29](4).imag(), -4.573768e-2 * kRho * kG);
}

TEST(ReadWamit, NtnuSection) {
  // shipped with the flume example (data/ntnu_2d_section/upstream/bem)
  const std::string dir = std::string(HYDROFIT_SOURCE_DIR) +
                          "/data/ntnu_2d_section/upstream/bem";
  ASSERT_TRUE(fs::exists(dir + "/ntnu_section.1")) << dir;
  WamitOptions o;
  o.rho = 1000.0;  // its README: fresh water
  const HydroDatabase db = ReadWamit(dir + "/ntnu_section", o);
  ASSERT_EQ(db.omega.size(), 33u);
  EXPECT_NEAR(db.omega.front(), 0.5, 1e-6);
  EXPECT_NEAR(db.omega.back(), 10.47, 0.005);
  EXPECT_FALSE(db.added_mass_zero.has_value());  // "No zero-frequency row"
  ASSERT_TRUE(db.added_mass_infinite.has_value());
  const std::array<bool, 6> modes = {false, true, true, true, false, false};
  EXPECT_EQ(db.mode_present, modes);
  EXPECT_FALSE(db.pair_present[0][0]);
  EXPECT_TRUE(db.pair_present[1][3]);
  EXPECT_EQ(db.excitation_modes, modes);
  // line 5: 0.000000E+00  3  3  5.173742E-02
  ExpectRel((*db.added_mass_infinite)(2, 2), 5.173742e-2 * 1000.0);
  // line 12: 1.256637E+01  2  4  2.731698E-03  3.555405E-05
  ExpectRel(db.damping[0](1, 3), 3.555405e-5 * 1000.0 * (2 * kPi / 12.56637));
  ASSERT_EQ(db.headings.size(), 1u);
  EXPECT_NEAR(db.headings[0], kPi / 2.0, 1e-15);
  // .3 line 2: 1.256637E+01 90.0 3 ... 2.328100E-01 8.765606E-03
  ExpectRel(db.excitation[0][0](2).real(), 2.328100e-1 * 1000.0 * kG);
  // README: C33 = rho g B L = 2298.7 N/m
  EXPECT_NEAR(db.hydrostatic(2, 2), 2298.7, 0.05);
}

TEST(ReadWamit, FixtureLengthExponentsAndFrequencyColumn) {
  WamitOptions o;
  o.rho = 1000.0;
  o.g = 9.81;
  o.ulen = 2.0;
  o.frequency_column = WamitFrequencyColumn::kAngularFrequency;
  const HydroDatabase db = ReadWamit(Source("tests/data/bem/tiny"), o);
  const double rho = 1000.0, g = 9.81, L = 2.0;
  ASSERT_EQ(db.omega.size(), 2u);
  EXPECT_DOUBLE_EQ(db.omega[0], 0.5);
  EXPECT_DOUBLE_EQ(db.omega[1], 1.5);
  // with angular frequencies, 0 is the zero-frequency limit, -1 infinity
  ASSERT_TRUE(db.added_mass_zero && db.added_mass_infinite);
  ExpectRel((*db.added_mass_zero)(0, 0), 1.00 * rho * std::pow(L, 3));
  ExpectRel((*db.added_mass_zero)(0, 4), 0.10 * rho * std::pow(L, 4));
  ExpectRel((*db.added_mass_zero)(4, 4), 3.00 * rho * std::pow(L, 5));
  ExpectRel((*db.added_mass_infinite)(2, 2), 1.50 * rho * std::pow(L, 3));
  // 1.5  5 1  0.07 0.03   and   1.5  5 5  2.70 0.45
  ExpectRel(db.added_mass[1](4, 0), 0.07 * rho * std::pow(L, 4));
  ExpectRel(db.damping[1](4, 0), 0.03 * rho * 1.5 * std::pow(L, 4));
  ExpectRel(db.damping[1](4, 4), 0.45 * rho * 1.5 * std::pow(L, 5));
  EXPECT_EQ(db.added_mass[1](1, 1), 0.0);  // absent pair
  const std::array<bool, 6> modes = {true, false, true, false, true, false};
  EXPECT_EQ(db.mode_present, modes);
  EXPECT_TRUE(db.pair_present[0][4]);
  EXPECT_FALSE(db.pair_present[0][2]);
  // headings written 90 then 0: sorted
  ASSERT_EQ(db.headings.size(), 2u);
  EXPECT_DOUBLE_EQ(db.headings[0], 0.0);
  EXPECT_DOUBLE_EQ(db.headings[1], kPi / 2.0);
  // 0.5 0.0 1 ... 1.0 0.5;  0.5 0.0 5 ... 0.3 0.1;  1.5 90.0 3 ... 2.22 -0.2775
  const std::complex<double> x1 = db.excitation[0][0](0);
  ExpectRel(x1.real(), 1.0 * rho * g * L * L);
  ExpectRel(x1.imag(), 0.5 * rho * g * L * L);
  ExpectRel(db.excitation[0][0](4).real(), 0.3 * rho * g * std::pow(L, 3));
  ExpectRel(db.excitation[1][1](2).imag(), -0.2775 * rho * g * L * L);
  // .3fk = 0.6 and .3sc = 0.4 times the same numbers
  ASSERT_TRUE(db.excitation_froude_krylov && db.excitation_scattering);
  EXPECT_EQ(db.files_read.size(), 5u);
  for (size_t h = 0; h < 2; ++h) {
    for (size_t f = 0; f < 2; ++f) {
      const Vector6cd sum = (*db.excitation_froude_krylov)[h][f] +
                            (*db.excitation_scattering)[h][f];
      EXPECT_LT((sum - db.excitation[h][f]).norm(),
                1e-6 * db.excitation[h][f].norm());
    }
  }
  // .hst: C33 L^2, C35 L^3, C55 L^4
  ExpectRel(db.hydrostatic(2, 2), 1.5 * rho * g * L * L);
  ExpectRel(db.hydrostatic(2, 4), 0.2 * rho * g * std::pow(L, 3));
  ExpectRel(db.hydrostatic(4, 4), 0.7 * rho * g * std::pow(L, 4));
}

// --------------------------------------------------------- broken copies

std::vector<std::string> Lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  std::string s;
  while (std::getline(in, s)) out.push_back(s);
  return out;
}

void Write(const fs::path& p, const std::vector<std::string>& lines) {
  std::ofstream out(p);
  for (const std::string& s : lines) out << s << "\n";
}

// Replaces the 1-based field `field` of a whitespace-separated line.
std::string ReplaceField(const std::string& line, int field,
                         const std::string& text) {
  size_t i = 0;
  std::string out;
  int k = 0;
  while (i < line.size()) {
    const size_t b = line.find_first_not_of(' ', i);
    if (b == std::string::npos) break;
    size_t e = line.find(' ', b);
    if (e == std::string::npos) e = line.size();
    out += line.substr(i, b - i);
    ++k;
    out += k == field ? text : line.substr(b, e - b);
    i = e;
  }
  return out;
}

// A fresh copy of a shipped database in a temporary directory.
class BrokenCopy {
 public:
  BrokenCopy(const std::string& shipped_base, const std::string& name) {
    dir_ = fs::path(::testing::TempDir()) / ("hydrofit_bem_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path src(shipped_base);
    for (const char* ext : {".1", ".3", ".hst"}) {
      fs::copy_file(src.string() + ext, (dir_ / src.filename()).string() + ext);
    }
    base_ = (dir_ / src.filename()).string();
  }
  ~BrokenCopy() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const std::string& base() const { return base_; }
  std::string path(const std::string& ext) const { return base_ + ext; }
  // edits the file's lines in place
  void Edit(const std::string& ext,
            const std::function<void(std::vector<std::string>*)>& edit) {
    std::vector<std::string> lines = Lines(path(ext));
    edit(&lines);
    Write(path(ext), lines);
  }
  // the InputError message of ReadWamit (a failure when none is thrown)
  std::string Error(const WamitOptions& o = WamitOptions()) const {
    try {
      ReadWamit(base_, o);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "ReadWamit(" << base_ << ") did not throw";
    return "";
  }

 private:
  fs::path dir_;
  std::string base_;
};

#define EXPECT_HAS(message, part)                    \
  EXPECT_NE((message).find(part), std::string::npos) \
      << "message: " << (message) << "\nmissing: " << (part)

const char* const kTlp = "data/issc_tlp/issc_tlp_h450";

TEST(ReadWamitErrors, NonNumericField) {
  BrokenCopy c(Source(kTlp), "abc");
  // line 75: 1.256637E+02  1  3  2.167406E-03  1.162741E-04
  c.Edit(".1", [](std::vector<std::string>* l) {
    (*l)[74] = ReplaceField((*l)[74], 4, "abc");
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".1") + ":75:");
  EXPECT_HAS(m, "'abc'");
  EXPECT_HAS(m, "not a number");
  EXPECT_HAS(m, "1.256637E+02     1     3  abc");  // the line's text
  EXPECT_HAS(m, "expected the nondimensional added mass");
}

TEST(ReadWamitErrors, NotFinite) {
  BrokenCopy c(Source(kTlp), "nan");
  // .3 line 3, field 6: the real part of X3
  c.Edit(".3", [](std::vector<std::string>* l) {
    (*l)[2] = ReplaceField((*l)[2], 6, "NaN");
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".3") + ":3:");
  EXPECT_HAS(m, "'NaN'");
  EXPECT_HAS(m, "not finite");
  EXPECT_HAS(m, "expected the real part of Xbar_i (a finite real number)");
}

TEST(ReadWamitErrors, DuplicatedFrequency) {
  BrokenCopy c(Source(kTlp), "dupfreq");
  size_t appended = 0;
  // the block of period 125.6637 s (lines 73..108) again at the end
  c.Edit(".1", [&](std::vector<std::string>* l) {
    appended = l->size() + 1;
    const std::vector<std::string> block(l->begin() + 72, l->begin() + 108);
    l->insert(l->end(), block.begin(), block.end());
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".1") + ":" + std::to_string(appended) + ":");
  EXPECT_HAS(m, "duplicated frequency");
  EXPECT_HAS(m, "period 125.6637 s");
  EXPECT_HAS(m, "already given from line 73");
  EXPECT_HAS(m, "expected the finite periods strictly monotonic");
}

TEST(ReadWamitErrors, DuplicatedRow) {
  BrokenCopy c(Source(kTlp), "duprow");
  c.Edit(".1", [](std::vector<std::string>* l) {
    l->insert(l->begin() + 75, (*l)[74]);  // line 75 twice
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".1") + ":76:");
  EXPECT_HAS(m, "duplicate entry");
  EXPECT_HAS(m, "(1,3)");
  EXPECT_HAS(m, "first on line 75");
  EXPECT_HAS(m, "expected each (frequency, i, j) once");
}

TEST(ReadWamitErrors, DeletedLine) {
  BrokenCopy c(Source(kTlp), "deleted");
  c.Edit(".1", [](std::vector<std::string>* l) { l->erase(l->begin() + 74); });
  const std::string m = c.Error();
  // the block of period 125.6637 s starts at line 73 and lacks (1,3)
  EXPECT_HAS(m, c.path(".1") + ":73:");
  EXPECT_HAS(m, "incomplete frequency block");
  EXPECT_HAS(m, "no mode pair (1,3)");
  EXPECT_HAS(m, "1.256637E+02     1     1");  // the block's first line
  EXPECT_HAS(m, "expected the same 36 mode pairs at every frequency");
}

TEST(ReadWamitErrors, BadModeIndex) {
  BrokenCopy c(Source(kTlp), "mode");
  c.Edit(".1", [](std::vector<std::string>* l) {
    (*l)[79] = ReplaceField((*l)[79], 2, "7");
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".1") + ":80:");
  EXPECT_HAS(m, "not a mode index");
  EXPECT_HAS(m, "'7'");
  EXPECT_HAS(m, "expected the mode i (an integer 1..6");
}

TEST(ReadWamitErrors, WrongFieldCount) {
  BrokenCopy c(Source(kTlp), "fields");
  c.Edit(".hst", [](std::vector<std::string>* l) {
    (*l)[14] = "     3     3";  // was "3 3 8.951477E+02"
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".hst") + ":15:");
  EXPECT_HAS(m, "wrong number of fields");
  EXPECT_HAS(m, "'2 fields'");
  EXPECT_HAS(m, "expected 3 fields (i j Cbar_ij)");
}

TEST(ReadWamitErrors, FiniteRowWithoutDamping) {
  BrokenCopy c(Source(kTlp), "nodamping");
  c.Edit(".1", [](std::vector<std::string>* l) {
    (*l)[72] = "  1.256637E+02     1     1  4.866622E+04";
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".1") + ":73:");
  EXPECT_HAS(m, "'4 fields'");
  EXPECT_HAS(m, "expected 5 fields (PER i j Abar_ij Bbar_ij at a finite");
}

TEST(ReadWamitErrors, FrequenciesOutOfOrder) {
  BrokenCopy c(Source(kTlp), "order");
  // swap the 5th and 6th finite blocks (36 lines each from line 73)
  size_t moved_start = 0;
  c.Edit(".1", [&](std::vector<std::string>* l) {
    const size_t b5 = 72 + 4 * 36, b6 = b5 + 36;
    std::vector<std::string> five(l->begin() + b5, l->begin() + b6);
    std::vector<std::string> six(l->begin() + b6, l->begin() + b6 + 36);
    std::copy(six.begin(), six.end(), l->begin() + b5);
    std::copy(five.begin(), five.end(), l->begin() + b5 + 36);
    moved_start = b5 + 36 + 1;  // where the old 5th block now starts
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".1") + ":" + std::to_string(moved_start) + ":");
  EXPECT_HAS(m, "frequencies out of order");
  EXPECT_HAS(m, "(here descending)");
}

TEST(ReadWamitErrors, NonNumericLineInside) {
  BrokenCopy c(Source(kTlp), "textline");
  c.Edit(".1", [](std::vector<std::string>* l) {
    l->insert(l->begin() + 100, "some text here");
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".1") + ":101:");
  EXPECT_HAS(m, "a text line");
  EXPECT_HAS(m, "in \"some text here\"");
  EXPECT_HAS(m, "'some'");
  EXPECT_HAS(m, "expected numeric rows (only the first non-blank line may be");
}

TEST(ReadWamitErrors, LineNumbersCountTheHeader) {
  BrokenCopy c(Source("data/hemisphere_r1_wamit/sphere"), "header");
  // file line 12 (the header is line 1): the first finite row's damping
  c.Edit(".1", [](std::vector<std::string>* l) {
    (*l)[11] = ReplaceField((*l)[11], 5, "x1");
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".1") + ":12:");
  EXPECT_HAS(m, "'x1'");
  EXPECT_HAS(m, "expected the nondimensional damping Bbar_ij");
}

TEST(ReadWamitErrors, HeadingsInconsistent) {
  BrokenCopy c(Source(kTlp), "headings");
  // second frequency: lines 13..18 heading 0, 19..24 heading 45: drop 45
  c.Edit(".3", [](std::vector<std::string>* l) {
    l->erase(l->begin() + 18, l->begin() + 24);
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".3") + ":13:");
  EXPECT_HAS(m, "inconsistent headings");
  EXPECT_HAS(m, "has headings {0} deg");
  EXPECT_HAS(m,
             "expected the headings of the first frequency (line 1), "
             "{0, 45} deg, at every frequency");
}

TEST(ReadWamitErrors, ExcitationFrequencyNotInRadiationFile) {
  BrokenCopy c(Source(kTlp), "freq3");
  c.Edit(".3", [](std::vector<std::string>* l) {
    for (size_t i = 12; i < 24; ++i) (*l)[i] = ReplaceField((*l)[i], 1, "80.0");
  });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".3") + ":13:");
  EXPECT_HAS(m, "frequency not in the .1 file");
  EXPECT_HAS(m, "'period 80 s");
  EXPECT_HAS(m, "expected the same finite frequencies as " + c.path(".1"));
}

TEST(ReadWamitErrors, ExcitationFrequencyMissing) {
  BrokenCopy c(Source(kTlp), "miss3");
  c.Edit(".3", [](std::vector<std::string>* l) { l->resize(l->size() - 12); });
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".3") + ": no rows for period 2.094395 s");
  EXPECT_HAS(m, "expected the same finite frequencies in both files");
}

TEST(ReadWamitErrors, MissingFiles) {
  BrokenCopy c(Source(kTlp), "missing");
  fs::remove(c.path(".hst"));
  const std::string m = c.Error();
  EXPECT_HAS(m, c.path(".hst") + ": cannot open the file");
  EXPECT_HAS(m, "expected a WAMIT .hst file (hydrostatic restoring)");
  WamitOptions o;
  o.require_hydrostatics = false;
  const HydroDatabase db = ReadWamit(c.base(), o);
  EXPECT_FALSE(db.has_hydrostatic);
  EXPECT_EQ(db.hydrostatic, Matrix6d::Zero());
  fs::remove(c.path(".3"));
  o.require_excitation = false;
  EXPECT_TRUE(ReadWamit(c.base(), o).headings.empty());
  fs::remove(c.path(".1"));
  const std::string m1 = c.Error(o);
  EXPECT_HAS(m1, c.path(".1") + ": cannot open the file");
}

// ------------------------------------------------------- TransferToPoint

// A one-frequency database with the given added mass, damping and excitation.
HydroDatabase OneFrequency(const Matrix6d& a, const Matrix6d& b,
                           const Vector6cd& x) {
  HydroDatabase db;
  db.omega = {1.0};
  db.added_mass = {a};
  db.damping = {b};
  db.added_mass_infinite = a;
  db.headings = {0.0};
  db.excitation = {{x}};
  for (auto& row : db.pair_present) row.fill(true);
  db.mode_present.fill(true);
  db.excitation_modes.fill(true);
  return db;
}

TEST(TransferToPoint, PointMassByHand) {
  // an added mass that is a point mass m = 3 at the old reference point O,
  // moved to P = O + r, r = (1, -2, 0.5): with d = O - P = (-1, 2, -0.5),
  //   A_P = [m I, -m S(d); m S(d), m (|d|^2 I - d d^T)],
  // written out by hand:
  const double m = 3.0;
  Matrix6d a_o = Matrix6d::Zero();
  a_o.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  Matrix6d expected;
  // S(d) = [0 0.5 2; -0.5 0 1; -2 -1 0], d d^T = [1 -2 0.5; -2 4 -1;
  // 0.5 -1 0.25], |d|^2 = 5.25, so m (|d|^2 I - d d^T) = [12.75 6 -1.5;
  // 6 3.75 3; -1.5 3 15]
  // clang-format off
  expected <<  3.0,  0.0,  0.0,   0.0,  -1.5,  -6.0,
               0.0,  3.0,  0.0,   1.5,   0.0,  -3.0,
               0.0,  0.0,  3.0,   6.0,   3.0,   0.0,
               0.0,  1.5,  6.0,  12.75,  6.0,  -1.5,
              -1.5,  0.0,  3.0,   6.0,   3.75,  3.0,
              -6.0, -3.0,  0.0,  -1.5,   3.0,  15.0;
  // clang-format on
  // a force and moment about O
  Vector6cd x_o;
  x_o << std::complex<double>(1, 2), std::complex<double>(-3, 0.5),
      std::complex<double>(4, -1), std::complex<double>(0.25, 0),
      std::complex<double>(0, 1), std::complex<double>(-2, 2);
  const Eigen::Vector3d r(1.0, -2.0, 0.5);
  const HydroDatabase moved =
      TransferToPoint(OneFrequency(a_o, 2.0 * a_o, x_o), r);
  EXPECT_LT((moved.added_mass[0] - expected).norm(), 1e-12);
  EXPECT_LT((moved.damping[0] - 2.0 * expected).norm(), 1e-12);
  EXPECT_LT((*moved.added_mass_infinite - expected).norm(), 1e-12);
  // M_P = M_O - r x F_O, F_P = F_O
  // (Eigen's cross() conjugates complex arguments: written out instead)
  const Eigen::Vector3cd f = x_o.head<3>();
  const Eigen::Vector3cd r_x_f(r.y() * f.z() - r.z() * f.y(),
                               r.z() * f.x() - r.x() * f.z(),
                               r.x() * f.y() - r.y() * f.x());
  const Eigen::Vector3cd m_p = x_o.tail<3>() - r_x_f;
  EXPECT_LT((moved.excitation[0][0].head<3>() - f).norm(), 1e-12);
  EXPECT_LT((moved.excitation[0][0].tail<3>() - m_p).norm(), 1e-12);
  EXPECT_EQ(moved.p_ref, r);
}

TEST(TransferToPoint, TlpToCgByHandAndBack) {
  const HydroDatabase db = ReadWamit(Source(kTlp));
  // the TLP's CG is 3 m above the reference point (issc_tlp/README.md)
  const double z = 3.0;
  const HydroDatabase cg = TransferToPoint(db, Eigen::Vector3d(0, 0, z));
  for (size_t f = 0; f < db.omega.size(); f += 10) {
    const Matrix6d& a = db.added_mass[f];
    // T(0,4) = -z: A55' = A55 - z (A15 + A51) + z^2 A11, A15' = A15 - z A11
    const double a55 = a(4, 4) - z * (a(0, 4) + a(4, 0)) + z * z * a(0, 0);
    EXPECT_NEAR(cg.added_mass[f](4, 4), a55, 1e-12 * std::abs(a55));
    EXPECT_NEAR(cg.added_mass[f](0, 4), a(0, 4) - z * a(0, 0),
                1e-9 * std::abs(a(0, 0)));
    EXPECT_DOUBLE_EQ(cg.added_mass[f](2, 2), a(2, 2));  // heave unchanged
    // M5' = M5 - (r x F)_y = M5 - z F1
    const std::complex<double> m5 =
        db.excitation[0][f](4) - z * db.excitation[0][f](0);
    EXPECT_LT(std::abs(cg.excitation[0][f](4) - m5), 1e-9 * std::abs(m5));
  }
  EXPECT_EQ(cg.hydrostatic, db.hydrostatic);  // not moved, by design
  // r then -r is the identity
  const Eigen::Vector3d r(1.5, -40.0, 3.0);
  const HydroDatabase back = TransferToPoint(TransferToPoint(db, r), -r);
  for (size_t f = 0; f < db.omega.size(); ++f) {
    EXPECT_LT((back.added_mass[f] - db.added_mass[f]).norm(),
              1e-12 * db.added_mass[f].norm());
    EXPECT_LT((back.damping[f] - db.damping[f]).norm(),
              1e-12 * db.damping[f].norm() + 1e-12);
    for (size_t h = 0; h < db.headings.size(); ++h) {
      EXPECT_LT((back.excitation[h][f] - db.excitation[h][f]).norm(),
                1e-12 * db.excitation[h][f].norm());
    }
  }
  EXPECT_LT((*back.added_mass_zero - *db.added_mass_zero).norm(),
            1e-12 * db.added_mass_zero->norm());
  EXPECT_LT((*back.added_mass_infinite - *db.added_mass_infinite).norm(),
            1e-12 * db.added_mass_infinite->norm());
  EXPECT_LT(back.p_ref.norm(), 1e-15);
}

}  // namespace
}  // namespace hydrofit
