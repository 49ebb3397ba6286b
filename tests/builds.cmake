# Tests of other build configurations (doc/reliability.md, "Builds, versions, sanitizers").

# -sf omp -pk omp 2: CH runs stock's gran/hertz/history/omp, SH (no /omp variant) the plain
# style; skipped (77) on a LAMMPS without OPENMP, i.e. everywhere but make test-cluster
add_test(NAME omp_suffix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/omp_suffix.sh ${LMP_EXE} ${PLUGIN} ${EXAMPLES})
set_tests_properties(omp_suffix PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2
  ENVIRONMENT "${MPI_ENV}")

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
