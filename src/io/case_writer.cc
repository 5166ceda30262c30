// Writing a case back as YAML with every default filled in.
//
// Numbers are written in the shortest form that reads back to the same
// double; angles are written in degrees, chosen so that the reader's
// conversion gives back the stored radians bit for bit. The output is the
// reader's input format, so ParseCase(WriteCaseYaml(c)) reproduces c (all but
// the `line` fields, which point into the file a case was read from).

#include <algorithm>
#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>

#include "hydrofit/case_config.h"
#include "hydrofit/case_io.h"
#include "hydrofit/waves.h"
#include "io/case_format.h"

namespace hydrofit {
namespace {

using io_internal::DegreesToRadians;
using io_internal::kPi;

// The shortest decimal that reads back as x.
std::string Number(double x) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, result.ptr);
}

bool ReadsBackTo(double deg, double rad) {
  return DegreesToRadians(deg) == rad;
}

// A value in degrees that the reader converts back to exactly `rad`: the
// shortest decimal if one does, else the nearest double that does.
double Degrees(double rad) {
  if (!std::isfinite(rad) || rad == 0.0) return rad * 180.0 / kPi;
  const double estimate = rad * 180.0 / kPi;
  char buf[64];
  for (int digits = 1; digits <= 17; ++digits) {
    const auto r = std::to_chars(buf, buf + sizeof(buf), estimate,
                                 std::chars_format::general, digits);
    double d = 0.0;
    std::from_chars(buf, r.ptr, d);
    if (ReadsBackTo(d, rad)) return d;
  }
  double up = estimate, down = estimate;
  for (int i = 0; i < 16; ++i) {
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    if (ReadsBackTo(up, rad)) return up;
    if (ReadsBackTo(down, rad)) return down;
  }
  return estimate;  // not the image of any input; the nearest value
}

std::string Angle(double rad) { return Number(Degrees(rad)); }

template <typename Vector>
void FlowNumbers(YAML::Emitter& out, const Vector& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < static_cast<int>(v.size()); ++i) out << Number(v(i));
  out << YAML::EndSeq;
}

template <typename Matrix>
void MatrixRows(YAML::Emitter& out, const Matrix& m, bool flow) {
  if (flow) out << YAML::Flow;
  out << YAML::BeginSeq;
  for (int i = 0; i < m.rows(); ++i) {
    FlowNumbers(out, m.row(i).transpose().eval());
  }
  out << YAML::EndSeq;
}

void PairOrNumber(YAML::Emitter& out, const std::array<double, 2>& c) {
  if (c[0] == c[1] && std::signbit(c[0]) == std::signbit(c[1])) {
    out << Number(c[0]);
  } else {
    out << YAML::Flow << YAML::BeginSeq << Number(c[0]) << Number(c[1])
        << YAML::EndSeq;
  }
}

const char* Bool(bool b) { return b ? "true" : "false"; }

