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

# The fuzz targets (fuzz/), a short run of each: 20 s per reader under
# libFuzzer with ASan and UBSan, built by clang into build/fuzz (scripts/
# setup.sh builds them when clang is present; skipped, exit 77, without it).
add_test(NAME FuzzSmoke
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --seconds 20
          --build ${PROJECT_BINARY_DIR}/fuzz --out ${PROJECT_BINARY_DIR}/fuzz-smoke)
set_tests_properties(FuzzSmoke PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
