// fix wall/gran/stribeck and wall/gran/region/stribeck: the cap mu0 min(1, vc / v_T) wall
// contact by wall contact for every capped wall model, from the atom forces and from the
// fix's contacts output; vc = 0; the wall's own motion in v_T; vc inf against stock's fixes;
// bad input.
//
// The scene: two spheres of diameter 1 resting on the plane z = 0 (a flat zplane wall or a
// plane region), centres at z = 0.49 (overlap 0.01), far apart.  There is no time
// integration: the geometry and the velocities stay, only the tangential history grows (by
// dt v_T a step) until the spring passes the cap.  No tangential damping and no normal
// velocity, so |F_t| = the cap exactly once sliding.  Sphere 1 slides at vA along x, sphere 2
// at vB.
#include "lammps_fixture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <regex>

using namespace gstest;

static const double INF = std::numeric_limits<double>::infinity();
static constexpr double DELTA = 0.01, REFF = 0.5;

struct WallModel {
  const char *name;
  const char *args;    // the wall model (before vc)
  double fn;           // its normal force at overlap DELTA
  bool steady;         // |F_t| stays at the cap while sliding (not the classic models)
};

static void PrintTo(const WallModel &m, std::ostream *os)
{
  *os << m.name;
}

// k 1e5 everywhere; gamman 50 with dampflag 0 (no tangential damping, no normal velocity)
static const double HERTZ_FN = 1e5 * std::sqrt(REFF * DELTA) * DELTA;
static const WallModel models[] = {
    {"hooke_history", "hooke/history 1e5 NULL 50 NULL 0.5 0", 1e5 * DELTA, false},
    {"hertz_history", "hertz/history 1e5 NULL 50 NULL 0.5 0", HERTZ_FN, false},
    {"linear_history", "granular hertz 1e5 0 tangential linear_history 1e5 0 0.5", HERTZ_FN, true},
    {"mindlin", "granular hertz 1e5 0 tangential mindlin 1e5 0 0.5", HERTZ_FN, true},
    {"mindlin_force", "granular hertz 1e5 0 tangential mindlin/force 1e5 0 0.5", HERTZ_FN, true},
    {"mindlin_rescale", "granular hertz 1e5 0 tangential mindlin_rescale 1e5 0 0.5", HERTZ_FN,
     true},
    {"mindlin_rescale_force", "granular hertz 1e5 0 tangential mindlin_rescale/force 1e5 0 0.5",
     HERTZ_FN, true},
};
static constexpr double MU0 = 0.5;

enum Wall { FLAT, REGION };

static std::string vc_arg(double vc)
{
  if (std::isnan(vc)) return "";
  if (std::isinf(vc)) return " vc inf";
  return strf(" vc %.17g", vc);
}

// the wall fix: style wall/gran[/region][/stribeck], the model, vc (NAN: none), `extra`
// after the wall style
static std::string wall_fix(Wall wall, bool stribeck, const WallModel &m, double vc,
                            const std::string &extra = "")
{
  std::string style = wall == FLAT ? "wall/gran" : "wall/gran/region";
  if (stribeck) style += "/stribeck";
  return strf("fix w all %s %s%s %s%s contacts", style.c_str(), m.args, vc_arg(vc).c_str(),
              wall == FLAT ? "zplane 0 NULL" : "region floor", extra.c_str());
}

static void setup_scene(LammpsRun &lmp, double v1, double v2)
{
  lmp.command(strf(R"(
    units lj
    atom_style sphere
    atom_modify map array
    boundary p p f
    region box block 0 10 0 10 0 10
    create_box 1 box
    create_atoms 1 single 2 5 0.49
    create_atoms 1 single 7 5 0.49
    set atom * diameter 1.0
    set atom * density 1.0
    velocity all set 0 0 0
    set atom 1 vx %.17g
    set atom 2 vx %.17g
    region floor plane 5 5 0 0 0 1 side in
    timestep 1e-3)",
                   v1, v2));
}

