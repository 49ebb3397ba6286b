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

   - templates on newton_pair, evflag, gamma_t != 0, vc < inf, fix freeze present
   - atoms I in blocks of CHUNK; pass 1 sorts the neighbours of the block into touching /
     not touching without a branch; the slots of non-touching neighbours are only written
     when they still carry a contact (touch set), since FixNeighHistory::post_neighbor()
     and this loop keep touch == 0 => history == 0 (stock rewrites zeros on every step)
   - pass 2 does the square roots and divisions of all contacts of the block in a loop of
     independent iterations, two at a time (vector lanes), off the dependency chain of
     each contact; pass 3 the rest of each contact, also two at a time
   - no sqrt for |shear| (only "!= 0" is used), none for the sliding speed unless
     v_T may exceed Vc, none for |F_T| unless |F_T|^2 is within 1e-14 of the cap^2
     or above it: then the decision and the rescaling are the stock ones
   - force and torque on I summed in registers, in the order of the stock loop; energy
     and virial tallied per contact in the order of the stock loop
   - flat, restrict-qualified per-atom arrays, the settings as local constants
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

// two-lane vectors of doubles (GCC and Clang vector extensions; SSE2 on x86-64, NEON on
// aarch64): lane-wise IEEE operations, the same results as scalar ones.  The compiler must
// not contract a*b+c into fused multiply-adds, which round once instead of twice: no
// target of this file has them by default; -ffp-contract=off is set below for those that do

