// Reading a case file.
//
// The file and its chain of bases are loaded into a small tree that remembers
// for every value the file and the line it came from; the bases are merged
// into it (maps key by key, lists and scalars whole); then the tree is read
// section by section into a CaseConfig. Every user mistake throws InputError
//   <file>:<line>: <key.path>: <what is wrong>; got <value>, expected <...>

#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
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

#include "hydrofit/case_config.h"
#include "hydrofit/case_io.h"
#include "hydrofit/errors.h"
#include "io/text_util.h"
#include "hydrofit/waves.h"
#include "io/case_format.h"
#include "io/yaml_read.h"
#include "io/yaml_tree.h"

namespace hydrofit {

std::string WaveTypeName(WaveType t) {
  switch (t) {
    case WaveType::kNone:
      return "none";
    case WaveType::kRegular:
      return "regular";
    case WaveType::kBichromatic:
      return "bichromatic";
    case WaveType::kComponents:
      return "components";
    case WaveType::kIrregular:
      return "irregular";
    case WaveType::kMeasured:
      return "measured";
  }
  return "none";
}

bool ParseWaveType(const std::string& name, WaveType* t) {
  for (WaveType v :
       {WaveType::kNone, WaveType::kRegular, WaveType::kBichromatic,
        WaveType::kComponents, WaveType::kIrregular, WaveType::kMeasured}) {
    if (name == WaveTypeName(v)) {
      *t = v;
      return true;
    }
  }
  return false;
}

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

using Node = io_internal::YamlNode;
using NodePtr = io_internal::YamlNodePtr;
using Entry = io_internal::YamlEntry;
using Kind = Node::Kind;
using io_internal::Contains;
using io_internal::Describe;
using io_internal::DidYouMean;
using io_internal::Fail;
using io_internal::Inline;
using io_internal::Lower;
using io_internal::NumberStatus;
using io_internal::ParseNumber;
using io_internal::Bound;
using io_internal::InheritedHint;
using io_internal::ParseBool;
using io_internal::Quantity;
using io_internal::ReadInteger;
using io_internal::ReadList;
using io_internal::ReadNumber;
using io_internal::ReadString;
using io_internal::UnitSuffix;

const char kTopLevelKeysHint[] =
    "name, method, base, environment, platform, members, tendons, waves, "
    "current, restoring, simulation";

const io_internal::YamlFileKind& CaseKind() {
  static const io_internal::YamlFileKind kind{
      "case", kTopLevelKeysHint, "a name such as 'diameter'"};
  return kind;
}

NodePtr LoadDocument(const std::string& text, const std::string& file) {
  return io_internal::LoadYamlTree(text, file, CaseKind());
}

std::string CannotOpen(const std::string& path, const std::string& reason) {
  return "cannot open case file '" + path + "': " + reason;
}

// Identity of a file for cycle detection.
std::string FileKey(const std::string& file) {
  std::error_code ec;
  fs::path absolute = fs::absolute(file, ec);
  if (ec) return file;
  fs::path canonical = fs::weakly_canonical(absolute, ec);
  if (ec) return absolute.lexically_normal().string();
  return canonical.string();
}

struct ChainLink {
  std::string file;  // as shown in messages
  std::string key;   // FileKey(file)
};

NodePtr LoadWithBases(const std::string& text, const std::string& file,
                      std::vector<ChainLink>* chain) {
  NodePtr root = LoadDocument(text, file);
  const Entry* base = root->Find("base");
  if (base == nullptr) return root;

  const Node& v = *base->value;
  if (v.kind != Kind::kScalar || v.text.empty()) {
    Fail(v, "base",
         "wrong type; got " + Describe(v) +
             ", expected the path of a base case file (relative to the "
             "directory of " +
             file + ")");
  }
  const fs::path relative(v.text);
  const std::string base_file =
      (relative.is_absolute() ? relative
                              : fs::path(file).parent_path() / relative)
          .lexically_normal()
          .string();
  chain->push_back({file, FileKey(file)});
  const std::string key = FileKey(base_file);
  for (const ChainLink& link : *chain) {
    if (link.key == key) {
      std::string cycle;
      for (const ChainLink& l : *chain) cycle += l.file + " -> ";
      cycle += base_file;
      Fail(v, "base",
           "the chain of bases is a cycle (" + cycle + "); got '" + v.text +
               "', expected a base that does not lead back to this file");
    }
  }
  std::string base_text, error;
  if (!ReadTextFile(base_file, &base_text, &error)) {
    Fail(v, "base", CannotOpen(base_file, error));
  }
  NodePtr base_root = LoadWithBases(base_text, base_file, chain);
  chain->pop_back();

  auto own = std::make_shared<Node>(*root);
  own->entries.erase(
      std::remove_if(own->entries.begin(), own->entries.end(),
                     [](const Entry& e) { return e.key == "base"; }),
      own->entries.end());
  // an empty value removes the base's key (to drop, say, the base's
  // waves.height when changing the wave type)
  return io_internal::MergeYaml(base_root, own);
}

// ---------------------------------------------------------------------------
// Scalars.

// Numbers, integers, booleans, strings and lists: src/io/yaml_read.h.

std::uint64_t ReadSeed(const Node& n, const std::string& path) {
  const std::string expected =
      "a seed, a non-negative integer < 2^64 (the same seed gives the same "
      "sea)";
  if (n.kind != Kind::kScalar) {
    Fail(n, path, "wrong type; got " + Describe(n) + ", expected " + expected);
  }
  const char* begin = n.text.data();
  const char* end = begin + n.text.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin != end && *begin == '-') {
    Fail(n, path,
         "must not be negative; got " + Describe(n) + ", expected " + expected);
  }
  std::uint64_t value = 0;
  const auto result = std::from_chars(begin, end, value);
  if (result.ec == std::errc::result_out_of_range) {
    Fail(n, path, "too large; got " + Describe(n) + ", expected " + expected);
  }
  if (result.ec != std::errc() || result.ptr != end || begin == end) {
    Fail(n, path, "wrong type; got " + Describe(n) + ", expected " + expected);
  }
  return value;
}

// A list of N numbers.
Eigen::VectorXd ReadVector(const Node& n, const std::string& path, int size,
                           const char* components, const char* unit) {
  const std::string expected = "a list of " + std::to_string(size) +
                               " numbers (" + components + ")" +
                               UnitSuffix(unit);
  if (n.kind != Kind::kList || static_cast<int>(n.items.size()) != size) {
    Fail(n, path, "wrong type; got " + Describe(n) + ", expected " + expected);
  }
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) {
    v(i) = ReadNumber(*n.items[i], Index(path, i), {"a number", unit});
  }
  return v;
}

Eigen::Vector3d ReadVector3(const Node& n, const std::string& path,
                            const char* unit) {
  return ReadVector(n, path, 3, "x, y, z", unit);
}

// A rows x cols matrix as a list of rows.
Eigen::MatrixXd ReadMatrix(const Node& n, const std::string& path, int rows,
                           int cols, const char* unit) {
  const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
  const std::string expected = "a " + shape + " matrix: a list of " +
                               std::to_string(rows) + " rows, each a list of " +
                               std::to_string(cols) + " numbers";
  if (n.kind != Kind::kList || static_cast<int>(n.items.size()) != rows) {
    Fail(n, path, "wrong type; got " + Describe(n) + ", expected " + expected);
  }
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    const Node& row = *n.items[i];
    const std::string row_path = Index(path, i);
    if (row.kind != Kind::kList || static_cast<int>(row.items.size()) != cols) {
      Fail(row, row_path,
           "wrong type; got " + Describe(row) + ", expected row " +
               std::to_string(i) + " of " + expected);
    }
    for (int j = 0; j < cols; ++j) {
      m(i, j) =
          ReadNumber(*row.items[j], Index(row_path, j), {"a number", unit});
    }
  }
  return m;
}

template <typename E>
struct EnumSpec {
  const char* what;  // "spectrum"
  std::vector<E> values;
  std::string (*name)(E);
  bool (*parse)(const std::string&, E*);
};

template <typename E>
E ReadEnum(const Node& n, const std::string& path, const EnumSpec<E>& spec) {
  std::vector<std::string> names;
  for (E v : spec.values) names.push_back(spec.name(v));
  if (n.kind != Kind::kScalar) {
    Fail(n, path,
         "wrong type; got " + Describe(n) + ", expected one of " + Join(names));
  }
  E value;
  if (!spec.parse(n.text, &value)) {
    Fail(n, path,
         std::string("unknown ") + spec.what + " '" + n.text +
             "'; expected one of " + Join(names) + DidYouMean(n.text, names));
  }
  return value;
}

const EnumSpec<SectionType>& SectionSpec() {
  static const EnumSpec<SectionType> spec{
      "section",
      {SectionType::kCircular, SectionType::kRectangular},
      &io_internal::SectionTypeName,
      &io_internal::ParseSectionType};
  return spec;
}

// ---------------------------------------------------------------------------
// Maps.

