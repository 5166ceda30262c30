// The precomputed sea (simulation.kinematics: precomputed, the default)
// against the direct sum it replaces, on whole simulations: the shipped TLP
// in its irregular sea (free body, large surge), and the peer cases C4 and
// JS of ../shared/peers/hydrodyn (prescribed motion; skipped without
// ../shared). The bound the issue sets: loads within 1e-3 normalised RMS
// (RMS of the difference over RMS of the direct channel). Also: derivatives
// carried through the precomputed sea, and the no-free-DOF path.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "hydrofit/case_io.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "test_util.h"

namespace hydrofit {
namespace {

using testing::ScratchDir;
using testing::SourcePath;

// The hydrodynamic loads (fk + inertia + drag, force and moment in g) and
// the motions of a run, every output step.
struct RunSeries {
  std::vector<Vector6d> loads;
  std::vector<Vector6d> motion;
};

RunSeries Simulate(const Model& model) {
  Parameters<double> p = Parameters<double>::FromModel(model);
  Simulator<double> sim(model, p);
  RunSeries run;
  sim.Run([&](const StepRecord<double>& r) {
    run.loads.push_back(r.details.loads[kFroudeKrylov] +
                        r.details.loads[kInertia] + r.details.loads[kDrag]);
    Vector6d m;
    m.head<3>() = r.state.segment<3>(kPos) - model.cog_g;
    m.tail<3>() = r.state.segment<3>(kAngle);
    run.motion.push_back(m);
  });
  return run;
}

// Per component, RMS(a - b) / RMS(b - mean b); components whose direct
// fluctuation is below 1e-9 of the largest (held or symmetric) give 0.
Vector6d NormalisedRms(const std::vector<Vector6d>& a,
                       const std::vector<Vector6d>& b) {
  EXPECT_EQ(a.size(), b.size());
  const size_t n = std::min(a.size(), b.size());
  Vector6d mean = Vector6d::Zero(), diff2 = Vector6d::Zero(),
           var = Vector6d::Zero();
  for (size_t i = 0; i < n; ++i) mean += b[i] / n;
  for (size_t i = 0; i < n; ++i) {
    diff2 += (a[i] - b[i]).cwiseAbs2();
    var += (b[i] - mean).cwiseAbs2();
  }
  Vector6d out = Vector6d::Zero();
  for (int k = 0; k < 6; ++k) {
    if (var(k) > 1e-18 * var.maxCoeff()) out(k) = std::sqrt(diff2(k) / var(k));
  }
  return out;
}

std::string Format(const Vector6d& v) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%.1e %.1e %.1e %.1e %.1e %.1e", v(0), v(1),
                v(2), v(3), v(4), v(5));
  return buf;
}

Model WithKinematics(CaseConfig c, KinematicsMethod k) {
  c.simulation.kinematics = k;
  return BuildModel(c);
}

// The shipped TLP in the paper's Bretschneider sea with current (150
// components, Wheeler, a free body surging by metres), 120 s: measured
// (Release, automatic resolution 0.37 rad) loads within 8.5e-5 and motions
// within 1.3e-4 of the direct sum; the bound is the 1e-3.
TEST(PrecomputedSeaTest, TlpIrregularSeaLoadsWithinOneInAThousand) {
  CaseConfig c =
      ReadCase(SourcePath("data/issc_tlp/bretschneider_current.yaml"));
  c.simulation.duration = 120.0;
  const Model pre = WithKinematics(c, KinematicsMethod::kPrecomputed);
  const Model direct = WithKinematics(c, KinematicsMethod::kDirect);
  ASSERT_NE(dynamic_cast<const PrecomputedWaveField*>(pre.waves.get()),
            nullptr);
  ASSERT_EQ(dynamic_cast<const PrecomputedWaveField*>(direct.waves.get()),
            nullptr);
  const RunSeries a = Simulate(pre), b = Simulate(direct);
  const Vector6d loads = NormalisedRms(a.loads, b.loads);
  const Vector6d motion = NormalisedRms(a.motion, b.motion);
  std::printf("TLP loads %s\nTLP motion %s\n",
              Format(loads).c_str(), Format(motion).c_str());
  EXPECT_LT(loads.maxCoeff(), 1e-3);
  EXPECT_LT(motion.maxCoeff(), 1e-3);
  EXPECT_GT(loads(0), 0.0);  // surge force compared, not skipped
  const auto* field = dynamic_cast<const PrecomputedWaveField*>(pre.waves.get());
  EXPECT_EQ(field->stats().fallback_points, 0);
  EXPECT_GT(field->stats().tiles_filled, 0);
}

