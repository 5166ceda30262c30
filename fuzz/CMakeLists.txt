# The fuzz targets (issue 17): libFuzzer with AddressSanitizer and
# UndefinedBehaviorSanitizer (float-cast-overflow included) over the input
# readers, built on their own by clang from the readers' sources (not the
# whole library: its Jet instantiations take half an hour under ASan).
# scripts/fuzz.sh configures, builds and runs them; docs/errors.md says how.
cmake_minimum_required(VERSION 3.16)
project(hydrofit_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (configure with "
                      "-DCMAKE_CXX_COMPILER=clang++)")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(glog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(LibLZMA REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(SANITIZE -fsanitize=address,undefined,float-cast-overflow
             -fno-sanitize-recover=all -fno-omit-frame-pointer)
# the readers and what they call (the names of enumerations, the channel
# maps of records, the JSON numbers of the batch reader's messages)
add_library(hydrofit_readers STATIC
  ${ROOT}/src/io/batch_reader.cc
  ${ROOT}/src/io/case_reader.cc
  ${ROOT}/src/io/case_writer.cc
  ${ROOT}/src/io/fit_reader.cc
  ${ROOT}/src/io/json.cc
  ${ROOT}/src/io/record_reader.cc
  ${ROOT}/src/io/text_util.cc
  ${ROOT}/src/io/yaml_tree.cc
  ${ROOT}/src/io/yaml_read.cc
  ${ROOT}/src/bem/wamit_reader.cc
  ${ROOT}/src/bem/bem_common.cc
  ${ROOT}/src/bem/nemoh_reader.cc
  ${ROOT}/src/bem/capytaine_reader.cc
  ${ROOT}/src/bem/bemio_reader.cc
  ${ROOT}/src/waves/linear_wave_field.cc
  ${ROOT}/src/waves/spectra.cc
  ${ROOT}/src/waves/dispersion.cc
  ${ROOT}/src/signal/channel_map.cc
  ${ROOT}/src/util/format.cc)
target_include_directories(hydrofit_readers
  PUBLIC ${ROOT}/include ${ROOT}/src)
target_link_libraries(hydrofit_readers PUBLIC Eigen3::Eigen glog::glog
  yaml-cpp LibLZMA::LibLZMA PkgConfig::NETCDF PkgConfig::HDF5
  nlohmann_json::nlohmann_json)
target_compile_options(hydrofit_readers PUBLIC -g -O1 ${SANITIZE}
  -fsanitize=fuzzer-no-link)
target_compile_definitions(hydrofit_readers PUBLIC
  HYDROFIT_VERSION="fuzz" HYDROFIT_SOURCE_DIR="${ROOT}")

foreach(target case_reader_fuzz fit_reader_fuzz record_reader_fuzz
               wamit_reader_fuzz nemoh_reader_fuzz batch_reader_fuzz)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE hydrofit_readers)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${SANITIZE})
endforeach()
