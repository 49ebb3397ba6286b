// compute contact/fluct and compute stress/wall on configurations with a known answer, against
// stock LAMMPS on a sheared packing, and the elastic energy of gran/hertz/history/stribeck
// (analytic two-sphere value, energy conservation of an elastic collision)
#include "lammps_fixture.h"

#include "compute.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "library.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "gs_lammps_compat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <mpi.h>
#include <sstream>

using namespace gstest;

static const std::string DECK = std::string(GS_EXAMPLES) + "/pair/in.stribeck-shear";

static bool lmp_rank0()
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0;
}

static LAMMPS_NS::LAMMPS *lmp_of(LammpsRun &lmp)
{
  return (LAMMPS_NS::LAMMPS *) lmp.handle;
}

// a fix by its ID (Modify::find_fix: in every LAMMPS version the plugin supports)
static LAMMPS_NS::Fix *fix_of(LammpsRun &lmp, const std::string &id)
{
  auto modify = lmp_of(lmp)->modify;
  const int ifix = modify->find_fix(id);
  return ifix < 0 ? nullptr : modify->fix[ifix];
}

// the global vector of a compute (invoked by the library if not current)
static std::vector<double> cvec(LammpsRun &lmp, const char *id, int n)
{
  auto v = (double *) lammps_extract_compute(lmp.handle, id, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  if (!v) throw LammpsError(std::string("no global vector of compute ") + id);
  return std::vector<double>(v, v + n);
}

// vector layout of contact/fluct
enum { Z, SPREAD, RATTLERS, NFLUCT };
// vector layout of stress/wall
enum { SXZ, SYZ, SZZ, FX, FY, FZ, NWALL };

static std::vector<double> fluct(LammpsRun &lmp, const char *id)
{
  return cvec(lmp, id, NFLUCT);
}

static std::vector<double> wall(LammpsRun &lmp, const char *id)
{
  return cvec(lmp, id, NWALL);
}

// =======================================================================================
// compute contact/fluct on simple cubic lattices, 4x4x4 in a fully periodic box
// =======================================================================================

struct LatticeCase {
  const char *pair;      // pair style command
  const char *newton;    // on / off
};

static std::string name_of(const ::testing::TestParamInfo<LatticeCase> &info)
{
  std::string s = info.param.pair;
  s = s.substr(11, s.find(' ', 11) - 11);    // after "pair_style "
  for (auto &c : s)
    if (c == '/') c = '_';
  return s + "_newton_" + info.param.newton;
}

class Lattice : public ::testing::TestWithParam<LatticeCase> {
 protected:
  // lattice spacing 1, atoms at half-integer positions, diameter d
  void setup(LammpsRun &lmp, double d)
  {
    lmp.load_plugin();
    lmp.command(strf(R"(
      units cgs
      atom_style sphere
      atom_modify map array
      boundary p p p
      newton %s
      comm_modify vel yes
      lattice sc 1.0 origin 0.5 0.5 0.5
      region box block 0 4 0 4 0 4
      create_box 1 box
      create_atoms 1 box
      set atom * diameter %.17g
      set atom * density 1.0
      neighbor 0.1 bin)",
                     GetParam().newton, d));
    lmp.command(GetParam().pair);
    lmp.command("pair_coeff * *");
  }
  // box lengths 4*s: spacing s along each axis (atoms are remapped)
  static void scale(LammpsRun &lmp, double sx, double sy, double sz)
  {
    lmp.command(strf("change_box all x final 0 %.17g y final 0 %.17g z final 0 %.17g remap", 4 * sx,
                     4 * sy, 4 * sz));
  }
};

// compressed (spacing 0.99): 6 contacts each; expanded (1.01): none, all rattlers

TEST_P(Lattice, CompressedHasSixContactsExpandedNone)
{
  LammpsRun lmp;
  setup(lmp, 1.0);
  lmp.command("compute fl all contact/fluct");
  const struct {
    double spacing, z, rattlers;
  } cases[] = {{0.99, 6.0, 0.0}, {1.01, 0.0, 1.0}};
  for (const auto &c : cases) {
    scale(lmp, c.spacing, c.spacing, c.spacing);
    lmp.command("run 0");
    auto v = fluct(lmp, "fl");
    EXPECT_EQ(v[Z], c.z) << "spacing " << c.spacing;
    EXPECT_EQ(v[SPREAD], 0.0);
    EXPECT_EQ(v[RATTLERS], c.rattlers);
  }
}

