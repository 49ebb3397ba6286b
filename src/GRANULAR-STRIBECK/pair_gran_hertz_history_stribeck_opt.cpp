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
   same floating-point operations in the same order as the exact path (both are the
   contact of hertz_stribeck_contact.h), so results agree digit for digit; what is saved
   is work whose result is not used or already known:

   - templates on newton_pair, evflag, gamma_t != 0, vc < inf
   - atoms I in blocks of at most CAP neighbours; pass 1 sorts the neighbours of the block
     into touching / not touching without a branch; a touch flag is only written where it
     changes and the history of a neighbour only zeroed when it stops touching, since
     FixNeighHistory::post_neighbor() and this loop keep touch == 0 => history == 0 (stock
     rewrites the flag and three zeros for every non-touching neighbour on every step)
   - pass 2 computes the contacts of the block W at a time (W = 1, 2, 4, 8 vector lanes),
     whatever atoms I they belong to (no set-up per atom); the last vector of a block is
     filled up with copies of its last contact, computed and not stored; forces and
     torques are added to the atoms lane by lane in contact order, as in the stock loop;
     energy and virial tallied per contact in the order of the stock loop
   - one kernel, a template on W, compiled (target attributes) for the x86-64 baseline
     (W = 1, 2), AVX2 (W = 4, 8) and AVX-512F (W = 8); init_style() picks the widest the
     CPU has (GRANULAR_STRIBECK_LANES forces a width).  -ffp-contract=off holds in the
     target functions too (AVX-512F brings FMA): no a*b+c is fused, so every width does
     the same roundings
   - per contact, 64-bit offsets of atoms i and j computed once for every gather and
     update
   - flat, restrict-qualified per-atom arrays, the settings as local constants
   The profile and what each of these saves: doc/benchmarks.md.
   Systems with special bonds (atom->molecular) or a fix rigid use the exact compute().
------------------------------------------------------------------------- */

// vectors wider than the baseline's registers are passed between functions only inside the
// target functions (everything is inlined there); GCC's note on their ABI does not apply
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#include "pair_gran_hertz_history_stribeck_opt.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

// x86-64 with GCC or Clang: kernels for AVX2 and AVX-512F besides the baseline one,
// chosen at run time; elsewhere the baseline kernel (1 or 2 lanes) only
#if GS_CONTACT_LANES && defined(__x86_64__) && defined(__GNUC__)
#define GS_X86_KERNELS 1
#define GS_TARGET_AVX2 __attribute__((target("avx2")))
#define GS_TARGET_AVX512 __attribute__((target("avx512f")))
#else
#define GS_X86_KERNELS 0
#endif


using namespace LAMMPS_NS;
using namespace GranularStribeck;

// loads of one contact (T = double) or of one per lane (T = LaneVec<W>::type): seq from
// the contact buffer, at from a per-atom array at the lanes' offsets o, ptr from the
// lanes' shear histories

namespace {
template <class T> struct Mem {
  static GS_INLINE T seq(const double *p)
  {
    T a;
    memcpy(&a, p, sizeof(a));
    return a;
  }
  static GS_INLINE T at(const double *a, const long *o, int off)
  {
    T r;
    for (int l = 0; l < Lanes<T>::n; l++) r[l] = a[o[l] + off];
    return r;
  }
  static GS_INLINE T ptr(double *const *p, int off)
  {
    T r;
    for (int l = 0; l < Lanes<T>::n; l++) r[l] = p[l][off];
    return r;
  }
};
template <> struct Mem<double> {
  static GS_INLINE double seq(const double *p) { return *p; }
  static GS_INLINE double at(const double *a, const long *o, int off) { return a[o[0] + off]; }
  static GS_INLINE double ptr(double *const *p, int off) { return p[0][off]; }
};
}    // namespace

/* ---------------------------------------------------------------------- */

PairGranHertzHistoryStribeckOpt::PairGranHertzHistoryStribeckOpt(LAMMPS *lmp) :
  PairGranHertzHistoryStribeck(lmp), contact_buffer(new Contacts), kernel(BASE_1), lanes(1),
  kernel_isa("scalar"), kernel_logged(false)
{
}

/* ---------------------------------------------------------------------- */

PairGranHertzHistoryStribeckOpt::~PairGranHertzHistoryStribeckOpt()
{
  if (copymode) return;
  delete contact_buffer;
}

