/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   every N steps (and at the start of a run): the atoms are all there and finite, and, on
   every nlimit-th of these checks, the timestep is at most factor times the limit of a
   compute dt/granular; an error otherwise.
   Defined before the fixes that sample the run (fix ave/time), it speaks first.
------------------------------------------------------------------------- */

#include "fix_dt_check.h"
#include "gs_lammps_compat.h"

#include "atom.h"
#include "compute.h"
#include "error.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixDtCheck::FixDtCheck(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), idcompute(nullptr), compute(nullptr), factor(1.0), limit(0.0),
    natoms0(0), nlimit(1), ncheck(0)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix dt/check", error);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0) error->all(FLERR, "Fix dt/check N {}: must be > 0", nevery);
  if (!utils::strmatch(arg[4], "^c_"))
    error->all(FLERR, "Fix dt/check {}: expected c_ID of a compute dt/granular", arg[4]);
  idcompute = utils::strdup(arg[4] + 2);

  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "factor") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix dt/check factor", error);
      factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(factor > 0.0)) error->all(FLERR, "Fix dt/check factor {}: must be > 0", factor);
      iarg += 2;
    } else if (strcmp(arg[iarg], "limit") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix dt/check limit", error);
      nlimit = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nlimit < 1) error->all(FLERR, "Fix dt/check limit {}: must be >= 1", nlimit);
      iarg += 2;
    } else
      error->all(FLERR, "Fix dt/check: unknown keyword {}", arg[iarg]);
  }

  scalar_flag = 1;
  global_freq = nevery;
  extscalar = 0;
}

/* ---------------------------------------------------------------------- */

FixDtCheck::~FixDtCheck()
{
  delete[] idcompute;
}

/* ---------------------------------------------------------------------- */

int FixDtCheck::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixDtCheck::init()
{
  compute = GSCompat::compute_by_id(modify, idcompute);
  if (!compute) error->all(FLERR, "Fix dt/check: compute {} does not exist", idcompute);
  if (strcmp(compute->style, "dt/granular") != 0)
    error->all(FLERR, "Fix dt/check: compute {} is of style {}, not dt/granular", idcompute,
               compute->style);
}

/* ---------------------------------------------------------------------- */

void FixDtCheck::setup(int /*vflag*/)
{
  natoms0 = atom->natoms;
  ncheck = 0;
  check();
}

/* ---------------------------------------------------------------------- */

void FixDtCheck::end_of_step()
{
  check();
}

/* ---------------------------------------------------------------------- */

// the time unit of a units style (LAMMPS doc units.rst), for the messages

static const char *time_unit(const char *units)
{
  if (strcmp(units, "lj") == 0) return "tau";
  if (strcmp(units, "real") == 0 || strcmp(units, "electron") == 0) return "fs";
  if (strcmp(units, "metal") == 0) return "ps";
  if (strcmp(units, "micro") == 0) return "us";
  if (strcmp(units, "nano") == 0) return "ns";
  return "s";    // si, cgs
}

void FixDtCheck::check()
{
  const double dt = update->dt;
  const char *tu = time_unit(update->unit_style);
  const bigint step = update->ntimestep;

  bigint nlocal = atom->nlocal, natoms;
  MPI_Allreduce(&nlocal, &natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (natoms != natoms0) {
    if (limit > 0.0)
      error->all(FLERR,
                 "Lost atoms at step {}: {} of {} left; timestep {:.6g} {}, {:.3g} x the "
                 "stable limit {:.6g} {} of compute {} at the last check",
                 step, natoms, natoms0, dt, tu, dt / limit, limit, tu, idcompute);
    error->all(FLERR, "Lost atoms at step {}: {} of {} left; timestep {:.6g} {}", step, natoms,
               natoms0, dt, tu);
  }

  double **x = atom->x;
  double **v = atom->v;
  tagint *tag = atom->tag;
  tagint bad = 0, anybad;
  for (int i = 0; i < atom->nlocal && !bad; i++)
    for (int d = 0; d < 3; d++)
      if (!std::isfinite(x[i][d]) || !std::isfinite(v[i][d])) bad = tag[i];
  MPI_Allreduce(&bad, &anybad, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (anybad)
    error->all(FLERR,
               "Atom {} has a non-finite position or velocity at step {}; timestep {:.6g} {}, "
               "stable limit {:.6g} {} of compute {} at the last check",
               anybad, step, dt, tu, limit, tu, idcompute);

  // the limit on every nlimit-th check, the first of a run included

  if (ncheck++ % nlimit) return;
  modify->clearstep_compute();
  if (!(compute->invoked_flag & Compute::INVOKED_SCALAR)) {
    compute->compute_scalar();
    compute->invoked_flag |= Compute::INVOKED_SCALAR;
  }
  limit = compute->scalar;
  if (dt > factor * limit) {
    if (!(compute->invoked_flag & Compute::INVOKED_VECTOR)) {
      compute->compute_vector();
      compute->invoked_flag |= Compute::INVOKED_VECTOR;
    }
    const double *info = compute->vector;
    error->all(FLERR,
               "Timestep {:.6g} {} exceeds {} x the stable limit {:.6g} {} of compute {} at "
               "step {} ({:.3g} x; damping part {:.4g} {}, elastic part {:.4g} {}, grain {} "
               "with {} contacts, largest overlap {:.4g}): lower the timestep",
               dt, tu, factor, limit, tu, idcompute, step, dt / limit, info[1], tu, info[2], tu,
               (tagint) info[4], (int) info[5], info[6]);
  }
}

/* ---------------------------------------------------------------------- */

double FixDtCheck::compute_scalar()
{
  return (limit > 0.0) ? update->dt / limit : 0.0;
}
