// Tests of the radiation kernel, Ogilvie's A_inf and the reconstruction:
// the Filon moments against brute-force quadrature; a damping curve with a
// closed-form cosine transform; the kernel's sine/cosine transforms of a
// closed-form kernel; the tail by hand; Hulme's floating hemisphere from the
// shipped WAMIT database; the ISSC TLP database reconstructed at its own
// frequencies; the metadata (negative damping, warnings); option errors.
// The measured errors are printed ("[ measured ]") for the record.

#include "hydrofit/radiation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"
#include "radiation/filon.h"

namespace hydrofit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

std::string Source(const std::string& relative) {
  return std::string(HYDROFIT_SOURCE_DIR) + "/" + relative;
}

bool HasWarning(const KernelMetadata& m, const std::string& part) {
  for (const std::string& w : m.warnings) {
    if (w.find(part) != std::string::npos) return true;
  }
  return false;
}

// A database with only B33 given, at the given frequencies.
HydroDatabase HeaveOnly(const std::vector<double>& omega,
                        double (*b33)(double)) {
  HydroDatabase db;
  db.source = "test";
  for (double w : omega) {
    db.omega.push_back(w);
    Matrix6d b = Matrix6d::Zero();
    b(2, 2) = b33(w);
    db.damping.push_back(b);
    db.added_mass.push_back(Matrix6d::Zero());
  }
  db.pair_present[2][2] = true;
  db.mode_present[2] = true;
  return db;
}

// ------------------------------------------------------------ quadrature

TEST(FilonMoments, MatchBruteForceQuadrature) {
  // composite Simpson with 200000 intervals: error ~ (t h)^4 / 180 relative,
  // below 1e-13 even at x = t H = 60; the series/recurrence switch is at 2
  const double h_half = 0.7;
  for (double x :
       {1e-9, 1e-3, 0.3, 1.0, 1.999999, 2.0, 2.000001, 3.7, 11.0, 60.0}) {
    const double t = x / h_half;
    const int n = 200000;
    const double du = 2.0 * h_half / n;
    double c0 = 0, s1 = 0, c2 = 0, s3 = 0;
    for (int k = 0; k <= n; ++k) {
      const double u = -h_half + k * du;
      const double wgt = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      c0 += wgt * std::cos(t * u);
      s1 += wgt * u * std::sin(t * u);
      c2 += wgt * u * u * std::cos(t * u);
      s3 += wgt * u * u * u * std::sin(t * u);
    }
    c0 *= du / 3;
    s1 *= du / 3;
    c2 *= du / 3;
    s3 *= du / 3;
    const radiation_internal::SymmetricMoments m =
        radiation_internal::Moments(t, h_half);
    // each moment against its natural scale 2 H^(n+1)
    EXPECT_NEAR(m.c0, c0, 1e-11 * 2 * h_half) << "x = " << x;
    EXPECT_NEAR(m.s1, s1, 1e-11 * 2 * std::pow(h_half, 2)) << "x = " << x;
    EXPECT_NEAR(m.c2, c2, 1e-11 * 2 * std::pow(h_half, 3)) << "x = " << x;
    EXPECT_NEAR(m.s3, s3, 1e-11 * 2 * std::pow(h_half, 4)) << "x = " << x;
  }
}

double GaussianDamping(double w) { return w * w * std::exp(-w * w); }

