// gran/hertz/history/stribeck inside LAMMPS: analytic two-sphere contact, identity with stock
// gran/hertz/history at Vc = inf, restart round trip, single() vs compute(), version check
#include "lammps_fixture.h"

#include "force.h"
#include "lammps.h"
#include "library.h"
#include "pair.h"
#include "stribeck_friction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <mpi.h>

using namespace gstest;
using LAMMPS_NS::GranularStribeck::stribeck_mu;

static const std::string DECK = std::string(GS_EXAMPLES) + "/pair/in.stribeck-shear";
static const double INF = std::numeric_limits<double>::infinity();

static bool lmp_is_rank0()
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0;
}

// ---------------------------------------------------------------------------------------
// two spheres of diameter 1 cm at fixed overlap delta; sphere 1 spins about z at omega, so
// the contact point slides at v_T = R*omega along y; no time integration

struct Sliding {
  double vc, omega;
};

class SlidingContact : public ::testing::TestWithParam<Sliding> {
 protected:
  const double kn = 1.5e7, mu0 = 0.7, delta = 0.01, radius = 0.5, dt = 1e-4;
  const double reff = 0.25;    // R*R/(R+R)

  void setup(LammpsRun &lmp, double vc, double omega, const std::string &extra = "")
  {
    lmp.load_plugin();
    setup_two_spheres(lmp);    // diameter 1 cm, overlap delta = 0.01 cm along x
    char vcs[64];
    std::snprintf(vcs, sizeof(vcs), "%.17g", vc);
    lmp.command(strf("pair_style gran/hertz/history/stribeck %g %g 1.5e5 0.0 %g 0 vc %s %s",
                    kn, kn, mu0, std::isinf(vc) ? "inf" : vcs, extra.c_str()));
    lmp.command("pair_coeff * *");
    lmp.command(strf("set atom 1 omega 0 0 %.17g", omega));
    lmp.command(strf("timestep %g", dt));
    lmp.command("thermo_style custom step evdwl");
  }
  double normal_force() const { return kn * delta * std::sqrt(delta * reff); }
};

