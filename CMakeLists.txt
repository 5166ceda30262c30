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
list(FILTER HYDROFIT_SOURCES EXCLUDE REGEX "/src/(cli|python)/")
file(GLOB HYDROFIT_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cc)

include(GNUInstallDirs)

add_library(hydrofit ${HYDROFIT_SOURCES})
add_library(hydrofit::hydrofit ALIAS hydrofit)
# position-independent, so that a shared object (the Python module) can link
# the static library; Debian's GCC compiles position-independent executables
# by default, so the code the command runs is the same
set_target_properties(hydrofit PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hydrofit
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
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
# `hydrofit batch` under mpirun (src/cli/mpi_ranks.cc, docs/batch.md): Open
# MPI from Debian (libopenmpi-dev, openmpi-bin) when found; without it the
# command runs on one machine's threads and refuses to run as several ranks.
# Only the command links MPI: the library and the Python module do not.
option(HYDROFIT_WITH_MPI "hydrofit batch across the ranks of an MPI job" ON)
if(HYDROFIT_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(hydrofit_cli PRIVATE MPI::MPI_CXX)
    target_compile_definitions(hydrofit_cli PRIVATE HYDROFIT_HAVE_MPI=1)
  else()
    message(STATUS "MPI not found: hydrofit batch without mpirun "
                   "(Debian: libopenmpi-dev openmpi-bin)")
  endif()
endif()

# The Python module (src/python, docs/python.md): pybind11 (Debian
# pybind11-dev) for Debian's python3 (python3-numpy); built into
# build/python/hydrofit, so that PYTHONPATH=build/python imports it.
option(HYDROFIT_BUILD_PYTHON "Build the Python module" ON)
if(HYDROFIT_BUILD_PYTHON)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, with numpy
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG)
  if(Python_FOUND AND pybind11_FOUND)
    # NO_EXTRAS: no link-time optimisation of the module (its code is the
    # library's, already optimised; LTO only slowed the link)
    pybind11_add_module(_hydrofit NO_EXTRAS src/python/hydrofit_module.cc)
    target_link_libraries(_hydrofit PRIVATE hydrofit)
    set(HYDROFIT_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR}/python)
    set_target_properties(_hydrofit PROPERTIES
      LIBRARY_OUTPUT_DIRECTORY ${HYDROFIT_PYTHON_DIR}/hydrofit)
    configure_file(src/python/hydrofit/__init__.py
      ${HYDROFIT_PYTHON_DIR}/hydrofit/__init__.py COPYONLY)
    # installed where the interpreter looks under the prefix (Debian:
    # PREFIX/lib/python3.N/dist-packages)
    execute_process(COMMAND ${Python_EXECUTABLE} -c
      "import sysconfig; p = sysconfig.get_path('platlib'); print('lib/python%d.%d/%s' % (__import__('sys').version_info[:2] + ('dist-packages' if 'dist-packages' in p else 'site-packages',)))"
      OUTPUT_VARIABLE HYDROFIT_PYTHON_DEFAULT_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(HYDROFIT_PYTHON_INSTALL_DIR ${HYDROFIT_PYTHON_DEFAULT_DIR} CACHE STRING
      "Where the Python package is installed, relative to the prefix")
    install(TARGETS _hydrofit
      LIBRARY DESTINATION ${HYDROFIT_PYTHON_INSTALL_DIR}/hydrofit)
    install(FILES src/python/hydrofit/__init__.py
      DESTINATION ${HYDROFIT_PYTHON_INSTALL_DIR}/hydrofit)
  else()
    message(STATUS "pybind11 or Python 3 not found: no Python module "
                   "(Debian: pybind11-dev python3-dev python3-numpy)")
  endif()
endif()

# Installation: the library, its public headers, the command, the shipped
# data and a CMake package, so that another project does
#   find_package(hydrofit 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE hydrofit::hydrofit)
# (docs/api.md; examples/consumer is such a project, built by the tests
# against an installed prefix).
include(CMakePackageConfigHelpers)
set(HYDROFIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hydrofit)
install(TARGETS hydrofit EXPORT hydrofitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS hydrofit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/hydrofit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hydrofit/data)
install(EXPORT hydrofitTargets NAMESPACE hydrofit::
  DESTINATION ${HYDROFIT_CMAKE_DIR})
configure_package_config_file(cmake/hydrofitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hydrofitConfig.cmake
  INSTALL_DESTINATION ${HYDROFIT_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
# 0.x: a minor version may change the API
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/hydrofitConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hydrofitConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/hydrofitConfigVersion.cmake
  DESTINATION ${HYDROFIT_CMAKE_DIR})

if(HYDROFIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HYDROFIT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