TEST(RadiationKernel, ClosedFormCosineTransform) {
  // B(w) = w^2 exp(-w^2):  int_0^inf B cos(w t) dw = -d2/dt2 [(sqrt(pi)/2)
  // exp(-t^2/4)] = (sqrt(pi)/2) (1/2 - t^2/4) exp(-t^2/4), so
  //   L(t) = (2/pi) ... = (1/sqrt(pi)) (1/2 - t^2/4) exp(-t^2/4),
  // peak L(0) = 1/(2 sqrt(pi)). Sampled like a database: 60 frequencies
  // 0.075 .. 4.5 rad/s (B(4.5) = 3e-8: the tail is immaterial).
  std::vector<double> omega;
  for (int k = 1; k <= 60; ++k) omega.push_back(0.075 * k);
  const HydroDatabase db = HeaveOnly(omega, GaussianDamping);
  const double peak = 0.5 / std::sqrt(kPi);
  // Compared over 0..30 s, where L has decayed to e^-225: a sampled B
  // resolves the kernel only up to tau ~ pi / dw = 42 s for the quadratic
  // pairs (2 dw = 0.15 rad/s apart), where the interpolation error, periodic
  // in w, shows as an echo of ~1.5e-4 of the peak (the metadata warn of it
  // when tau_extent passes that lag).
  for (DampingInterpolation interp :
       {DampingInterpolation::kQuadratic, DampingInterpolation::kLinear}) {
    KernelOptions o;
    o.interpolation = interp;
    o.dt = 0.05;
    o.tau_extent = 30.0;
    const RadiationKernel k = ComputeRadiationKernel(db, o);
    double err = 0.0;
    for (size_t n = 0; n < k.tau.size(); ++n) {
      const double t = k.tau[n];
      const double exact =
          (0.5 - 0.25 * t * t) * std::exp(-0.25 * t * t) / std::sqrt(kPi);
      err = std::max(err, std::abs(k.kernel[n](2, 2) - exact));
      EXPECT_EQ(k.kernel[n](0, 0), 0.0);  // no damping, no kernel
    }
    const bool quadratic = interp == DampingInterpolation::kQuadratic;
    std::printf(
        "[ measured ] closed form, %s B: max |L - L_exact| = %.2e "
        "of the peak\n",
        quadratic ? "quadratic" : "linear", err / peak);
    // quadratic: error ~ h^3 B''' / 24 per piece, measured 1.9e-5 of the
    // peak; linear: ~ h^2 tau^2 L / 12 (the interpolant's curvature error),
    // measured 1.6e-3 at tau = 3 s
    EXPECT_LT(err, (quadratic ? 1e-4 : 2.5e-3) * peak);
  }
}

TEST(RadiationKernel, TransformsOfAClosedFormKernel) {
  // L = exp(-tau) on 0..30 s: int L cos(s tau) = 1/(1+s^2) and
  // (1/s) int L sin(s tau) = 1/(1+s^2) (truncation e^-30 ~ 1e-13). The
  // classical Filon rule on dt = 0.05 s: error ~ dt^4 / 180 ~ 4e-8.
  RadiationKernel k;
  k.dt = 0.05;
  const int n = 600;
  for (int i = 0; i <= n; ++i) {
    k.tau.push_back(i * k.dt);
    k.kernel.push_back(std::exp(-i * k.dt) * Matrix6d::Identity());
  }
  const Matrix6d a_inf = 7.0 * Matrix6d::Identity();
  const std::vector<double> s = {0.0, 0.01, 0.3, 1.0, 3.0, 10.0};
  const FrequencyCoefficients r = Reconstruct(a_inf, k, s);
  for (size_t i = 0; i < s.size(); ++i) {
    const double exact = 1.0 / (1.0 + s[i] * s[i]);
    EXPECT_NEAR(r.damping[i](3, 3), exact, 1e-6) << "s = " << s[i];
    EXPECT_NEAR(r.added_mass[i](3, 3), 7.0 - exact, 1e-6) << "s = " << s[i];
  }
  // an odd number of intervals (last one linear) changes little
  k.kernel.pop_back();
  k.tau.pop_back();
  const FrequencyCoefficients odd = Reconstruct(a_inf, k, {1.0});
  EXPECT_NEAR(odd.damping[0](0, 0), 0.5, 1e-6);
  // continuity at s = 0
  const FrequencyCoefficients near0 = Reconstruct(a_inf, k, {0.0, 1e-7});
  EXPECT_NEAR(near0.added_mass[0](1, 1), near0.added_mass[1](1, 1), 1e-10);
}

double Constant(double) { return 1.0; }
double Steep(double w) { return w < 1.5 ? 1.0 : 0.1; }