/* ----------------------------------------------------------------------
   the kernel: the widest lanes the CPU has, or GRANULAR_STRIBECK_LANES = 1, 2, 4 or 8
   (tests run each; 8 on a CPU with AVX2 but not AVX-512F runs the 8-lane kernel in AVX2
   code, two registers per vector)
------------------------------------------------------------------------- */

void PairGranHertzHistoryStribeckOpt::choose_kernel()
{
#if GS_X86_KERNELS
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2");
  const bool avx512 = __builtin_cpu_supports("avx512f");
#else
  const bool avx2 = false, avx512 = false;
#endif
  int want = avx512 ? 8 : avx2 ? 4 : (GS_CONTACT_LANES ? 2 : 1);
  const char *env = getenv("GRANULAR_STRIBECK_LANES");
  if (env && *env) {
    want = utils::inumeric(FLERR, env, false, lmp);
    if (want != 1 && want != 2 && want != 4 && want != 8)
      error->all(FLERR, "GRANULAR_STRIBECK_LANES={}: must be 1, 2, 4 or 8", env);
    if ((want == 2 && !GS_CONTACT_LANES) || (want >= 4 && !avx2))
      error->all(FLERR, "GRANULAR_STRIBECK_LANES={}: {} lanes need {}, which this {} lacks",
                 env, want, want == 2 ? "GCC or Clang vector extensions" : "AVX2",
                 want == 2 ? "build" : "CPU");
  }
  lanes = want;
  switch (want) {
    case 8:
      kernel = avx512 ? AVX512_8 : AVX2_8;
      kernel_isa = avx512 ? "AVX-512F" : "AVX2, the CPU has no AVX-512F";
      break;
    case 4:
      kernel = AVX2_4;
      kernel_isa = "AVX2";
      break;
    case 2:
      kernel = BASE_2;
      kernel_isa = GS_X86_KERNELS ? "SSE2" : "vector extensions";
      break;
    default:
      kernel = BASE_1;
      kernel_isa = "scalar";
  }
}

/* ---------------------------------------------------------------------- */

void PairGranHertzHistoryStribeckOpt::init_style()
{
  PairGranHertzHistoryStribeck::init_style();
  choose_kernel();
  if (!kernel_logged && comm->me == 0)
    utils::logmesg(lmp, "{}: contacts {} at a time ({})\n", force->pair_style, lanes,
                   kernel_isa);
  kernel_logged = true;
}

/* ----------------------------------------------------------------------
   "lanes": the width of the kernel compute() runs (an int), for the tests
------------------------------------------------------------------------- */

void *PairGranHertzHistoryStribeckOpt::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "lanes") == 0) return (void *) &lanes;
  return PairGranHertzHistoryStribeck::extract(str, dim);
}

/* ---------------------------------------------------------------------- */

void PairGranHertzHistoryStribeckOpt::compute(int eflag, int vflag)
{
  // special bonds scale or skip pairs, fix rigid replaces masses by body masses: the exact
  // path handles both

  if (needs_exact_path()) {
    PairGranHertzHistoryStribeck::compute(eflag, vflag);
    return;
  }

  ev_init(eflag, vflag);

  if (list->inum == 0) return;

  eval_range(0, list->inum, atom->f, atom->torque, *contact_buffer, nullptr);
}

/* ----------------------------------------------------------------------
   the kernel in code for the baseline, AVX2, AVX-512F: eval() inlined into each.  Defined
   before eval_range() calls them: GCC drops a target attribute on a template defined
   after its first use (the code would then be baseline code)
------------------------------------------------------------------------- */

template <int W, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
void PairGranHertzHistoryStribeckOpt::eval_base(int iifrom, int iito, double **f,
                                                double **torque, Contacts &cb, void *thr)
{
  eval<W, NEWTON_PAIR, EVFLAG, TDAMP, STRIBECK>(iifrom, iito, f, torque, cb, thr);
}

#if GS_X86_KERNELS
template <int W, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
GS_TARGET_AVX2 void PairGranHertzHistoryStribeckOpt::eval_avx2(int iifrom, int iito, double **f,
                                                               double **torque, Contacts &cb,
                                                               void *thr)
{
  eval<W, NEWTON_PAIR, EVFLAG, TDAMP, STRIBECK>(iifrom, iito, f, torque, cb, thr);
}

template <int W, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
GS_TARGET_AVX512 void PairGranHertzHistoryStribeckOpt::eval_avx512(int iifrom, int iito,
                                                                   double **f, double **torque,
                                                                   Contacts &cb, void *thr)
{
  eval<W, NEWTON_PAIR, EVFLAG, TDAMP, STRIBECK>(iifrom, iito, f, torque, cb, thr);
}
#endif