static void load(LammpsRun &lmp)
{
  lmp.load_plugin();
  for (const char *style : {"wall/gran/stribeck", "wall/gran/region/stribeck"})
    if (!lammps_has_style(lmp.handle, "fix", style))
      throw LammpsError(std::string("the plugin did not register fix style ") + style);
}

// the wall forces on both spheres: from the atoms and from the fix's contacts output, at
// the end of the run and the largest |F_t| of the run
struct WallForces {
  double ft1, ft2;                      // x forces on sphere 1, 2 (the tangential force)
  double fn1, fn2;                      // z forces (the normal force)
  double contacts_min, contacts_max;    // column 2 (x force) of the contacts output
  double ncontact;                      // sum of column 1 (1 for a contact)
  double max1, max2;                    // largest |F_t| of the run, from the atoms
  double cmax1, cmax2;                  // the same from the contacts output
};

static WallForces measure(LammpsRun &lmp, int steps = 1000)
{
  lmp.command("group s1 id 1\n"
              "group s2 id 2\n"
              "variable a1 equal abs(fx[1])\n"
              "variable a2 equal abs(fx[2])\n"
              "variable ac atom abs(f_w[2])\n"
              "compute c1 s1 reduce max v_ac\n"
              "compute c2 s2 reduce max v_ac\n"
              "fix history all vector 1 v_a1 v_a2 c_c1 c_c2\n"
              "variable max1 equal max(f_history[1])\n"
              "variable max2 equal max(f_history[2])\n"
              "variable cmax1 equal max(f_history[3])\n"
              "variable cmax2 equal max(f_history[4])\n"
              "compute cmin all reduce min f_w[2]\n"
              "compute cmax all reduce max f_w[2]\n"
              "compute ncon all reduce sum f_w[1]\n"
              "thermo_style custom step c_cmin c_cmax c_ncon\n"
              "run " +
              std::to_string(steps));
  auto scalar = [&](const char *id) {
    return *(double *) lammps_extract_compute(lmp.handle, id, LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR);
  };
  auto variable = [&](const char *name) {
    auto *p = (double *) lammps_extract_variable(lmp.handle, name, nullptr);
    double v = *p;
    lammps_free(p);
    return v;
  };
  WallForces w{};
  auto f = lmp.gather3("f");
  w.ft1 = f[0];
  w.ft2 = f[3];
  w.fn1 = f[2];
  w.fn2 = f[5];
  w.contacts_min = scalar("cmin");
  w.contacts_max = scalar("cmax");
  w.ncontact = scalar("ncon");
  w.max1 = variable("max1");
  w.max2 = variable("max2");
  w.cmax1 = variable("cmax1");
  w.cmax2 = variable("cmax2");
  return w;
}

static double cap(double fn, double vc, double vt)
{
  return MU0 * std::min(1.0, vc / vt) * fn;
}

// the caps of spheres 1 and 2 (|F_t|, to 1e-12 F_N), from the atoms and the contacts output:
// the largest |F_t| of the run is the cap (the spring passed it, the model rescaled); with
// `steady`, the force at the end is the cap too, against the sliding (sign s1, s2).  The
// classic models (define_classic_model) rescale the history after a slip without the
// contact radius their force has, so their force falls back below the cap after each slip
// and grows to it again: stock's behaviour, the cap is reached at each slip, never passed
static void expect_forces(const WallForces &w, double fn, double cap1, double cap2, bool steady,
                          const std::string &what, double s1 = -1.0, double s2 = -1.0)
{
  const double tol = 1e-12 * fn;
  EXPECT_NEAR(w.fn1, fn, 1e-9 * fn) << what << ": sphere 1's normal force";
  EXPECT_NEAR(w.fn2, fn, 1e-9 * fn) << what << ": sphere 2's normal force";
  EXPECT_NEAR(w.max1, cap1, tol) << what << ": sphere 1, largest |F_t|";
  EXPECT_NEAR(w.max2, cap2, tol) << what << ": sphere 2, largest |F_t|";
  EXPECT_NEAR(w.cmax1, cap1, tol) << what << ": sphere 1, largest |F_t| of the contacts output";
  EXPECT_NEAR(w.cmax2, cap2, tol) << what << ": sphere 2, largest |F_t| of the contacts output";
  EXPECT_EQ(w.ncontact, 2.0) << what << ": contacts output";
  if (steady) {
    EXPECT_NEAR(w.ft1, s1 * cap1, tol) << what << ": sphere 1 at the end";
    EXPECT_NEAR(w.ft2, s2 * cap2, tol) << what << ": sphere 2 at the end";
    EXPECT_NEAR(w.contacts_min, std::min(s1 * cap1, s2 * cap2), tol) << what << ": contacts";
    EXPECT_NEAR(w.contacts_max, std::max(s1 * cap1, s2 * cap2), tol) << what << ": contacts";
  }
}