TEST(RadiationKernel, LowFrequencyRampAndTailByHand) {
  // B = 1 at 1 and 2 rad/s: the ramp 0..1 (area 1/2), the segment 1..2
  // (area 1), the cubic tail from 2 to w_c = 3 rad/s with zero slope (area
  // hc y0 / 2 = 1/2): L(0) = (2/pi) 2.
  {
    const HydroDatabase db = HeaveOnly({1.0, 2.0}, Constant);
    const RadiationKernel k = ComputeRadiationKernel(db);
    EXPECT_NEAR(k.kernel[0](2, 2), 4.0 / kPi, 1e-14);
    EXPECT_DOUBLE_EQ(k.metadata.omega_cutoff, 3.0);
    EXPECT_NEAR(k.metadata.tail_share[2], 0.25, 1e-14);
    EXPECT_EQ(k.metadata.tail_slopes_limited, 0);
    EXPECT_TRUE(HasWarning(k.metadata, "carries 25 % of int B33 dw"));
    EXPECT_TRUE(HasWarning(k.metadata, "the straight line from B(0) = 0"));
    EXPECT_NE(k.metadata.tail.find("cubic Hermite"), std::string::npos);
  }
  // B = 1, 0.1: the last slope -0.9 would make the cubic undershoot below
  // zero; limited to 3 x the secant -0.1: m = -0.3, tail area hc (y0/2 +
  // hc m / 12) = 0.05 - 0.025 = 0.025.
  {
    const HydroDatabase db = HeaveOnly({1.0, 2.0}, Steep);
    const RadiationKernel k = ComputeRadiationKernel(db);
    EXPECT_NEAR(k.kernel[0](2, 2), (2.0 / kPi) * (0.5 + 0.55 + 0.025), 1e-14);
    EXPECT_EQ(k.metadata.tail_slopes_limited, 1);
  }
}

// --------------------------------------------------------------- Hulme

struct HulmeRow {
  double ka, a33, b33;
};

std::vector<HulmeRow> ReadHulme() {
  std::ifstream in(Source("data/hulme1982/hemisphere_heave.csv"));
  EXPECT_TRUE(in.good());
  std::vector<HulmeRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'K') continue;
    HulmeRow r;
    char c1, c2;
    std::istringstream ss(line);
    ss >> r.ka >> c1 >> r.a33 >> c2 >> r.b33;
    rows.push_back(r);
  }
  return rows;
}

TEST(RadiationKernel, HulmeHemisphere) {
  // WAMIT files are nondimensional: rho is ours to choose (1025, the
  // default); everything is compared in Hulme's nondimensional form,
  // a33 = A33 / ((2/3) pi rho a^3), b33 = B33 / ((2/3) pi rho a^3 w), a = 1 m,
  // which does not depend on rho.
  const HydroDatabase db = ReadWamit(Source("data/hemisphere_r1_wamit/sphere"));
  const RadiationKernel k = ComputeRadiationKernel(db);
  const double m0 = 2.0 / 3.0 * kPi * kRho;
  std::vector<HulmeRow> rows;
  std::vector<double> omega;
  for (const HulmeRow& r : ReadHulme()) {
    if (r.ka < 0.1 - 1e-12 || r.ka > 3.0 + 1e-12) continue;
    rows.push_back(r);
    omega.push_back(std::sqrt(r.ka * kG));  // K a = w^2 a / g
  }
  ASSERT_EQ(rows.size(), 17u);
  const FrequencyCoefficients rec = Reconstruct(k, omega);
  double worst_a = 0.0, worst_b = 0.0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const double a33 = rec.added_mass[i](2, 2) / m0;
    const double b33 = rec.damping[i](2, 2) / (m0 * omega[i]);
    std::printf(
        "[ measured ] Hulme Ka %.2f: a33 %.4f (Hulme %.4f, %+.4f), "
        "b33 %.4f (Hulme %.4f, %+.4f)\n",
        rows[i].ka, a33, rows[i].a33, a33 - rows[i].a33, b33, rows[i].b33,
        b33 - rows[i].b33);
    worst_a = std::max(worst_a, std::abs(a33 - rows[i].a33));
    worst_b = std::max(worst_b, std::abs(b33 - rows[i].b33));
    // 2 % of (2/3) pi rho a^3 (resp. times w). The budget: the WAMIT panels
    // themselves sit 0.2-0.6 % below Hulme in a33; the irregular frequency
    // of this run (no lid) near w = 5.0 rad/s (Ka = 2.55) bends B and A
    // there (B33 < 0 at 7.4 rad/s is another); the kernel is truncated at
    // 60 s; A_inf is an average (below). Measured worst: 0.8 %, at Ka 2.5.
    EXPECT_NEAR(a33, rows[i].a33, 0.02) << "Ka = " << rows[i].ka;
    EXPECT_NEAR(b33, rows[i].b33, 0.02) << "Ka = " << rows[i].ka;
  }
  const double a_inf = k.added_mass_infinite(2, 2) / m0;
  const double a_inf_db = (*k.added_mass_infinite_database)(2, 2) / m0;
  std::printf(
      "[ measured ] Hulme: worst |da33| %.4f, |db33| %.4f; A33(inf) "
      "Ogilvie %.5f (std over frequency %.5f), WAMIT row %.5f, Hulme "
      "0.5; relative difference Ogilvie - row %.2e of max A33\n",
      worst_a, worst_b, a_inf, k.added_mass_infinite_std(2, 2) / m0, a_inf_db,
      (*k.added_mass_infinite_relative_difference)(2, 2));
  // 1 %: WAMIT's own limit row is 0.7 % low (0.4966), the panels' bias; the
  // Ogilvie average lands 0.8 % low.
  EXPECT_NEAR(a_inf, 0.5, 0.005);
  EXPECT_NEAR(a_inf, a_inf_db, 0.005);
  // the kernel starts at L(0) = (2/pi) int B dw > 0 and has decayed by 60 s
  EXPECT_GT(k.kernel[0](2, 2), 0.0);
  EXPECT_LT(std::abs(k.kernel.back()(2, 2)), 1e-3 * k.kernel[0](2, 2));
  // the noise the metadata must report: B33 < 0 at 4 frequencies (at the
  // irregular frequencies, most negative -65 kg/s at 7.4 rad/s with rho =
  // 1025)
  EXPECT_TRUE(HasWarning(k.metadata, "B33 < 0 at 4 of 200 frequencies"));
}

