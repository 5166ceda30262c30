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

inline std::string MethodName(Method m) {
  return m == Method::kPotential ? "potential" : "morison";
}
inline bool ParseMethod(const std::string& name, Method* m) {
  if (name == "morison") {
    *m = Method::kMorison;
  } else if (name == "potential") {
    *m = Method::kPotential;
  } else {
    return false;
  }
  return true;
}

inline std::string RadiationFormulationName(RadiationFormulation r) {
  return r == RadiationFormulation::kBodyFrame ? "body_frame"
                                                 : "small_rotations";
}
inline bool ParseRadiationFormulation(const std::string& name,
                                      RadiationFormulation* r) {
  if (name == "small_rotations") {
    *r = RadiationFormulation::kSmallRotations;
  } else if (name == "body_frame") {
    *r = RadiationFormulation::kBodyFrame;
  } else {
    return false;
  }
  return true;
}

inline std::string RadiationMemoryName(RadiationMemory r) {
  return r == RadiationMemory::kStateSpace ? "state_space" : "convolution";
}
inline bool ParseRadiationMemory(const std::string& name, RadiationMemory* r) {
  if (name == "convolution") {
    *r = RadiationMemory::kConvolution;
  } else if (name == "state_space") {
    *r = RadiationMemory::kStateSpace;
  } else {
    return false;
  }
  return true;
}

inline std::string DiffractionPositionName(DiffractionPosition d) {
  return d == DiffractionPosition::kMean ? "mean" : "instantaneous";
}
inline bool ParseDiffractionPosition(const std::string& name,
                                     DiffractionPosition* d) {
  if (name == "instantaneous") {
    *d = DiffractionPosition::kInstantaneous;
  } else if (name == "mean") {
    *d = DiffractionPosition::kMean;
  } else {
    return false;
  }
  return true;
}

inline std::string ExcitationSourceName(ExcitationSource e) {
  switch (e) {
    case ExcitationSource::kScattering:
      return "scattering";
    case ExcitationSource::kTotalMinusFk:
      return "total_minus_fk";
    case ExcitationSource::kTotal:
      return "total";
    case ExcitationSource::kAuto:
      break;
  }
  return "auto";
}
inline bool ParseExcitationSource(const std::string& name,
                                  ExcitationSource* e) {
  if (name == "auto") {
    *e = ExcitationSource::kAuto;
  } else if (name == "scattering") {
    *e = ExcitationSource::kScattering;
  } else if (name == "total_minus_fk") {
    *e = ExcitationSource::kTotalMinusFk;
  } else if (name == "total") {
    *e = ExcitationSource::kTotal;
  } else {
    return false;
  }
  return true;
}

// conventions.hydrostatics and conventions.member_axes (ConventionsConfig)
inline std::string HydrostaticsConventionName(bool still_water) {
  return still_water ? "still_water" : "free_surface";
}
inline bool ParseHydrostaticsConvention(const std::string& name,
                                        bool* still_water) {
  if (name != "still_water" && name != "free_surface") return false;
  *still_water = name == "still_water";
  return true;
}
inline std::string MemberAxesName(bool undisplaced) {
  return undisplaced ? "undisplaced" : "displaced";
}
inline bool ParseMemberAxes(const std::string& name, bool* undisplaced) {
  if (name != "undisplaced" && name != "displaced") return false;
  *undisplaced = name == "undisplaced";
  return true;
}

inline std::string HydrostaticsSourceName(HydrostaticsSource h) {
  return h == HydrostaticsSource::kDatabase ? "database" : "members";
}
inline bool ParseHydrostaticsSource(const std::string& name,
                                    HydrostaticsSource* h) {
  if (name == "members") {
    *h = HydrostaticsSource::kMembers;
  } else if (name == "database") {
    *h = HydrostaticsSource::kDatabase;
  } else {
    return false;
  }
  return true;
}

inline std::string FrequencyColumnName(bool is_period) {
  return is_period ? "period" : "omega";
}
inline bool ParseFrequencyColumn(const std::string& name, bool* is_period) {
  if (name == "period") {
    *is_period = true;
  } else if (name == "omega") {
    *is_period = false;
  } else {
    return false;
  }
  return true;
}

inline std::string DatabaseFormatText(DatabaseFormat f) {
  return DatabaseFormatName(f);
}

inline std::string AddedMassInfiniteName(bool database) {
  return database ? "database" : "ogilvie";
}
inline bool ParseAddedMassInfinite(const std::string& name, bool* database) {
  if (name == "ogilvie") {
    *database = false;
  } else if (name == "database") {
    *database = true;
  } else {
    return false;
  }
  return true;
}

}  // namespace io_internal
}  // namespace hydrofit

#endif  // HYDROFIT_IO_CASE_FORMAT_H_
