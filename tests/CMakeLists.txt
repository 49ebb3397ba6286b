# GRANULAR-STRIBECK tests, run by ctest (make test)

# tests that cannot apply to an older LAMMPS are skipped, with their reason (first: it
# wraps add_test)
include(${CMAKE_CURRENT_SOURCE_DIR}/versions.cmake)

find_package(GTest REQUIRED)
find_program(MPIEXEC_PROGRAM NAMES mpirun mpiexec REQUIRED)

set(LMP_EXE ${LAMMPS_BINARY_DIR}/lmp)
set(PLUGIN $<TARGET_FILE:granularstribeckplugin>)
set(EXAMPLES ${PROJECT_SOURCE_DIR}/examples)

# Open MPI refuses root without these; tests may run as root (CI does)
set(MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)

# the LAMMPS library the tests link to
add_library(lammps_lib SHARED IMPORTED)
set_target_properties(lammps_lib PROPERTIES
  IMPORTED_LOCATION ${LAMMPS_BINARY_DIR}/liblammps${CMAKE_SHARED_LIBRARY_SUFFIX})
target_link_libraries(lammps_lib INTERFACE lammps_headers)
if(STOCK_LAMMPS)
  add_dependencies(lammps_lib stock_lammps)
endif()

# 1. the friction law alone: no LAMMPS
add_executable(test_friction_law test_friction_law.cpp)
target_include_directories(test_friction_law PRIVATE ${PROJECT_SOURCE_DIR}/src/GRANULAR-STRIBECK)
target_link_libraries(test_friction_law PRIVATE GTest::gtest_main)
add_test(NAME friction_law COMMAND test_friction_law)

# 2. the pair style inside LAMMPS, through the library interface, with the plugin loaded
add_executable(test_pair_stribeck test_pair_stribeck.cpp lammps_fixture.cpp)
target_include_directories(test_pair_stribeck PRIVATE ${PROJECT_SOURCE_DIR}/src/GRANULAR-STRIBECK)
target_link_libraries(test_pair_stribeck PRIVATE lammps_lib GTest::gtest)
target_compile_definitions(test_pair_stribeck PRIVATE
  GS_PLUGIN="${PLUGIN}" GS_EXAMPLES="${EXAMPLES}"
  GS_WRONG_PLUGIN="$<TARGET_FILE:granularstribeck_wrongversion>"
  GS_NOT_A_PLUGIN="${LAMMPS_BINARY_DIR}/liblammps${CMAKE_SHARED_LIBRARY_SUFFIX}")
add_dependencies(test_pair_stribeck granularstribeckplugin granularstribeck_wrongversion)

add_test(NAME pair_stribeck_np1 COMMAND test_pair_stribeck)
add_test(NAME pair_stribeck_np2
  COMMAND ${MPIEXEC_PROGRAM} -np 2 $<TARGET_FILE:test_pair_stribeck> --gtest_filter=*Packing*:*Restart*)

# restart round trip of a sheared packing, digit for digit, on 1 and on 2 ranks
foreach(np 1 2)
  add_test(NAME restart_roundtrip_np${np}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_roundtrip.sh ${LMP_EXE} ${PLUGIN} ${EXAMPLES} ${np})
endforeach()
set_tests_properties(pair_stribeck_np1 pair_stribeck_np2 restart_roundtrip_np1 restart_roundtrip_np2
  PROPERTIES ENVIRONMENT "${MPI_ENV}")

# a plugin that claims to be built for another LAMMPS version: must refuse to load
add_library(granularstribeck_wrongversion MODULE ${GS_SOURCES})
target_compile_definitions(granularstribeck_wrongversion PRIVATE GRANULAR_STRIBECK_BUILT_FOR=20000101)
target_link_libraries(granularstribeck_wrongversion PRIVATE lammps_headers)
set_target_properties(granularstribeck_wrongversion PROPERTIES PREFIX "" SUFFIX ".so")

