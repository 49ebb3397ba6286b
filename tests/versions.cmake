# Tests that cannot apply to an older LAMMPS (doc/reliability.md, "Builds, versions,
# sanitizers"): a test whose name matches a rule below, built against a LAMMPS older than
# the rule's version (LAMMPS_VERSION_NUMBER, from its version.h), is replaced by one that
# prints "SKIP: <reason>" and exits 77, which ctest counts as skipped (SKIP_RETURN_CODE).
# Included at the top of tests/CMakeLists.txt: it wraps add_test for the files after it.
#
# The minimum versions are those of the decks the tests run (LAMMPS' own versionadded notes):
#   examples/prepare/in.prepare     2Jun2022  create_atoms random ... overlap / maxtry
#                                             (stops with an ERROR naming this below it)
#   examples/shear/in.shear         7Feb2024  the ternary() function of its formulas
#   examples/regression/in.regression runs in.shear, so 7Feb2024
#   examples/pair/in.stribeck-shear any (29Sep2021 places the grains on lattice sites)
# and LAMMPS_PLUGIN_PATH auto-loading (plugin_autoload, dropin_pour2d): 4May2022.
# GoogleTest cases that make LAMMPS stop with an ERROR skip themselves (GTEST_SKIP) on a
# LAMMPS built without exceptions (GS_SKIP_WITHOUT_EXCEPTIONS in lammps_fixture.h).

set(_in_shear "runs examples/shear/in.shear, which needs LAMMPS 7Feb2024 or newer (ternary() in its formulas)")
set(_in_prepare "runs examples/prepare/in.prepare, which needs LAMMPS 2Jun2022 or newer (create_atoms random ... overlap)")
# regex of test names | minimum version | reason
set(GS_VERSION_RULES
  "^(scenes_shear_repro|scenes_regression_np[0-9]+|scenes_shear_contract)$" 20240207 "${_in_shear}"
  "^(extremes_(vc0|vc6e-6|vcinf|mu0|mu10|stiff|U100|tenfold|lost|phi066)|until_precise_deck)$" 20240207 "${_in_shear}"
  "^(scenes_prepare|scenes_packing_.*|extremes_prepare_phi066)$" 20220602 "${_in_prepare}"
  "^(shear_restart_identical|shear_error_.*|longrun_1e5)$" 20240207 "${_in_shear}"
  "^(plugin_autoload|dropin_pour2d)$" 20220504 "loads the plugin from LAMMPS_PLUGIN_PATH, which LAMMPS reads since 4May2022"
)

set(_gs_skip_sh ${CMAKE_CURRENT_LIST_DIR}/skip.sh)
function(add_test)
  if(ARGV0 STREQUAL "NAME")
    set(_rules ${GS_VERSION_RULES})
    while(_rules)
      list(POP_FRONT _rules _re _min _why)
      if(ARGV1 MATCHES "${_re}" AND LAMMPS_VERSION_NUMBER LESS _min)
        _add_test(NAME ${ARGV1} COMMAND ${_gs_skip_sh} "LAMMPS ${LAMMPS_VERSION_NUMBER}: ${_why}")
        set_tests_properties(${ARGV1} PROPERTIES SKIP_RETURN_CODE 77)
        message(STATUS "Test ${ARGV1}: skipped, LAMMPS ${LAMMPS_VERSION_NUMBER} < ${_min}")
        return()
      endif()
    endwhile()
  endif()
  _add_test(${ARGV})
endfunction()
