// Reading a fit file (`hydrofit fit FIT.yaml`).
//
// The YAML document is loaded into a small tree that remembers the line of
// every value and key, then read section by section into a FitConfig: the
// records first (the parameters name them), then the parameters and the
// solver. Every user mistake throws InputError in the house format of
// src/io/case_reader.cc,
//   <file>:<line>: <key.path>: <what is wrong>; got <value>, expected <...>
// with the same format rules (finite numbers, unquoted booleans, no empty
// values, unknown keys listed with the closest suggested), on the same
// line-tracked tree (src/io/yaml_tree.h).
//
// A sensitivity file (`hydrofit sensitivity CASE --params PARAMS.yaml`,
// sensitivity_config.h) is read here too, with the same tree, readers and
// messages: its parameters are a fit file's (ReadParameter) without the
// keys only a fit uses, plus a sweep; its statistics name the channels as a
// fit file's quantities.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "hydrofit/errors.h"
#include "io/text_util.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/sensitivity_config.h"
#include "io/case_format.h"
#include "io/yaml_read.h"
#include "io/yaml_tree.h"

namespace hydrofit {
namespace {

using io_internal::Child;
using io_internal::Index;
using io_internal::Join;
using io_internal::EditDistance;
using io_internal::Truncate;
using io_internal::ReadTextFile;

namespace fs = std::filesystem;
using io_internal::DegreesToRadians;

// ---------------------------------------------------------------------------
// The tree (src/io/yaml_tree.h).

using Value = io_internal::YamlNode;
using ValuePtr = io_internal::YamlNodePtr;
using Entry = io_internal::YamlEntry;
using Kind = Value::Kind;
using io_internal::Contains;
using io_internal::Describe;
using io_internal::DidYouMean;
using io_internal::Fail;
using io_internal::Inline;
using io_internal::Lower;
using io_internal::NumberStatus;
using io_internal::ParseNumber;
using io_internal::Bound;
using io_internal::Quantity;
using io_internal::ReadBool;
using io_internal::ReadInteger;
using io_internal::ReadList;
using io_internal::ReadNumber;
using io_internal::ReadString;
using io_internal::UnitSuffix;

const char kTopLevelKeys[] = "name, records, parameters, solver, design";

// `what`: "fit" (a fit file, a map of fit keys); `top_level_keys`: listed
// in the messages; `overrides`: the command line's --set, applied on top.
ValuePtr LoadDocument(const std::string& text, const std::string& file,
                      const std::string& what = "fit",
                      const std::string& top_level_keys = kTopLevelKeys,
                      const std::vector<KeyOverride>& overrides = {}) {
  const io_internal::YamlFileKind kind{
      what, top_level_keys,
      what == "fit" ? "a name such as 'records'" : "a name such as 'parameters'"};
  return io_internal::ApplyOverrides(
      io_internal::LoadYamlTree(text, file, kind), overrides, kind);
}


// ---------------------------------------------------------------------------
// Scalars.

// Numbers, integers, booleans, strings and lists: src/io/yaml_read.h.

// One of `names`; `what` names the choice in messages ("residual").
std::string ReadChoice(const Value& v, const std::string& path,
                       const std::string& what,
                       const std::vector<std::string>& names) {
  if (v.kind != Kind::kScalar) {
    Fail(v, path,
         "wrong type; got " + Describe(v) + ", expected one of " + Join(names));
  }
  if (!Contains(names, v.text)) {
    Fail(v, path,
         "unknown " + what + "; got " + Describe(v) + ", expected one of " +
             Join(names) + DidYouMean(v.text, names));
  }
  return v.text;
}

// A list of exactly two numbers [a, b] with a < b.
std::pair<double, double> ReadInterval(const Value& v, const std::string& path,
                                       const std::string& what,
                                       const Quantity& q) {
  const std::string expected =
      "a list of 2 numbers " + what + " with " + Expectation(q);
  if (v.kind != Kind::kList || v.items.size() != 2) {
    Fail(v, path, "wrong type; got " + Describe(v) + ", expected " + expected);
  }
  const double a = ReadNumber(*v.items[0], Index(path, 0), q);
  const double b = ReadNumber(*v.items[1], Index(path, 1), q);
  if (!(a < b)) {
    Fail(*v.items[1], Index(path, 1),
         "the end must exceed the start; got " + Describe(v) + ", expected " +
             expected + " and the second > the first");
  }
  return {a, b};
}

// ---------------------------------------------------------------------------
// Maps.

// One map of the file with its key path: src/io/yaml_read.h.
using io_internal::MapReader;

// ---------------------------------------------------------------------------
// Records.

const std::vector<std::string>& DofNames() {
  static const std::vector<std::string> names = {"surge", "sway",  "heave",
                                                 "roll",  "pitch", "yaw"};
  return names;
}

const std::vector<std::string>& ModelQuantities() {
  static const std::vector<std::string> names = {
      "surge",     "sway",     "heave",     "roll",
      "pitch",     "yaw",      "surge_vel", "sway_vel",
      "heave_vel", "surge_acc", "sway_acc", "heave_acc",
      "accelerometer"};
  return names;
}

// tendon_<name>_tension with a non-empty name (the case's tendon names are
// checked when the fit is built).
bool IsTendonTension(const std::string& q) {
  const std::string head = "tendon_", tail = "_tension";
  return q.size() > head.size() + tail.size() &&
         q.compare(0, head.size(), head) == 0 &&
         q.compare(q.size() - tail.size(), tail.size(), tail) == 0;
}

// KIND_fx ... KIND_mz for a load kind of the time series (whether the
// record's case has that kind is checked when the fit is set up).
bool IsLoad(const std::string& q) {
  static const std::vector<std::string> kinds = {
      "fk",        "inertia",  "drag",      "tendon",      "damping",
      "stiffness", "constant", "radiation", "diffraction", "restraint"};
  static const std::vector<std::string> components = {"fx", "fy", "fz",
                                                      "mx", "my", "mz"};
  const size_t underscore = q.rfind('_');
  return underscore != std::string::npos &&
         Contains(kinds, q.substr(0, underscore)) &&
         Contains(components, q.substr(underscore + 1));
}

bool IsQuantity(const std::string& q) {
  return Contains(ModelQuantities(), q) || IsTendonTension(q) || IsLoad(q);
}

std::string QuantityList() {
  return Join(ModelQuantities()) +
         ", tendon_<name>_tension, or a load KIND_fx ... KIND_mz";
}

// A path relative to the fit file's directory (or absolute), checked to name
// an existing file, returned absolute so that it stays valid when the working
// directory changes. `noun`: "case file".
std::string ReadExistingFile(const Value& v, const std::string& path,
                             const std::string& noun) {
  const std::string expected = "the path of an existing " + noun +
                               " (relative to the directory of the fit file, "
                               "or absolute)";
  const std::string raw = ReadString(v, path, expected);
  fs::path p(raw);
  if (p.is_relative()) p = fs::path(v.file).parent_path() / p;
  std::error_code ec;
  const fs::path absolute = fs::absolute(p, ec);
  const std::string resolved = (ec ? p : absolute).lexically_normal().string();
  const fs::file_status status = fs::status(resolved, ec);
  if (!fs::exists(status)) {
    Fail(v, path,
         "file not found (looked for " + resolved + "); got " + Describe(v) +
             ", expected " + expected);
  }
  if (fs::is_directory(status)) {
    Fail(v, path,
         "a directory, not a file (" + resolved + "); got " + Describe(v) +
             ", expected " + expected);
  }
  return resolved;
}

FitChannelConfig ReadChannel(const Value& n, const std::string& path) {
  MapReader m(n, path, {"column", "quantity", "weight", "noise", "scale",
                        "offset", "lowpass_hz", "position", "axis",
                        "gravity"});
  FitChannelConfig c;
  c.line = n.line;
  const Value& column =
      m.NeedExpecting("column", "the name of a column of the record file");
  c.column = ReadString(column, m.Sub("column"),
                        "the name of a column of the record file (without "
                        "its unit)");
  const std::string expected_quantity = "a model quantity: " + QuantityList();
  if (const Value* q = m.Find("quantity")) {
    c.quantity = ReadString(*q, m.Sub("quantity"), expected_quantity);
    if (!IsQuantity(c.quantity)) {
      Fail(*q, m.Sub("quantity"),
           "unknown quantity; got " + Describe(*q) + ", expected " +
               expected_quantity + DidYouMean(c.quantity, ModelQuantities()));
    }
  } else {
    c.quantity = c.column;
    if (!IsQuantity(c.quantity)) {
      Fail(column, m.Sub("column"),
           "not the name of a model quantity, and no quantity key names one; "
           "got " +
               Describe(column) + ", expected a quantity: key (" +
               QuantityList() + ") or a column named after the quantity" +
               DidYouMean(c.quantity, ModelQuantities()));
    }
  }
  if (const Value* w = m.Find("weight")) {
    const std::string p = m.Sub("weight");
    const std::string expected =
        "a weight > 0 [1/SI unit of the quantity], auto (1/the channel's "
        "noise std, estimated from the residuals) or signal (1/std of the "
        "channel)";
    double x = 0.0;
    if (w->kind == Kind::kScalar && w->text == "auto") {
      c.weight_rule = FitChannelConfig::WeightRule::kAuto;
    } else if (w->kind == Kind::kScalar && w->text == "signal") {
      c.weight_rule = FitChannelConfig::WeightRule::kSignal;
    } else if (w->kind != Kind::kScalar ||
               ParseNumber(w->text, &x) == NumberStatus::kNotNumber) {
      Fail(*w, p,
           "wrong type; got " + Describe(*w) + ", expected " + expected +
               (w->kind == Kind::kScalar
                    ? DidYouMean(w->text, {"auto", "signal"})
                    : std::string()));
    } else {
      c.weight = ReadNumber(
          *w, p, {"a weight", "1/SI unit of the quantity", Bound::kPositive});
      c.weight_rule = FitChannelConfig::WeightRule::kGiven;
    }
  }
  if (const Value* v = m.Find("noise")) {
    const std::string p = m.Sub("noise");
    if (m.Find("weight") != nullptr) {
      Fail(*v, p,
           "both weight and noise given; got noise " + Describe(*v) +
               " and weight " + Describe(*m.Find("weight")) +
               ", expected one of them (the weight is 1 / the noise std)");
    }
    if (v->kind != Kind::kMap) {
      Fail(*v, p,
           "wrong type; got " + Describe(*v) +
               ", expected {std: V}, {calm: [t0, t1]} or {highpass_hz: f}");
    }
    MapReader o(*v, p, {"std", "calm", "highpass_hz"});
    int given = 0;
    for (const char* k : {"std", "calm", "highpass_hz"}) given += o.Find(k) != nullptr;
    if (given != 1) {
      Fail(*v, p,
           "got " + Describe(*v) +
               ", expected exactly one of std, calm, highpass_hz");
    }
    if (const Value* s = o.Find("std")) {
      c.noise_std = ReadNumber(
          *s, o.Sub("std"),
          {"a noise std", "SI unit of the quantity", Bound::kPositive});
    } else if (const Value* s = o.Find("calm")) {
      c.noise_calm = ReadInterval(*s, o.Sub("calm"), "[t0, t1]",
                                  {"a time", "s", Bound::kNonNegative});
    } else {
      c.noise_highpass_hz =
          ReadNumber(*o.Find("highpass_hz"), o.Sub("highpass_hz"),
                     {"a high-pass cut-off", "Hz", Bound::kPositive});
    }
    c.weight_rule = FitChannelConfig::WeightRule::kNoise;
  }
  if (const Value* v = m.Find("scale")) {
    c.map.scale = ReadNumber(*v, m.Sub("scale"),
                         {"a factor (-1 flips the sign)", "", Bound::kAny});
    if (c.map.scale == 0.0) {
      Fail(*v, m.Sub("scale"),
           "zero would compare nothing; got " + Describe(*v) +
               ", expected a nonzero factor (-1 flips the sign)");
    }
  }
  if (const Value* v = m.Find("offset")) {
    const std::string p = m.Sub("offset");
    if (v->kind == Kind::kMap) {
      MapReader o(*v, p, {"calm"});
      const Value& calm = o.NeedExpecting("calm", "[t0, t1] [s]");
      c.map.offset_calm = ReadInterval(calm, o.Sub("calm"), "[t0, t1]",
                                   {"a time", "s", Bound::kNonNegative});
    } else {
      c.map.offset = ReadNumber(
          *v, p,
          {"an offset in the column's SI unit, or {calm: [t0, t1]}", "",
           Bound::kAny});
    }
  }
  if (const Value* v = m.Find("lowpass_hz")) {
    c.map.lowpass_hz = ReadNumber(*v, m.Sub("lowpass_hz"),
                              {"a low-pass cut-off", "Hz", Bound::kPositive});
  }
  // an accelerometer's place, direction and gravity; only for that quantity
  const bool accelerometer = c.quantity == "accelerometer";
  for (const char* key : {"position", "axis", "gravity"}) {
    const Value* v = m.Find(key);
    if (v != nullptr && !accelerometer) {
      Fail(*v, m.Sub(key),
           "applies only to quantity accelerometer; got " + Describe(*v) +
               " for quantity '" + c.quantity + "', expected no " + key);
    }
  }
  if (accelerometer) {
    auto vector3 = [&](const Value& v, const std::string& p, const char* unit) {
      const std::vector<ValuePtr>& items = ReadList(v, p, "3 numbers [x, y, z]", 3);
      if (items.size() != 3) {
        Fail(v, p, "wrong length; got " + Describe(v) +
                       ", expected a list of 3 numbers [x, y, z]" +
                       (unit[0] != '\0' ? std::string(" [") + unit + "]" : ""));
      }
      Eigen::Vector3d out;
      for (int i = 0; i < 3; ++i) {
        out(i) = ReadNumber(*items[i], Index(p, i), {"a coordinate", unit, Bound::kAny});
      }
      return out;
    };
    const Value& pos = m.NeedExpecting("position", "[x, y, z] [m] of the sensor in case coordinates at rest");
    c.position = vector3(pos, m.Sub("position"), "m");
    if (const Value* v = m.Find("axis")) {
      const Eigen::Vector3d a = vector3(*v, m.Sub("axis"), "");
      if (!(a.norm() > 0.0)) {
        Fail(*v, m.Sub("axis"),
             "a zero vector has no direction; got " + Describe(*v) +
                 ", expected the sensing direction in the body frame, e.g. "
                 "[0, 0, 1]");
      }
      c.axis = a.normalized();
    }
    if (const Value* v = m.Find("gravity")) c.gravity = ReadBool(*v, m.Sub("gravity"));
  }
  return c;
}

const std::vector<std::string>& StatisticNames() {
  static const std::vector<std::string> names = {"mean", "std", "min", "max"};
  return names;
}

FitRecordConfig ReadRecord(const Value& n, const std::string& path,
                           bool allow_no_file) {
  const std::vector<std::string> common = {
      "name", "case", "file", "time_column", "window", "residual", "channels"};
  const std::vector<std::pair<std::string, std::vector<std::string>>> variants =
      {{"time_series", {}},
       {"spectrum", {"bands", "log"}},
       {"statistics", {"statistics"}}};
  std::vector<std::string> all = common;
  for (const auto& v : variants) {
    all.insert(all.end(), v.second.begin(), v.second.end());
  }
  MapReader m(n, path, all);
  FitRecordConfig r;
  r.line = n.line;
  r.name = ReadString(m.NeedExpecting("name", "a record name"), m.Sub("name"),
                      "a record name");

  std::string residual = "time_series";
  if (const Value* v = m.Find("residual")) {
    residual = ReadChoice(*v, m.Sub("residual"), "residual",
                          {"time_series", "spectrum", "statistics"});
  }
  m.CheckVariantKeys("residual", residual, common, variants);
  r.residual = residual == "spectrum"     ? ResidualKind::kSpectrum
               : residual == "statistics" ? ResidualKind::kStatistics
                                          : ResidualKind::kTimeSeries;

  r.case_file = ReadExistingFile(
      m.NeedExpecting("case", "the path of the case file that reproduces the record"),
      m.Sub("case"), "case file");
  if (!allow_no_file || m.Find("file") != nullptr) {
    r.file = ReadExistingFile(
        m.NeedExpecting("file", "the path of the record file (CSV)"), m.Sub("file"),
        "record file");
  }
  if (const Value* v = m.Find("time_column")) {
    r.time_column =
        ReadString(*v, m.Sub("time_column"),
                   "the name of the time column of the record file");
  }
  if (const Value* v = m.Find("window")) {
    const auto [start, end] =
        ReadInterval(*v, m.Sub("window"), "[start, end]",
                     {"a time", "s", Bound::kNonNegative});
    r.window_start = start;
    r.window_end = end;
  }

  if (r.residual == ResidualKind::kSpectrum) {
    const std::string p = m.Sub("bands");
    const char* of_what = "bands [w_lo, w_hi] [rad/s]";
    const Value& list = m.NeedExpecting("bands",
                               "a list of frequency bands [w_lo, w_hi] [rad/s] "
                               "(residual spectrum compares band powers)");
    const std::vector<ValuePtr>& items = ReadList(list, p, of_what, 1);
    for (size_t i = 0; i < items.size(); ++i) {
      r.bands.push_back(
          ReadInterval(*items[i], Index(p, i), "[w_lo, w_hi]",
                       {"a frequency", "rad/s", Bound::kPositive}));
    }
    if (const Value* v = m.Find("log"))
      r.log_spectrum = ReadBool(*v, m.Sub("log"));
  }

  if (r.residual == ResidualKind::kStatistics) {
    if (const Value* v = m.Find("statistics")) {
      const std::string p = m.Sub("statistics");
      const std::string of_what = "statistics (" + Join(StatisticNames()) + ")";
      const std::vector<ValuePtr>& items = ReadList(*v, p, of_what, 1);
      for (size_t i = 0; i < items.size(); ++i) {
        const std::string s =
            ReadChoice(*items[i], Index(p, i), "statistic", StatisticNames());
        const auto first =
            std::find(r.statistics.begin(), r.statistics.end(), s);
        if (first != r.statistics.end()) {
          Fail(*items[i], Index(p, i),
               "duplicate statistic; got " + Describe(*items[i]) +
                   ", expected each statistic once (" +
                   Index(p, first - r.statistics.begin()) + " has it)");
        }
        r.statistics.push_back(s);
      }
    } else {
      r.statistics = StatisticNames();
    }
  }

  const std::string p = m.Sub("channels");
  const Value& list =
      m.NeedExpecting("channels", "a list of channels {column, quantity, weight}");
  const std::vector<ValuePtr>& items =
      ReadList(list, p, "channels {column, quantity, weight}", 1);
  for (size_t i = 0; i < items.size(); ++i) {
    FitChannelConfig c = ReadChannel(*items[i], Index(p, i));
    for (size_t j = 0; j < r.channels.size(); ++j) {
      if (r.channels[j].column == c.column) {
        const Value& column = *items[i]->FindValue("column");
        Fail(column, Child(Index(p, i), "column"),
             "duplicate column; got " + Describe(column) +
                 ", expected each column once per record (" + Index(p, j) +
                 " on line " + std::to_string(r.channels[j].line) +
                 " has it; to count a channel more, raise its weight)");
      }
    }
    r.channels.push_back(std::move(c));
  }
  return r;
}

// ---------------------------------------------------------------------------
// Parameters.

struct KindInfo {
  std::string kind;
  std::vector<std::string> keys;  // beyond the common ones
  std::string unit;               // of start, lower, upper, prior, scale
  bool natural_lower_zero;        // lower defaults to 0
};

const std::vector<KindInfo>& Kinds() {
  // The lower bound of a coefficient, a speed, a truncation time or a scale
  // defaults to 0 (negative values are unphysical); give lower: to override.
  // Damping entries have no default bound (off-diagonal ones may be negative).
  static const std::vector<KindInfo> kinds = {
      {"drag", {"group", "direction"}, "-", true},
      {"added_mass", {"group", "direction"}, "-", true},
      {"linear_damping", {"dofs"}, "SI", false},
      {"quadratic_damping", {"dofs"}, "SI", false},
      {"current_speed", {}, "m/s", true},
      {"current_direction_deg", {}, "deg", false},
      {"tau_max", {}, "s", true},
      {"added_mass_scale", {"dof"}, "-", true},
      {"initial_displacement", {"dof"}, "m or deg", false},
      {"time_shift", {}, "s", false},
  };
  return kinds;
}

int ReadDof(const Value& v, const std::string& path, bool allow_all) {
  std::vector<std::string> names = DofNames();
  if (allow_all) names.push_back("all");
  const std::string s = ReadChoice(v, path, "degree of freedom", names);
  if (s == "all") return -1;
  return static_cast<int>(std::find(DofNames().begin(), DofNames().end(), s) -
                          DofNames().begin());
}

// The keys of a fit parameter that a sensitivity parameter does not take,
// and why.
const std::vector<std::pair<std::string, std::string>>&
FitOnlyParameterKeys() {
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"lower", "bounds are for the solver of a fit"},
      {"upper", "bounds are for the solver of a fit"},
      {"prior", "a prior is a residual of a fit"},
      {"scale", "the scale is for the solver of a fit"},
      {"records",
       "a sensitivity study runs one case, to which every parameter "
       "applies"}};
  return keys;
}