# the plugin auto-loads from LAMMPS_PLUGIN_PATH (no plugin load in the deck)
add_test(NAME plugin_autoload
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/autoload.sh ${LMP_EXE} $<TARGET_FILE_DIR:granularstribeckplugin>)
# lmp and the tests load this LAMMPS' liblammps.so.0, not Debian's liblammps0 (same soname)
add_test(NAME soname_guard
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/soname_guard.sh ${LAMMPS_BINARY_DIR} ${LMP_EXE}
          $<TARGET_FILE:test_pair_stribeck>)
set_tests_properties(plugin_autoload soname_guard PROPERTIES ENVIRONMENT "${MPI_ENV}")

# the project refuses to configure in its source folder
add_test(NAME insource_refused COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/insource.sh ${PROJECT_SOURCE_DIR})

# 3. bad input: LAMMPS must stop with an ERROR naming the problem, one LAMMPS instance per
# case in one process; and once through the lmp executable: exit status 1
add_executable(test_errors test_errors.cpp lammps_fixture.cpp)
target_link_libraries(test_errors PRIVATE lammps_lib GTest::gtest)
target_compile_definitions(test_errors PRIVATE GS_PLUGIN="${PLUGIN}")
add_dependencies(test_errors granularstribeckplugin)
add_test(NAME errors_np1 COMMAND test_errors)
add_test(NAME errors_np2 COMMAND ${MPIEXEC_PROGRAM} -np 2 $<TARGET_FILE:test_errors>)
add_test(NAME error_exit_status
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh
          "Illegal pair_style gran/hertz/history/stribeck vc command: missing argument"
          ${LMP_EXE} -nocite -log none -var plugin ${PLUGIN}
          -in ${CMAKE_CURRENT_SOURCE_DIR}/errors/in.vc-without-value)
set_tests_properties(errors_np1 errors_np2 error_exit_status PROPERTIES ENVIRONMENT "${MPI_ENV}")

# 4. drop-in: LAMMPS' own examples/pour/in.pour.2d with gran/hertz/history replaced by
# gran/hertz/history/stribeck, nothing else changed, gives stock's numbers digit for digit
set(POUR_DECK ${LAMMPS_SOURCE_DIR}/../examples/pour/in.pour.2d)
if(EXISTS ${POUR_DECK})
  add_test(NAME dropin_pour2d
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dropin.sh ${LMP_EXE}
            $<TARGET_FILE_DIR:granularstribeckplugin> ${POUR_DECK})
  set_tests_properties(dropin_pour2d PROPERTIES ENVIRONMENT "${MPI_ENV}")
endif()

# 5. configure as a user without root, against a given LAMMPS: nothing written outside
# the build folder (skipped where no such user can be switched to)
add_test(NAME configure_nonroot
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/configure_nonroot.sh ${PROJECT_SOURCE_DIR}
          ${LAMMPS_SOURCE_DIR} ${LAMMPS_BINARY_DIR})
set_tests_properties(configure_nonroot PROPERTIES SKIP_RETURN_CODE 77)

# 6. the analysis package installs into a venv and its console script runs
add_test(NAME analysis_install
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/analysis_install.sh ${PROJECT_SOURCE_DIR}/analysis
          ${PROJECT_SOURCE_DIR}/analysis/tests/fixtures/sh_quake)

# tests of the computes (compute contact/fluct, compute stress/wall, pair energy)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/computes.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/computes.cmake)
endif()

# tests of the timestep advisor (compute dt/granular, fix dt/check)
include(${CMAKE_CURRENT_SOURCE_DIR}/timestep.cmake)

# tests of the scene decks (examples/prepare, examples/shear, examples/regression)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scenes.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/scenes.cmake)
endif()

# 4. the opt variant gran/hertz/history/stribeck/opt: digit for digit the exact path, its
# selection by suffix, restart files (and the restart round trip of 2. with -sf opt)
add_executable(test_pair_opt test_pair_opt.cpp lammps_fixture.cpp)
target_include_directories(test_pair_opt PRIVATE ${PROJECT_SOURCE_DIR}/src/GRANULAR-STRIBECK)
target_link_libraries(test_pair_opt PRIVATE lammps_lib GTest::gtest)
target_compile_definitions(test_pair_opt PRIVATE GS_PLUGIN="${PLUGIN}" GS_EXAMPLES="${EXAMPLES}")
add_dependencies(test_pair_opt granularstribeckplugin)
add_test(NAME pair_opt_np1 COMMAND test_pair_opt)
add_test(NAME pair_opt_np2
  COMMAND ${MPIEXEC_PROGRAM} -np 2 $<TARGET_FILE:test_pair_opt> --gtest_filter=*OptPacking.*:OptVariants.*:OptRestart.*)
