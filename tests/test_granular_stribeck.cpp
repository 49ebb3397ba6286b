// pair granular/stribeck: the cap mu0 min(1, vc / v_T) contact by contact for every
// supported tangential model, from single() (compute pair/local) and compute() (atom
// forces); vc = 0; vc = inf against stock pair granular; mixing of vc; restart; bad input.
//
// The scene: three spheres of diameter 1 on a line along z, 0.99 apart (overlap 0.01), cgs.
// Atom 1 is at rest, atom 2 moves at vA along x, atom 3 at vA + vB: contact 1-2 slides at
// vA, contact 2-3 at vB.  There is no time integration: the geometry and the velocities stay,
// only the tangential history grows (by dt v_T a step) until the spring passes the cap.  No
// damping, so |F_t| = the cap exactly once sliding, and the normal force is the Hertz force
// F_n = k a delta (a = sqrt(R_eff delta) = 0.05, delta = 0.01, k = 1e6: F_n = 500 dyn).
#include "lammps_fixture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <regex>

using namespace gstest;

static const double INF = std::numeric_limits<double>::infinity();
static constexpr double FN = 500.0;    // Hertz: 1e6 * sqrt(0.25 * 0.01) * 0.01

struct Tangential {
  const char *name;
  const char *coeffs;    // before mu: k xt
};

static void PrintTo(const Tangential &t, std::ostream *os)
{
  *os << t.name;
}

static const Tangential tangentials[] = {
    {"linear_history", "1e5 0"},   {"mindlin", "1e6 0"},         {"mindlin/force", "1e6 0"},
    {"mindlin_rescale", "1e6 0"}, {"mindlin_rescale/force", "1e6 0"},
};

static std::string vc_arg(double vc)
{
  if (std::isinf(vc)) return " vc inf";
  return strf(" vc %.17g", vc);
}

// pair_coeff I J for tangential model t, friction mu, vc (NAN: no vc keyword)
static std::string coeff(const char *ij, const Tangential &t, double mu, double vc)
{
  return strf("pair_coeff %s hertz 1e6 0 tangential %s %s %.17g%s", ij, t.name, t.coeffs, mu,
              std::isnan(vc) ? "" : vc_arg(vc).c_str());
}

static void setup_chain(LammpsRun &lmp, double vA, double vB, int type3 = 1)
{
  lmp.command(strf(R"(
    units cgs
    atom_style sphere
    atom_modify map array
    boundary p p p
    comm_modify vel yes
    region box block 0 10 0 10 0 10
    create_box 2 box
    create_atoms 1 single 5 5 4.01
    create_atoms 1 single 5 5 5.0
    create_atoms %d single 5 5 5.99
    set atom * diameter 1.0
    set atom * density 1.0
    velocity all set 0 0 0
    set atom 2 vx %.17g
    set atom 3 vx %.17g
    timestep 1e-3)",
                   type3, vA, vA + vB));
}

static void load(LammpsRun &lmp)
{
  lmp.load_plugin();
  if (!lammps_has_style(lmp.handle, "pair", "granular/stribeck"))
    throw LammpsError("the plugin did not register pair style granular/stribeck");
}

// the tangential force of both contacts, from single() (compute pair/local p4 = |F_t|) and
// from compute() (the x forces on atoms 1 and 3, each in one contact only); and F_n
struct Caps {
  double f1x, f3x;              // F_t of contact 1-2 on atom 1, of 2-3 on atom 3
  double fn1;                   // normal force on atom 1 (along -z)
  double single_min, single_max;    // |F_t| of the two contacts by single()
};

