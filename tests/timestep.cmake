# compute dt/granular and fix dt/check: gtest on 1 and 2 ranks, bad input through the lmp
# executable.  Included by tests/CMakeLists.txt (PLUGIN, EXAMPLES, MPI_ENV, gs_expect_error).

add_executable(test_dt_granular test_dt_granular.cpp lammps_fixture.cpp)
target_include_directories(test_dt_granular PRIVATE ${PROJECT_SOURCE_DIR}/src/GRANULAR-STRIBECK)
target_link_libraries(test_dt_granular PRIVATE lammps_lib GTest::gtest)
target_compile_definitions(test_dt_granular PRIVATE GS_PLUGIN="${PLUGIN}" GS_EXAMPLES="${EXAMPLES}")
add_dependencies(test_dt_granular granularstribeckplugin)

add_test(NAME dt_granular_np1 COMMAND test_dt_granular)
add_test(NAME dt_granular_np2 COMMAND ${MPIEXEC_PROGRAM} -np 2 $<TARGET_FILE:test_dt_granular>
  --gtest_filter=*Lattice*:*OneGrain*)
set_tests_properties(dt_granular_np1 dt_granular_np2 PROPERTIES ENVIRONMENT "${MPI_ENV}")

# gs_expect_error(TEST REGEX DECK): lmp on the text DECK must stop with an ERROR matching
# REGEX and exit status 1 (tests/expect_error.sh)
set(_dt_err_dir ${CMAKE_CURRENT_BINARY_DIR}/dt_error_decks)
set(PLUGIN_PATH ${CMAKE_BINARY_DIR}/granularstribeckplugin.so)
function(gs_expect_error test regex deck)
  file(WRITE ${_dt_err_dir}/in.${test} "${deck}")
  add_test(NAME ${test}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "${regex}" ${LMP_EXE} -nocite -log none
            -in ${_dt_err_dir}/in.${test})
  set_tests_properties(${test} PROPERTIES ENVIRONMENT "${MPI_ENV}")
endfunction()

# gs_dt_error_test(NAME REGEX [ATOM_STYLE style] [PAIR "pair_style ..."] LINES "...")
# a grain on a frozen wall grain; the deck ends with run 0

