// gran/hertz/history/stribeck/opt: digit for digit the exact path (and so stock
// gran/hertz/history at Vc = inf) in a dense sheared packing, for every compile-time
// variant it has (newton on/off, energy/virial tallied or not, gamma_t = 0 or not,
// Vc = inf or finite, fix freeze or not); selected by "suffix opt" and "-sf opt"; restart
// files and compute pair name it as LAMMPS names suffixed styles.  With
// GRANULAR_STRIBECK_LANES set (tests/lanes.sh), the opt runs must use that width.
#include "lammps_fixture.h"

#include "force.h"
#include "lammps.h"
#define LAMMPS_LIB_MPI
#include "library.h"
#include "pair.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <mpi.h>

using namespace gstest;

static const std::string DECK = std::string(GS_EXAMPLES) + "/pair/in.stribeck-shear";
static const std::string OPT = "gran/hertz/history/stribeck/opt";

static std::string pair_style_of(LammpsRun &lmp)
{
  return ((LAMMPS_NS::LAMMPS *) lmp.handle)->force->pair_style;
}

// the width of the opt kernel that ran: GRANULAR_STRIBECK_LANES where it is set, else one
// of 1, 2, 4, 8 (4 or 8 on a CPU with AVX2)
static void expect_forced_lanes(LammpsRun &lmp)
{
  int dim;
  auto lanes = (int *) ((LAMMPS_NS::LAMMPS *) lmp.handle)->force->pair->extract("lanes", dim);
  ASSERT_NE(lanes, nullptr);
  const char *env = getenv("GRANULAR_STRIBECK_LANES");
  if (env && *env) {
    EXPECT_EQ(*lanes, atoi(env));
  } else {
    EXPECT_TRUE(*lanes == 1 || *lanes == 2 || *lanes == 4 || *lanes == 8) << *lanes;
#if defined(__x86_64__) && defined(__GNUC__)
    if (__builtin_cpu_supports("avx2")) EXPECT_GE(*lanes, 4);
    if (__builtin_cpu_supports("avx512f")) EXPECT_EQ(*lanes, 8);
#endif
  }
}

struct RunResult : AtomState {
  std::string style;
  std::vector<std::string> thermo;
  double pe = 0.0, press = 0.0, pxz = 0.0, pzz = 0.0;
};

// the example packing compressed and sheared (nshear steps), then `extra` commands, with
// or without "suffix opt"; then a run 0 with pe and the pressure (virial) in thermo
static RunResult run_packing(const std::string &tag, bool opt,
                             const std::map<std::string, std::string> &vars,
                             const std::string &extra = "")
{
  const std::string log = scratch("opt_" + tag + (opt ? "_opt" : "_exact") + ".log");
  RunResult res;
  {
    LammpsRun lmp(log);
    if (opt) lmp.command("suffix opt");
    std::map<std::string, std::string> all = {{"model", "sh"}, {"plugin", GS_PLUGIN},
                                              {"nshear", "2000"}};
    for (const auto &kv : vars) all[kv.first] = kv.second;
    lmp.file(DECK, all);
    if (!extra.empty()) lmp.command(extra);
    res.style = pair_style_of(lmp);
    static_cast<AtomState &>(res) = gather_atoms(lmp);
    lmp.command("thermo_style custom step pe press pxz pzz");
    lmp.command("run 0");
    res.pe = lmp.thermo("pe");
    res.press = lmp.thermo("press");
    res.pxz = lmp.thermo("pxz");
    res.pzz = lmp.thermo("pzz");
    if (opt) expect_forced_lanes(lmp);
  }
  res.thermo = thermo_lines(log);
  return res;
}

static void expect_identical(const RunResult &a, const RunResult &b)
{
  expect_same_atoms(a, b);
  EXPECT_EQ(a.pe, b.pe);
  EXPECT_EQ(a.press, b.press);
  EXPECT_EQ(a.pxz, b.pxz);
  EXPECT_EQ(a.pzz, b.pzz);
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) {
    ASSERT_GT(a.thermo.size(), 20u);
    EXPECT_EQ(a.thermo, b.thermo);
  }
}

static double max_abs(const std::vector<double> &a)
{
  double m = 0.0;
  for (double x : a) m = std::max(m, std::fabs(x));
  return m;
}

// ---------------------------------------------------------------------------------------

struct Case {
  const char *name, *vc, *newton, *eall;
};

class OptPacking : public ::testing::TestWithParam<Case> {};

TEST_P(OptPacking, ReproducesTheExactPathDigitForDigit)
{
  const Case c = GetParam();
  const std::map<std::string, std::string> vars = {
      {"vc", c.vc}, {"newton", c.newton}, {"eall", c.eall}};
  auto exact = run_packing(c.name, false, vars);
  auto opt = run_packing(c.name, true, vars);
  EXPECT_EQ(exact.style, "gran/hertz/history/stribeck");
  EXPECT_EQ(opt.style, OPT);
  expect_identical(exact, opt);
  EXPECT_GT(max_abs(exact.f), 100.0);    // dense and sheared: the contacts carry force
  EXPECT_GT(exact.pe, 0.0);              // the elastic energy is tallied
}

INSTANTIATE_TEST_SUITE_P(
    Variants, OptPacking,
    ::testing::Values(Case{"inf_on", "inf", "on", "no"}, Case{"inf_off", "inf", "off", "no"},
                      Case{"006_on", "0.06", "on", "no"}, Case{"006_off", "0.06", "off", "no"},
                      Case{"inf_on_eall", "inf", "on", "yes"},
                      Case{"006_off_eall", "0.06", "off", "yes"}),
    [](const ::testing::TestParamInfo<Case> &info) { return std::string(info.param.name); });

