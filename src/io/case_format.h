// Private to src/io: the pieces of the case file format that the reader and
// the writer must agree on exactly (enumerator names, the degree-radian
// conversion), so that WriteCaseYaml's output reads back bit for bit.

#ifndef HYDROFIT_IO_CASE_FORMAT_H_
#define HYDROFIT_IO_CASE_FORMAT_H_

#include <string>

#include "hydrofit/case_config.h"

namespace hydrofit {
namespace io_internal {

inline constexpr double kPi = 3.14159265358979323846;

// The one conversion the reader applies to every _deg key. Written as
// deg * pi / 180 (two roundings), the same expression as the default of
// SimulationConfig::max_angle_rad, so that default writes back as exactly 80.
inline double DegreesToRadians(double deg) { return deg * kPi / 180.0; }

inline std::string SectionTypeName(SectionType s) {
  return s == SectionType::kRectangular ? "rectangular" : "circular";
}
inline bool ParseSectionType(const std::string& name, SectionType* s) {
  if (name == "circular") {
    *s = SectionType::kCircular;
  } else if (name == "rectangular") {
    *s = SectionType::kRectangular;
  } else {
    return false;
  }
  return true;
}

inline std::string CurrentProfileName(CurrentProfile p) {
  return p == CurrentProfile::kPowerLaw ? "power_law" : "uniform";
}
inline bool ParseCurrentProfile(const std::string& name, CurrentProfile* p) {
  if (name == "uniform") {
    *p = CurrentProfile::kUniform;
  } else if (name == "power_law") {
    *p = CurrentProfile::kPowerLaw;
  } else {
    return false;
  }
  return true;
}

inline std::string MethodName(Method m) { return "morison"; }
inline bool ParseMethod(const std::string& name, Method* m) {
  if (name != "morison") return false;
  *m = Method::kMorison;
  return true;
}

}  // namespace io_internal
}  // namespace hydrofit

#endif  // HYDROFIT_IO_CASE_FORMAT_H_
