// Shared by the fuzz targets: a scratch folder of this process holding the
// files the inputs may name (a case, a record, a small database), and the
// writing of an input into it.

#ifndef HYDROFIT_FUZZ_FUZZ_UTIL_H_
#define HYDROFIT_FUZZ_FUZZ_UTIL_H_

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace hydrofit_fuzz {

// HYDROFIT_SOURCE_DIR/relative
inline std::string Source(const std::string& relative) {
  return std::string(HYDROFIT_SOURCE_DIR) + "/" + relative;
}

// temp/hydrofit_fuzz_PID: the tests' bad-input folder copied (cases,
// records, a fit), and the tiny database of tests/data/bem; removed at exit
inline const std::filesystem::path& Scratch() {
  namespace fs = std::filesystem;
  struct Dir {
    fs::path path;
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Dir dir = [] {
    Dir d{fs::temp_directory_path() /
          ("hydrofit_fuzz_" + std::to_string(::getpid()))};
    fs::create_directories(d.path);
    fs::copy(Source("tests/data/bad_inputs"), d.path,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    for (const char* ext : {".1", ".3", ".hst"}) {
      fs::copy_file(Source(std::string("tests/data/bem/tiny") + ext),
                    d.path / (std::string("tiny") + ext),
                    fs::copy_options::overwrite_existing);
    }
    return d;
  }();
  return dir.path;
}

// Writes the input to Scratch()/name and returns the path.
inline std::string WriteInput(const std::string& name, const uint8_t* data,
                              size_t size) {
  const std::string path = (Scratch() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data),
            static_cast<std::streamsize>(size));
  return path;
}

}  // namespace hydrofit_fuzz

#endif  // HYDROFIT_FUZZ_FUZZ_UTIL_H_
