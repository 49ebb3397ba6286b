# Reliability (doc/reliability.md): ranks and decompositions, a shortened long run, faults
# (kill and resume of a shear run and of a campaign, unwritable output, full disk).

# ranks and decompositions: 1, 2, 3 and 4 ranks (oversubscribed), 4 ranks on grids 4 1 1 and
# 2 2 1, from one packing (fixture ranks_prep)
set(RANKS_WORKDIR ${CMAKE_CURRENT_BINARY_DIR}/ranks)
file(MAKE_DIRECTORY ${RANKS_WORKDIR})
foreach(mode prep exact roundoff stats)
  add_test(NAME ranks_${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ranks.sh ${mode} ${LMP_EXE} ${PLUGIN} ${EXAMPLES}
    WORKING_DIRECTORY ${RANKS_WORKDIR})
endforeach()
set_tests_properties(ranks_prep PROPERTIES FIXTURES_SETUP ranks_packing)
set_tests_properties(ranks_exact ranks_roundoff ranks_stats PROPERTIES
  FIXTURES_REQUIRED ranks_packing RUN_SERIAL TRUE)
set_tests_properties(ranks_prep ranks_exact ranks_roundoff ranks_stats PROPERTIES
  ENVIRONMENT "${MPI_ENV}" TIMEOUT 900)
