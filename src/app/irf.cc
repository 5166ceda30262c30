// The irf job.

#include "hydrofit/irf.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/model.h"
#include "hydrofit/output.h"
#include "io/json.h"
#include "io/output_json.h"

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
  // the taper's settings are checked before any work, with or without
  // --state-space (the command line checks them too; a library caller
  // gets the same refusal)
  if (!(o.tau_max > 0.0) || !std::isfinite(o.tau_max)) {
    throw InputError("hydrofit irf: --tau-max = " +
                     json::NumberText(o.tau_max) + " s; expected tau_max > 0");
  }
  if (!(o.taper_fraction > 0.0) || o.taper_fraction > 1.0) {
    throw InputError("hydrofit irf: --taper-fraction = " +
                     json::NumberText(o.taper_fraction) +
                     "; expected 0 < taper_fraction <= 1");
  }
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
    if (o.tau_max > extent + 1e-9) {
      throw InputError("hydrofit irf: --tau-max = " +
                       json::NumberText(o.tau_max) +
                       " s; expected 0 < tau_max <= the kernel extent " +
                       json::NumberText(extent) + " s (--extent)");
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
    const auto numbers = [](const std::array<double, 6>& a) {
      return json::Numbers(std::vector<double>(a.begin(), a.end()));
    };
    json::Json js = {
        {"hydrofit_version", HYDROFIT_VERSION},
        {"database", o.database},
        {"database_format", db.format},
        {"database_notes", db.notes},
        {"files_read", db.files_read},
        {"rho_kg_m3", json::Number(db.rho)},
        {"g_m_s2", json::Number(db.g)},
        {"ulen_m", json::Number(db.ulen)},
        {"point_m", json::Numbers(o.point)},
        {"kernel_dt_s", json::Number(k.dt)},
        {"kernel_extent_s", json::Number(k.tau.back())},
        {"integration", k.metadata.integration},
        {"tail", k.metadata.tail},
        {"low_frequency", k.metadata.low_frequency},
        {"tail_share", numbers(k.metadata.tail_share)},
        {"added_mass_infinite_ogilvie", json::Matrix(k.added_mass_infinite)},
        {"added_mass_infinite_ogilvie_std",
         json::Matrix(k.added_mass_infinite_std)}};
    if (k.added_mass_infinite_database) {
      js["added_mass_infinite_database"] =
          json::Matrix(*k.added_mass_infinite_database);
      js["added_mass_infinite_relative_difference"] =
          json::Matrix(*k.added_mass_infinite_relative_difference);
    } else {
      js["added_mass_infinite_database"] = nullptr;
    }
    js["reconstruction_max_error"] = {
        {"added_mass", json::Matrix(r.check.added_mass_max_error)},
        {"damping", json::Matrix(r.check.damping_max_error)}};
    if (r.realization) {
      const KernelRealization& ss = *r.realization;
      json::Json entries = json::Json::array();
      for (const RealizedEntry& en : ss.entries) {
        entries.push_back({{"entry", "L" + PairName(en.row, en.col)},
                           {"order", en.order},
                           {"error", json::Number(en.error)},
                           {"spectral_radius", json::Number(en.spectral_radius)},
                           {"reflected", en.reflected}});
      }
      js["state_space"] = {
          {"tau_max_s", json::Number(o.tau_max)},
          {"taper_fraction", json::Number(o.taper_fraction)},
          {"dt_s", json::Number(ss.dt)},
          {"tolerance", json::Number(ss.tolerance)},
          {"max_order", ss.max_order},
          {"total_order", ss.total_order},
          {"max_error", json::Number(ss.max_error)},
          {"hankel",
           {{"rows", ss.hankel_rows},
            {"columns", ss.hankel_cols},
            {"column_stride", ss.hankel_stride},
            {"lags", ss.markov_count}}},
          {"entries", std::move(entries)},
          {"orders", json::Matrix(ss.orders.cast<double>())},
          {"passivity",
           {{"min_damping", numbers(ss.min_damping)},
            {"min_damping_omega_rad_s", numbers(ss.min_damping_omega)},
            {"min_damping_sampled_kernel", numbers(ss.min_damping_exact)}}}};
    }
    js["kernel_decay_at_tau_max"] = {
        {"tau_max_s", json::Number(o.tau_max)},
        {"taper_fraction", json::Number(o.taper_fraction)},
        {"ratio", json::Numbers(r.kernel_decay)}};
    js["passivity"] = PassivityJson(r.passivity);
    std::vector<std::string> warnings = k.metadata.warnings;
    warnings.insert(warnings.end(), r.kernel_decay_notes.begin(),
                    r.kernel_decay_notes.end());
    warnings.insert(warnings.end(), r.passivity_warnings.begin(),
                    r.passivity_warnings.end());
    if (r.realization) {
      warnings.insert(warnings.end(), r.realization->warnings.begin(),
                      r.realization->warnings.end());
    }
    js["warnings"] = warnings;
    WriteFileAtomically(r.summary_path, json::Dump(js));
  }
  directory_lock.Publish();  // the set is complete
  return r;
}

}  // namespace hydrofit
