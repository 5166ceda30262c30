// Reading Capytaine's NetCDF dataset (classic, 64-bit offset or NetCDF-4).
//
// Variables are found by name and their dimensions by name, in whatever
// order the file has them: added_mass and radiation_damping (omega,
// radiating_dof, influenced_dof) [kg, kg/s, with m for rotations];
// excitation_force, diffraction_force, Froude_Krylov_force (complex, omega,
// wave_direction, influenced_dof) [N/m, N m/m], complex = (re, im);
// hydrostatic_stiffness (influenced_dof, radiating_dof); the scalars rho, g,
// water_depth; omega [rad/s], wave_direction [rad]; the DOF names (Surge ...
// Yaw) as char arrays. Capytaine's A[radiating j, influenced i] is WAMIT's
// A_ij (the force in mode i of a motion in mode j). Its time convention is
// e^{-i w t}: the excitation is conjugated into WAMIT's e^{i w t}.

#include <netcdf.h>

#include <cmath>
#include <complex>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bem/bem_common.h"
#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"

namespace hydrofit {
namespace {

using bem_internal::Num;

// Largest variable read: 1e8 doubles (a 12-DOF body at 10,000 frequencies is
// 1.4e6 a matrix variable).
constexpr size_t kMaxValues = size_t{100} << 20;

class NcFile {
 public:
  explicit NcFile(const std::string& path) : path_(path) {
    const int s = nc_open(path.c_str(), NC_NOWRITE, &id_);
    if (s != NC_NOERR) {
      throw InputError(path + ": cannot be read as NetCDF (" + nc_strerror(s) +
                       "); expected Capytaine's dataset written by "
                       "to_netcdf");
    }
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  bool Has(const std::string& name) const {
    int v;
    return nc_inq_varid(id_, name.c_str(), &v) == NC_NOERR;
  }

  // A variable's dimension names and values (as double).
  struct Var {
    std::vector<std::string> dims;
    std::vector<size_t> sizes;
    std::vector<double> values;
  };

  Var Read(const std::string& name) const {
    int v;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR) {
      throw InputError(path_ + ": no variable '" + name +
                       "'; expected Capytaine's dataset (" + Expected() + ")");
    }
    int ndims = 0;
    Check(nc_inq_varndims(id_, v, &ndims), name);
    std::vector<int> ids(static_cast<size_t>(ndims));
    Check(nc_inq_vardimid(id_, v, ids.data()), name);
    Var out;
    size_t total = 1;
    for (int d : ids) {
      char dim_name[NC_MAX_NAME + 1] = {};
      size_t len = 0;
      Check(nc_inq_dim(id_, d, dim_name, &len), name);
      out.dims.push_back(dim_name);
      out.sizes.push_back(len);
      if (len != 0 && total > kMaxValues / len) {
        throw InputError(path_ + ": variable '" + name + "' holds over " +
                         std::to_string(kMaxValues) +
                         " values; expected a BEM database");
      }
      total *= len;
    }
    nc_type type;
    Check(nc_inq_vartype(id_, v, &type), name);
    if (type == NC_CHAR || type == NC_STRING) {
      throw InputError(path_ + ": variable '" + name +
                       "' holds text; expected numbers");
    }
    out.values.assign(total, 0.0);
    if (total > 0) Check(nc_get_var_double(id_, v, out.values.data()), name);
    return out;
  }

  double Scalar(const std::string& name) const {
    const Var v = Read(name);
    if (v.values.size() != 1) {
      throw InputError(path_ + ": variable '" + name + "' has " +
                       std::to_string(v.values.size()) +
                       " values; expected one");
    }
    return v.values[0];
  }

  // The names of a char-array variable (name, length): one string each.
  std::vector<std::string> Names(const std::string& name) const {
    int v;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR) return {};
    int ndims = 0;
    Check(nc_inq_varndims(id_, v, &ndims), name);
    nc_type type;
    Check(nc_inq_vartype(id_, v, &type), name);
    std::vector<int> ids(static_cast<size_t>(ndims));
    Check(nc_inq_vardimid(id_, v, ids.data()), name);
    std::vector<size_t> len(ids.size());
    for (size_t k = 0; k < ids.size(); ++k) {
      Check(nc_inq_dimlen(id_, ids[k], &len[k]), name);
    }
    std::vector<std::string> out;
    if (type == NC_CHAR && ndims == 2 && len[0] * len[1] <= kMaxValues) {
      std::vector<char> text(len[0] * len[1] + 1, '\0');
      Check(nc_get_var_text(id_, v, text.data()), name);
      for (size_t k = 0; k < len[0]; ++k) {
        out.emplace_back(text.data() + k * len[1],
                         strnlen(text.data() + k * len[1], len[1]));
      }
    } else if (type == NC_STRING && ndims == 1 && len[0] <= kMaxValues) {
      std::vector<char*> s(len[0], nullptr);
      Check(nc_get_var_string(id_, v, s.data()), name);
      for (char* p : s) out.emplace_back(p ? p : "");
      nc_free_string(len[0], s.data());
    } else {
      throw InputError(path_ + ": variable '" + name +
                       "' is not a list of names; expected the DOF names "
                       "(Surge ... Yaw)");
    }
    return out;
  }

