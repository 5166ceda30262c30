// libFuzzer target: the fit-file reader (and the case and record files a fit
// names: the scratch folder has the bad-input catalogue's). InputError is
// the expected answer to a bad input; anything else is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path =
      hydrofit_fuzz::WriteInput("fuzz_fit.yaml", data, size);
  for (bool compare : {false, true}) {
    hydrofit::FitReadOptions options;
    options.allow_no_parameters = compare;
    options.allow_no_file = compare;
    try {
      hydrofit::ReadFitConfig(path, options);
    } catch (const hydrofit::InputError&) {
    }
  }
  return 0;
}