// One map of the case with its key path (src/io/yaml_read.h), with the
// case's own typed keys: enumerations and 3-vectors.
class MapReader : public io_internal::MapReader {
 public:
  using io_internal::MapReader::MapReader;

  Eigen::Vector3d NeedVector3(const std::string& key, const char* unit) const {
    return ReadVector3(Need(key, unit), Sub(key), unit);
  }

  template <typename E>
  bool Enum(const std::string& key, const EnumSpec<E>& spec, E* out) const {
    const Node* v = Find(key);
    if (v == nullptr) return false;
    *out = ReadEnum(*v, Sub(key), spec);
    return true;
  }
};

// ---------------------------------------------------------------------------
// Sections.

EnvironmentConfig ReadEnvironment(const Node& n) {
  MapReader m(n, "environment", {"water_depth", "water_density", "gravity"});
  EnvironmentConfig env;
  env.water_depth =
      m.NeedNumber("water_depth", {"a water depth", "m", Bound::kPositive});
  m.Number("water_density", {"a water density", "kg/m^3", Bound::kPositive},
           &env.water_density);
  m.Number("gravity",
           {"a gravitational acceleration", "m/s^2", Bound::kPositive},
           &env.gravity);
  // positive is not enough: 5e-324 overflowed the dispersion relation
  if (!(env.gravity >= 0.1 && env.gravity <= 100.0)) {
    m.FailAtKey("gravity",
                "out of range; got " + Describe(*m.Find("gravity")) +
                    ", expected a gravitational acceleration between 0.1 "
                    "and 100 m/s^2 (9.80665 on Earth)");
  }
  return env;
}

// platform.restrained: all, none, or a list of DOF names (each once).
std::array<bool, 6> ReadRestrained(const Node& n, const std::string& path) {
  static const std::vector<std::string> kDofs = {"surge", "sway",  "heave",
                                                 "roll",  "pitch", "yaw"};
  const std::string expected =
      "all, none, or a list of degrees of freedom out of " + Join(kDofs);
  std::array<bool, 6> r = {false, false, false, false, false, false};
  if (n.kind == Kind::kScalar && (n.text == "all" || n.text == "none")) {
    if (n.text == "all") r.fill(true);
    return r;
  }
  if (n.kind != Kind::kList) {
    Fail(n, path, "wrong type; got " + Describe(n) + ", expected " + expected +
                      (n.kind == Kind::kScalar
                           ? DidYouMean(n.text, {"all", "none"})
                           : std::string()));
  }
  for (size_t i = 0; i < n.items.size(); ++i) {
    const Node& item = *n.items[i];
    const std::string item_path = Index(path, static_cast<int>(i));
    const auto it = item.kind == Kind::kScalar
                        ? std::find(kDofs.begin(), kDofs.end(), item.text)
                        : kDofs.end();
    if (it == kDofs.end()) {
      Fail(item, item_path,
           "unknown degree of freedom; got " + Describe(item) +
               ", expected one of " + Join(kDofs) +
               (item.kind == Kind::kScalar ? DidYouMean(item.text, kDofs)
                                           : std::string()));
    }
    const size_t k = static_cast<size_t>(it - kDofs.begin());
    if (r[k]) {
      Fail(item, item_path,
           "listed twice; got " + Describe(item) + ", expected each degree "
           "of freedom once");
    }
    r[k] = true;
  }
  return r;
}

PlatformConfig ReadPlatform(const Node& n) {
  MapReader m(n, "platform", {"name", "mass", "cog", "radii_of_gyration",
                              "inertia", "restrained"});
  PlatformConfig p;
  m.String("name", "a platform name", true, &p.name);
  p.mass = m.NeedNumber("mass", {"a mass", "kg", Bound::kPositive});
  // positive is not enough: 1e308 overflowed the weight to inf, and the
  // run stopped with "surge velocity is not finite (0)"
  if (!(p.mass <= 1e12)) {
    m.FailAtKey("mass", "out of range; got " + Describe(*m.Find("mass")) +
                            ", expected a mass of at most 1e12 kg (a "
                            "thousand times the largest floating "
                            "structures)");
  }
  p.cog = m.NeedVector3("cog", "m");

  const Node* radii = m.Find("radii_of_gyration");
  const Node* inertia = m.Find("inertia");
  if (radii != nullptr && inertia != nullptr) {
    m.FailAtKey(m.Later("radii_of_gyration", "inertia"),
                "give exactly one of radii_of_gyration or inertia; got both, "
                "expected radii_of_gyration [m] or a 3x3 inertia [kg m^2] "
                "about the CG");
  }
  if (radii == nullptr && inertia == nullptr) {
    Fail(n, "platform",
         "missing required key 'radii_of_gyration' [m] or 'inertia' "
         "[kg m^2] (give exactly one)");
  }
  if (radii != nullptr) {
    const std::string path = m.Sub("radii_of_gyration");
    if (radii->kind != Kind::kList || radii->items.size() != 3) {
      ReadVector3(*radii, path, "m");  // throws the shape error
    }
    Eigen::Vector3d r;
    for (int i = 0; i < 3; ++i) {
      r(i) = ReadNumber(*radii->items[i], Index(path, i),
                        {"a radius of gyration", "m", Bound::kPositive});
    }
    p.radii_of_gyration = r;
  } else {
    const std::string path = m.Sub("inertia");
    Eigen::Matrix3d inertia_matrix = ReadMatrix(*inertia, path, 3, 3, "kg m^2");
    const double scale = inertia_matrix.cwiseAbs().maxCoeff();
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) {
        if (std::abs(inertia_matrix(i, j) - inertia_matrix(j, i)) >
            1e-9 * scale) {
          const Node& ji = *inertia->items[j]->items[i];
          Fail(ji, Index(Index(path, j), i),
               "the inertia matrix must be symmetric; got " + Describe(ji) +
                   ", expected " + Inline(*inertia->items[i]->items[j]) +
                   " as " + Index(Index(path, i), j));
        }
      }
    }
    inertia_matrix =
        (0.5 * (inertia_matrix + inertia_matrix.transpose())).eval();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
        inertia_matrix, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d eig = solver.eigenvalues();
    if (!(eig.minCoeff() > 0.0)) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "eigenvalues %.6g, %.6g, %.6g", eig(0),
                    eig(1), eig(2));
      Fail(*inertia, path,
           std::string("must be positive definite; got ") + Describe(*inertia) +
               " with " + buf +
               ", expected an inertia matrix about the CG with all "
               "eigenvalues > 0 [kg m^2]");
    }
    p.inertia = inertia_matrix;
  }
  if (const Node* r = m.Find("restrained")) {
    p.restrained = ReadRestrained(*r, m.Sub("restrained"));
  }
  return p;
}

std::array<double, 2> ReadCoefficients(const Node& v, const std::string& path,
                                       bool rectangular, const char* noun) {
  if (v.kind == Kind::kList) {
    if (!rectangular) {
      Fail(v, path,
           "a [y, z] pair applies only to rectangular sections; got " +
               Describe(v) + ", expected one number (" + noun +
               " >= 0) for a circular member");
    }
    if (v.items.size() != 2) {
      Fail(v, path,
           "wrong type; got " + Describe(v) +
               ", expected one number or a list of 2 numbers [y, z] (" + noun +
               " >= 0)");
    }
    return {ReadNumber(*v.items[0], Index(path, 0),
                       {noun, "", Bound::kNonNegative}),
            ReadNumber(*v.items[1], Index(path, 1),
                       {noun, "", Bound::kNonNegative})};
  }
  const double c = ReadNumber(v, path, {noun, "", Bound::kNonNegative});
  return {c, c};
}

