// libFuzzer target: the batch-file reader and its CSV table of runs. The
// input is split at a line "=table=" into the batch file and the table file
// fuzz_runs.csv beside it (no such line: no table file, so a `table:` key
// names a missing file); the runs are then expanded as `hydrofit batch`
// expands them. InputError is the expected answer to a bad input; anything
// else is a finding.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_util.h"
#include "hydrofit/batch.h"
#include "hydrofit/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t split = text.find("\n=table=\n");
  const std::string batch =
      split == std::string::npos ? text : text.substr(0, split + 1);
  const std::string path = hydrofit_fuzz::WriteInput(
      "fuzz_batch.yaml", reinterpret_cast<const uint8_t*>(batch.data()),
      batch.size());
  const std::filesystem::path table =
      hydrofit_fuzz::Scratch() / "fuzz_runs.csv";
  std::error_code ec;
  std::filesystem::remove(table, ec);
  if (split != std::string::npos) {
    const std::string rows = text.substr(split + 9);
    hydrofit_fuzz::WriteInput(table.filename().string(),
                              reinterpret_cast<const uint8_t*>(rows.data()),
                              rows.size());
  }
  try {
    const hydrofit::BatchConfig config = hydrofit::ReadBatchConfig(path);
    const size_t keys = hydrofit::BatchKeys(config).size();
    for (const auto& run : hydrofit::BatchRuns(config)) {
      // every run has a value per key (RunBatch indexes them so)
      if (run.size() != keys) __builtin_trap();
    }
  } catch (const hydrofit::InputError&) {
  }
  return 0;
}
