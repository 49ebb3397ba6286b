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
FixStyle(wall/gran/stribeck,FixWallGranStribeck);
// clang-format on
#else

#ifndef LMP_FIX_WALL_GRAN_STRIBECK_H
#define LMP_FIX_WALL_GRAN_STRIBECK_H

#include "fix_wall_gran.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

namespace GranularStribeck {

  // the arguments of a fix wall/gran/stribeck or wall/gran/region/stribeck command: stock's
  // (the keyword vc VALUE taken out) and vc.  vc is read among the wall model's keywords:
  // for granular after the normal model, for a classic model after its six numbers, and
  // before the wall style (xplane ... region)
  class WallArgs {
   public:
    WallArgs(class LAMMPS *, int narg, char **arg);
    int narg() const { return (int) args.size(); }
    char **argv() const { return const_cast<char **>(args.data()); }

    double vc;
    int vc_given;
    int classic;               // a classic model (hooke, hooke/history, hertz/history)
    std::string model_name;    // hooke, ..., granular

   private:
    std::vector<char *> args;
  };

  // after stock's constructor has built the wall's GranularModel: cap its tangential model
  // at a finite vc; vc on a model without a capped twin is an error
  void cap_wall_model(class LAMMPS *, Granular_NS::GranularModel *, const WallArgs &,
                      const char *style);

}    // namespace GranularStribeck

// fix wall/gran whose tangential model caps the force at stribeck_mu(mu, vc, vrel) * Fncrit;
// keyword vc (default inf: stock's tangential model itself)

class FixWallGranStribeck : public FixWallGran {
 public:
  FixWallGranStribeck(class LAMMPS *, int, char **);

 private:
  FixWallGranStribeck(class LAMMPS *, const GranularStribeck::WallArgs &);
};

}    // namespace LAMMPS_NS

#endif
#endif

#endif    // GS_HAVE_GRANULAR_MODEL
