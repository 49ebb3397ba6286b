# fix wall/gran/stribeck and wall/gran/region/stribeck: the cap wall contact by wall
# contact, stock at vc inf, restart, bad input (gtest on 1 and 2 ranks); stock's fixes digit
# for digit at vc inf on a turning drum across a restart, three wall combinations, 1 and 2
# ranks (walls_stock.sh); LAMMPS' own wall examples with the stribeck styles swapped in
# (walls_dropin.sh).  Included after granular.cmake: _gs_gm_version and _gs_gm_release (the
# version the GranularModel styles need) come from it.

set(_gs_walls_examples ${LAMMPS_SOURCE_DIR}/../examples)
# LAMMPS' examples with the wall fixes, and the longest run each keeps (steps)
set(_gs_walls_dropins
  granular/in.pour.flatwall 3000
  granular/in.pour.drum 600
  granular/in.pour.heat 2500
  granregion/in.granregion.box 5000
  pour/in.pour 6000)

if(LAMMPS_VERSION_NUMBER LESS _gs_gm_version)
  # fix wall/gran without GranularModel: the fixes are left out; the plugin says so at
  # plugin load, and their names answer with an ERROR naming the version they need
  add_test(NAME walls_stribeck_needs_newer
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/walls_needs_newer.sh ${_gs_gm_release}
            ${LMP_EXE} ${PLUGIN} ${CMAKE_CURRENT_SOURCE_DIR}/walls/in.needs-newer)
  set_tests_properties(walls_stribeck_needs_newer PROPERTIES ENVIRONMENT "${MPI_ENV}")
  set(_why "LAMMPS ${LAMMPS_VERSION_NUMBER}: fix wall/gran/stribeck requires LAMMPS ${_gs_gm_release} or newer (GranularModel)")
  set(_skipped walls_stribeck_np1 walls_stribeck_np2 walls_example)
  foreach(combo hertz hooke granular)
    list(APPEND _skipped walls_stock_${combo}_np1 walls_stock_${combo}_np2)
  endforeach()
  foreach(t ${_skipped})
    add_test(NAME ${t} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/skip.sh "${_why}")
    set_tests_properties(${t} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  return()
endif()

add_executable(test_wall_stribeck test_wall_stribeck.cpp lammps_fixture.cpp)
target_link_libraries(test_wall_stribeck PRIVATE lammps_lib GTest::gtest)
target_compile_definitions(test_wall_stribeck PRIVATE GS_PLUGIN="${PLUGIN}")
add_dependencies(test_wall_stribeck granularstribeckplugin)

add_test(NAME walls_stribeck_np1 COMMAND test_wall_stribeck)
add_test(NAME walls_stribeck_np2
  COMMAND ${MPIEXEC_PROGRAM} -np 2 $<TARGET_FILE:test_wall_stribeck>)
set_tests_properties(walls_stribeck_np1 walls_stribeck_np2 PROPERTIES ENVIRONMENT "${MPI_ENV}")

foreach(combo hertz hooke granular)
  foreach(np 1 2)
    add_test(NAME walls_stock_${combo}_np${np}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/walls_stock.sh ${LMP_EXE} ${PLUGIN}
              ${CMAKE_CURRENT_SOURCE_DIR}/walls/in.stock-compare ${combo} ${np})
    set_tests_properties(walls_stock_${combo}_np${np} PROPERTIES ENVIRONMENT "${MPI_ENV}")
  endforeach()
endforeach()

while(_gs_walls_dropins)
  list(POP_FRONT _gs_walls_dropins _deck _maxrun)
  if(EXISTS ${_gs_walls_examples}/${_deck})
    get_filename_component(_name ${_deck} NAME)
    string(REPLACE "in." "" _name ${_name})
    string(REPLACE "." "_" _name ${_name})
    foreach(np 1 2)
      add_test(NAME walls_dropin_${_name}_np${np}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/walls_dropin.sh ${LMP_EXE} ${PLUGIN}
                ${_gs_walls_examples}/${_deck} ${np} ${_maxrun})
      set_tests_properties(walls_dropin_${_name}_np${np} PROPERTIES ENVIRONMENT "${MPI_ENV}")
    endforeach()
  endif()
endwhile()

# the example deck: grains and walls share the law; at vc inf stock's styles digit for digit
add_test(NAME walls_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/walls_example.sh ${LMP_EXE} ${PLUGIN}
          ${PROJECT_SOURCE_DIR}/examples/granular/in.drum-stribeck 2000)
set_tests_properties(walls_example PROPERTIES ENVIRONMENT "${MPI_ENV}")