// `records`: the fit's records, read before (its records key names them).
// `sensitivity`: null for a fit file; for a sensitivity file, set to whether
// start was given. A sensitivity parameter takes the keys of a fit parameter
// but lower, upper, prior, scale and records (refused with the reason),
// start is optional (the case's value) and kind time_shift is refused; its
// range, values and points are allowed here and read by the caller.
FitParameterConfig ReadParameter(const Value& n, const std::string& path,
                                 const std::vector<FitRecordConfig>& records,
                                 bool* sensitivity = nullptr) {
  const std::vector<std::string> common =
      sensitivity == nullptr
          ? std::vector<std::string>{"kind",  "name",  "start", "lower",
                                     "upper", "prior", "scale", "records"}
          : std::vector<std::string>{"kind",  "name",   "start",
                                     "range", "values", "points"};
  if (sensitivity != nullptr && n.kind == Kind::kMap) {
    for (const auto& [key, why] : FitOnlyParameterKeys()) {
      const Entry* member = n.Find(key);
      if (member == nullptr) continue;
      Fail(member->value->file, member->key_line, Child(path, key),
           "does not apply to a sensitivity parameter (" + why + "); got " +
               Describe(*member->value) + ", expected only the keys " +
               Join(common) + " and those of the kind");
    }
    if (const Value* kind = n.FindValue("kind")) {
      if (kind->kind == Kind::kScalar && kind->text == "time_shift") {
        Fail(*kind, Child(path, "kind"),
             "does not apply to a sensitivity study (a time shift moves a "
             "record against the simulation, and a sensitivity study has no "
             "records); got " +
                 Describe(*kind) + ", expected a kind of the case");
      }
    }
  }
  std::vector<std::pair<std::string, std::vector<std::string>>> variants;
  std::vector<std::string> all = common, kind_names;
  for (const KindInfo& k : Kinds()) {
    if (sensitivity != nullptr && k.kind == "time_shift") continue;
    variants.emplace_back(k.kind, k.keys);
    kind_names.push_back(k.kind);
    for (const std::string& key : k.keys) {
      if (!Contains(all, key)) all.push_back(key);
    }
  }
  MapReader m(n, path, all);
  FitParameterConfig p;
  p.line = n.line;
  p.kind = ReadChoice(m.NeedExpecting("kind", "one of " + Join(kind_names)),
                      m.Sub("kind"), "parameter kind", kind_names);
  const KindInfo& info =
      *std::find_if(Kinds().begin(), Kinds().end(),
                    [&](const KindInfo& k) { return k.kind == p.kind; });
  m.CheckVariantKeys("kind", p.kind, common, variants);

  std::string derived;
  if (p.kind == "drag" || p.kind == "added_mass") {
    p.group = ReadString(m.NeedExpecting("group", "the member group it applies to"),
                         m.Sub("group"), "a member group");
    if (const Value* v = m.Find("direction")) {
      const std::string d =
          ReadChoice(*v, m.Sub("direction"), "direction", {"both", "y", "z"});
      p.direction = d == "y" ? 0 : d == "z" ? 1 : -1;
    }
    derived = (p.kind == "drag" ? "cd." : "ca.") + p.group +
              (p.direction == 0   ? ".y"
               : p.direction == 1 ? ".z"
                                  : "");
  } else if (p.kind == "linear_damping" || p.kind == "quadratic_damping") {
    const std::string dp = m.Sub("dofs");
    const Value& v = m.NeedExpecting(
        "dofs", "[row, col] of the damping matrix as degrees of freedom (" +
                    Join(DofNames()) + ")");
    if (v.kind != Kind::kList || v.items.size() != 2) {
      Fail(v, dp,
           "wrong type; got " + Describe(v) + ", expected [row, col], two of " +
               Join(DofNames()));
    }
    p.row = ReadDof(*v.items[0], Index(dp, 0), false);
    p.col = ReadDof(*v.items[1], Index(dp, 1), false);
    derived = p.kind + "." + DofNames()[p.row] + "." + DofNames()[p.col];
  } else if (p.kind == "added_mass_scale") {
    p.row = -1;
    if (const Value* v = m.Find("dof")) p.row = ReadDof(*v, m.Sub("dof"), true);
    derived = "added_mass_scale." +
              (p.row < 0 ? std::string("all") : DofNames()[p.row]);
  } else if (p.kind == "initial_displacement") {
    p.row =
        ReadDof(m.NeedExpecting("dof", "a degree of freedom (" + Join(DofNames()) + ")"),
                m.Sub("dof"), false);
    derived = "initial." + DofNames()[p.row];
  } else if (p.kind == "current_direction_deg") {
    derived = "current_direction";
  } else {
    derived = p.kind;  // current_speed, tau_max, time_shift (below)
  }

  if (const Value* v = m.Find("records")) {
    const std::string rp = m.Sub("records");
    std::vector<std::string> names;
    for (const FitRecordConfig& r : records) names.push_back(r.name);
    const std::vector<ValuePtr>& items =
        ReadList(*v, rp, "record names (" + Join(names) + ")", 1);
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string name =
          ReadChoice(*items[i], Index(rp, i), "record", names);
      if (Contains(p.records, name)) {
        Fail(*items[i], Index(rp, i),
             "duplicate record; got " + Describe(*items[i]) +
                 ", expected each record once");
      }
      p.records.push_back(name);
    }
  }
  if (p.kind == "time_shift") {
    const Value* v = m.Find("records");
    if (v == nullptr) {
      Fail(n, path,
           "missing required key 'records'; expected a list of the one record "
           "the time shift applies to (each record needs its own)");
    }
    if (p.records.size() != 1) {
      Fail(*v, m.Sub("records"),
           "a time shift applies to exactly one record; got " + Describe(*v) +
               ", expected a list of one record name (one time_shift per "
               "record)");
    }
    derived = "time_shift." + p.records[0];
  }
  p.name = derived;
  if (const Value* v = m.Find("name")) {
    p.name = ReadString(*v, m.Sub("name"), "a parameter name");
  }

  // Values: in the kind's unit in the file; angles in degrees, stored in
  // radians. Checked in the file's unit, converted last.
  const bool degrees = p.kind == "current_direction_deg" ||
                       (p.kind == "initial_displacement" && p.row >= 3);
  const std::string unit =
      p.kind == "initial_displacement" ? (degrees ? "deg" : "m") : info.unit;
  if (sensitivity != nullptr) {
    // optional: the nominal value, by default the case's
    *sensitivity = m.Find("start") != nullptr;
    if (*sensitivity) {
      const bool positive = p.kind == "tau_max" || p.kind == "added_mass_scale";
      p.start = ReadNumber(
          *m.Find("start"), m.Sub("start"),
          {"a nominal value", unit,
           positive ? Bound::kPositive
                    : (info.natural_lower_zero ? Bound::kNonNegative
                                               : Bound::kAny)});
    }
    if (degrees) p.start = DegreesToRadians(p.start);
    return p;
  }
  p.start = ReadNumber(m.NeedExpecting("start", "a start value" + UnitSuffix(unit)),
                       m.Sub("start"), {"a start value", unit});
  double x = 0.0;
  if (m.Number("lower", {"a lower bound", unit}, &x)) p.lower = x;
  if (m.Number("upper", {"an upper bound", unit}, &x)) p.upper = x;
  const bool natural = info.natural_lower_zero && !p.lower.has_value();
  if (natural) p.lower = 0.0;
  const std::string natural_note =
      natural ? " (lower defaults to 0 for kind " + p.kind +
                    "; give lower: to allow negative values)"
              : "";
  if (p.lower && p.upper && !(*p.lower < *p.upper)) {
    const Value& u = *m.Find("upper");
    Fail(u, m.Sub("upper"),
         "must exceed the lower bound; got " + Describe(u) +
             ", expected upper > lower = " +
             (natural ? std::string("0") : Inline(*m.Find("lower"))) +
             UnitSuffix(unit) + natural_note);
  }
  if ((p.lower && p.start < *p.lower) || (p.upper && p.start > *p.upper)) {
    const Value& s = *m.Find("start");
    std::string range = "start";
    const auto text = [&](const char* key) {
      const Value* v = m.Find(key);
      return v != nullptr ? Inline(*v) : std::string("0");
    };
    if (p.lower) range = text("lower") + " <= " + range;
    if (p.upper) range += " <= " + text("upper");
    Fail(s, m.Sub("start"),
         "outside the bounds; got " + Describe(s) + ", expected " + range +
             UnitSuffix(unit) + natural_note);
  }
  if (const Value* v = m.Find("prior")) {
    MapReader prior(*v, m.Sub("prior"), {"mean", "std"});
    p.prior_mean =
        ReadNumber(prior.NeedExpecting("mean", "the prior mean" + UnitSuffix(unit)),
                   prior.Sub("mean"), {"a prior mean", unit});
    p.prior_std = ReadNumber(
        prior.NeedExpecting("std", "the prior standard deviation" + UnitSuffix(unit)),
        prior.Sub("std"),
        {"a prior standard deviation", unit, Bound::kPositive});
  }
  if (m.Number("scale", {"a typical magnitude", unit, Bound::kPositive}, &x)) {
    p.scale = x;
  }
  if (degrees) {
    p.start = DegreesToRadians(p.start);
    for (std::optional<double>* o :
         {&p.lower, &p.upper, &p.prior_mean, &p.prior_std, &p.scale}) {
      if (o->has_value()) **o = DegreesToRadians(**o);
    }
  }
  return p;
}

