// libFuzzer target: the record readers (delimited text, OpenFAST .out, and
// either of them xz-compressed: the format is told from the content, so one
// target covers all). InputError is the expected answer; anything else is a
// finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path =
      hydrofit_fuzz::WriteInput("fuzz_record.csv", data, size);
  try {
    hydrofit::ReadRecord(path);
  } catch (const hydrofit::InputError&) {
  }
  return 0;
}
