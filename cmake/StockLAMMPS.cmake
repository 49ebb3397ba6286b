# Obtain and build a stock LAMMPS for the plugin and its tests (used when the user gives no
# LAMMPS_SOURCE_DIR).  The source is the pinned Debian source package, unpacked unmodified by
# cmake/get-stock-lammps.sh at configure time; it is built as an ExternalProject with only
# the packages a granular scene needs.
#
# Sets LAMMPS_SOURCE_DIR and LAMMPS_BINARY_DIR and defines the target `stock_lammps`.

set(STOCK_LAMMPS_VERSION "20250204+dfsg.1-2" CACHE STRING
  "Debian version of the lammps source package to build when LAMMPS_SOURCE_DIR is not given")

execute_process(
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/get-stock-lammps.sh ${STOCK_LAMMPS_VERSION}
          ${CMAKE_BINARY_DIR}/_deps
  OUTPUT_VARIABLE _stock_tree OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE _stock_rc)
if(NOT _stock_rc EQUAL 0)
  message(FATAL_ERROR "Could not obtain the LAMMPS source package ${STOCK_LAMMPS_VERSION}; "
    "give the source tree of your own LAMMPS with -D LAMMPS_SOURCE_DIR=<lammps>/src "
    "-D LAMMPS_BINARY_DIR=<its build folder>")
endif()

set(LAMMPS_SOURCE_DIR ${_stock_tree}/src)
set(LAMMPS_BINARY_DIR ${CMAKE_BINARY_DIR}/_deps/lammps-build)

# CCACHE_PROGRAM: found by the top-level CMakeLists.txt
set(_launcher "")
if(CCACHE_PROGRAM)
  set(_launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE_PROGRAM}
                -DCMAKE_C_COMPILER_LAUNCHER=${CCACHE_PROGRAM})
endif()

include(ExternalProject)
ExternalProject_Add(stock_lammps
  SOURCE_DIR ${_stock_tree}/cmake
  BINARY_DIR ${LAMMPS_BINARY_DIR}
  CMAKE_ARGS
    -DCMAKE_BUILD_TYPE=Release
    -DBUILD_SHARED_LIBS=on
    -DBUILD_MPI=on
    -DPKG_GRANULAR=on
    -DPKG_PLUGIN=on
    -DLAMMPS_SIZES=${LAMMPS_SIZES}
    ${_launcher}
    # liblammps.so.0 has the soname of Debian's liblammps0: make lmp find this build's
    # library even after an install, never the system one
    -DCMAKE_INSTALL_RPATH=${LAMMPS_BINARY_DIR}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  BUILD_BYPRODUCTS ${LAMMPS_BINARY_DIR}/liblammps${CMAKE_SHARED_LIBRARY_SUFFIX}
                   ${LAMMPS_BINARY_DIR}/lmp
  USES_TERMINAL_BUILD ON)