// spacing 1; layer z = 0.5 of large atoms (d = 1.04), the others small (d = 0.98):
// large-large and large-small neighbours touch (sum of radii 1.04, 1.01), small-small do
// not (0.98).  Large atoms: 4 in-plane + 2 out-of-plane contacts = 6 (16 atoms); small atoms
// in the two layers next to the large layer: 1 (32 atoms); the layer opposite: 0 (16 atoms).

TEST_P(Lattice, MixedLayersGiveExactMoments)
{
  LammpsRun lmp;
  setup(lmp, 0.98);
  lmp.command("region rlarge block INF INF INF INF 0 1 units box");
  lmp.command("group large region rlarge");
  lmp.command("group small subtract all large");
  lmp.command("set group large diameter 1.04");
  lmp.command("compute all all contact/fluct");
  lmp.command("compute small small contact/fluct");
  lmp.command("compute large large contact/fluct");
  lmp.command("compute ca all contact/atom");
  lmp.command("compute red all reduce sum c_ca");
  lmp.command("thermo_style custom step c_red");
  lmp.command("run 0");

  // all 64 atoms: mean (16*6 + 32*1)/64 = 2, mean square (16*36 + 32)/64 = 9.5
  auto a = fluct(lmp, "all");
  EXPECT_DOUBLE_EQ(a[Z], 2.0);
  EXPECT_DOUBLE_EQ(a[SPREAD], std::sqrt(9.5 - 2.0 * 2.0));
  EXPECT_DOUBLE_EQ(a[RATTLERS], 48.0 / 64.0);
  // the small atoms alone, their contacts with the large atoms included: 32 of 48 have one
  auto s = fluct(lmp, "small");
  EXPECT_DOUBLE_EQ(s[Z], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s[SPREAD], std::sqrt(2.0 / 3.0 - 4.0 / 9.0));
  EXPECT_DOUBLE_EQ(s[RATTLERS], 1.0);
  auto l = fluct(lmp, "large");
  EXPECT_EQ(l[Z], 6.0);
  EXPECT_EQ(l[SPREAD], 0.0);
  EXPECT_EQ(l[RATTLERS], 0.0);
  // as stock compute contact/atom
  auto red =
      (double *) lammps_extract_compute(lmp.handle, "red", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR);
  ASSERT_NE(red, nullptr);
  EXPECT_EQ(*red, 128.0);
}

// the compute keeps no state: Z follows the configuration of each step, whatever was
// invoked before (Z = 6, 0, 6, 2, 4 for spacings 0.99 or 1.01 along each axis), however
// often it is invoked on a step; fix ave/time on Z and Z^2 gives the mean and xi_Z of the
// samples (the recipe of its doc page and of examples/shear/in.shear)

TEST_P(Lattice, StatelessZAndXiFromFixAveTime)
{
  LammpsRun lmp;
  setup(lmp, 1.0);
  lmp.command("compute fl all contact/fluct");
  lmp.command("variable Z equal c_fl[1]");
  lmp.command("variable Z2 equal c_fl[1]*c_fl[1]");
  lmp.command("run 0");
  lmp.command("fix zt all ave/time 1 5 5 v_Z v_Z2");

  const double lo = 0.99, hi = 1.01;
  const double s[5][3] = {{lo, lo, lo}, {hi, hi, hi}, {lo, lo, lo}, {lo, hi, hi}, {lo, lo, hi}};
  const double zexp[5] = {6, 0, 6, 2, 4};
  auto compute = LAMMPS_NS::GSCompat::compute_by_id(lmp_of(lmp)->modify, "fl");
  ASSERT_NE(compute, nullptr);
  for (int k = 0; k < 5; k++) {
    scale(lmp, s[k][0], s[k][1], s[k][2]);
    lmp.command("run 1");    // no time integration: the step advances, atoms stay put
    EXPECT_EQ(fluct(lmp, "fl")[Z], zexp[k]) << "step " << k;
    compute->compute_vector();    // invoked again: the same values
    EXPECT_EQ(compute->vector[Z], zexp[k]);
  }
  // mean 18/5, sum of squared deviations 27.2 over the 5 samples of the fix
  auto fix = fix_of(lmp, "zt");
  ASSERT_NE(fix, nullptr);
  const double n = 5, zmean = fix->compute_vector(0), z2mean = fix->compute_vector(1);
  EXPECT_NEAR(zmean, 3.6, 1e-14);
  EXPECT_NEAR(std::sqrt((z2mean - zmean * zmean) * n / (n - 1)), std::sqrt(27.2 / 4.0), 1e-13);

  // a new configuration on the same step: Z follows it at once
  scale(lmp, hi, hi, hi);
  lmp.command("run 0");
  EXPECT_EQ(fluct(lmp, "fl")[Z], 0.0);
}