#if defined(__GNUC__) && !defined(GS_OPT_NO_LANES)
#define GS_OPT_LANES 1
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#pragma GCC optimize("fp-contract=off")
typedef double v2d __attribute__((vector_size(16)));
typedef long long v2l __attribute__((vector_size(16)));
static inline v2d load2(const double *p)
{
  v2d a;
  memcpy(&a, p, sizeof(a));
  return a;
}
static inline void store2(double *p, v2d a)
{
  memcpy(p, &a, sizeof(a));
}
static inline v2d sqrt2(v2d a)
{
#if defined(__SSE2__)
  return (v2d) _mm_sqrt_pd((__m128d) a);
#else
  return v2d{sqrt(a[0]), sqrt(a[1])};
#endif
}
static inline v2d abs2(v2d a)
{
  const v2l mask = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
  return (v2d) ((v2l) a & mask);
}
#else
#define GS_OPT_LANES 0
#endif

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

  // blocks of CHUNK atoms I: pass 1 finds the contacts of the block, pass 2 does their
  // square roots and divisions (independent of each other, two at a time), pass 3 the rest
  // of each contact, atom by atom

  constexpr int CHUNK = 32;
  int cstart[CHUNK + 1];

  for (int ii0 = 0; ii0 < inum; ii0 += CHUNK) {
    const int ii1 = (ii0 + CHUNK < inum) ? ii0 + CHUNK : inum;
    int need = 0;
    for (int ii = ii0; ii < ii1; ii++) need += numneigh[ilist[ii]];
    if (need > maxcontact) grow_contact(need);
    int *_noalias const cjj = cslot;
    int *_noalias const cj = cslot + maxcontact;
    int *_noalias const ci = cslot + 2*maxcontact;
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
    for (int ii = ii0; ii < ii1; ii++) {
      const int i = ilist[ii];
      const double xtmp = x[3*i+0];
      const double ytmp = x[3*i+1];
      const double ztmp = x[3*i+2];
      const double radi = radius[i];
      int *_noalias const touch = firsttouch[i];
      double *_noalias const allshear = firstshear[i];
      const int *_noalias const jlist = firstneigh[i];
      const int jnum = numneigh[i];
      cstart[ii-ii0] = ncontact;
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double delx = xtmp - x[3*j+0];
        const double dely = ytmp - x[3*j+1];
        const double delz = ztmp - x[3*j+2];
        const double rsq = delx*delx + dely*dely + delz*delz;
        const double radsum = radi + radius[j];
        const int apart = (rsq >= radsum*radsum);
        cjj[ncontact] = jj;
        cj[ncontact] = j;
        ci[ncontact] = i;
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
    }
    cstart[ii1-ii0] = ncontact;
    if (ncontact == 0) continue;

    // pass 2: the square roots and divisions of the contacts, as in the exact path

    int k = 0;
#if GS_OPT_LANES
    for (; k + 1 < ncontact; k += 2) {
      const int i0 = ci[k], i1 = ci[k+1], j0 = cj[k], j1 = cj[k+1];
      const v2d rsq = load2(crsq + k);
      const v2d radi = {radius[i0], radius[i1]};
      const v2d radj = {radius[j0], radius[j1]};
      const v2d radsum = radi + radj;
      const v2d r = sqrt2(rsq);
      store2(cradj + k, radj);
      store2(cr + k, r);
      store2(crinv + k, 1.0/r);
      store2(crsqinv + k, 1.0/rsq);
      store2(cpoly + k, sqrt2((radsum-r)*radi*radj / radsum));
      const v2d mi = {mass[i0], mass[i1]};
      const v2d mj = {mass[j0], mass[j1]};
      v2d meff = mi*mj / (mi+mj);
      if (FREEZE) {
        if (mask[i0] & freeze_bit) meff[0] = mj[0];
        if (mask[j0] & freeze_bit) meff[0] = mi[0];
        if (mask[i1] & freeze_bit) meff[1] = mj[1];
        if (mask[j1] & freeze_bit) meff[1] = mi[1];
      }
      store2(cmeff + k, meff);
    }
#endif
    for (; k < ncontact; k++) {
      const int i = ci[k], j = cj[k];
      const double radi = radius[i];
      const double r = sqrt(crsq[k]);
      const double radj = radius[j];
      const double radsum = radi + radj;
      cradj[k] = radj;
      cr[k] = r;
      crinv[k] = 1.0/r;
      crsqinv[k] = 1.0/crsq[k];
      cpoly[k] = sqrt((radsum-r)*radi*radj / radsum);
      const double mi = mass[i];
      const double mj = mass[j];
      double meff = mi*mj / (mi+mj);
      if (FREEZE) {
        if (mask[i] & freeze_bit) meff = mj;
        if (mask[j] & freeze_bit) meff = mi;
      }
      cmeff[k] = meff;
    }

    for (int ii = ii0; ii < ii1; ii++) {
      const int kbegin = cstart[ii-ii0], kend = cstart[ii-ii0+1];
      if (kbegin == kend) continue;
      const int i = ilist[ii];
      const double xtmp = x[3*i+0];
      const double ytmp = x[3*i+1];
      const double ztmp = x[3*i+2];
      const double radi = radius[i];
      int *_noalias const touch = firsttouch[i];
      double *_noalias const allshear = firstshear[i];

      // pass 3: the contacts of each atom I, as in PairGranHertzHistoryStribeck::compute()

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

      int k = kbegin;

#if GS_OPT_LANES
      // two contacts at a time in the two lanes of a vector register: each lane does the
      // operations of the scalar loop below in the same order, so every result is the same;
      // what is summed over contacts (force and torque on I, energy, virial) is summed lane
      // by lane in contact order; the rare steps (cap, v_T > Vc, limit_damping) per lane

      if (!TDAMP) {
        for (; k + 1 < kend; k += 2) {
          const int j0 = cj[k], j1 = cj[k+1];
          const int jj0 = cjj[k], jj1 = cjj[k+1];
          const v2d delx = xtmp - v2d{x[3*j0+0], x[3*j1+0]};
          const v2d dely = ytmp - v2d{x[3*j0+1], x[3*j1+1]};
          const v2d delz = ztmp - v2d{x[3*j0+2], x[3*j1+2]};
          const v2d radj = load2(cradj + k);
          const v2d radsum = radi + radj;
          const v2d r = load2(cr + k);
          const v2d rinv = load2(crinv + k);
          const v2d rsqinv = load2(crsqinv + k);

          const v2d vr1 = vxi - v2d{v[3*j0+0], v[3*j1+0]};
          const v2d vr2 = vyi - v2d{v[3*j0+1], v[3*j1+1]};
          const v2d vr3 = vzi - v2d{v[3*j0+2], v[3*j1+2]};
          const v2d vnnr = vr1*delx + vr2*dely + vr3*delz;
          const v2d vt1 = vr1 - delx*vnnr * rsqinv;
          const v2d vt2 = vr2 - dely*vnnr * rsqinv;
          const v2d vt3 = vr3 - delz*vnnr * rsqinv;
          const v2d wr1 = (wxi + radj*v2d{omega[3*j0+0], omega[3*j1+0]}) * rinv;
          const v2d wr2 = (wyi + radj*v2d{omega[3*j0+1], omega[3*j1+1]}) * rinv;
          const v2d wr3 = (wzi + radj*v2d{omega[3*j0+2], omega[3*j1+2]}) * rinv;

          const v2d meff = load2(cmeff + k);
          const v2d damp = meff*gamman*vnnr*rsqinv;
          v2d ccel = kn*(radsum-r)*rinv - damp;
          const v2d polyhertz = load2(cpoly + k);
          ccel *= polyhertz;
          if (limit_damping) {
            if (ccel[0] < 0.0) ccel[0] = 0.0;
            if (ccel[1] < 0.0) ccel[1] = 0.0;
          }

          const v2d vtr1 = vt1 - (delz*wr2-dely*wr3);
          const v2d vtr2 = vt2 - (delx*wr3-delz*wr1);
          const v2d vtr3 = vt3 - (dely*wr1-delx*wr2);

          touch[jj0] = 1;
          touch[jj1] = 1;
          double *_noalias const sh0 = &allshear[3*jj0];
          double *_noalias const sh1 = &allshear[3*jj1];
          v2d s1 = {sh0[0], sh1[0]};
          v2d s2 = {sh0[1], sh1[1]};
          v2d s3 = {sh0[2], sh1[2]};
          if (shearupdate) {
            s1 += vtr1*dt;
            s2 += vtr2*dt;
            s3 += vtr3*dt;
            v2d rsht = s1*delx + s2*dely + s3*delz;
            rsht *= rsqinv;
            s1 -= rsht*delx;
            s2 -= rsht*dely;
            s3 -= rsht*delz;
          }

          v2d fs1 = -polyhertz * (kt*s1);
          v2d fs2 = -polyhertz * (kt*s2);
          v2d fs3 = -polyhertz * (kt*s3);

          v2d fn = xmu * abs2(ccel*r);
          if (STRIBECK) {
            const v2d vrelsq = vtr1*vtr1 + vtr2*vtr2 + vtr3*vtr3;
            for (int l = 0; l < 2; l++)
              if (!(vrelsq[l] <= vcsq_lo))
                fn[l] = stribeck_mu(xmu, vc, sqrt(vrelsq[l])) * fabs(ccel[l]*r[l]);
          }

          const v2d fsq = fs1*fs1 + fs2*fs2 + fs3*fs3;
          const v2d fnsq_lo = fn*fn*CAPMARGIN;
          for (int l = 0; l < 2; l++) {
            if (fsq[l] > fnsq_lo[l] || fnsq_lo[l] < TINY) {
              const double fs = sqrt(fsq[l]);
              if (fs > fn[l]) {
                s1[l] = (fn[l]/fs) * s1[l];
                s2[l] = (fn[l]/fs) * s2[l];
                s3[l] = (fn[l]/fs) * s3[l];
                fs1[l] *= fn[l]/fs;
                fs2[l] *= fn[l]/fs;
                fs3[l] *= fn[l]/fs;
              }
            }
          }
          sh0[0] = s1[0];
          sh0[1] = s2[0];
          sh0[2] = s3[0];
          sh1[0] = s1[1];
          sh1[1] = s2[1];
          sh1[2] = s3[1];

          const v2d fx = delx*ccel + fs1;
          const v2d fy = dely*ccel + fs2;
          const v2d fz = delz*ccel + fs3;
          fxi += fx[0];
          fyi += fy[0];
          fzi += fz[0];
          fxi += fx[1];
          fyi += fy[1];
          fzi += fz[1];

          const v2d tor1 = rinv * (dely*fs3 - delz*fs2);
          const v2d tor2 = rinv * (delz*fs1 - delx*fs3);
          const v2d tor3 = rinv * (delx*fs2 - dely*fs1);
          const v2d ti1 = radi*tor1, ti2 = radi*tor2, ti3 = radi*tor3;
          txi -= ti1[0];
          tyi -= ti2[0];
          tzi -= ti3[0];
          txi -= ti1[1];
          tyi -= ti2[1];
          tzi -= ti3[1];

          const v2d tj1 = radj*tor1, tj2 = radj*tor2, tj3 = radj*tor3;
          if (NEWTON_PAIR || j0 < nlocal) {
            f[3*j0+0] -= fx[0];
            f[3*j0+1] -= fy[0];
            f[3*j0+2] -= fz[0];
            torque[3*j0+0] -= tj1[0];
            torque[3*j0+1] -= tj2[0];
            torque[3*j0+2] -= tj3[0];
          }
          if (NEWTON_PAIR || j1 < nlocal) {
            f[3*j1+0] -= fx[1];
            f[3*j1+1] -= fy[1];
            f[3*j1+2] -= fz[1];
            torque[3*j1+0] -= tj1[1];
            torque[3*j1+1] -= tj2[1];
            torque[3*j1+2] -= tj3[1];
          }

          if (EVFLAG) {
            if (eflag_either)
              evdwl = hertz_elastic_energy(kn,kt,polyhertz[0],radsum[0]-r[0],sh0);
            ev_tally_xyz(i,j0,nlocal,newton_pair,evdwl,0.0,fx[0],fy[0],fz[0],
                         delx[0],dely[0],delz[0]);
            if (eflag_either)
              evdwl = hertz_elastic_energy(kn,kt,polyhertz[1],radsum[1]-r[1],sh1);
            ev_tally_xyz(i,j1,nlocal,newton_pair,evdwl,0.0,fx[1],fy[1],fz[1],
                         delx[1],dely[1],delz[1]);
          }
        }
      }
#endif

      // one contact at a time (the rest of the above, or all of them)

      for (; k < kend; k++) {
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
}

/* ----------------------------------------------------------------------
   contact arrays for n neighbours: 3 int and 7 double arrays of maxcontact each
------------------------------------------------------------------------- */

void PairGranHertzHistoryStribeckOpt::grow_contact(int n)
{
  memory->destroy(cslot);
  memory->destroy(cbuf);
  maxcontact = n + n/2 + 16;
  memory->create(cslot, 3*maxcontact, "pair:cslot");
  memory->create(cbuf, 7*maxcontact, "pair:cbuf");
}

/* ---------------------------------------------------------------------- */

double PairGranHertzHistoryStribeckOpt::memory_usage()
{
  double bytes = PairGranHertzHistoryStribeck::memory_usage();
  bytes += (double) maxcontact * (3*sizeof(int) + 7*sizeof(double));
  return bytes;
}