// ------------------------------------------------------------- the TLP

TEST(RadiationKernel, IsscTlpReconstruction) {
  const HydroDatabase db = ReadWamit(Source("data/issc_tlp/issc_tlp_h450"));
  const RadiationKernel k = ComputeRadiationKernel(db);  // 60 s, dt 0.05 s
  const ReconstructionCheck c = CheckReconstruction(db, k);
  ASSERT_EQ(c.added_mass_error.size(), db.omega.size());
  KernelOptions longer;
  longer.tau_extent = 200.0;
  const RadiationKernel k200 = ComputeRadiationKernel(db, longer);
  const ReconstructionCheck c200 = CheckReconstruction(db, k200);
  const char* names[6] = {"11", "22", "33", "44", "55", "66"};
  for (int j : {0, 2, 4}) {
    std::printf(
        "[ measured ] TLP h450 %s: max |A err| %.2e, |B err| %.2e "
        "(60 s); %.2e, %.2e (200 s); A_inf Ogilvie %.5g (std %.2g), "
        "database %.5g\n",
        names[j], c.added_mass_max_error(j, j), c.damping_max_error(j, j),
        c200.added_mass_max_error(j, j), c200.damping_max_error(j, j),
        k.added_mass_infinite(j, j), k.added_mass_infinite_std(j, j),
        (*k.added_mass_infinite_database)(j, j));
  }
  // Errors relative to each entry's max over frequency. At the database
  // frequencies (B) the reconstruction returns the interpolated B exactly
  // but for the truncation of L at 60 s: this database samples sharp peaks
  // coarsely (B33 = 3e4, 3.3e5, 7.4e5, 6.8e4 kg/s at 0.7, 0.8, 0.9, 1.0
  // rad/s), so the linear interpolant's slope jumps give L a slow 1/tau^2
  // tail. Measured B errors 6-7 % at 60 s, and 2-2.4 % at 200 s, which shows
  // they are the truncation. A adds the Kramers-Kronig transform of the
  // interpolated (not the BEM's true) B and the scatter of A_inf: measured
  // 4.3 % (A11, near its peak 0.6-0.8 rad/s sampled every 0.1), 0.8-0.9 %
  // (A33, A55).
  EXPECT_LT(c.added_mass_max_error(0, 0), 0.06);
  EXPECT_LT(c.added_mass_max_error(2, 2), 0.015);
  EXPECT_LT(c.added_mass_max_error(4, 4), 0.015);
  for (int j : {0, 2, 4}) {
    EXPECT_LT(c.damping_max_error(j, j), 0.08) << names[j];
    EXPECT_LT(c200.damping_max_error(j, j), 0.03) << names[j];
    EXPECT_LT(c200.damping_max_error(j, j), 0.5 * c.damping_max_error(j, j));
  }
  // A_inf: the Ogilvie average against the database's own limit row
  // (README: A11(inf) = 4.20e7 kg): measured -0.6 % (A11), < 0.1 % (A33,
  // A55) of the value
  for (int j : {0, 2, 4}) {
    const double est = k.added_mass_infinite(j, j);
    const double row = (*k.added_mass_infinite_database)(j, j);
    EXPECT_NEAR(est, row, 0.01 * row) << names[j];
  }
  // the coarse spacing (0.2 rad/s at 2.4-3.0 rad/s) resolves L up to 31 s
  EXPECT_NEAR(k.metadata.tau_resolved, 2 * kPi / 0.2, 0.01);
  EXPECT_TRUE(HasWarning(k.metadata, "may hold interpolation echoes"));
}

