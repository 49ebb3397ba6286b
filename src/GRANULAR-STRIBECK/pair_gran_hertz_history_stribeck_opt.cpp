// clang-format off
/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   gran/hertz/history/stribeck/opt: the compute() of gran/hertz/history/stribeck
   (= stock gran/hertz/history at vc inf), specialised in the manner of the OPT package
   (pair_lj_cut_opt.cpp).  Every force, torque and history value is computed with the
   same floating-point operations in the same order as the exact path, so results agree
   digit for digit; what is saved is work whose result is not used or already known:

   - templates on newton_pair, evflag, gamma_t != 0, vc < inf, fix freeze present;
   - neighbours are sorted into touching / not touching in a branch-free first pass;
     the slots of non-touching neighbours are only written when they still carry a
     contact (touch set), since FixNeighHistory::post_neighbor() and this loop keep
     touch == 0 => history == 0 (stock rewrites zeros on every step)
   - no sqrt for |shear| (only "!= 0" is used), none for the sliding speed unless
     v_T may exceed Vc, none for |F_T| unless |F_T|^2 is within 1e-14 of the cap^2
     or above it: then the decision and the rescaling are the stock ones
   - force and torque on I summed in registers, in the order of the stock loop
   - flat, restrict-qualified per-atom arrays
   Systems with special bonds (atom->molecular) or a fix rigid use the exact compute().
------------------------------------------------------------------------- */

#include "pair_gran_hertz_history_stribeck_opt.h"

#include "atom.h"
#include "comm.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "stribeck_friction.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using GranularStribeck::hertz_elastic_energy;
using GranularStribeck::stribeck_mu;

// |F_T|^2 <= CAPMARGIN * fn^2 proves |F_T| <= fn for the correctly rounded sqrt of the
// stock loop (the rounding of fn*fn, the product and the sqrt are each < 1.2e-16);
// likewise v_T^2 <= CAPMARGIN * Vc^2 proves v_T <= Vc.  Below TINY the squares lose
// relative precision (subnormals): then the stock computation is done.

static constexpr double CAPMARGIN = 1.0 - 1.0e-14;
static constexpr double TINY = 1.0e-290;

/* ---------------------------------------------------------------------- */

PairGranHertzHistoryStribeckOpt::PairGranHertzHistoryStribeckOpt(LAMMPS *lmp) :
  PairGranHertzHistoryStribeck(lmp), maxcontact(0), cslot(nullptr), cbuf(nullptr)
{
}

/* ---------------------------------------------------------------------- */

PairGranHertzHistoryStribeckOpt::~PairGranHertzHistoryStribeckOpt()
{
  if (copymode) return;
  memory->destroy(cslot);
  memory->destroy(cbuf);
}

/* ---------------------------------------------------------------------- */

void PairGranHertzHistoryStribeckOpt::compute(int eflag, int vflag)
{
  // special bonds scale or skip pairs, fix rigid replaces masses by body masses: the exact
  // path handles both

  if (atom->molecular != Atom::ATOMIC || fix_rigid) {
    PairGranHertzHistoryStribeck::compute(eflag, vflag);
    return;
  }

  ev_init(eflag, vflag);

  if (list->inum == 0) return;

  const int tdamp = (gammat != 0.0);
  const int stribeck = !(std::isinf(vc) && vc > 0.0);
  if (force->newton_pair) {
    if (evflag) {
      if (tdamp) stribeck ? eval_freeze<1,1,1,1>() : eval_freeze<1,1,1,0>();
      else stribeck ? eval_freeze<1,1,0,1>() : eval_freeze<1,1,0,0>();
    } else {
      if (tdamp) stribeck ? eval_freeze<1,0,1,1>() : eval_freeze<1,0,1,0>();
      else stribeck ? eval_freeze<1,0,0,1>() : eval_freeze<1,0,0,0>();
    }
  } else {
    if (evflag) {
      if (tdamp) stribeck ? eval_freeze<0,1,1,1>() : eval_freeze<0,1,1,0>();
      else stribeck ? eval_freeze<0,1,0,1>() : eval_freeze<0,1,0,0>();
    } else {
      if (tdamp) stribeck ? eval_freeze<0,0,1,1>() : eval_freeze<0,0,1,0>();
      else stribeck ? eval_freeze<0,0,0,1>() : eval_freeze<0,0,0,0>();
    }
  }
}

