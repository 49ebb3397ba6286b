/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

#include "gs_lammps_compat.h"

#if GS_HAVE_GRANULAR_MODEL

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/gran/region/stribeck,FixWallGranRegionStribeck);
// clang-format on
#else

#ifndef LMP_FIX_WALL_GRAN_REGION_STRIBECK_H
#define LMP_FIX_WALL_GRAN_REGION_STRIBECK_H

#include "fix_wall_gran_region.h"
#include "fix_wall_gran_stribeck.h"

namespace LAMMPS_NS {

// fix wall/gran/region with the tangential cap and keyword vc of fix wall/gran/stribeck

class FixWallGranRegionStribeck : public FixWallGranRegion {
 public:
  FixWallGranRegionStribeck(class LAMMPS *, int, char **);

 private:
  FixWallGranRegionStribeck(class LAMMPS *, const GranularStribeck::WallArgs &);
};

}    // namespace LAMMPS_NS

#endif
#endif

#endif    // GS_HAVE_GRANULAR_MODEL
