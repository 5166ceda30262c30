// Reading WEC-Sim BEMIO's HDF5 file.
//
// Layout (as BEMIO's Write_H5 / writeBEMIOH5 write it; HDF5 dimensions in C
// order): /simulation_parameters/{w [F], rho, g, water_depth, wave_dir [H]
// (deg), scaled}; /body1/hydro_coeffs/added_mass/{all [6][6][F], inf_freq
// [6][6]}, radiation_damping/all [6][6][F], excitation/{re, im} [6][H][F]
// with scattering/{re, im} and froude-krylov/{re, im} alike, and
// linear_restoring_stiffness [6][6]; entry [i][j] is WAMIT's A_ij. BEMIO
// keeps WAMIT's conventions: e^{i w t}, and, with scaled = 0, the normalised
// values A / rho, B / (rho w), X / (rho g), C / (rho g) (whatever the units
// attributes say), which are dimensionalised here with the file's rho and g.

#include <hdf5.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "bem/bem_common.h"
#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"

namespace hydrofit {
namespace {

using bem_internal::Num;

constexpr hsize_t kMaxValues = hsize_t{100} << 20;

class H5File {
 public:
  explicit H5File(const std::string& path) : path_(path) {
    // no HDF5 error stack on stderr: every failure is reported here
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    if (H5Fis_hdf5(path.c_str()) <= 0) {
      throw InputError(path +
                       ": cannot be read as HDF5 (missing, unreadable "
                       "or not an HDF5 file); expected WEC-Sim BEMIO's .h5");
    }
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id_ < 0) {
      throw InputError(path +
                       ": cannot open the HDF5 file; expected WEC-Sim "
                       "BEMIO's .h5");
    }
  }
  ~H5File() {
    if (id_ >= 0) H5Fclose(id_);
  }
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;

