// Bad input: every case must stop LAMMPS with an error->all() ERROR naming the problem.
// One LAMMPS instance per case, in this process, through the library interface (the exit
// status of the lmp executable on an error is checked once, by the error_exit_status test).
#include "lammps_fixture.h"

#include <gtest/gtest.h>

#include <regex>

using namespace gstest;

struct BadInput {
  const char *name;
  const char *regex;       // ECMAScript regex the message must contain
  const char *commands;    // after the two-sphere set-up and the plugin load; then run 0
  TwoSpheres spheres;
};

static std::string case_name(const ::testing::TestParamInfo<BadInput> &info)
{
  return info.param.name;
}

class Errors : public ::testing::TestWithParam<BadInput> {};

TEST_P(Errors, StopWithTheMessage)
{
  GS_SKIP_WITHOUT_EXCEPTIONS();
  const auto &c = GetParam();
  LammpsRun lmp;
  setup_two_spheres(lmp, c.spheres);
  lmp.load_plugin();
  int type = 0;
  auto msg = lmp.error_of(std::string(c.commands) + "\nrun 0", &type);
  ASSERT_FALSE(msg.empty()) << "no error";
  EXPECT_EQ(msg.rfind("ERROR: ", 0), 0u) << msg;
  EXPECT_EQ(type, 1) << "not an error->all(): " << msg;
  EXPECT_TRUE(std::regex_search(msg, std::regex(c.regex))) << "expected /" << c.regex
                                                           << "/, got: " << msg;
}

// the two spheres (0.9 cm apart: overlapping) of the pair cases lie along x, those of the
// compute cases along z, in a box periodic in x and y only
static TwoSpheres spheres(char axis, const char *atom_style = "sphere",
                          const char *boundary = "p p p", bool ghost_velocities = true)
{
  TwoSpheres s;
  s.distance = 0.9;
  s.axis = axis;
  s.atom_style = atom_style;
  s.boundary = boundary;
  s.ghost_velocities = ghost_velocities;
  return s;
}

static TwoSpheres along_x(const char *atom_style = "sphere", bool ghost_velocities = true)
{
  return spheres('x', atom_style, "p p p", ghost_velocities);
}

static TwoSpheres along_z(const char *atom_style = "sphere", const char *boundary = "p p f")
{
  return spheres('z', atom_style, boundary);
}

#define S "pair_style gran/hertz/history/stribeck "
#define OK "1.5e7 NULL 1.5e5 NULL 0.5 0"
#define COEFF "\npair_coeff * *"

static const BadInput pair_cases[] = {
    {"too_few", "Illegal pair_style gran/hertz/history/stribeck command: missing argument",
     S "1.5e7 1.5e7 1.5e5" COEFF, along_x()},
    {"vc_no_value", "Illegal pair_style gran/hertz/history/stribeck vc command: missing arg",
     S OK " vc" COEFF, along_x()},
    {"vc_without_keyword", "Unknown pair_style gran/hertz/history/stribeck keyword: 0.06",
     S OK " 0.06" COEFF, along_x()},
    {"vc_negative", "vc -0.1: must be >= 0 or inf", S OK " vc -0.1" COEFF, along_x()},
    {"vc_word", "floating point.*'fast'", S OK " vc fast" COEFF, along_x()},
    {"vc_nan", "floating point.*'nan'", S OK " vc nan" COEFF, along_x()},
    {"kn_word", "floating point.*'stiff'", S "stiff NULL 1.5e5 NULL 0.5 0" COEFF, along_x()},
    {"kn_negative", "Kn -1.5e7: must be >= 0", S "-1.5e7 NULL 1.5e5 NULL 0.5 0" COEFF,
     along_x()},
    {"kt_negative", "Kt -2: must be >= 0", S "1.5e7 -2 1.5e5 NULL 0.5 0" COEFF, along_x()},
    {"gn_negative", "gamma_n -1: must be >= 0", S "1.5e7 NULL -1 NULL 0.5 0" COEFF, along_x()},
    {"gt_negative", "gamma_t -3: must be >= 0", S "1.5e7 NULL 1.5e5 -3 0.5 1" COEFF,
     along_x()},
    {"mu0_negative", "mu0 -0.5: must be in", S "1.5e7 NULL 1.5e5 NULL -0.5 0" COEFF,
     along_x()},
    {"damp_flag", "dampflag 2: must be 0 or 1", S "1.5e7 NULL 1.5e5 NULL 0.5 2" COEFF,
     along_x()},
    {"damp_word", "integer.*'yes'", S "1.5e7 NULL 1.5e5 NULL 0.5 yes" COEFF, along_x()},
    {"extra_arg", "Unknown pair_style gran/hertz/history/stribeck keyword: 7",
     S OK " vc 1 limit_damping 7" COEFF, along_x()},
    {"unknown_kw", "Unknown pair_style gran/hertz/history/stribeck keyword: speed",
     S OK " vc 1 speed 3" COEFF, along_x()},
    {"atom_style", "requires atom attributes radius, rmass, omega", S OK COEFF,
     along_x("atomic")},
    {"ghost_vel", "requires ghost atoms store velocity", S OK COEFF, along_x("sphere", false)},
};
INSTANTIATE_TEST_SUITE_P(Pair, Errors, ::testing::ValuesIn(pair_cases), case_name);

#define SH S OK " vc 1" COEFF "\n"
#define LJ "pair_style lj/cut 1.0\npair_coeff * * 1.0 1.0\n"
#define THERMO "\nthermo_style custom step c_c[1]"

