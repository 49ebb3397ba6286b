# Tests of other build configurations (doc/reliability.md, "Builds, versions, sanitizers").

# -sf omp -pk omp 2: CH runs stock's gran/hertz/history/omp, SH the plugin's
# gran/hertz/history/stribeck/omp; that variant against the serial style on 1 and 2 threads
# and across thread counts through a restart file; the restart round trip of 2. with
# -sf omp on 1 and 2 threads.  Skipped (77) on a LAMMPS without OPENMP, i.e. everywhere
# but make test-cluster
add_test(NAME omp_suffix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/omp_suffix.sh ${LMP_EXE} ${PLUGIN} ${EXAMPLES})
add_test(NAME omp_stribeck
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/omp_stribeck.sh ${LMP_EXE} ${PLUGIN} ${EXAMPLES})
set(OMP_WORKDIR ${CMAKE_CURRENT_BINARY_DIR}/omp)
file(MAKE_DIRECTORY ${OMP_WORKDIR})
foreach(nt 1 2)
  add_test(NAME restart_roundtrip_omp_nt${nt}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_roundtrip.sh ${CMAKE_CURRENT_SOURCE_DIR}/lmp_sf_omp.sh
            ${PLUGIN} ${EXAMPLES} 1
    WORKING_DIRECTORY ${OMP_WORKDIR}/nt${nt})
  file(MAKE_DIRECTORY ${OMP_WORKDIR}/nt${nt})
  set_tests_properties(restart_roundtrip_omp_nt${nt} PROPERTIES
    ENVIRONMENT "${MPI_ENV};GS_LMP=${LMP_EXE};GS_OMP_THREADS=${nt}")
endforeach()
set_tests_properties(omp_suffix omp_stribeck restart_roundtrip_omp_nt1 restart_roundtrip_omp_nt2
  PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2)
set_tests_properties(omp_suffix omp_stribeck PROPERTIES ENVIRONMENT "${MPI_ENV}")

# bad input: a package name that is not one stops the configure, naming it (stock LAMMPS)
if(STOCK_LAMMPS)
  get_filename_component(_stock_tree_dir ${LAMMPS_SOURCE_DIR} DIRECTORY)
  add_test(NAME stock_packages_error
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stock_packages_error.sh ${PROJECT_SOURCE_DIR}
            ${_stock_tree_dir} ${STOCK_LAMMPS_VERSION})
endif()

# sanitizer build: every process of every test runs with the sanitizer runtimes preloaded
# (the unsanitized lmp needs them first to load the sanitized plugin); UBSan stops at the
# first error (-fno-sanitize-recover), ASan at the first error; leak checking is off
# (Open MPI and LAMMPS keep start-up allocations to the end; make valgrind checks leaks)
if(GRANULAR_STRIBECK_SANITIZE)
  add_test(NAME sanitizer_active
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_active.sh ${PLUGIN}
            $<TARGET_FILE:test_pair_stribeck> $<TARGET_FILE:test_errors>)
  get_property(_all_tests DIRECTORY PROPERTY TESTS)
  foreach(_t IN LISTS _all_tests)
    set_property(TEST ${_t} APPEND PROPERTY ENVIRONMENT
      "LD_PRELOAD=${GS_SANITIZE_PRELOAD}"
      "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=0:exitcode=99"
      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=98")
  endforeach()
endif()
