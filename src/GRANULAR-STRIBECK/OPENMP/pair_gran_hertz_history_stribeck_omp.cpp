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
   (LAMMPS 4Feb2025, by Axel Kohlmeyer) running, on each thread, the loop of the serial
   style (compute_loop()) over its share of the atoms, into its own force and torque
   arrays.  Unlike stock's /omp loop, the force and torque on I are added contact by
   contact, as in the serial loop: on one thread the results are those of
   gran/hertz/history/stribeck digit for digit; on more, the per-thread forces are summed
   in another order (round-off).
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
  PairGranHertzHistoryStribeck(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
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

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag,vflag)
#endif
  {
    int ifrom, ito, tid;

    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    // the serial style's loop over this thread's atoms, into this thread's arrays

    const int nlocal = atom->nlocal;
    const int newton_pair = force->newton_pair;
    compute_loop(ifrom, ito, shearupdate, thr->get_f(), thr->get_torque(),
                 [&](int i, int j, double evdwl, double fx, double fy, double fz,
                     double delx, double dely, double delz) {
                   ev_tally_xyz_thr(this,i,j,nlocal,newton_pair,evdwl,0.0,fx,fy,fz,
                                    delx,dely,delz,thr);
                 });

    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  } // end of omp parallel region
}

/* ---------------------------------------------------------------------- */

double PairGranHertzHistoryStribeckOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairGranHertzHistoryStribeck::memory_usage();

  return bytes;
}