TEST_P(Lattice, EmptyGroupIsAnError)
{
  GS_SKIP_WITHOUT_EXCEPTIONS();
  LammpsRun lmp;
  setup(lmp, 1.0);
  lmp.command("group none empty");
  lmp.command("compute fl none contact/fluct");
  lmp.command("thermo_style custom step c_fl[1]");
  auto msg = lmp.error_of("run 0");
  EXPECT_NE(msg.find("Compute contact/fluct fl: group none has no atoms"), std::string::npos)
      << msg;
}

static const char *HERTZ_SH =
    "pair_style gran/hertz/history/stribeck 1.5e7 NULL 1.5e5 NULL 0.5 0 vc 2";
static const char *HERTZ = "pair_style gran/hertz/history 1.5e7 NULL 1.5e5 NULL 0.5 0";
static const char *HOOKE = "pair_style gran/hooke 1.5e7 NULL 1.5e5 1e7 0.5 1";
static const char *HOOKE_H = "pair_style gran/hooke/history 1.5e7 NULL 1.5e5 NULL 0.5 0";

INSTANTIATE_TEST_SUITE_P(Styles, Lattice,
                         ::testing::Values(LatticeCase{HERTZ_SH, "on"},
                                           LatticeCase{HERTZ_SH, "off"}, LatticeCase{HERTZ, "on"},
                                           LatticeCase{HOOKE, "off"}),
                         name_of);

// =======================================================================================
// compute stress/wall on a column: bottom wall grain W1 (d = 1) with a second bottom wall
// grain W1b pressed against it sideways, grains of d = 0.9, 1.0, 1.1, top wall grain W2
// (d = 1); overlaps 0.01 (W1-g1), 0.01, 0.015, 0.02 (g3-W2), 0.05 (W1-W1b).  No time
// integration.  With 2 ranks the box is cut at z = 5, between W1 and g1 (zb = 4.6) or
// between g3 and W2 (zb = 1.455), so that a wall contact crosses the cut.
// =======================================================================================

struct ColumnCase {
  const char *pair;
  const char *newton;
  double zb;    // z of W1
  bool hertz;
};

static std::string column_name(const ::testing::TestParamInfo<ColumnCase> &info)
{
  std::string s = info.param.pair;
  s = s.substr(11, s.find(' ', 11) - 11);
  for (auto &c : s)
    if (c == '/') c = '_';
  return s + "_newton_" + info.param.newton + (info.param.zb > 3 ? "_cut_bottom" : "_cut_top");
}

class Column : public ::testing::TestWithParam<ColumnCase> {
 protected:
  const double kn = 1.5e7, mu = 0.5, lx = 1.9, ly = 1.3;
  const double rb = 0.45, db = 0.01;      // g1 radius, W1-g1 overlap
  const double rt = 0.55, dtop = 0.02;    // g3 radius, g3-W2 overlap

