# Compile options of the plugin (and of the test plugin built from the same sources).
#
# -ffp-contract=off: the opt and /omp variants reproduce the exact style digit for digit,
# and the exact style stock gran/hertz/history, because all do the same IEEE operations in
# the same order.  A compiler allowed to fuse a*b+c into one FMA (GCC's default for
# targets that have FMA, e.g. -march=native on AVX2 CPUs) rounds once instead of twice,
# and may fuse differently in different loops.  On the portable x86-64 baseline (SSE2, no
# FMA) the option changes nothing (doc/benchmarks.md).
#
# The same holds in the opt kernels compiled for AVX2 and AVX-512F by target attributes
# (pair_gran_hertz_history_stribeck_opt.cpp): -ffp-contract=off applies to them, though
# AVX-512F brings FMA instructions (none in the object code: checked with objdump).
#
# The plugin only (not bench/native's stock build): -fno-math-errno: sqrt() does not set
# errno, so the compiler makes one sqrtpd of the sqrts of a vector's lanes
# (hertz_stribeck_contact.h); the results are the same correctly rounded square roots.
# -Wno-psabi: GCC's note that 32- and 64-byte vectors are passed differently without AVX;
# they are only passed inside the AVX2 and AVX-512F kernels.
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
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(granularstribeckplugin PRIVATE -fno-math-errno -Wno-psabi)
endif()