/* ---------------------------------------------------------------------- */

class WallCap : public ::testing::TestWithParam<std::tuple<WallModel, Wall>> {};

TEST_P(WallCap, ContactByContact)
{
  const auto &m = std::get<0>(GetParam());
  const Wall wall = std::get<1>(GetParam());
  const double vA = 0.5, vB = 4.0;
  struct Case {
    double vc;
    const char *what;
  };
  for (Case k : {Case{1.0, "vc 1: sphere 1 below vc, 2 above"}, Case{0.5, "vc = vA: at vc"},
                 Case{0.1, "vc 0.1: both above"}, Case{0.0, "vc 0: frictionless"},
                 Case{INF, "vc inf: Coulomb"}}) {
    LammpsRun lmp;
    setup_scene(lmp, vA, vB);
    load(lmp);
    lmp.command(wall_fix(wall, true, m, k.vc));
    auto w = measure(lmp);
    // friction opposes the sliding (+x)
    expect_forces(w, m.fn, cap(m.fn, k.vc, vA), cap(m.fn, k.vc, vB), m.steady,
                  std::string(m.name) + (wall == FLAT ? " zplane, " : " region, ") + k.what);
    if (k.vc == 0.0) {
      EXPECT_EQ(w.max1, 0.0);
      EXPECT_EQ(w.max2, 0.0);
    }
  }
}

// vc absent, vc inf (stock's tangential model) and vc 1e30 (the capped model with mu = mu0
// on every contact): stock's fix to the last bit, with the spheres falling and sliding on
// the wall (fix nve/sphere, gravity)
TEST_P(WallCap, StockAtInf)
{
  const auto &m = std::get<0>(GetParam());
  const Wall wall = std::get<1>(GetParam());
  AtomState ref;
  for (const char *variant : {"stock", "absent", "inf", "1e30"}) {
    LammpsRun lmp;
    setup_scene(lmp, 0.5, 4.0);
    load(lmp);
    const std::string v = variant;
    const double vc = v == "inf" ? INF : v == "1e30" ? 1e30 : NAN;
    lmp.command(wall_fix(wall, v != "stock", m, vc) +
                "\nvelocity all set NULL 0.3 -0.2\nfix g all gravity 1 vector 0 0 -1\n"
                "fix nve all nve/sphere\nrun 2000");
    auto s = gather_atoms(lmp);
    if (v == "stock") {
      ref = s;
      EXPECT_NE(ref.omega[0], 0.0) << "no friction in the scene";
    } else {
      SCOPED_TRACE(std::string(m.name) + " " + variant);
      expect_same_atoms(ref, s);
    }
  }
}

static std::string cap_name(const ::testing::TestParamInfo<std::tuple<WallModel, Wall>> &info)
{
  return std::string(std::get<0>(info.param).name) +
      (std::get<1>(info.param) == FLAT ? "_flat" : "_region");
}

INSTANTIATE_TEST_SUITE_P(WallStribeck, WallCap,
                         ::testing::Combine(::testing::ValuesIn(models),
                                            ::testing::Values(FLAT, REGION)),
                         cap_name);

