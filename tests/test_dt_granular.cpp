// compute dt/granular and fix dt/check: the stable timestep of velocity Verlet on known
// contact networks (one grain on a frozen wall, a simple cubic lattice), the limit against
// LAMMPS' own integrator (a perturbation decays just below it and grows just above), and
// the stop of fix dt/check (timestep too large, lost atoms)
#include "lammps_fixture.h"

#include "library.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace gstest;

namespace {

// vector layout of dt/granular
enum { LIMIT, DAMPING, ELASTIC, GERSHGORIN, GRAIN, CONTACTS, OVERLAP };

std::vector<double> cvec(LammpsRun &lmp, const char *id, int n = 7)
{
  auto v = (double *) lammps_extract_compute(lmp.handle, id, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  if (!v) throw LammpsError(std::string("no global vector of compute ") + id);
  return std::vector<double>(v, v + n);
}

double cscalar(LammpsRun &lmp, const char *id)
{
  auto v = (double *) lammps_extract_compute(lmp.handle, id, LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR);
  if (!v) throw LammpsError(std::string("no global scalar of compute ") + id);
  return *v;
}

// the limit of one mode x'' = -w2 x - c x' under velocity Verlet with half-step damping
double dtmode(double c, double w2)
{
  return 4.0 / (c + std::sqrt(c * c + 4.0 * w2));
}

const double KN = 1.5e7, KT = 1.2e7, GN = 1.5e5, MASS = 1.0, DELTA = 0.02;

struct StyleCase {
  const char *pair;    // pair style (and its arguments up to mu0 dampflag) with %g for mu0
  const char *tail;    // what follows dampflag
  bool hertz;
};

std::string name_of(const ::testing::TestParamInfo<StyleCase> &info)
{
  std::string s = info.param.pair;
  for (auto &c : s)
    if (c == '/') c = '_';
  return s;
}

void units_and_box(LammpsRun &lmp, const char *boundary = "p p p")
{
  lmp.load_plugin();
  lmp.command(strf(R"(
    units cgs
    atom_style sphere
    atom_modify map array
    boundary %s
    comm_modify vel yes
    region box block 0 4 0 4 0 6
    create_box 1 box
    neighbor 0.2 bin)",
                   boundary));
}

void pair(LammpsRun &lmp, const StyleCase &s, double mu)
{
  lmp.command(strf("pair_style %s %g %g %g 0.0 %g 0 %s", s.pair, KN, KT, GN, mu, s.tail));
  lmp.command("pair_coeff * *");
}

}    // namespace

// =======================================================================================
// one grain of diameter 1 and mass MASS pressed with overlap DELTA on a frozen wall grain:
// c = gamma_n*p, w^2 = (1.5 kn p + 3.5 kt p)/m with p = sqrt(DELTA/4) (Hertz) or 1 (Hooke);
// both methods are exact for one grain
// =======================================================================================

class OneGrain : public ::testing::TestWithParam<StyleCase> {
 protected:
  void setup(LammpsRun &lmp, double mu, double delta = DELTA)
  {
    units_and_box(lmp);
    lmp.command("create_atoms 1 single 2.0 2.0 1.0");
    lmp.command(strf("create_atoms 1 single 2.0 2.0 %.17g", 2.0 - delta));
    lmp.command("set atom * diameter 1.0");
    lmp.command(strf("set atom * mass %.17g", MASS));
    lmp.command("group wall id 1");
    lmp.command("group grain id 2");
    pair(lmp, GetParam(), mu);
    lmp.command("fix frz wall freeze");
    lmp.command("fix nve grain nve/sphere");
    lmp.command("compute g grain dt/granular method gershgorin");
    lmp.command("compute p grain dt/granular method power iterations 5");
    lmp.command("thermo_style custom step c_g c_p");
    lmp.command("run 0");
  }
  double p(double delta = DELTA) const { return GetParam().hertz ? std::sqrt(delta * 0.25) : 1.0; }
  double kfac() const { return GetParam().hertz ? 1.5 : 1.0; }
};

TEST_P(OneGrain, LimitOfDampingAndBothSprings)
{
  LammpsRun lmp;
  setup(lmp, 0.5);
  const double c = GN * p();
  const double w2 = (kfac() * KN + 3.5 * KT) * p() / MASS;
  for (const char *id : {"g", "p"}) {
    SCOPED_TRACE(id);
    auto v = cvec(lmp, id);
    EXPECT_NEAR(v[LIMIT], dtmode(c, w2), 1e-12 * dtmode(c, w2));
    EXPECT_NEAR(cscalar(lmp, id), v[LIMIT], 0.0);
    EXPECT_NEAR(v[DAMPING], 2.0 / c, 1e-12 * 2.0 / c);
    EXPECT_NEAR(v[ELASTIC], 2.0 / std::sqrt(w2), 1e-12 * 2.0 / std::sqrt(w2));
    EXPECT_NEAR(v[GERSHGORIN], dtmode(c, w2), 1e-12 * dtmode(c, w2));
    EXPECT_EQ(v[GRAIN], 2.0);
    EXPECT_EQ(v[CONTACTS], 1.0);
    EXPECT_NEAR(v[OVERLAP], DELTA, 1e-14);
  }
}