set(OPT_WORKDIR ${CMAKE_CURRENT_BINARY_DIR}/opt)
file(MAKE_DIRECTORY ${OPT_WORKDIR})
foreach(np 1 2)
  add_test(NAME restart_roundtrip_opt_np${np}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_roundtrip.sh ${CMAKE_CURRENT_SOURCE_DIR}/lmp_sf_opt.sh
            ${PLUGIN} ${EXAMPLES} ${np}
    WORKING_DIRECTORY ${OPT_WORKDIR})
endforeach()
set_tests_properties(pair_opt_np1 pair_opt_np2 restart_roundtrip_opt_np1 restart_roundtrip_opt_np2
  PROPERTIES ENVIRONMENT "${MPI_ENV};GS_LMP=${LMP_EXE};GS_REFERENCE_LMP=${LMP_EXE}")
# the same at each width of the opt kernel (GRANULAR_STRIBECK_LANES, tests/lanes.sh; the
# tests above run the width the kernel picks for this CPU); skipped where the CPU lacks it
# (each width in a folder of its own: test_pair_opt's logs and restart files are named by
# program and rank count only, and ctest -j runs the widths at the same time)
foreach(w 1 2 4 8)
  file(MAKE_DIRECTORY ${OPT_WORKDIR}/lanes${w})
  add_test(NAME pair_opt_np1_lanes${w}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lanes.sh ${w} $<TARGET_FILE:test_pair_opt>
    WORKING_DIRECTORY ${OPT_WORKDIR}/lanes${w})
  add_test(NAME pair_opt_np2_lanes${w}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lanes.sh ${w} ${MPIEXEC_PROGRAM} -np 2
            $<TARGET_FILE:test_pair_opt> --gtest_filter=*OptPacking.*:OptVariants.*:OptRestart.*
    WORKING_DIRECTORY ${OPT_WORKDIR}/lanes${w})
  set(_lanes_tests pair_opt_np1_lanes${w} pair_opt_np2_lanes${w})
  foreach(np 1 2)
    add_test(NAME restart_roundtrip_opt_np${np}_lanes${w}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lanes.sh ${w}
              ${CMAKE_CURRENT_SOURCE_DIR}/restart_roundtrip.sh
              ${CMAKE_CURRENT_SOURCE_DIR}/lmp_sf_opt.sh ${PLUGIN} ${EXAMPLES} ${np}
      WORKING_DIRECTORY ${OPT_WORKDIR}/lanes${w})
    list(APPEND _lanes_tests restart_roundtrip_opt_np${np}_lanes${w})
  endforeach()
  set_tests_properties(${_lanes_tests} PROPERTIES SKIP_RETURN_CODE 77
    ENVIRONMENT "${MPI_ENV};GS_LMP=${LMP_EXE};GS_REFERENCE_LMP=${LMP_EXE}")
endforeach()

# pair granular/stribeck: the cap on the tangential models of stock pair granular
include(${CMAKE_CURRENT_SOURCE_DIR}/granular.cmake)

# fix wall/gran/stribeck and wall/gran/region/stribeck (after granular.cmake: its version)
include(${CMAKE_CURRENT_SOURCE_DIR}/walls.cmake)

# the study's tests (study/tests: its Snakemake workflow), where the study is there; the
# package's tests do not need it
if(EXISTS ${PROJECT_SOURCE_DIR}/study/tests/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/study/tests ${CMAKE_CURRENT_BINARY_DIR}/study)
endif()

# reliability: ranks and decompositions, the long run shortened, faults (doc/reliability.md)
include(${CMAKE_CURRENT_SOURCE_DIR}/faults.cmake)
# builds of other configurations: -sf omp on a LAMMPS with OPENMP (make test-cluster);
# the sanitizer build's environment (make test-asan)
include(${CMAKE_CURRENT_SOURCE_DIR}/builds.cmake)
