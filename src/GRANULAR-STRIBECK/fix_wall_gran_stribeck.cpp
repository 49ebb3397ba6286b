/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix wall/gran with the Stribeck friction law of W.-C. Lo and J.-C. Tsai: the wall's
   tangential model caps its force at

     Fscrit = stribeck_mu(mu, vc, vrel) * Fncrit

   with vrel the sliding speed of the wall contact.  Everything else is stock fix
   wall/gran: its constructor parses the command with the vc keyword taken out and builds
   the wall's GranularModel; then the tangential sub-model is replaced by its capped twin
   (granular_stribeck_tangential.cpp, the machinery of pair granular/stribeck).  At vc inf
   (the default) the stock sub-model is kept: stock's code and numbers.
------------------------------------------------------------------------- */

#include "fix_wall_gran_stribeck.h"

#if GS_HAVE_GRANULAR_MODEL

#include "error.h"
#include "gran_sub_mod_tangential.h"
#include "granular_model.h"
#include "granular_stribeck_tangential.h"
#include "lammps.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using namespace GranularStribeck;

static bool is_wallstyle(const char *word)
{
  return strcmp(word, "xplane") == 0 || strcmp(word, "yplane") == 0 ||
      strcmp(word, "zplane") == 0 || strcmp(word, "zcylinder") == 0 || strcmp(word, "region") == 0;
}

/* ----------------------------------------------------------------------
   the command without vc VALUE; stock's constructor then checks all the rest (too few
   arguments included)
------------------------------------------------------------------------- */

WallArgs::WallArgs(LAMMPS *lmp, int narg, char **arg) : vc(VC_INF), vc_given(0), classic(1)
{
  const std::string style = (narg > 2) ? arg[2] : "wall/gran/stribeck";
  Error *error = lmp->error;
  classic = !(narg > 3 && strcmp(arg[3], "granular") == 0);
  if (narg > 3) model_name = arg[3];

  // vc may follow the normal model's name (granular, arg[4]) or the six numbers of a
  // classic model (arg[4] to arg[9]), as limit_damping does
  const int first = classic ? 10 : 5;

  int iarg = 0;
  for (; iarg < narg; iarg++) {
    if (iarg >= first && is_wallstyle(arg[iarg])) break;
    if (iarg >= first && strcmp(arg[iarg], "vc") == 0) {
      if (vc_given) error->all(FLERR, "Illegal fix {} command: keyword vc given twice", style);
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix " + style + " vc", error);
      if (strcmp(arg[iarg + 1], "inf") == 0)
        vc = VC_INF;
      else
        vc = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(vc >= 0.0))
        error->all(FLERR, "Illegal fix {} vc {}: must be >= 0 or inf", style, arg[iarg + 1]);
      vc_given = 1;
      iarg++;
    } else
      args.push_back(arg[iarg]);
  }

  // the wall style, its own arguments (lo hi, a radius, a region ID: any word) and the
  // optional keywords, whose values are never the word vc
  const int iwall = iarg;
  const int nwall =
      (iwall < narg && (strcmp(arg[iwall], "zcylinder") == 0 || strcmp(arg[iwall], "region") == 0))
      ? 1
      : 2;
  for (; iarg < narg; iarg++) {
    if (iarg > iwall + nwall && strcmp(arg[iarg], "vc") == 0)
      error->all(FLERR,
                 "Illegal fix {} command: vc belongs to the wall model, before the wall "
                 "style {}",
                 style, arg[iwall]);
    args.push_back(arg[iarg]);
  }

  // vc on a model without a capped twin: said here, before stock's constructor, since an
  // error after it would unwind a fix that is not registered with Atom's callbacks yet
  if (!vc_given) return;
  if (classic) {
    // define_classic_model(): hooke's tangential model is linear_nohistory
    if (model_name == "hooke")
      error->all(FLERR,
                 "Illegal fix {} vc: wall model hooke has no speed-dependent cap (its "
                 "tangential force, linear_nohistory, keeps no shear history); use "
                 "hooke/history or hertz/history",
                 style);
  } else {
    // the tangential model stock will build: the name after the last tangential keyword
    std::string tangential;
    for (int i = 5; i + 1 < iwall; i++)
      if (strcmp(arg[i], "tangential") == 0) tangential = arg[i + 1];
    if (!tangential.empty() && !granular_capped(tangential))
      error->all(FLERR,
                 "Illegal fix {} vc: tangential model {} has no speed-dependent cap "
                 "(supported: {})",
                 style, tangential, GRANULAR_CAPPED);
  }
}

/* ----------------------------------------------------------------------
   after stock's constructor: the model is the one WallArgs checked (hooke/history,
   hertz/history, or granular with a capped tangential model)
------------------------------------------------------------------------- */

void GranularStribeck::cap_wall_model(LAMMPS *lmp, GranularModel *model, const WallArgs &a,
                                      const char *style)
{
  if (a.vc_given && a.vc < VC_INF && !cap_tangential(lmp, model, a.vc))
    lmp->error->one(FLERR, "Fix {} cannot cap tangential model {}", style,
                    model->tangential_model->name);
}

/* ---------------------------------------------------------------------- */

FixWallGranStribeck::FixWallGranStribeck(LAMMPS *lmp, int narg, char **arg) :
    FixWallGranStribeck(lmp, WallArgs(lmp, narg, arg))
{
}

FixWallGranStribeck::FixWallGranStribeck(LAMMPS *lmp, const WallArgs &a) :
    FixWallGran(lmp, a.narg(), a.argv())
{
  cap_wall_model(lmp, model, a, style);
}

#endif    // GS_HAVE_GRANULAR_MODEL