// ---------------------------------------------------------------------------
// Solver and the whole file.

FitSolverConfig ReadSolver(const Value& n) {
  MapReader m(n, "solver",
              {"max_iterations", "derivatives", "loss", "loss_scale",
               "function_tolerance", "gradient_tolerance",
               "parameter_tolerance", "trust_region",
               "initial_trust_region_radius", "starts", "start_seed"});
  FitSolverConfig s;
  if (const Value* v = m.Find("max_iterations")) {
    s.max_iterations =
        static_cast<int>(ReadInteger(*v, m.Sub("max_iterations"),
                                     "a number of iterations", 1,
                                     std::numeric_limits<int>::max()));
  }
  if (const Value* v = m.Find("derivatives")) {
    s.numeric_derivatives = ReadChoice(*v, m.Sub("derivatives"), "derivatives",
                                       {"automatic", "numeric"}) == "numeric";
  }
  if (const Value* v = m.Find("loss")) {
    s.loss = ReadChoice(*v, m.Sub("loss"), "loss", {"none", "huber", "cauchy"});
  }
  if (m.Find("loss_scale") != nullptr && s.loss == "none") {
    m.FailAtKey("loss_scale",
                "applies only to loss huber or cauchy; got " +
                    Describe(*m.Find("loss_scale")) +
                    ", expected no loss_scale with loss none (or loss: huber "
                    "or cauchy)");
  }
  m.Number("loss_scale",
           {"a loss scale (in weighted residual units)", "", Bound::kPositive},
           &s.loss_scale);
  m.Number("function_tolerance",
           {"a relative cost change", "", Bound::kPositive},
           &s.function_tolerance);
  m.Number("gradient_tolerance",
           {"a relative gradient norm", "", Bound::kPositive},
           &s.gradient_tolerance);
  m.Number("parameter_tolerance",
           {"a relative step", "", Bound::kPositive}, &s.parameter_tolerance);
  if (const Value* v = m.Find("trust_region")) {
    s.dogleg = ReadChoice(*v, m.Sub("trust_region"), "trust_region",
                          {"levenberg_marquardt", "dogleg"}) == "dogleg";
  }
  m.Number("initial_trust_region_radius",
           {"a trust-region radius (in the solver's scaled variables)", "",
            Bound::kPositive},
           &s.initial_trust_region_radius);
  if (const Value* v = m.Find("starts")) {
    s.starts = static_cast<int>(
        ReadInteger(*v, m.Sub("starts"), "a number of starts", 1, 1000));
  }
  if (const Value* v = m.Find("start_seed")) {
    s.start_seed = static_cast<int>(ReadInteger(
        *v, m.Sub("start_seed"), "a seed", 0, std::numeric_limits<int>::max()));
  }
  return s;
}

