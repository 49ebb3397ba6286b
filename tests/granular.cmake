# pair granular/stribeck: the cap contact by contact, mixing, restart, bad input
# (gtest on 1 and 2 ranks); stock pair granular digit for digit at vc = inf on a sheared
# packing, three sub-model combinations, 1 and 2 ranks (granular_stock.sh)

# the version pair granular/stribeck needs: that of the plugin's guard (gs_lammps_compat.h)
file(STRINGS ${PROJECT_SOURCE_DIR}/src/GRANULAR-STRIBECK/gs_lammps_compat.h _gs_gm
  REGEX "^#define GS_GRANULAR_MODEL_(VERSION|RELEASE) ")
string(REGEX MATCH "VERSION ([0-9]+)" _m "${_gs_gm}")
set(_gs_gm_version ${CMAKE_MATCH_1})
string(REGEX MATCH "RELEASE \"([0-9A-Za-z]+)\"" _m "${_gs_gm}")
set(_gs_gm_release ${CMAKE_MATCH_1})
if(NOT _gs_gm_version OR NOT _gs_gm_release)
  message(FATAL_ERROR "GS_GRANULAR_MODEL_VERSION/RELEASE not found in gs_lammps_compat.h")
endif()

if(LAMMPS_VERSION_NUMBER LESS _gs_gm_version)
  # no GranularModel: the style is left out; the plugin says so at plugin load, and its
  # name answers with an ERROR naming the version it needs
  add_test(NAME granular_stribeck_needs_newer
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/granular_needs_newer.sh ${_gs_gm_release}
            ${LMP_EXE} ${PLUGIN} ${CMAKE_CURRENT_SOURCE_DIR}/granular/in.needs-newer)
  set(_gs_granular_why "pair granular/stribeck requires LAMMPS ${_gs_gm_release} or newer (GranularModel)")
  foreach(t granular_stribeck_np1 granular_stribeck_np2 granular_example)
    add_test(NAME ${t} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/skip.sh "LAMMPS ${LAMMPS_VERSION_NUMBER}: ${_gs_granular_why}")
    set_tests_properties(${t} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  foreach(combo hertz_mindlin hooke_linear dmt_rescale)
    foreach(np 1 2)
      add_test(NAME granular_stock_${combo}_np${np}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/skip.sh "LAMMPS ${LAMMPS_VERSION_NUMBER}: ${_gs_granular_why}")
      set_tests_properties(granular_stock_${combo}_np${np} PROPERTIES SKIP_RETURN_CODE 77)
    endforeach()
  endforeach()
  add_test(NAME granular_stock_hertz_mindlin_np2_newton_off
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/skip.sh "LAMMPS ${LAMMPS_VERSION_NUMBER}: ${_gs_granular_why}")
  set_tests_properties(granular_stock_hertz_mindlin_np2_newton_off PROPERTIES SKIP_RETURN_CODE 77)
  set_tests_properties(granular_stribeck_needs_newer PROPERTIES ENVIRONMENT "${MPI_ENV}")
  return()
endif()

add_executable(test_granular_stribeck test_granular_stribeck.cpp lammps_fixture.cpp)
target_link_libraries(test_granular_stribeck PRIVATE lammps_lib GTest::gtest)
target_compile_definitions(test_granular_stribeck PRIVATE GS_PLUGIN="${PLUGIN}")
add_dependencies(test_granular_stribeck granularstribeckplugin)

add_test(NAME granular_stribeck_np1 COMMAND test_granular_stribeck)
add_test(NAME granular_stribeck_np2
  COMMAND ${MPIEXEC_PROGRAM} -np 2 $<TARGET_FILE:test_granular_stribeck>)
set_tests_properties(granular_stribeck_np1 granular_stribeck_np2 PROPERTIES ENVIRONMENT "${MPI_ENV}")

foreach(combo hertz_mindlin hooke_linear dmt_rescale)
  foreach(np 1 2)
    add_test(NAME granular_stock_${combo}_np${np}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/granular_stock.sh ${LMP_EXE} ${PLUGIN}
              ${CMAKE_CURRENT_SOURCE_DIR}/granular/in.stock-compare ${combo} ${np})
    set_tests_properties(granular_stock_${combo}_np${np} PROPERTIES ENVIRONMENT "${MPI_ENV}")
  endforeach()
endforeach()
# newton off, 2 ranks: ghost-atom forces are not sent back, each rank computes its pairs
add_test(NAME granular_stock_hertz_mindlin_np2_newton_off
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/granular_stock.sh ${LMP_EXE} ${PLUGIN}
          ${CMAKE_CURRENT_SOURCE_DIR}/granular/in.stock-compare hertz_mindlin 2 off)
set_tests_properties(granular_stock_hertz_mindlin_np2_newton_off PROPERTIES ENVIRONMENT "${MPI_ENV}")

# the example deck: at vc inf stock pair granular, digit for digit
add_test(NAME granular_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/granular_example.sh ${LMP_EXE} ${PLUGIN}
          ${PROJECT_SOURCE_DIR}/examples/granular/in.granular-stribeck 1000)
