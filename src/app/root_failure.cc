#include "app/root_failure.h"

#include <stdexcept>
#include <string>

#include "hydrofit/errors.h"

namespace hydrofit {
namespace app_internal {

json::Json RootFailure(const std::exception& e) {
  json::Json j = {{"error", "other"}, {"message", e.what()}};
  if (dynamic_cast<const InputError*>(&e) != nullptr) {
    j["error"] = "input";
  } else if (const auto* d = dynamic_cast<const DivergenceError*>(&e)) {
    j["error"] = "divergence";
    j["time"] = json::Number(d->time());
  } else if (const auto* i = dynamic_cast<const InterruptedError*>(&e)) {
    j["error"] = "interrupted";
    j["signal"] = i->signal();
  }
  return j;
}

void ThrowRootFailure(const json::Json& outcome) {
  if (!outcome.is_object() || !outcome.contains("error")) return;
  const std::string kind = outcome["error"].is_string()
                               ? outcome["error"].get<std::string>()
                               : "other";
  const std::string message =
      "rank 0 stopped: " +
      outcome.value("message", std::string("(no message)"));
  if (kind == "input") throw InputError(message);
  if (kind == "divergence") {
    const json::Json& t = outcome.contains("time") ? outcome["time"]
                                                   : json::Json(0.0);
    throw DivergenceError(message, t.is_number() ? t.get<double>() : 0.0);
  }
  if (kind == "interrupted") {
    throw InterruptedError(message, outcome.value("signal", 0));
  }
  throw std::runtime_error(message);
}

}  // namespace app_internal
}  // namespace hydrofit