MemberConfig ReadMember(const Node& n, const std::string& path) {
  MapReader m(n, path,
              {"name", "group", "end_a", "end_b", "section", "diameter",
               "width", "height", "up", "cd", "ca", "end_ca", "end_cd",
               "end_loads", "elements", "element_length", "mac_camy_fuchs"});
  MemberConfig mc;
  mc.line = n.line;
  mc.name = ReadString(m.Need("name"), m.Sub("name"), "a member name", false);
  m.String("group", "a group name", false, &mc.group);
  mc.end_a = m.NeedVector3("end_a", "m");
  mc.end_b = m.NeedVector3("end_b", "m");
  const Eigen::Vector3d axis = mc.end_b - mc.end_a;
  const double scale = std::max({1.0, mc.end_a.norm(), mc.end_b.norm()});
  if (axis.norm() <= 1e-12 * scale) {
    Fail(*m.Find("end_b"), m.Sub("end_b"),
         "must differ from end_a; got " + Describe(*m.Find("end_b")) +
             " for both ends, expected a member of non-zero length");
  }

  m.Enum("section", SectionSpec(), &mc.section);
  const bool rectangular = mc.section == SectionType::kRectangular;
  if (rectangular) {
    if (m.Has("diameter")) {
      m.FailAtKey("diameter",
                  "applies only to circular sections; got " +
                      Describe(*m.Find("diameter")) +
                      ", expected width and height for a rectangular member");
    }
    mc.width = m.NeedNumber("width", {"a width", "m", Bound::kPositive});
    mc.height = m.NeedNumber("height", {"a height", "m", Bound::kPositive});
    if (const Node* up = m.Find("up")) {
      const Eigen::Vector3d u = ReadVector3(*up, m.Sub("up"), "");
      if (u.norm() == 0.0 ||
          u.cross(axis).norm() <= 1e-9 * u.norm() * axis.norm()) {
        char buf[200];
        std::snprintf(buf, sizeof(buf), "[%.6g, %.6g, %.6g]", axis(0), axis(1),
                      axis(2));
        Fail(*up, m.Sub("up"),
             "must not be parallel to the member axis; got " + Describe(*up) +
                 ", expected a vector with a component normal to "
                 "end_b - end_a = " +
                 buf);
      }
      mc.up = u;
    }
  } else {
    for (const char* key : {"width", "height", "up"}) {
      if (m.Has(key)) {
        m.FailAtKey(key, std::string("applies only to rectangular sections; "
                                     "got ") +
                             Describe(*m.Find(key)) +
                             ", expected only a diameter for a circular "
                             "member (or section: rectangular)");
      }
    }
    mc.diameter =
        m.NeedNumber("diameter", {"a diameter", "m", Bound::kPositive});
  }

  if (const Node* v = m.Find("cd")) {
    mc.cd =
        ReadCoefficients(*v, m.Sub("cd"), rectangular, "a drag coefficient");
  }
  if (const Node* v = m.Find("ca")) {
    mc.ca = ReadCoefficients(*v, m.Sub("ca"), rectangular,
                             "an added-mass coefficient");
  }
  m.Number("end_ca",
           {"an axial added-mass coefficient", "", Bound::kNonNegative},
           &mc.end_ca);
  m.Number("end_cd", {"an axial drag coefficient", "", Bound::kNonNegative},
           &mc.end_cd);
  if (const Node* v = m.Find("end_loads")) {
    const std::string p = m.Sub("end_loads");
    const char* expected =
        ", expected true, false or a list of 2 of them [end_a, end_b]";
    bool b;
    if (v->kind == Kind::kList && v->items.size() == 2) {
      for (int i = 0; i < 2; ++i) {
        if (!ParseBool(*v->items[i], &b)) {
          Fail(*v->items[i], Index(p, i),
               "wrong type; got " + Describe(*v->items[i]) +
                   ", expected true or false");
        }
        mc.end_loads[i] = b;
      }
    } else if (ParseBool(*v, &b)) {
      mc.end_loads = {b, b};
    } else {
      Fail(*v, p, "wrong type; got " + Describe(*v) + expected);
    }
  }
  if (const Node* v = m.Find("mac_camy_fuchs")) {
    if (!ParseBool(*v, &mc.mac_camy_fuchs)) {
      Fail(*v, m.Sub("mac_camy_fuchs"),
           "wrong type; got " + Describe(*v) + ", expected true or false");
    }
  }
  if (m.Has("elements") && m.Has("element_length")) {
    m.FailAtKey(m.Later("elements", "element_length"),
                "give elements or element_length, not both; got both, "
                "expected elements (a count) or element_length [m]");
  }
  if (const Node* v = m.Find("elements")) {
    mc.elements = static_cast<int>(
        ReadInteger(*v, m.Sub("elements"), "a number of elements", 1, 1000000));
  }
  m.Number("element_length", {"an element length", "m", Bound::kPositive},
           &mc.element_length);
  return mc;
}

TendonConfig ReadTendon(const Node& n, const std::string& path) {
  MapReader m(n, path,
              {"name", "fairlead", "anchor", "pretension", "stiffness", "ea"});
  TendonConfig t;
  t.line = n.line;
  t.name = ReadString(m.Need("name"), m.Sub("name"), "a tendon name", false);
  t.fairlead = m.NeedVector3("fairlead", "m");
  t.anchor = m.NeedVector3("anchor", "m");
  if ((t.fairlead - t.anchor).norm() <=
      1e-12 * std::max({1.0, t.fairlead.norm(), t.anchor.norm()})) {
    Fail(*m.Find("anchor"), m.Sub("anchor"),
         "must differ from the fairlead; got " + Describe(*m.Find("anchor")) +
             " for both, expected a tendon of non-zero length");
  }

  const Node& pre = m.Need("pretension", "N");
  const std::string pre_path = m.Sub("pretension");
  if (pre.kind == Kind::kScalar && pre.text == "auto") {
    t.pretension_auto = true;
  } else {
    double x;
    if (pre.kind != Kind::kScalar ||
        ParseNumber(pre.text, &x) == NumberStatus::kNotNumber) {
      Fail(pre, pre_path,
           "wrong type; got " + Describe(pre) +
               ", expected a pretension >= 0 [N] or auto" +
               (pre.kind == Kind::kScalar ? DidYouMean(pre.text, {"auto"})
                                          : std::string()));
    }
    t.pretension =
        ReadNumber(pre, pre_path, {"a pretension", "N", Bound::kNonNegative});
  }

  const bool has_k = m.Has("stiffness");
  const bool has_ea = m.Has("ea");
  if (has_k && has_ea) {
    m.FailAtKey(m.Later("stiffness", "ea"),
                "give exactly one of stiffness or ea; got both, expected "
                "stiffness (EA/L) [N/m] or ea (EA) [N]");
  }
  if (!has_k && !has_ea) {
    Fail(n, path,
         "missing required key 'stiffness' [N/m] or 'ea' [N] (give exactly "
         "one)");
  }
  double x;
  if (m.Number("stiffness",
               {"an axial stiffness EA/L", "N/m", Bound::kPositive}, &x)) {
    t.stiffness = x;
  }
  if (m.Number("ea", {"an axial rigidity EA", "N", Bound::kPositive}, &x)) {
    t.ea = x;
  }
  return t;
}

const std::vector<std::string>& WaveKeysFor(WaveType type) {
  static const std::map<WaveType, std::vector<std::string>> keys = {
      {WaveType::kNone, {}},
      {WaveType::kRegular, {"height", "period", "phase_deg"}},
      {WaveType::kBichromatic, {"components"}},
      {WaveType::kComponents, {"components"}},
      {WaveType::kIrregular,
       {"spectrum", "hs", "tp", "gamma", "n_components", "omega_min",
        "omega_max", "seed"}},
      {WaveType::kMeasured,
       {"record", "column", "time_column", "probe", "window",
        "taper_fraction", "omega_max", "check_column", "check_probe", "scale",
        "offset", "lowpass_hz"}},
  };
  return keys.at(type);
}

const std::vector<WaveType>& AllWaveTypes() {
  static const std::vector<WaveType> types = {
      WaveType::kNone, WaveType::kRegular, WaveType::kBichromatic,
      WaveType::kComponents, WaveType::kIrregular, WaveType::kMeasured};
  return types;
}

WaveComponentConfig ReadComponent(const Node& n, const std::string& path) {
  MapReader m(n, path, {"height", "period", "phase_deg", "heading_deg"});
  WaveComponentConfig c;
  c.height = m.NeedNumber(
      "height", {"a wave height (crest to trough)", "m", Bound::kNonNegative});
  c.period = m.NeedNumber("period", {"a wave period", "s", Bound::kPositive});
  m.Angle("phase_deg", "a phase", &c.phase_rad);
  double heading;
  if (m.Angle("heading_deg", "a heading", &heading)) c.heading_rad = heading;
  return c;
}

// A file path given at v, relative to the file that names it (or absolute),
// stored absolute so that a resolved case written elsewhere still finds it.
std::string ReadFilePath(const Node& v, const std::string& path,
                         const char* noun) {
  fs::path file(ReadString(v, path, noun, false));
  if (file.is_relative()) file = fs::path(v.file).parent_path() / file;
  return fs::absolute(file).lexically_normal().string();
}

// scale, offset (a number or {calm: [t0, t1]}) and lowpass_hz of m: a
// record column's channel map (signal.h), with the fit files' syntax.
void ReadChannelMap(const MapReader& m, signal::ChannelMap* map) {
  if (const Node* v = m.Find("scale")) {
    map->scale = ReadNumber(*v, m.Sub("scale"),
                            {"a factor (-1 flips the sign)", "", Bound::kAny});
    if (map->scale == 0.0) {
      Fail(*v, m.Sub("scale"),
           "zero would erase the column; got " + Describe(*v) +
               ", expected a nonzero factor (-1 flips the sign)");
    }
  }
  if (const Node* v = m.Find("offset")) {
    if (v->kind == Kind::kMap) {
      MapReader o(*v, m.Sub("offset"), {"calm"});
      const Node& calm = o.Need("calm", "s");
      const Eigen::VectorXd t = ReadVector(calm, o.Sub("calm"), 2, "t0, t1", "s");
      if (!(t(1) > t(0))) {
        Fail(calm, o.Sub("calm"),
             "empty window; got " + Describe(calm) +
                 ", expected [t0, t1] with t1 > t0 [s]");
      }
      map->offset_calm = std::make_pair(t(0), t(1));
    } else {
      map->offset = ReadNumber(
          *v, m.Sub("offset"),
          {"an offset in the column's SI unit, or {calm: [t0, t1]}", "",
           Bound::kAny});
    }
  }
  double cutoff = 0.0;
  if (m.Number("lowpass_hz", {"a low-pass cut-off", "Hz", Bound::kPositive},
               &cutoff)) {
    map->lowpass_hz = cutoff;
  }
}

