cmake_minimum_required(VERSION 3.25)
project(ariadne VERSION 0.1.0 DESCRIPTION "Autonomous 3D digitalization of indoor environments" LANGUAGES CXX)

option(ARIADNE_BUILD_TESTS "Build the test suite" ON)
option(ARIADNE_BUILD_BENCH "Build the benchmarks" ON)
option(ARIADNE_WERROR "Treat warnings as errors (CI turns this on)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in one bin/ folder of the build tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(AriadneOptions)
include(AriadneDependencies)

# Where the shared data of the workplace (real scans) would be; tests skip when it is absent.
set(ARIADNE_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder holding data/real-scans")

ariadne_add_subdirectories(common)
if(EXISTS ${PROJECT_SOURCE_DIR}/idl/CMakeLists.txt)
  add_subdirectory(idl)
endif()
ariadne_add_subdirectories(components)

if(ARIADNE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ARIADNE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

ariadne_check_dependency_rule()