// Derivatives flow through the precomputed sea by its gradients (the core's
// Lift): dsurge/dC_d and dsurge/dU_current at the end of a 60 s TLP run
// agree with the direct sum's within 1e-3 relative.
TEST(PrecomputedSeaTest, JetDerivativesMatchTheDirectSum) {
  CaseConfig c =
      ReadCase(SourcePath("data/issc_tlp/bretschneider_current.yaml"));
  c.simulation.duration = 60.0;
  using J = JetN<2>;
  auto run = [](const Model& m) {
    Parameters<J> p = Parameters<J>::FromModel(m);
    for (auto& cd : p.cd) cd = {J(Value(cd[0]), 0), J(Value(cd[1]), 0)};
    p.current_speed = J(Value(p.current_speed), 1);
    Simulator<J> sim(m, p);
    J surge;
    sim.Run([&](const StepRecord<J>& r) { surge = r.state(kPos) - m.cog_g(0); });
    return surge;
  };
  const J a = run(WithKinematics(c, KinematicsMethod::kPrecomputed));
  const J b = run(WithKinematics(c, KinematicsMethod::kDirect));
  EXPECT_NEAR(a.a, b.a, 1e-3 * std::abs(b.a));
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(a.v[k], b.v[k], 1e-3 * std::abs(b.v[k])) << "slot " << k;
  }
}

// The peer cases' hydrofit inputs, made by the peer's make_inputs.py into a
// scratch folder; empty when ../shared or python3 is absent.
std::filesystem::path PeerCases() {
  const std::filesystem::path peer =
      SourcePath("../shared/peers/hydrodyn/cases/make_inputs.py");
  if (!std::filesystem::exists(peer)) return {};
  static const std::filesystem::path out = [&] {
    const std::filesystem::path dir = ScratchDir("precomputed_sea") / "peer";
    const std::string cmd = "python3 '" + peer.string() + "' '" +
                            dir.string() + "' > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) return std::filesystem::path();
    // JS.yaml (the components bin by bin) is stored, not generated
    std::filesystem::copy_file(
        SourcePath("../shared/peers/hydrodyn/cases/hydrofit/JS.yaml"),
        dir / "hydrofit" / "JS.yaml",
        std::filesystem::copy_options::overwrite_existing);
    return dir / "hydrofit";
  }();
  return out;
}

// C4 (regular wave, Wheeler, current, prescribed surge, heave and pitch of
// an OC4-style semisubmersible, 351 elements) and JS (the same in a JONSWAP
// sea of 210 components), 30 s each (shortened from 600 s to keep the
// direct runs cheap; the lattice and the motion are those of the case).
// Measured (Release, automatic resolution): C4 (one component, 0.25 rad)
// loads within 1.7e-4, JS (0.38 rad) within 1.2e-4. C4 is the worst case
// of the lattice (all its energy at omega_max); by default (kinematics:
// auto) C4 is summed directly.
TEST(PrecomputedSeaTest, PeerCasesLoadsWithinOneInAThousand) {
  const std::filesystem::path dir = PeerCases();
  if (dir.empty()) GTEST_SKIP() << "../shared/peers/hydrodyn absent";
  for (const char* name : {"C4.yaml", "JS.yaml"}) {
    SCOPED_TRACE(name);
    CaseConfig c = ReadCase((dir / name).string());
    c.simulation.duration = 30.0;
    const Model pre = WithKinematics(c, KinematicsMethod::kPrecomputed);
    const Model direct = WithKinematics(c, KinematicsMethod::kDirect);
    const RunSeries a = Simulate(pre), b = Simulate(direct);
    const Vector6d loads = NormalisedRms(a.loads, b.loads);
    std::printf("%s loads %s\n", name, Format(loads).c_str());
    EXPECT_LT(loads.maxCoeff(), 1e-3);
    EXPECT_GT(loads(0), 0.0);
    // the motion is the record's in both
    EXPECT_LT(NormalisedRms(a.motion, b.motion).maxCoeff(), 1e-12);
  }
}

// No free DOF (every one prescribed or held): the state is the record's and
// the loads are evaluated at output steps only, so they equal one
// evaluation of the dynamics at the record's state.
TEST(PrecomputedSeaTest, NoFreeDofEvaluatesTheRecordState) {
  const std::filesystem::path dir = PeerCases();
  if (dir.empty()) GTEST_SKIP() << "../shared/peers/hydrodyn absent";
  CaseConfig c = ReadCase((dir / "C4.yaml").string());
  c.simulation.duration = 5.0;
  c.simulation.output_step = 10 * c.simulation.time_step;
  const Model m = BuildModel(c);
  Parameters<double> p = Parameters<double>::FromModel(m);
  Simulator<double> sim(m, p);
  Dynamics<double> dyn(m, p);
  int checked = 0;
  sim.Run([&](const StepRecord<double>& r) {
    const State<double> y = dyn.StateOfRecord(r.time);
    EXPECT_EQ(r.state, y);
    State<double> ydot;
    Details<double> d;
    dyn.Evaluate(r.time, y, &ydot, &d);
    EXPECT_EQ(r.details.loads[kDrag], d.loads[kDrag]);
    EXPECT_EQ(r.details.loads[kFroudeKrylov], d.loads[kFroudeKrylov]);
    ++checked;
  });
  EXPECT_EQ(checked, 41);
}

}  // namespace
}  // namespace hydrofit