TEST_P(OneGrain, NoFrictionNoTangentialSpring)
{
  LammpsRun lmp;
  setup(lmp, 0.0);
  const double c = GN * p(), w2 = kfac() * KN * p() / MASS;
  auto v = cvec(lmp, "p");
  EXPECT_NEAR(v[LIMIT], dtmode(c, w2), 1e-12 * dtmode(c, w2));
  EXPECT_NEAR(v[ELASTIC], 2.0 / std::sqrt(w2), 1e-12 * 2.0 / std::sqrt(w2));
}

TEST_P(OneGrain, NoContactNoLimit)
{
  LammpsRun lmp;
  setup(lmp, 0.5, -0.1);
  auto v = cvec(lmp, "g");
  EXPECT_TRUE(std::isinf(v[LIMIT]));
  EXPECT_EQ(v[CONTACTS], 0.0);
  EXPECT_EQ(v[OVERLAP], 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Styles, OneGrain,
    ::testing::Values(StyleCase{"gran/hertz/history", "", true},
                      StyleCase{"gran/hertz/history/stribeck", "vc 0.06", true},
                      StyleCase{"gran/hooke/history", "", false},
                      StyleCase{"gran/hooke", "", false}),
    name_of);

// =======================================================================================
// simple cubic lattice, 4x4x4, periodic, spacing 0.99, diameter 1: every grain has six
// contacts of overlap 0.01, meff = m/2, c = (m/2)*gamma_n*p.  Along x only x-bonds act,
// lambda = (2c/m)(1 - cos k): the largest damping rate is 4c/m = 2 gamma_n p (zone
// boundary), the Gershgorin bound (2c + 6c)/m = 4 gamma_n p; stiffness alike
// =======================================================================================

class Lattice : public ::testing::TestWithParam<const char *> {};

TEST_P(Lattice, PowerIsExactGershgorinIsTwiceTheRate)
{
  LammpsRun lmp;
  lmp.load_plugin();
  lmp.command(strf(R"(
    units cgs
    atom_style sphere
    atom_modify map array
    boundary p p p
    newton %s
    comm_modify vel yes
    lattice sc 0.99 origin 0.5 0.5 0.5
    region box block 0 4 0 4 0 4
    create_box 1 box
    create_atoms 1 box
    set atom * diameter 1.0
    set atom * mass 1.0
    neighbor 0.1 bin)",
                   GetParam()));
  lmp.command(strf("pair_style gran/hertz/history/stribeck %g %g %g 0.0 0.0 0 vc inf", KN, KT, GN));
  lmp.command("pair_coeff * *");
  lmp.command("fix nve all nve/sphere");
  lmp.command("compute g all dt/granular method gershgorin");
  lmp.command("compute p all dt/granular method power");
  lmp.command("thermo_style custom step c_g c_p");
  lmp.command("run 0");
  const double p = std::sqrt(0.01 * 0.25), k = 1.5 * KN * p;
  auto vp = cvec(lmp, "p");
  auto vg = cvec(lmp, "g");
  EXPECT_NEAR(vp[DAMPING], 2.0 / (2.0 * GN * p), 1e-10 * vp[DAMPING]);
  EXPECT_NEAR(vp[ELASTIC], 2.0 / std::sqrt(4.0 * k), 1e-10 * vp[ELASTIC]);
  EXPECT_NEAR(vp[LIMIT], dtmode(2.0 * GN * p, 4.0 * k), 1e-10 * vp[LIMIT]);
  EXPECT_NEAR(vg[DAMPING], 2.0 / (4.0 * GN * p), 1e-12 * vg[DAMPING]);
  EXPECT_NEAR(vg[LIMIT], dtmode(4.0 * GN * p, 8.0 * k), 1e-12 * vg[LIMIT]);
  EXPECT_EQ(vg[LIMIT], vp[GERSHGORIN]);
  EXPECT_EQ(vg[CONTACTS], 6.0);
  EXPECT_NEAR(vg[OVERLAP], 0.01, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Newton, Lattice, ::testing::Values("on", "off"));

// =======================================================================================
// LAMMPS' integrator: a grain between two frozen wall grains (overlap DELTA each, mu = 0)
// has one mode along z, c = 2 gamma_n p, w^2 = 3 kn p/m.  A small velocity kick decays over
// 400 steps at 0.97 x the computed limit and grows at 1.03 x: the criterion
// (w dt)^2 + 2 c dt < 4 is that of fix nve/sphere with gran/hertz/history
// =======================================================================================

// a grain between two frozen wall grains, overlap DELTA on both sides, in equilibrium
static void column(LammpsRun &lmp, const char *style, const char *tail, double mu)
{
  units_and_box(lmp);
  lmp.command("create_atoms 1 single 2.0 2.0 1.0");
  lmp.command(strf("create_atoms 1 single 2.0 2.0 %.17g", 2.0 - DELTA));
  lmp.command(strf("create_atoms 1 single 2.0 2.0 %.17g", 3.0 - 2.0 * DELTA));
  lmp.command("set atom * diameter 1.0");
  lmp.command("set atom * mass 1.0");
  lmp.command("group wall id 1 3");
  lmp.command("group grain id 2");
  lmp.command(strf("pair_style %s %g %g %g 0.0 %g 0 %s", style, KN, KT, GN, mu, tail));
  lmp.command("pair_coeff * *");
  lmp.command("fix frz wall freeze");
  lmp.command("fix nve grain nve/sphere");
  lmp.command("compute p grain dt/granular method power");
  lmp.command("thermo_style custom step c_p");
  lmp.command("run 0");
}

static double kicked(double factor, bool check_limit)
{
  LammpsRun lmp;
  column(lmp, "gran/hertz/history", "", 0.0);
  const double lim = cscalar(lmp, "p");
  if (check_limit) {
    const double p = std::sqrt(DELTA * 0.25);
    EXPECT_NEAR(lim, dtmode(2.0 * GN * p, 3.0 * KN * p), 1e-12 * lim);
  }
  lmp.command("velocity grain set 0 0 1e-6 units box");
  lmp.command(strf("timestep %.17g", factor * lim));
  lmp.command("run 400");
  return std::fabs(lmp.gather3("v")[5]) / 1e-6;
}

TEST(Integrator, KickDecaysBelowAndGrowsAboveTheLimit)
{
  EXPECT_LT(kicked(0.97, true), 1e-2);
  EXPECT_GT(kicked(1.03, false), 1e2);
}

// fix dt/check on the grain between two walls (at rest, in equilibrium): just below the
// limit the run goes on and its scalar is dt/limit; just above it stops, naming both

TEST_P(OneGrain, CheckStopsJustAboveTheLimit)
{
  GS_SKIP_WITHOUT_EXCEPTIONS();
  LammpsRun lmp;
  column(lmp, GetParam().pair, GetParam().tail, 0.5);
  const double lim = cscalar(lmp, "p");
  lmp.command("fix chk all dt/check 1 c_p");
  lmp.command(strf("timestep %.17g", 0.99 * lim));
  lmp.command("run 3");
  auto r = (double *) lammps_extract_fix(lmp.handle, "chk", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR, 0, 0);
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(*r, 0.99, 1e-12);
  lammps_free(r);
  lmp.command(strf("timestep %.17g", 1.02 * lim));
  auto err = lmp.error_of("run 3");
  EXPECT_NE(err.find("Timestep"), std::string::npos) << err;
  EXPECT_NE(err.find("exceeds 1 x the stable limit"), std::string::npos) << err;
  EXPECT_NE(err.find("compute p at step"), std::string::npos) << err;
  EXPECT_NE(err.find("grain 2 with 2 contacts"), std::string::npos) << err;
}

// =======================================================================================
// fix dt/check names lost atoms before anything else fails: a grain leaves a box with
// fixed z boundaries between two thermo outputs
// =======================================================================================

TEST(Check, LostAtomsAreNamed)
{
  GS_SKIP_WITHOUT_EXCEPTIONS();
  LammpsRun lmp;
  units_and_box(lmp, "p p f");
  lmp.command("create_atoms 1 single 2.0 2.0 1.0");
  lmp.command("create_atoms 1 single 2.0 2.0 1.98");
  lmp.command("create_atoms 1 single 2.0 2.0 5.5");
  lmp.command("set atom * diameter 1.0");
  lmp.command("set atom * mass 1.0");
  lmp.command("group wall id 1");
  lmp.command("group grain id 2 3");
  lmp.command(strf("pair_style gran/hertz/history %g %g %g 0.0 0.5 0", KN, KT, GN));
  lmp.command("pair_coeff * *");
  lmp.command("fix frz wall freeze");
  lmp.command("fix nve grain nve/sphere");
  lmp.command("compute p grain dt/granular method power");
  lmp.command("fix chk all dt/check 10 c_p");
  lmp.command("velocity grain set 0 0 100 units box");
  lmp.command("timestep 1e-5");
  lmp.command("thermo 100000");
  auto err = lmp.error_of("run 2000");
  EXPECT_NE(err.find("Lost atoms at step"), std::string::npos) << err;
  EXPECT_NE(err.find("2 of 3 left"), std::string::npos) << err;
  EXPECT_NE(err.find("timestep 1e-05 s"), std::string::npos) << err;
}
