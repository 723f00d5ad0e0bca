cmake_minimum_required(VERSION 3.25)
project(Rampart VERSION 0.1.0 DESCRIPTION "Loads of dry granular flows on rigid barriers" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RAMPART_BUILD_TESTS "Build the doctest suite and the CLI checks" ${PROJECT_IS_TOP_LEVEL})
option(RAMPART_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(RAMPART_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(RAMPART_LONG_TESTS "Add the hour-long acceptance tests on the LIGGGHTS recordings (ctest -L long)" OFF)

include(cmake/RampartTarget.cmake)

find_package(fmt REQUIRED)

# Dependency arrows point one way: cli -> reports -> data -> design -> engine.
add_subdirectory(engine)
add_subdirectory(design)
add_subdirectory(data)
add_subdirectory(reports)
add_subdirectory(cli)
add_subdirectory(bench)

if(RAMPART_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