void WriteMember(YAML::Emitter& out, const MemberConfig& m) {
  const bool rectangular = m.section == SectionType::kRectangular;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << m.name;
  out << YAML::Key << "group" << YAML::Value << m.group;
  out << YAML::Key << "end_a" << YAML::Value;
  FlowNumbers(out, m.end_a);
  out << YAML::Key << "end_b" << YAML::Value;
  FlowNumbers(out, m.end_b);
  out << YAML::Key << "section" << YAML::Value
      << io_internal::SectionTypeName(m.section);
  if (rectangular) {
    out << YAML::Key << "width" << YAML::Value << Number(m.width);
    out << YAML::Key << "height" << YAML::Value << Number(m.height);
    if (m.up) {
      out << YAML::Key << "up" << YAML::Value;
      FlowNumbers(out, *m.up);
    }
  } else {
    out << YAML::Key << "diameter" << YAML::Value << Number(m.diameter);
  }
  out << YAML::Key << "cd" << YAML::Value;
  PairOrNumber(out, m.cd);
  out << YAML::Key << "ca" << YAML::Value;
  PairOrNumber(out, m.ca);
  out << YAML::Key << "end_ca" << YAML::Value << Number(m.end_ca);
  out << YAML::Key << "end_cd" << YAML::Value << Number(m.end_cd);
  out << YAML::Key << "end_loads" << YAML::Value;
  if (m.end_loads[0] == m.end_loads[1]) {
    out << Bool(m.end_loads[0]);
  } else {
    out << YAML::Flow << YAML::BeginSeq << Bool(m.end_loads[0])
        << Bool(m.end_loads[1]) << YAML::EndSeq;
  }
  if (m.mac_camy_fuchs) {
    out << YAML::Key << "mac_camy_fuchs" << YAML::Value << Bool(true);
  }
  // The reader takes one of the two; elements wins when set.
  if (m.elements > 0) {
    out << YAML::Key << "elements" << YAML::Value << std::to_string(m.elements);
  } else {
    out << YAML::Key << "element_length" << YAML::Value
        << Number(m.element_length);
  }
  out << YAML::EndMap;
}

void WriteTendon(YAML::Emitter& out, const TendonConfig& t) {
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << t.name;
  out << YAML::Key << "fairlead" << YAML::Value;
  FlowNumbers(out, t.fairlead);
  out << YAML::Key << "anchor" << YAML::Value;
  FlowNumbers(out, t.anchor);
  out << YAML::Key << "pretension" << YAML::Value
      << (t.pretension_auto ? std::string("auto") : Number(t.pretension));
  if (t.stiffness) {
    out << YAML::Key << "stiffness" << YAML::Value << Number(*t.stiffness);
  } else if (t.ea) {
    out << YAML::Key << "ea" << YAML::Value << Number(*t.ea);
  }
  out << YAML::EndMap;
}

// The keys of a channel map that differ from the identity (signal.h).
void WriteChannelMap(YAML::Emitter& out, const signal::ChannelMap& map) {
  if (map.scale != 1.0) out << YAML::Key << "scale" << YAML::Value << Number(map.scale);
  if (map.offset_calm) {
    out << YAML::Key << "offset" << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::Key << "calm" << YAML::Value << YAML::BeginSeq
        << Number(map.offset_calm->first) << Number(map.offset_calm->second)
        << YAML::EndSeq << YAML::EndMap;
  } else if (map.offset != 0.0) {
    out << YAML::Key << "offset" << YAML::Value << Number(map.offset);
  }
  if (map.lowpass_hz) {
    out << YAML::Key << "lowpass_hz" << YAML::Value << Number(*map.lowpass_hz);
  }
}

