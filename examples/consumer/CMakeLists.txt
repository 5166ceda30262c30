# A program built against an installed hydrofit (docs/api.md):
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-consumer
cmake_minimum_required(VERSION 3.16)
project(hydrofit_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(hydrofit 0.1 REQUIRED)

add_executable(heave_stats heave_stats.cc)
target_link_libraries(heave_stats PRIVATE hydrofit::hydrofit)