WavesConfig ReadWaves(const Node& n) {
  const std::string path = "waves";
  const std::vector<std::string> common = {"type", "heading_deg", "stretching"};
  std::vector<std::string> all_keys = common;
  for (WaveType t : AllWaveTypes()) {
    for (const std::string& k : WaveKeysFor(t)) {
      if (std::find(all_keys.begin(), all_keys.end(), k) == all_keys.end()) {
        all_keys.push_back(k);
      }
    }
  }
  MapReader m(n, path, all_keys, /*check_keys=*/false);
  WavesConfig w;
  const EnumSpec<WaveType> type_spec{"wave type", AllWaveTypes(), &WaveTypeName,
                                     &ParseWaveType};
  if (!m.Has("type")) {
    std::vector<std::string> type_names;
    for (WaveType t : AllWaveTypes()) type_names.push_back(WaveTypeName(t));
    Fail(n, path,
         "missing required key 'type' (one of " + Join(type_names) + ")");
  }
  m.Enum("type", type_spec, &w.type);

  // Keys must belong to the chosen type: catches a typo of intent such as
  // hs with type regular.
  std::vector<std::string> allowed = common;
  for (const std::string& k : WaveKeysFor(w.type)) allowed.push_back(k);
  const std::string type_name = WaveTypeName(w.type);
  for (const Entry& e : n.entries) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) {
      continue;
    }
    std::string owners;
    for (WaveType t : AllWaveTypes()) {
      const std::vector<std::string>& keys = WaveKeysFor(t);
      if (std::find(keys.begin(), keys.end(), e.key) != keys.end()) {
        owners += (owners.empty() ? "" : " or ") + WaveTypeName(t);
      }
    }
    if (!owners.empty()) {
      Fail(e.value->file, e.key_line, Child(path, e.key),
           "does not apply to waves of type " + type_name +
               " (it is a key of type " + owners + "); got " +
               Describe(*e.value) + ", expected only the keys of type " +
               type_name + ": " + Join(allowed) + InheritedHint(e, n));
    }
    std::string hint = DidYouMean(e.key, allowed);
    if (hint.empty()) hint = DidYouMean(e.key, all_keys);
    Fail(e.value->file, e.key_line, path,
         "unknown key '" + e.key + "'; allowed keys for type " + type_name +
             ": " + Join(allowed) + hint);
  }

  m.Angle("heading_deg", "a heading (direction the waves travel to)",
          &w.heading_rad);
  const EnumSpec<Stretching> stretching_spec{
      "stretching",
      {Stretching::kNone, Stretching::kVertical, Stretching::kExtrapolation,
       Stretching::kWheeler},
      &StretchingName,
      &ParseStretching};
  m.Enum("stretching", stretching_spec, &w.stretching);

  switch (w.type) {
    case WaveType::kNone:
      break;
    case WaveType::kRegular:
      w.height = m.NeedNumber(
          "height", {"a wave height (crest to trough)", "m", Bound::kPositive});
      w.period =
          m.NeedNumber("period", {"a wave period", "s", Bound::kPositive});
      m.Angle("phase_deg", "a phase", &w.phase_rad);
      break;
    case WaveType::kBichromatic:
    case WaveType::kComponents: {
      const Node& list = m.Need("components");
      const std::string list_path = m.Sub("components");
      const std::vector<NodePtr>& items =
          ReadList(list, list_path,
                   "components {height, period, phase_deg, heading_deg}");
      if (w.type == WaveType::kBichromatic && items.size() != 2) {
        Fail(list, list_path,
             "bichromatic waves need exactly 2 components; got " +
                 std::to_string(items.size()) +
                 ", expected 2 (or type components for any number)");
      }
      if (items.empty()) {
        Fail(list, list_path,
             "needs at least one component; got an empty list, expected a "
             "list of components {height, period, phase_deg, heading_deg}");
      }
      for (size_t i = 0; i < items.size(); ++i) {
        w.components.push_back(ReadComponent(*items[i], Index(list_path, i)));
      }
      break;
    }
    case WaveType::kIrregular: {
      const EnumSpec<SpectrumType> spectrum_spec{
          "spectrum",
          {SpectrumType::kBretschneider, SpectrumType::kJonswap,
           SpectrumType::kPiersonMoskowitz},
          &SpectrumName,
          &ParseSpectrum};
      w.spectrum =
          ReadEnum(m.Need("spectrum"), m.Sub("spectrum"), spectrum_spec);
      const std::string spectrum_name = SpectrumName(w.spectrum);
      w.hs = m.NeedNumber("hs",
                          {"a significant wave height", "m", Bound::kPositive});
      if (w.spectrum == SpectrumType::kPiersonMoskowitz) {
        if (m.Has("tp")) {
          m.FailAtKey(
              "tp",
              "not used with spectrum pierson_moskowitz: the "
              "Pierson-Moskowitz spectrum is the one-parameter fully "
              "developed sea, whose peak period follows from hs; got " +
                  Describe(*m.Find("tp")) +
                  ", expected no tp (use spectrum bretschneider to give both "
                  "hs and tp)");
        }
      } else {
        if (!m.Has("tp")) {
          Fail(n, path,
               "missing required key 'tp' [s] (spectrum " + spectrum_name +
                   " needs hs and tp)");
        }
        w.tp = m.NeedNumber("tp", {"a peak period", "s", Bound::kPositive});
      }
      if (const Node* g = m.Find("gamma")) {
        if (w.spectrum != SpectrumType::kJonswap) {
          m.FailAtKey("gamma", "applies only to spectrum jonswap; got " +
                                   Describe(*g) +
                                   ", expected no gamma for "
                                   "spectrum " +
                                   spectrum_name);
        }
        w.gamma =
            ReadNumber(*g, m.Sub("gamma"), {"a peak enhancement factor", ""});
        if (w.gamma < 1.0 || w.gamma > 10.0) {
          Fail(*g, m.Sub("gamma"),
               "out of range; got " + Describe(*g) +
                   ", expected a peak enhancement factor 1 <= gamma <= 10");
        }
      }
      if (const Node* v = m.Find("n_components")) {
        w.n_components = static_cast<int>(
            // bounded: 1e9 exhausted the memory
            ReadInteger(*v, m.Sub("n_components"), "a number of components",
                        1, 100000));
      }
      const Quantity omega_q{"a frequency (0: automatic)", "rad/s",
                             Bound::kNonNegative};
      m.Number("omega_min", omega_q, &w.omega_min);
      m.Number("omega_max", omega_q, &w.omega_max);
      if (w.omega_min > 0.0 && w.omega_max > 0.0 &&
          w.omega_min >= w.omega_max) {
        const Node& v = *m.Find("omega_max");
        Fail(v, m.Sub("omega_max"),
             "must exceed omega_min; got " + Describe(v) +
                 ", expected omega_max > omega_min = " +
                 Inline(*m.Find("omega_min")) + " [rad/s] (or 0: automatic)");
      }
      if (const Node* v = m.Find("seed")) w.seed = ReadSeed(*v, m.Sub("seed"));
      break;
    }
    case WaveType::kMeasured: {
      w.record = ReadFilePath(m.Need("record", "path"), m.Sub("record"),
                              "the path of an elevation record file");
      w.column = ReadString(m.Need("column"), m.Sub("column"),
                            "the name of the record's elevation column", false);
      if (const Node* v = m.Find("time_column")) {
        w.time_column = ReadString(*v, m.Sub("time_column"),
                                   "the name of the record's time column", false);
      }
      if (const Node* v = m.Find("probe")) {
        w.probe = ReadVector(*v, m.Sub("probe"), 2, "x, y", "m");
      }
      if (const Node* v = m.Find("window")) {
        const Eigen::VectorXd t = ReadVector(*v, m.Sub("window"), 2, "t0, t1", "s");
        if (!(t(1) > t(0))) {
          Fail(*v, m.Sub("window"),
               "empty window; got " + Describe(*v) +
                   ", expected [t0, t1] with t1 > t0 [s]");
        }
        w.window = std::array<double, 2>{t(0), t(1)};
      }
      if (const Node* v = m.Find("taper_fraction")) {
        w.taper_fraction = ReadNumber(
            *v, m.Sub("taper_fraction"),
            {"a tapered fraction at each end", "", Bound::kNonNegative});
        if (w.taper_fraction >= 0.5) {
          Fail(*v, m.Sub("taper_fraction"),
               "out of range; got " + Describe(*v) +
                   ", expected 0 <= taper_fraction < 0.5");
        }
      }
      m.Number("omega_max",
               {"a frequency (0: automatic)", "rad/s", Bound::kNonNegative},
               &w.omega_max);
      const Node* check = m.Find("check_column");
      const Node* check_probe = m.Find("check_probe");
      if ((check == nullptr) != (check_probe == nullptr)) {
        m.FailAtKey(check != nullptr ? "check_column" : "check_probe",
                    "check_column and check_probe go together; expected "
                    "both (a second probe's column and its [x, y] [m]) or "
                    "neither");
      }
      if (check != nullptr) {
        w.check_column = ReadString(*check, m.Sub("check_column"),
                                    "the name of a second elevation column",
                                    false);
        w.check_probe =
            ReadVector(*check_probe, m.Sub("check_probe"), 2, "x, y", "m");
      }
      ReadChannelMap(m, &w.map);
      break;
    }
  }
  w.line = n.key_line;
  return w;
}