FitDesignConfig ReadDesign(const Value& n,
                           const std::vector<FitRecordConfig>& records) {
  MapReader m(n, "design", {"noise", "noise_correlation", "candidates"});
  FitDesignConfig d;
  d.line = n.line;
  m.Number("noise",
           {"a noise std as a fraction of each channel's std", "",
            Bound::kPositive},
           &d.noise);
  m.Number("noise_correlation",
           {"an AR(1) correlation of neighbouring samples", "",
            Bound::kNonNegative},
           &d.noise_correlation);
  if (d.noise_correlation >= 1.0) {
    m.FailAtKey("noise_correlation",
                "too large; got " + Describe(*m.Find("noise_correlation")) +
                    ", expected a correlation in [0, 1)");
  }
  if (const Value* v = m.Find("candidates")) {
    const char* of_what = "candidate records {name, case, channels, ...}";
    const std::vector<ValuePtr>& items =
        ReadList(*v, "design.candidates", of_what, 1);
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string path = Index("design.candidates", i);
      FitRecordConfig r = ReadRecord(*items[i], path, true);
      auto clash = [&](const std::vector<FitRecordConfig>& list,
                       const std::string& where) {
        for (size_t j = 0; j < list.size(); ++j) {
          if (list[j].name != r.name) continue;
          const Value& name = *items[i]->FindValue("name");
          Fail(name, Child(path, "name"),
               "duplicate record name; got " + Describe(name) +
                   ", expected a name not used before (" + where + "[" +
                   std::to_string(j) + "] on line " +
                   std::to_string(list[j].line) + " has it)");
        }
      };
      clash(records, "records");
      clash(d.candidates, "design.candidates");
      d.candidates.push_back(std::move(r));
    }
  }
  return d;
}

