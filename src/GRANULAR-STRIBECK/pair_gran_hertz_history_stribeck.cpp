// clang-format off
/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   gran/hertz/history with the Stribeck friction law of W.-C. Lo and J.-C. Tsai
   and C.-E. Tsai et al., Phys. Rev. Research 6, 023065 (2024).

   compute() and single() are the stock PairGranHertzHistory ones (LAMMPS 4Feb2025),
   kept line for line; the changes are marked "STRIBECK:": the cap uses
   stribeck_mu(xmu, vc, vrel) instead of xmu, and the elastic energy is tallied.
------------------------------------------------------------------------- */

#include "pair_gran_hertz_history_stribeck.h"
#include "gs_lammps_compat.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "hertz_stribeck_contact.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace GranularStribeck;

static constexpr char STYLE[] = "gran/hertz/history/stribeck";

/* ---------------------------------------------------------------------- */

PairGranHertzHistoryStribeck::PairGranHertzHistoryStribeck(LAMMPS *lmp) :
  PairGranHertzHistory(lmp), vc(std::numeric_limits<double>::infinity())
{
  // the base class leaves limit_damping unset until settings(): set it here so that
  // read_restart() (which does not call settings()) starts from a defined value

  limit_damping = 0;

  // single() reports one more quantity than stock: the effective friction coefficient

  delete[] svector;
  single_extra = 11;
  svector = new double[single_extra];
}

/* ---------------------------------------------------------------------- */

void PairGranHertzHistoryStribeck::compute(int eflag, int vflag)
{
  ev_init(eflag,vflag);

  int shearupdate = 1;
  if (update->setupflag) shearupdate = 0;

  update_rigid_masses();

  // STRIBECK: stock's loop, in compute_loop() (header: the /omp variant runs it too)

  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  compute_loop(0, list->inum, shearupdate, atom->f, atom->torque,
               [&](int i, int j, double evdwl, double fx, double fy, double fz,
                   double delx, double dely, double delz) {
                 ev_tally_xyz(i,j,nlocal,newton_pair,evdwl,0.0,fx,fy,fz,delx,dely,delz);
               });

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   update rigid body info for owned & ghost atoms if using FixRigid masses
   (stock's compute(); the /omp variant calls it too)
------------------------------------------------------------------------- */

void PairGranHertzHistoryStribeck::update_rigid_masses()
{
  // body[i] = which body atom I is in, -1 if none
  // mass_body = mass of each rigid body

  if (fix_rigid && neighbor->ago == 0) {
    int tmp;
    int *body = (int *) fix_rigid->extract("body",tmp);
    auto mass_body = (double *) fix_rigid->extract("masstotal",tmp);
    if (atom->nmax > nmax) {
      memory->destroy(mass_rigid);
      nmax = atom->nmax;
      memory->create(mass_rigid,nmax,"pair:mass_rigid");
    }
    int nlocal = atom->nlocal;
    for (int i = 0; i < nlocal; i++)
      if (body[i] >= 0) mass_rigid[i] = mass_body[body[i]];
      else mass_rigid[i] = 0.0;
    GSCompat::forward_comm(comm, this);
  }
}

/* ----------------------------------------------------------------------
   global settings: Kn Kt gamma_n gamma_t mu0 dampflag [vc Vc] [limit_damping]
   the first six arguments and limit_damping mean what they mean for gran/hertz/history;
   without vc (default inf) the pair style is gran/hertz/history
------------------------------------------------------------------------- */

void PairGranHertzHistoryStribeck::settings(int narg, char **arg)
{
  if (narg < 6) utils::missing_cmd_args(FLERR, std::string("pair_style ") + STYLE, error);

  kn = utils::numeric(FLERR, arg[0], false, lmp);
  if (strcmp(arg[1], "NULL") == 0)
    kt = kn * 2.0 / 7.0;
  else
    kt = utils::numeric(FLERR, arg[1], false, lmp);

  gamman = utils::numeric(FLERR, arg[2], false, lmp);
  if (strcmp(arg[3], "NULL") == 0)
    gammat = 0.5 * gamman;
  else
    gammat = utils::numeric(FLERR, arg[3], false, lmp);

  xmu = utils::numeric(FLERR, arg[4], false, lmp);
  dampflag = utils::inumeric(FLERR, arg[5], false, lmp);
  if (dampflag == 0) gammat = 0.0;

  if (kn < 0.0) error->all(FLERR, "Illegal pair_style {} Kn {}: must be >= 0", STYLE, arg[0]);
  if (kt < 0.0) error->all(FLERR, "Illegal pair_style {} Kt {}: must be >= 0", STYLE, arg[1]);
  if (gamman < 0.0)
    error->all(FLERR, "Illegal pair_style {} gamma_n {}: must be >= 0", STYLE, arg[2]);
  if (gammat < 0.0)
    error->all(FLERR, "Illegal pair_style {} gamma_t {}: must be >= 0", STYLE, arg[3]);
  if (xmu < 0.0 || xmu > 10000.0)
    error->all(FLERR, "Illegal pair_style {} mu0 {}: must be in [0, 10000]", STYLE, arg[4]);
  if (dampflag < 0 || dampflag > 1)
    error->all(FLERR, "Illegal pair_style {} dampflag {}: must be 0 or 1", STYLE, arg[5]);

  // optional keywords; a second pair_style command starts again from the defaults

  vc = std::numeric_limits<double>::infinity();
  limit_damping = 0;
  int iarg = 6;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "vc") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, std::string("pair_style ") + STYLE + " vc", error);
      if (strcmp(arg[iarg + 1], "inf") == 0)
        vc = std::numeric_limits<double>::infinity();
      else
        vc = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(vc >= 0.0))
        error->all(FLERR, "Illegal pair_style {} vc {}: must be >= 0 or inf", STYLE,
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "limit_damping") == 0) {
      limit_damping = 1;
      iarg++;
    } else
      error->all(FLERR, "Unknown pair_style {} keyword: {}", STYLE, arg[iarg]);
  }

  // convert Kn and Kt from pressure units to force/distance^2

  kn /= force->nktv2p;
  kt /= force->nktv2p;
}

