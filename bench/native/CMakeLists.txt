# bench/native: stock's gran/hertz/history compiled as the plugin is (with
# GRANULAR_STRIBECK_NATIVE: -march=native), so that make bench compares stock and the plugin
# at the same build flags without a second LAMMPS build.  The stock source
# (GRANULAR/pair_gran_hertz_history.cpp of the LAMMPS in use), unmodified, with its class
# renamed by the preprocessor, registered as gran/hertz/history/native by a plugin of its
# own (stocknativeplugin.so, not installed).

add_library(stocknativeplugin MODULE stocknativeplugin.cpp
  ${LAMMPS_SOURCE_DIR}/GRANULAR/pair_gran_hertz_history.cpp)
target_link_libraries(stocknativeplugin PRIVATE lammps_headers)
target_compile_definitions(stocknativeplugin PRIVATE
  PairGranHertzHistory=PairGranHertzHistoryNative)
set_target_properties(stocknativeplugin PROPERTIES PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
granular_stribeck_flags(stocknativeplugin)