  bool Has(const std::string& name) const {
    // each link of the path must exist before the next is asked for
    size_t at = 0;
    while (true) {
      at = name.find('/', at + 1);
      const std::string prefix = name.substr(0, at);
      if (H5Lexists(id_, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
      if (at == std::string::npos) return true;
    }
  }

  struct Data {
    std::vector<hsize_t> dims;
    std::vector<double> values;
  };

  Data Read(const std::string& name) const {
    if (!Has(name)) {
      throw InputError(path_ + ": no dataset " + name +
                       "; expected WEC-Sim BEMIO's layout (/simulation_"
                       "parameters, /body1/hydro_coeffs)");
    }
    const hid_t d = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
    if (d < 0) Fail(name, "cannot be opened as a dataset");
    const hid_t space = H5Dget_space(d);
    const int n = H5Sget_simple_extent_ndims(space);
    Data out;
    if (n >= 0) {
      out.dims.assign(static_cast<size_t>(n), 0);
      H5Sget_simple_extent_dims(space, out.dims.data(), nullptr);
    }
    hsize_t total = 1;
    for (hsize_t k : out.dims) {
      if (k != 0 && total > kMaxValues / k) {
        H5Sclose(space);
        H5Dclose(d);
        Fail(name, "holds too many values for a BEM database");
      }
      total *= k;
    }
    const hid_t type = H5Dget_type(d);
    const bool numeric =
        H5Tget_class(type) == H5T_FLOAT || H5Tget_class(type) == H5T_INTEGER;
    H5Tclose(type);
    herr_t status = -1;
    if (numeric && n >= 0) {
      out.values.assign(static_cast<size_t>(total), 0.0);
      status = H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                       out.values.data());
    }
    H5Sclose(space);
    H5Dclose(d);
    if (!numeric) Fail(name, "does not hold numbers");
    if (status < 0) Fail(name, "cannot be read");
    return out;
  }

  // A dataset of shape `want` (1-sized dimensions may be left out or added:
  // MATLAB writes vectors as [n][1]).
  std::vector<double> ReadShaped(const std::string& name,
                                 const std::vector<hsize_t>& want) const {
    Data d = Read(name);
    std::vector<hsize_t> got, expect;
    for (hsize_t k : d.dims)
      if (k != 1) got.push_back(k);
    for (hsize_t k : want)
      if (k != 1) expect.push_back(k);
    if (got != expect) {
      auto text = [](const std::vector<hsize_t>& v) {
        std::string s;
        for (hsize_t k : v) s += (s.empty() ? "" : " x ") + std::to_string(k);
        return s.empty() ? std::string("1") : s;
      };
      Fail(name, "has shape " + text(d.dims) + "; expected " + text(want) +
                     " (one body: 6 modes; " +
                     std::to_string(want.empty() ? 0 : want.back()) +
                     " frequencies of /simulation_parameters/w)");
    }
    return d.values;
  }

  double Scalar(const std::string& name) const {
    return ReadShaped(name, {1})[0];
  }

  const std::string& path() const { return path_; }

  [[noreturn]] void Fail(const std::string& name,
                         const std::string& what) const {
    throw InputError(path_ + ": dataset " + name + " " + what);
  }

 private:
  std::string path_;
  hid_t id_ = -1;
};

}  // namespace

HydroDatabase ReadBemio(const std::string& path, const WamitOptions& options) {
  bem_internal::CheckDensityAndGravity(options, "ReadBemio(" + path + ")");
  const H5File h5(path);
  HydroDatabase db;
  db.format = "bemio";
  db.source = path;
  db.files_read.push_back(path);
  if (h5.Has("/body2")) {
    throw InputError(path +
                     ": holds /body2; expected one body (hydrofit "
                     "models one rigid body; a multibody file's coupling "
                     "between bodies has no place in it)");
  }
  const std::string sp = "/simulation_parameters/";
  const std::string hc = "/body1/hydro_coeffs/";
  db.bem_rho = h5.Scalar(sp + "rho");
  db.bem_g = h5.Scalar(sp + "g");
  if (!(db.bem_rho > 0.0) || !std::isfinite(db.bem_rho) || !(db.bem_g > 0.0) ||
      !std::isfinite(db.bem_g)) {
    throw InputError(path + ": rho = " + Num(db.bem_rho) + ", g = " +
                     Num(db.bem_g) + "; expected a density and gravity > 0");
  }
  // water_depth: a number, or text ('infinite') in some BEMIO versions
  try {
    db.water_depth = h5.Scalar(sp + "water_depth");
  } catch (const InputError&) {
    db.water_depth = std::numeric_limits<double>::infinity();
    db.notes.push_back(sp +
                       "water_depth is missing or not a number (some "
                       "BEMIO versions write 'infinite'): taken as deep water");
  }
  const double scaled = h5.Has(sp + "scaled") ? h5.Scalar(sp + "scaled") : 0.0;
  if (scaled != 0.0 && scaled != 1.0) {
    throw InputError(path + ": " + sp + "scaled = " + Num(scaled) +
                     "; expected 0 (normalised values) or 1 (dimensional)");
  }
  const std::vector<double> w = h5.Read(sp + "w").values;
  const hsize_t nf = w.size();
  if (nf == 0) {
    throw InputError(path + ": " + sp +
                     "w is empty; expected the "
                     "frequencies [rad/s]");
  }
  for (double x : w) {
    if (!(x > 0.0) || !std::isfinite(x)) {
      throw InputError(path + ": " + sp + "w holds " + Num(x) +
                       "; expected frequencies > 0 [rad/s]");
    }
  }
  const std::vector<double> a =
      h5.ReadShaped(hc + "added_mass/all", {6, 6, nf});
  const std::vector<double> b =
      h5.ReadShaped(hc + "radiation_damping/all", {6, 6, nf});
  // scaled 0: A = rho Abar, B = rho w Bbar, X = rho g Xbar, C = rho g Cbar
  const double rho = scaled == 0.0 ? db.bem_rho : 1.0;
  const double rho_g = scaled == 0.0 ? db.bem_rho * db.bem_g : 1.0;
  db.omega = w;
  db.added_mass.assign(nf, Matrix6d::Zero());
  db.damping.assign(nf, Matrix6d::Zero());
  for (hsize_t f = 0; f < nf; ++f) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const size_t k = (static_cast<size_t>(i) * 6 + j) * nf + f;
        if (!std::isfinite(a[k]) || !std::isfinite(b[k])) {
          throw InputError(path + ": added mass or damping (" +
                           std::to_string(i + 1) + ", " +
                           std::to_string(j + 1) + ") at w = " + Num(w[f]) +
                           " rad/s is not finite; expected finite values");
        }
        db.added_mass[f](i, j) = rho * a[k];
        db.damping[f](i, j) = (scaled == 0.0 ? rho * w[f] : 1.0) * b[k];
      }
    }
  }
  if (h5.Has(hc + "added_mass/inf_freq")) {
    const std::vector<double> ai =
        h5.ReadShaped(hc + "added_mass/inf_freq", {6, 6});
    Matrix6d m;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) m(i, j) = rho * ai[6 * i + j];
    }
    if (m.allFinite()) db.added_mass_infinite = m;
  }
  if (options.require_excitation || h5.Has(hc + "excitation/re")) {
    std::vector<double> dirs = h5.Read(sp + "wave_dir").values;
    const hsize_t nh = dirs.size();
    if (nh == 0) {
      throw InputError(path + ": " + sp +
                       "wave_dir is empty; expected the "
                       "headings [deg]");
    }
    for (double d : dirs) {
      if (!std::isfinite(d)) {
        throw InputError(path + ": " + sp + "wave_dir holds " + Num(d) +
                         "; expected finite headings [deg]");
      }
      db.headings.push_back(d * 3.14159265358979323846 / 180.0);
    }
    // a part (froude-krylov, scattering) that is not finite everywhere is
    // left out: BEMIO fills it with NaN when the BEM output had none
    auto finite = [&](const std::string& group) {
      for (const char* c : {"/re", "/im"}) {
        for (double v : h5.ReadShaped(hc + group + c, {6, nh, nf})) {
          if (!std::isfinite(v)) return false;
        }
      }
      return true;
    };
    auto take = [&](const std::string& group) {
      const std::vector<double> re =
          h5.ReadShaped(hc + group + "/re", {6, nh, nf});
      const std::vector<double> im =
          h5.ReadShaped(hc + group + "/im", {6, nh, nf});
      std::vector<std::vector<Vector6cd>> x(
          nh, std::vector<Vector6cd>(nf, Vector6cd::Zero()));
      for (int i = 0; i < 6; ++i) {
        for (hsize_t h = 0; h < nh; ++h) {
          for (hsize_t f = 0; f < nf; ++f) {
            const size_t k = (static_cast<size_t>(i) * nh + h) * nf + f;
            if (!std::isfinite(re[k]) || !std::isfinite(im[k])) {
              throw InputError(path + ": " + hc + group + " of mode " +
                               std::to_string(i + 1) + " at w = " + Num(w[f]) +
                               " rad/s is not finite; expected finite values");
            }
            x[h][f](i) = rho_g * std::complex<double>(re[k], im[k]);
          }
        }
      }
      return x;
    };
    db.excitation = take("excitation");
    for (const char* part : {"froude-krylov", "scattering"}) {
      const std::string group = std::string("excitation/") + part;
      if (!h5.Has(hc + group + "/re")) continue;
      if (!finite(group)) {
        db.notes.push_back(hc + group +
                           " holds NaN (not computed) and was "
                           "left out");
        continue;
      }
      (part[0] == 'f' ? db.excitation_froude_krylov
                      : db.excitation_scattering) = take(group);
    }
  }
  if (h5.Has(hc + "linear_restoring_stiffness")) {
    const std::vector<double> c =
        h5.ReadShaped(hc + "linear_restoring_stiffness", {6, 6});
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) db.hydrostatic(i, j) = rho_g * c[6 * i + j];
    }
    if (!db.hydrostatic.allFinite()) {
      throw InputError(path + ": " + hc +
                       "linear_restoring_stiffness is not "
                       "finite; expected a 6 x 6 matrix of numbers");
    }
    db.has_hydrostatic = true;
  } else if (options.require_hydrostatics) {
    throw InputError(path + ": no " + hc +
                     "linear_restoring_stiffness; "
                     "expected the hydrostatic stiffness");
  }
  bem_internal::SortFrequencies(&db, path);
  bem_internal::RescaleToCase(&db, options);
  bem_internal::MarkPresentEntries(&db);
  return db;
}

}  // namespace hydrofit
