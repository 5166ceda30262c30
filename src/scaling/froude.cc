// Froude scaling of cases and records (include/hydrofit/froude.h,
// docs/scaling.md).
//
// ScaleCase goes through CaseConfig field by field, in the order of
// case_config.h; every field is either scaled with its dimension or kept on
// purpose (the comment says why). tests/froude_test.cc checks every number of
// the written YAML against a table of dimensions, so a field added to the
// writer but forgotten here fails that test.

#include "hydrofit/froude.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "hydrofit/case_io.h"
#include "hydrofit/errors.h"
#include "hydrofit/output.h"

namespace hydrofit {
namespace {

namespace fs = std::filesystem;
using namespace froude;  // NOLINT: the dimension constants

// The shortest decimal that reads back as x.
std::string Shortest(double x) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, result.ptr);
}

std::string Describe(const FroudeScale& s) {
  return std::string(s.direction == ScaleDirection::kToFull ? "full"
                                                            : "model") +
         " scale (lambda " + Shortest(s.factor) + ", water density " +
         Shortest(s.rho_from()) + " -> " + Shortest(s.rho_to()) + " kg/m^3)";
}

// The dimension of row i (force or moment) and of column j (displacement:
// length or angle) of the 6x6 matrices on (surge, sway, heave, roll, pitch,
// yaw).
Dimension Load(int i) { return i < 3 ? kForce : kMoment; }
Dimension Displacement(int j) { return j < 3 ? kLength : kAngle; }
Dimension Rate(int j) { return j < 3 ? kVelocity : kAngularVelocity; }
// m/s^2 or rad/s^2 (the latter is not among froude.h's named dimensions).
Dimension Acceleration(int j) {
  return j < 3 ? kAcceleration : Dimension{0, 0, -2};
}

Dimension Over(const Dimension& a, const Dimension& b) {
  return {a.mass - b.mass, a.length - b.length, a.time - b.time};
}
Dimension Squared(const Dimension& a) {
  return {2 * a.mass, 2 * a.length, 2 * a.time};
}

}  // namespace

void CheckFroudeScale(const FroudeScale& s) {
  auto check = [](const char* option, double x, const char* what) {
    if (!(x > 0.0) || !std::isfinite(x)) {
      throw InputError(std::string(option) + ": got " + Shortest(x) +
                       ", expected " + what);
    }
  };
  check("--factor", s.factor,
        "the scale factor lambda = L_full / L_model, a finite number > 0 "
        "(50 for a 1:50 model)");
  check("--rho-model", s.rho_model,
        "the model-scale water density, a finite number > 0 [kg/m^3]");
  check("--rho-full", s.rho_full,
        "the full-scale water density, a finite number > 0 [kg/m^3]");
}

double FroudeFactor(const Dimension& d, const FroudeScale& s) {
  const double exponent = 3.0 * d.mass + d.length + 0.5 * d.time;
  double f = std::pow(s.factor, exponent) *
             std::pow(s.rho_full / s.rho_model, d.mass);
  return s.direction == ScaleDirection::kToFull ? f : 1.0 / f;
}

