# gran/hertz/history/stribeck/omp (src/GRANULAR-STRIBECK/OPENMP): built when the LAMMPS
# the plugin loads into has the OPENMP package, whose ThrOMP classes it uses (as stock's
# gran/hertz/history/omp does); else skipped, with a message.  Appends to GS_SOURCES and
# gives lammps_headers the OPENMP headers, -fopenmp and GRANULAR_STRIBECK_OPENMP.
#
# Whether LAMMPS has OPENMP: for the stock LAMMPS built here, STOCK_LAMMPS_PACKAGES; for a
# given LAMMPS_BINARY_DIR, PKG_OPENMP in its CMakeCache.txt.

set(_gs_omp OFF)
set(_gs_omp_why "")
if(STOCK_LAMMPS)
  string(TOUPPER "${STOCK_LAMMPS_PACKAGES}" _pkgs)
  string(REGEX MATCH "(^|[,; ])OPENMP($|[,; ])" _has "${_pkgs}")
  if(_has)
    set(_gs_omp ON)
  else()
    set(_gs_omp_why "the stock LAMMPS built here has no OPENMP (STOCK_LAMMPS_PACKAGES)")
  endif()
elseif(EXISTS ${LAMMPS_BINARY_DIR}/CMakeCache.txt)
  file(STRINGS ${LAMMPS_BINARY_DIR}/CMakeCache.txt _line REGEX "^PKG_OPENMP:")
  string(REGEX REPLACE "^PKG_OPENMP:[A-Z]+=" "" _val "${_line}")
  string(TOUPPER "${_val}" _val)
  if(_val MATCHES "^(ON|YES|TRUE|1)$")
    set(_gs_omp ON)
  else()
    set(_gs_omp_why "${LAMMPS_BINARY_DIR} was configured without PKG_OPENMP")
  endif()
else()
  set(_gs_omp_why "no CMakeCache.txt in LAMMPS_BINARY_DIR says whether that LAMMPS has OPENMP")
endif()
if(_gs_omp AND NOT EXISTS ${LAMMPS_SOURCE_DIR}/OPENMP/thr_omp.h)
  set(_gs_omp OFF)
  set(_gs_omp_why "${LAMMPS_SOURCE_DIR}/OPENMP/thr_omp.h not found")
endif()
if(_gs_omp)
  find_package(OpenMP COMPONENTS CXX)
  if(NOT OpenMP_CXX_FOUND)
    set(_gs_omp OFF)
    set(_gs_omp_why "the C++ compiler has no OpenMP")
  endif()
endif()

set(GRANULAR_STRIBECK_OPENMP ${_gs_omp})
if(_gs_omp)
  message(STATUS "gran/hertz/history/stribeck/omp: built (this LAMMPS has OPENMP)")
  list(APPEND GS_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/src/GRANULAR-STRIBECK/OPENMP/pair_gran_hertz_history_stribeck_omp.cpp)
  target_include_directories(lammps_headers INTERFACE ${LAMMPS_SOURCE_DIR}/OPENMP
    ${CMAKE_CURRENT_SOURCE_DIR}/src/GRANULAR-STRIBECK
    ${CMAKE_CURRENT_SOURCE_DIR}/src/GRANULAR-STRIBECK/OPENMP)
  target_compile_definitions(lammps_headers INTERFACE GRANULAR_STRIBECK_OPENMP)
  target_link_libraries(lammps_headers INTERFACE OpenMP::OpenMP_CXX)
else()
  message(STATUS "gran/hertz/history/stribeck/omp: skipped, ${_gs_omp_why}")
endif()