TEST(RadiationKernel, NegativeDampingReported) {
  // README: B33 slightly negative where it is nearly zero, e.g. -383 kg/s at
  // 3.0 rad/s in deep water
  const HydroDatabase db = ReadWamit(Source("data/issc_tlp/issc_tlp"));
  const RadiationKernel k = ComputeRadiationKernel(db);
  const KernelMetadata& m = k.metadata;
  EXPECT_EQ(m.most_negative_mode, 3);
  EXPECT_NEAR(m.most_negative_damping, -383.3, 0.1);
  EXPECT_NEAR(m.most_negative_omega, 3.0, 1e-6);
  EXPECT_LT(m.most_negative_damping_relative, 0.0);
  EXPECT_GT(m.most_negative_damping_relative, -1e-3);  // "slightly"
  EXPECT_EQ(m.negative_damping_count, 13);  // B33 at 12 frequencies, B66 at 1
  EXPECT_TRUE(HasWarning(m, "B33 < 0 at 12 of 59 frequencies"));
  EXPECT_TRUE(HasWarning(m, "used as given"));
  // the 450 m set: 5 frequencies, the most negative -317 kg/s at 0.375 rad/s
  const RadiationKernel k450 =
      ComputeRadiationKernel(ReadWamit(Source("data/issc_tlp/issc_tlp_h450")));
  EXPECT_TRUE(HasWarning(k450.metadata, "B33 < 0 at 5 of 41 frequencies"));
  EXPECT_NEAR(k450.metadata.most_negative_damping, -316.8, 0.1);
}

TEST(RadiationKernel, HamsCylinderWarnings) {
  // the HAMS certification run ends at 5.4 rad/s with B11 still large and
  // starts at 0.99 rad/s with B33 a quarter of its maximum: both said
  const RadiationKernel k =
      ComputeRadiationKernel(ReadWamit(Source("data/hams_cylinder/Buoy")));
  EXPECT_GT(k.metadata.tail_share[0], 0.2);
  EXPECT_TRUE(HasWarning(k.metadata, "of int B11 dw"));
  EXPECT_TRUE(HasWarning(k.metadata, "B33(w_1 = 0.9903 rad/s)"));
  EXPECT_NEAR(k.metadata.omega_cutoff, 1.5 * k.metadata.omega_last, 1e-12);
}

TEST(RadiationKernel, OptionErrors) {
  const HydroDatabase db = HeaveOnly({1.0, 2.0}, Constant);
  KernelOptions o;
  o.dt = 0.0;
  try {
    ComputeRadiationKernel(db, o);
    ADD_FAILURE() << "no error for dt = 0";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("option dt = 0; expected a time step > 0 [s]"),
              std::string::npos)
        << m;
  }
  // issue 17: an extent of 1e9 s overflowed the lag count ("2 lags")
  o = KernelOptions();
  o.tau_extent = 1e9;
  try {
    ComputeRadiationKernel(db, o);
    ADD_FAILURE() << "no error for tau_extent = 1e9";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("option tau_extent / dt = 1e+09 s / "), std::string::npos)
        << m;
    EXPECT_NE(m.find("lags; expected at most 100000"), std::string::npos) << m;
  }
  o = KernelOptions();
  o.cutoff_factor = 1.0;
  EXPECT_THROW(ComputeRadiationKernel(db, o), InputError);
  EXPECT_THROW(ComputeRadiationKernel(HydroDatabase(), KernelOptions()),
               InputError);
}

// ------------------------------------------------- state-space realization

// L(m dt) of a damped cosine a e^(-s tau) cos(w tau + phi).
double DampedCosine(double a, double s, double w, double phi, double tau) {
  return a * std::exp(-s * tau) * std::cos(w * tau + phi);
}