/* ---------------------------------------------------------------------- */

template <int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
void PairGranHertzHistoryStribeckOpt::eval_freeze()
{
  if (freeze_group_bit) eval<NEWTON_PAIR,EVFLAG,TDAMP,STRIBECK,1>();
  else eval<NEWTON_PAIR,EVFLAG,TDAMP,STRIBECK,0>();
}

/* ---------------------------------------------------------------------- */

template <int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK, int FREEZE>
void PairGranHertzHistoryStribeckOpt::eval()
{
  const double *_noalias const x = atom->x[0];
  const double *_noalias const v = atom->v[0];
  const double *_noalias const omega = atom->omega[0];
  double *_noalias const f = atom->f[0];
  double *_noalias const torque = atom->torque[0];
  const double *_noalias const radius = atom->radius;
  const double *_noalias const mass = atom->rmass;
  const int *_noalias const mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int freeze_bit = freeze_group_bit;
  const int shearupdate = update->setupflag ? 0 : 1;
  const double vcsq_lo = (vc*vc >= TINY) ? vc*vc*CAPMARGIN : -1.0;

  // the settings as locals: the compiler then knows the history stores do not change them
  const double kn = this->kn, kt = this->kt, gamman = this->gamman, gammat = this->gammat;
  const double xmu = this->xmu, vc = this->vc, dt = this->dt;
  const int limit_damping = this->limit_damping;
  double evdwl = 0.0;

  const int inum = list->inum;
  const int *_noalias const ilist = list->ilist;
  const int *_noalias const numneigh = list->numneigh;
  int **const firstneigh = list->firstneigh;
  int **const firsttouch = fix_history->firstflag;
  double **const firstshear = fix_history->firstvalue;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xtmp = x[3*i+0];
    const double ytmp = x[3*i+1];
    const double ztmp = x[3*i+2];
    const double radi = radius[i];
    int *_noalias const touch = firsttouch[i];
    double *_noalias const allshear = firstshear[i];
    const int *_noalias const jlist = firstneigh[i];
    const int jnum = numneigh[i];

    if (jnum > maxcontact) grow_contact(jnum);
    int *_noalias const cjj = cslot;
    int *_noalias const cj = cslot + maxcontact;
    double *_noalias const crsq = cbuf;
    double *_noalias const cradj = cbuf + maxcontact;
    double *_noalias const cr = cbuf + 2*maxcontact;
    double *_noalias const crinv = cbuf + 3*maxcontact;
    double *_noalias const crsqinv = cbuf + 4*maxcontact;
    double *_noalias const cpoly = cbuf + 5*maxcontact;
    double *_noalias const cmeff = cbuf + 6*maxcontact;

    // pass 1: which neighbours touch, kept (branch-free) in the contact arrays; a
    // neighbour that stopped touching loses its history (the others have touch == 0 and
    // zero history already)

    int ncontact = 0;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xtmp - x[3*j+0];
      const double dely = ytmp - x[3*j+1];
      const double delz = ztmp - x[3*j+2];
      const double rsq = delx*delx + dely*dely + delz*delz;
      const double radsum = radi + radius[j];
      const int apart = (rsq >= radsum*radsum);
      cjj[ncontact] = jj;
      crsq[ncontact] = rsq;
      ncontact += 1 - apart;
      if (touch[jj] & apart) {
        touch[jj] = 0;
        double *shear = &allshear[3*jj];
        shear[0] = 0.0;
        shear[1] = 0.0;
        shear[2] = 0.0;
      }
    }
    if (ncontact == 0) continue;

    // pass 2: the square roots and divisions of all contacts of I, independent of each
    // other (the CPU overlaps them): as in the exact path

    const double mi = mass[i];
    const int ifrozen = FREEZE ? (mask[i] & freeze_bit) : 0;
    for (int k = 0; k < ncontact; k++) {
      const int j = jlist[cjj[k]] & NEIGHMASK;
      const double r = sqrt(crsq[k]);
      const double radj = radius[j];
      const double radsum = radi + radj;
      cj[k] = j;
      cradj[k] = radj;
      cr[k] = r;
      crinv[k] = 1.0/r;
      crsqinv[k] = 1.0/crsq[k];
      cpoly[k] = sqrt((radsum-r)*radi*radj / radsum);
      const double mj = mass[j];
      double meff = mi*mj / (mi+mj);
      if (FREEZE) {
        if (ifrozen) meff = mj;
        if (mask[j] & freeze_bit) meff = mi;
      }
      cmeff[k] = meff;
    }

    // pass 3: the contacts, as in PairGranHertzHistoryStribeck::compute()

    double fxi = f[3*i+0];
    double fyi = f[3*i+1];
    double fzi = f[3*i+2];
    double txi = torque[3*i+0];
    double tyi = torque[3*i+1];
    double tzi = torque[3*i+2];
    const double vxi = v[3*i+0];
    const double vyi = v[3*i+1];
    const double vzi = v[3*i+2];
    const double wxi = radi*omega[3*i+0];
    const double wyi = radi*omega[3*i+1];
    const double wzi = radi*omega[3*i+2];

    for (int k = 0; k < ncontact; k++) {
      const int jj = cjj[k];
      const int j = cj[k];
      const double delx = xtmp - x[3*j+0];
      const double dely = ytmp - x[3*j+1];
      const double delz = ztmp - x[3*j+2];
      const double radj = cradj[k];
      const double radsum = radi + radj;
      const double r = cr[k];
      const double rinv = crinv[k];
      const double rsqinv = crsqinv[k];

      // relative translational velocity

      const double vr1 = vxi - v[3*j+0];
      const double vr2 = vyi - v[3*j+1];
      const double vr3 = vzi - v[3*j+2];

      // normal component

      const double vnnr = vr1*delx + vr2*dely + vr3*delz;
      const double vn1 = delx*vnnr * rsqinv;
      const double vn2 = dely*vnnr * rsqinv;
      const double vn3 = delz*vnnr * rsqinv;

      // tangential component

      const double vt1 = vr1 - vn1;
      const double vt2 = vr2 - vn2;
      const double vt3 = vr3 - vn3;

      // relative rotational velocity

      const double wr1 = (wxi + radj*omega[3*j+0]) * rinv;
      const double wr2 = (wyi + radj*omega[3*j+1]) * rinv;
      const double wr3 = (wzi + radj*omega[3*j+2]) * rinv;

      // meff = effective mass of pair of particles (pass 2)
      // if I or J is frozen, meff is other particle

      const double meff = cmeff[k];

      // normal force = Hertzian contact + normal velocity damping

      const double damp = meff*gamman*vnnr*rsqinv;
      double ccel = kn*(radsum-r)*rinv - damp;
      const double polyhertz = cpoly[k];
      ccel *= polyhertz;
      if (limit_damping && (ccel < 0.0)) ccel = 0.0;

      // relative velocities

      const double vtr1 = vt1 - (delz*wr2-dely*wr3);
      const double vtr2 = vt2 - (delx*wr3-delz*wr1);
      const double vtr3 = vt3 - (dely*wr1-delx*wr2);

      // shear history effects

      touch[jj] = 1;
      double *_noalias const shear = &allshear[3*jj];
      if (shearupdate) {
        shear[0] += vtr1*dt;
        shear[1] += vtr2*dt;
        shear[2] += vtr3*dt;
      }
      // |shear| != 0 is all the exact path uses of shrmag; without tangential damping a
      // capped force implies shear != 0 (shear = 0 gives F_T = 0), so it is not needed
      const double shrsq =
          TDAMP ? shear[0]*shear[0] + shear[1]*shear[1] + shear[2]*shear[2] : 1.0;

      if (shearupdate) {

        // rotate shear displacements

        double rsht = shear[0]*delx + shear[1]*dely + shear[2]*delz;
        rsht *= rsqinv;
        shear[0] -= rsht*delx;
        shear[1] -= rsht*dely;
        shear[2] -= rsht*delz;
      }

      // tangential forces = shear + tangential velocity damping

      double fs1, fs2, fs3;
      if (TDAMP) {
        fs1 = -polyhertz * (kt*shear[0] + meff*gammat*vtr1);
        fs2 = -polyhertz * (kt*shear[1] + meff*gammat*vtr2);
        fs3 = -polyhertz * (kt*shear[2] + meff*gammat*vtr3);
      } else {
        fs1 = -polyhertz * (kt*shear[0]);
        fs2 = -polyhertz * (kt*shear[1]);
        fs3 = -polyhertz * (kt*shear[2]);
      }

      // the cap, mu(vrel)*|F_N|; vrel only when it may exceed vc

      double fn;
      if (STRIBECK) {
        const double vrelsq = vtr1*vtr1 + vtr2*vtr2 + vtr3*vtr3;
        if (vrelsq <= vcsq_lo) fn = xmu * fabs(ccel*r);
        else fn = stribeck_mu(xmu, vc, sqrt(vrelsq)) * fabs(ccel*r);
      } else fn = xmu * fabs(ccel*r);

      // rescale frictional displacements and forces if needed

      const double fsq = fs1*fs1 + fs2*fs2 + fs3*fs3;
      const double fnsq_lo = fn*fn*CAPMARGIN;
      if (fsq > fnsq_lo || fnsq_lo < TINY) {
        const double fs = sqrt(fsq);
        if (fs > fn) {
          if (shrsq != 0.0) {
            if (TDAMP) {
              shear[0] = (fn/fs) * (shear[0] + meff*gammat*vtr1/kt) - meff*gammat*vtr1/kt;
              shear[1] = (fn/fs) * (shear[1] + meff*gammat*vtr2/kt) - meff*gammat*vtr2/kt;
              shear[2] = (fn/fs) * (shear[2] + meff*gammat*vtr3/kt) - meff*gammat*vtr3/kt;
            } else {
              shear[0] = (fn/fs) * shear[0];
              shear[1] = (fn/fs) * shear[1];
              shear[2] = (fn/fs) * shear[2];
            }
            fs1 *= fn/fs;
            fs2 *= fn/fs;
            fs3 *= fn/fs;
          } else fs1 = fs2 = fs3 = 0.0;
        }
      }

      // forces & torques

      const double fx = delx*ccel + fs1;
      const double fy = dely*ccel + fs2;
      const double fz = delz*ccel + fs3;
      fxi += fx;
      fyi += fy;
      fzi += fz;

      const double tor1 = rinv * (dely*fs3 - delz*fs2);
      const double tor2 = rinv * (delz*fs1 - delx*fs3);
      const double tor3 = rinv * (delx*fs2 - dely*fs1);
      txi -= radi*tor1;
      tyi -= radi*tor2;
      tzi -= radi*tor3;

      if (NEWTON_PAIR || j < nlocal) {
        f[3*j+0] -= fx;
        f[3*j+1] -= fy;
        f[3*j+2] -= fz;
        torque[3*j+0] -= radj*tor1;
        torque[3*j+1] -= radj*tor2;
        torque[3*j+2] -= radj*tor3;
      }

      if (EVFLAG) {
        if (eflag_either) evdwl = hertz_elastic_energy(kn,kt,polyhertz,radsum-r,shear);
        ev_tally_xyz(i,j,nlocal,newton_pair,evdwl,0.0,fx,fy,fz,delx,dely,delz);
      }
    }

    f[3*i+0] = fxi;
    f[3*i+1] = fyi;
    f[3*i+2] = fzi;
    torque[3*i+0] = txi;
    torque[3*i+1] = tyi;
    torque[3*i+2] = tzi;
  }
}

/* ----------------------------------------------------------------------
   contact arrays for n neighbours: 2 int and 7 double arrays of maxcontact each
------------------------------------------------------------------------- */

void PairGranHertzHistoryStribeckOpt::grow_contact(int n)
{
  memory->destroy(cslot);
  memory->destroy(cbuf);
  maxcontact = n + n/2 + 16;
  memory->create(cslot, 2*maxcontact, "pair:cslot");
  memory->create(cbuf, 7*maxcontact, "pair:cbuf");
}

/* ---------------------------------------------------------------------- */

double PairGranHertzHistoryStribeckOpt::memory_usage()
{
  double bytes = PairGranHertzHistoryStribeck::memory_usage();
  bytes += (double) maxcontact * (2*sizeof(int) + 7*sizeof(double));
  return bytes;
}