CurrentConfig ReadCurrent(const Node& n) {
  MapReader m(n, "current", {"speed", "direction_deg", "profile", "exponent"});
  CurrentConfig c;
  m.Number("speed", {"a current speed at the SWL", "m/s", Bound::kNonNegative},
           &c.speed);
  m.Angle("direction_deg", "a direction (the current flows to)",
          &c.direction_rad);
  const EnumSpec<CurrentProfile> profile_spec{
      "current profile",
      {CurrentProfile::kUniform, CurrentProfile::kPowerLaw},
      &io_internal::CurrentProfileName,
      &io_internal::ParseCurrentProfile};
  m.Enum("profile", profile_spec, &c.profile);
  if (const Node* v = m.Find("exponent")) {
    if (c.profile != CurrentProfile::kPowerLaw) {
      m.FailAtKey("exponent", "applies only to profile power_law; got " +
                                  Describe(*v) +
                                  ", expected no exponent for profile uniform");
    }
    c.exponent = ReadNumber(*v, m.Sub("exponent"),
                            {"an exponent 0 < exponent <= 1", ""});
    if (!(c.exponent > 0.0) || c.exponent > 1.0) {
      Fail(*v, m.Sub("exponent"),
           "out of range; got " + Describe(*v) +
               ", expected an exponent 0 < exponent <= 1 (1/7 is usual)");
    }
  }
  return c;
}

// The degrees of freedom by name, in matrix order.
const char* const kConstantDofs[6] = {"surge", "sway", "heave",
                                      "roll",  "pitch", "yaw"};

// A 6x6 matrix of potential.constant: a list of 6 rows, or a map of named
// entries (a diagonal entry by its DOF, an off-diagonal one as 'a_b' with a
// before b in DOF order, which sets (a, b) and (b, a)); entries not named are
// 0. `units` lists the entries' units for messages; `damping`: the diagonal
// must not be negative.
Matrix6d ReadConstantMatrix(const Node& n, const std::string& path,
                            const char* noun, const char* units,
                            bool damping) {
  const std::string expected =
      std::string("a 6x6 matrix (a list of 6 rows, each a list of 6 numbers) "
                  "or a map of named entries such as {heave: .., roll: .., "
                  "sway_roll: ..}, ") +
      noun + " [" + units + "]";
  std::vector<std::string> names;
  int name_row[21], name_col[21];
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) {
      name_row[names.size()] = i;
      name_col[names.size()] = j;
      names.push_back(i == j ? std::string(kConstantDofs[i])
                             : std::string(kConstantDofs[i]) + "_" +
                                   kConstantDofs[j]);
    }
  }
  Matrix6d out = Matrix6d::Zero();
  std::array<const Node*, 6> diagonal{};
  std::array<std::string, 6> diagonal_path;
  if (n.kind == Kind::kList) {
    if (n.items.size() != 6) {
      Fail(n, path,
           "wrong type; got " + Describe(n) + ", expected " + expected);
    }
    out = ReadMatrix(n, path, 6, 6, units);
    for (int i = 0; i < 6; ++i) {
      diagonal[i] = n.items[i]->items[i].get();
      diagonal_path[i] = Index(Index(path, i), i);
    }
  } else if (n.kind == Kind::kMap) {
    for (const Entry& e : n.entries) {
      const auto it = std::find(names.begin(), names.end(), e.key);
      if (it == names.end()) {
        for (int i = 0; i < 6; ++i) {
          for (int j = i + 1; j < 6; ++j) {
            if (e.key ==
                std::string(kConstantDofs[j]) + "_" + kConstantDofs[i]) {
              Fail(e.value->file, e.key_line, path,
                   "the pair '" + e.key + "' is named in the order " +
                       "surge, sway, heave, roll, pitch, yaw; expected '" +
                       kConstantDofs[i] + "_" + kConstantDofs[j] +
                       "' (the map form is symmetric: one entry sets both)");
            }
          }
        }
        Fail(e.value->file, e.key_line, path,
             "unknown key '" + e.key +
                 "'; expected a degree of freedom (surge, sway, heave, roll, "
                 "pitch, yaw) or two joined by '_' in that order (sway_roll)" +
                 DidYouMean(e.key, names));
      }
      const size_t k = it - names.begin();
      const std::string entry_path = Child(path, e.key);
      const double x = ReadNumber(*e.value, entry_path, {noun, units});
      out(name_row[k], name_col[k]) = x;
      out(name_col[k], name_row[k]) = x;
      if (name_row[k] == name_col[k]) {
        diagonal[name_row[k]] = e.value.get();
        diagonal_path[name_row[k]] = entry_path;
      }
    }
  } else {
    Fail(n, path, "wrong type; got " + Describe(n) + ", expected " + expected);
  }
  for (int i = 0; i < 6 && damping; ++i) {
    if (out(i, i) < 0.0) {
      Fail(*diagonal[i], diagonal_path[i],
           "a diagonal entry must not be negative (it would feed energy "
           "in); got " +
               Describe(*diagonal[i]) + ", expected a damping >= 0");
    }
  }
  return out;
}

// potential.constant.excitation: {DOF: {magnitude, phase_deg}}.
void ReadConstantExcitation(const Node& n, const std::string& path,
                            ConstantCoefficientsConfig* cc) {
  MapReader m(n, path, {"surge", "sway", "heave", "roll", "pitch", "yaw"});
  for (int i = 0; i < 6; ++i) {
    const Node* v = m.Find(kConstantDofs[i]);
    if (v == nullptr) continue;
    MapReader e(*v, m.Sub(kConstantDofs[i]), {"magnitude", "phase_deg"});
    cc->excitation_magnitude(i) =
        e.NeedNumber("magnitude", {"a force per unit wave amplitude",
                                   i < 3 ? "N/m" : "N m/m",
                                   Bound::kNonNegative});
    cc->excitation_phase_rad(i) = DegreesToRadians(e.NeedNumber(
        "phase_deg",
        {"the phase by which the force leads the elevation at "
         "potential.reference_point",
         "deg"}));
  }
  cc->excitation_given = true;
}

// potential.constant: one frequency's coefficients instead of a database.
ConstantCoefficientsConfig ReadConstant(const Node& n,
                                        const std::string& path) {
  MapReader m(n, path,
              {"frequency", "period", "heading_deg", "added_mass", "damping",
               "excitation", "excitation_kind"});
  ConstantCoefficientsConfig cc;
  if (m.Has("frequency") && m.Has("period")) {
    m.FailAtKey(m.Later("frequency", "period"),
                "give exactly one of frequency or period; got both, expected "
                "frequency [rad/s] or period [s] where the coefficients hold");
  }
  if (!m.Has("frequency") && !m.Has("period")) {
    Fail(n, path,
         "missing required key 'frequency' [rad/s] or 'period' [s] (give "
         "exactly one: where the coefficients hold)");
  }
  m.Number("frequency", {"a frequency", "rad/s", Bound::kPositive},
           &cc.frequency);
  m.Number("period", {"a period", "s", Bound::kPositive}, &cc.period);
  double heading = 0.0;
  if (m.Angle("heading_deg", "a wave heading", &heading)) {
    cc.heading_rad = heading;
  }
  cc.added_mass =
      ReadConstantMatrix(m.Need("added_mass", "kg, kg m, kg m^2"),
                         m.Sub("added_mass"), "an added mass",
                         "kg, kg m, kg m^2 by entry", false);
  cc.damping =
      ReadConstantMatrix(m.Need("damping", "kg/s, kg m/s, kg m^2/s"),
                         m.Sub("damping"), "a radiation damping",
                         "kg/s, kg m/s, kg m^2/s by entry", true);
  if (const Node* v = m.Find("excitation")) {
    ReadConstantExcitation(*v, m.Sub("excitation"), &cc);
  }
  const EnumSpec<ConstantExcitationKind> kind_spec{
      "excitation kind",
      {ConstantExcitationKind::kTotal, ConstantExcitationKind::kScattering},
      &ConstantExcitationKindName,
      &ParseConstantExcitationKind};
  m.Enum("excitation_kind", kind_spec, &cc.excitation_kind);
  return cc;
}

