// libFuzzer target: the NEMOH reader. The input is split at lines "=rad=",
// "=exc=" and "=kh=" into a run's Nemoh.cal, Results/RadiationCoefficients.tec,
// Results/ExcitationForce.tec and Mesh/KH.dat (parts missing are files
// missing); the reader is asked for the run with and without its excitation
// and hydrostatics required. InputError is the expected answer; anything
// else is a finding.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_util.h"
#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const fs::path run = hydrofit_fuzz::Scratch() / "fuzz_nemoh";
  std::error_code ec;
  fs::remove_all(run, ec);
  fs::create_directories(run / "Results");
  fs::create_directories(run / "Mesh");
  const char* markers[3] = {"\n=rad=\n", "\n=exc=\n", "\n=kh=\n"};
  const fs::path files[4] = {
      run / "Nemoh.cal", run / "Results" / "RadiationCoefficients.tec",
      run / "Results" / "ExcitationForce.tec", run / "Mesh" / "KH.dat"};
  // part k runs from after marker k-1 (the start for k = 0) to the next
  // marker found after it
  size_t from = 0;
  for (int k = 0; k < 4; ++k) {
    if (k > 0) {
      const size_t at = text.find(markers[k - 1], from);
      if (at == std::string::npos) break;
      from = at + std::string(markers[k - 1]).size();
    }
    size_t to = text.size();
    for (int j = k; j < 3; ++j) {
      const size_t at = text.find(markers[j], from);
      if (at != std::string::npos && at < to) to = at;
    }
    std::ofstream(files[k], std::ios::binary) << text.substr(from, to - from);
  }
  for (bool all : {true, false}) {
    hydrofit::WamitOptions options;
    options.require_excitation = all;
    options.require_hydrostatics = all;
    try {
      hydrofit::ReadNemoh(run.string(), options);
    } catch (const hydrofit::InputError&) {
    }
  }
  return 0;
}
