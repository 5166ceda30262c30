// Passivity of the radiation memory as a run truncates it (issue 12, item
// 3): the damping the tapered kernel implies against a closed form, the
// coupled check, and the ISSC TLP, whose kernel cut at 30 s feeds energy
// into a drag-free surge decay until the taper the check proposes is used.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "hydrofit/radiation.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::kPi;

// L(m dt) with only entry (i, i) (and, with `coupling` c, (i, j) and (j, i)
// c times it, and (j, j) the same as (i, i)) from the scalar f(tau).
template <typename F>
std::vector<Matrix6d> Kernel(F f, double dt, double extent, int i,
                             int j = -1, double coupling = 0.0) {
  std::vector<Matrix6d> k(static_cast<size_t>(std::lround(extent / dt)) + 1,
                          Matrix6d::Zero());
  for (size_t m = 0; m < k.size(); ++m) {
    const double v = f(m * dt);
    k[m](i, i) = v;
    if (j >= 0) {
      k[m](j, j) = v;
      k[m](i, j) = k[m](j, i) = coupling * v;
    }
  }
  return k;
}

// int_0^T w(tau) cos(a tau) dtau for the full taper (taper_fraction 1),
// w = (1 + cos(pi tau / T)) / 2: S(a) / 2 + (S(a + pi/T) + S(a - pi/T)) / 4,
// S(a) = sin(a T) / a (T at a = 0).
double HannCosineIntegral(double a, double t) {
  auto s = [t](double x) {
    return std::abs(x) < 1e-12 ? t : std::sin(x * t) / x;
  };
  return 0.5 * s(a) + 0.25 * (s(a + kPi / t) + s(a - kPi / t));
}

// A ringing kernel, L(tau) = cos(w0 tau), under the full taper: B_eff(w) =
// (I(w - w0) + I(w + w0)) / 2 with I above, whose side lobes (the Hann
// window's, about 2.7 % of the peak T / 4) are negative. The check's lowest
// value on its grid (every pi / (8 T)) against the closed form's on a grid
// 200 times finer: within 3 % (a side lobe is pi / T wide, so the grid
// misses its bottom by at most (pi / 16)^2 / 2 = 1.9 %; the trapezoidal
// rule at dt = 0.01 s adds (w dt)^2 / 12 < 1e-4).
TEST(Passivity, RingingKernelMatchesTheClosedForm) {
  const double dt = 0.01, t = 20.0, w0 = 0.5, w_max = 3.0;
  const std::vector<Matrix6d> k =
      Kernel([w0](double tau) { return std::cos(w0 * tau); }, dt, 40.0, 4);
  const KernelPassivity p = CheckKernelPassivity(k, dt, t, 1.0, w_max);
  ASSERT_TRUE(p.checked);
  double lowest = 1e300, where = 0.0, largest = -1e300;
  const int n = 200 * p.frequencies;
  for (int f = 0; f < n; ++f) {
    const double w = w_max * f / (n - 1);
    const double b = 0.5 * (HannCosineIntegral(w - w0, t) +
                            HannCosineIntegral(w + w0, t));
    if (b < lowest) {
      lowest = b;
      where = w;
    }
    largest = std::max(largest, b);
  }
  std::printf("ringing kernel: lowest B_eff %.5g at %.4g rad/s (closed form "
              "%.5g at %.4g), largest %.5g (%.5g)\n", p.min_damping(4),
              p.min_damping_omega(4), lowest, where, p.max_damping(4),
              largest);
  ASSERT_LT(lowest, 0.0);
  EXPECT_NEAR(p.min_damping(4), lowest, 0.03 * std::abs(lowest));
  EXPECT_NEAR(p.min_damping_omega(4), where, kPi / (8.0 * t));
  // the peak, at w0 = 0.5 rad/s between two grid points, within 1 % (the
  // main lobe is four times as wide as a side lobe; missed by 0.24 % when
  // written)
  EXPECT_NEAR(p.max_damping(4), largest, 1e-2 * largest);
  EXPECT_TRUE(p.active[4]);
  for (int i = 0; i < 6; ++i) {
    if (i != 4) EXPECT_FALSE(p.active[i]) << i;
  }
  const std::vector<std::string> w = KernelPassivityWarnings(p);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("pitch B55"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("[0, 3] rad/s"), std::string::npos) << w[0];
}

