// libFuzzer target: the WAMIT reader. The input is split at lines "=3=" and
// "=hst=" into the .1, .3 and .hst files of one database (parts missing are
// files missing); the reader is asked for the whole set and for the .1 alone.
// InputError is the expected answer; anything else is a finding.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_util.h"
#include "hydrofit/errors.h"
#include "hydrofit/hydro_database.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const fs::path base = hydrofit_fuzz::Scratch() / "fuzz_db";
  std::string parts[3];
  {
    const size_t p3 = text.find("\n=3=\n");
    const size_t ph = text.find("\n=hst=\n");
    const size_t end1 = std::min(p3, ph);
    parts[0] = text.substr(0, end1 == std::string::npos ? text.size() : end1);
    if (p3 != std::string::npos) {
      const size_t from = p3 + 5;
      const size_t to = ph != std::string::npos && ph > p3 ? ph : text.size();
      parts[1] = text.substr(from, to - from);
    }
    if (ph != std::string::npos) {
      const size_t from = ph + 7;
      const size_t to = p3 != std::string::npos && p3 > ph ? p3 : text.size();
      parts[2] = text.substr(from, to - from);
    }
  }
  const char* exts[3] = {".1", ".3", ".hst"};
  for (int i = 0; i < 3; ++i) {
    const std::string path = base.string() + exts[i];
    std::error_code ec;
    fs::remove(path, ec);
    if (i == 0 || !parts[i].empty()) {
      hydrofit_fuzz::WriteInput(base.filename().string() + exts[i],
                                reinterpret_cast<const uint8_t*>(parts[i].data()),
                                parts[i].size());
    }
  }
  for (bool all : {true, false}) {
    hydrofit::WamitOptions options;
    options.require_excitation = all;
    options.require_hydrostatics = all;
    try {
      hydrofit::ReadWamit(base.string(), options);
    } catch (const hydrofit::InputError&) {
    }
  }
  return 0;
}