static const BadInput compute_cases[] = {
    {"fluct_args", "Unknown compute contact/fluct keyword: all",
     SH "compute c all contact/fluct all" THERMO, along_z()},
    {"fluct_radius", "Compute contact/fluct requires atom attribute radius",
     LJ "compute c all contact/fluct" THERMO, along_z("atomic")},
    {"fluct_no_pair", "Compute contact/fluct requires a pair style be defined",
     "compute c all contact/fluct" THERMO, along_z()},
    {"fluct_empty", "Compute contact/fluct c: group none has no atoms",
     SH "group none empty\ncompute c none contact/fluct" THERMO, along_z()},
    {"wall_not_periodic", "Compute stress/wall requires a box periodic in x and y",
     SH "compute c upper stress/wall" THERMO, along_z("sphere", "p f f")},
    {"wall_radius", "Compute stress/wall requires atom attribute radius",
     LJ "compute c upper stress/wall" THERMO, along_z("atomic")},
    {"wall_lj", "Compute stress/wall requires pair style gran/hooke",
     LJ "compute c upper stress/wall" THERMO, along_z()},
    {"wall_granular", "Compute stress/wall requires pair style gran/hooke",
     "pair_style granular\npair_coeff * * hertz/material 1e8 0.3 0.3 tangential "
     "linear_nohistory 1.0 0.4 damping mass_velocity\ncompute c upper stress/wall" THERMO,
     along_z()},
    {"wall_side", "Unknown compute stress/wall side: middle",
     SH "compute c upper stress/wall side middle" THERMO, along_z()},
    {"wall_side_missing", "Illegal compute stress/wall side command: missing argument",
     SH "compute c upper stress/wall side" THERMO, along_z()},
    {"wall_keyword", "Unknown compute stress/wall keyword: area",
     SH "compute c upper stress/wall area 2.0" THERMO, along_z()},
    {"wall_all", "Compute stress/wall c side auto needs atoms in and outside group all",
     SH "compute c all stress/wall" THERMO, along_z()},
    {"wall_same_z", "group lower is neither above nor below the other atoms",
     SH "set atom 1 z 5.45\nset atom 1 x 6.5\ncompute c lower stress/wall" THERMO, along_z()},
};
INSTANTIATE_TEST_SUITE_P(Computes, Errors, ::testing::ValuesIn(compute_cases), case_name);

// compute dt/granular and fix dt/check: a grain on a frozen grain (fix freeze)
#define GRAN "pair_style gran/hertz/history 1.5e7 NULL 1.5e5 NULL 0.5 0\npair_coeff * *\n"
#define FROZEN "group wall id 1\nfix frz wall freeze\n"
#define DT "compute c all dt/granular"

static const BadInput timestep_cases[] = {
    {"dt_method", "Compute dt/granular method exact: must be gershgorin or power",
     GRAN FROZEN DT " method exact", along_z()},
    {"dt_method_missing", "Illegal compute dt/granular method command: missing argument",
     GRAN FROZEN DT " method", along_z()},
    {"dt_iterations", "Compute dt/granular iterations 0: must be at least 1",
     GRAN FROZEN DT " iterations 0", along_z()},
    {"dt_keyword", "Compute dt/granular: unknown keyword safety",
     GRAN FROZEN DT " safety 0.5", along_z()},
    {"dt_radius", "Compute dt/granular requires atom attributes radius and rmass", LJ DT,
     along_z("atomic")},
    {"dt_pair_lj", "Compute dt/granular requires pair style gran/hooke.*not lj/cut",
     LJ FROZEN DT, along_z()},
    {"dt_pair_granular", "Compute dt/granular requires pair style gran/hooke.*not granular",
     "pair_style granular\npair_coeff * * hertz/material 1e8 0.3 0.3 tangential "
     "linear_nohistory 1.0 0.4 damping mass_velocity\n" FROZEN DT "\nthermo_style custom step c_c",
     along_z()},
    {"check_args", "Illegal fix dt/check command: missing argument",
     GRAN FROZEN "fix k all dt/check 10", along_z()},
    {"check_every", "Fix dt/check N 0: must be > 0",
     GRAN FROZEN DT "\nfix k all dt/check 0 c_c", along_z()},
    {"check_cid", "Fix dt/check c: expected c_ID of a compute dt/granular",
     GRAN FROZEN DT "\nfix k all dt/check 10 c", along_z()},
    {"check_factor", "Fix dt/check factor 0: must be > 0",
     GRAN FROZEN DT "\nfix k all dt/check 10 c_c factor 0", along_z()},
    {"check_keyword", "Fix dt/check: unknown keyword every",
     GRAN FROZEN DT "\nfix k all dt/check 10 c_c every 2", along_z()},
    {"check_limit", "Fix dt/check limit 0: must be >= 1",
     GRAN FROZEN DT "\nfix k all dt/check 10 c_c limit 0", along_z()},
    {"check_missing", "Fix dt/check: compute nope does not exist",
     GRAN FROZEN "fix k all dt/check 10 c_nope", along_z()},
    {"check_style", "Fix dt/check: compute k is of style ke, not dt/granular",
     GRAN FROZEN "compute k all ke\nfix c all dt/check 10 c_k", along_z()},
    {"check_tenfold",
     "Timestep 0.001 s exceeds 1 x the stable limit .* of compute c at step 0 .*: lower the "
     "timestep",
     GRAN FROZEN DT "\nfix k all dt/check 10 c_c\ntimestep 1e-3", along_z()},
};
INSTANTIATE_TEST_SUITE_P(Timestep, Errors, ::testing::ValuesIn(timestep_cases), case_name);