PotentialConfig ReadPotential(const Node& n) {
  MapReader m(n, "potential",
              {"database", "database_format", "constant", "reference_point",
               "frequency_column", "ulen", "tau_max", "taper_fraction",
               "kernel_extent", "cutoff_factor", "radiation", "memory",
               "state_space_tolerance", "excitation",
               "added_mass_infinite", "added_mass_scale",
               "diffraction_position", "hydrostatics"});
  PotentialConfig p;
  p.line = n.key_line;
  if (m.Has("database") && m.Has("constant")) {
    m.FailAtKey(m.Later("database", "constant"),
                "give exactly one of database or constant; got both, expected "
                "a database path or a constant block (coefficients at one "
                "frequency)");
  }
  if (!m.Has("database") && !m.Has("constant")) {
    Fail(n, "potential",
         "missing required key 'database' [path] or 'constant' [map] (give "
         "exactly one: a BEM database (WAMIT, Capytaine .nc, NEMOH folder, "
         "BEMIO .h5), or constant coefficients at one frequency)");
  }
  if (const Node* block = m.Find("constant")) {
    // the keys of a database's kernel and excitation do not apply
    for (const char* key :
         {"database_format", "frequency_column", "ulen", "tau_max",
          "taper_fraction", "kernel_extent", "cutoff_factor", "memory",
          "state_space_tolerance", "excitation", "added_mass_infinite",
          "hydrostatics"}) {
      if (const Node* k = m.Find(key)) {
        m.FailAtKey(key, "applies only to potential.database; got " +
                             Describe(*k) +
                             ", expected no " + key +
                             " with potential.constant (constant coefficients "
                             "have no kernel and no database excitation; "
                             "constant.excitation_kind says what the "
                             "excitation is)");
      }
    }
    p.constant = ReadConstant(*block, m.Sub("constant"));
  } else {
    p.database = ReadFilePath(m.Need("database", "path"), m.Sub("database"),
                              "a database path");
    const EnumSpec<DatabaseFormat> format_spec{
        "database format",
        {DatabaseFormat::kAuto, DatabaseFormat::kWamit,
         DatabaseFormat::kCapytaine, DatabaseFormat::kNemoh,
         DatabaseFormat::kBemio},
        &io_internal::DatabaseFormatText,
        &hydrofit::ParseDatabaseFormat};
    m.Enum("database_format", format_spec, &p.database_format);
    // WAMIT's nondimensional files only: the other formats state their
    // units and frequencies
    if (p.EffectiveDatabaseFormat() != DatabaseFormat::kWamit) {
      for (const char* key : {"frequency_column", "ulen"}) {
        if (const Node* k = m.Find(key)) {
          m.FailAtKey(key,
                      std::string("applies only to WAMIT databases; got ") +
                          Describe(*k) + " with a " +
                          DatabaseFormatName(p.EffectiveDatabaseFormat()) +
                          " database, expected no " + key +
                          " (its files state their frequencies and units)");
        }
      }
    }
  }
  if (m.Has("reference_point")) {
    p.reference_point = m.NeedVector3("reference_point", "m");
  }
  const EnumSpec<bool> column_spec{"frequency column",
                                   {true, false},
                                   &io_internal::FrequencyColumnName,
                                   &io_internal::ParseFrequencyColumn};
  m.Enum("frequency_column", column_spec, &p.frequency_is_period);
  m.Number("ulen", {"a length scale", "m", Bound::kPositive}, &p.ulen);
  m.Number("tau_max", {"a memory truncation", "s", Bound::kPositive},
           &p.tau_max);
  if (const Node* v = m.Find("taper_fraction")) {
    p.taper_fraction =
        ReadNumber(*v, m.Sub("taper_fraction"), {"a taper fraction", ""});
    if (!(p.taper_fraction > 0.0) || p.taper_fraction > 1.0) {
      Fail(*v, m.Sub("taper_fraction"),
           "out of range; got " + Describe(*v) +
               ", expected a fraction 0 < taper_fraction <= 1 of tau_max");
    }
  }
  m.Number("kernel_extent", {"a kernel extent", "s", Bound::kNonNegative},
           &p.kernel_extent);
  if (p.kernel_extent > 0.0 && p.kernel_extent < p.tau_max) {
    const Node& v = *m.Find("kernel_extent");
    Fail(v, m.Sub("kernel_extent"),
         "shorter than tau_max; got " + Describe(v) +
             ", expected kernel_extent >= tau_max (or 0: 2 tau_max) [s]");
  }
  if (const Node* v = m.Find("cutoff_factor")) {
    p.cutoff_factor =
        ReadNumber(*v, m.Sub("cutoff_factor"), {"a cut-off factor", ""});
    if (!(p.cutoff_factor > 1.0)) {
      Fail(*v, m.Sub("cutoff_factor"),
           "out of range; got " + Describe(*v) +
               ", expected a factor > 1 of the last database frequency");
    }
  }
  const EnumSpec<RadiationFormulation> radiation_spec{
      "radiation formulation",
      {RadiationFormulation::kSmallRotations, RadiationFormulation::kBodyFrame},
      &io_internal::RadiationFormulationName,
      &io_internal::ParseRadiationFormulation};
  m.Enum("radiation", radiation_spec, &p.radiation);
  const EnumSpec<RadiationMemory> memory_spec{
      "radiation memory",
      {RadiationMemory::kConvolution, RadiationMemory::kStateSpace},
      &io_internal::RadiationMemoryName,
      &io_internal::ParseRadiationMemory};
  m.Enum("memory", memory_spec, &p.memory);
  const EnumSpec<DiffractionPosition> position_spec{
      "diffraction position",
      {DiffractionPosition::kInstantaneous, DiffractionPosition::kMean},
      &io_internal::DiffractionPositionName,
      &io_internal::ParseDiffractionPosition};
  m.Enum("diffraction_position", position_spec, &p.diffraction_position);
  if (const Node* v = m.Find("state_space_tolerance")) {
    p.state_space_tolerance = ReadNumber(*v, m.Sub("state_space_tolerance"),
                                         {"a relative tolerance", ""});
    if (!(p.state_space_tolerance > 0.0) || !(p.state_space_tolerance < 1.0)) {
      Fail(*v, m.Sub("state_space_tolerance"),
           "out of range; got " + Describe(*v) +
               ", expected a relative error 0 < state_space_tolerance < 1 "
               "(default 1e-3)");
    }
  }
  const EnumSpec<ExcitationSource> excitation_spec{
      "excitation source",
      {ExcitationSource::kAuto, ExcitationSource::kScattering,
       ExcitationSource::kTotalMinusFk, ExcitationSource::kTotal},
      &io_internal::ExcitationSourceName,
      &io_internal::ParseExcitationSource};
  m.Enum("excitation", excitation_spec, &p.excitation);
  const EnumSpec<HydrostaticsSource> hydrostatics_spec{
      "hydrostatics source",
      {HydrostaticsSource::kMembers, HydrostaticsSource::kDatabase},
      &io_internal::HydrostaticsSourceName,
      &io_internal::ParseHydrostaticsSource};
  m.Enum("hydrostatics", hydrostatics_spec, &p.hydrostatics);
  // the excitation must complete what the hydrostatics source leaves out
  if (p.hydrostatics == HydrostaticsSource::kDatabase &&
      (p.excitation == ExcitationSource::kScattering ||
       p.excitation == ExcitationSource::kTotalMinusFk)) {
    m.FailAtKey("excitation",
                "'" + io_internal::ExcitationSourceName(p.excitation) +
                    "' with hydrostatics: database; expected total or auto "
                    "(the members' Froude-Krylov pressure is off with the "
                    "database's hydrostatics, so the excitation must be the "
                    "database's total, .3)");
  }
  if (p.hydrostatics == HydrostaticsSource::kMembers &&
      p.excitation == ExcitationSource::kTotal) {
    m.FailAtKey("excitation",
                "'total' with hydrostatics: members (the default); expected "
                "auto, scattering or total_minus_fk (the members already "
                "apply the Froude-Krylov pressure, which the total excitation "
                "holds again), or hydrostatics: database");
  }
  const EnumSpec<bool> ainf_spec{"infinite-frequency added mass",
                                 {false, true},
                                 &io_internal::AddedMassInfiniteName,
                                 &io_internal::ParseAddedMassInfinite};
  m.Enum("added_mass_infinite", ainf_spec,
         &p.use_database_added_mass_infinite);
  if (const Node* v = m.Find("added_mass_scale")) {
    const Eigen::VectorXd s =
        ReadVector(*v, m.Sub("added_mass_scale"), 6,
                   "surge, sway, heave, roll, pitch, yaw", "");
    for (int i = 0; i < 6; ++i) {
      if (!(s(i) > 0.0)) {
        Fail(*v, m.Sub("added_mass_scale"),
             "scale " + std::to_string(i + 1) + " must be positive; got " +
                 Describe(*v) + ", expected 6 factors > 0 on A_inf");
      }
    }
    p.added_mass_scale = s;
  }
  return p;
}

