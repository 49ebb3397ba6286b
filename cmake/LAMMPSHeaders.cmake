# Interface target `lammps_headers`: what code compiled against a LAMMPS needs (its headers,
# MPI, C++17, the LAMMPS_SIZES define) and LAMMPS_VERSION_NUMBER (e.g. 20250204), parsed
# from its version.h, for the few places where the plugin must differ between versions.

if(NOT EXISTS ${LAMMPS_SOURCE_DIR}/version.h OR NOT EXISTS ${LAMMPS_SOURCE_DIR}/lammpsplugin.h)
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not the src/ folder of a "
    "LAMMPS with the PLUGIN package (version.h, lammpsplugin.h missing)")
endif()
if(NOT EXISTS ${LAMMPS_SOURCE_DIR}/GRANULAR/pair_gran_hertz_history.h)
  message(FATAL_ERROR "${LAMMPS_SOURCE_DIR}/GRANULAR/pair_gran_hertz_history.h not found")
endif()

file(STRINGS ${LAMMPS_SOURCE_DIR}/version.h _vline REGEX "define LAMMPS_VERSION \"")
string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _m "${_vline}")
set(_day ${CMAKE_MATCH_1})
set(_mon ${CMAKE_MATCH_2})
set(_year ${CMAKE_MATCH_3})
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months ${_mon} _mi)
if(_mi LESS 0 OR NOT _day OR NOT _year)
  message(FATAL_ERROR "Cannot parse the LAMMPS version from '${_vline}'")
endif()
math(EXPR LAMMPS_VERSION_NUMBER "${_year} * 10000 + (${_mi} + 1) * 100 + ${_day}")
message(STATUS "LAMMPS headers: ${LAMMPS_SOURCE_DIR} (version ${LAMMPS_VERSION_NUMBER})")
if(LAMMPS_VERSION_NUMBER LESS 20210929)
  message(WARNING "LAMMPS ${LAMMPS_VERSION_NUMBER} is older than any version tested")
endif()

set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS CXX)

add_library(lammps_headers INTERFACE)
target_include_directories(lammps_headers INTERFACE ${LAMMPS_SOURCE_DIR}
  ${LAMMPS_SOURCE_DIR}/GRANULAR)
string(TOUPPER ${LAMMPS_SIZES} _sizes_def)
target_compile_definitions(lammps_headers INTERFACE
  LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER} LAMMPS_${_sizes_def})
target_compile_features(lammps_headers INTERFACE cxx_std_17)
target_link_libraries(lammps_headers INTERFACE MPI::MPI_CXX)