void WriteWaves(YAML::Emitter& out, const WavesConfig& w) {
  out << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << WaveTypeName(w.type);
  out << YAML::Key << "heading_deg" << YAML::Value << Angle(w.heading_rad);
  out << YAML::Key << "stretching" << YAML::Value
      << StretchingName(w.stretching);
  switch (w.type) {
    case WaveType::kNone:
      break;
    case WaveType::kRegular:
      out << YAML::Key << "height" << YAML::Value << Number(w.height);
      out << YAML::Key << "period" << YAML::Value << Number(w.period);
      out << YAML::Key << "phase_deg" << YAML::Value << Angle(w.phase_rad);
      break;
    case WaveType::kBichromatic:
    case WaveType::kComponents:
      out << YAML::Key << "components" << YAML::Value << YAML::BeginSeq;
      for (const WaveComponentConfig& c : w.components) {
        out << YAML::Flow << YAML::BeginMap;
        out << YAML::Key << "height" << YAML::Value << Number(c.height);
        out << YAML::Key << "period" << YAML::Value << Number(c.period);
        out << YAML::Key << "phase_deg" << YAML::Value << Angle(c.phase_rad);
        if (c.heading_rad) {
          out << YAML::Key << "heading_deg" << YAML::Value
              << Angle(*c.heading_rad);
        }
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
      break;
    case WaveType::kIrregular:
      out << YAML::Key << "spectrum" << YAML::Value << SpectrumName(w.spectrum);
      out << YAML::Key << "hs" << YAML::Value << Number(w.hs);
      if (w.spectrum != SpectrumType::kPiersonMoskowitz) {
        out << YAML::Key << "tp" << YAML::Value << Number(w.tp);
      }
      if (w.spectrum == SpectrumType::kJonswap) {
        out << YAML::Key << "gamma" << YAML::Value << Number(w.gamma);
      }
      out << YAML::Key << "n_components" << YAML::Value
          << std::to_string(w.n_components);
      out << YAML::Key << "omega_min" << YAML::Value << Number(w.omega_min);
      out << YAML::Key << "omega_max" << YAML::Value << Number(w.omega_max);
      out << YAML::Key << "seed" << YAML::Value << std::to_string(w.seed);
      break;
    case WaveType::kMeasured:
      out << YAML::Key << "record" << YAML::Value << w.record;
      out << YAML::Key << "column" << YAML::Value << w.column;
      out << YAML::Key << "time_column" << YAML::Value << w.time_column;
      out << YAML::Key << "probe" << YAML::Value << YAML::Flow
          << YAML::BeginSeq << Number(w.probe.x()) << Number(w.probe.y())
          << YAML::EndSeq;
      if (w.window) {
        out << YAML::Key << "window" << YAML::Value << YAML::Flow
            << YAML::BeginSeq << Number((*w.window)[0])
            << Number((*w.window)[1]) << YAML::EndSeq;
      }
      out << YAML::Key << "taper_fraction" << YAML::Value
          << Number(w.taper_fraction);
      out << YAML::Key << "omega_max" << YAML::Value << Number(w.omega_max);
      if (!w.check_column.empty()) {
        out << YAML::Key << "check_column" << YAML::Value << w.check_column;
        out << YAML::Key << "check_probe" << YAML::Value << YAML::Flow
            << YAML::BeginSeq << Number(w.check_probe.x())
            << Number(w.check_probe.y()) << YAML::EndSeq;
      }
      WriteChannelMap(out, w.map);
      break;
  }
  out << YAML::EndMap;
}

void WriteDofs(YAML::Emitter& out, const Vector6d& x) {
  out << YAML::BeginMap;
  out << YAML::Key << "surge" << YAML::Value << Number(x(0));
  out << YAML::Key << "sway" << YAML::Value << Number(x(1));
  out << YAML::Key << "heave" << YAML::Value << Number(x(2));
  out << YAML::Key << "roll_deg" << YAML::Value << Angle(x(3));
  out << YAML::Key << "pitch_deg" << YAML::Value << Angle(x(4));
  out << YAML::Key << "yaw_deg" << YAML::Value << Angle(x(5));
  out << YAML::EndMap;
}

// The potential section of a case with constant coefficients: only the keys
// that apply to them (the reader refuses the database's).
void WriteConstantPotential(YAML::Emitter& out, const PotentialConfig& pc) {
  static const char* kDofs[6] = {"surge", "sway", "heave",
                                 "roll",  "pitch", "yaw"};
  const ConstantCoefficientsConfig& cc = *pc.constant;
  out << YAML::Key << "potential" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "constant" << YAML::Value << YAML::BeginMap;
  if (cc.frequency > 0.0) {
    out << YAML::Key << "frequency" << YAML::Value << Number(cc.frequency);
  } else {
    out << YAML::Key << "period" << YAML::Value << Number(cc.period);
  }
  if (cc.heading_rad) {
    out << YAML::Key << "heading_deg" << YAML::Value << Angle(*cc.heading_rad);
  }
  out << YAML::Key << "added_mass" << YAML::Value;
  MatrixRows(out, cc.added_mass, false);
  out << YAML::Key << "damping" << YAML::Value;
  MatrixRows(out, cc.damping, false);
  if (cc.excitation_given) {
    out << YAML::Key << "excitation" << YAML::Value << YAML::BeginMap;
    for (int i = 0; i < 6; ++i) {
      out << YAML::Key << kDofs[i] << YAML::Value << YAML::Flow
          << YAML::BeginMap << YAML::Key << "magnitude" << YAML::Value
          << Number(cc.excitation_magnitude(i)) << YAML::Key << "phase_deg"
          << YAML::Value << Angle(cc.excitation_phase_rad(i))
          << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::Key << "excitation_kind" << YAML::Value
      << ConstantExcitationKindName(cc.excitation_kind);
  out << YAML::EndMap;
  out << YAML::Key << "reference_point" << YAML::Value;
  FlowNumbers(out, pc.reference_point);
  out << YAML::Key << "radiation" << YAML::Value
      << io_internal::RadiationFormulationName(pc.radiation);
  if (pc.diffraction_position != PotentialConfig().diffraction_position) {
    out << YAML::Key << "diffraction_position" << YAML::Value
        << io_internal::DiffractionPositionName(pc.diffraction_position);
  }
  out << YAML::Key << "added_mass_scale" << YAML::Value;
  FlowNumbers(out, pc.added_mass_scale);
  out << YAML::EndMap;
}

}  // namespace

std::string WriteCaseYaml(const CaseConfig& c) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << c.name;
  out << YAML::Key << "method" << YAML::Value
      << io_internal::MethodName(c.method);

  out << YAML::Key << "environment" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "water_depth" << YAML::Value
      << Number(c.environment.water_depth);
  out << YAML::Key << "water_density" << YAML::Value
      << Number(c.environment.water_density);
  out << YAML::Key << "gravity" << YAML::Value << Number(c.environment.gravity);
  out << YAML::EndMap;

  const PlatformConfig& p = c.platform;
  out << YAML::Key << "platform" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << p.name;
  out << YAML::Key << "mass" << YAML::Value << Number(p.mass);
  out << YAML::Key << "cog" << YAML::Value;
  FlowNumbers(out, p.cog);
  if (p.radii_of_gyration) {
    out << YAML::Key << "radii_of_gyration" << YAML::Value;
    FlowNumbers(out, *p.radii_of_gyration);
  } else if (p.inertia) {
    out << YAML::Key << "inertia" << YAML::Value;
    MatrixRows(out, *p.inertia, /*flow=*/false);
  }
  {
    static const char* kDofs[6] = {"surge", "sway", "heave",
                                   "roll",  "pitch", "yaw"};
    const int n = static_cast<int>(
        std::count(p.restrained.begin(), p.restrained.end(), true));
    out << YAML::Key << "restrained" << YAML::Value;
    if (n == 0 || n == 6) {
      out << (n == 0 ? "none" : "all");
    } else {
      out << YAML::Flow << YAML::BeginSeq;
      for (int i = 0; i < 6; ++i) {
        if (p.restrained[i]) out << kDofs[i];
      }
      out << YAML::EndSeq;
    }
  }
  out << YAML::EndMap;

  out << YAML::Key << "members" << YAML::Value << YAML::BeginSeq;
  for (const MemberConfig& m : c.members) WriteMember(out, m);
  out << YAML::EndSeq;

  out << YAML::Key << "tendons" << YAML::Value;
  if (c.tendons.empty()) out << YAML::Flow;
  out << YAML::BeginSeq;
  for (const TendonConfig& t : c.tendons) WriteTendon(out, t);
  out << YAML::EndSeq;

  out << YAML::Key << "waves" << YAML::Value;
  WriteWaves(out, c.waves);

  const CurrentConfig& cur = c.current;
  out << YAML::Key << "current" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "speed" << YAML::Value << Number(cur.speed);
  out << YAML::Key << "direction_deg" << YAML::Value
      << Angle(cur.direction_rad);
  out << YAML::Key << "profile" << YAML::Value
      << io_internal::CurrentProfileName(cur.profile);
  if (cur.profile == CurrentProfile::kPowerLaw) {
    out << YAML::Key << "exponent" << YAML::Value << Number(cur.exponent);
  }
  out << YAML::EndMap;

  const RestoringConfig& r = c.restoring;
  out << YAML::Key << "restoring" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "stiffness_matrix" << YAML::Value;
  MatrixRows(out, r.stiffness, false);
  out << YAML::Key << "linear_damping" << YAML::Value;
  MatrixRows(out, r.linear_damping, false);
  out << YAML::Key << "quadratic_damping" << YAML::Value;
  MatrixRows(out, r.quadratic_damping, false);
  out << YAML::Key << "constant_force" << YAML::Value;
  FlowNumbers(out, r.constant_force);
  out << YAML::EndMap;

  if (c.method == Method::kPotential && c.potential.constant) {
    WriteConstantPotential(out, c.potential);
  } else if (c.method == Method::kPotential) {
    const PotentialConfig& pc = c.potential;
    out << YAML::Key << "potential" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "database" << YAML::Value << pc.database;
    if (pc.database_format != DatabaseFormat::kAuto) {
      out << YAML::Key << "database_format" << YAML::Value
          << DatabaseFormatName(pc.database_format);
    }
    out << YAML::Key << "reference_point" << YAML::Value;
    FlowNumbers(out, pc.reference_point);
    if (pc.EffectiveDatabaseFormat() == DatabaseFormat::kWamit) {
      out << YAML::Key << "frequency_column" << YAML::Value
          << io_internal::FrequencyColumnName(pc.frequency_is_period);
      out << YAML::Key << "ulen" << YAML::Value << Number(pc.ulen);
    }
    out << YAML::Key << "tau_max" << YAML::Value << Number(pc.tau_max);
    out << YAML::Key << "taper_fraction" << YAML::Value
        << Number(pc.taper_fraction);
    out << YAML::Key << "kernel_extent" << YAML::Value
        << Number(pc.kernel_extent);
    out << YAML::Key << "cutoff_factor" << YAML::Value
        << Number(pc.cutoff_factor);
    out << YAML::Key << "radiation" << YAML::Value
        << io_internal::RadiationFormulationName(pc.radiation);
    // the memory keys only when not the defaults (older cases read back
    // unchanged)
    if (pc.memory != PotentialConfig().memory) {
      out << YAML::Key << "memory" << YAML::Value
          << io_internal::RadiationMemoryName(pc.memory);
    }
    if (pc.state_space_tolerance != PotentialConfig().state_space_tolerance) {
      out << YAML::Key << "state_space_tolerance" << YAML::Value
          << Number(pc.state_space_tolerance);
    }
    out << YAML::Key << "excitation" << YAML::Value
        << io_internal::ExcitationSourceName(pc.excitation);
    if (pc.hydrostatics != PotentialConfig().hydrostatics) {
      out << YAML::Key << "hydrostatics" << YAML::Value
          << io_internal::HydrostaticsSourceName(pc.hydrostatics);
    }
    if (pc.diffraction_position != PotentialConfig().diffraction_position) {
      out << YAML::Key << "diffraction_position" << YAML::Value
          << io_internal::DiffractionPositionName(pc.diffraction_position);
    }
    out << YAML::Key << "added_mass_infinite" << YAML::Value
        << io_internal::AddedMassInfiniteName(
               pc.use_database_added_mass_infinite);
    out << YAML::Key << "added_mass_scale" << YAML::Value;
    FlowNumbers(out, pc.added_mass_scale);
    out << YAML::EndMap;
  }

  if (c.motion.Any()) {
    static const char* kDofs[6] = {"surge", "sway", "heave",
                                   "roll",  "pitch", "yaw"};
    out << YAML::Key << "motion" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "record" << YAML::Value << c.motion.record;
    out << YAML::Key << "time_column" << YAML::Value << c.motion.time_column;
    out << YAML::Key << "dofs" << YAML::Value << YAML::BeginMap;
    for (int i = 0; i < 6; ++i) {
      if (c.motion.dofs[i].empty()) continue;
      out << YAML::Key << kDofs[i] << YAML::Value;
      if (c.motion.velocities[i].empty() && c.motion.accelerations[i].empty() &&
          c.motion.maps[i].IsIdentity()) {
        out << c.motion.dofs[i];
        continue;
      }
      out << YAML::BeginMap;
      out << YAML::Key << "column" << YAML::Value << c.motion.dofs[i];
      if (!c.motion.velocities[i].empty()) {
        out << YAML::Key << "velocity" << YAML::Value << c.motion.velocities[i];
      }
      if (!c.motion.accelerations[i].empty()) {
        out << YAML::Key << "acceleration" << YAML::Value
            << c.motion.accelerations[i];
      }
      WriteChannelMap(out, c.motion.maps[i]);
      out << YAML::EndMap;
    }
    out << YAML::EndMap << YAML::EndMap;
  }

  // conventions: only when not hydrofit's (older cases read back unchanged)
  const ConventionsConfig& cv = c.conventions;
  if (cv.still_water_hydrostatics || cv.undisplaced_axes) {
    out << YAML::Key << "conventions" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "hydrostatics" << YAML::Value
        << io_internal::HydrostaticsConventionName(
               cv.still_water_hydrostatics);
    out << YAML::Key << "member_axes" << YAML::Value
        << io_internal::MemberAxesName(cv.undisplaced_axes);
    out << YAML::EndMap;
  }

  const SimulationConfig& s = c.simulation;
  out << YAML::Key << "simulation" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "duration" << YAML::Value << Number(s.duration);
  out << YAML::Key << "time_step" << YAML::Value << Number(s.time_step);
  out << YAML::Key << "output_step" << YAML::Value << Number(s.output_step);
  out << YAML::Key << "ramp_time" << YAML::Value << Number(s.ramp_time);
  out << YAML::Key << "initial_displacement" << YAML::Value;
  WriteDofs(out, s.initial_displacement);
  out << YAML::Key << "initial_velocity" << YAML::Value;
  WriteDofs(out, s.initial_velocity);
  out << YAML::Key << "probes" << YAML::Value;
  if (s.probes.empty()) out << YAML::Flow;
  out << YAML::BeginSeq;
  for (const Eigen::Vector2d& probe : s.probes) FlowNumbers(out, probe);
  out << YAML::EndSeq;
  if (s.max_translation > 0.0) {
    out << YAML::Key << "max_translation" << YAML::Value
        << Number(s.max_translation);
  }
  out << YAML::Key << "max_angle_deg" << YAML::Value << Angle(s.max_angle_rad);
  if (s.kinematics != KinematicsMethod::kAuto) {
    out << YAML::Key << "kinematics" << YAML::Value
        << KinematicsMethodName(s.kinematics);
  }
  if (s.kinematics_resolution != SimulationConfig().kinematics_resolution) {
    out << YAML::Key << "kinematics_resolution" << YAML::Value
        << Number(s.kinematics_resolution);
  }
  out << YAML::EndMap;

  out << YAML::EndMap;
  if (!out.good()) {
    throw std::logic_error("WriteCaseYaml: YAML emitter error: " +
                           out.GetLastError());
  }
  std::string source = c.source_file;
  for (char& ch : source) {
    if (ch == '\n' || ch == '\r') ch = ' ';
  }
  std::string text = "# hydrofit case" +
                     (source.empty() ? std::string() : " read from " + source) +
                     ", with every default filled in\n";
  text += out.c_str();
  text += "\n";
  return text;
}

}  // namespace hydrofit