  void setup(LammpsRun &lmp)
  {
    const auto p = GetParam();
    const double zb = p.zb;
    lmp.load_plugin();
    lmp.command(strf(R"(
      units cgs
      atom_style sphere
      atom_modify map array
      boundary p p f
      newton %s
      processors 1 1 *
      comm_modify vel yes
      region box block 0 %g 0 %g 0 10 units box
      create_box 1 box
      create_atoms 1 single 0.5 0.65 %.17g units box
      create_atoms 1 single 0.5 0.65 %.17g units box
      create_atoms 1 single 0.5 0.65 %.17g units box
      create_atoms 1 single 0.5 0.65 %.17g units box
      create_atoms 1 single 0.5 0.65 %.17g units box
      create_atoms 1 single 1.45 0.65 %.17g units box
      set atom 1 diameter 1.0
      set atom 2 diameter 0.9
      set atom 3 diameter 1.0
      set atom 4 diameter 1.1
      set atom 5 diameter 1.0
      set atom 6 diameter 1.0
      set atom * density 1.0
      group bottom id 1 6
      group top id 5
      group grains id 2:4
      neighbor 0.1 bin
      timestep 1e-4)",
                     p.newton, lx, ly, zb, zb + 0.94, zb + 1.88, zb + 2.915, zb + 3.945, zb));
    lmp.command(p.pair);
    lmp.command("pair_coeff * *");
  }
  // elastic normal force at overlap delta, radii ri, rj
  double fnormal(double delta, double ri, double rj) const
  {
    if (!GetParam().hertz) return kn * delta;
    return kn * delta * std::sqrt(delta * ri * rj / (ri + rj));
  }
  double area() const { return lx * ly; }
};

TEST_P(Column, NormalForcesGivePositivePressureOnBothWalls)
{
  LammpsRun lmp;
  setup(lmp);
  lmp.command("compute top top stress/wall");
  lmp.command("compute bot bottom stress/wall");
  lmp.command("compute topup top stress/wall side upper");
  lmp.command("compute toplow top stress/wall side lower");
  lmp.command("thermo_style custom step c_top[*] c_bot[*]");
  lmp.command("run 0");

  const double ftop = fnormal(dtop, rt, 0.5);
  const double fbot = fnormal(db, rb, 0.5);
  auto t = wall(lmp, "top");
  auto b = wall(lmp, "bot");

  // the packing pushes the top wall up and the bottom wall down
  EXPECT_NEAR(t[FZ] / ftop, 1.0, 1e-12);
  EXPECT_NEAR(b[FZ] / fbot, -1.0, 1e-12);
  EXPECT_NEAR(t[SZZ] / (ftop / area()), 1.0, 1e-12);
  EXPECT_NEAR(b[SZZ] / (fbot / area()), 1.0, 1e-12);
  // no tangential force; the W1-W1b pair (a wall-wall pair along x) is not counted
  for (auto &v : {t, b}) {
    EXPECT_NEAR(v[FX], 0.0, 1e-12 * fbot);
    EXPECT_NEAR(v[FY], 0.0, 1e-12 * fbot);
    EXPECT_NEAR(v[SXZ], 0.0, 1e-12 * fbot);
    EXPECT_NEAR(v[SYZ], 0.0, 1e-12 * fbot);
  }
  // the compute's list is a copy of the pair style's (single() finds the same I,J there)
  auto lmpp = lmp_of(lmp);
  auto compute = LAMMPS_NS::GSCompat::compute_by_id(lmpp->modify, "top");
  int ncopy = 0;
  for (int k = 0; k < lmpp->neighbor->nlist; k++) {
    auto nl = lmpp->neighbor->lists[k];
    if (nl->requestor == compute)
      ncopy += nl->copy && nl->listcopy == lmpp->force->pair->list;
  }
  EXPECT_EQ(ncopy, 1);

  // side auto found the top wall above the packing; side lower flips the stresses only
  EXPECT_EQ(wall(lmp, "topup"), t);
  auto tl = wall(lmp, "toplow");
  EXPECT_EQ(tl[SZZ], -t[SZZ]);
  EXPECT_EQ(tl[FZ], t[FZ]);
}

// walls dragged at +-U/2 along x with the grains at rest: the tangential spring (or, for
// gran/hooke, the damping) saturates at mu*F_N, against the motion of each wall

