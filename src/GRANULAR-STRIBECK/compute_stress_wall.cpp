/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   wall stresses of a sheared packing between walls made of grains: the pair forces
   (normal and tangential) that atoms outside the group exert on the group, summed and
   divided by the x-y cross-section; pair forces are evaluated with Pair::single() over a
   half neighbor list, as in compute pair/local
------------------------------------------------------------------------- */

#include "compute_stress_wall.h"
#include "gs_lammps_compat.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeStressWall::ComputeStressWall(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), side(AUTO), nz(0), list(nullptr), pair(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "side") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute stress/wall side", error);
      if (strcmp(arg[iarg + 1], "auto") == 0)
        side = AUTO;
      else if (strcmp(arg[iarg + 1], "lower") == 0)
        side = LOWER;
      else if (strcmp(arg[iarg + 1], "upper") == 0)
        side = UPPER;
      else
        error->all(FLERR, "Unknown compute stress/wall side: {} (auto, lower or upper)",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown compute stress/wall keyword: {}", arg[iarg]);
  }

  vector_flag = 1;
  size_vector = 6;
  extvector = -1;
  extlist = new int[size_vector]{0, 0, 0, 1, 1, 1};    // stresses intensive, forces extensive

  vector = new double[size_vector];
  for (int m = 0; m < size_vector; m++) vector[m] = 0.0;

  if (!atom->radius_flag) error->all(FLERR, "Compute stress/wall requires atom attribute radius");
}

/* ---------------------------------------------------------------------- */

ComputeStressWall::~ComputeStressWall()
{
  delete[] vector;
  delete[] extlist;
}

/* ---------------------------------------------------------------------- */

void ComputeStressWall::init()
{
  if (!domain->xperiodic || !domain->yperiodic)
    error->all(FLERR, "Compute stress/wall requires a box periodic in x and y");

  // the force on i of a gran/h* pair is fforce*del + svector[0..2] (normal + tangential);
  // other styles store other quantities in svector

  pair = force->pair_match("^gran/h", 0);
  if (!pair || pair != force->pair)
    error->all(FLERR,
               "Compute stress/wall requires pair style gran/hooke, gran/hooke/history, "
               "gran/hertz/history or gran/hertz/history/stribeck (not a pair hybrid sub-style)");
  if (!pair->single_enable || pair->single_extra < 3)
    error->all(FLERR, "Pair style {} does not support compute stress/wall", force->pair_style);

  // need an occasional half neighbor list, requested like the pair style's list so that it
  // is a copy of it: single() looks up the shear history of I,J in the pair's list, so the
  // pairs must be stored the same way round (gran/hooke alone stores no history)

  int neighflags = GSCompat::NEIGH_SIZE | GSCompat::NEIGH_OCCASIONAL;
  if (!utils::strmatch(force->pair_style, "^gran/hooke") ||
      utils::strmatch(force->pair_style, "^gran/hooke/history"))
    neighflags |= GSCompat::NEIGH_HISTORY;
  GSCompat::request_neighbors(neighbor, this, instance_me, neighflags);

  // which side of the packing the wall is on: fixed for the whole run

  nz = outward_normal();
}

/* ---------------------------------------------------------------------- */

void ComputeStressWall::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   n_z = +1 for a wall above the packing, -1 below; with side auto, from the mean z
   of the group atoms and the mean z of all other atoms when a run starts (init())
------------------------------------------------------------------------- */

int ComputeStressWall::outward_normal()
{
  if (side == UPPER) return 1;
  if (side == LOWER) return -1;

  double **x = atom->x;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;

  double one[4] = {0.0, 0.0, 0.0, 0.0};
  double all[4];
  for (int i = 0; i < nlocal; i++) {
    if (mask[i] & groupbit) {
      one[0] += 1.0;
      one[1] += x[i][2];
    } else {
      one[2] += 1.0;
      one[3] += x[i][2];
    }
  }
  MPI_Allreduce(one, all, 4, MPI_DOUBLE, MPI_SUM, world);

  if (all[0] == 0.0 || all[2] == 0.0)
    error->all(FLERR,
               "Compute stress/wall {} side auto needs atoms in and outside group {}: "
               "use side lower or upper",
               id, group->names[igroup]);
  const double zwall = all[1] / all[0];
  const double zrest = all[3] / all[2];
  if (zwall == zrest)
    error->all(FLERR,
               "Compute stress/wall {}: group {} is neither above nor below the other "
               "atoms (same mean z): use side lower or upper",
               id, group->names[igroup]);
  return (zwall > zrest) ? 1 : -1;
}