/* ---------------------------------------------------------------------- */

void PairGranHertzHistoryStribeckOpt::eval_range(int iifrom, int iito, double **f,
                                                 double **torque, Contacts &cb, void *thr)
{
  const int tdamp = (gammat != 0.0);
  const int stribeck = !(std::isinf(vc) && vc > 0.0);
  const int newton_pair = force->newton_pair;
#define GS_EVAL(FN, W, NP, EV, TD, ST) FN<W, NP, EV, TD, ST>(iifrom, iito, f, torque, cb, thr)
#define GS_EVAL_TS(FN, W, NP, EV)                                                      \
  if (tdamp) stribeck ? GS_EVAL(FN, W, NP, EV, 1, 1) : GS_EVAL(FN, W, NP, EV, 1, 0);  \
  else stribeck ? GS_EVAL(FN, W, NP, EV, 0, 1) : GS_EVAL(FN, W, NP, EV, 0, 0)
#define GS_EVAL_ALL(FN, W)                                                             \
  if (newton_pair) {                                                                   \
    if (evflag) { GS_EVAL_TS(FN, W, 1, 1); } else { GS_EVAL_TS(FN, W, 1, 0); }         \
  } else {                                                                             \
    if (evflag) { GS_EVAL_TS(FN, W, 0, 1); } else { GS_EVAL_TS(FN, W, 0, 0); }         \
  }
  switch (kernel) {
#if GS_X86_KERNELS
    case AVX512_8: GS_EVAL_ALL(eval_avx512, 8); break;
    case AVX2_8: GS_EVAL_ALL(eval_avx2, 8); break;
    case AVX2_4: GS_EVAL_ALL(eval_avx2, 4); break;
#endif
#if GS_CONTACT_LANES
    case BASE_2: GS_EVAL_ALL(eval_base, 2); break;
#endif
    default: GS_EVAL_ALL(eval_base, 1);
  }
#undef GS_EVAL_ALL
#undef GS_EVAL_TS
#undef GS_EVAL
}


/* ----------------------------------------------------------------------
   pass 2 for the contacts k (T = double) or k .. k+W-1 (T = LaneVec<W>::type) of the
   block, whatever atoms I they belong to: the contact of the exact compute(); the first
   m lanes are stored (the others repeat a contact): history, and forces and torques
   added to the atoms lane by lane in contact order, as the stock loop adds them
------------------------------------------------------------------------- */

