/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix restart/exact: restart files during a run that a run continues digit for digit.

   The setup of a run that continues from a restart file (read_restart, run) is not neutral:
   it recomputes the forces from the full-step velocities (the run had them from the
   half-step ones), the granular pair styles cap the contact histories by those forces, and
   it sorts the atoms, wraps them into the box and builds new ghost and neighbour lists.
   This fix writes a restart file only at a step where the run has just done the last of
   these itself (reneighboured and sorted its atoms: the setup then rebuilds the same
   layout), saves the forces and torques of that step with it, and in the setup of the run
   that reads it puts back those forces and torques and the contact histories of the file.
   It never forces a reneighbouring (as the restart command does), so the run that writes
   the files is the run without them.

   fix ID group restart/exact N FILE [avoid M] [save FIXID]
     N      aim at a file every N steps (the first step >= the next multiple of N at which
            the run reneighboured and sorted, and that is not a multiple of M)
     FILE   written as FILE.part and renamed (a file is always whole)
     save   the global vector of fix FIXID (e.g. the running averages of a fix ave/time)
            at the step of the file is saved with it
   global vector: [1] the step of the file this run was read from (0: none), [2...] the
   values of FIXID saved with it
------------------------------------------------------------------------- */

#include "fix_restart_exact.h"
#include "gs_lammps_compat.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"
#include "write_restart.h"

#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;


/* ---------------------------------------------------------------------- */

FixRestartExact::FixRestartExact(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), every(0), avoid(0), next(0), last_nextsort(0), file(nullptr),
    idsave(nullptr), fsave(nullptr), nsave(0), ft(nullptr), saved_step(0), saved(nullptr),
    from(nullptr), restored(0), restored_step(0), ncontact_file(0.0)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix restart/exact", error);
  every = utils::bnumeric(FLERR, arg[3], false, lmp);
  if (every < 1) error->all(FLERR, "Fix restart/exact every {}: must be >= 1", every);
  file = utils::strdup(arg[4]);
  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "avoid") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix restart/exact avoid", error);
      avoid = utils::bnumeric(FLERR, arg[iarg + 1], false, lmp);
      if (avoid < 0) error->all(FLERR, "Fix restart/exact avoid {}: must be >= 0", avoid);
      iarg += 2;
    } else if (strcmp(arg[iarg], "save") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix restart/exact save", error);
      delete[] idsave;
      idsave = utils::strdup(arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown fix restart/exact keyword: {}", arg[iarg]);
  }
  if (!atom->torque_flag) error->all(FLERR, "Fix restart/exact requires atom attribute torque");
  if (idsave) {
    int ifix = modify->find_fix(idsave);
    if (ifix < 0) error->all(FLERR, "Fix restart/exact save: no fix {}", idsave);
    fsave = modify->fix[ifix];
    if (!fsave->vector_flag || fsave->size_vector < 1)
      error->all(FLERR, "Fix restart/exact save: fix {} has no global vector", idsave);
    nsave = fsave->size_vector;
  }

  restart_global = 1;
  restart_peratom = 1;
  vector_flag = 1;
  size_vector = 1 + nsave;
  global_freq = 1;
  extvector = 0;
  nevery = 1;
  maxexchange = 6;

  saved = new double[1 + nsave];
  for (int k = 0; k < 1 + nsave; k++) saved[k] = 0.0;
  from = new double[1 + nsave];
  for (int k = 0; k < 1 + nsave; k++) from[k] = 0.0;

  FixRestartExact::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 6; k++) ft[i][k] = 0.0;
}

/* ---------------------------------------------------------------------- */

FixRestartExact::~FixRestartExact()
{
  if (modify->find_fix(id) >= 0) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(ft);
  delete[] saved;
  delete[] from;
  delete[] file;
  delete[] idsave;
}

/* ---------------------------------------------------------------------- */