/* ----------------------------------------------------------------------
   vector[0..2] = sigma_xz, sigma_yz, sigma_zz = -n_z*Fx/A, -n_z*Fy/A, n_z*Fz/A
   vector[3..5] = Fx, Fy, Fz: pair force on the group atoms from atoms outside it
   A = Lx*Ly; sigma_zz > 0 for a compressed packing and sigma_xz > 0 for the walls
   dragged along +x (upper) and -x (lower), on either wall
------------------------------------------------------------------------- */

void ComputeStressWall::compute_vector()
{
  int i, j, ii, jj, inum, jnum, itype, jtype;
  double xtmp, ytmp, ztmp, delx, dely, delz;
  double rsq, radsum, fpair, factor_coul, factor_lj, sign;
  int *ilist, *jlist, *numneigh, **firstneigh;
  bool iwall, jwall;

  invoked_vector = update->ntimestep;

  // invoke half neighbor list (will copy or build if necessary)

  neighbor->build_one(list);

  inum = list->inum;
  ilist = list->ilist;
  numneigh = list->numneigh;
  firstneigh = list->firstneigh;

  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  double *special_coul = force->special_coul;
  double *special_lj = force->special_lj;
  int newton_pair = force->newton_pair;
  double *svector = pair->svector;

  // loop over neighbors of my atoms
  // only pairs with exactly one atom in the group (no wall-wall pairs)
  // each such pair is tallied once over all procs:
  //   newton on: the half list stores it once, tally it even if the wall atom is a ghost
  //   newton off and J = ghost: the pair is stored by both procs, the owner of the wall
  //     atom tallies it, so skip it here unless I is the wall atom

  double one[3] = {0.0, 0.0, 0.0};

  for (ii = 0; ii < inum; ii++) {
    i = ilist[ii];
    iwall = mask[i] & groupbit;
    xtmp = x[i][0];
    ytmp = x[i][1];
    ztmp = x[i][2];
    itype = type[i];
    jlist = firstneigh[i];
    jnum = numneigh[i];

    for (jj = 0; jj < jnum; jj++) {
      j = jlist[jj];
      factor_lj = special_lj[sbmask(j)];
      factor_coul = special_coul[sbmask(j)];
      j &= NEIGHMASK;

      if (factor_lj == 0.0) continue;
      jwall = mask[j] & groupbit;
      if (iwall == jwall) continue;
      if (!newton_pair && j >= nlocal && !iwall) continue;

      delx = xtmp - x[j][0];
      dely = ytmp - x[j][1];
      delz = ztmp - x[j][2];
      rsq = delx * delx + dely * dely + delz * delz;
      radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) continue;

      // force on I = fforce*del + tangential force svector[0..2], on J the opposite

      jtype = type[j];
      pair->single(i, j, itype, jtype, rsq, factor_coul, factor_lj, fpair);
      sign = iwall ? factor_lj : -factor_lj;
      one[0] += sign * (delx * fpair + svector[0]);
      one[1] += sign * (dely * fpair + svector[1]);
      one[2] += sign * (delz * fpair + svector[2]);
    }
  }

  double all[3];
  MPI_Allreduce(one, all, 3, MPI_DOUBLE, MPI_SUM, world);

  const double area = domain->xprd * domain->yprd;
  vector[0] = -nz * all[0] / area;
  vector[1] = -nz * all[1] / area;
  vector[2] = nz * all[2] / area;
  vector[3] = all[0];
  vector[4] = all[1];
  vector[5] = all[2];
}
