# GRANULAR_STRIBECK_SANITIZE=on: the plugin and the test programs are built with
# AddressSanitizer and UndefinedBehaviorSanitizer (make test-asan, doc/reliability.md).
# LAMMPS itself stays unsanitized: give the LAMMPS of another build folder
# (-D LAMMPS_SOURCE_DIR/-D LAMMPS_BINARY_DIR) or let the stock one build as usual.
# The unsanitized lmp loads the sanitized plugin only with the sanitizer runtimes first in
# the process: GS_SANITIZE_PRELOAD is the LD_PRELOAD that gives that (the tests set it).

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  message(FATAL_ERROR "GRANULAR_STRIBECK_SANITIZE=on needs g++ or clang++, "
    "not ${CMAKE_CXX_COMPILER_ID}")
endif()
set(GS_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
add_compile_options(${GS_SANITIZE_FLAGS})
add_link_options(-fsanitize=address,undefined)

# the runtime libraries, as the compiler links them
set(GS_SANITIZE_PRELOAD "")
foreach(_rt asan ubsan)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${_rt}.so
    OUTPUT_VARIABLE _rtlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_filename_component(_rtlib "${_rtlib}" REALPATH)
  if(NOT EXISTS "${_rtlib}" OR NOT _rtlib MATCHES "/")
    message(FATAL_ERROR "GRANULAR_STRIBECK_SANITIZE=on: lib${_rt}.so of ${CMAKE_CXX_COMPILER} "
      "not found (Debian: libasan8 and libubsan1, installed with g++)")
  endif()
  if(GS_SANITIZE_PRELOAD)
    string(APPEND GS_SANITIZE_PRELOAD ":")
  endif()
  string(APPEND GS_SANITIZE_PRELOAD "${_rtlib}")
endforeach()
message(STATUS "Sanitizers: ${GS_SANITIZE_FLAGS}; lmp runs with LD_PRELOAD=${GS_SANITIZE_PRELOAD}")
