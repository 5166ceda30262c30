// Channel names, parameter configs and their checks against a model, shared
// by the fit and sensitivity jobs (fit_setup.h). Moved out of fit_job.cc
// unchanged.

#include "app/fit_setup.h"

#include <cmath>
#include <map>
#include <sstream>

#include "hydrofit/dynamics.h"
#include "util/format.h"

namespace hydrofit {
namespace app_internal {

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

using util::Num;

}  // namespace


bool ParseQuantity(const std::string& name, const Model& model,
                   QuantityInfo* q) {
  auto set = [&](const std::string& spec, int tendon, const char* unit,
                 double display) {
    q->spec.name = spec;
    q->spec.tendon = tendon;
    q->unit = unit;
    q->display = display;
  };
  for (int i = 0; i < 6; ++i) {
    if (name == kDof[i]) {
      set(name, -1, i < 3 ? "m" : "deg", i < 3 ? 1.0 : 180.0 / kPi);
      return true;
    }
    if (i < 3 && name == std::string(kDof[i]) + "_vel") {
      set(name, -1, "m/s", 1.0);
      return true;
    }
    if (i < 3 && name == std::string(kDof[i]) + "_acc") {
      set(name, -1, "m/s^2", 1.0);
      return true;
    }
  }
  for (int kind : OutputLoadKinds(model)) {
    static const char* kComponent[6] = {"fx", "fy", "fz", "mx", "my", "mz"};
    for (int c = 0; c < 6; ++c) {
      if (name == std::string(LoadKindName(kind)) + "_" + kComponent[c]) {
        set("load", -1, c < 3 ? "N" : "N m", 1.0);
        q->spec.load_kind = kind;
        q->spec.component = c;
        return true;
      }
    }
  }
  const std::string prefix = "tendon_", suffix = "_tension";
  if (name.size() > prefix.size() + suffix.size() &&
      name.compare(0, prefix.size(), prefix) == 0 &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const std::string tendon =
        name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    for (size_t i = 0; i < model.tendons.size(); ++i) {
      if (model.tendons[i].name == tendon) {
        set("tendon_tension", static_cast<int>(i), "N", 1.0);
        return true;
      }
    }
  }
  return false;
}

std::vector<std::string> QuantityNames(const Model& model) {
  std::vector<std::string> names = {
      "surge",    "sway",     "heave",    "roll",     "pitch",    "yaw",
      "surge_vel", "sway_vel", "heave_vel", "surge_acc", "sway_acc",
      "heave_acc"};
  for (const TendonModel& t : model.tendons) {
    names.push_back("tendon_" + t.name + "_tension");
  }
  for (int kind : OutputLoadKinds(model)) {
    for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) {
      names.push_back(std::string(LoadKindName(kind)) + "_" + c);
    }
  }
  return names;
}

std::string KnownQuantities(const Model& model) {
  std::string s =
      "surge, sway, heave, roll, pitch, yaw, surge_vel, sway_vel, heave_vel, "
      "surge_acc, sway_acc, heave_acc";
  for (const TendonModel& t : model.tendons) {
    s += ", tendon_" + t.name + "_tension";
  }
  for (int kind : OutputLoadKinds(model)) {
    s += std::string(", ") + LoadKindName(kind) + "_fx ... _mz";
  }
  return s;
}

FitParameterKind KindOf(const std::string& kind) {
  static const std::map<std::string, FitParameterKind> kKinds = {
      {"drag", FitParameterKind::kDrag},
      {"added_mass", FitParameterKind::kAddedMass},
      {"linear_damping", FitParameterKind::kLinearDamping},
      {"quadratic_damping", FitParameterKind::kQuadraticDamping},
      {"current_speed", FitParameterKind::kCurrentSpeed},
      {"current_direction_deg", FitParameterKind::kCurrentDirection},
      {"tau_max", FitParameterKind::kTauMax},
      {"added_mass_scale", FitParameterKind::kAddedMassScale},
      {"initial_displacement", FitParameterKind::kInitialDisplacement},
      {"time_shift", FitParameterKind::kTimeShift}};
  return kKinds.at(kind);
}

std::string ParameterUnit(const FitParameter& p) {
  switch (p.kind) {
    case FitParameterKind::kDrag:
    case FitParameterKind::kAddedMass:
    case FitParameterKind::kAddedMassScale:
      return "-";
    case FitParameterKind::kLinearDamping: {
      const int n = (p.row >= 3) + (p.col >= 3);
      return n == 0 ? "N s/m" : (n == 1 ? "N s" : "N m s");
    }
    case FitParameterKind::kQuadraticDamping: {
      const int n = (p.row >= 3) + (p.col >= 3);
      return n == 0 ? "N s^2/m^2" : (n == 1 ? "N s^2/m" : "N m s^2");
    }
    case FitParameterKind::kCurrentSpeed:
      return "m/s";
    case FitParameterKind::kCurrentDirection:
      return "rad";
    case FitParameterKind::kTauMax:
    case FitParameterKind::kTimeShift:
      return "s";
    case FitParameterKind::kInitialDisplacement:
      return p.row < 3 ? "m" : "rad";
  }
  return "";
}

