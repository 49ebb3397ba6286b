/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-STRIBECK: speed-weakening friction for LAMMPS granular styles
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifndef LMP_HERTZ_STRIBECK_CONTACT_H
#define LMP_HERTZ_STRIBECK_CONTACT_H

#include "stribeck_friction.h"

#include <cmath>

namespace LAMMPS_NS {
namespace GranularStribeck {

/* ----------------------------------------------------------------------
   One contact of gran/hertz/history/stribeck, written once for every loop that computes
   it: the exact compute() and single(), the opt variant (one contact, or 2, 4 or 8 in the
   lanes of a vector register) and the /omp variant.  The operations and their order are those of
   stock PairGranHertzHistory::compute() (LAMMPS 4Feb2025), so results are stock's digit for
   digit at vc = inf; the cap uses stribeck_mu() instead of xmu.

   T is double, or a GCC vector of doubles whose lanes are separate contacts (Lanes<T>
   says how to reach one lane).  TDAMP = 0 drops the terms of gamma_t (when it is 0; they
   are then +-0), STRIBECK = 0 the speed dependence (vc = inf).

   Two shortcuts that make the same decisions as the stock code:
   - |shear| and the sliding speed: only "|S| != 0" and "v_T <= vc" are used; the first
     holds exactly when |S|^2 != 0, the second surely when v_T^2 <= CAPMARGIN vc^2;
   - |F_T| is only taken when |F_T|^2 is within 1e-14 of the cap^2 or above it: below,
     |F_T| <= F_cap is sure and nothing is rescaled.
------------------------------------------------------------------------- */

// |F_T|^2 <= CAPMARGIN * fn^2 proves |F_T| <= fn for the correctly rounded sqrt of the
// stock loop (the rounding of fn*fn, the product and the sqrt are each < 1.2e-16);
// likewise v_T^2 <= CAPMARGIN * Vc^2 proves v_T <= Vc.  Below TINY the squares lose
// relative precision (subnormals): then the stock computation is done.

// the contact functions are inlined into every loop (the compiler would otherwise keep the
// larger ones, and the loop's accumulators, out of line)

#if defined(__GNUC__)
#define GS_INLINE inline __attribute__((always_inline))
#else
#define GS_INLINE inline
#endif

static constexpr double CAPMARGIN = 1.0 - 1.0e-14;
static constexpr double TINY = 1.0e-290;

// the settings of the pair style that a contact uses, as plain values (locals of the loop:
// the compiler then knows the history stores do not change them)

struct HertzSettings {
  double kn, kt, gamman, gammat, xmu, vc, dt;
  int limit_damping;
  double vcsq_lo;    // CAPMARGIN * vc^2, or -1 when that loses precision
  HertzSettings(double kn_, double kt_, double gamman_, double gammat_, double xmu_,
                double vc_, double dt_, int limit_damping_) :
      kn(kn_), kt(kt_), gamman(gamman_), gammat(gammat_), xmu(xmu_), vc(vc_), dt(dt_),
      limit_damping(limit_damping_), vcsq_lo((vc_ * vc_ >= TINY) ? vc_ * vc_ * CAPMARGIN : -1.0)
  {
  }
};

// one lane of T: double has one, a GCC vector of doubles as many as it holds

template <class T> struct Lanes {
  static constexpr int n = sizeof(T) / sizeof(double);
  static GS_INLINE double get(const T &a, int l) { return a[l]; }
  static GS_INLINE void set(T &a, int l, double x) { a[l] = x; }
};
template <> struct Lanes<double> {
  static constexpr int n = 1;
  static GS_INLINE double get(double a, int) { return a; }
  static GS_INLINE void set(double &a, int, double x) { a = x; }
};

GS_INLINE double vsqrt(double a)
{
  return sqrt(a);
}
GS_INLINE double vabs(double a)
{
  return fabs(a);
}

// contacts in the lanes of a vector register (GCC and Clang vector extensions): LaneVec<W>
// is the vector of W doubles (W = 2, 4, 8; LaneVec<1> is double).  Lane-wise IEEE
// operations give the results of scalar ones; the kernel compiled for a wider instruction
// set (target attributes, pair_gran_hertz_history_stribeck_opt.cpp) does the same
// operations, in registers of that width.  sqrt and fabs lane by lane: with
// -fno-math-errno (cmake/BuildFlags.cmake) the compiler makes one sqrtpd / andpd of them

template <int W> struct LaneVec;
template <> struct LaneVec<1> {
  typedef double type;
};

#if defined(__GNUC__)
#define GS_CONTACT_LANES 1
typedef double v2d __attribute__((vector_size(16)));
typedef double v4d __attribute__((vector_size(32)));
typedef double v8d __attribute__((vector_size(64)));
template <> struct LaneVec<2> {
  typedef v2d type;
};
template <> struct LaneVec<4> {
  typedef v4d type;
};
template <> struct LaneVec<8> {
  typedef v8d type;
};
template <class T> GS_INLINE T vsqrt(T a)
{
  T r;
  for (int l = 0; l < Lanes<T>::n; l++) r[l] = __builtin_sqrt(a[l]);
  return r;
}
template <class T> GS_INLINE T vabs(T a)
{
  T r;
  for (int l = 0; l < Lanes<T>::n; l++) r[l] = __builtin_fabs(a[l]);
  return r;
}
#else
#define GS_CONTACT_LANES 0
#endif

// a comparison of doubles gives a bool, of vectors a vector of 0 / -1 per lane: whether it
// holds in some lane, in all lanes (one test of the vector, before a loop over the lanes)

GS_INLINE bool any_lane(bool m)
{
  return m;
}
GS_INLINE bool all_lanes(bool m)
{
  return m;
}
template <class M> GS_INLINE bool any_lane(M m)
{
  static_assert(sizeof(M) >= 2 * sizeof(long long), "a vector comparison");
  long long r = 0;
  for (int l = 0; l < (int) (sizeof(M) / sizeof(long long)); l++) r |= m[l];
  return r != 0;
}
template <class M> GS_INLINE bool all_lanes(M m)
{
  static_assert(sizeof(M) >= 2 * sizeof(long long), "a vector comparison");
  long long r = -1;
  for (int l = 0; l < (int) (sizeof(M) / sizeof(long long)); l++) r &= m[l];
  return r != 0;
}

// Hertz factor sqrt(delta Reff) and the effective mass (before rigid bodies and freeze)

template <class T> GS_INLINE T hertz_factor(T radi, T radj, T radsum, T r)
{
  return vsqrt((radsum - r) * radi * radj / radsum);
}
template <class T> GS_INLINE T effective_mass(T mi, T mj)
{
  return mi * mj / (mi + mj);
}

// the state of one contact (or of one per lane)

template <class T> struct Contact {
  // geometry: x_i - x_j, |x_i - x_j|, its inverse and inverse square, r_i + r_j,
  // sqrt(delta Reff), effective mass
  T delx, dely, delz, r, rinv, rsqinv, radsum, polyhertz, meff;
  // relative velocity: normal projection vnnr, normal and tangential parts, sliding
  // velocity of the contact point
  T vnnr, vn1, vn2, vn3, vt1, vt2, vt3, vtr1, vtr2, vtr3;
  // force: normal ccel (along del, per unit r), tangential fs, the cap fn
  T ccel, fs1, fs2, fs3, fn;
};

/* ----------------------------------------------------------------------
   relative velocities from v_i - v_j (vr) and (r_i w_i + r_j w_j) (wsum), then the normal
   force: Hertz + normal damping, limited to >= 0 with limit_damping
------------------------------------------------------------------------- */

template <class T>
GS_INLINE void contact_normal(const HertzSettings &s, Contact<T> &c, T vr1, T vr2, T vr3,
                           T wsum1, T wsum2, T wsum3)
{
  c.vnnr = vr1 * c.delx + vr2 * c.dely + vr3 * c.delz;
  c.vn1 = c.delx * c.vnnr * c.rsqinv;
  c.vn2 = c.dely * c.vnnr * c.rsqinv;
  c.vn3 = c.delz * c.vnnr * c.rsqinv;
  c.vt1 = vr1 - c.vn1;
  c.vt2 = vr2 - c.vn2;
  c.vt3 = vr3 - c.vn3;
  const T wr1 = wsum1 * c.rinv;
  const T wr2 = wsum2 * c.rinv;
  const T wr3 = wsum3 * c.rinv;

  // normal force = Hertzian contact + normal velocity damping

  const T damp = c.meff * s.gamman * c.vnnr * c.rsqinv;
  c.ccel = s.kn * (c.radsum - c.r) * c.rinv - damp;
  c.ccel *= c.polyhertz;
  if (s.limit_damping)
    for (int l = 0; l < Lanes<T>::n; l++)
      if (Lanes<T>::get(c.ccel, l) < 0.0) Lanes<T>::set(c.ccel, l, 0.0);

  // relative velocities

  c.vtr1 = c.vt1 - (c.delz * wr2 - c.dely * wr3);
  c.vtr2 = c.vt2 - (c.delx * wr3 - c.delz * wr1);
  c.vtr3 = c.vt3 - (c.dely * wr1 - c.delx * wr2);
}

/* ----------------------------------------------------------------------
   shear history: advanced by the sliding velocity and rotated into the tangent plane
   (only on steps that update it); returns |S|^2 before the rotation, as stock takes |S|
------------------------------------------------------------------------- */

template <int TDAMP, class T>
GS_INLINE T contact_history(const HertzSettings &s, const Contact<T> &c, int shearupdate, T &s1,
                         T &s2, T &s3)
{
  if (shearupdate) {
    s1 += c.vtr1 * s.dt;
    s2 += c.vtr2 * s.dt;
    s3 += c.vtr3 * s.dt;
  }
  // without tangential damping a capped force implies S != 0 (S = 0 gives F_T = 0): then
  // |S| is not needed
  const T shrsq = TDAMP ? s1 * s1 + s2 * s2 + s3 * s3 : T{} + 1.0;
  if (shearupdate) {
    T rsht = s1 * c.delx + s2 * c.dely + s3 * c.delz;
    rsht *= c.rsqinv;
    s1 -= rsht * c.delx;
    s2 -= rsht * c.dely;
    s3 -= rsht * c.delz;
  }
  return shrsq;
}

/* ----------------------------------------------------------------------
   tangential force = shear spring + tangential damping, and its cap mu(v_T) |F_N|
------------------------------------------------------------------------- */

template <int TDAMP, int STRIBECK, class T>
GS_INLINE void contact_tangential(const HertzSettings &s, Contact<T> &c, T s1, T s2, T s3)
{
  if (TDAMP) {
    c.fs1 = -c.polyhertz * (s.kt * s1 + c.meff * s.gammat * c.vtr1);
    c.fs2 = -c.polyhertz * (s.kt * s2 + c.meff * s.gammat * c.vtr2);
    c.fs3 = -c.polyhertz * (s.kt * s3 + c.meff * s.gammat * c.vtr3);
  } else {
    c.fs1 = -c.polyhertz * (s.kt * s1);
    c.fs2 = -c.polyhertz * (s.kt * s2);
    c.fs3 = -c.polyhertz * (s.kt * s3);
  }
  c.fn = s.xmu * vabs(c.ccel * c.r);
  if (STRIBECK) {
    const T vrelsq = c.vtr1 * c.vtr1 + c.vtr2 * c.vtr2 + c.vtr3 * c.vtr3;
    if (all_lanes(vrelsq <= s.vcsq_lo)) return;    // every lane surely at mu0
    // computed in all lanes, taken in those not surely at mu0
    const T fn_mu = stribeck_mu(s.xmu, s.vc, vsqrt(vrelsq)) * vabs(c.ccel * c.r);
    c.fn = (vrelsq <= s.vcsq_lo) ? c.fn : fn_mu;
  }
}

// |F_T| > fn, decided as sqrt(fsq) > fn (fnsq_lo = CAPMARGIN fn^2); fs = sqrt(fsq) when
// it had to be taken, else left alone

GS_INLINE bool over_cap(double fsq, double fnsq_lo, double fn, double &fs)
{
  if (fsq > fnsq_lo || fnsq_lo < TINY) {
    fs = sqrt(fsq);
    return fs > fn;
  }
  return false;
}

/* ----------------------------------------------------------------------
   the cap in compute(): where |F_T| > fn, the force is scaled onto the cap and the shear
   history set to what gives that force
------------------------------------------------------------------------- */

template <int TDAMP, class T>
GS_INLINE void contact_cap(const HertzSettings &s, Contact<T> &c, T shrsq, T &s1, T &s2, T &s3)
{
  const T fsq = c.fs1 * c.fs1 + c.fs2 * c.fs2 + c.fs3 * c.fs3;
  const T fnsq_lo = c.fn * c.fn * CAPMARGIN;
  // the test of over_cap() on all lanes at once: mostly no lane is near the cap
  if (!any_lane(fsq > fnsq_lo) && !any_lane(fnsq_lo < TINY)) return;
  for (int l = 0; l < Lanes<T>::n; l++) {
    double fs = 0.0;
    const double fn = Lanes<T>::get(c.fn, l);
    if (!over_cap(Lanes<T>::get(fsq, l), Lanes<T>::get(fnsq_lo, l), fn, fs)) continue;
    double fs1 = 0.0, fs2 = 0.0, fs3 = 0.0;
    if (Lanes<T>::get(shrsq, l) != 0.0) {
      double sh1 = Lanes<T>::get(s1, l), sh2 = Lanes<T>::get(s2, l), sh3 = Lanes<T>::get(s3, l);
      if (TDAMP) {
        const double meff = Lanes<T>::get(c.meff, l);
        const double vtr1 = Lanes<T>::get(c.vtr1, l), vtr2 = Lanes<T>::get(c.vtr2, l),
                     vtr3 = Lanes<T>::get(c.vtr3, l);
        sh1 = (fn/fs) * (sh1 + meff*s.gammat*vtr1/s.kt) - meff*s.gammat*vtr1/s.kt;
        sh2 = (fn/fs) * (sh2 + meff*s.gammat*vtr2/s.kt) - meff*s.gammat*vtr2/s.kt;
        sh3 = (fn/fs) * (sh3 + meff*s.gammat*vtr3/s.kt) - meff*s.gammat*vtr3/s.kt;
      } else {
        sh1 = (fn/fs) * sh1;
        sh2 = (fn/fs) * sh2;
        sh3 = (fn/fs) * sh3;
      }
      Lanes<T>::set(s1, l, sh1);
      Lanes<T>::set(s2, l, sh2);
      Lanes<T>::set(s3, l, sh3);
      fs1 = Lanes<T>::get(c.fs1, l) * (fn/fs);
      fs2 = Lanes<T>::get(c.fs2, l) * (fn/fs);
      fs3 = Lanes<T>::get(c.fs3, l) * (fn/fs);
    }
    Lanes<T>::set(c.fs1, l, fs1);
    Lanes<T>::set(c.fs2, l, fs2);
    Lanes<T>::set(c.fs3, l, fs3);
  }
}

/* ----------------------------------------------------------------------
   force on i (del ccel + F_T) and torque arm (rinv del x F_T; torque on i is -radi times
   it, on j -radj times it)
------------------------------------------------------------------------- */

template <class T>
GS_INLINE void contact_force(const Contact<T> &c, T &fx, T &fy, T &fz, T &tor1, T &tor2, T &tor3)
{
  fx = c.delx * c.ccel + c.fs1;
  fy = c.dely * c.ccel + c.fs2;
  fz = c.delz * c.ccel + c.fs3;
  tor1 = c.rinv * (c.dely * c.fs3 - c.delz * c.fs2);
  tor2 = c.rinv * (c.delz * c.fs1 - c.delx * c.fs3);
  tor3 = c.rinv * (c.delx * c.fs2 - c.dely * c.fs1);
}

}    // namespace GranularStribeck
}    // namespace LAMMPS_NS

#endif
