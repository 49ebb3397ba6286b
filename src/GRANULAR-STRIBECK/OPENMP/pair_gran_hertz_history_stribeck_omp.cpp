// clang-format off
/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   gran/hertz/history/stribeck/omp: stock PairGranHertzHistoryOMP (LAMMPS 4Feb2025, by
   Axel Kohlmeyer) with the contact of hertz_stribeck_contact.h.  Unlike stock, the force
   and torque on I are added contact by contact, as in the serial compute(): on one thread
   the results are those of gran/hertz/history/stribeck digit for digit; on more, the
   per-thread forces are summed in another order (round-off).
------------------------------------------------------------------------- */

#include "pair_gran_hertz_history_stribeck_omp.h"
#include "gs_lammps_compat.h"

#include "atom.h"
#include "comm.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "omp_compat.h"
#include "suffix.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace GranularStribeck;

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

  // update rigid body info for owned & ghost atoms if using FixRigid masses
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

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag,vflag)
#endif
  {
    int ifrom, ito, tid;

    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    if (evflag) {
      if (shearupdate) {
        if (force->newton_pair) eval<1,1,1>(ifrom, ito, thr);
        else eval<1,1,0>(ifrom, ito, thr);
      } else {
        if (force->newton_pair) eval<1,0,1>(ifrom, ito, thr);
        else eval<1,0,0>(ifrom, ito, thr);
      }
    } else {
      if (shearupdate) {
        if (force->newton_pair) eval<0,1,1>(ifrom, ito, thr);
        else eval<0,1,0>(ifrom, ito, thr);
      } else {
        if (force->newton_pair) eval<0,0,1>(ifrom, ito, thr);
        else eval<0,0,0>(ifrom, ito, thr);
      }
    }

    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  } // end of omp parallel region
}

template <int EVFLAG, int SHEARUPDATE, int NEWTON_PAIR>
void PairGranHertzHistoryStribeckOMP::eval(int iifrom, int iito, ThrData * const thr)
{
  int i,j,ii,jj,jnum;
  double xtmp,ytmp,ztmp,delx,dely,delz,fx,fy,fz;
  double radi,radj,radsum,rsq,factor_lj,evdwl;
  int *ilist,*jlist,*numneigh,**firstneigh;
  int *touch,**firsttouch;
  double *shear,*allshear,**firstshear;

  const double * const * const x = atom->x;
  const double * const radius = atom->radius;
  double * const * const f = thr->get_f();
  double * const * const torque = thr->get_torque();
  const int nlocal = atom->nlocal;
  const double * const special_lj = force->special_lj;
  const HertzSettings s = contact_settings();
  evdwl = 0.0;

  ilist = list->ilist;
  numneigh = list->numneigh;
  firstneigh = list->firstneigh;
  firsttouch = fix_history->firstflag;
  firstshear = fix_history->firstvalue;

  // loop over neighbors of my atoms

  for (ii = iifrom; ii < iito; ++ii) {

    i = ilist[ii];
    xtmp = x[i][0];
    ytmp = x[i][1];
    ztmp = x[i][2];
    radi = radius[i];
    touch = firsttouch[i];
    allshear = firstshear[i];
    jlist = firstneigh[i];
    jnum = numneigh[i];

    for (jj = 0; jj < jnum; jj++) {
      j = jlist[jj];
      factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;

      if (factor_lj == 0) continue;

      delx = xtmp - x[j][0];
      dely = ytmp - x[j][1];
      delz = ztmp - x[j][2];
      rsq = delx*delx + dely*dely + delz*delz;
      radj = radius[j];
      radsum = radi + radj;

      if (rsq >= radsum*radsum) {

        // unset non-touching neighbors

        touch[jj] = 0;
        shear = &allshear[3*jj];
        shear[0] = 0.0;
        shear[1] = 0.0;
        shear[2] = 0.0;

      } else {

        // the contact of the serial compute(), force and torque into this thread's arrays

        Contact<double> c;
        contact_setup(s,i,j,delx,dely,delz,rsq,radsum,c);
        touch[jj] = 1;
        shear = &allshear[3*jj];
        contact_apply(s,i,j,SHEARUPDATE,NEWTON_PAIR,nlocal,factor_lj,shear,c,f,torque,
                      fx,fy,fz);

        if (EVFLAG) {
          if (eflag_either)
            evdwl = factor_lj * hertz_elastic_energy(s.kn,s.kt,c.polyhertz,radsum-c.r,shear);
          ev_tally_xyz_thr(this,i,j,nlocal,NEWTON_PAIR,
                           evdwl,0.0,fx,fy,fz,delx,dely,delz,thr);
        }
      }
    }
  }
}

/* ---------------------------------------------------------------------- */

double PairGranHertzHistoryStribeckOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairGranHertzHistoryStribeck::memory_usage();

  return bytes;
}
