cmake_minimum_required(VERSION 3.20)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/VERSION VIBRO_VERSION LIMIT_COUNT 1)  # the one source
project(vibro VERSION ${VIBRO_VERSION} LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VIBRO_OPENMP "Parallelise the DEM step loop with OpenMP" ON)
option(VIBRO_NATIVE "Compile with -march=native (not for CI or binaries shared between machines)" OFF)
option(VIBRO_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(VIBRO_TESTS "Build the test suite" ON)
# The two verification binaries the workflow's LAMMPS cross-check runs (config crosscheck.tests:
# build/tests/lammps_two_body_test, lammps_shaken_bed_test; target vibro_crosscheck), built also
# with VIBRO_TESTS=OFF when GoogleTest is found. Without them the workflow reports them "not
# built" (rules/crosscheck_report.smk, docs/install.md).
option(VIBRO_CROSSCHECK "Build the cross-check binaries even with VIBRO_TESTS=OFF (needs GoogleTest)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Boost 1.74 REQUIRED)
# SHA-256 of inputs and run files (io/sha256.cpp): Debian's libssl-dev.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
if(VIBRO_OPENMP)
  find_package(OpenMP REQUIRED)
endif()

# Warnings for our own targets only.
add_library(vibro_warnings INTERFACE)
target_compile_options(vibro_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(VIBRO_WERROR)
  target_compile_options(vibro_warnings INTERFACE -Werror)
endif()
add_library(vibro_flags INTERFACE)
# sqrt without errno lets the compiler emit the instruction inline; results are unchanged.
# No contraction into fused multiply-adds: results then do not depend on the instruction set
# (the vectorised contact law runs AVX-512, AVX2 or SSE4.1 code by machine) and follow LAMMPS'
# own rounding on x86-64.
target_compile_options(vibro_flags INTERFACE -fno-math-errno -ffp-contract=off)
if(VIBRO_NATIVE)
  target_compile_options(vibro_flags INTERFACE -march=native)
endif()

# version.hpp from git describe, regenerated at every build (as LAMMPS does).
set(VIBRO_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(vibro_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${VIBRO_GENERATED_DIR}/vibro/version.hpp
          -DCXX_ID=${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}
          -DBUILD_FLAGS=${CMAKE_BUILD_TYPE}:openmp=${VIBRO_OPENMP}:native=${VIBRO_NATIVE}
          -P ${CMAKE_SOURCE_DIR}/tools/make_version.cmake
  BYPRODUCTS ${VIBRO_GENERATED_DIR}/vibro/version.hpp)

add_subdirectory(src)
if(VIBRO_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
elseif(VIBRO_CROSSCHECK)
  find_package(GTest)
  if(GTest_FOUND)
    add_subdirectory(tests)   # only the cross-check binaries (tests/CMakeLists.txt)
  else()
    message(WARNING "vibro: GoogleTest not found, so the cross-check binaries "
            "(lammps_two_body_test, lammps_shaken_bed_test) are not built; the workflow's "
            "LAMMPS cross-check will report them as not built. Install GoogleTest (Spack "
            "googletest, conda-forge gtest) or configure with -DVIBRO_CROSSCHECK=OFF "
            "(docs/install.md).")
  endif()
endif()
add_subdirectory(bench)
