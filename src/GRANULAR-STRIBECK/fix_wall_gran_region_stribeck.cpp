/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix wall/gran/region with the Stribeck cap of fix wall/gran/stribeck: stock's
   constructor with the vc keyword taken out, then the wall's tangential sub-model replaced
   by its capped twin.  The region's contacts, their history and the restart of the
   region's state are stock's.
------------------------------------------------------------------------- */

#include "fix_wall_gran_region_stribeck.h"

#if GS_HAVE_GRANULAR_MODEL

using namespace LAMMPS_NS;
using namespace GranularStribeck;

FixWallGranRegionStribeck::FixWallGranRegionStribeck(LAMMPS *lmp, int narg, char **arg) :
    FixWallGranRegionStribeck(lmp, WallArgs(lmp, narg, arg))
{
}

FixWallGranRegionStribeck::FixWallGranRegionStribeck(LAMMPS *lmp, const WallArgs &a) :
    FixWallGranRegion(lmp, a.narg(), a.argv())
{
  cap_wall_model(lmp, model, a, style);
}

#endif    // GS_HAVE_GRANULAR_MODEL
