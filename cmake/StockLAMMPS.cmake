# Obtain and build a stock LAMMPS for the plugin and its tests (used when the user gives no
# LAMMPS_SOURCE_DIR).  The source is the pinned Debian source package, unpacked unmodified by
# cmake/get-stock-lammps.sh at configure time; it is built as an ExternalProject with only
# the packages a granular scene needs.
#
# STOCK_LAMMPS_PACKAGES adds further packages: the cluster-style build of `make test-cluster`
# is KSPACE,OPENMP,MOLECULE,RIGID (KSPACE with FFT=FFTW3, Debian's libfftw3-dev).
#
# Sets LAMMPS_SOURCE_DIR and LAMMPS_BINARY_DIR and defines the target `stock_lammps`.

set(STOCK_LAMMPS_VERSION "20250204+dfsg.1-2" CACHE STRING
  "Debian version of the lammps source package to build when LAMMPS_SOURCE_DIR is not given")
set(STOCK_LAMMPS_PACKAGES "" CACHE STRING
  "Further packages of the stock LAMMPS besides GRANULAR and PLUGIN, comma- or ;-separated \
(e.g. KSPACE,OPENMP,MOLECULE,RIGID: the cluster-style build; KSPACE is built with FFT=FFTW3)")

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

# further packages: each must be a package of this LAMMPS (its cmake/CMakeLists.txt lists
# them as STANDARD_PACKAGES and SUFFIX_PACKAGES)
string(REPLACE "," ";" _extra_pkgs "${STOCK_LAMMPS_PACKAGES}")
string(REPLACE " " ";" _extra_pkgs "${_extra_pkgs}")
list(REMOVE_ITEM _extra_pkgs "")
set(_pkg_args "")
set(_all_pkgs "")
if(_extra_pkgs)
  file(READ ${_stock_tree}/cmake/CMakeLists.txt _lmp_cmake)
  foreach(_kind STANDARD SUFFIX)
    string(REGEX MATCH "set\\(${_kind}_PACKAGES([^)]*)\\)" _m "${_lmp_cmake}")
    string(REGEX REPLACE "[ \t\r\n]+" ";" _l "${CMAKE_MATCH_1}")
    list(APPEND _all_pkgs ${_l})
  endforeach()
  list(REMOVE_ITEM _all_pkgs "")
  list(REMOVE_DUPLICATES _all_pkgs)
  list(SORT _all_pkgs)
endif()
foreach(_pkg IN LISTS _extra_pkgs)
  string(TOUPPER "${_pkg}" _pkg)
  if(NOT _pkg IN_LIST _all_pkgs)
    string(REPLACE ";" " " _all "${_all_pkgs}")
    message(FATAL_ERROR "STOCK_LAMMPS_PACKAGES: '${_pkg}' is not a package of LAMMPS "
      "${STOCK_LAMMPS_VERSION}; its packages are: ${_all}")
  endif()
endforeach()
# only once every name is known: what a known package needs from the system comes second, so
# a misspelt name is reported as such whether or not, for instance, FFTW is installed
foreach(_pkg IN LISTS _extra_pkgs)
  string(TOUPPER "${_pkg}" _pkg)
  list(APPEND _pkg_args -DPKG_${_pkg}=on)
  if(_pkg STREQUAL "KSPACE")
    # FFTW3 as a cluster has it (LAMMPS would fall back to its own KISS FFT without a word)
    find_path(_fftw3_h fftw3.h)
    find_library(_fftw3_lib fftw3)
    if(NOT _fftw3_h OR NOT _fftw3_lib)
      message(FATAL_ERROR "STOCK_LAMMPS_PACKAGES has KSPACE, built with FFT=FFTW3, but "
        "FFTW 3 was not found: install libfftw3-dev (scripts/install-deps.sh)")
    endif()
    list(APPEND _pkg_args -DFFT=FFTW3)
  elseif(_pkg STREQUAL "OPENMP")
    list(APPEND _pkg_args -DBUILD_OMP=on)
  endif()
endforeach()
if(_extra_pkgs)
  string(REPLACE ";" " " _msg "${_extra_pkgs}")
  message(STATUS "Stock LAMMPS ${STOCK_LAMMPS_VERSION}: GRANULAR PLUGIN ${_msg}")
endif()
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
    ${_pkg_args}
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
