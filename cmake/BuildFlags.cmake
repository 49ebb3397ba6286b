# Compile options of the plugin (and of the test plugin built from the same sources).
#
# -ffp-contract=off: the opt and /omp variants reproduce the exact style digit for digit,
# and the exact style stock gran/hertz/history, because all do the same IEEE operations in
# the same order.  A compiler allowed to fuse a*b+c into one FMA (GCC's default for
# targets that have FMA, e.g. -march=native on AVX2 CPUs) rounds once instead of twice,
# and may fuse differently in different loops.  On the portable x86-64 baseline (SSE2, no
# FMA) the option changes nothing (doc/benchmarks.md).
#
# GRANULAR_STRIBECK_NATIVE: -march=native (the LAMMPS that loads the plugin keeps its own
# flags; stock's styles are not rebuilt).

function(granular_stribeck_flags target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -ffp-contract=off)
    if(GRANULAR_STRIBECK_NATIVE)
      target_compile_options(${target} PRIVATE -march=native)
    endif()
  endif()
endfunction()

granular_stribeck_flags(granularstribeckplugin)
