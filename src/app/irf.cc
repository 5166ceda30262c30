// The irf job.

#include "hydrofit/irf.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/model.h"
#include "hydrofit/output.h"

namespace hydrofit {

namespace {

// Units of entry (i, j) of a kernel, added mass and damping matrix.
std::string LengthPower(int i, int j) {
  const int n = (i >= 3) + (j >= 3);
  return n == 0 ? "" : (n == 1 ? " m" : " m^2");
}

std::string PairName(int i, int j) {
  return std::to_string(i + 1) + std::to_string(j + 1);
}

}  // namespace

IrfResult RunIrf(const IrfOptions& o) {
  HydroDatabase db = ReadHydroDatabase(o.database, o.format, o.wamit);
  if (o.point.norm() > 0.0) db = TransferToPoint(db, o.point);
  // the output directory before the work, so that an unusable --out is
  // reported before the kernel is computed
  MakeDirectories(o.out_dir);
  // one run at a time in this directory (another is refused, not mixed in)
  DirectoryLock directory_lock(o.out_dir, "irf");
  IrfResult r;
  r.database_format = db.format;
  r.database_notes = db.notes;
  r.kernel = ComputeRadiationKernel(db, o.kernel);
  r.check = CheckReconstruction(db, r.kernel);
  // how far the kernel has decayed where --tau-max would cut it
  r.kernel_decay = KernelDecayAtTauMax(r.kernel.kernel, r.kernel.dt,
                                       o.tau_max, o.taper_fraction);
  r.kernel_decay_notes =
      KernelDecayNotes(r.kernel_decay, o.tau_max, o.taper_fraction);
  // is the memory passive cut there?
  r.passivity = CheckKernelPassivity(
      r.kernel.kernel, r.kernel.dt, o.tau_max, o.taper_fraction,
      db.omega.empty() ? 0.0 : *std::max_element(db.omega.begin(), db.omega.end()));
  r.passivity_warnings = KernelPassivityWarnings(r.passivity);
  std::vector<Matrix6d> tapered;
  if (o.state_space) {
    const double extent = r.kernel.tau.back();
    if (!(o.tau_max > 0.0) || o.tau_max > extent + 1e-9) {
      throw InputError("hydrofit irf: --tau-max = " + JsonNumber(o.tau_max) +
                       " s; expected 0 < tau_max <= the kernel extent " +
                       JsonNumber(extent) + " s (--extent)");
    }
    if (!(o.taper_fraction > 0.0) || o.taper_fraction > 1.0) {
      throw InputError("hydrofit irf: --taper-fraction = " +
                       JsonNumber(o.taper_fraction) +
                       "; expected 0 < taper_fraction <= 1");
    }
    tapered.resize(r.kernel.kernel.size());
    for (size_t n = 0; n < tapered.size(); ++n) {
      tapered[n] = KernelTaper(r.kernel.tau[n], o.tau_max, o.taper_fraction) *
                   r.kernel.kernel[n];
    }
    r.realization = RealizeKernel(tapered, r.kernel.dt, o.realization);
  }

  // the pairs the database gives (after a transfer, those that can be
  // non-zero)
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      if (db.pair_present[i][j]) pairs.emplace_back(i, j);
    }
  }

  const std::filesystem::path dir(o.out_dir);
  r.kernel_path = (dir / "kernel.csv").string();
  r.reconstruction_path = (dir / "reconstruction.csv").string();
  r.summary_path = (dir / "irf.json").string();
  if (r.realization) {
    r.state_space_path = (dir / "state_space.csv").string();
    const KernelRealization& ss = *r.realization;
    const std::vector<Matrix6d> approx = RealizedKernel(
        ss, tapered[0], static_cast<int>(tapered.size()));
    std::ostringstream os;
    os.precision(10);
    os << "tau [s]";
    for (const RealizedEntry& e : ss.entries) {
      const std::string p = PairName(e.row, e.col);
      const std::string u = LengthPower(e.row, e.col);
      os << ",L" << p << "_tapered [kg" << u << "/s^2],L" << p
         << "_state_space [kg" << u << "/s^2]";
    }
    os << "\n";
    for (size_t n = 0; n < tapered.size(); ++n) {
      os << r.kernel.tau[n];
      for (const RealizedEntry& e : ss.entries) {
        os << "," << tapered[n](e.row, e.col) + 0.0 << ","
           << approx[n](e.row, e.col) + 0.0;
      }
      os << "\n";
    }
    WriteFileAtomically(r.state_space_path, os.str());
  }

  {
    std::ostringstream os;
    os.precision(10);
    os << "tau [s]";
    for (const auto& [i, j] : pairs) {
      os << ",L" << PairName(i, j) << " [kg" << LengthPower(i, j) << "/s^2]";
    }
    os << "\n";
    for (size_t n = 0; n < r.kernel.tau.size(); ++n) {
      os << r.kernel.tau[n];
      for (const auto& [i, j] : pairs) os << "," << r.kernel.kernel[n](i, j) + 0.0;
      os << "\n";
    }
    WriteFileAtomically(r.kernel_path, os.str());
  }
  {
    std::ostringstream os;
    os.precision(10);
    os << "omega [rad/s],period [s]";
    for (const auto& [i, j] : pairs) {
      const std::string p = PairName(i, j), u = LengthPower(i, j);
      os << ",A" << p << "_database [kg" << u << "],A" << p << "_kernel [kg"
         << u << "],A" << p << "_error [-],B" << p << "_database [kg" << u
         << "/s],B" << p << "_kernel [kg" << u << "/s],B" << p
         << "_error [-]";
    }
    os << "\n";
    const ReconstructionCheck& c = r.check;
    for (size_t f = 0; f < c.database.omega.size(); ++f) {
      const double w = c.database.omega[f];
      os << w << "," << 2.0 * 3.14159265358979323846 / w;
      for (const auto& [i, j] : pairs) {
        os << "," << c.database.added_mass[f](i, j) << ","
           << c.reconstructed.added_mass[f](i, j) << ","
           << c.added_mass_error[f](i, j) << "," << c.database.damping[f](i, j)
           << "," << c.reconstructed.damping[f](i, j) << ","
           << c.damping_error[f](i, j);
      }
      os << "\n";
    }
    WriteFileAtomically(r.reconstruction_path, os.str());
  }
  {
    const RadiationKernel& k = r.kernel;
    std::ostringstream js;
    auto matrix = [&](const Matrix6d& a) {
      js << "[";
      for (int i = 0; i < 6; ++i) {
        js << (i ? ", " : "") << "[";
        for (int j = 0; j < 6; ++j) js << (j ? ", " : "") << JsonNumber(a(i, j));
        js << "]";
      }
      js << "]";
    };
    js << "{\n  \"hydrofit_version\": \"" << HYDROFIT_VERSION << "\",\n";
    js << "  \"database\": \"" << JsonEscape(o.database) << "\",\n";
    js << "  \"database_format\": \"" << JsonEscape(db.format) << "\",\n";
    js << "  \"database_notes\": [";
    for (size_t i = 0; i < db.notes.size(); ++i) {
      js << (i ? ", " : "") << "\"" << JsonEscape(db.notes[i]) << "\"";
    }
    js << "],\n";
    js << "  \"files_read\": [";
    for (size_t i = 0; i < db.files_read.size(); ++i) {
      js << (i ? ", " : "") << "\"" << JsonEscape(db.files_read[i]) << "\"";
    }
    js << "],\n";
    js << "  \"rho_kg_m3\": " << JsonNumber(db.rho) << ", \"g_m_s2\": "
       << JsonNumber(db.g) << ", \"ulen_m\": " << JsonNumber(db.ulen) << ",\n";
    js << "  \"point_m\": [" << JsonNumber(o.point.x()) << ", "
       << JsonNumber(o.point.y()) << ", " << JsonNumber(o.point.z()) << "],\n";
    js << "  \"kernel_dt_s\": " << JsonNumber(k.dt) << ",\n";
    js << "  \"kernel_extent_s\": " << JsonNumber(k.tau.back()) << ",\n";
    js << "  \"integration\": \"" << JsonEscape(k.metadata.integration)
       << "\",\n";
    js << "  \"tail\": \"" << JsonEscape(k.metadata.tail) << "\",\n";
    js << "  \"low_frequency\": \"" << JsonEscape(k.metadata.low_frequency)
       << "\",\n";
    js << "  \"tail_share\": [";
    for (int i = 0; i < 6; ++i) {
      js << (i ? ", " : "") << JsonNumber(k.metadata.tail_share[i]);
    }
    js << "],\n  \"added_mass_infinite_ogilvie\": ";
    matrix(k.added_mass_infinite);
    js << ",\n  \"added_mass_infinite_ogilvie_std\": ";
    matrix(k.added_mass_infinite_std);
    js << ",\n  \"added_mass_infinite_database\": ";
    if (k.added_mass_infinite_database) {
      matrix(*k.added_mass_infinite_database);
      js << ",\n  \"added_mass_infinite_relative_difference\": ";
      matrix(*k.added_mass_infinite_relative_difference);
    } else {
      js << "null";
    }
    js << ",\n  \"reconstruction_max_error\": {\"added_mass\": ";
    matrix(r.check.added_mass_max_error);
    js << ", \"damping\": ";
    matrix(r.check.damping_max_error);
    js << "},\n";
    if (r.realization) {
      const KernelRealization& ss = *r.realization;
      js << "  \"state_space\": {\"tau_max_s\": " << JsonNumber(o.tau_max)
         << ", \"taper_fraction\": " << JsonNumber(o.taper_fraction)
         << ", \"dt_s\": " << JsonNumber(ss.dt)
         << ", \"tolerance\": " << JsonNumber(ss.tolerance)
         << ", \"max_order\": " << ss.max_order
         << ", \"total_order\": " << ss.total_order
         << ", \"max_error\": " << JsonNumber(ss.max_error)
         << ",\n    \"hankel\": {\"rows\": " << ss.hankel_rows
         << ", \"columns\": " << ss.hankel_cols
         << ", \"column_stride\": " << ss.hankel_stride
         << ", \"lags\": " << ss.markov_count << "},\n    \"entries\": [";
      for (size_t e = 0; e < ss.entries.size(); ++e) {
        const RealizedEntry& en = ss.entries[e];
        js << (e ? ", " : "") << "\n      {\"entry\": \"L"
           << PairName(en.row, en.col) << "\", \"order\": " << en.order
           << ", \"error\": " << JsonNumber(en.error)
           << ", \"spectral_radius\": " << JsonNumber(en.spectral_radius)
           << ", \"reflected\": " << (en.reflected ? "true" : "false") << "}";
      }
      js << "],\n    \"orders\": [";
      for (int i = 0; i < 6; ++i) {
        js << (i ? ", " : "") << "[";
        for (int j = 0; j < 6; ++j) js << (j ? ", " : "") << ss.orders(i, j);
        js << "]";
      }
      js << "],\n    \"passivity\": {\"min_damping\": [";
      for (int i = 0; i < 6; ++i) {
        js << (i ? ", " : "") << JsonNumber(ss.min_damping[i]);
      }
      js << "], \"min_damping_omega_rad_s\": [";
      for (int i = 0; i < 6; ++i) {
        js << (i ? ", " : "") << JsonNumber(ss.min_damping_omega[i]);
      }
      js << "], \"min_damping_sampled_kernel\": [";
      for (int i = 0; i < 6; ++i) {
        js << (i ? ", " : "") << JsonNumber(ss.min_damping_exact[i]);
      }
      js << "]}},\n";
    }
    const Vector6d& decay = r.kernel_decay;
    js << "  \"kernel_decay_at_tau_max\": {\"tau_max_s\": "
       << JsonNumber(o.tau_max)
       << ", \"taper_fraction\": " << JsonNumber(o.taper_fraction)
       << ", \"ratio\": [";
    for (int i = 0; i < 6; ++i) {
      js << (i ? ", " : "") << JsonNumber(decay(i));
    }
    js << "]},\n";
    js << "  \"passivity\": " << PassivityJson(r.passivity) << ",\n";
    std::vector<std::string> warnings = k.metadata.warnings;
    warnings.insert(warnings.end(), r.kernel_decay_notes.begin(),
                    r.kernel_decay_notes.end());
    warnings.insert(warnings.end(), r.passivity_warnings.begin(),
                    r.passivity_warnings.end());
    if (r.realization) {
      warnings.insert(warnings.end(), r.realization->warnings.begin(),
                      r.realization->warnings.end());
    }
    js << "  \"warnings\": [";
    for (size_t i = 0; i < warnings.size(); ++i) {
      js << (i ? ", " : "") << "\n    \"" << JsonEscape(warnings[i]) << "\"";
    }
    js << "]\n}\n";
    WriteFileAtomically(r.summary_path, js.str());
  }
  directory_lock.Publish();  // the set is complete
  return r;
}

}  // namespace hydrofit
