/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-STRIBECK: the Stribeck cap on the tangential sub-models of a GranularModel, the
   one machinery of pair granular/stribeck and fix wall/gran/stribeck,
   wall/gran/region/stribeck
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifndef LMP_GRANULAR_STRIBECK_TANGENTIAL_H
#define LMP_GRANULAR_STRIBECK_TANGENTIAL_H

#include "gs_lammps_compat.h"

#if GS_HAVE_GRANULAR_MODEL

#include <limits>
#include <string>

namespace LAMMPS_NS {
class LAMMPS;
namespace Granular_NS {
  class GranularModel;
}

namespace GranularStribeck {

  constexpr double VC_INF = std::numeric_limits<double>::infinity();

  // the tangential models of pair granular (and of fix wall/gran granular) with a capped
  // twin, as a message lists them
  extern const char *const GRANULAR_CAPPED;

  // a tangential model of pair granular with a capped twin (GRANULAR_CAPPED)
  bool granular_capped(const std::string &name);

  // replace the stock tangential sub-model of `model` by its capped twin with this vc (same
  // class, coefficients, history and svector slots), or set the vc of the twin already
  // there; false where `model`'s tangential model has no twin.  Twins: GRANULAR_CAPPED and
  // the tangential models of the classic wall models hooke/history (linear_history_classic)
  // and hertz/history (mindlin_classic)
  bool cap_tangential(LAMMPS *lmp, Granular_NS::GranularModel *model, double vc);

  // whether the tangential model of `model` is a capped twin, and its vc (inf where not)
  bool is_capped(Granular_NS::GranularModel *model);
  double vc_of(Granular_NS::GranularModel *model);

}    // namespace GranularStribeck
}    // namespace LAMMPS_NS

#endif    // GS_HAVE_GRANULAR_MODEL
#endif