// gamma_t > 0 (dampflag 1) and limit_damping, then without fix freeze (the walls free):
// 300 more steps each, the same pair, its history kept

TEST(OptVariants, TangentialDampingLimitDampingNoFreeze)
{
  const std::string more =
      "pair_style gran/hertz/history/stribeck 1.5e7 1.5e7 1.5e5 5e4 1.0 1 vc 0.06 "
      "limit_damping\n"
      "run 300\n"
      "unfix frz\n"
      "run 300\n";
  auto exact = run_packing("variants", false, {{"vc", "0.06"}, {"nshear", "1000"}}, more);
  auto opt = run_packing("variants", true, {{"vc", "0.06"}, {"nshear", "1000"}}, more);
  EXPECT_EQ(opt.style, OPT);
  expect_identical(exact, opt);
}

// ---------------------------------------------------------------------------------------

TEST(OptSelection, CommandLineSuffixPicksIt)
{
  std::vector<const char *> args = {"lmp", "-nocite", "-screen", "none", "-log", "none",
                                    "-sf", "opt"};
  void *h = lammps_open((int) args.size(), (char **) args.data(), MPI_COMM_WORLD, nullptr);
  ASSERT_NE(h, nullptr);
  lammps_commands_string(h, (std::string("variable model index sh\nvariable vc index 0.06\n"
                                         "variable nshear index 10\nvariable nrelax index 10\n"
                                         "variable plugin index ") +
                             GS_PLUGIN + "\ninclude " + DECK)
                                .c_str());
  EXPECT_FALSE(lammps_has_error(h));
  EXPECT_EQ(std::string(((LAMMPS_NS::LAMMPS *) h)->force->pair_style), OPT);
  lammps_close(h);
}

TEST(OptSelection, ExplicitStyleAndComputePair)
{
  // energy of the same state through compute pair of the exact and of the opt style
  double e[2];
  for (int opt = 0; opt < 2; opt++) {
    LammpsRun lmp;
    lmp.file(DECK, {{"model", "sh"}, {"vc", "0.06"}, {"plugin", GS_PLUGIN}, {"nshear", "200"}});
    const std::string style = opt ? OPT : "gran/hertz/history/stribeck";
    if (opt) {
      // a new pair style starts without history: compare both after the same fresh start
      lmp.command("pair_style " + style + " 1.5e7 1.5e7 1.5e5 0.0 1.0 0 vc 0.06");
    } else {
      lmp.command("pair_style gran/hertz/history 1.5e7 1.5e7 1.5e5 0.0 1.0 0");
      lmp.command("pair_style " + style + " 1.5e7 1.5e7 1.5e5 0.0 1.0 0 vc 0.06");
    }
    lmp.command("pair_coeff * *");
    lmp.command("compute ep all pair " + style);
    lmp.command("thermo_style custom step c_ep pe");
    lmp.command("run 100");
    EXPECT_EQ(pair_style_of(lmp), style);
    e[opt] = *(double *) lammps_extract_compute(lmp.handle, "ep", LMP_STYLE_GLOBAL,
                                                 LMP_TYPE_SCALAR);
    EXPECT_EQ(e[opt], lmp.thermo("pe"));
  }
  EXPECT_GT(e[0], 0.0);
  EXPECT_EQ(e[0], e[1]);
}

// as for every suffixed style, a restart file written with "suffix opt" names the plain
// style (portable to a LAMMPS without the variant) and read_restart picks the variant again
// when the suffix is on; a restart of an explicit .../opt style names .../opt

static void write_opt_restart(const std::string &file, bool suffix)
{
  LammpsRun lmp;
  if (suffix) lmp.command("suffix opt");
  lmp.file(DECK, {{"model", "sh"}, {"vc", "0.06"}, {"plugin", GS_PLUGIN}, {"nshear", "10"},
                  {"nrelax", "10"}});
  lmp.command(std::string("pair_style gran/hertz/history/stribeck") + (suffix ? "" : "/opt") +
              " 1.5e7 3e6 1.5e5 2e4 0.8 1 vc 0.06 limit_damping");
  lmp.command("pair_coeff * *");
  ASSERT_EQ(pair_style_of(lmp), OPT);
  lmp.command("write_restart " + file);
}

static std::string read_restart_style(const std::string &file, bool suffix)
{
  LammpsRun lmp;
  lmp.load_plugin();
  if (suffix) lmp.command("suffix opt");
  lmp.command("read_restart " + file);
  auto pair = ((LAMMPS_NS::LAMMPS *) lmp.handle)->force->pair;
  int dim;
  EXPECT_EQ(*(double *) pair->extract("vc", dim), 0.06);
  EXPECT_EQ(*(double *) pair->extract("mu0", dim), 0.8);
  EXPECT_EQ(*(int *) pair->extract("limit_damping", dim), 1);
  return pair_style_of(lmp);
}

TEST(OptRestart, KeepsSettingsAndNamesTheStyleAsLammpsDoes)
{
#if LAMMPS_VERSION_NUMBER < 20220623
  // open: in 29Sep2021 the write_restart below segfaults inside LAMMPS'
  // FixNeighHistory::pre_exchange_newton (also with this test alone; the same commands
  // through lmp pass); not investigated yet
  GTEST_SKIP() << "write_restart after redefining the opt style segfaults in LAMMPS "
               << LAMMPS_VERSION_NUMBER << " (open, doc/reliability.md)";
#endif
  const std::string suffixed = scratch("opt_suffix.restart"), named = scratch("opt_named.restart");
  write_opt_restart(suffixed, true);
  write_opt_restart(named, false);
  EXPECT_EQ(read_restart_style(suffixed, false), "gran/hertz/history/stribeck");
  EXPECT_EQ(read_restart_style(suffixed, true), OPT);
  EXPECT_EQ(read_restart_style(named, false), OPT);
}