// conventions: hydrodyn | hydrofit | {hydrostatics: ..., member_axes: ...}
ConventionsConfig ReadConventions(const Node& n) {
  ConventionsConfig cc;
  cc.line = n.key_line;
  if (n.kind == Kind::kScalar) {
    if (n.text == "hydrodyn") {
      cc.still_water_hydrostatics = true;
      cc.undisplaced_axes = true;
    } else if (n.text != "hydrofit") {
      Fail(n, "conventions",
           "unknown conventions '" + n.text +
               "'; expected hydrodyn, hydrofit or a map {hydrostatics: "
               "free_surface|still_water, member_axes: displaced|undisplaced}" +
               DidYouMean(n.text, {"hydrodyn", "hydrofit"}));
    }
    return cc;
  }
  if (n.kind != Kind::kMap) {
    Fail(n, "conventions",
         "wrong type; got " + Describe(n) +
             ", expected hydrodyn, hydrofit or a map {hydrostatics: "
             "free_surface|still_water, member_axes: displaced|undisplaced}");
  }
  MapReader m(n, "conventions", {"hydrostatics", "member_axes"});
  const EnumSpec<bool> hydrostatics_spec{
      "hydrostatics convention", {false, true},
      &io_internal::HydrostaticsConventionName,
      &io_internal::ParseHydrostaticsConvention};
  m.Enum("hydrostatics", hydrostatics_spec, &cc.still_water_hydrostatics);
  const EnumSpec<bool> axes_spec{"member axes convention", {false, true},
                                 &io_internal::MemberAxesName,
                                 &io_internal::ParseMemberAxes};
  m.Enum("member_axes", axes_spec, &cc.undisplaced_axes);
  return cc;
}

RestoringConfig ReadRestoring(const Node& n) {
  MapReader m(n, "restoring",
              {"stiffness_matrix", "linear_damping", "quadratic_damping",
               "constant_force"});
  RestoringConfig r;
  if (const Node* v = m.Find("stiffness_matrix")) {
    r.stiffness = ReadMatrix(*v, m.Sub("stiffness_matrix"), 6, 6, "");
  }
  const auto damping = [&](const char* key, Matrix6d* out) {
    const Node* v = m.Find(key);
    if (v == nullptr) return;
    const std::string p = m.Sub(key);
    *out = ReadMatrix(*v, p, 6, 6, "");
    for (int i = 0; i < 6; ++i) {
      if ((*out)(i, i) < 0.0) {
        const Node& d = *v->items[i]->items[i];
        Fail(d, Index(Index(p, i), i),
             "a diagonal entry must not be negative (it would feed energy "
             "in); got " +
                 Describe(d) + ", expected a damping >= 0");
      }
    }
  };
  damping("linear_damping", &r.linear_damping);
  damping("quadratic_damping", &r.quadratic_damping);
  if (const Node* v = m.Find("constant_force")) {
    r.constant_force = ReadVector(*v, m.Sub("constant_force"), 6,
                                  "Fx, Fy, Fz [N], Mx, My, Mz [N m]", "");
  }
  return r;
}

Vector6d ReadDofMap(const Node& n, const std::string& path, bool rates) {
  MapReader m(n, path,
              {"surge", "sway", "heave", "roll_deg", "pitch_deg", "yaw_deg"});
  Vector6d x = Vector6d::Zero();
  const char* length_unit = rates ? "m/s" : "m";
  const char* angle_unit = rates ? "deg/s" : "deg";
  m.Number("surge", {"a surge", length_unit}, &x(0));
  m.Number("sway", {"a sway", length_unit}, &x(1));
  m.Number("heave", {"a heave", length_unit}, &x(2));
  m.Angle("roll_deg", "a roll", &x(3), angle_unit);
  m.Angle("pitch_deg", "a pitch", &x(4), angle_unit);
  m.Angle("yaw_deg", "a yaw", &x(5), angle_unit);
  return x;
}

SimulationConfig ReadSimulation(const Node& n) {
  MapReader m(n, "simulation",
              {"duration", "time_step", "output_step", "ramp_time",
               "initial_displacement", "initial_velocity", "probes",
               "max_translation", "max_angle_deg", "kinematics",
               "kinematics_resolution"});
  SimulationConfig s;
  s.duration = m.NeedNumber("duration", {"a duration", "s", Bound::kPositive});
  s.time_step =
      m.NeedNumber("time_step", {"a time step", "s", Bound::kPositive});
  if (s.time_step > s.duration) {
    const Node& v = *m.Find("time_step");
    Fail(v, m.Sub("time_step"),
         "must not exceed the duration; got " + Describe(v) +
             ", expected a time step <= duration = " +
             Inline(*m.Find("duration")) + " [s]");
  }
  if (const Node* v = m.Find("output_step")) {
    const std::string p = m.Sub("output_step");
    s.output_step = ReadNumber(
        *v, p,
        {"an output step (0: every time step)", "s", Bound::kNonNegative});
    if (s.output_step > 0.0) {
      const double ratio = s.output_step / s.time_step;
      const double k = std::round(ratio);
      if (k < 1.0 || std::abs(ratio - k) > 1e-9 * ratio) {
        char buf[200];
        if (ratio < 1.0) {
          std::snprintf(buf, sizeof(buf),
                        "an output step >= time_step = %.10g [s] (or 0: every "
                        "time step)",
                        s.time_step);
        } else {
          std::snprintf(buf, sizeof(buf),
                        "an integer multiple of time_step = %.10g [s], such "
                        "as %.10g or %.10g",
                        s.time_step, std::floor(ratio) * s.time_step,
                        std::ceil(ratio) * s.time_step);
        }
        Fail(*v, p,
             std::string(ratio < 1.0 ? "must not be smaller than time_step"
                                     : "must be an integer multiple of "
                                       "time_step") +
                 "; got " + Describe(*v) + ", expected " + buf);
      }
      // one output sample (at t = 0) is no time series: fit, compare and
      // record would have nothing to compare or write
      if (s.output_step > s.duration * (1.0 + 1e-12)) {
        Fail(*v, p,
             "must not exceed the duration; got " + Describe(*v) +
                 ", expected an output step <= duration = " +
                 Inline(*m.Find("duration")) +
                 " [s] (a longer one leaves a single output sample, at t = "
                 "0)");
      }
    }
  }
  m.Number("ramp_time", {"a ramp time", "s", Bound::kNonNegative},
           &s.ramp_time);
  if (const Node* v = m.Find("initial_displacement")) {
    s.initial_displacement =
        ReadDofMap(*v, m.Sub("initial_displacement"), false);
  }
  if (const Node* v = m.Find("initial_velocity")) {
    s.initial_velocity = ReadDofMap(*v, m.Sub("initial_velocity"), true);
  }
  if (const Node* v = m.Find("probes")) {
    const std::string p = m.Sub("probes");
    const std::vector<NodePtr>& items =
        ReadList(*v, p, "probe positions [x, y] [m]");
    for (size_t i = 0; i < items.size(); ++i) {
      s.probes.push_back(ReadVector(*items[i], Index(p, i), 2, "x, y", "m"));
    }
  }
  m.Number(
      "max_translation",
      {"a divergence limit on |surge|, |sway|, |heave|", "m", Bound::kPositive},
      &s.max_translation);
  if (const Node* v = m.Find("max_angle_deg")) {
    const std::string p = m.Sub("max_angle_deg");
    const double deg = ReadNumber(*v, p, {"an angle limit", "deg"});
    if (!(deg > 0.0 && deg < 90.0)) {
      Fail(*v, p,
           "out of range; got " + Describe(*v) +
               ", expected a divergence limit on |roll|, |pitch| with "
               "0 < max_angle_deg < 90 [deg]");
    }
    s.max_angle_rad = DegreesToRadians(deg);
  }
  const EnumSpec<KinematicsMethod> kinematics_spec{
      "kinematics method",
      {KinematicsMethod::kAuto, KinematicsMethod::kPrecomputed,
       KinematicsMethod::kDirect},
      &KinematicsMethodName,
      &ParseKinematicsMethod};
  m.Enum("kinematics", kinematics_spec, &s.kinematics);
  if (const Node* v = m.Find("kinematics_resolution")) {
    const std::string p = m.Sub("kinematics_resolution");
    const double r = ReadNumber(
        *v, p, {"a lattice resolution", "rad", Bound::kPositive});
    if (!(r <= 1.0)) {
      Fail(*v, p,
           "out of range; got " + Describe(*v) +
               ", expected 0 < kinematics_resolution <= 1 [rad] (the "
               "precomputed sea's steps times its highest frequency and "
               "wave number; automatic when absent)");
    }
    s.kinematics_resolution = r;
  }
  return s;
}

