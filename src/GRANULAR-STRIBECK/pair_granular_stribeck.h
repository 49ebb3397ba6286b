/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

#include "gs_lammps_compat.h"

#if GS_HAVE_GRANULAR_MODEL

#ifdef PAIR_CLASS
// clang-format off
PairStyle(granular/stribeck,PairGranularStribeck);
// clang-format on
#else

#ifndef LMP_PAIR_GRANULAR_STRIBECK_H
#define LMP_PAIR_GRANULAR_STRIBECK_H

#include "pair_granular.h"

namespace LAMMPS_NS {

// pair granular whose tangential sub-models (linear_history, mindlin, mindlin/force,
// mindlin_rescale, mindlin_rescale/force) cap the tangential force at
// stribeck_mu(mu, vc, vrel) * Fncrit instead of mu * Fncrit; pair_coeff keyword vc
// (default inf: the stock sub-model itself)

class PairGranularStribeck : public PairGranular {
 public:
  PairGranularStribeck(class LAMMPS *);
  void coeff(int, char **) override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;

 protected:
  void cap_tangential(Granular_NS::GranularModel *, double);
};

}    // namespace LAMMPS_NS

#endif
#endif

#endif    // GS_HAVE_GRANULAR_MODEL