TEST_P(Column, FrictionGivesPositiveShearStressOnBothWalls)
{
  LammpsRun lmp;
  setup(lmp);
  lmp.command("velocity top set 1.0 0 0");
  lmp.command("velocity bottom set -1.0 0 0");
  lmp.command("compute top top stress/wall");
  lmp.command("compute bot bottom stress/wall");
  lmp.command("thermo_style custom step c_top[*] c_bot[*]");
  lmp.command("thermo 100");
  lmp.command("run 600");    // S grows by 1e-4 a step, saturates at mu*delta*kn/kt <= 0.035

  const double ftop = fnormal(dtop, rt, 0.5);
  const double fbot = fnormal(db, rb, 0.5);
  auto t = wall(lmp, "top");
  auto b = wall(lmp, "bot");
  EXPECT_NEAR(t[FX] / (mu * ftop), -1.0, 1e-9);    // the top wall is held back along -x
  EXPECT_NEAR(b[FX] / (mu * fbot), 1.0, 1e-9);     // the bottom wall along +x
  EXPECT_NEAR(t[SXZ] / (mu * ftop / area()), 1.0, 1e-9);
  EXPECT_NEAR(b[SXZ] / (mu * fbot / area()), 1.0, 1e-9);
  EXPECT_NEAR(t[SZZ] / (ftop / area()), 1.0, 1e-12);
  EXPECT_NEAR(b[SZZ] / (fbot / area()), 1.0, 1e-12);
  EXPECT_NEAR(t[FY], 0.0, 1e-12 * ftop);
  EXPECT_NEAR(b[FY], 0.0, 1e-12 * fbot);
}

// side auto is decided once per run, when it is set up (init()), not at each invocation:
// two spheres along z, the compute on the upper one; swapping the two between runs
// reverses the force on it, and the stress follows only at the next run