/* ----------------------------------------------------------------------
   the wall's own motion: a flat wall sheared along x at vw (keyword shear), sphere 1 at
   rest (v_T = vw), sphere 2 at vB (v_T = vB - vw); the cap takes the contact's sliding
   speed, not the sphere's
------------------------------------------------------------------------- */

TEST(WallStribeckMotion, ShearedWall)
{
  const WallModel &m = models[1];    // hertz/history
  const double vw = 2.0, vB = 2.5, vc = 1.0;
  LammpsRun lmp;
  setup_scene(lmp, 0.0, vB);
  load(lmp);
  lmp.command(wall_fix(FLAT, true, m, vc, " shear x 2.0"));
  auto w = measure(lmp);
  expect_forces(w, m.fn, cap(m.fn, vc, vw), cap(m.fn, vc, vB - vw), m.steady, "sheared wall");
  // the cap is the one of the wall contact's speed: with the sphere's speeds (0 and vB) it
  // would be mu0 F_n for sphere 1
  EXPECT_LT(w.max1, MU0 * m.fn * 0.9);
}

/* ----------------------------------------------------------------------
   the region's own motion: the plane region moves along x at vw (region move), sphere 1 at
   rest (v_T = vw), sphere 2 at vB (v_T = vB - vw).  LAMMPS takes the region's velocity from
   its displacement over a step, so v_T is vw to rounding: the caps to 1e-12 F_N still
------------------------------------------------------------------------- */

TEST(WallStribeckMotion, MovingRegion)
{
  const WallModel &m = models[3];    // granular mindlin
  const double vw = 2.0, vB = 2.5, vc = 1.0;
  LammpsRun lmp;
  setup_scene(lmp, 0.0, vB);
  load(lmp);
  lmp.command("variable dx equal 2.0*elapsed*dt\n"
              "region floor delete\n"
              "region floor plane 5 5 0 0 0 1 side in move v_dx NULL NULL units box\n" +
              wall_fix(REGION, true, m, vc));
  auto w = measure(lmp);
  expect_forces(w, m.fn, cap(m.fn, vc, vw), cap(m.fn, vc, vB - vw), m.steady, "moving region",
                +1.0, -1.0);
  EXPECT_LT(w.max1, MU0 * m.fn * 0.9);
}

/* ----------------------------------------------------------------------
   vc among the wall model's keywords: before or after limit_damping (classic) and between
   the sub-models (granular) give the same forces; a region named vc is a region
------------------------------------------------------------------------- */

TEST(WallStribeckParse, VcPlacement)
{
  const double vA = 0.5, vB = 4.0, vc = 1.0;
  struct Case {
    Wall wall;
    const char *fix;
    double fn;
    bool steady;
  };
  const std::string r = "region floor", z = "zplane 0 NULL";
  for (Case k : {
           Case{FLAT, "hertz/history 1e5 NULL 50 NULL 0.5 0 limit_damping vc 1 zplane 0 NULL",
                HERTZ_FN, false},
           Case{FLAT, "hertz/history 1e5 NULL 50 NULL 0.5 0 vc 1 limit_damping zplane 0 NULL",
                HERTZ_FN, false},
           Case{FLAT, "granular hertz 1e5 0 vc 1 tangential mindlin 1e5 0 0.5 zplane 0 NULL",
                HERTZ_FN, true},
           Case{FLAT,
                "granular hertz 1e5 0 tangential mindlin 1e5 0 0.5 vc 1 damping "
                "viscoelastic zplane 0 NULL",
                HERTZ_FN, true},
           Case{REGION, "hooke/history 1e5 NULL 50 NULL 0.5 0 vc 1 region vc", 1e5 * DELTA, false},
       }) {
    LammpsRun lmp;
    setup_scene(lmp, vA, vB);
    load(lmp);
    std::string style = k.wall == FLAT ? "wall/gran/stribeck" : "wall/gran/region/stribeck";
    lmp.command("region vc plane 5 5 0 0 0 1 side in\nfix w all " + style + " " + k.fix +
                " contacts");
    auto w = measure(lmp);
    expect_forces(w, k.fn, cap(k.fn, vc, vA), cap(k.fn, vc, vB), k.steady, k.fix);
  }
}

