# The study's own tests (study/, not the package): its campaign runner study/scripts/campaign,
# malformed definitions, kill and resume, a run continued on another clone, full and
# read-only folders, Slurm. Added by tests/CMakeLists.txt when study/ is there; they use
# the package's build (LMP_EXE, PLUGIN, MPI_ENV of tests/).
include(${CMAKE_CURRENT_SOURCE_DIR}/campaigns.cmake)
# the Snakemake workflow that replaces it (study/workflow)
include(${CMAKE_CURRENT_SOURCE_DIR}/workflow.cmake)

# the campaign runner: kill and resume from a restart file, read-only and full folders
# (tmpfs mounts: skipped with the reason where they cannot be made, e.g. not root)
add_test(NAME faults_campaign_setup
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_faults.sh ${CMAKE_BINARY_DIR} setup)
set_tests_properties(faults_campaign_setup PROPERTIES FIXTURES_SETUP faults_campaign)
foreach(c kill clone readonly fulltable fullwork)
  add_test(NAME faults_campaign_${c}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_faults.sh ${CMAKE_BINARY_DIR} ${c})
  set_tests_properties(faults_campaign_${c} PROPERTIES FIXTURES_REQUIRED faults_campaign
    SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(faults_campaign_setup faults_campaign_kill faults_campaign_clone faults_campaign_readonly
  faults_campaign_fulltable faults_campaign_fullwork PROPERTIES
  ENVIRONMENT "${MPI_ENV}" RUN_SERIAL TRUE TIMEOUT 900)

# bad input of the campaign key restart_every
gs_campaign_error(bad_restart_every "restart_every '-1': must be a strain >= 0"
  "${_camp_ok}restart_every = -1\nmaterial a = model=ch mu0=0.2\n")