TEST(StateSpace, ExactSumOfDampedModesIsRealised) {
  // L33 = two damped cosines (order 2 each: 4), L15 = L51 one damped
  // exponential (order 1), L55 one damped cosine (2); the rest zero. The
  // sampled sequences are exactly of those orders, so the realization must
  // find them and reproduce the kernel to round-off of the SVD (~1e-12;
  // bound 1e-10), with a tolerance below what a lower order can reach.
  const double dt = 0.05;
  const int n = 801;  // 40 s: the slowest mode has decayed to e^-12
  std::vector<Matrix6d> k(n, Matrix6d::Zero());
  for (int m = 0; m < n; ++m) {
    const double tau = m * dt;
    k[m](2, 2) = DampedCosine(1.0e4, 0.3, 1.1, 0.0, tau) +
                 DampedCosine(0.4e4, 0.8, 2.7, 0.3, tau);
    k[m](0, 4) = k[m](4, 0) = -2.0e3 * std::exp(-0.5 * tau);
    k[m](4, 4) = DampedCosine(5.0e4, 0.4, 0.9, 0.0, tau);
    k[m](0, 0) = DampedCosine(2.0e3, 0.35, 0.7, 0.0, tau);
  }
  RealizationOptions o;
  o.tolerance = 1e-9;
  const KernelRealization r = RealizeKernel(k, dt, o);
  std::printf(
      "[ measured ] exact modes: orders L11 %d L33 %d L15 %d L51 %d L55 %d, "
      "total %d, max error %.2e (Hankel %d x %d stride %d over %d lags)\n",
      r.orders(0, 0), r.orders(2, 2), r.orders(0, 4), r.orders(4, 0),
      r.orders(4, 4), r.total_order, r.max_error, r.hankel_rows,
      r.hankel_cols, r.hankel_stride, r.markov_count);
  EXPECT_EQ(r.orders(2, 2), 4);
  EXPECT_EQ(r.orders(0, 4), 1);
  EXPECT_EQ(r.orders(4, 0), 1);
  EXPECT_EQ(r.orders(4, 4), 2);
  EXPECT_EQ(r.orders(0, 0), 2);
  EXPECT_EQ(r.orders(1, 1), 0);  // zero entries are skipped
  EXPECT_EQ(r.entries.size(), 5u);
  EXPECT_EQ(r.total_order, 10);
  EXPECT_LT(r.max_error, 1e-10);
  // the Hankel matrix is bounded (200 x 200) and its strided columns reach
  // the whole kernel (to within one stride per column)
  EXPECT_LE(r.hankel_rows, 200);
  EXPECT_LE(r.hankel_cols, 200);
  EXPECT_GE(r.hankel_rows + (r.hankel_cols - 1) * r.hankel_stride + 1,
            r.markov_count - r.hankel_cols);
  for (const RealizedEntry& e : r.entries) {
    EXPECT_LT(e.spectral_radius, 1.0);
    EXPECT_FALSE(e.reflected);
  }
  // the approximated kernel, directly
  const std::vector<Matrix6d> approx = RealizedKernel(r, k[0], n);
  double worst = 0.0;
  for (int m = 0; m < n; ++m) {
    worst = std::max(worst, (approx[m] - k[m]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-10 * 5.0e4);
  // passive (a positive sum of damped cosines has positive damping): no
  // warning, and B_hat matches the damping of the sampled kernel (which is
  // cut at 40 s: 1e-3 of the value covers the cut tail, measured 1e-4)
  EXPECT_TRUE(r.warnings.empty());
  for (int i : {0, 2, 4}) {
    EXPECT_GT(r.min_damping[i], 0.0);
    EXPECT_NEAR(r.min_damping[i], r.min_damping_exact[i],
                1e-3 * r.min_damping_exact[i]);
  }
  // at the default tolerance (1e-3) lower orders suffice or the same
  const KernelRealization loose = RealizeKernel(k, dt, RealizationOptions());
  EXPECT_LE(loose.total_order, r.total_order);
  EXPECT_LE(loose.max_error, 1e-3);
}

TEST(StateSpace, NegativeDampingIsWarnedNotRefused) {
  // L22 = -a e^(-tau): the damping it implies is negative at every
  // frequency; the realization is made and a warning names sway, the
  // frequency and the value
  const double dt = 0.05;
  std::vector<Matrix6d> k(401, Matrix6d::Zero());
  for (int m = 0; m < 401; ++m) k[m](1, 1) = -100.0 * std::exp(-m * dt);
  const KernelRealization r = RealizeKernel(k, dt, RealizationOptions());
  EXPECT_EQ(r.orders(1, 1), 1);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("sway kernel implies negative damping B_hat22"),
            std::string::npos)
      << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("rad/s"), std::string::npos);
  EXPECT_LT(r.min_damping[1], 0.0);
}

