/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair granular with the Stribeck friction law of W.-C. Lo and J.-C. Tsai:
   the tangential sub-model of a type pair caps its force at

     Fscrit = stribeck_mu(mu, vc, vrel) * Fncrit

   instead of mu * Fncrit.  compute() and single() are pair granular's own: stock's
   tangential sub-model of each model is replaced by the same class with calculate_forces()
   wrapped (set mu to stribeck_mu(mu0, vc, vrel), the stock calculation, mu back to mu0;
   granular_stribeck_tangential.cpp, shared with the wall fixes).  vrel is
   GranularModel::vrel, computed before the tangential model is called.  Where vc
   is inf (the default) the stock sub-model is kept: stock pair granular's own code; at any
   finite vc above every sliding speed stribeck_mu returns mu0 itself, again stock's
   numbers digit for digit.
------------------------------------------------------------------------- */

#include "pair_granular_stribeck.h"

#if GS_HAVE_GRANULAR_MODEL

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "gran_sub_mod_tangential.h"
#include "granular_model.h"
#include "granular_stribeck_tangential.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using GranularStribeck::vc_of;

static constexpr char STYLE[] = "granular/stribeck";
static const char *const SUPPORTED = GranularStribeck::GRANULAR_CAPPED;
static constexpr double INF = GranularStribeck::VC_INF;

namespace {

// mixing: the geometric mean, as pair granular mixes the tangential coefficients (mu among
// them); a frictionless-while-sliding type (vc = 0) makes the pair so

double mix_vc(double vci, double vcj)
{
  if (vci == 0.0 || vcj == 0.0) return 0.0;
  return sqrt(vci * vcj);
}

}    // namespace

/* ---------------------------------------------------------------------- */

PairGranularStribeck::PairGranularStribeck(LAMMPS *lmp) : PairGranular(lmp)
{
  // the default global cutoff (by the radii): pair granular sets it only in settings(),
  // which read_restart does not call, so a restarted stock run needs pair_style again
  PairGranular::settings(0, nullptr);
}

/* ----------------------------------------------------------------------
   pair_coeff of pair granular plus the keyword vc VALUE (>= 0 or inf, default inf),
   anywhere after the normal model; a supported tangential model is capped with a finite
   vc (at inf it stays stock's), vc with another tangential model is an error
------------------------------------------------------------------------- */

void PairGranularStribeck::coeff(int narg, char **arg)
{
  double vc = INF;
  int vc_given = 0;
  std::vector<char *> args;
  for (int iarg = 0; iarg < narg; iarg++) {
    if (iarg >= 3 && strcmp(arg[iarg], "vc") == 0) {
      if (iarg + 1 >= narg)
        utils::missing_cmd_args(FLERR, std::string("pair_coeff ") + STYLE + " vc", error);
      if (strcmp(arg[iarg + 1], "inf") == 0)
        vc = INF;
      else
        vc = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(vc >= 0.0))
        error->all(FLERR, "Illegal pair_coeff {} vc {}: must be >= 0 or inf", STYLE,
                   arg[iarg + 1]);
      vc_given = 1;
      iarg++;
    } else
      args.push_back(arg[iarg]);
  }

  PairGranular::coeff((int) args.size(), args.data());

  // the model pair granular just made: that of the first type pair the command set

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  GranularModel *model = models_list[types_indices[ilo][MAX(jlo, ilo)]];

  const std::string &name = model->tangential_model->name;
  if (GranularStribeck::granular_capped(name)) {
    if (vc < INF) cap_tangential(model, vc);
  } else if (vc_given)
    error->all(FLERR,
               "Illegal pair_coeff {} vc: tangential model {} has no speed-dependent cap "
               "(supported: {})",
               STYLE, name, SUPPORTED);
}

/* ----------------------------------------------------------------------
   a type pair without pair_coeff: pair granular mixes the sub-models, then vc is mixed
------------------------------------------------------------------------- */

double PairGranularStribeck::init_one(int i, int j)
{
  const int mixed = (setflag[i][j] == 0);
  double cutoff = PairGranular::init_one(i, j);
  if (mixed) {
    GranularModel *model = models_list[types_indices[i][j]];
    const double vc =
        mix_vc(vc_of(models_list[types_indices[i][i]]), vc_of(models_list[types_indices[j][j]]));
    if (GranularStribeck::granular_capped(model->tangential_model->name) && vc < INF)
      cap_tangential(model, vc);
  }
  return cutoff;
}

/* ----------------------------------------------------------------------
   restart files: pair granular's, then for each model whether its tangential model is
   capped (int) and its vc (double)
------------------------------------------------------------------------- */

void PairGranularStribeck::write_restart(FILE *fp)
{
  PairGranular::write_restart(fp);
  for (int n = 0; n < nmodels; n++) {
    int capped = GranularStribeck::is_capped(models_list[n]) ? 1 : 0;
    double vc = vc_of(models_list[n]);
    fwrite(&capped, sizeof(int), 1, fp);
    fwrite(&vc, sizeof(double), 1, fp);
  }
}

/* ---------------------------------------------------------------------- */

void PairGranularStribeck::read_restart(FILE *fp)
{
  PairGranular::read_restart(fp);
  for (int n = 0; n < nmodels; n++) {
    int capped = 0;
    double vc = INF;
    if (comm->me == 0) {
      utils::sfread(FLERR, &capped, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, &vc, sizeof(double), 1, fp, nullptr, error);
    }
    MPI_Bcast(&capped, 1, MPI_INT, 0, world);
    MPI_Bcast(&vc, 1, MPI_DOUBLE, 0, world);
    if (capped) cap_tangential(models_list[n], vc);
  }
}

/* ----------------------------------------------------------------------
   replace the stock tangential sub-model of a model by its capped twin (the package's one
   machinery, granular_stribeck_tangential.cpp), or set the vc of the twin already there
------------------------------------------------------------------------- */

void PairGranularStribeck::cap_tangential(GranularModel *model, double vc)
{
  if (!GranularStribeck::cap_tangential(lmp, model, vc))
    error->all(FLERR, "Pair {} cannot cap tangential model {} (supported: {})", STYLE,
               model->tangential_model->name, SUPPORTED);
}

#endif    // GS_HAVE_GRANULAR_MODEL