CaseConfig ScaleCase(const CaseConfig& in, const FroudeScale& s) {
  CheckFroudeScale(s);
  auto k = [&](const Dimension& d) { return FroudeFactor(d, s); };
  const double length = k(kLength), time = k(kTime);
  CaseConfig c = in;  // names, method, flags, counts, coefficients kept
  if (in.motion.Any()) {
    throw InputError(
        in.source_file + ": motion: a prescribed motion is a record (" +
        in.motion.record + "); expected a case without one: scale the record "
        "with hydrofit scale RECORD and the case without its motion section, "
        "then add the section back naming the scaled record");
  }
  if (in.waves.type == WaveType::kMeasured) {
    // the sea is a record file: its times and elevations must be scaled with
    // it, which a case cannot do for a file it only names
    throw InputError(
        in.source_file + ": waves.type: measured waves are a record (" +
        in.waves.record + "); expected a case whose sea is given by "
        "parameters: scale the record with hydrofit scale RECORD and the case "
        "with its waves set to another type, then set waves back to measured "
        "(record, probe, window and omega_max scaled by hand)");
  }

  // environment
  const double rho = in.environment.water_density;
  if (std::abs(rho - s.rho_from()) > 1e-9 * s.rho_from()) {
    throw InputError(
        in.source_file + ": environment.water_density: the case's water "
        "density is " + Shortest(rho) + " kg/m^3 but it is to be scaled from " +
        (s.direction == ScaleDirection::kToFull ? "model scale with "
                                                  "--rho-model "
                                                : "full scale with "
                                                  "--rho-full ") +
        Shortest(s.rho_from()) + "; expected them equal (pass " +
        (s.direction == ScaleDirection::kToFull ? "--rho-model " : "--rho-full ") +
        Shortest(rho) + ", or set water_density in the case)");
  }
  c.environment.water_depth *= length;
  c.environment.water_density = s.rho_to();
  c.environment.gravity *= k(kAcceleration);  // exactly 1: g is kept

  // platform: name kept
  c.platform.mass *= k(kMass);
  c.platform.cog *= length;
  if (c.platform.radii_of_gyration) *c.platform.radii_of_gyration *= length;
  if (c.platform.inertia) *c.platform.inertia *= k(kInertia);

  // members: name, group, section, up (a direction), cd, ca, end_ca,
  // end_cd (coefficients), end_loads, elements (a count) and line kept.
  for (MemberConfig& m : c.members) {
    m.end_a *= length;
    m.end_b *= length;
    m.diameter *= length;
    m.width *= length;
    m.height *= length;
    // The element count ceil(length / element_length - 1e-9) is unchanged.
    m.element_length *= length;
  }

  // tendons: name, pretension_auto, line kept
  for (TendonConfig& t : c.tendons) {
    t.fairlead *= length;
    t.anchor *= length;
    t.pretension *= k(kForce);  // 0 under auto; auto recomputes it
    if (t.stiffness) *t.stiffness *= k(kLinearStiffness);  // EA / L
    if (t.ea) *t.ea *= k(kForce);                          // EA is a force
  }

  // waves: type, heading, stretching, phases, spectrum, gamma, n_components
  // and seed kept, so an irregular sea draws the same phases and its
  // components fall at the scaled frequencies.
  WavesConfig& w = c.waves;
  w.height *= length;
  w.period *= time;
  for (WaveComponentConfig& wc : w.components) {
    wc.height *= length;
    wc.period *= time;
  }
  w.hs *= length;
  w.tp *= time;
  w.omega_min *= k(kFrequency);  // 0 (default 0.5 omega_p) stays 0
  w.omega_max *= k(kFrequency);

  // current: direction, profile and exponent kept
  c.current.speed *= k(kVelocity);

  // restoring: entry (i, j) maps a displacement (or velocity) j to a force
  // or moment i.
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      c.restoring.stiffness(i, j) *= k(Over(Load(i), Displacement(j)));
      c.restoring.linear_damping(i, j) *= k(Over(Load(i), Rate(j)));
      c.restoring.quadratic_damping(i, j) *=
          k(Over(Load(i), Squared(Rate(j))));
    }
    c.restoring.constant_force(i) *= k(Load(i));
  }

  // potential: the database path is kept here (its periods are scaled by
  // WriteScaledDatabase, which RunScale calls); frequency_is_period,
  // taper_fraction, cutoff_factor, radiation, memory, state_space_tolerance,
  // excitation, the A_inf choice, added_mass_scale and line are
  // dimensionless or flags. A constant block
  // has no database: ulen, tau_max and kernel_extent keep their defaults
  // (the reader refuses them beside it, the writer leaves them out).
  PotentialConfig& p = c.potential;
  p.reference_point *= length;
  if (!p.constant) {
    p.ulen *= length;
    p.tau_max *= time;
    p.kernel_extent *= time;  // 0 (default 2 tau_max) stays 0
  } else {
    // constant: heading, phases and the excitation kind kept; entry (i, j)
    // of A maps acceleration j to load i, of B velocity j to load i; the
    // excitation is a load per metre of wave amplitude (N/m ~ rho lambda^2,
    // N m/m ~ rho lambda^3)
    ConstantCoefficientsConfig& cc = *p.constant;
    cc.frequency *= k(kFrequency);  // 0 (period given) stays 0
    cc.period *= time;              // 0 (frequency given) stays 0
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        cc.added_mass(i, j) *= k(Over(Load(i), Acceleration(j)));
        cc.damping(i, j) *= k(Over(Load(i), Rate(j)));
      }
      cc.excitation_magnitude(i) *= k(Over(Load(i), kLength));
    }
  }

  // simulation: max_angle kept
  SimulationConfig& sim = c.simulation;
  sim.duration *= time;
  sim.time_step *= time;
  sim.output_step *= time;  // 0 (every step) stays 0
  sim.ramp_time *= time;
  for (int i = 0; i < 6; ++i) {
    sim.initial_displacement(i) *= k(Displacement(i));
    sim.initial_velocity(i) *= k(Rate(i));
  }
  for (Eigen::Vector2d& probe : sim.probes) probe *= length;
  sim.max_translation *= length;  // 0 (the water depth) stays 0
  return c;
}

