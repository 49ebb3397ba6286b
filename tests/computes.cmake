# compute contact/fluct, compute stress/wall and the pair energy: gtest on 1 and 2 ranks
# (their bad input is in test_errors.cpp)

add_executable(test_computes test_computes.cpp lammps_fixture.cpp)
target_include_directories(test_computes PRIVATE ${PROJECT_SOURCE_DIR}/src/GRANULAR-STRIBECK)
target_link_libraries(test_computes PRIVATE lammps_lib GTest::gtest)
target_compile_definitions(test_computes PRIVATE GS_PLUGIN="${PLUGIN}" GS_EXAMPLES="${EXAMPLES}")
add_dependencies(test_computes granularstribeckplugin)

add_test(NAME computes_np1 COMMAND test_computes)
add_test(NAME computes_np2 COMMAND ${MPIEXEC_PROGRAM} -np 2 $<TARGET_FILE:test_computes>)
set_tests_properties(computes_np1 computes_np2 PROPERTIES ENVIRONMENT "${MPI_ENV}")