int FixRestartExact::setmask()
{
  // pre_force only for setup_pre_force (pre_force itself does nothing)
  return PRE_FORCE | END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixRestartExact::init()
{
  if (idsave) {
    int ifix = modify->find_fix(idsave);
    if (ifix < 0) error->all(FLERR, "Fix restart/exact save: no fix {}", idsave);
    fsave = modify->fix[ifix];
    if (fsave->size_vector != nsave)
      error->all(FLERR, "Fix restart/exact save: fix {} has {} values, not {}", idsave,
                 fsave->size_vector, nsave);
  }
}

/* ----------------------------------------------------------------------
   the contact histories of every neighbor history fix: save (after the setup's neighbour
   build, before its forces) or put back (after its forces)
------------------------------------------------------------------------- */

void FixRestartExact::history(bool save)
{
  size_t nf = 0, nv = 0;
  if (save) hflag.clear(), hvalue.clear();
  for (int ifix = 0; ifix < modify->nfix; ifix++) {
    if (strcmp(modify->fix[ifix]->style, "NEIGH_HISTORY") != 0) continue;
    auto *fh = dynamic_cast<FixNeighHistory *>(modify->fix[ifix]);
    if (!fh || !fh->pair || !fh->pair->list) continue;
    NeighList *list = fh->pair->list;
    const int dnum = GSCompat::neigh_history_dnum(fh);
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int jnum = list->numneigh[i];
      for (int jj = 0; jj < jnum; jj++) {
        if (save) {
          hflag.push_back(fh->firstflag[i][jj]);
          for (int d = 0; d < dnum; d++) hvalue.push_back(fh->firstvalue[i][dnum * jj + d]);
        } else {
          if (nf >= hflag.size() || nv + dnum > hvalue.size())
            error->one(FLERR, "Fix restart/exact: the neighbour list changed during the setup");
          fh->firstflag[i][jj] = hflag[nf++];
          for (int d = 0; d < dnum; d++) fh->firstvalue[i][dnum * jj + d] = hvalue[nv++];
        }
      }
    }
  }
  if (!save && (nf != hflag.size() || nv != hvalue.size()))
    error->one(FLERR, "Fix restart/exact: the neighbour list changed during the setup");
}

/* ---------------------------------------------------------------------- */

double FixRestartExact::ncontacts()
{
  double n = 0.0, all = 0.0;
  for (int ifix = 0; ifix < modify->nfix; ifix++) {
    if (strcmp(modify->fix[ifix]->style, "NEIGH_HISTORY") != 0) continue;
    auto *fh = dynamic_cast<FixNeighHistory *>(modify->fix[ifix]);
    if (!fh || !fh->pair || !fh->pair->list || !fh->firstflag) continue;
    NeighList *list = fh->pair->list;
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      for (int jj = 0; jj < list->numneigh[i]; jj++) n += fh->firstflag[i][jj] ? 1.0 : 0.0;
    }
  }
  MPI_Allreduce(&n, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

void FixRestartExact::setup_pre_force(int /*vflag*/)
{
  if (!restored) return;
  // the contacts of the file must be there: a history fix whose ID differs from the one of
  // the run that wrote the file (NEIGH_HISTORY_HH<n>, n counts the granular pair styles
  // created before) does not take up the histories of the file, and starts from none
  const double n = ncontacts();
  if (n != ncontact_file)
    error->all(FLERR,
               "Fix restart/exact: {:.0f} contacts with a history after reading the restart "
               "file, which has {:.0f}: its contact histories were not taken up (see the "
               "'Unused restart file' lines: the granular pair style must be created in the "
               "order of the run that wrote the file)",
               n, ncontact_file);
  history(true);
}

/* ----------------------------------------------------------------------
   after the setup's forces (and after every fix defined before this one): the forces,
   torques and contact histories of the restart file, if this run was read from one
------------------------------------------------------------------------- */

void FixRestartExact::setup(int /*vflag*/)
{
  if (restored) {
    if (update->ntimestep != restored_step)
      error->all(FLERR,
                 "Fix restart/exact: the restart file is of step {}, the run starts at step {}",
                 restored_step, update->ntimestep);
    double **f = atom->f;
    double **torque = atom->torque;
    for (int i = 0; i < atom->nlocal; i++) {
      f[i][0] = ft[i][0];
      f[i][1] = ft[i][1];
      f[i][2] = ft[i][2];
      torque[i][0] = ft[i][3];
      torque[i][1] = ft[i][4];
      torque[i][2] = ft[i][5];
    }
    // the setup's pair compute capped the contact histories by its forces: back to
    // what they were after its neighbour build (the histories of the file)
    history(false);
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "fix restart/exact: continuing at step {} with the forces, torques and "
                     "{} contact histories of the restart file\n",
                     restored_step, hflag.size());
    restored = 0;
  }
  last_nextsort = atom->nextsort;
  next = (update->ntimestep / every + 1) * every;
}

