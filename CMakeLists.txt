# GRANULAR-STRIBECK: a LAMMPS plugin package with the pair style gran/hertz/history/stribeck
#
#   cmake -S . -B build                       # obtains and builds a stock LAMMPS 4Feb2025
#   cmake -S . -B build -D LAMMPS_SOURCE_DIR=<lammps>/src -D LAMMPS_BINARY_DIR=<its build>
#   cmake --build build && ctest --test-dir build

cmake_minimum_required(VERSION 3.16)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not allowed: use a build folder, e.g. "
    "cmake -S . -B build (and remove the CMakeCache.txt and CMakeFiles written here)")
endif()

project(granular_stribeck VERSION 0.1.0 LANGUAGES C CXX)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

set(LAMMPS_SOURCE_DIR "" CACHE PATH
  "src/ folder of the LAMMPS that will load the plugin (empty: build a stock LAMMPS)")
set(LAMMPS_BINARY_DIR "" CACHE PATH
  "build folder of that LAMMPS, holding liblammps.so and lmp (needed for the tests)")
option(GRANULAR_STRIBECK_TESTS "Build the tests" ON)
option(GRANULAR_STRIBECK_NATIVE "Build the plugin for the CPU of this machine \
(-march=native: AVX2/AVX-512 where it has them), as cluster builds do" OFF)
option(GRANULAR_STRIBECK_SANITIZE "Build the plugin and the tests with \
-fsanitize=address,undefined (LAMMPS stays unsanitized; make test-asan)" OFF)

# integer sizes: must be those of the LAMMPS that loads the plugin (as in LAMMPS'
# examples/plugins/LAMMPSInterfacePlugin.cmake); default: what LAMMPS_BINARY_DIR was
# configured with, else LAMMPS' own default smallbig
set(_sizes_default smallbig)
set(_sizes_of_build "")
if(LAMMPS_BINARY_DIR AND EXISTS ${LAMMPS_BINARY_DIR}/CMakeCache.txt)
  file(STRINGS ${LAMMPS_BINARY_DIR}/CMakeCache.txt _sizes_line REGEX "^LAMMPS_SIZES:")
  if(_sizes_line)
    string(REGEX REPLACE "^LAMMPS_SIZES:[A-Z]+=" "" _sizes_of_build "${_sizes_line}")
    string(TOLOWER "${_sizes_of_build}" _sizes_of_build)
    set(_sizes_default ${_sizes_of_build})
  endif()
endif()
set(LAMMPS_SIZES ${_sizes_default} CACHE STRING "LAMMPS integer sizes (smallsmall: all \
32-bit, smallbig: 64-bit #atoms #timesteps, bigbig: also 64-bit imageint and atom IDs); \
those of the LAMMPS that loads the plugin")
set(LAMMPS_SIZES_VALUES smallbig bigbig smallsmall)
set_property(CACHE LAMMPS_SIZES PROPERTY STRINGS ${LAMMPS_SIZES_VALUES})
string(TOLOWER "${LAMMPS_SIZES}" LAMMPS_SIZES)
if(NOT LAMMPS_SIZES IN_LIST LAMMPS_SIZES_VALUES)
  message(FATAL_ERROR "LAMMPS_SIZES=${LAMMPS_SIZES}: must be one of ${LAMMPS_SIZES_VALUES}")
endif()
if(_sizes_of_build AND NOT LAMMPS_SIZES STREQUAL _sizes_of_build)
  message(FATAL_ERROR "LAMMPS_SIZES=${LAMMPS_SIZES}, but ${LAMMPS_BINARY_DIR} was configured "
    "with LAMMPS_SIZES=${_sizes_of_build}: a plugin must use the sizes of its LAMMPS")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(LAMMPS_SOURCE_DIR)
  # the scripts that take a build folder find this LAMMPS' lmp through LAMMPS_BINARY_DIR
  # in the cache (scripts/lmp-path)
  set(STOCK_LAMMPS OFF)
else()
  set(STOCK_LAMMPS ON)
  include(StockLAMMPS)
endif()
include(LAMMPSHeaders)
if(GRANULAR_STRIBECK_SANITIZE)
  include(Sanitize)    # after the stock LAMMPS: its ExternalProject is not sanitized
endif()

# the plugin: a MODULE whose name ends in plugin.so, so LAMMPS_PLUGIN_PATH finds it
file(GLOB GS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/GRANULAR-STRIBECK/*.cpp)
include(OpenMPVariant)    # gran/hertz/history/stribeck/omp where LAMMPS has OPENMP
add_library(granularstribeckplugin MODULE ${GS_SOURCES})
target_link_libraries(granularstribeckplugin PRIVATE lammps_headers)
include(BuildFlags)       # -ffp-contract=off, GRANULAR_STRIBECK_NATIVE
set_target_properties(granularstribeckplugin PROPERTIES PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(STOCK_LAMMPS)
  add_dependencies(granularstribeckplugin stock_lammps)
endif()
install(TARGETS granularstribeckplugin LIBRARY DESTINATION lib/lammps/plugins)
if(GRANULAR_STRIBECK_NATIVE)
  add_subdirectory(bench/native)    # stock's gran/hertz/history at the same flags (make bench)
endif()

if(GRANULAR_STRIBECK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