FitConfig ReadRoot(const Value& root, const std::string& source,
                   const FitReadOptions& options) {
  MapReader m(root, "", {"name", "records", "parameters", "solver", "design"});
  FitConfig c;
  c.source_file = source;
  if (const Value* v = m.Find("name")) {
    c.name = ReadString(*v, "name", "a fit name");
  }
  {
    const char* of_what = "records {name, case, file, channels, ...}";
    const std::vector<ValuePtr>& items =
        ReadList(m.NeedExpecting("records", std::string("a list of ") + of_what),
                 "records", of_what, 1);
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string path = Index("records", i);
      FitRecordConfig r = ReadRecord(*items[i], path, options.allow_no_file);
      for (size_t j = 0; j < c.records.size(); ++j) {
        if (c.records[j].name == r.name) {
          const Value& name = *items[i]->FindValue("name");
          Fail(name, Child(path, "name"),
               "duplicate record name; got " + Describe(name) +
                   ", expected a name not used before (records[" +
                   std::to_string(j) + "] on line " +
                   std::to_string(c.records[j].line) + " has it)");
        }
      }
      c.records.push_back(std::move(r));
    }
  }
  {
    const char* of_what = "parameters {kind, start, ...}";
    // hydrofit fit needs something to fit; hydrofit compare runs the cases
    // as they are when there is no parameter (missing key or [])
    static const std::vector<ValuePtr> kNone;
    const Value* list = options.allow_no_parameters ? m.Find("parameters")
                                                    : nullptr;
    const std::vector<ValuePtr>& items =
        options.allow_no_parameters
            ? (list == nullptr ? kNone
                               : ReadList(*list, "parameters", of_what, 0))
            : ReadList(m.NeedExpecting("parameters", std::string("a list of ") + of_what),
                       "parameters", of_what, 1);
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string path = Index("parameters", i);
      FitParameterConfig p = ReadParameter(*items[i], path, c.records);
      for (size_t j = 0; j < c.parameters.size(); ++j) {
        if (c.parameters[j].name != p.name) continue;
        const Value* name = items[i]->FindValue("name");
        const std::string where =
            "parameters[" + std::to_string(j) + "] on line " +
            std::to_string(c.parameters[j].line) + " has it";
        if (name != nullptr) {
          Fail(*name, Child(path, "name"),
               "duplicate parameter name; got " + Describe(*name) +
                   ", expected a name not used before (" + where + ")");
        }
        Fail(*items[i], path,
             "duplicate parameter name; got '" + p.name +
                 "' (derived from its kind), expected a name not used before "
                 "(" +
                 where + "; give a name: to tell them apart)");
      }
      c.parameters.push_back(std::move(p));
    }
  }
  if (const Value* v = m.Find("solver")) c.solver = ReadSolver(*v);
  if (const Value* v = m.Find("design")) c.design = ReadDesign(*v, c.records);
  return c;
}