/* ---------------------------------------------------------------------- */

void FixRestartExact::end_of_step()
{
  const bigint step = update->ntimestep;
  const bool sorted = atom->sortfreq == 0 || atom->nextsort != last_nextsort;
  last_nextsort = atom->nextsort;
  if (step < next) return;
  if (neighbor->lastcall != step || !sorted) return;
  if (avoid > 0 && step % avoid == 0) return;
  write_file();
  next = (step / every + 1) * every;
}

/* ---------------------------------------------------------------------- */

void FixRestartExact::write_file()
{
  double **f = atom->f;
  double **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    ft[i][0] = f[i][0];
    ft[i][1] = f[i][1];
    ft[i][2] = f[i][2];
    ft[i][3] = torque[i][0];
    ft[i][4] = torque[i][1];
    ft[i][5] = torque[i][2];
  }
  saved_step = update->ntimestep;
  ncontact_file = ncontacts();
  for (int k = 0; k < nsave; k++) saved[k] = fsave->compute_vector(k);

  std::string part = std::string(file) + ".part";
  WriteRestart writer(lmp);
  GSCompat::restart_options_single_file(writer);
  writer.write(part);
  if (comm->me == 0 && rename(part.c_str(), file) != 0)
    error->one(FLERR, "Fix restart/exact: cannot rename {} to {}: {}", part, file,
               utils::getsyserror());
  MPI_Barrier(world);
}

/* ---------------------------------------------------------------------- */

double FixRestartExact::compute_vector(int n)
{
  if (n == 0) return (double) restored_step;
  return from[n - 1];
}

/* ----------------------------------------------------------------------
   global state: number of saved values, the step of the file, the saved values
------------------------------------------------------------------------- */

void FixRestartExact::write_restart(FILE *fp)
{
  int n = 3 + nsave;
  double *list = new double[n];
  list[0] = nsave;
  list[1] = (double) saved_step;
  list[2] = ncontact_file;
  for (int k = 0; k < nsave; k++) list[3 + k] = saved[k];
  if (comm->me == 0) {
    int size = n * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), n, fp);
  }
  delete[] list;
}

void FixRestartExact::restart(char *buf)
{
  auto *list = (double *) buf;
  int n = static_cast<int>(list[0]);
  if (n != nsave)
    error->all(FLERR, "Fix restart/exact: the restart file saved {} values, this fix saves {}",
               n, nsave);
  restored_step = static_cast<bigint>(list[1]);
  ncontact_file = list[2];
  for (int k = 0; k < nsave; k++) from[k] = list[3 + k];
  restored = 1;
}

/* ---------------------------------------------------------------------- */

void FixRestartExact::grow_arrays(int nmax)
{
  memory->grow(ft, nmax, 6, "restart/exact:ft");
}

void FixRestartExact::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < 6; k++) ft[j][k] = ft[i][k];
}

int FixRestartExact::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < 6; k++) buf[k] = ft[i][k];
  return 6;
}

int FixRestartExact::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < 6; k++) ft[nlocal][k] = buf[k];
  return 6;
}

int FixRestartExact::pack_restart(int i, double *buf)
{
  // pack buf[0] this way because other fixes unpack it
  buf[0] = 7;
  for (int k = 0; k < 6; k++) buf[1 + k] = ft[i][k];
  return 7;
}

void FixRestartExact::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  // skip to the Nth set of extra values
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < 6; k++) ft[nlocal][k] = extra[nlocal][m++];
}

int FixRestartExact::size_restart(int /*nlocal*/)
{
  return 7;
}

int FixRestartExact::maxsize_restart()
{
  return 7;
}