function(gs_dt_error_test name regex)
  cmake_parse_arguments(E "" "ATOM_STYLE;PAIR;LINES" "" ${ARGN})
  if(NOT E_ATOM_STYLE)
    set(E_ATOM_STYLE sphere)
  endif()
  if(NOT E_PAIR)
    set(E_PAIR "pair_style gran/hertz/history 1.5e7 NULL 1.5e5 NULL 0.5 0\npair_coeff * *")
  endif()
  set(mass "")
  set(freeze "fix frz wall freeze")
  if(E_ATOM_STYLE STREQUAL "atomic")
    set(mass "mass * 1.0")
    set(freeze "")
  endif()
  gs_expect_error(dt_error_${name} "${regex}"
"units cgs
atom_style ${E_ATOM_STYLE}
comm_modify vel yes
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 single 1.0 1.0 1.0
create_atoms 1 single 1.0 1.0 1.98
${mass}
group wall id 1
plugin load ${PLUGIN_PATH}
${E_PAIR}
${freeze}
${E_LINES}
run 0
")
endfunction()

gs_dt_error_test(method "Compute dt/granular method exact: must be gershgorin or power"
  LINES "compute c all dt/granular method exact")
gs_dt_error_test(method_missing "Illegal compute dt/granular method command: missing argument"
  LINES "compute c all dt/granular method")
gs_dt_error_test(iterations "Compute dt/granular iterations 0: must be at least 1"
  LINES "compute c all dt/granular iterations 0")
gs_dt_error_test(keyword "Compute dt/granular: unknown keyword safety"
  LINES "compute c all dt/granular safety 0.5")
gs_dt_error_test(radius "Compute dt/granular requires atom attributes radius and rmass"
  ATOM_STYLE atomic PAIR "pair_style lj/cut 1.0\npair_coeff * * 1.0 1.0"
  LINES "compute c all dt/granular")
gs_dt_error_test(pair_lj "Compute dt/granular requires pair style gran/hooke.*not lj/cut"
  PAIR "pair_style lj/cut 1.0\npair_coeff * * 1.0 1.0" LINES "compute c all dt/granular")
gs_dt_error_test(pair_granular "Compute dt/granular requires pair style gran/hooke.*not granular"
  PAIR "pair_style granular\npair_coeff * * hertz/material 1e8 0.3 0.3 tangential \
linear_nohistory 1.0 0.4 damping mass_velocity"
  LINES "compute c all dt/granular\nthermo_style custom step c_c")
gs_dt_error_test(check_args "Illegal fix dt/check command: missing argument"
  LINES "fix k all dt/check 10")
gs_dt_error_test(check_every "Fix dt/check N 0: must be > 0"
  LINES "compute c all dt/granular\nfix k all dt/check 0 c_c")
gs_dt_error_test(check_cid "Fix dt/check c: expected c_ID of a compute dt/granular"
  LINES "compute c all dt/granular\nfix k all dt/check 10 c")
gs_dt_error_test(check_factor "Fix dt/check factor 0: must be > 0"
  LINES "compute c all dt/granular\nfix k all dt/check 10 c_c factor 0")
gs_dt_error_test(check_keyword "Fix dt/check: unknown keyword every"
  LINES "compute c all dt/granular\nfix k all dt/check 10 c_c every 2")
gs_dt_error_test(check_limit "Fix dt/check limit 0: must be >= 1"
  LINES "compute c all dt/granular\nfix k all dt/check 10 c_c limit 0")
gs_dt_error_test(check_missing "Fix dt/check: compute nope does not exist"
  LINES "fix k all dt/check 10 c_nope")
gs_dt_error_test(check_style "Fix dt/check: compute k is of style ke, not dt/granular"
  LINES "compute k all ke\nfix c all dt/check 10 c_k")
gs_dt_error_test(check_tenfold
  "Timestep 0.001 s exceeds 1 x the stable limit .* of compute c at step 0 .*: lower the timestep"
  LINES "compute c all dt/granular\nfix k all dt/check 10 c_c\ntimestep 1e-3")

# the extremes of the parameters: short runs of examples/shear/in.shear at the advised dt
# (tests/extremes.sh) on the quick packing of tests/scenes.cmake (phi 0.63) and on a small
# packing at phi 0.66 (200 grains, 4 x 4 cm)
set(_ext_dir ${CMAKE_CURRENT_BINARY_DIR}/scenes)
file(MAKE_DIRECTORY ${_ext_dir})
add_test(NAME extremes_prepare_phi066
  COMMAND ${LMP_EXE} -nocite -screen none -log ext_prepare_phi066.log
          -in ${EXAMPLES}/prepare/in.prepare -var scene quick -var N 200 -var L 4
          -var phi 0.66 -var seed 1 -var out ext_phi066 -var dtguard yes -var plugin ${PLUGIN}
  WORKING_DIRECTORY ${_ext_dir})
set_tests_properties(extremes_prepare_phi066 PROPERTIES FIXTURES_SETUP extremes_phi066)
foreach(case vc0 vc6e-6 vcinf mu0 mu10 stiff U100 tenfold lost phi066 precision maxstrain)
  set(_p quick_phi0.63_seed1)
  set(_fix scenes_packing)
  if(case STREQUAL "phi066")
    set(_p ext_phi066)
    set(_fix extremes_phi066)
  endif()
  add_test(NAME extremes_${case}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/extremes.sh ${LMP_EXE} ${PLUGIN} ${EXAMPLES} ${_p} ${case}
    WORKING_DIRECTORY ${_ext_dir})
  set_tests_properties(extremes_${case} PROPERTIES FIXTURES_REQUIRED ${_fix})
endforeach()

# the friction law at its own extremes (no LAMMPS)
add_executable(test_friction_extremes test_friction_extremes.cpp)
target_include_directories(test_friction_extremes PRIVATE ${PROJECT_SOURCE_DIR}/src/GRANULAR-STRIBECK)
target_link_libraries(test_friction_extremes PRIVATE GTest::gtest_main)
add_test(NAME friction_extremes COMMAND test_friction_extremes)