  const std::string& path() const { return path_; }

 private:
  void Check(int status, const std::string& name) const {
    if (status != NC_NOERR) {
      throw InputError(path_ + ": variable '" + name +
                       "': " + nc_strerror(status) +
                       "; expected a readable NetCDF "
                       "variable");
    }
  }
  static std::string Expected() {
    return "omega, added_mass, radiation_damping, excitation_force or "
           "diffraction_force and Froude_Krylov_force, rho, g";
  }

  std::string path_;
  int id_ = -1;
};

// Index into a variable by dimension name.
class Indexer {
 public:
  Indexer(const NcFile& file, const std::string& name, const NcFile::Var& v,
          const std::vector<std::pair<std::string, size_t>>& want)
      : var_(v) {
    if (v.dims.size() != want.size()) {
      throw InputError(file.path() + ": variable '" + name + "' has " +
                       std::to_string(v.dims.size()) +
                       " dimensions; expected " + std::to_string(want.size()) +
                       " (" + List(want) + ")");
    }
    stride_.assign(want.size(), 0);
    for (size_t w = 0; w < want.size(); ++w) {
      bool found = false;
      size_t s = 1;
      for (size_t d = v.dims.size(); d-- > 0;) {
        if (v.dims[d] == want[w].first) {
          found = true;
          if (v.sizes[d] != want[w].second) {
            throw InputError(
                file.path() + ": variable '" + name + "': " + want[w].first +
                " has " + std::to_string(v.sizes[d]) + " entries; expected " +
                std::to_string(want[w].second));
          }
          stride_[w] = s;
        }
        s *= v.sizes[d];
      }
      if (!found) {
        throw InputError(file.path() + ": variable '" + name +
                         "' has no dimension '" + want[w].first +
                         "'; expected (" + List(want) + ")");
      }
    }
  }
  double At(std::initializer_list<size_t> index) const {
    size_t k = 0, w = 0;
    for (size_t i : index) k += i * stride_[w++];
    return var_.values[k];
  }

 private:
  static std::string List(
      const std::vector<std::pair<std::string, size_t>>& w) {
    std::string s;
    for (const auto& p : w) s += (s.empty() ? "" : ", ") + p.first;
    return s;
  }
  const NcFile::Var& var_;
  std::vector<size_t> stride_;
};

std::vector<int> Modes(const NcFile& nc, const std::string& var, size_t n) {
  std::vector<std::string> names = nc.Names(var);
  if (names.empty()) {
    // no names: the six rigid-body DOFs in Capytaine's order
    if (n != 6) {
      throw InputError(nc.path() + ": " + std::to_string(n) + " " + var +
                       " entries and no names; expected the six of one body");
    }
    return {0, 1, 2, 3, 4, 5};
  }
  if (names.size() != n) {
    throw InputError(nc.path() + ": " + std::to_string(names.size()) + " " +
                     var + " names for " + std::to_string(n) + " entries");
  }
  std::vector<int> modes;
  bool seen[6] = {};
  for (const std::string& name : names) {
    const int m = bem_internal::ModeOfDofName(name);
    if (m < 0 || seen[m]) {
      const bool multibody = name.find("__") != std::string::npos;
      throw InputError(
          nc.path() + ": " + var + " '" + name + "'; expected " +
          (multibody ? std::string("one body's DOFs (this is a multibody "
                                   "dataset: hydrofit models one rigid body)")
                     : std::string("each of Surge, Sway, Heave, Roll, Pitch, "
                                   "Yaw at most once")));
    }
    seen[m] = true;
    modes.push_back(m);
  }
  return modes;
}

}  // namespace