// ---------------------------------------------------------------------------
// Sensitivity files (include/hydrofit/sensitivity_config.h): the parameters
// with ReadParameter's syntax, the statistics and the sweeps.

const char kSensitivityTopLevelKeys[] = "name, parameters, statistics, sweep";

// range and points of a sweep map or a parameter (and values, for a
// parameter: `unit` its kind's unit in the file, `degrees` whether values
// are converted, `bound` of the kind's values). Keys absent keep `sweep`'s.
void ReadSweepKeys(const MapReader& m, const std::string& kind,
                   const std::string& unit, bool degrees, Bound bound,
                   bool with_values, SweepConfig* sweep) {
  // a truncation time or an A_inf scale must stay > 0
  const bool positive = kind == "tau_max" || kind == "added_mass_scale";
  if (const Value* v = m.Find("range")) {
    const auto [lo, hi] = ReadInterval(
        *v, m.Sub("range"), "[low, high]",
        {"a factor on the nominal value", "-",
         positive ? Bound::kPositive : Bound::kNonNegative});
    sweep->low_factor = lo;
    sweep->high_factor = hi;
    sweep->values.reset();
  }
  if (with_values) {
    if (const Value* v = m.Find("values")) {
      if (m.Find("range") != nullptr) {
        m.FailAtKey("values",
                    "given with range; got values " + Describe(*v) +
                        " and range " + Describe(*m.Find("range")) +
                        ", expected one of them (range: factors on the "
                        "nominal value, values: the ends in the kind's unit)");
      }
      auto interval =
          ReadInterval(*v, m.Sub("values"), "[low, high]",
                       {"a parameter value", unit,
                        positive ? Bound::kPositive : bound});
      if (degrees) {
        interval.first = DegreesToRadians(interval.first);
        interval.second = DegreesToRadians(interval.second);
      }
      sweep->values = interval;
    }
  }
  if (const Value* v = m.Find("points")) {
    sweep->points =
        static_cast<int>(ReadInteger(*v, m.Sub("points"),
                                     "a number of sweep points", 3, 1001));
  }
}