FitParameter MakeFitParameter(const FitParameterConfig& pc) {
  FitParameter p;
  p.name = pc.name;
  p.kind = KindOf(pc.kind);
  p.group = pc.group;
  p.direction = pc.direction;
  p.row = pc.row;
  p.col = pc.col;
  p.start = pc.start;
  if (pc.lower) p.lower = *pc.lower;
  if (pc.upper) p.upper = *pc.upper;
  p.prior_mean = pc.prior_mean;
  p.prior_std = pc.prior_std;
  if (pc.scale) p.scale = *pc.scale;
  // natural bounds the case would otherwise reject: a damping diagonal is
  // non-negative; tau_max and an A_inf scale are positive
  if (!pc.lower) {
    if ((p.kind == FitParameterKind::kLinearDamping ||
         p.kind == FitParameterKind::kQuadraticDamping) &&
        p.row == p.col) {
      p.lower = 0.0;
    }
    if (p.kind == FitParameterKind::kTauMax ||
        p.kind == FitParameterKind::kAddedMassScale) {
      p.lower = 1e-3 * std::abs(p.start);
    }
  }
  return p;
}

std::optional<ParameterProblem> CheckParameterOnModel(
    const FitParameter& p, const std::string& kind, const Model& m,
    const std::string& record) {
  const std::string the_case =
      record.empty() ? "the case" : "the case of record '" + record + "'";
  if (p.kind == FitParameterKind::kDrag ||
      p.kind == FitParameterKind::kAddedMass) {
    bool any = false;
    for (const MemberModel& mm : m.members) any = any || mm.group == p.group;
    if (!any) {
      std::string groups;
      for (const std::string& g : m.groups) {
        groups += (groups.empty() ? "" : ", ") + g;
      }
      return ParameterProblem{".group", "no member of group '" + p.group +
                                            "' in " + the_case +
                                            "; expected one of " + groups};
    }
    if (p.kind == FitParameterKind::kAddedMass && m.potential.enabled) {
      return ParameterProblem{
          ".kind",
          "added_mass acts on the members' C_a, which the potential method "
          "switches off" +
              (record.empty() ? std::string() : " (record '" + record + "')") +
              "; expected added_mass_scale for the potential method"};
    }
  }
  if ((p.kind == FitParameterKind::kTauMax ||
       p.kind == FitParameterKind::kAddedMassScale) &&
      !m.potential.enabled) {
    return ParameterProblem{".kind", kind + " needs the potential method; " +
                                         the_case + " uses morison"};
  }
  if (p.kind == FitParameterKind::kTauMax &&
      m.potential.constant_coefficients) {
    return ParameterProblem{
        ".kind", "tau_max truncates the radiation kernel, but " + the_case +
                     " uses potential.constant (constant coefficients: a "
                     "constant damping, no kernel and no memory); expected "
                     "another parameter (linear_damping adds damping, "
                     "added_mass_scale scales the constant A) or a case "
                     "with potential.database"};
  }
  if (p.kind == FitParameterKind::kTauMax &&
      m.potential.memory == RadiationMemory::kStateSpace) {
    return ParameterProblem{
        ".kind", "tau_max truncates the radiation kernel, but " + the_case +
                     " uses potential.memory: state_space (the filter is "
                     "identified once from the kernel tapered at the case's "
                     "tau_max = " + Num(m.potential.tau_max) +
                     " s, so tau_max cannot change); expected "
                     "potential.memory: convolution (the default) in the "
                     "case to fit tau_max, or another parameter"};
  }
  if (p.kind == FitParameterKind::kTauMax) {
    const double extent =
        m.potential.kernel_dt * (m.potential.kernel.size() - 1);
    const double hi = p.upper < 1e299 ? p.upper : p.start;
    if (hi > extent + 1e-9) {
      return ParameterProblem{
          ".upper",
          "tau_max may reach " + Num(hi) + " s but the kernel" +
              (record.empty() ? std::string() : " of record '" + record + "'") +
              " extends to " + Num(extent) +
              " s; expected potential.kernel_extent >= the upper bound in "
              "the case"};
    }
  }
  return std::nullopt;
}

}  // namespace app_internal
}  // namespace hydrofit