template <class T, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
GS_INLINE void PairGranHertzHistoryStribeckOpt::contacts(const HertzSettings &s, const Block &b,
                                                         const Contacts &cb, int k, int m,
                                                         int shearupdate, void *thr)
{
  const double *_noalias const v = b.v;
  const double *_noalias const omega = b.omega;
  double *_noalias const f = b.f;
  double *_noalias const torque = b.torque;
  const int nlocal = b.nlocal;
  const int *_noalias const cj = cb.cj;
  const int *_noalias const ci = cb.ci;
  double *const *_noalias const csh = cb.csh;

  Contact<T> c;
  c.delx = Mem<T>::seq(cb.dx + k);
  c.dely = Mem<T>::seq(cb.dy + k);
  c.delz = Mem<T>::seq(cb.dz + k);
  // per lane: atoms i and j, and their offsets in the per-atom 3-vectors
  constexpr int n = Lanes<T>::n;
  long li[n], lj[n], oi[n], oj[n];
  for (int l = 0; l < n; l++) {
    li[l] = ci[k+l];
    lj[l] = cj[k+l];
    oi[l] = 3*li[l];
    oj[l] = 3*lj[l];
  }

  const T rsq = Mem<T>::seq(cb.rsq + k);
  const T radi = Mem<T>::at(b.radius, li, 0);
  const T radj = Mem<T>::at(b.radius, lj, 0);
  c.radsum = radi + radj;
  c.r = vsqrt(rsq);
  c.rinv = 1.0/c.r;
  c.rsqinv = 1.0/rsq;
  c.polyhertz = hertz_factor(radi, radj, c.radsum, c.r);
  const T mi = Mem<T>::at(b.mass, li, 0);
  const T mj = Mem<T>::at(b.mass, lj, 0);
  c.meff = effective_mass(mi, mj);
  if (b.freeze_bit) {
    for (int l = 0; l < Lanes<T>::n; l++) {
      if (b.mask[li[l]] & b.freeze_bit) Lanes<T>::set(c.meff, l, Lanes<T>::get(mj, l));
      if (b.mask[lj[l]] & b.freeze_bit) Lanes<T>::set(c.meff, l, Lanes<T>::get(mi, l));
    }
  }

  contact_normal(s, c, Mem<T>::at(v, oi, 0) - Mem<T>::at(v, oj, 0),
                 Mem<T>::at(v, oi, 1) - Mem<T>::at(v, oj, 1),
                 Mem<T>::at(v, oi, 2) - Mem<T>::at(v, oj, 2),
                 radi*Mem<T>::at(omega, oi, 0) + radj*Mem<T>::at(omega, oj, 0),
                 radi*Mem<T>::at(omega, oi, 1) + radj*Mem<T>::at(omega, oj, 1),
                 radi*Mem<T>::at(omega, oi, 2) + radj*Mem<T>::at(omega, oj, 2));

  T s1 = Mem<T>::ptr(csh + k, 0);
  T s2 = Mem<T>::ptr(csh + k, 1);
  T s3 = Mem<T>::ptr(csh + k, 2);
  const T shrsq = contact_history<TDAMP>(s, c, shearupdate, s1, s2, s3);
  contact_tangential<TDAMP, STRIBECK>(s, c, s1, s2, s3);
  contact_cap<TDAMP>(s, c, shrsq, s1, s2, s3);
  for (int l = 0; l < m; l++) {
    double *const sh = csh[k+l];
    sh[0] = Lanes<T>::get(s1, l);
    sh[1] = Lanes<T>::get(s2, l);
    sh[2] = Lanes<T>::get(s3, l);
  }

  T fx, fy, fz, tor1, tor2, tor3;
  contact_force(c, fx, fy, fz, tor1, tor2, tor3);
  const T ti1 = radi*tor1, ti2 = radi*tor2, ti3 = radi*tor3;
  const T tj1 = radj*tor1, tj2 = radj*tor2, tj3 = radj*tor3;
  for (int l = 0; l < m; l++) {
    double *const fi = f + oi[l];
    double *const ti = torque + oi[l];
    fi[0] += Lanes<T>::get(fx, l);
    fi[1] += Lanes<T>::get(fy, l);
    fi[2] += Lanes<T>::get(fz, l);
    ti[0] -= Lanes<T>::get(ti1, l);
    ti[1] -= Lanes<T>::get(ti2, l);
    ti[2] -= Lanes<T>::get(ti3, l);
    if (NEWTON_PAIR || lj[l] < nlocal) {
      double *const fj = f + oj[l];
      double *const tj = torque + oj[l];
      fj[0] -= Lanes<T>::get(fx, l);
      fj[1] -= Lanes<T>::get(fy, l);
      fj[2] -= Lanes<T>::get(fz, l);
      tj[0] -= Lanes<T>::get(tj1, l);
      tj[1] -= Lanes<T>::get(tj2, l);
      tj[2] -= Lanes<T>::get(tj3, l);
    }
  }
  if (EVFLAG) {
    for (int l = 0; l < m; l++) {
      double evdwl = 0.0;
      if (eflag_either) {
        const double sh[3] = {Lanes<T>::get(s1, l), Lanes<T>::get(s2, l), Lanes<T>::get(s3, l)};
        evdwl = hertz_elastic_energy(s.kn, s.kt, Lanes<T>::get(c.polyhertz, l),
                                     Lanes<T>::get(c.radsum, l) - Lanes<T>::get(c.r, l), sh);
      }
      tally_contact(ci[k+l], cj[k+l], nlocal, NEWTON_PAIR, evdwl, Lanes<T>::get(fx, l),
                    Lanes<T>::get(fy, l), Lanes<T>::get(fz, l), Lanes<T>::get(c.delx, l),
                    Lanes<T>::get(c.dely, l), Lanes<T>::get(c.delz, l), thr);
    }
  }
}

/* ---------------------------------------------------------------------- */