static Caps measure(LammpsRun &lmp, int steps = 1000)
{
  lmp.command("compute pl all pair/local p4\n"
              "compute tmin all reduce min c_pl inputs local\n"
              "compute tmax all reduce max c_pl inputs local\n"
              "thermo_style custom step c_tmin c_tmax\n"
              "run " +
              std::to_string(steps));
  Caps c{};
  c.single_min = *(double *) lammps_extract_compute(lmp.handle, "tmin", LMP_STYLE_GLOBAL,
                                                    LMP_TYPE_SCALAR);
  c.single_max = *(double *) lammps_extract_compute(lmp.handle, "tmax", LMP_STYLE_GLOBAL,
                                                    LMP_TYPE_SCALAR);
  auto f = lmp.gather3("f");
  c.f1x = f[0];
  c.f3x = f[6];
  c.fn1 = -f[2];
  return c;
}

// |F_t| of the two contacts, expected
static void expect_caps(const Caps &c, double cap12, double cap23, const std::string &what)
{
  const double tol = 1e-12 * FN;
  EXPECT_NEAR(c.fn1, FN, 1e-9 * FN) << what << ": the normal force is not Hertz's";
  EXPECT_NEAR(c.f1x, cap12, tol) << what << ": contact 1-2 (compute)";
  EXPECT_NEAR(c.f3x, -cap23, tol) << what << ": contact 2-3 (compute)";
  EXPECT_NEAR(c.single_min, std::min(cap12, cap23), tol) << what << ": single()";
  EXPECT_NEAR(c.single_max, std::max(cap12, cap23), tol) << what << ": single()";
}

static double cap(double mu0, double vc, double vt)
{
  return mu0 * std::min(1.0, vc / vt) * FN;
}

/* ---------------------------------------------------------------------- */

class Cap : public ::testing::TestWithParam<Tangential> {};

TEST_P(Cap, ContactByContact)
{
  const auto &t = GetParam();
  const double mu0 = 0.5, vA = 0.5, vB = 4.0;
  struct Case {
    double vc;
    const char *what;
  };
  for (Case k : {Case{1.0, "vc 1: 1-2 below vc, 2-3 above"}, Case{0.5, "vc = vA: 1-2 at vc"},
                 Case{0.1, "vc 0.1: both above"}, Case{0.0, "vc 0: frictionless"},
                 Case{INF, "vc inf: Coulomb"}}) {
    LammpsRun lmp;
    setup_chain(lmp, vA, vB);
    load(lmp);
    lmp.command("pair_style granular/stribeck\n" + coeff("* *", t, mu0, k.vc));
    auto c = measure(lmp);
    expect_caps(c, cap(mu0, k.vc, vA), cap(mu0, k.vc, vB), std::string(t.name) + ", " + k.what);
    if (k.vc == 0.0) {
      EXPECT_EQ(c.f1x, 0.0);
      EXPECT_EQ(c.f3x, 0.0);
    }
  }
}

// vc inf, no vc keyword (both: stock's tangential model) and vc 1e30 (the capped model,
// mu = mu0 on every contact): stock pair granular's forces and torques, to the last bit
TEST_P(Cap, StockAtInf)
{
  const auto &t = GetParam();
  AtomState ref;
  for (const char *variant : {"stock", "absent", "inf", "1e30"}) {
    LammpsRun lmp;
    setup_chain(lmp, 0.5, 4.0);
    load(lmp);
    const bool stock = std::string(variant) == "stock";
    lmp.command(std::string("pair_style ") + (stock ? "granular" : "granular/stribeck") + "\n" +
                coeff("* *", t, 0.5,
                      std::string(variant) == "inf"    ? INF
                          : std::string(variant) == "1e30" ? 1e30
                                                           : NAN) +
                "\nrun 1000");
    auto s = gather_atoms(lmp);
    if (stock) {
      ref = s;
      EXPECT_NE(ref.f[0], 0.0);
    } else {
      SCOPED_TRACE(std::string(t.name) + " " + variant);
      expect_same_atoms(ref, s);
    }
  }
}

static std::string param_name(const ::testing::TestParamInfo<Tangential> &info)
{
  return std::regex_replace(info.param.name, std::regex("/"), "_");
}

