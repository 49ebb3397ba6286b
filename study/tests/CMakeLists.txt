# The study's own tests (a ctest project of the study, not of the package): its Snakemake
# workflow (study/Snakefile): malformed definitions, the order of runs, kill and resume, a
# run continued on another clone, full and read-only folders, Slurm, a fresh clone with
# nothing to do. They use a build of the package (lmp and the plugin) as the campaigns do:
#   cmake -S study/tests -B build/study-tests -DGS_BUILD=$PWD/build
#   ctest --test-dir build/study-tests          (`make test` does both)
cmake_minimum_required(VERSION 3.16)
project(study_tests NONE)
enable_testing()
set(GS_BUILD "${CMAKE_CURRENT_SOURCE_DIR}/../../build" CACHE PATH "the package's build folder (lmp and the plugin)")
get_filename_component(GS_BUILD "${GS_BUILD}" ABSOLUTE)
set(MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
    GS_WF_BASE=${CMAKE_CURRENT_BINARY_DIR}/workflow)
include(${CMAKE_CURRENT_SOURCE_DIR}/workflow.cmake)
