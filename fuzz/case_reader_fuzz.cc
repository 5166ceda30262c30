// libFuzzer target: the case reader (YAML case files, with bases). Every
// input must end in a case or an InputError; anything else (a crash, a
// sanitizer report, another exception, a hang) is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "hydrofit/case_io.h"
#include "hydrofit/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // as a file in the scratch folder, so that `base:` can name its cases
  const std::string source =
      (hydrofit_fuzz::Scratch() / "fuzz_case.yaml").string();
  try {
    const hydrofit::CaseConfig c = hydrofit::ParseCase(
        std::string(reinterpret_cast<const char*>(data), size), source);
    // what was read must write back and read again
    hydrofit::ParseCase(hydrofit::WriteCaseYaml(c), source);
  } catch (const hydrofit::InputError&) {
  }
  return 0;
}
