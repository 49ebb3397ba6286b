/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR-STRIBECK: speed-weakening friction for LAMMPS granular styles
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifndef LMP_STRIBECK_FRICTION_H
#define LMP_STRIBECK_FRICTION_H

namespace LAMMPS_NS {
namespace GranularStribeck {

/* ----------------------------------------------------------------------
   Stribeck friction coefficient (Lo & Tsai; Tsai et al. PRR 6, 023065):

     mu(vt) = mu0              for vt <= vc
     mu(vt) = mu0 * vc / vt    for vt >  vc

   vt = sliding speed of the contact (>= 0), vc = onset speed of the weakening (>= 0).
   vc = +infinity gives mu0 exactly (Coulomb); vc = 0 gives 0 for every vt > 0.
   mu is continuous at vt = vc; on the weakening branch mu(vt)*vt = mu0*vc is constant.
------------------------------------------------------------------------- */

// T: double, or a GCC vector of doubles (the opt kernel's lanes: lane by lane the same)
template <class T> inline T stribeck_mu(double mu0, double vc, T vt)
{
  return (vt <= vc) ? mu0 : mu0 * vc / vt;
}

/* ----------------------------------------------------------------------
   elastic energy stored in one Hertzian contact with shear history

     E = (2/5) kn sqrt(Reff) delta^(5/2) + (1/2) kt sqrt(delta Reff) |S|^2

   polyhertz = sqrt(delta*Reff).  The first term integrates the elastic normal force
   kn*delta*sqrt(delta*Reff) over the overlap; the second is the energy of the tangential
   spring of stiffness kt*sqrt(delta*Reff) stretched by the shear displacement S (exact at
   fixed overlap; the spring stiffens with delta, so it is not a potential of delta and S).
------------------------------------------------------------------------- */

inline double hertz_elastic_energy(double kn, double kt, double polyhertz, double delta,
                                   const double *shear)
{
  const double s2 = shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2];
  return polyhertz * (0.4 * kn * delta * delta + 0.5 * kt * s2);
}

}    // namespace GranularStribeck
}    // namespace LAMMPS_NS

#endif
