# Campaign runner (study/scripts/campaign): malformed definitions, kill and resume, Slurm.

set(_camp_dir ${CMAKE_CURRENT_BINARY_DIR}/campaign_defs)
set(_camp_ok "scene = quick\nphi = 0.58 0.62\nseeds = 1\nU = 100\nstrain_transient = 0.02\nstrain_sample = 0.05\n")

# gs_campaign_error(NAME REGEX TEXT): `study/scripts/campaign check` on the definition TEXT must
# exit with status 2 and an ERROR matching REGEX, and `run` must start nothing
function(gs_campaign_error name regex text)
  file(MAKE_DIRECTORY ${_camp_dir}/${name})
  file(WRITE ${_camp_dir}/${name}/campaign.def "${text}")
  add_test(NAME campaign_error_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_error.sh "${regex}"
            ${PROJECT_SOURCE_DIR}/study/scripts/campaign ${_camp_dir}/${name}/campaign.def ${CMAKE_BINARY_DIR})
endfunction()

gs_campaign_error(no_material "no 'material NAME = \\.\\.\\.' line" "${_camp_ok}")
gs_campaign_error(missing_key "missing key 'seeds'"
  "scene = quick\nphi = 0.6\nU = 1\nstrain_transient = 0\nstrain_sample = 1\nmaterial a = model=ch mu0=0.2\n")
gs_campaign_error(unknown_key ":3: unknown key 'speed'" "scene = quick\nphi = 0.6\nspeed = 1\n")
string(REPLACE "quick" "big" _bad_scene "${_camp_ok}")
gs_campaign_error(bad_scene "scene big: must be quick or paper"
  "${_bad_scene}material a = model=ch mu0=0.2\n")
gs_campaign_error(bad_range "phi range '0.6:x:0.01': want A:B:STEP"
  "${_camp_ok}material a = model=ch mu0=0.2 phi=0.6:x:0.01\n")
gs_campaign_error(vc_for_ch "material a: vc= is for model=sh only"
  "${_camp_ok}material a = model=ch mu0=0.2 vc=0.06\n")
gs_campaign_error(sh_without_vc "material b: SH needs vc="
  "${_camp_ok}material b = model=sh mu0=1\n")
gs_campaign_error(negative_mu "material a: mu0 -1: must be >= 0"
  "${_camp_ok}material a = model=ch mu0=-1\n")
gs_campaign_error(twice "material a defined twice"
  "${_camp_ok}material a = model=ch mu0=0.2\nmaterial a = model=ch mu0=0.5\n")
gs_campaign_error(bad_seed "seed 'x': must be a whole number >= 1"
  "scene = quick\nphi = 0.6\nseeds = 1 x\nU = 1\nstrain_transient = 0\nstrain_sample = 1\nmaterial a = model=ch mu0=0.2\n")
gs_campaign_error(zero_U "U '0': must be a number > 0"
  "scene = quick\nphi = 0.6\nseeds = 1\nU = 0\nstrain_transient = 0\nstrain_sample = 1\nmaterial a = model=ch mu0=0.2\n")
gs_campaign_error(bad_keep "keep 'dumps': must be none or series"
  "${_camp_ok}keep = dumps\nmaterial a = model=ch mu0=0.2\n")

# a tiny campaign killed with SIGKILL mid-run resumes to the rows of an uninterrupted one
add_test(NAME campaign_kill_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_resume.sh ${CMAKE_BINARY_DIR})
# the same tiny campaign as an array job of a single-node Slurm (skipped, saying why, where
# Slurm is not installed or does not start)
add_test(NAME campaign_slurm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign.sh ${CMAKE_BINARY_DIR})
set_tests_properties(campaign_slurm PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(campaign_kill_resume campaign_slurm PROPERTIES
  ENVIRONMENT "${MPI_ENV}" RUN_SERIAL TRUE TIMEOUT 900)
