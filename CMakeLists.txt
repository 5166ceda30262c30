cmake_minimum_required(VERSION 3.16)
project(hydrofit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HYDROFIT_BUILD_TESTS "Build the test suite" ON)
option(HYDROFIT_BUILD_BENCH "Build the benchmarks" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(glog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(LibLZMA REQUIRED)  # .xz-compressed records
# every JSON file read and written (src/io/json.h; Debian nlohmann-json3-dev)
find_package(nlohmann_json 3 REQUIRED)
# FFTW (single precision) fills the precomputed sea of commensurate
# frequencies; Debian ships it with pkg-config files only
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
# BEM databases from Capytaine (NetCDF) and WEC-Sim BEMIO (HDF5), through
# their C libraries (Debian: libnetcdf-dev, libhdf5-dev)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)

# One library per module folder (src/<module>/*.cc; src/cli is the front
# end); the core templates are instantiated for double and the Jet type
# inside src/core (see include/hydrofit/scalar.h).
file(GLOB HYDROFIT_SOURCES CONFIGURE_DEPENDS src/*/*.cc)
list(FILTER HYDROFIT_SOURCES EXCLUDE REGEX "/src/cli/")
file(GLOB HYDROFIT_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cc)

add_library(hydrofit ${HYDROFIT_SOURCES})
target_include_directories(hydrofit
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hydrofit PUBLIC Eigen3::Eigen Ceres::ceres glog::glog yaml-cpp
  LibLZMA::LibLZMA)
target_link_libraries(hydrofit PRIVATE PkgConfig::FFTW3F PkgConfig::NETCDF
  PkgConfig::HDF5 nlohmann_json::nlohmann_json)
target_compile_options(hydrofit PRIVATE -Wall -Wextra -Wno-unused-parameter)
# The core's instantiations: Dynamics::ComputeLoads is one large function
# full of small Jet and Eigen operations, and GCC's default inlining budgets
# (the unit's growth above all) leave thousands of them as out-of-line calls
# on 8-double vectors. Larger budgets there make a Jacobian of 8 parameters
# 3.5x faster (bench/fit_bench, BM_JacobianCost/8/1: 17.9 s -> 5.2 s, in one
# run) with the same arithmetic, so the same numbers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  file(GLOB HYDROFIT_CORE_INSTANTIATIONS CONFIGURE_DEPENDS
    src/core/instantiate_*.cc)
  set_source_files_properties(${HYDROFIT_CORE_INSTANTIATIONS} PROPERTIES
    COMPILE_OPTIONS "--param=inline-unit-growth=2000;--param=max-inline-insns-single=2000;--param=large-function-growth=2000;--param=large-function-insns=200000")
endif()
target_compile_definitions(hydrofit PUBLIC HYDROFIT_VERSION="${PROJECT_VERSION}")

add_executable(hydrofit_cli ${HYDROFIT_CLI_SOURCES})
set_target_properties(hydrofit_cli PROPERTIES OUTPUT_NAME hydrofit)
# one command-line grammar for every command (src/cli/command_line.h)
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(hydrofit_cli PRIVATE hydrofit CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_include_directories(hydrofit_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

if(HYDROFIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HYDROFIT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
