// What the fit and sensitivity jobs share when they turn configuration into
// the identification layer's types: channel names to QuantitySpec (with the
// display unit), parameter configs (fit_config.h) to FitParameter, the
// checks of a parameter against a model, and the unit of a parameter's
// value. Internal to src/app.

#ifndef HYDROFIT_APP_FIT_SETUP_H_
#define HYDROFIT_APP_FIT_SETUP_H_

#include <optional>
#include <string>
#include <vector>

#include "hydrofit/fit.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/model.h"

namespace hydrofit {
namespace app_internal {

/// A model quantity name with its spec, its display unit and the factor from
/// SI to that unit (angles in degrees).
struct QuantityInfo {
  QuantitySpec spec;
  std::string unit;
  double display = 1.0;
};

/// surge..yaw, surge_vel..heave_vel, surge_acc..heave_acc,
/// tendon_<name>_tension (a tendon of the
/// model), KIND_fx..KIND_mz (a kind of OutputLoadKinds, dynamics.h). False when the
/// name is none of them.
bool ParseQuantity(const std::string& name, const Model& model,
                   QuantityInfo* q);

/// The names ParseQuantity accepts for the model, for messages.
std::string KnownQuantities(const Model& model);

/// Every name ParseQuantity accepts for the model, in the order of
/// KnownQuantities (the loads' six components each).
std::vector<std::string> QuantityNames(const Model& model);

/// The kind of a parameter by its fit-file name ("drag", ...,
/// "current_direction_deg", "time_shift"); the reader has checked it.
FitParameterKind KindOf(const std::string& kind);

/// The unit of a parameter's value (SI, rad for angles).
std::string ParameterUnit(const FitParameter& p);

/// The FitParameter of a parameter config: name, kind, group, direction,
/// row, col, start, bounds (with the natural bounds the case would otherwise
/// reject: a damping diagonal >= 0, tau_max and an A_inf scale >=
/// 1e-3 |start|), prior and scale. Its records are left empty (they are
/// names in the config, indices here).
FitParameter MakeFitParameter(const FitParameterConfig& pc);

/// What is wrong with a parameter on a model: the key (".group", ".kind",
/// ".upper") after the parameter's key path, and the message.
struct ParameterProblem {
  std::string key;
  std::string what;
};

/// Checks that the parameter acts on something in `model`: its group exists
/// (drag, added_mass), added_mass is not used with the potential method,
/// tau_max and added_mass_scale have the potential method, and tau_max (its
/// upper bound, or its start without one) stays inside the kernel.
/// `record`: the record whose case it is, named in the messages ("" for a
/// case of its own). `kind`: the kind as written in the file.
std::optional<ParameterProblem> CheckParameterOnModel(
    const FitParameter& p, const std::string& kind, const Model& model,
    const std::string& record);

}  // namespace app_internal
}  // namespace hydrofit

#endif  // HYDROFIT_APP_FIT_SETUP_H_
