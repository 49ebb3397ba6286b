/* ----------------------------------------------------------------------
   bench/native: registers stock PairGranHertzHistory, compiled with the plugin's flags and
   renamed PairGranHertzHistoryNative (bench/native/CMakeLists.txt), as
   gran/hertz/history/native.  For make bench only.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "pair_gran_hertz_history.h"
#include "version.h"

using namespace LAMMPS_NS;

static Pair *creator(LAMMPS *lmp)
{
  return new PairGranHertzHistory(lmp);    // PairGranHertzHistoryNative
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "gran/hertz/history/native";
  plugin.info = "stock gran/hertz/history built with the plugin's flags (bench)";
  plugin.author = "GRANULAR-STRIBECK developers";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &creator;
  plugin.handle = handle;
  (*(lammpsplugin_regfunc) regfunc)(&plugin, lmp);
}
