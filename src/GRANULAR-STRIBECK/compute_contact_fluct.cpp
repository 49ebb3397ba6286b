/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   contact numbers as in compute contact/atom (GRANULAR package), reduced over the group:
   mean contact number Z, its spread over the atoms and the rattler fraction of this step.
   Stateless: the fluctuation xi_Z of Z over time is left to fix ave/time (see its page).
------------------------------------------------------------------------- */

#include "compute_contact_fluct.h"
#include "gs_lammps_compat.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeContactFluct::ComputeContactFluct(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), list(nullptr), contact(nullptr)
{
  if (narg > 3) error->all(FLERR, "Unknown compute contact/fluct keyword: {}", arg[3]);

  vector_flag = 1;
  size_vector = 3;
  extvector = 0;
  comm_reverse = 1;

  nmax = 0;
  vector = new double[size_vector];
  for (int m = 0; m < size_vector; m++) vector[m] = 0.0;

  // error checks

  if (!atom->radius_flag) error->all(FLERR, "Compute contact/fluct requires atom attribute radius");
}

/* ---------------------------------------------------------------------- */

ComputeContactFluct::~ComputeContactFluct()
{
  memory->destroy(contact);
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeContactFluct::init()
{
  if (force->pair == nullptr)
    error->all(FLERR, "Compute contact/fluct requires a pair style be defined");

  // need an occasional neighbor list

  GSCompat::request_neighbors(neighbor, this, instance_me,
                              GSCompat::NEIGH_SIZE | GSCompat::NEIGH_OCCASIONAL);
}

/* ---------------------------------------------------------------------- */

void ComputeContactFluct::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   vector[0] = Z, mean contact number of the group atoms
   vector[1] = population standard deviation of their contact numbers
   vector[2] = fraction of rattlers (fewer than 2 contacts)
   all three are of the current configuration only
------------------------------------------------------------------------- */

void ComputeContactFluct::compute_vector()
{
  int i, j, ii, jj, inum, jnum;
  double xtmp, ytmp, ztmp, delx, dely, delz, rsq;
  double radi, radsum, radsumsq;
  int *ilist, *jlist, *numneigh, **firstneigh;

  invoked_vector = update->ntimestep;

  // grow contact array if necessary

  if (atom->nmax > nmax) {
    memory->destroy(contact);
    nmax = atom->nmax;
    memory->create(contact, nmax, "contact/fluct:contact");
  }

  // invoke neighbor list (will copy or build if necessary)

  neighbor->build_one(list);

  inum = list->inum;
  ilist = list->ilist;
  numneigh = list->numneigh;
  firstneigh = list->firstneigh;

  // number of contacts of each atom in group, with any atom
  // contact if distance <= sum of radii, as in compute contact/atom
  // tally for both I and J

  double **x = atom->x;
  double *radius = atom->radius;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  int nall = nlocal + atom->nghost;
  bool update_i_flag, update_j_flag;

  for (i = 0; i < nall; i++) contact[i] = 0.0;

  for (ii = 0; ii < inum; ii++) {
    i = ilist[ii];
    xtmp = x[i][0];
    ytmp = x[i][1];
    ztmp = x[i][2];
    radi = radius[i];
    jlist = firstneigh[i];
    jnum = numneigh[i];

    for (jj = 0; jj < jnum; jj++) {
      j = jlist[jj];
      j &= NEIGHMASK;

      update_i_flag = mask[i] & groupbit;
      update_j_flag = mask[j] & groupbit;
      if (!update_i_flag && !update_j_flag) continue;

      delx = xtmp - x[j][0];
      dely = ytmp - x[j][1];
      delz = ztmp - x[j][2];
      rsq = delx * delx + dely * dely + delz * delz;
      radsum = radi + radius[j];
      radsumsq = radsum * radsum;
      if (rsq <= radsumsq) {
        if (update_i_flag) contact[i] += 1.0;
        if (update_j_flag) contact[j] += 1.0;
      }
    }
  }

  // communicate ghost atom counts between neighbor procs if necessary

  if (force->newton_pair) GSCompat::reverse_comm(comm, this);

  // reduce over the group: count, sum, sum of squares, rattlers
  // contact numbers are small integers, so these sums are exact

  double one[4] = {0.0, 0.0, 0.0, 0.0};
  double all[4];
  for (i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      one[0] += 1.0;
      one[1] += contact[i];
      one[2] += contact[i] * contact[i];
      if (contact[i] < 2.0) one[3] += 1.0;
    }
  MPI_Allreduce(one, all, 4, MPI_DOUBLE, MPI_SUM, world);

  if (all[0] == 0.0)
    error->all(FLERR, "Compute contact/fluct {}: group {} has no atoms", id, group->names[igroup]);

  const double z = all[1] / all[0];
  vector[0] = z;
  vector[1] = sqrt(std::max(all[2] / all[0] - z * z, 0.0));
  vector[2] = all[3] / all[0];
}

/* ---------------------------------------------------------------------- */

int ComputeContactFluct::pack_reverse_comm(int n, int first, double *buf)
{
  int i, m, last;

  m = 0;
  last = first + n;
  for (i = first; i < last; i++) buf[m++] = contact[i];
  return m;
}

/* ---------------------------------------------------------------------- */

void ComputeContactFluct::unpack_reverse_comm(int n, int *list, double *buf)
{
  int i, j, m;

  m = 0;
  for (i = 0; i < n; i++) {
    j = list[i];
    contact[j] += buf[m++];
  }
}

/* ----------------------------------------------------------------------
   memory usage of local atom-based array
------------------------------------------------------------------------- */

double ComputeContactFluct::memory_usage()
{
  double bytes = (double) nmax * sizeof(double);
  return bytes;
}