HydroDatabase ReadCapytaine(const std::string& path,
                            const WamitOptions& options) {
  bem_internal::CheckDensityAndGravity(options, "ReadCapytaine(" + path + ")");
  const NcFile nc(path);
  HydroDatabase db;
  db.format = "capytaine";
  db.source = path;
  db.files_read.push_back(path);
  db.bem_rho = nc.Scalar("rho");
  db.bem_g = nc.Scalar("g");
  if (!(db.bem_rho > 0.0) || !std::isfinite(db.bem_rho) || !(db.bem_g > 0.0) ||
      !std::isfinite(db.bem_g)) {
    throw InputError(path + ": rho = " + Num(db.bem_rho) + ", g = " +
                     Num(db.bem_g) + "; expected a density and gravity > 0");
  }
  db.water_depth = nc.Has("water_depth")
                       ? nc.Scalar("water_depth")
                       : std::numeric_limits<double>::quiet_NaN();
  if (nc.Has("forward_speed")) {
    const double u = nc.Scalar("forward_speed");
    if (u != 0.0 && !std::isnan(u)) {
      throw InputError(path + ": forward_speed = " + Num(u) +
                       "; expected 0 (hydrofit's radiation and excitation "
                       "have no forward speed)");
    }
  }
  const NcFile::Var omega = nc.Read("omega");
  const size_t nf = omega.values.size();
  const NcFile::Var a_var = nc.Read("added_mass");
  const NcFile::Var b_var = nc.Read("radiation_damping");
  size_t nr = 0, ni = 0;
  for (size_t d = 0; d < a_var.dims.size(); ++d) {
    if (a_var.dims[d] == "radiating_dof") nr = a_var.sizes[d];
    if (a_var.dims[d] == "influenced_dof") ni = a_var.sizes[d];
  }
  const std::vector<int> rmodes = Modes(nc, "radiating_dof", nr);
  const std::vector<int> imodes = Modes(nc, "influenced_dof", ni);
  const Indexer a(
      nc, "added_mass", a_var,
      {{"omega", nf}, {"radiating_dof", nr}, {"influenced_dof", ni}});
  const Indexer b(
      nc, "radiation_damping", b_var,
      {{"omega", nf}, {"radiating_dof", nr}, {"influenced_dof", ni}});

  // excitation: total, or the sum of its parts
  size_t nh = 0;
  std::vector<double> headings;
  if (nc.Has("wave_direction")) headings = nc.Read("wave_direction").values;
  nh = headings.size();
  struct Complex4 {
    NcFile::Var var;
    std::optional<Indexer> at;
  };
  auto read_force = [&](const std::string& name) {
    auto c = std::make_unique<Complex4>();
    c->var = nc.Read(name);
    c->at.emplace(
        nc, name, c->var,
        std::vector<std::pair<std::string, size_t>>{{"complex", 2},
                                                    {"omega", nf},
                                                    {"wave_direction", nh},
                                                    {"influenced_dof", ni}});
    return c;
  };
  std::unique_ptr<Complex4> total, fk, diff;
  const bool want_excitation = options.require_excitation ||
                               nc.Has("excitation_force") ||
                               nc.Has("diffraction_force");
  if (want_excitation) {
    if (nh == 0) {
      throw InputError(path +
                       ": no wave_direction; expected the headings of "
                       "the excitation [rad]");
    }
    if (nc.Has("diffraction_force")) diff = read_force("diffraction_force");
    if (nc.Has("Froude_Krylov_force")) fk = read_force("Froude_Krylov_force");
    if (nc.Has("excitation_force")) {
      total = read_force("excitation_force");
    } else if (!(diff && fk)) {
      throw InputError(path +
                       ": no excitation_force, nor both "
                       "diffraction_force and Froude_Krylov_force; expected "
                       "the wave excitation (or potential.excitation needs "
                       "none: a calm sea)");
    }
  }

  // frequencies: finite ones, and the limits; all-NaN ones dropped
  std::vector<size_t> kept;
  std::vector<double> dropped;
  for (size_t f = 0; f < nf; ++f) {
    const double w = omega.values[f];
    size_t nan = 0, count = 0;
    for (size_t j = 0; j < nr; ++j) {
      for (size_t i = 0; i < ni; ++i) {
        nan += std::isnan(a.At({f, j, i}));
        nan += std::isnan(b.At({f, j, i})) && std::isfinite(w) && w > 0.0;
        count += 1 + (std::isfinite(w) && w > 0.0);
      }
    }
    if (nan == count) {
      dropped.push_back(w);
      continue;
    }
    if (nan != 0) {
      throw InputError(path + ": added_mass or radiation_damping at omega = " +
                       Num(w) + " rad/s holds " + std::to_string(nan) +
                       " NaN of " + std::to_string(count) +
                       " values; expected all of them finite (or all NaN: a "
                       "frequency not computed, which is left out)");
    }
    Matrix6d am = Matrix6d::Zero(), bm = Matrix6d::Zero();
    for (size_t j = 0; j < nr; ++j) {
      for (size_t i = 0; i < ni; ++i) {
        am(imodes[i], rmodes[j]) = a.At({f, j, i});
        bm(imodes[i], rmodes[j]) = b.At({f, j, i});
      }
    }
    if (w == 0.0) {
      db.added_mass_zero = am;
    } else if (std::isinf(w) && w > 0.0) {
      db.added_mass_infinite = am;
    } else if (w > 0.0 && std::isfinite(w)) {
      kept.push_back(f);
      db.omega.push_back(w);
      db.added_mass.push_back(am);
      db.damping.push_back(bm);
    } else {
      throw InputError(path + ": omega = " + Num(w) +
                       " rad/s; expected frequencies >= 0 (0 and infinity: "
                       "the limits)");
    }
  }
  if (!dropped.empty()) {
    std::string list;
    for (double w : dropped) list += (list.empty() ? "" : ", ") + Num(w);
    db.notes.push_back(std::to_string(dropped.size()) +
                       " frequencies whose added mass and damping are all NaN "
                       "(not computed) were left out: " +
                       list + " rad/s");
  }
  if (db.omega.empty()) {
    throw InputError(path +
                     ": no finite frequency with coefficients; "
                     "expected at least one");
  }
  if (want_excitation) {
    for (double h : headings) {
      if (!std::isfinite(h)) {
        throw InputError(path + ": a wave_direction " + Num(h) +
                         "; expected finite headings [rad]");
      }
    }
    db.headings = headings;
    auto take = [&](const Complex4* x, const Complex4* y) {
      std::vector<std::vector<Vector6cd>> out(
          nh, std::vector<Vector6cd>(kept.size(), Vector6cd::Zero()));
      for (size_t h = 0; h < nh; ++h) {
        for (size_t k = 0; k < kept.size(); ++k) {
          for (size_t i = 0; i < ni; ++i) {
            const size_t f = kept[k];
            double re = x->at->At({0, f, h, i}), im = x->at->At({1, f, h, i});
            if (y != nullptr) {
              re += y->at->At({0, f, h, i});
              im += y->at->At({1, f, h, i});
            }
            if (!std::isfinite(re) || !std::isfinite(im)) {
              throw InputError(
                  path + ": the excitation at omega = " + Num(omega.values[f]) +
                  " rad/s, heading " + Num(headings[h]) + " rad, " +
                  std::to_string(i + 1) +
                  "th influenced DOF is not finite; expected finite forces "
                  "wherever the added mass is");
            }
            // e^{-i w t} (Capytaine) to e^{i w t} (WAMIT): the conjugate
            out[h][k](imodes[i]) = std::complex<double>(re, -im);
          }
        }
      }
      return out;
    };
    db.excitation =
        total ? take(total.get(), nullptr) : take(diff.get(), fk.get());
    if (fk) db.excitation_froude_krylov = take(fk.get(), nullptr);
    if (diff) db.excitation_scattering = take(diff.get(), nullptr);
  }
  if (nc.Has("hydrostatic_stiffness")) {
    const NcFile::Var c_var = nc.Read("hydrostatic_stiffness");
    const Indexer c(nc, "hydrostatic_stiffness", c_var,
                    {{"influenced_dof", ni}, {"radiating_dof", nr}});
    bool finite = true;
    for (size_t i = 0; i < ni; ++i) {
      for (size_t j = 0; j < nr; ++j) {
        const double v = c.At({i, j});
        finite = finite && std::isfinite(v);
        db.hydrostatic(imodes[i], rmodes[j]) = v;
      }
    }
    db.has_hydrostatic = finite;
    if (!finite) {
      db.hydrostatic.setZero();
      db.notes.push_back(
          "hydrostatic_stiffness holds NaN (not computed) and "
          "was left out");
    }
  }
  if (!db.has_hydrostatic && options.require_hydrostatics) {
    throw InputError(path +
                     ": no hydrostatic_stiffness; expected Capytaine's "
                     "hydrostatics in the dataset");
  }
  // rotation centre (BEMRosetta writes it): the phases refer to the mesh's
  // origin, the moments to that centre
  if (nc.Has("rotation_center")) {
    const std::vector<double> rc = nc.Read("rotation_center").values;
    if (rc.size() == 3 && std::isfinite(rc[0]) && std::isfinite(rc[1])) {
      bem_internal::MovePhaseOrigin(&db, Eigen::Vector2d(rc[0], rc[1]),
                                    db.bem_g);
    }
  }
  bem_internal::SortFrequencies(&db, path);
  bem_internal::RescaleToCase(&db, options);
  bem_internal::MarkPresentEntries(&db);
  return db;
}

}  // namespace hydrofit