TEST(StressWall, SideAutoIsDecidedWhenTheRunIsSetUp)
{
  int np;
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  if (np > 1) GTEST_SKIP() << "moves atoms between runs without communication: 1 rank only";
  LammpsRun lmp;
  lmp.load_plugin();
  TwoSpheres spec;
  spec.axis = 'z';
  spec.boundary = "p p f";
  setup_two_spheres(lmp, spec);    // overlap 0.01 cm, atom 2 above atom 1
  lmp.command(HERTZ_SH);
  lmp.command("pair_coeff * *");
  lmp.command("compute w upper stress/wall");
  lmp.command("thermo_style custom step c_w[3]");
  lmp.command("run 0");
  const double fn = 1.5e7 * 0.01 * std::sqrt(0.01 * 0.25), area = 100.0;
  auto before = wall(lmp, "w");
  EXPECT_NEAR(before[FZ] / fn, 1.0, 1e-12);    // pushed up
  EXPECT_NEAR(before[SZZ] * area / fn, 1.0, 1e-12);

  lmp.command("set atom 1 z 5.495");
  lmp.command("set atom 2 z 4.505");
  auto compute = LAMMPS_NS::GSCompat::compute_by_id(lmp_of(lmp)->modify, "w");
  ASSERT_NE(compute, nullptr);
  compute->compute_vector();    // same run: n_z = +1 still, F_z reversed
  EXPECT_NEAR(compute->vector[FZ] / fn, -1.0, 1e-12);
  EXPECT_NEAR(compute->vector[SZZ] * area / fn, -1.0, 1e-12);

  lmp.command("run 0");    // a new run: the wall is now below, n_z = -1
  auto after = wall(lmp, "w");
  EXPECT_NEAR(after[FZ] / fn, -1.0, 1e-12);
  EXPECT_NEAR(after[SZZ] * area / fn, 1.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Styles, Column,
                         ::testing::Values(ColumnCase{HERTZ_SH, "on", 4.6, true},
                                           ColumnCase{HERTZ_SH, "off", 4.6, true},
                                           ColumnCase{HERTZ_SH, "on", 1.455, true},
                                           ColumnCase{HERTZ_SH, "off", 1.455, true},
                                           ColumnCase{HERTZ, "on", 4.6, true},
                                           ColumnCase{HOOKE_H, "off", 1.455, false},
                                           ColumnCase{HOOKE, "on", 4.6, false}),
                         column_name);

// =======================================================================================
// the sheared packing of examples/pair: against fix freeze, which sums the force on all
// wall atoms, and against stock compute contact/atom; at run 0 both see the same state
// =======================================================================================

class Packing : public ::testing::TestWithParam<const char *> {};

TEST_P(Packing, WallForcesAndContactsAgreeWithStockLammps)
{
  LammpsRun lmp;
  lmp.file(DECK,
           {{"model", "sh"},
            {"vc", "0.06"},
            {"newton", GetParam()},
            {"plugin", GS_PLUGIN},
            {"nrelax", "500"},
            {"nshear", "1000"}});
  lmp.command("compute top top stress/wall");
  lmp.command("compute bot bottom stress/wall");
  lmp.command("compute botlow bottom stress/wall side lower");
  lmp.command("compute fl grains contact/fluct");
  lmp.command("compute ca grains contact/atom");
  lmp.command("variable c2 atom c_ca*c_ca");
  lmp.command("variable rattler atom c_ca<2");
  lmp.command("compute red grains reduce ave c_ca v_c2 v_rattler");
  lmp.command("thermo_style custom step c_top[*] c_bot[*] c_botlow[*] c_fl[*] c_red[*] f_frz[*]");
  lmp.command("run 0");

  auto t = wall(lmp, "top");
  auto b = wall(lmp, "bot");
  auto frz = fix_of(lmp, "frz");
  ASSERT_NE(frz, nullptr);
  const double fscale = std::fabs(t[FZ]) + std::fabs(b[FZ]);
  for (int k = 0; k < 3; k++)
    EXPECT_NEAR(t[FX + k] + b[FX + k], frz->compute_vector(k), 1e-10 * fscale) << "component " << k;

  // compressed and sheared (top wall along +x): positive on both walls
  EXPECT_GT(t[SZZ], 0.0);
  EXPECT_GT(b[SZZ], 0.0);
  EXPECT_GT(t[SXZ], 0.0);
  EXPECT_GT(b[SXZ], 0.0);
  EXPECT_EQ(wall(lmp, "botlow"), b);

  auto fl = fluct(lmp, "fl");
  auto red = cvec(lmp, "red", 3);
#if LAMMPS_VERSION_NUMBER >= 20220623
  EXPECT_NEAR(fl[Z], red[0], 1e-12);
  EXPECT_NEAR(fl[SPREAD], std::sqrt(red[1] - red[0] * red[0]), 1e-12);
  EXPECT_NEAR(fl[RATTLERS], red[2], 1e-12);
#else
  // stock compute contact/atom of 29Sep2021 counts otherwise (measured on this packing:
  // mean 6.40 with newton on, 6.44 off, where contact/fluct and later LAMMPS give 6.725
  // for both): no comparison with it
#endif
  EXPECT_GT(fl[Z], 4.0);    // a dense packing
  EXPECT_GT(fl[SPREAD], 0.5);
}

INSTANTIATE_TEST_SUITE_P(Newton, Packing, ::testing::Values("on", "off"));

// =======================================================================================
// elastic energy of gran/hertz/history/stribeck
// =======================================================================================

// two spheres of d = 1 at overlap delta, sphere 1 spinning about z: after 3 shear updates
// the spring is stretched by S = 3*R*omega*dt (below the cap); E = normal + tangential part,
// E = (2/5)*Kn*sqrt(Reff)*delta^(5/2) + (1/2)*Kt*sqrt(delta*Reff)*S^2

class Energy : public ::testing::TestWithParam<const char *> {};

TEST_P(Energy, TwoSpheresAnalyticThroughEvdwlAndPeAtom)
{
  const double kn = 1.5e7, kt = 1.0e7, delta = 0.01, reff = 0.25, omega = 50.0, dt = 1e-4;
  LammpsRun lmp;
  lmp.load_plugin();
  TwoSpheres spec;    // overlap 0.01 cm along x
  spec.newton = GetParam();
  setup_two_spheres(lmp, spec);
  lmp.command(strf(R"(
    pair_style gran/hertz/history/stribeck %g %g 1.5e5 0.0 0.7 0 vc inf
    pair_coeff * *
    set atom 1 omega 0 0 %g
    timestep %g
    compute pea all pe/atom pair
    compute pesum all reduce sum c_pea
    thermo_style custom step evdwl c_pesum)",
                   kn, kt, omega, dt));
  lmp.command("run 3");
  const double ph = std::sqrt(delta * reff);
  const double s = 3 * 0.5 * omega * dt;
  const double e = 0.4 * kn * ph * delta * delta + 0.5 * kt * ph * s * s;
  ASSERT_GT(0.5 * kt * ph * s * s, 0.1 * e);        // both terms matter
  ASSERT_LT(kt * ph * s, 0.7 * kn * ph * delta);    // the spring is below the Coulomb cap
  EXPECT_NEAR(lmp.thermo("evdwl") / e, 1.0, 1e-9);
  auto pesum =
      (double *) lammps_extract_compute(lmp.handle, "pesum", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR);
  ASSERT_NE(pesum, nullptr);
  EXPECT_NEAR(*pesum / e, 1.0, 1e-9);
}