INSTANTIATE_TEST_SUITE_P(GranularStribeck, Cap, ::testing::ValuesIn(tangentials), param_name);

/* ----------------------------------------------------------------------
   mixing: atom 3 of type 2, contact 2-3 a 1-2 type pair; vc mixed as sqrt(vc1 vc2)
   (0 if either is 0), mu as pair granular mixes it (sqrt(mu1 mu2)); pair_coeff 1 2 wins
------------------------------------------------------------------------- */

TEST(GranularStribeckMix, GeometricMean)
{
  const Tangential &t = tangentials[1];    // mindlin
  const double mu1 = 0.5, mu2 = 0.2, vA = 0.5, vB = 4.0, mu12 = std::sqrt(mu1 * mu2);
  struct Case {
    double vc1, vc2, vc12;    // vc12 < 0: mixed
    double expect12;          // vc of the 1-2 type pair
  };
  for (Case k : {Case{1.0, 4.0, -1, 2.0}, Case{1.0, 0.0, -1, 0.0}, Case{0.0, INF, -1, 0.0},
                 Case{1.0, INF, -1, INF}, Case{INF, INF, -1, INF}, Case{1.0, 4.0, 3.0, 3.0}}) {
    LammpsRun lmp;
    setup_chain(lmp, vA, vB, 2);
    load(lmp);
    std::string cmds = "pair_style granular/stribeck\n" + coeff("1 1", t, mu1, k.vc1) + "\n" +
        coeff("2 2", t, mu2, k.vc2);
    if (k.vc12 >= 0) cmds += "\n" + coeff("1 2", t, mu12, k.vc12);
    lmp.command(cmds);
    auto c = measure(lmp);
    expect_caps(c, cap(mu1, k.vc1, vA), cap(mu12, k.expect12, vB),
                strf("vc1 %g vc2 %g vc12 %g", k.vc1, k.vc2, k.vc12));
  }
}

/* ----------------------------------------------------------------------
   restart: the vc of each model (set and mixed) comes back from the restart file; the run
   continues after read_restart (the spring grows again and is capped by the stored vc)
------------------------------------------------------------------------- */

TEST(GranularStribeckRestart, VcStored)
{
  const Tangential &t = tangentials[3];    // mindlin_rescale: 4 history values
  const double mu1 = 0.5, mu2 = 0.2, vA = 0.5, vB = 4.0, mu12 = std::sqrt(mu1 * mu2);
  const std::string file = scratch("vc.restart");
  int me = 0;
  for (int explicit12 : {0, 1}) {
    const double vc12 = explicit12 ? 0.5 : 2.0;
    {
      LammpsRun lmp;
      setup_chain(lmp, vA, vB, 2);
      load(lmp);
      std::string cmds = "pair_style granular/stribeck\n" + coeff("1 1", t, mu1, 1.0) + "\n" +
          coeff("2 2", t, mu2, 4.0);
      if (explicit12) cmds += "\n" + coeff("1 2", t, mu12, vc12);
      lmp.command(cmds);
      auto c = measure(lmp);
      expect_caps(c, cap(mu1, 1.0, vA), cap(mu12, vc12, vB), "before the restart");
      lmp.command("write_restart " + file);
    }
    LammpsRun lmp;
    me = lmp.me();
    load(lmp);
    lmp.command("read_restart " + file);
    auto c = measure(lmp, 200);
    expect_caps(c, cap(mu1, 1.0, vA), cap(mu12, vc12, vB),
                explicit12 ? "after the restart, pair_coeff 1 2" : "after the restart, mixed");
    // the restarted run slides: the cap with vc inf would be larger
    EXPECT_LT(cap(mu12, vc12, vB), cap(mu12, INF, vB));
  }
  if (me == 0) std::remove(file.c_str());
}

/* ----------------------------------------------------------------------
   a tangential model without a cap (linear_nohistory) and no vc keyword: stock
------------------------------------------------------------------------- */