/* ----------------------------------------------------------------------
   a wall model without a capped twin (hooke: no shear history) and no vc: stock
------------------------------------------------------------------------- */

TEST(WallStribeckUncapped, HookeWithoutVcIsStock)
{
  AtomState ref;
  for (const char *style : {"wall/gran", "wall/gran/stribeck"}) {
    LammpsRun lmp;
    setup_scene(lmp, 0.5, 4.0);
    load(lmp);
    lmp.command(strf("fix w all %s hooke 1e5 NULL 50 NULL 0.5 1 zplane 0 NULL\n"
                     "fix nve all nve/sphere\nrun 200",
                     style));
    auto s = gather_atoms(lmp);
    if (std::string(style) == "wall/gran")
      ref = s;
    else
      expect_same_atoms(ref, s);
  }
}

/* ----------------------------------------------------------------------
   restart: the per-atom history of a capped wall comes back, and the run continues
   capped (the fix is given again after read_restart, with its vc)
------------------------------------------------------------------------- */

TEST(WallStribeckRestart, HistoryKept)
{
  const double vA = 0.5, vB = 4.0, vc = 1.0;
  const std::string file = scratch("wall.restart");
  int me = 0;
  for (Wall wall : {FLAT, REGION}) {
    const WallModel &m = models[3];    // granular mindlin
    {
      LammpsRun lmp;
      setup_scene(lmp, vA, vB);
      load(lmp);
      lmp.command(wall_fix(wall, true, m, vc));
      auto w = measure(lmp);
      expect_forces(w, m.fn, cap(m.fn, vc, vA), cap(m.fn, vc, vB), true, "before the restart");
      lmp.command("write_restart " + file);
    }
    LammpsRun lmp;
    me = lmp.me();
    load(lmp);
    lmp.command("read_restart " + file + "\nregion floor plane 5 5 0 0 0 1 side in\n" +
                wall_fix(wall, true, m, vc));
    // one step: a history restarted at zero would give a force far below the cap
    auto w = measure(lmp, 1);
    expect_forces(w, m.fn, cap(m.fn, vc, vA), cap(m.fn, vc, vB), true,
                  wall == FLAT ? "after the restart, zplane" : "after the restart, region");
  }
  if (me == 0) std::remove(file.c_str());
}

/* ----------------------------------------------------------------------
   bad input: an ERROR in LAMMPS' wording, from every rank (error->all)
------------------------------------------------------------------------- */

struct BadFix {
  const char *name;
  const char *args;     // after fix w all
  const char *regex;    // the message must contain it
};

static void PrintTo(const BadFix &c, std::ostream *os)
{
  *os << c.args;
}

class WallStribeckErrors : public ::testing::TestWithParam<BadFix> {};

TEST_P(WallStribeckErrors, StopWithTheMessage)
{
  GS_SKIP_WITHOUT_EXCEPTIONS();
  const auto &c = GetParam();
  LammpsRun lmp;
  setup_scene(lmp, 0.5, 4.0);
  load(lmp);
  int type = 0;
  auto msg = lmp.error_of(std::string("fix w all ") + c.args + "\nrun 0", &type);
  ASSERT_FALSE(msg.empty()) << "no error";
  EXPECT_EQ(msg.rfind("ERROR: ", 0), 0u) << msg;
  EXPECT_EQ(type, 1) << "not an error->all(): " << msg;
  EXPECT_TRUE(std::regex_search(msg, std::regex(c.regex)))
      << "expected /" << c.regex << "/, got: " << msg;
}

