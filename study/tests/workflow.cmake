# The study's Snakemake workflow (study/Snakefile; study/tests/workflow.py says what each
# case checks). Needs snakemake (scripts/install-deps.sh study).
set(_wf ${CMAKE_CURRENT_SOURCE_DIR}/workflow.py)
set(_wf_dir ${CMAKE_CURRENT_BINARY_DIR}/workflow_configs)
set(_wf_ok "scene: quick\nphi: [0.58, 0.62]\nseeds: [1]\nU: [100]\nstrain_transient: 0.02\nstrain_sample: 0.05\n")
set(_wf_a "materials:\n  a: {model: ch, mu0: 0.2}\n")

# gs_workflow_error(NAME REGEX TEXT): the campaign.yaml TEXT is refused with an ERROR
# matching REGEX, by snakemake -n, snakemake --cores 1 and campaign.py check; nothing starts
function(gs_workflow_error name regex text)
  file(WRITE ${_wf_dir}/${name}.yaml "${text}")
  add_test(NAME workflow_error_${name} COMMAND ${_wf} ${GS_BUILD} error "${regex}" ${_wf_dir}/${name}.yaml)
  set_tests_properties(workflow_error_${name} PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${MPI_ENV}")
endfunction()

# malformed definitions (the 13 cases the bash runner refused, in YAML)
gs_workflow_error(no_material "no material" "${_wf_ok}")
gs_workflow_error(missing_key "missing key 'seeds'"
  "scene: quick\nphi: [0.6]\nU: [1]\nstrain_transient: 0\nstrain_sample: 1\n${_wf_a}")
gs_workflow_error(unknown_key ":3: unknown key 'speed'" "scene: quick\nphi: [0.6]\nspeed: 1\n")
string(REPLACE "quick" "big" _wf_bad_scene "${_wf_ok}")
gs_workflow_error(bad_scene "scene big: must be quick or paper" "${_wf_bad_scene}${_wf_a}")
gs_workflow_error(bad_range "phi range '0.6:x:0.01': want A:B:STEP"
  "${_wf_ok}materials:\n  a: {model: ch, mu0: 0.2, phi: [\"0.6:x:0.01\"]}\n")
gs_workflow_error(vc_for_ch "material a: Vc is for model sh only"
  "${_wf_ok}materials:\n  a: {model: ch, mu0: 0.2, Vc: 0.06}\n")
gs_workflow_error(sh_without_vc "material b: SH needs Vc" "${_wf_ok}materials:\n  b: {model: sh, mu0: 1}\n")
gs_workflow_error(negative_mu "material a: mu0 -1: must be >= 0" "${_wf_ok}materials:\n  a: {model: ch, mu0: -1}\n")
gs_workflow_error(twice ":9: material a defined twice"
  "${_wf_ok}materials:\n  a: {model: ch, mu0: 0.2}\n  a: {model: ch, mu0: 0.5}\n")
gs_workflow_error(bad_seed "seed 'x': must be a whole number >= 1"
  "scene: quick\nphi: [0.6]\nseeds: [1, x]\nU: [1]\nstrain_transient: 0\nstrain_sample: 1\n${_wf_a}")
gs_workflow_error(zero_U "U '0': must be a number > 0"
  "scene: quick\nphi: [0.6]\nseeds: [1]\nU: [0]\nstrain_transient: 0\nstrain_sample: 1\n${_wf_a}")
gs_workflow_error(bad_keep "keep dumps: must be none or series" "${_wf_ok}keep: dumps\n${_wf_a}")
gs_workflow_error(bad_restart_every "restart_every '-1': must be a strain >= 0" "${_wf_ok}restart_every: -1\n${_wf_a}")
# and those of YAML and of the one name per parameter (the table's Vc and Kn, not vc, kn)
gs_workflow_error(key_twice ":4: key U given twice" "scene: quick\nphi: [0.6]\nU: [1]\nU: [2]\n")
gs_workflow_error(not_yaml "not YAML" "scene: quick\nphi: [0.6\n")
gs_workflow_error(old_name_vc "material b: unknown key 'vc'" "${_wf_ok}materials:\n  b: {model: sh, mu0: 1, vc: 0.06}\n")
string(REPLACE "0.05" "fast" _wf_nan "${_wf_ok}")
gs_workflow_error(not_a_number "strain_sample 'fast': must be a number" "${_wf_nan}${_wf_a}")

# the order file (key order:): a file that is not there, a name that is no run, one named twice
gs_workflow_error(order_missing "nosuch.order: no such order file" "${_wf_ok}order: nosuch.order\n${_wf_a}")
file(WRITE ${_wf_dir}/unknown.order "# a run of another campaign\na_U100_phi0.58_seed1\na_U1_phi0.58_seed1\n")
gs_workflow_error(order_unknown "unknown.order:3: a_U1_phi0.58_seed1 is not a run of this campaign"
  "${_wf_ok}order: ${_wf_dir}/unknown.order\n${_wf_a}")
file(WRITE ${_wf_dir}/twice.order "a_U100_phi0.58_seed1\na_U100_phi0.62_seed1\na_U100_phi0.58_seed1\n")
gs_workflow_error(order_twice "twice.order:3: a_U100_phi0.58_seed1 named twice"
  "${_wf_ok}order: ${_wf_dir}/twice.order\n${_wf_a}")
file(WRITE ${_wf_dir}/two.order "a_U100_phi0.58_seed1 a_U100_phi0.62_seed1\n")
gs_workflow_error(order_two_a_line "two.order:1: 'a_U100_phi0.58_seed1 a_U100_phi0.62_seed1': want one run name a line"
  "${_wf_ok}order: ${_wf_dir}/two.order\n${_wf_a}")

# the tiny campaign through snakemake --cores 2 (its tables are the fixture of resume and
# slurm); killed with SIGKILL mid-campaign and resumed; its runs in the order of an order file
add_test(NAME workflow_tiny COMMAND ${_wf} ${GS_BUILD} tiny)
set_tests_properties(workflow_tiny PROPERTIES FIXTURES_SETUP workflow_tiny)
add_test(NAME workflow_resume COMMAND ${_wf} ${GS_BUILD} resume)
add_test(NAME workflow_order COMMAND ${_wf} ${GS_BUILD} order)
# two campaigns side by side, two Snakemake processes in one folder (as study/ has them)
add_test(NAME workflow_twice COMMAND ${_wf} ${GS_BUILD} twice)
# the same tiny campaign with the Slurm profile on a single-node Slurm (77: skipped, why)
add_test(NAME workflow_slurm COMMAND ${_wf} ${GS_BUILD} slurm)
set_tests_properties(workflow_resume workflow_twice workflow_slurm PROPERTIES FIXTURES_REQUIRED workflow_tiny)
# a campaign of two longer runs straight through (the fixture), then: killed between restart
# files and resumed, here and from its checkpoint elsewhere; read-only and full folders
# (tmpfs mounts: skipped with the reason where they cannot be made, e.g. not root)
add_test(NAME workflow_faults COMMAND ${_wf} ${GS_BUILD} faults)
set_tests_properties(workflow_faults PROPERTIES FIXTURES_SETUP workflow_faults)
foreach(c kill readonly fulltable fullwork)
  add_test(NAME workflow_${c} COMMAND ${_wf} ${GS_BUILD} ${c})
  set_tests_properties(workflow_${c} PROPERTIES FIXTURES_REQUIRED workflow_faults)
endforeach()
# a fresh clone has nothing to do for every complete campaign
add_test(NAME workflow_fresh_clone COMMAND ${_wf} ${GS_BUILD} clone)
set(_wf_runs workflow_tiny workflow_resume workflow_twice workflow_order workflow_slurm workflow_faults workflow_kill
  workflow_readonly workflow_fulltable workflow_fullwork)
set_tests_properties(${_wf_runs} PROPERTIES ENVIRONMENT "${MPI_ENV}" RUN_SERIAL TRUE TIMEOUT 900)
set_tests_properties(workflow_fresh_clone PROPERTIES TIMEOUT 600 ENVIRONMENT "${MPI_ENV}")
set_tests_properties(${_wf_runs} workflow_fresh_clone PROPERTIES SKIP_RETURN_CODE 77)