std::string WriteScaledDatabase(const PotentialConfig& potential,
                                const std::string& out_base,
                                const FroudeScale& s) {
  CheckFroudeScale(s);
  // A period scales as time, an angular frequency as 1 / time.
  const double first_column = potential.frequency_is_period
                                  ? FroudeFactor(kTime, s)
                                  : FroudeFactor(kFrequency, s);
  int written = 0;
  for (const char* ext : {".1", ".3", ".3sc", ".hst"}) {
    const std::string from = potential.database + ext;
    std::ifstream in(from, std::ios::binary);
    if (!in) continue;  // optional files; BuildModel reports missing ones
    std::ostringstream text;
    std::string line;
    int number = 0;
    bool first = true;  // the first non-blank line may be a header
    while (std::getline(in, line)) {
      ++number;
      if (std::string(ext) == ".hst") {
        text << line << '\n';  // nondimensional, no frequency
        continue;
      }
      const size_t begin = line.find_first_not_of(" \t\r");
      if (begin == std::string::npos) {
        text << line << '\n';
        continue;
      }
      const size_t end = std::min(line.find_first_of(" \t\r", begin),
                                  line.size());
      double x = 0.0;
      const auto r =
          std::from_chars(line.data() + begin, line.data() + end, x);
      const bool number_first =
          r.ec == std::errc() && r.ptr == line.data() + end;
      if (first && !number_first) {
        // a header line ("WAMIT Numeric Output -- ..."), as ReadWamit
        // takes it: copied as it is
        first = false;
        text << line << '\n';
        continue;
      }
      first = false;
      if (!number_first) {
        throw InputError(from + ":" + std::to_string(number) +
                         ": column 1: not a number; got '" +
                         line.substr(begin, end - begin) +
                         "', expected the period or frequency of a WAMIT row");
      }
      // The limit rows (PER = -1 and 0, or omega 0 and -1) are kept.
      const std::string value =
          x > 0.0 ? Shortest(x * first_column) : line.substr(begin, end - begin);
      text << line.substr(0, begin) << value << line.substr(end) << '\n';
    }
    WriteFileAtomically(out_base + ext, text.str());
    ++written;
  }
  if (written == 0) {
    throw InputError("potential.database: no file " + potential.database +
                     ".1 (nor .3, .3sc, .hst) to scale; expected the base "
                     "path of a WAMIT-format database");
  }
  return out_base;
}

RecordTable ScaleRecord(const RecordTable& record, const FroudeScale& s) {
  CheckFroudeScale(s);
  RecordTable out = record;
  for (size_t i = 0; i < record.names.size(); ++i) {
    const RecordUnit* u = FindRecordUnit(record.units[i]);
    if (u == nullptr || !u->dimension_known) {
      throw InputError(
          record.source + ": column " + std::to_string(i + 1) + " '" +
          record.names[i] + "': " +
          (u == nullptr ? "unknown unit '" + record.units[i] + "'"
                        : std::string("no unit, so its dimension is unknown")) +
          "; expected a unit in the header (e.g. [m], [kN], [deg], or [-] for "
          "a dimensionless column) to scale it by");
    }
    const double f = FroudeFactor(
        Dimension{static_cast<double>(u->mass), static_cast<double>(u->length),
                  static_cast<double>(u->time)},
        s);
    for (double& x : out.columns[i]) x *= f;
  }
  return out;
}

void WriteRecordCsv(const RecordTable& record, const std::string& path,
                    const std::vector<std::string>& comment) {
  AtomicFile file(path);
  std::ostream& o = file.stream();
  for (const std::string& line : comment) o << "# " << line << '\n';
  for (size_t i = 0; i < record.names.size(); ++i) {
    o << (i ? "," : "") << record.names[i];
    if (!record.units[i].empty()) o << " [" << record.units[i] << "]";
  }
  o << '\n';
  const size_t rows = record.columns.empty() ? 0 : record.columns[0].size();
  for (size_t r = 0; r < rows; ++r) {
    for (size_t i = 0; i < record.columns.size(); ++i) {
      o << (i ? "," : "") << Shortest(record.columns[i][r] / record.si_factor[i]);
    }
    o << '\n';
  }
  file.Commit();
}

