/* ----------------------------------------------------------------------
   GRANULAR-STRIBECK plugin: registers its styles with LAMMPS (plugin load)
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "error.h"
#include "lammps.h"
#include "library.h"
#include "version.h"

#include "compute_contact_fluct.h"
#include "compute_dt_granular.h"
#include "compute_stress_wall.h"
#include "fix_dt_check.h"
#include "fix_restart_exact.h"
#include "fix_wall_gran_region_stribeck.h"
#include "fix_wall_gran_stribeck.h"
#include "pair_gran_hertz_history_stribeck.h"
#include "pair_gran_hertz_history_stribeck_opt.h"
#include "pair_granular_stribeck.h"
#ifdef GRANULAR_STRIBECK_OPENMP
#include "pair_gran_hertz_history_stribeck_omp.h"
#endif

using namespace LAMMPS_NS;

// the LAMMPS version (YYYYMMDD) whose headers this plugin was compiled against; CMake
// parses it from version.h.  A plugin must be loaded into that very version: class layouts
// differ between versions, and a mismatch would crash or compute garbage.

#ifndef GRANULAR_STRIBECK_BUILT_FOR
#define GRANULAR_STRIBECK_BUILT_FOR LAMMPS_VERSION_NUMBER
#endif

static Pair *pair_gran_hertz_history_stribeck_creator(LAMMPS *lmp)
{
  return new PairGranHertzHistoryStribeck(lmp);
}

static Pair *pair_gran_hertz_history_stribeck_opt_creator(LAMMPS *lmp)
{
  return new PairGranHertzHistoryStribeckOpt(lmp);
}

#if GS_HAVE_GRANULAR_MODEL
static Pair *pair_granular_stribeck_creator(LAMMPS *lmp)
{
  return new PairGranularStribeck(lmp);
}
#else
// this LAMMPS has no GranularModel: the name is known, but only to say what it needs
static Pair *pair_granular_stribeck_creator(LAMMPS *lmp)
{
  lmp->error->all(FLERR,
                  "Pair style granular/stribeck requires LAMMPS {} or newer (pair granular "
                  "with GranularModel); this LAMMPS is {}: rebuild the plugin against a newer "
                  "LAMMPS",
                  GS_GRANULAR_MODEL_RELEASE, LAMMPS_VERSION);
  return nullptr;
}
#endif

#if GS_HAVE_GRANULAR_MODEL
static Fix *fix_wall_gran_stribeck_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallGranStribeck(lmp, argc, argv);
}

static Fix *fix_wall_gran_region_stribeck_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallGranRegionStribeck(lmp, argc, argv);
}
#else
// fix wall/gran of this LAMMPS has no GranularModel to cap: the names answer with an ERROR
static Fix *wall_needs_newer(LAMMPS *lmp, char **argv)
{
  lmp->error->all(FLERR,
                  "Fix style {} requires LAMMPS {} or newer (fix wall/gran with "
                  "GranularModel); this LAMMPS is {}: rebuild the plugin against a newer "
                  "LAMMPS",
                  argv[2], GS_GRANULAR_MODEL_RELEASE, LAMMPS_VERSION);
  return nullptr;
}

static Fix *fix_wall_gran_stribeck_creator(LAMMPS *lmp, int, char **argv)
{
  return wall_needs_newer(lmp, argv);
}

static Fix *fix_wall_gran_region_stribeck_creator(LAMMPS *lmp, int, char **argv)
{
  return wall_needs_newer(lmp, argv);
}
#endif

#ifdef GRANULAR_STRIBECK_OPENMP
static Pair *pair_gran_hertz_history_stribeck_omp_creator(LAMMPS *lmp)
{
  return new PairGranHertzHistoryStribeckOMP(lmp);
}
#endif

static Compute *compute_contact_fluct_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeContactFluct(lmp, argc, argv);
}

static Compute *compute_dt_granular_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeDtGranular(lmp, argc, argv);
}

static Fix *fix_dt_check_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixDtCheck(lmp, argc, argv);
}

static Fix *fix_restart_exact_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixRestartExact(lmp, argc, argv);
}

static Compute *compute_stress_wall_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeStressWall(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  const int host = lammps_version(lmp);
  if (host != GRANULAR_STRIBECK_BUILT_FOR)
    ((LAMMPS *) lmp)
        ->error->all(FLERR,
                     "GRANULAR-STRIBECK plugin was compiled against the headers of LAMMPS {} "
                     "but is loaded into LAMMPS {}: rebuild it against this LAMMPS "
                     "(-D LAMMPS_SOURCE_DIR=<lammps>/src)",
                     GRANULAR_STRIBECK_BUILT_FOR, host);

  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;

  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "gran/hertz/history/stribeck";
  plugin.info = "gran/hertz/history with Stribeck (speed-weakening) friction v0.1";
  plugin.author = "GRANULAR-STRIBECK developers";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_gran_hertz_history_stribeck_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "gran/hertz/history/stribeck/opt";
  plugin.info = "gran/hertz/history/stribeck, compute() specialised at compile time v0.1";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_gran_hertz_history_stribeck_opt_creator;
  (*register_plugin)(&plugin, lmp);

#if GS_HAVE_GRANULAR_MODEL
  plugin.name = "granular/stribeck";
  plugin.info = "pair granular with Stribeck (speed-weakening) tangential caps v0.1";
#else
  utils::logmesg((LAMMPS *) lmp,
                 "GRANULAR-STRIBECK: pair style granular/stribeck is not available: it "
                 "requires LAMMPS {} or newer (pair granular with GranularModel), this LAMMPS "
                 "is {}\n",
                 GS_GRANULAR_MODEL_RELEASE, LAMMPS_VERSION);
  plugin.name = "granular/stribeck";
  plugin.info = "not available: requires LAMMPS " GS_GRANULAR_MODEL_RELEASE " or newer";
#endif
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_granular_stribeck_creator;
  (*register_plugin)(&plugin, lmp);
#ifdef GRANULAR_STRIBECK_OPENMP
  plugin.name = "gran/hertz/history/stribeck/omp";
  plugin.info = "gran/hertz/history/stribeck on OpenMP threads (OPENMP package) v0.1";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_gran_hertz_history_stribeck_omp_creator;
  (*register_plugin)(&plugin, lmp);
#endif

  plugin.style = "compute";
  plugin.name = "contact/fluct";
  plugin.info = "mean contact number, its spread and the rattler fraction v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_contact_fluct_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "stress/wall";
  plugin.info = "wall stresses from granular pair forces v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_stress_wall_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "dt/granular";
  plugin.info = "stable timestep of velocity Verlet on the current granular contacts v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_dt_granular_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "dt/check";
  plugin.info = "stops a run whose timestep exceeds the stable limit v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dt_check_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "restart/exact";
  plugin.info = "restart files a run continues from digit for digit v0.1";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_restart_exact_creator;
  (*register_plugin)(&plugin, lmp);

#if GS_HAVE_GRANULAR_MODEL
  plugin.info = "fix wall/gran with Stribeck (speed-weakening) tangential caps v0.1";
#else
  utils::logmesg((LAMMPS *) lmp,
                 "GRANULAR-STRIBECK: fix styles wall/gran/stribeck and wall/gran/region/stribeck "
                 "are not available: they require LAMMPS {} or newer (fix wall/gran with "
                 "GranularModel), this LAMMPS is {}\n",
                 GS_GRANULAR_MODEL_RELEASE, LAMMPS_VERSION);
  plugin.info = "not available: requires LAMMPS " GS_GRANULAR_MODEL_RELEASE " or newer";
#endif
  plugin.style = "fix";
  plugin.name = "wall/gran/stribeck";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_wall_gran_stribeck_creator;
  (*register_plugin)(&plugin, lmp);

#if GS_HAVE_GRANULAR_MODEL
  plugin.info = "fix wall/gran/region with Stribeck (speed-weakening) tangential caps v0.1";
#endif
  plugin.name = "wall/gran/region/stribeck";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_wall_gran_region_stribeck_creator;
  (*register_plugin)(&plugin, lmp);
}