// A decaying kernel, L = exp(-a tau), has B = a / (a^2 + w^2) > 0 and has
// decayed to exp(-10) by 20 s: passive, no warning, no search. The same
// kernel coupled to a second DOF by 1.5 times itself keeps both diagonals
// positive, but B_eff's eigenvalues are (1 -+ 1.5) B: the coupled check
// finds the negative one, -0.5 B(0) = -0.5 / a at w = 0.
TEST(Passivity, DecayingKernelIsPassiveUnlessCoupledTooStrongly) {
  const double dt = 0.01, a = 0.5;
  auto f = [a](double tau) { return std::exp(-a * tau); };
  const KernelPassivity p =
      CheckKernelPassivity(Kernel(f, dt, 40.0, 2), dt, 20.0, 0.2, 3.0);
  ASSERT_TRUE(p.checked);
  EXPECT_FALSE(p.active[2]);
  EXPECT_FALSE(p.coupled_active);
  EXPECT_TRUE(KernelPassivityWarnings(p).empty());
  // B(0) = 1 / a to the trapezoid's O(dt^2) and the tail's exp(-10)
  EXPECT_NEAR(p.max_damping(2), 1.0 / a, 1e-3);
  EXPECT_TRUE(std::isnan(p.passive_tau_max_above));

  const KernelPassivity c =
      CheckKernelPassivity(Kernel(f, dt, 40.0, 0, 2, 1.5), dt, 20.0, 0.2, 3.0);
  EXPECT_FALSE(c.active[0]);
  EXPECT_FALSE(c.active[2]);
  EXPECT_TRUE(c.coupled_active);
  EXPECT_NEAR(c.min_eigenvalue, -0.5 / a, 1e-3);
  EXPECT_NEAR(c.min_eigenvalue_omega, 0.0, 1e-12);
  const std::vector<std::string> w = KernelPassivityWarnings(c);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("through coupling"), std::string::npos) << w[0];

  // a tau_max past the kernel's extent is not checked
  EXPECT_FALSE(
      CheckKernelPassivity(Kernel(f, dt, 40.0, 2), dt, 50.0, 0.2, 3.0).checked);
}

// The surge peaks of a drag-free free decay of the ISSC TLP by the
// potential method (calm water, no current, every member's C_d 0, surge
// started 2 m off; the natural period is about 103 s), over 800 s.
std::vector<double> SurgePeaks(double taper_fraction, KernelPassivity* pass) {
  CaseConfig c = ReadCase(
      testing::SourcePath("data/issc_tlp/regular_current_potential.yaml"));
  c.waves = WavesConfig();
  c.current.speed = 0.0;
  for (MemberConfig& m : c.members) m.cd = {0.0, 0.0};
  c.potential.taper_fraction = taper_fraction;
  c.simulation.duration = 800.0;
  c.simulation.ramp_time = 0.0;
  c.simulation.output_step = 0.5;
  c.simulation.initial_displacement(0) = 2.0;
  const Model model = BuildModel(c);
  *pass = model.potential.passivity;
  const Parameters<double> params = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, params);
  std::vector<double> x;
  sim.Run([&](const StepRecord<double>& r) { x.push_back(r.state(0)); });
  std::vector<double> peaks;
  for (size_t k = 1; k + 1 < x.size(); ++k) {
    if (x[k] > 0.0 && x[k] > x[k - 1] && x[k] >= x[k + 1]) peaks.push_back(x[k]);
  }
  return peaks;
}

// The case: the TLP's kernel cut at 30 s with the default taper
// (the last 20 %) has not decayed (L11 still 4 % of L11(0)) and implies
// negative surge damping near 0.12 rad/s, next to the surge frequency
// (0.061 rad/s): the check calls surge active and proposes the full taper,
// with which it is passive. The decays agree: without drag the only
// damping is the memory's, and with the 30 s cut the surge peaks grow
// (1.984 to 2.030 m over 7 cycles when written), with the full taper they
// fall (1.995 to 1.979 m). A growing free decay is what an active memory
// means, so the test asks for the sign only: growth of more than 1 % over
// the run, and no growth of any peak past the first.
TEST(Passivity, TlpSurgeDecayGrowsExactlyWhenTheCheckSaysActive) {
  KernelPassivity cut, full;
  const std::vector<double> grows = SurgePeaks(0.2, &cut);
  const std::vector<double> falls = SurgePeaks(1.0, &full);
  ASSERT_GE(grows.size(), 6u);
  ASSERT_GE(falls.size(), 6u);
  std::printf("surge peaks, taper 0.2: %.4f ... %.4f m; taper 1: %.4f ... "
              "%.4f m\n", grows.front(), grows.back(), falls.front(),
              falls.back());
  EXPECT_TRUE(cut.active[0]);
  EXPECT_LT(cut.min_damping(0), 0.0);
  EXPECT_NEAR(cut.omega_max, 3.0, 1e-6);  // the database's band
  EXPECT_EQ(cut.passive_taper_fraction, 1.0);
  EXPECT_GT(grows.back(), 1.01 * grows.front());

  EXPECT_FALSE(full.active[0]);
  EXPECT_FALSE(full.coupled_active);
  for (size_t k = 1; k < falls.size(); ++k) {
    EXPECT_LE(falls[k], falls[0]) << k;
  }
  // the model's warnings carry the check's
  const CaseConfig c = ReadCase(
      testing::SourcePath("data/issc_tlp/regular_current_potential.yaml"));
  const Model m = BuildModel(c);
  const bool warned = std::any_of(
      m.warnings.begin(), m.warnings.end(), [](const std::string& w) {
        return w.find("radiation memory active") != std::string::npos &&
               w.find("surge B11") != std::string::npos;
      });
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace hydrofit