MotionConfig ReadMotion(const Node& n) {
  MapReader m(n, "motion", {"record", "time_column", "dofs"});
  MotionConfig c;
  c.line = n.key_line;
  c.record = ReadFilePath(m.Need("record", "path"), m.Sub("record"),
                          "the path of a motion record file");
  if (const Node* v = m.Find("time_column")) {
    c.time_column = ReadString(*v, m.Sub("time_column"),
                               "the name of the record's time column", false);
  }
  static const std::vector<std::string> kDofs = {"surge", "sway",  "heave",
                                                 "roll",  "pitch", "yaw"};
  MapReader d(m.Need("dofs"), m.Sub("dofs"), kDofs);
  for (int i = 0; i < 6; ++i) {
    const Node* v = d.Find(kDofs[i]);
    if (v == nullptr) continue;
    if (v->kind != Kind::kMap) {
      c.dofs[i] = ReadString(*v, d.Sub(kDofs[i]),
                             "the name of the record column it follows, or a "
                             "map {column, velocity, acceleration, scale, "
                             "offset, lowpass_hz}",
                             false);
      continue;
    }
    MapReader e(*v, d.Sub(kDofs[i]),
                {"column", "velocity", "acceleration", "scale", "offset",
                 "lowpass_hz"});
    c.dofs[i] = ReadString(e.Need("column"), e.Sub("column"),
                           "the name of the record column it follows", false);
    if (const Node* w = e.Find("velocity")) {
      c.velocities[i] = ReadString(*w, e.Sub("velocity"),
                                   "the name of the record's velocity column",
                                   false);
    }
    if (const Node* w = e.Find("acceleration")) {
      c.accelerations[i] =
          ReadString(*w, e.Sub("acceleration"),
                     "the name of the record's acceleration column", false);
    }
    ReadChannelMap(e, &c.maps[i]);
  }
  if (!c.Any()) {
    Fail(m.Need("dofs"), m.Sub("dofs"),
         "no degree of freedom given; expected a map of at least one of " +
             Join(kDofs) + " to a column of the record");
  }
  return c;
}

CaseConfig ReadRoot(const Node& root, const std::string& source_name) {
  MapReader m(root, "",
              {"name", "method", "base", "environment", "platform", "members",
               "tendons", "waves", "current", "restoring", "potential",
               "simulation", "motion", "conventions"});
  CaseConfig c;
  c.source_file = source_name;
  m.String("name", "a case name", true, &c.name);
  const EnumSpec<Method> method_spec{"method",
                                     {Method::kMorison, Method::kPotential},
                                     &io_internal::MethodName,
                                     &io_internal::ParseMethod};
  m.Enum("method", method_spec, &c.method);
  c.environment = ReadEnvironment(m.Need("environment"));
  c.platform = ReadPlatform(m.Need("platform"));

  {
    const Node& list = m.Need("members");
    const std::vector<NodePtr>& items = ReadList(
        list, "members", "members {name, end_a, end_b, diameter, ...}");
    if (items.empty()) {
      Fail(list, "members",
           "needs at least one member; got an empty list, expected a list of "
           "members {name, end_a, end_b, diameter, ...}");
    }
    std::map<std::string, size_t> seen;
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string path = Index("members", i);
      MemberConfig mc = ReadMember(*items[i], path);
      const auto it = seen.find(mc.name);
      if (it != seen.end()) {
        const Node& name = *items[i]->Find("name")->value;
        Fail(name, Child(path, "name"),
             "duplicate member name; got '" + mc.name +
                 "', expected a name not used before (members[" +
                 std::to_string(it->second) + "] on line " +
                 std::to_string(c.members[it->second].line) + " has it)");
      }
      seen[mc.name] = i;
      c.members.push_back(std::move(mc));
    }
  }

  if (const Node* list = m.Find("tendons")) {
    const std::vector<NodePtr>& items = ReadList(
        *list, "tendons",
        "tendons {name, fairlead, anchor, pretension, stiffness or ea}");
    std::map<std::string, size_t> seen;
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string path = Index("tendons", i);
      TendonConfig t = ReadTendon(*items[i], path);
      const auto it = seen.find(t.name);
      if (it != seen.end()) {
        const Node& name = *items[i]->Find("name")->value;
        Fail(name, Child(path, "name"),
             "duplicate tendon name; got '" + t.name +
                 "', expected a name not used before (tendons[" +
                 std::to_string(it->second) + "] on line " +
                 std::to_string(c.tendons[it->second].line) + " has it)");
      }
      if (i > 0 && t.pretension_auto != c.tendons[0].pretension_auto) {
        const Node& pre = *items[i]->Find("pretension")->value;
        Fail(pre, Child(path, "pretension"),
             "either all tendons have pretension auto or none; got " +
                 Describe(pre) + ", expected " +
                 (c.tendons[0].pretension_auto ? std::string("auto")
                                               : std::string("a number")) +
                 " as for tendons[0] on line " +
                 std::to_string(c.tendons[0].line));
      }
      seen[t.name] = i;
      c.tendons.push_back(std::move(t));
    }
  }

  if (const Node* v = m.Find("waves")) c.waves = ReadWaves(*v);
  if (const Node* v = m.Find("current")) c.current = ReadCurrent(*v);
  if (const Node* v = m.Find("restoring")) c.restoring = ReadRestoring(*v);
  if (const Node* v = m.Find("potential")) {
    if (c.method != Method::kPotential) {
      m.FailAtKey("potential",
                  "applies only to method potential; got method " +
                      io_internal::MethodName(c.method) +
                      ", expected no potential section (or method: "
                      "potential)");
    }
    c.potential = ReadPotential(*v);
  } else if (c.method == Method::kPotential) {
    m.Need("potential", "a map with a database path or a constant block");
  }
  c.simulation = ReadSimulation(m.Need("simulation"));
  if (const Node* v = m.Find("motion")) c.motion = ReadMotion(*v);
  if (const Node* v = m.Find("conventions")) {
    c.conventions = ReadConventions(*v);
  }
  {
    static const char* kVelocityKeys[6] = {"surge", "sway", "heave",
                                           "roll_deg", "pitch_deg", "yaw_deg"};
    static const char* kDofs[6] = {"surge", "sway", "heave",
                                   "roll", "pitch", "yaw"};
    for (int i = 0; i < 6; ++i) {
      if (!c.platform.restrained[i] ||
          c.simulation.initial_velocity(i) == 0.0) {
        continue;
      }
      const Node& sim = m.Need("simulation");
      const Entry* v = sim.Find("initial_velocity");
      const Entry* e = v != nullptr && v->value->kind == Kind::kMap
                           ? v->value->Find(kVelocityKeys[i])
                           : nullptr;
      const Node* entry = e != nullptr ? e->value.get() : nullptr;
      Fail(entry != nullptr ? *entry : sim,
           std::string("simulation.initial_velocity.") + kVelocityKeys[i],
           std::string("platform.restrained holds ") + kDofs[i] +
               " fixed; got " +
               (entry != nullptr ? Describe(*entry) : std::string("a value")) +
               ", expected 0 (or no entry) for a restrained degree of "
               "freedom");
    }
  }
  if (c.simulation.max_translation <= 0.0) {
    c.simulation.max_translation = c.environment.water_depth;
  }
  return c;
}

CaseConfig ParseText(const std::string& text, const std::string& source_name,
                     const std::vector<KeyOverride>& overrides) {
  try {
    std::vector<ChainLink> chain;
    NodePtr root = LoadWithBases(text, source_name, &chain);
    // the command line's --set on top of the file and its bases
    root = io_internal::ApplyOverrides(root, overrides, CaseKind());
    return ReadRoot(*root, source_name);
  } catch (const InputError& e) {
    // A mistake in a base file: say which case it was reached from.
    const std::string message = e.what();
    if (message.compare(0, source_name.size() + 1, source_name + ":") == 0 ||
        message.compare(0, 6, "--set ") == 0) {
      throw;
    }
    throw InputError(message + " (in a base of " + source_name + ")");
  }
}

}  // namespace

CaseConfig ReadCase(const std::string& path) { return ReadCase(path, {}); }

CaseConfig ReadCase(const std::string& path,
                    const std::vector<KeyOverride>& overrides) {
  std::string text, error;
  if (!ReadTextFile(path, &text, &error)) {
    throw InputError(CannotOpen(path, error));
  }
  return ParseText(text, path, overrides);
}

CaseConfig ParseCase(const std::string& yaml_text,
                     const std::string& source_name) {
  return ParseText(yaml_text, source_name, {});
}

CaseConfig ParseCase(const std::string& yaml_text,
                     const std::string& source_name,
                     const std::vector<KeyOverride>& overrides) {
  return ParseText(yaml_text, source_name, overrides);
}

}  // namespace hydrofit