/* ----------------------------------------------------------------------
   restart files: the stock settings, then limit_damping and vc
   (stock gran/h* do not store limit_damping)
------------------------------------------------------------------------- */

void PairGranHertzHistoryStribeck::write_restart_settings(FILE *fp)
{
  PairGranHertzHistory::write_restart_settings(fp);
  fwrite(&limit_damping, sizeof(int), 1, fp);
  fwrite(&vc, sizeof(double), 1, fp);
}

/* ---------------------------------------------------------------------- */

void PairGranHertzHistoryStribeck::read_restart_settings(FILE *fp)
{
  PairGranHertzHistory::read_restart_settings(fp);
  if (comm->me == 0) {
    utils::sfread(FLERR, &limit_damping, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &vc, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&limit_damping, 1, MPI_INT, 0, world);
  MPI_Bcast(&vc, 1, MPI_DOUBLE, 0, world);
}

/* ----------------------------------------------------------------------
   single() returns the elastic energy of the contact (stock returns 0) and, as stock,
   fforce and svector[0..9]; svector[10] = effective friction coefficient mu(vrel)
------------------------------------------------------------------------- */

double PairGranHertzHistoryStribeck::single(int i, int j, int /*itype*/, int /*jtype*/,
                                            double rsq,
                                            double /*factor_coul*/, double /*factor_lj*/,
                                            double &fforce)
{
  double radi,radj,radsum;

  double *radius = atom->radius;
  radi = radius[i];
  radj = radius[j];
  radsum = radi + radj;

  if (rsq >= radsum*radsum) {
    fforce = 0.0;
    for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
    return 0.0;
  }

  // the contact of compute(), without advancing the history

  const HertzSettings s = contact_settings();
  double **x = atom->x;
  Contact<double> c;
  contact_setup(s,i,j,x[i][0]-x[j][0],x[i][1]-x[j][1],x[i][2]-x[j][2],rsq,radsum,c);

  // shear history effects
  // neighprev = index of found neigh on previous call
  // search entire jnum list of neighbors of I for neighbor J
  // start from neighprev, since will typically be next neighbor
  // reset neighprev to 0 as necessary

  int jnum = list->numneigh[i];
  int *jlist = list->firstneigh[i];
  double *allshear = fix_history->firstvalue[i];

  for (int jj = 0; jj < jnum; jj++) {
    neighprev++;
    if (neighprev >= jnum) neighprev = 0;
    if (jlist[neighprev] == j) break;
  }

  double *shear = &allshear[3*neighprev];
  double s1 = shear[0], s2 = shear[1], s3 = shear[2];
  const double shrsq = contact_history<1>(s,c,0,s1,s2,s3);

  // tangential force, rescaled to the cap if needed (the history is left alone)

  contact_tangential<1,1>(s,c,s1,s2,s3);
  double fs = sqrt(c.fs1*c.fs1 + c.fs2*c.fs2 + c.fs3*c.fs3);
  if (fs > c.fn) {
    if (shrsq != 0.0) {
      c.fs1 *= c.fn/fs;
      c.fs2 *= c.fn/fs;
      c.fs3 *= c.fn/fs;
      fs *= c.fn/fs;
    } else c.fs1 = c.fs2 = c.fs3 = fs = 0.0;
  }

  // set force

  fforce = c.ccel;

  // set single_extra quantities; STRIBECK: svector[10] = mu(vrel)

  svector[0] = c.fs1;
  svector[1] = c.fs2;
  svector[2] = c.fs3;
  svector[3] = fs;
  svector[4] = c.vn1;
  svector[5] = c.vn2;
  svector[6] = c.vn3;
  svector[7] = c.vt1;
  svector[8] = c.vt2;
  svector[9] = c.vt3;
  svector[10] = stribeck_mu(xmu,vc,sqrt(c.vtr1*c.vtr1 + c.vtr2*c.vtr2 + c.vtr3*c.vtr3));

  // STRIBECK: return the elastic energy, as compute() tallies it

  return hertz_elastic_energy(kn,kt,c.polyhertz,radsum-c.r,shear);
}

/* ----------------------------------------------------------------------
   the settings, for computes and library callers: kn, kt (as used: divided by nktv2p),
   gamman, gammat, mu0, vc (doubles); limit_damping, freeze_group_bit (ints)
------------------------------------------------------------------------- */

void *PairGranHertzHistoryStribeck::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "kn") == 0) return (void *) &kn;
  if (strcmp(str, "kt") == 0) return (void *) &kt;
  if (strcmp(str, "gamman") == 0) return (void *) &gamman;
  if (strcmp(str, "gammat") == 0) return (void *) &gammat;
  if (strcmp(str, "mu0") == 0) return (void *) &xmu;
  if (strcmp(str, "vc") == 0) return (void *) &vc;
  if (strcmp(str, "limit_damping") == 0) return (void *) &limit_damping;          // an int
  if (strcmp(str, "freeze_group_bit") == 0) return (void *) &freeze_group_bit;    // an int
  return nullptr;
}