// The tapered kernel (half-cosine over the last 20 % of tau_max) the
// simulation convolves with.
std::vector<Matrix6d> Tapered(const RadiationKernel& k, double tau_max) {
  std::vector<Matrix6d> out(k.kernel.size());
  for (size_t m = 0; m < k.kernel.size(); ++m) {
    const double tau = m * k.dt, start = 0.8 * tau_max;
    const double w =
        tau <= start ? 1.0
        : tau >= tau_max
            ? 0.0
            : 0.5 * (1.0 + std::cos(kPi * (tau - start) / (tau_max - start)));
    out[m] = w * k.kernel[m];
  }
  return out;
}

TEST(StateSpace, HemisphereAndTlpKernels) {
  // The real kernels at the default tolerance 1e-3 and order cap 20: every
  // entry stable, the orders and errors printed for the record. Neither
  // reaches 1e-3 everywhere: measured max errors 8.9e-3 (hemisphere, orders
  // 18-20) and 0.12 (TLP). The TLP's L33 is still 26 % of its peak at
  // 22-24 s (the beating of its coarsely sampled, sharp B33 peaks) and the
  // taper takes it to zero by 30 s: no low-order linear system stops that
  // fast, and the error sits there and past tau_max. Bounds: 1.5e-2 and
  // 0.2; a warning lists the entries above the tolerance. (What matters,
  // the force, is tested in potential_test: within 0.3 % and 0.04 %.)
  struct Case {
    const char* name;
    const char* path;
    double dt, tau_max;
  };
  for (const Case& c :
       {Case{"hemisphere", "data/hemisphere_r1_wamit/sphere", 0.01, 10.0},
        Case{"TLP h450", "data/issc_tlp/issc_tlp_h450", 0.025, 30.0}}) {
    const HydroDatabase db = ReadWamit(Source(c.path));
    KernelOptions ko;
    ko.dt = c.dt;
    ko.tau_extent = 2.0 * c.tau_max;
    const RadiationKernel k = ComputeRadiationKernel(db, ko);
    const KernelRealization r =
        RealizeKernel(Tapered(k, c.tau_max), c.dt, RealizationOptions());
    std::string orders;
    for (const RealizedEntry& e : r.entries) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), " L%d%d:%d(%.1e)", e.row + 1, e.col + 1,
                    e.order, e.error);
      orders += buf;
    }
    std::printf(
        "[ measured ] %s: %zu entries, total order %d, max error %.2e, "
        "Hankel %d x %d stride %d over %d lags;%s\n",
        c.name, r.entries.size(), r.total_order, r.max_error, r.hankel_rows,
        r.hankel_cols, r.hankel_stride, r.markov_count, orders.c_str());
    for (const std::string& w : r.warnings) {
      std::printf("[ measured ] %s warning: %s\n", c.name, w.c_str());
    }
    EXPECT_LE(r.max_error, std::string(c.name) == "TLP h450" ? 0.2 : 1.5e-2)
        << c.name;
    bool listed = false;
    for (const std::string& w : r.warnings) {
      listed = listed || w.find("stay above the tolerance 0.001") !=
                             std::string::npos;
    }
    EXPECT_TRUE(listed) << c.name;
    EXPECT_LE(r.hankel_rows, 200);
    EXPECT_LE(r.hankel_cols, 200);
    for (const RealizedEntry& e : r.entries) {
      EXPECT_LT(e.spectral_radius, 1.0) << c.name;
    }
    // heave is realised
    EXPECT_GT(r.orders(2, 2), 0) << c.name;
  }
}

TEST(StateSpace, OptionErrors) {
  std::vector<Matrix6d> k(10, Matrix6d::Identity());
  RealizationOptions o;
  o.tolerance = 0.0;
  try {
    RealizeKernel(k, 0.1, o);
    ADD_FAILURE() << "no error for tolerance 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("option tolerance = 0"),
              std::string::npos)
        << e.what();
  }
  o = RealizationOptions();
  o.max_order = 0;
  EXPECT_THROW(RealizeKernel(k, 0.1, o), InputError);
  EXPECT_THROW(RealizeKernel(k, 0.0, RealizationOptions()), InputError);
}

}  // namespace
}  // namespace hydrofit