TEST(GranularStribeckUncapped, NoVcIsStock)
{
  AtomState ref;
  for (const char *style : {"granular", "granular/stribeck"}) {
    LammpsRun lmp;
    setup_chain(lmp, 0.5, 4.0);
    load(lmp);
    lmp.command(strf("pair_style %s\n"
                     "pair_coeff * * hertz 1e6 50 tangential linear_nohistory 1.0 0.5\nrun 10",
                     style));
    auto s = gather_atoms(lmp);
    if (std::string(style) == "granular")
      ref = s;
    else
      expect_same_atoms(ref, s);
  }
}

/* ----------------------------------------------------------------------
   bad input: an ERROR in LAMMPS' wording, from every rank (error->all)
------------------------------------------------------------------------- */

struct BadCoeff {
  const char *name;
  const char *args;     // after pair_coeff * *
  const char *regex;    // the message must contain it
};

static void PrintTo(const BadCoeff &c, std::ostream *os)
{
  *os << c.args;
}

class GranularStribeckErrors : public ::testing::TestWithParam<BadCoeff> {};

TEST_P(GranularStribeckErrors, StopWithTheMessage)
{
  GS_SKIP_WITHOUT_EXCEPTIONS();
  const auto &c = GetParam();
  LammpsRun lmp;
  setup_chain(lmp, 0.5, 4.0);
  load(lmp);
  int type = 0;
  auto msg =
      lmp.error_of(std::string("pair_style granular/stribeck\npair_coeff * * ") + c.args + "\nrun 0",
                   &type);
  ASSERT_FALSE(msg.empty()) << "no error";
  EXPECT_EQ(msg.rfind("ERROR: ", 0), 0u) << msg;
  EXPECT_EQ(type, 1) << "not an error->all(): " << msg;
  EXPECT_TRUE(std::regex_search(msg, std::regex(c.regex)))
      << "expected /" << c.regex << "/, got: " << msg;
}

#define MINDLIN "hertz 1e6 0 tangential mindlin 1e6 0 0.5"
static const BadCoeff bad_coeffs[] = {
    {"vc_no_value", MINDLIN " vc",
     "Illegal pair_coeff granular/stribeck vc command: missing argument"},
    {"vc_negative", MINDLIN " vc -0.1",
     "Illegal pair_coeff granular/stribeck vc -0.1: must be >= 0 or inf"},
    {"vc_nan", MINDLIN " vc nan", "Expected floating point parameter instead of 'nan'"},
    {"vc_word", MINDLIN " vc fast", "Expected floating point parameter instead of 'fast'"},
    {"vc_minus_inf", MINDLIN " vc -inf", "floating point.*'-inf'|vc -inf: must be >= 0"},
    {"linear_nohistory", "hertz 1e6 0 tangential linear_nohistory 0 0.5 vc 1",
     "Illegal pair_coeff granular/stribeck vc: tangential model linear_nohistory has no "
     "speed-dependent cap \\(supported: linear_history, mindlin, mindlin/force, "
     "mindlin_rescale, mindlin_rescale/force\\)"},
    {"mindlin_classic", "hertz 1e6 0 tangential mindlin_classic 1e6 0 0.5 vc 1",
     "tangential model mindlin_classic has no speed-dependent cap"},
    {"linear_history_classic", "hooke 1e6 0 tangential linear_history_classic 1e6 0 0.5 vc 1",
     "tangential model linear_history_classic has no speed-dependent cap"},
    {"vc_before_normal", "vc 1 " MINDLIN, "Illegal model type vc"},
    {"stock_error_passes", MINDLIN " vc 1 rolling", "Must specify granular sub model name"},
};

INSTANTIATE_TEST_SUITE_P(Bad, GranularStribeckErrors, ::testing::ValuesIn(bad_coeffs),
                         [](const ::testing::TestParamInfo<BadCoeff> &info) {
                           return std::string(info.param.name);
                         });