ScaleResult RunScale(const std::string& input, const std::string& output,
                     const FroudeScale& s,
                     const std::vector<KeyOverride>& overrides) {
  CheckFroudeScale(s);
  ScaleResult result;
  result.output = output;
  result.length_factor = FroudeFactor(kLength, s);
  const fs::path out_path(output);
  if (out_path.has_parent_path()) {
    MakeDirectories(out_path.parent_path().string());
  }
  const std::string ext = fs::path(input).extension().string();
  const std::string note = "Froude-scaled to " + Describe(s) + " from " + input +
                           " by hydrofit scale";
  if (ext == ".yaml" || ext == ".yml") {
    result.kind = "case";
    const CaseConfig in = ReadCase(input, overrides);
    CaseConfig scaled = ScaleCase(in, s);
    if (in.method == Method::kPotential && !in.potential.constant) {
      // The scaled database beside the output, named after it; the case
      // names it relative to its own directory.
      const fs::path base = out_path.parent_path() /
                            (out_path.stem().string() + ".bem");
      if (in.potential.EffectiveDatabaseFormat() == DatabaseFormat::kWamit) {
        result.database = WriteScaledDatabase(in.potential, base.string(), s);
      } else {
        // another format: written as WAMIT's nondimensional files first
        // (at the case's rho and g, ULEN 1), and those scaled as WAMIT's
        // are; the scaled case then names a WAMIT database
        WamitOptions o;
        o.rho = in.environment.water_density;
        o.g = in.environment.gravity;
        o.require_excitation = false;
        o.require_hydrostatics = false;
        const HydroDatabase db = ReadHydroDatabase(
            in.potential.database, in.potential.database_format, o);
        const std::string unscaled = base.string() + ".unscaled";
        WriteWamitDatabase(db, unscaled, 1.0);
        PotentialConfig as_wamit = in.potential;
        as_wamit.database = unscaled;
        as_wamit.database_format = DatabaseFormat::kWamit;
        as_wamit.frequency_is_period = true;
        as_wamit.ulen = 1.0;
        try {
          result.database = WriteScaledDatabase(as_wamit, base.string(), s);
        } catch (...) {
          for (const char* ext : {".1", ".3", ".3fk", ".3sc", ".hst"}) {
            std::remove((unscaled + ext).c_str());
          }
          throw;
        }
        for (const char* ext : {".1", ".3", ".3fk", ".3sc", ".hst"}) {
          std::remove((unscaled + ext).c_str());
        }
        scaled.potential.database_format = DatabaseFormat::kWamit;
        scaled.potential.frequency_is_period = true;
        result.notes.push_back(
            "the " + std::string(DatabaseFormatName(
                         in.potential.EffectiveDatabaseFormat())) +
            " database " + in.potential.database +
            " was written as WAMIT-format files (nondimensional, ULEN " +
            Shortest(scaled.potential.ulen) + " m at the new scale)");
      }
      scaled.potential.database = base.filename().string();
    }
    // read back before it is written: a value the factor takes past the
    // range of a double (inf) is an error naming its key, not a case that
    // cannot be read
    const std::string yaml = WriteCaseYaml(scaled);
    ParseCase(yaml, output + " (the scaled case, before writing)");
    WriteFileAtomically(output, "# " + note + "\n" + yaml);
  } else {
    if (!overrides.empty()) {
      throw InputError("--set " + overrides.front().text + ": " + input +
                       " is a record, not a case; expected --set only with a "
                       "case input (.yaml, .yml)");
    }
    result.kind = "record";
    const RecordTable in = ReadRecord(input);
    const RecordTable scaled = ScaleRecord(in, s);
    for (size_t c = 0; c < scaled.columns.size(); ++c) {
      for (size_t i = 0; i < scaled.columns[c].size(); ++i) {
        if (!std::isfinite(scaled.columns[c][i])) {
          throw InputError(
              input + ": column '" + scaled.names[c] + "', row " +
              std::to_string(i + 1) + ": scaled by the factor it is no "
              "longer a finite number; expected values the factor keeps "
              "within the range of a double");
        }
      }
    }
    WriteRecordCsv(scaled, output,
                   {note, std::string("values in the units of the header; ") +
                              "time [s] scaled by lambda^(1/2)"});
  }
  return result;
}

}  // namespace hydrofit