// head-on collision, no damping, no friction: kinetic + elastic energy is conserved up to
// the O(dt^2) error of velocity Verlet; max |E(t) - E(0)|/E(0) over approach, collision and
// separation, at dt and dt/4.  The bounds: velocity Verlet on a harmonic contact of
// frequency w makes the energy oscillate with a relative amplitude (w*dt)^2/4; a contact
// that lasts n_c steps is half a period, w*dt = pi/n_c.  Measured (1 rank): 1.76e-4 at
// dt = 4e-5 s (n_c = 93: bound 2.85e-4), 1.02e-5 at 1e-5 s (n_c = 372: bound 1.78e-5);
// ratio 17.3 (O(dt^2): 16; required > 8, a margin of 2 for the stiffening Hertz contact)

struct Drift {
  double max_rel;    // max |E(t) - E(0)|/E(0), -1 if the collision was not resolved
  int ncontact;      // thermo steps (every step) with the spheres in contact
};

static Drift max_energy_drift(double dt)
{
  const std::string log = scratch(strf("collision_%g.log", dt));
  {
    LammpsRun lmp(log);
    lmp.load_plugin();
    TwoSpheres spec;    // 0.001 cm apart, approaching at 2 cm/s
    spec.distance = 1.001;
    spec.density = 1.854;
    setup_two_spheres(lmp, spec);
    lmp.command(strf(R"(
      pair_style gran/hertz/history/stribeck 1.5e7 NULL 0.0 NULL 0.0 0 vc inf
      pair_coeff * *
      velocity all set 0 0 0
      set atom 1 vx 1.0
      set atom 2 vx -1.0
      fix integ all nve/sphere
      compute ke all ke
      thermo_style custom step c_ke evdwl
      thermo_modify format float %%20.15g
      thermo 1
      timestep %.17g
      run %d)",
                     dt, (int) std::lround(8e-3 / dt)));
  }
  double e0 = -1.0, drift = 0.0;
  int ncontact = 0;
  if (lmp_rank0()) {
    auto lines = thermo_lines(log);
    for (size_t k = 1; k < lines.size(); k++) {
      std::istringstream in(lines[k]);
      double step, ke, pe;
      if (!(in >> step >> ke >> pe)) continue;
      if (e0 < 0.0) e0 = ke + pe;
      drift = std::max(drift, std::fabs(ke + pe - e0) / e0);
      ncontact += (pe > 0.0);
    }
    if (ncontact < 50) drift = -1.0;    // the collision must be resolved
  }
  MPI_Bcast(&drift, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(&ncontact, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return {drift, ncontact};
}

TEST(EnergyConservation, ElasticCollisionDriftShrinksAsDtSquared)
{
  const auto coarse = max_energy_drift(4e-5);
  const auto fine = max_energy_drift(1e-5);
  ASSERT_GT(coarse.max_rel, 0.0);
  ASSERT_GT(fine.max_rel, 0.0);
  auto bound = [](const Drift &d) { return std::pow(M_PI / d.ncontact, 2) / 4.0; };
  if (lmp_rank0())
    std::printf("max |E(t)-E(0)|/E(0): %.4g at dt = 4e-5 s (%d steps in contact, bound %.3g), "
                "%.4g at dt = 1e-5 s (%d, %.3g), ratio %.3g\n",
                coarse.max_rel, coarse.ncontact, bound(coarse), fine.max_rel, fine.ncontact,
                bound(fine), coarse.max_rel / fine.max_rel);
  EXPECT_GT(coarse.max_rel / fine.max_rel, 8.0);
  EXPECT_LT(coarse.max_rel, bound(coarse));
  EXPECT_LT(fine.max_rel, bound(fine));
}

INSTANTIATE_TEST_SUITE_P(Newton, Energy, ::testing::Values("on", "off"));