SensitivityParameterConfig ReadSensitivityParameter(
    const Value& n, const std::string& path, const SweepConfig& sweep) {
  SensitivityParameterConfig out;
  out.line = n.line;
  out.parameter = ReadParameter(n, path, {}, &out.start_given);
  const FitParameterConfig& p = out.parameter;
  const bool degrees = p.kind == "current_direction_deg" ||
                       (p.kind == "initial_displacement" && p.row >= 3);
  const KindInfo& info =
      *std::find_if(Kinds().begin(), Kinds().end(),
                    [&](const KindInfo& k) { return k.kind == p.kind; });
  const std::string unit =
      p.kind == "initial_displacement" ? (degrees ? "deg" : "m") : info.unit;
  out.sweep = sweep;
  // ReadParameter has checked the keys
  std::vector<std::string> keys;
  for (const Entry& member : n.entries) keys.push_back(member.key);
  const MapReader m(n, path, keys);
  ReadSweepKeys(m, p.kind, unit, degrees,
                info.natural_lower_zero ? Bound::kNonNegative : Bound::kAny,
                true, &out.sweep);
  return out;
}

SensitivityStatisticConfig ReadSensitivityStatistic(const Value& n,
                                                    const std::string& path) {
  MapReader m(n, path, {"channel", "statistic", "window", "name"});
  SensitivityStatisticConfig s;
  s.line = n.line;
  const std::string expected_channel = "a model quantity: " + QuantityList();
  const Value& channel = m.NeedExpecting("channel", expected_channel);
  s.channel = ReadString(channel, m.Sub("channel"), expected_channel);
  if (!IsQuantity(s.channel)) {
    Fail(channel, m.Sub("channel"),
         "unknown channel; got " + Describe(channel) + ", expected " +
             expected_channel + DidYouMean(s.channel, ModelQuantities()));
  }
  s.statistic = ReadChoice(
      m.NeedExpecting("statistic", "one of " + Join(SensitivityStatisticNames())),
      m.Sub("statistic"), "statistic", SensitivityStatisticNames());
  s.name = s.channel + "." + s.statistic;
  if (const Value* v = m.Find("window")) {
    s.window = ReadInterval(*v, m.Sub("window"), "[t0, t1]",
                            {"a time", "s", Bound::kNonNegative});
    s.name += "@" + v->items[0]->text + "-" + v->items[1]->text;
  }
  if (const Value* v = m.Find("name")) {
    s.name = ReadString(*v, m.Sub("name"), "a statistic name");
  }
  return s;
}