#define HERTZ "wall/gran/stribeck hertz/history 1e5 NULL 50 NULL 0.5 0"
#define REGION_HERTZ "wall/gran/region/stribeck hertz/history 1e5 NULL 50 NULL 0.5 0"
#define MINDLIN "wall/gran/stribeck granular hertz 1e5 0 tangential mindlin 1e5 0 0.5"
static const BadFix bad_fixes[] = {
    {"vc_no_value", HERTZ " vc", "Illegal fix wall/gran/stribeck vc command: missing argument"},
    {"vc_no_value_region", REGION_HERTZ " vc",
     "Illegal fix wall/gran/region/stribeck vc command: missing argument"},
    {"vc_negative", HERTZ " vc -0.1 zplane 0 NULL",
     "Illegal fix wall/gran/stribeck vc -0.1: must be >= 0 or inf"},
    {"vc_negative_region", REGION_HERTZ " vc -2 region floor",
     "Illegal fix wall/gran/region/stribeck vc -2: must be >= 0 or inf"},
    {"vc_nan", HERTZ " vc nan zplane 0 NULL", "Expected floating point parameter instead of 'nan'"},
    {"vc_word", MINDLIN " vc fast zplane 0 NULL",
     "Expected floating point parameter instead of 'fast'"},
    {"vc_minus_inf", HERTZ " vc -inf zplane 0 NULL",
     "floating point.*'-inf'|vc -inf: must be >= 0"},
    {"vc_twice", HERTZ " vc 1 vc 2 zplane 0 NULL",
     "Illegal fix wall/gran/stribeck command: keyword vc given twice"},
    {"vc_twice_inf", MINDLIN " vc inf damping viscoelastic vc inf zplane 0 NULL",
     "keyword vc given twice"},
    {"hooke_finite", "wall/gran/stribeck hooke 1e5 NULL 50 NULL 0.5 0 vc 0.1 zplane 0 NULL",
     "Illegal fix wall/gran/stribeck vc: wall model hooke has no speed-dependent cap \\(its "
     "tangential force, linear_nohistory, keeps no shear history\\); use hooke/history or "
     "hertz/history"},
    {"hooke_inf", "wall/gran/region/stribeck hooke 1e5 NULL 50 NULL 0.5 0 vc inf region floor",
     "Illegal fix wall/gran/region/stribeck vc: wall model hooke has no speed-dependent cap"},
    {"linear_nohistory",
     "wall/gran/stribeck granular hertz 1e5 0 tangential linear_nohistory 0 0.5 vc 1 zplane 0 "
     "NULL",
     "Illegal fix wall/gran/stribeck vc: tangential model linear_nohistory has no "
     "speed-dependent cap \\(supported: linear_history, mindlin, mindlin/force, "
     "mindlin_rescale, mindlin_rescale/force\\)"},
    {"granular_mindlin_classic",
     "wall/gran/stribeck granular hertz 1e5 0 tangential mindlin_classic 1e5 0 0.5 vc 1 "
     "zplane 0 NULL",
     "tangential model mindlin_classic has no speed-dependent cap"},
    {"vc_after_wall_style", HERTZ " zplane 0 NULL vc 1",
     "Illegal fix wall/gran/stribeck command: vc belongs to the wall model, before the wall "
     "style zplane"},
    {"vc_after_region", REGION_HERTZ " region floor contacts vc 1",
     "vc belongs to the wall model, before the wall style region"},
    {"vc_in_six_numbers", "wall/gran/stribeck hertz/history 1e5 NULL 50 vc 1 0.5 0 zplane 0 NULL",
     "Expected floating point parameter instead of 'vc'"},
    {"stock_error_passes", HERTZ " vc 1 zplane 0 NULL wiggle q 1 1",
     "Illegal fix wall/gran command"},
    {"region_keyword_on_flat", HERTZ " vc 1 region floor",
     "Region option only compatible with fix wall/gran/region"},
};

INSTANTIATE_TEST_SUITE_P(Bad, WallStribeckErrors, ::testing::ValuesIn(bad_fixes),
                         [](const ::testing::TestParamInfo<BadFix> &info) {
                           return std::string(info.param.name);
                         });
