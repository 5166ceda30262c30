find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file (tests/<module>_test.cc), each test case
# registered with CTest, each with a timeout of HYDROFIT_TEST_TIMEOUT
# seconds (scripts/sanitize.sh raises it: under ASan and UBSan the docs'
# commands take over 600 s).
set(HYDROFIT_TEST_TIMEOUT 600 CACHE STRING "Timeout of each test [s]")
file(GLOB HYDROFIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(test_source ${HYDROFIT_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE hydrofit GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json)
  target_include_directories(${test_name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${test_name} PRIVATE
    HYDROFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HYDROFIT_CLI="$<TARGET_FILE:hydrofit_cli>")
  add_dependencies(${test_name} hydrofit_cli)
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${HYDROFIT_TEST_TIMEOUT})
endforeach()

# cli_test reads the NetCDF time series of simulate --netcdf itself
target_link_libraries(cli_test PRIVATE PkgConfig::NETCDF)

# The Python module: tests/python under pytest (Debian python3-pytest),
# importing the module from build/python
if(TARGET _hydrofit)
  add_test(NAME PythonModule
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(PythonModule PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;HYDROFIT_CLI=$<TARGET_FILE:hydrofit_cli>;HYDROFIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The installed package: cmake --install into a temporary prefix, the
# consumer example (examples/consumer) built against it with find_package,
# its numbers equal to the installed command's
option(HYDROFIT_TEST_INSTALL "Test the installed package" ON)
if(HYDROFIT_TEST_INSTALL)
  set(HYDROFIT_TEST_PYTHON "")
  if(TARGET _hydrofit)
    set(HYDROFIT_TEST_PYTHON ${Python_EXECUTABLE})
  endif()
  add_test(NAME InstallConsumer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh
            ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${HYDROFIT_TEST_PYTHON})
  set_tests_properties(InstallConsumer PROPERTIES TIMEOUT 900)
endif()

# hydrofit batch (and fit) under mpirun -np 2 on localhost equals the serial
# batch (fit) (issue 16), when the command was built with MPI and mpiexec is there (the
# tables are compared by python3's csv and json modules)
find_program(HYDROFIT_TEST_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE AND HYDROFIT_TEST_PYTHON3)
  add_test(NAME MpiBatch
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_batch_test.sh
            $<TARGET_FILE:hydrofit_cli> ${MPIEXEC_EXECUTABLE}
            ${PROJECT_SOURCE_DIR} ${HYDROFIT_TEST_PYTHON3})
  set_tests_properties(MpiBatch PROPERTIES TIMEOUT 600)
  # and hydrofit fit's records shared among 2 ranks equals the serial fit
  add_test(NAME MpiFit
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_fit_test.sh
            $<TARGET_FILE:hydrofit_cli> ${MPIEXEC_EXECUTABLE}
            ${PROJECT_SOURCE_DIR} ${HYDROFIT_TEST_PYTHON3})
  set_tests_properties(MpiFit PROPERTIES TIMEOUT 600)
endif()

# A command built without MPI refuses to run as one of several ranks (each
# would run the whole command into one DIR): the launcher's environment
# alone, no mpirun needed
if(NOT MPI_CXX_FOUND)
  add_test(NAME NoMpiRefusesToRunAsRanks
    COMMAND ${CMAKE_COMMAND} -E env OMPI_COMM_WORLD_SIZE=2
            $<TARGET_FILE:hydrofit_cli> batch
            ${PROJECT_SOURCE_DIR}/data/issc_tlp/batch_seeds.yaml
            --out ${CMAKE_CURRENT_BINARY_DIR}/no_mpi_never_written)
  set_tests_properties(NoMpiRefusesToRunAsRanks PROPERTIES
    PASS_REGULAR_EXPRESSION "started as one of 2 ranks of an MPI job, but this hydrofit was built without MPI")
endif()

# The fuzz targets (fuzz/), a short run of each: 20 s per reader under
# libFuzzer with ASan and UBSan, built by clang into build/fuzz (scripts/
# setup.sh builds them when clang is present; skipped, exit 77, without it).
add_test(NAME FuzzSmoke
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --seconds 20
          --build ${PROJECT_BINARY_DIR}/fuzz --out ${PROJECT_BINARY_DIR}/fuzz-smoke)
set_tests_properties(FuzzSmoke PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