template <int W, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
GS_INLINE void PairGranHertzHistoryStribeckOpt::eval(int iifrom, int iito, double **f,
                                                     double **torque, Contacts &cb, void *thr)
{
  const double *_noalias const x = atom->x[0];
  const double *_noalias const radius = atom->radius;
  const int freeze_bit = freeze_group_bit;
  const int shearupdate = update->setupflag ? 0 : 1;
  const HertzSettings s = contact_settings();

  const int *_noalias const ilist = list->ilist;
  const int *_noalias const numneigh = list->numneigh;
  int **const firstneigh = list->firstneigh;
  int **const firsttouch = fix_history->firstflag;
  double **const firstshear = fix_history->firstvalue;

  // blocks of atoms I with at most CAP neighbours: pass 1 finds the contacts of the block,
  // pass 2 computes them, W at a time (independent of each other, whatever atoms I they
  // belong to); an atom with more neighbours than CAP goes through the exact loop

  const Block b{atom->v[0], atom->omega[0], f[0], torque[0], radius, atom->rmass,
                atom->mask, atom->nlocal, freeze_bit};
  int *_noalias const cj = cb.cj;
  int *_noalias const ci = cb.ci;
  double **_noalias const csh = cb.csh;
  double *_noalias const crsq = cb.rsq;
  double *_noalias const cdx = cb.dx;
  double *_noalias const cdy = cb.dy;
  double *_noalias const cdz = cb.dz;

  int ii1 = iifrom;
  for (int ii0 = iifrom; ii0 < iito; ii0 = ii1) {
    int need = 0;
    while (ii1 < iito && need + numneigh[ilist[ii1]] <= CAP) need += numneigh[ilist[ii1++]];
    if (ii1 == ii0) {
      const int nlocal = atom->nlocal;
      compute_loop(ii0, ++ii1, shearupdate, f, torque,
                   [&](int i, int j, double evdwl, double fx, double fy, double fz,
                       double delx, double dely, double delz) {
                     tally_contact(i,j,nlocal,NEWTON_PAIR,evdwl,fx,fy,fz,delx,dely,delz,thr);
                   });
      continue;
    }

    // pass 1: which neighbours touch, kept (branch-free) in the contact arrays; the touch
    // flag is only written where it changes, and a neighbour that stopped touching loses
    // its history (the others have touch == 0 and zero history already)

    int ncontact = 0;
    for (int ii = ii0; ii < ii1; ii++) {
      const int i = ilist[ii];
      const double xtmp = x[3*i+0];
      const double ytmp = x[3*i+1];
      const double ztmp = x[3*i+2];
      const double radi = radius[i];
      int *_noalias const touch = firsttouch[i];
      double *const allshear = firstshear[i];
      const int *_noalias const jlist = firstneigh[i];
      const int jnum = numneigh[i];
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double delx = xtmp - x[3*j+0];
        const double dely = ytmp - x[3*j+1];
        const double delz = ztmp - x[3*j+2];
        const double rsq = delx*delx + dely*dely + delz*delz;
        const double radsum = radi + radius[j];
        const int touching = !(rsq >= radsum*radsum);    // stock's test: NaN touches
        cj[ncontact] = j;
        ci[ncontact] = i;
        csh[ncontact] = allshear + 3*jj;
        crsq[ncontact] = rsq;
        cdx[ncontact] = delx;
        cdy[ncontact] = dely;
        cdz[ncontact] = delz;
        ncontact += touching;
        if (touch[jj] != touching) {
          touch[jj] = touching;
          if (!touching) {
            double *shear = &allshear[3*jj];
            shear[0] = 0.0;
            shear[1] = 0.0;
            shear[2] = 0.0;
          }
        }
      }
    }
    if (ncontact == 0) continue;

    // pass 2; the last vector filled up with copies of the last contact, computed and not
    // stored (no scalar remainder: a block has some tens of contacts)

    typedef typename LaneVec<W>::type T;
    int k = 0;
    for (; k + W <= ncontact; k += W)
      contacts<T, NEWTON_PAIR, EVFLAG, TDAMP, STRIBECK>(s, b, cb, k, W, shearupdate, thr);
    if (W > 1 && k < ncontact) {
      const int last = ncontact - 1;
      for (int l = ncontact; l < k + W; l++) {
        cj[l] = cj[last];
        ci[l] = ci[last];
        csh[l] = csh[last];
        crsq[l] = crsq[last];
        cdx[l] = cdx[last];
        cdy[l] = cdy[last];
        cdz[l] = cdz[last];
      }
      contacts<T, NEWTON_PAIR, EVFLAG, TDAMP, STRIBECK>(s, b, cb, k, ncontact - k, shearupdate,
                                                        thr);
    }
  }
}

/* ---------------------------------------------------------------------- */

double PairGranHertzHistoryStribeckOpt::memory_usage()
{
  return PairGranHertzHistoryStribeck::memory_usage() + sizeof(Contacts);
}
