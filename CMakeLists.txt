# dsloc: a deterministic 2D simulation test bench and the discrete-status localization library
# of Lee & Chung (2006). Layers (arrows are the only allowed links; README.md, Architecture):
#   core <- robots <- sim <- scenarios <- tools;  core <- core/io;  sim <- sim/render
cmake_minimum_required(VERSION 3.25)
project(dsloc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DSLOC_WERROR "Treat compiler warnings as errors" OFF)
option(DSLOC_BUILD_TESTS "Build the unit tests" ON)
option(DSLOC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DSLOC_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (needs -fsanitize=fuzzer: clang)"
       OFF)
set(DSLOC_DATASETS_DIR "${CMAKE_SOURCE_DIR}/../shared/datasets" CACHE PATH
    "Folder holding carmen/*.log.gz; tests that need it report a skip when it is missing")

# Determinism: no fused multiply-add contraction, never fast-math (README.md, Determinism).
add_compile_options(-ffp-contract=off -fno-fast-math)

# Warnings from one place: every dsloc target links dsloc_warnings.
add_library(dsloc_warnings INTERFACE)
target_compile_options(dsloc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Woverloaded-virtual -Wimplicit-fallthrough
                       $<$<BOOL:${DSLOC_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(PkgConfig REQUIRED)
find_package(box2d 2.4 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(pugixml REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(DslocLibrary)

add_subdirectory(core)
add_subdirectory(robots)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(tools)
include(DslocInstall)

if(DSLOC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