TEST_P(SlidingContact, SaturatedSpringIsMuOfSlidingSpeedTimesNormalForce)
{
  const auto p = GetParam();
  LammpsRun lmp;
  setup(lmp, p.vc, p.omega);
  lmp.command("run 2000");    // S grows by v_T*dt a step: saturates in < 300 steps
  auto f = lmp.gather3("f");
  const double vt = radius * p.omega;
  const double fn = normal_force();
  const double mu = stribeck_mu(mu0, p.vc, vt);
  EXPECT_NEAR(-f[0] / fn, 1.0, 1e-9);    // atom 1 is pushed to -x
  EXPECT_NEAR(f[2], 0.0, 1e-9 * fn);
  if (mu > 0.0)
    EXPECT_NEAR(std::fabs(f[1]) / (mu * fn), 1.0, 1e-9) << "v_T = " << vt;
  else
    EXPECT_EQ(f[1], 0.0);
  // Newton's third law on atom 2
  EXPECT_EQ(f[3], -f[0]);
  EXPECT_EQ(f[4], -f[1]);

  // single() (through compute pair/local) agrees with compute(): force, mu, energy
  lmp.command("compute pl all pair/local dist force eng p1 p2 p3 p4 p11");
  lmp.command("run 0");
  auto pl = (double **) lammps_extract_compute(lmp.handle, "pl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY);
  ASSERT_NE(pl, nullptr);
  const double r = pl[0][0];
  EXPECT_NEAR(r, 1.0 - delta, 1e-12);
  EXPECT_NEAR(pl[0][1] / fn, 1.0, 1e-12);    // pair/local force = fforce*r = F_N
  EXPECT_NEAR(pl[0][6], mu * fn, 1e-9 * fn);      // |F_T| of single()
  EXPECT_EQ(pl[0][7], mu);                        // effective mu
  // energy: Hertz normal + spring stretched to S = mu*F_N/(kt*sqrt(delta*Reff))
  const double ph = std::sqrt(delta * reff);
  const double s = mu * fn / (kn * ph);
  const double e = 0.4 * kn * ph * delta * delta + 0.5 * kn * ph * s * s;
  EXPECT_NEAR(pl[0][2] / e, 1.0, 1e-9);
  EXPECT_NEAR(lmp.thermo("evdwl") / e, 1.0, 1e-9);    // compute() tally, as single()

  // the pair virial is that of the one contact: W_ab = del_a * F1_b with del = x1 - x2 =
  // (-(1 - delta), 0, 0), so only W_xx (normal) and W_xy (friction, mu(v_T)*F_N) are not
  // zero; compute pressure divides by the volume (nktv2p = 1 in cgs)
  lmp.command("compute pv all pressure NULL pair");
  lmp.command("run 0");
  auto pv = (double *) lammps_extract_compute(lmp.handle, "pv", LMP_STYLE_GLOBAL,
                                              LMP_TYPE_VECTOR);
  ASSERT_NE(pv, nullptr);
  f = lmp.gather3("f");
  const double vol = 1000.0, delx = -(1.0 - delta);
  EXPECT_NEAR(pv[0] * vol / (delx * f[0]), 1.0, 1e-12);            // xx
  EXPECT_NEAR(pv[0] * vol / (-delx * fn), 1.0, 1e-9);
  EXPECT_EQ(pv[1], 0.0);                                             // yy
  EXPECT_EQ(pv[2], 0.0);                                             // zz
  EXPECT_NEAR(pv[3] * vol, delx * f[1], 1e-12 * fn);                // xy
  EXPECT_NEAR(std::fabs(pv[3] * vol), (1.0 - delta) * mu * fn, 1e-9 * fn);
  EXPECT_EQ(pv[4], 0.0);                                             // xz
  EXPECT_EQ(pv[5], 0.0);                                             // yz
}

INSTANTIATE_TEST_SUITE_P(Speeds, SlidingContact,
                         ::testing::Values(Sliding{1.0, 1.0},     // v_T = 0.5 < Vc: mu0
                                           Sliding{1.0, 2.0},     // v_T = Vc: mu0
                                           Sliding{1.0, 8.0},     // v_T = 4 > Vc: mu0/4
                                           Sliding{0.05, 3.0},    // v_T = 30 Vc
                                           Sliding{0.0, 2.0},     // Vc = 0: frictionless
                                           Sliding{INF, 8.0}));   // Vc = inf: Coulomb

TEST_F(SlidingContact, SpringGrowsElasticallyBeforeSaturation)
{
  LammpsRun lmp;
  setup(lmp, 1.0, 1.0);
  lmp.command("run 3");    // 3 shear updates (none during setup)
  auto f = lmp.gather3("f");
  const double ft = kn * std::sqrt(delta * reff) * 3 * (radius * 1.0) * dt;
  EXPECT_NEAR(std::fabs(f[1]) / ft, 1.0, 1e-9);
}

TEST_F(SlidingContact, ExtractAndSettings)
{
  LammpsRun lmp;
  setup(lmp, 0.06, 1.0, "limit_damping");
  auto pair = ((LAMMPS_NS::LAMMPS *) lmp.handle)->force->pair;
  int dim = -1;
  EXPECT_EQ(*(double *) pair->extract("vc", dim), 0.06);
  EXPECT_EQ(dim, 0);
  EXPECT_EQ(*(double *) pair->extract("mu0", dim), mu0);
  EXPECT_EQ(*(int *) pair->extract("limit_damping", dim), 1);
  EXPECT_EQ(pair->extract("nonsense", dim), nullptr);
  // a new pair_style command starts from the defaults: vc inf, no limit_damping
  lmp.command("pair_style gran/hertz/history/stribeck 1.5e7 NULL 1.5e5 NULL 0.5 0");
  pair = ((LAMMPS_NS::LAMMPS *) lmp.handle)->force->pair;
  EXPECT_TRUE(std::isinf(*(double *) pair->extract("vc", dim)));
  EXPECT_EQ(*(int *) pair->extract("limit_damping", dim), 0);
  lmp.command("pair_style gran/hertz/history/stribeck 1.5e7 NULL 1.5e5 NULL 0.5 0 "
              "limit_damping vc 0.3");
  pair = ((LAMMPS_NS::LAMMPS *) lmp.handle)->force->pair;
  EXPECT_EQ(*(double *) pair->extract("vc", dim), 0.3);
  EXPECT_EQ(*(int *) pair->extract("limit_damping", dim), 1);
}

// ---------------------------------------------------------------------------------------
// a dense packing compressed between walls of grains, then sheared (examples/pair)

struct RunResult : AtomState {
  std::vector<std::string> thermo;
  double virial[6];    // the pair style's global virial on the last step, summed over ranks
};

static RunResult run_packing(const std::string &tag, const std::string &model, const std::string &vc,
                             const std::string &newton = "on", int nshear = 3000)
{
  const std::string log = scratch("packing_" + tag + ".log");
  RunResult res;
  {
    LammpsRun lmp(log);
    lmp.file(DECK, {{"model", model}, {"vc", vc}, {"newton", newton}, {"plugin", GS_PLUGIN},
                    {"nshear", std::to_string(nshear)}});
    static_cast<AtomState &>(res) = gather_atoms(lmp);
    // the last step of a run is a thermo step: the pair style tallied its virial there
    auto pair = ((LAMMPS_NS::LAMMPS *) lmp.handle)->force->pair;
    MPI_Allreduce(pair->virial, res.virial, 6, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  }
  res.thermo = thermo_lines(log);
  return res;
}

static void expect_identical(const RunResult &a, const RunResult &b)
{
  expect_same_atoms(a, b);
  for (int k = 0; k < 6; k++) EXPECT_EQ(a.virial[k], b.virial[k]) << "virial component " << k;
}

static double max_force_difference(const RunResult &a, const RunResult &b)
{
  double d = 0.0;
  for (size_t i = 0; i < a.f.size(); i++) d = std::max(d, std::fabs(a.f[i] - b.f[i]));
  return d;
}

class Packing : public ::testing::TestWithParam<const char *> {};

TEST_P(Packing, InfiniteVcReproducesStockDigitForDigit)
{
  const std::string newton = GetParam();
  auto stock = run_packing("stock_" + newton, "ch", "inf", newton);
  auto sh_inf = run_packing("inf_" + newton, "sh", "inf", newton);
  auto sh_big = run_packing("1e30_" + newton, "sh", "1e30", newton);
  expect_identical(stock, sh_inf);
  expect_identical(stock, sh_big);
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) {
    ASSERT_GT(stock.thermo.size(), 20u);
    EXPECT_EQ(stock.thermo, sh_inf.thermo);
    EXPECT_EQ(stock.thermo, sh_big.thermo);
  }
  // the packing is dense and sheared: contacts carry friction
  double fmax = 0.0;
  for (double fi : stock.f) fmax = std::max(fmax, std::fabs(fi));
  EXPECT_GT(fmax, 100.0);
  // compressed along z and sheared in x: W_zz and W_xz carry the contact forces
  EXPECT_GT(std::fabs(stock.virial[2]), 0.0);
  EXPECT_GT(std::fabs(stock.virial[4]), 1e-3 * std::fabs(stock.virial[2]));
}

TEST_P(Packing, FiniteVcDiffersFromStock)
{
  const std::string newton = GetParam();
  auto stock = run_packing("stock_" + newton, "ch", "inf", newton);
  auto sh = run_packing("vc006_" + newton, "sh", "0.06", newton);
  double fmax = 0.0;
  for (double fi : stock.f) fmax = std::max(fmax, std::fabs(fi));
  EXPECT_GT(max_force_difference(stock, sh), 1e-3 * fmax);
  EXPECT_NE(stock.virial[4], sh.virial[4]);
}

INSTANTIATE_TEST_SUITE_P(Newton, Packing, ::testing::Values("on", "off"));

// ---------------------------------------------------------------------------------------
// restart files carry every setting, limit_damping included (stock gran/h* lose it); the
// trajectory round trip is tests/restart_roundtrip.sh (one process per run: the history fix
// ID depends on the number of pair styles created in the process)

TEST(Restart, CarriesAllSettings)
{
  {
    LammpsRun lmp;
    lmp.file(DECK, {{"model", "sh"}, {"vc", "0.06"}, {"plugin", GS_PLUGIN}, {"nshear", "10"},
                    {"nrelax", "10"}});
    lmp.command("pair_style gran/hertz/history/stribeck 1.5e7 3e6 1.5e5 2e4 0.8 1 vc 0.06 "
                "limit_damping");
    lmp.command("write_restart " + scratch("restart.settings"));
  }
  LammpsRun lmp;
  lmp.load_plugin();
  lmp.command("read_restart " + scratch("restart.settings"));
  auto pair = ((LAMMPS_NS::LAMMPS *) lmp.handle)->force->pair;
  int dim;
  EXPECT_EQ(*(double *) pair->extract("vc", dim), 0.06);
  EXPECT_EQ(*(double *) pair->extract("mu0", dim), 0.8);
  EXPECT_EQ(*(int *) pair->extract("limit_damping", dim), 1);
}

// ---------------------------------------------------------------------------------------

TEST(Plugin, RefusesAnotherLammpsVersion)
{
  GS_SKIP_WITHOUT_EXCEPTIONS();
  LammpsRun lmp;
  // LAMMPS 2026 keeps the styles of plugins loaded earlier in the process: compare
  const bool before = lammps_has_style(lmp.handle, "pair", "gran/hertz/history/stribeck");
  auto msg = lmp.error_of(std::string("plugin load ") + GS_WRONG_PLUGIN);
  EXPECT_NE(msg.find("compiled against the headers of LAMMPS 20000101"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find(std::to_string(lammps_version(lmp.handle))), std::string::npos) << msg;
  EXPECT_EQ(lammps_has_style(lmp.handle, "pair", "gran/hertz/history/stribeck"), before);
}

// plugin load of a file that is missing, not a shared library, or a shared library without
// lammpsplugin_init() only prints a line and goes on: load_plugin() must notice, and LAMMPS
// must have said why

static void expect_failed_load(const std::string &path, const std::string &said)
{
  const std::string log = scratch("failed_load.log");
  {
    LammpsRun lmp(log);
    // since 2026 the styles of a plugin loaded earlier in this process stay known: then
    // only LAMMPS' message can tell that this load failed
    if (lammps_has_style(lmp.handle, "pair", "gran/hertz/history/stribeck"))
      lmp.command("plugin load " + path);
    else
      EXPECT_THROW(lmp.load_plugin(path), LammpsError) << path;
  }
  std::ifstream in(log);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (lmp_is_rank0()) EXPECT_NE(text.find(said + path), std::string::npos) << text;
}

TEST(Plugin, LoadFailureIsDetected)
{
  LammpsRun lmp;
  EXPECT_THROW(lmp.load_plugin("/nonexistent/granularstribeckplugin.so"), LammpsError);
  // an existing text file: the dlopen() fails
  expect_failed_load(DECK, "Open of file ");
  // an existing shared library that is not a plugin: LAMMPS' own library
#if LAMMPS_VERSION_NUMBER >= 20220623
  expect_failed_load(GS_NOT_A_PLUGIN, "Plugin symbol lookup failure in file ");
#else
  // LAMMPS 29Sep2021 logs "string pointer is null" instead of its reason here: only the
  // failed load itself is checked
  expect_failed_load(GS_NOT_A_PLUGIN, "plugin load ");
#endif
}