SensitivityConfig ReadSensitivityRoot(const Value& root,
                                      const std::string& source) {
  MapReader m(root, "", {"name", "parameters", "statistics", "sweep"});
  SensitivityConfig c;
  c.source_file = source;
  if (const Value* v = m.Find("name")) {
    c.name = ReadString(*v, "name", "a study name");
  }
  if (const Value* v = m.Find("sweep")) {
    const MapReader sweep(*v, "sweep", {"enabled", "range", "points"});
    if (const Value* e = sweep.Find("enabled")) {
      c.sweep_enabled = ReadBool(*e, sweep.Sub("enabled"));
    }
    ReadSweepKeys(sweep, "", "", false, Bound::kAny, false, &c.sweep);
  }
  {
    const char* of_what = "parameters {kind, start, range, ...}";
    const std::vector<ValuePtr>& items =
        ReadList(m.NeedExpecting("parameters", std::string("a list of ") + of_what),
                 "parameters", of_what, 1);
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string path = Index("parameters", i);
      SensitivityParameterConfig p =
          ReadSensitivityParameter(*items[i], path, c.sweep);
      for (size_t j = 0; j < c.parameters.size(); ++j) {
        if (c.parameters[j].parameter.name != p.parameter.name) continue;
        const Value* name = items[i]->FindValue("name");
        const std::string where = "parameters[" + std::to_string(j) +
                                  "] on line " +
                                  std::to_string(c.parameters[j].line) +
                                  " has it";
        if (name != nullptr) {
          Fail(*name, Child(path, "name"),
               "duplicate parameter name; got " + Describe(*name) +
                   ", expected a name not used before (" + where + ")");
        }
        Fail(*items[i], path,
             "duplicate parameter name; got '" + p.parameter.name +
                 "' (derived from its kind), expected a name not used "
                 "before (" +
                 where + "; give a name: to tell them apart)");
      }
      c.parameters.push_back(std::move(p));
    }
  }
  {
    const char* of_what = "statistics {channel, statistic, window, name}";
    const std::vector<ValuePtr>& items =
        ReadList(m.NeedExpecting("statistics", std::string("a list of ") + of_what),
                 "statistics", of_what, 1);
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string path = Index("statistics", i);
      SensitivityStatisticConfig s = ReadSensitivityStatistic(*items[i], path);
      for (size_t j = 0; j < c.statistics.size(); ++j) {
        if (c.statistics[j].name != s.name) continue;
        const Value* name = items[i]->FindValue("name");
        Fail(name != nullptr ? *name : *items[i],
             name != nullptr ? Child(path, "name") : path,
             "duplicate statistic name; got '" + s.name + "'" +
                 (name != nullptr ? "" : " (derived from its channel, "
                                         "statistic and window)") +
                 ", expected a name not used before (statistics[" +
                 std::to_string(j) + "] on line " +
                 std::to_string(c.statistics[j].line) +
                 " has it; give a name: to tell them apart)");
      }
      c.statistics.push_back(std::move(s));
    }
  }
  return c;
}

}  // namespace

FitConfig ReadFitConfig(const std::string& path,
                        const FitReadOptions& options) {
  std::string text, error;
  if (!ReadTextFile(path, &text, &error)) {
    throw InputError("cannot open fit file '" + path + "': " + error);
  }
  const ValuePtr root =
      LoadDocument(text, path, "fit", kTopLevelKeys, options.overrides);
  return ReadRoot(*root, path, options);
}

const std::vector<std::string>& SensitivityStatisticNames() {
  static const std::vector<std::string> names = {
      "mean", "std", "max", "min", "range", "sda", "peak_period", "peak_value"};
  return names;
}

SensitivityConfig ReadSensitivityConfig(const std::string& path) {
  std::string text, error;
  if (!ReadTextFile(path, &text, &error)) {
    throw InputError("cannot open sensitivity file '" + path + "': " + error);
  }
  const ValuePtr root =
      LoadDocument(text, path, "sensitivity", kSensitivityTopLevelKeys);
  return ReadSensitivityRoot(*root, path);
}

}  // namespace hydrofit
