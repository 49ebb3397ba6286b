// clang-format off
/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   gran/hertz/history/stribeck/omp: the compute() of stock PairGranHertzHistoryOMP
   (LAMMPS 4Feb2025, by Axel Kohlmeyer) running, on each thread, the kernel of the opt
   variant (eval_range()) over its share of the atoms, into its own force and torque
   arrays, with a contact buffer of its own.  That kernel adds the force and torque on I
   contact by contact, as the serial loop does: on one thread the results are those of
   gran/hertz/history/stribeck digit for digit; on more, the per-thread forces are summed
   in another order (round-off).  Special bonds or a fix rigid: the serial style's loop
   (compute_loop()) on each thread, as the opt variant falls back to it.
------------------------------------------------------------------------- */

#include "pair_gran_hertz_history_stribeck_omp.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"
#include "omp_compat.h"
#include "suffix.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairGranHertzHistoryStribeckOMP::PairGranHertzHistoryStribeckOMP(LAMMPS *lmp) :
  PairGranHertzHistoryStribeckOpt(lmp), ThrOMP(lmp, THR_PAIR), thread_buffers(nullptr),
  nthread_buffers(0)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ---------------------------------------------------------------------- */

PairGranHertzHistoryStribeckOMP::~PairGranHertzHistoryStribeckOMP()
{
  delete[] thread_buffers;
}

/* ---------------------------------------------------------------------- */

void PairGranHertzHistoryStribeckOMP::compute(int eflag, int vflag)
{
  ev_init(eflag,vflag);

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = list->inum;

  const int shearupdate = (update->setupflag) ? 0 : 1;

  update_rigid_masses();

  const bool exact = needs_exact_path();
  if (!exact && nthread_buffers < nthreads) {
    delete[] thread_buffers;
    thread_buffers = new Contacts[nthreads];
    nthread_buffers = nthreads;
  }

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag,vflag)
#endif
  {
    int ifrom, ito, tid;

    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    if (exact) {
      const int nlocal = atom->nlocal;
      const int newton_pair = force->newton_pair;
      compute_loop(ifrom, ito, shearupdate, thr->get_f(), thr->get_torque(),
                   [&](int i, int j, double evdwl, double fx, double fy, double fz,
                       double delx, double dely, double delz) {
                     tally_contact(i,j,nlocal,newton_pair,evdwl,fx,fy,fz,delx,dely,delz,thr);
                   });
    } else if (ito > ifrom) {
      eval_range(ifrom, ito, thr->get_f(), thr->get_torque(), thread_buffers[tid], thr);
    }

    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  } // end of omp parallel region
}

/* ---------------------------------------------------------------------- */

void PairGranHertzHistoryStribeckOMP::tally_contact(int i, int j, int nlocal, int newton_pair,
                                                    double evdwl, double fx, double fy,
                                                    double fz, double delx, double dely,
                                                    double delz, void *thr)
{
  ev_tally_xyz_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, delx, dely, delz,
                   static_cast<ThrData *>(thr));
}

/* ---------------------------------------------------------------------- */

double PairGranHertzHistoryStribeckOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairGranHertzHistoryStribeckOpt::memory_usage() + nthread_buffers * sizeof(Contacts);

  return bytes;
}
