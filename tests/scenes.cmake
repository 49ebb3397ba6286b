# Tests of the scene decks (examples/prepare, examples/shear, examples/regression), on the
# quick scene (N = 500, 5 x 5 cm) above phi_c: phi = 0.63, seed 1.  See doc/scenes.md.
# Included by tests/CMakeLists.txt, which defines LMP_EXE, PLUGIN, EXAMPLES, MPI_ENV and
# MPIEXEC_PROGRAM.  Run in <build>/tests/scenes; about a minute on 2 cores.

set(_scenes_dir ${CMAKE_CURRENT_BINARY_DIR}/scenes)
set(_scenes_src ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
set(_py /usr/bin/python3)
set(_pack quick_phi0.63_seed1)
# the Python checks read the outputs with the analysis package's readers
set(_pyenv PYTHONPATH=${PROJECT_SOURCE_DIR}/analysis)
file(MAKE_DIRECTORY ${_scenes_dir})

# 1. the prepared packing: the deck's own report (phi, no overlap at the start), then
#    independent checks of its data file
add_test(NAME scenes_prepare
  COMMAND ${_scenes_src}/prepare.sh ${LMP_EXE} ${EXAMPLES} ${_pack}
  WORKING_DIRECTORY ${_scenes_dir})
set_tests_properties(scenes_prepare PROPERTIES FIXTURES_SETUP scenes_packing)

add_test(NAME scenes_packing_phi
  COMMAND ${_py} ${_scenes_src}/check_packing.py phi ${_pack} 0.63
  WORKING_DIRECTORY ${_scenes_dir})
add_test(NAME scenes_packing_overlap
  COMMAND ${_py} ${_scenes_src}/check_packing.py overlap ${_pack} 0.63
  WORKING_DIRECTORY ${_scenes_dir})
add_test(NAME scenes_packing_atoms
  COMMAND ${_py} ${_scenes_src}/check_packing.py atoms ${_pack} 0.63 500 5
  WORKING_DIRECTORY ${_scenes_dir})
set_tests_properties(scenes_packing_phi scenes_packing_overlap scenes_packing_atoms
  PROPERTIES FIXTURES_REQUIRED scenes_packing ENVIRONMENT "${_pyenv}")

# 2. a short CH run is reproducible from the seed on 1 rank; its outputs follow the contract
add_test(NAME scenes_shear_repro
  COMMAND ${_scenes_src}/shear_repro.sh ${LMP_EXE} ${PLUGIN} ${EXAMPLES} ${_pack}
  WORKING_DIRECTORY ${_scenes_dir})
set_tests_properties(scenes_shear_repro PROPERTIES
  FIXTURES_REQUIRED scenes_packing FIXTURES_SETUP scenes_shear)

# 3. SH at vc inf against stock gran/hertz/history, digit for digit, on 1 and 2 ranks
foreach(np 1 2)
  add_test(NAME scenes_regression_np${np}
    COMMAND ${_scenes_src}/regression.sh ${LMP_EXE} ${PLUGIN} ${EXAMPLES} ${_pack} ${np}
            ${MPIEXEC_PROGRAM}
    WORKING_DIRECTORY ${_scenes_dir})
  set_tests_properties(scenes_regression_np${np} PROPERTIES
    FIXTURES_REQUIRED scenes_packing PROCESSORS ${np} ENVIRONMENT "${MPI_ENV};${_pyenv}")
endforeach()
set_tests_properties(scenes_regression_np1 PROPERTIES FIXTURES_SETUP scenes_regression)

add_test(NAME scenes_shear_contract
  COMMAND ${_py} ${_scenes_src}/check_contract.py ${PROJECT_SOURCE_DIR}/doc/output-format.md
          repro_a repro_a.log reg_np1_sh reg_np1_sh.log
  WORKING_DIRECTORY ${_scenes_dir})
set_tests_properties(scenes_shear_contract PROPERTIES
  FIXTURES_REQUIRED "scenes_shear;scenes_regression" ENVIRONMENT "${_pyenv}")
