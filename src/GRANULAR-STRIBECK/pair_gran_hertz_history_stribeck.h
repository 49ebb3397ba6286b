/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(gran/hertz/history/stribeck,PairGranHertzHistoryStribeck);
// clang-format on
#else

#ifndef LMP_PAIR_GRAN_HERTZ_HISTORY_STRIBECK_H
#define LMP_PAIR_GRAN_HERTZ_HISTORY_STRIBECK_H

#include "atom.h"
#include "force.h"
#include "neigh_list.h"
#include "fix_neigh_history.h"
#include "pair_gran_hertz_history.h"
#include "hertz_stribeck_contact.h"

#include <cmath>

namespace LAMMPS_NS {

// gran/hertz/history whose Coulomb cap uses the Stribeck law mu(v_T) of stribeck_friction.h
// and which tallies the elastic energy of its contacts

class PairGranHertzHistoryStribeck : public PairGranHertzHistory {
 public:
  PairGranHertzHistoryStribeck(class LAMMPS *);
  void compute(int, int) override;
  void settings(int, char **) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;

 protected:
  double vc;    // onset speed of the weakening, +infinity for none

  // the settings a contact uses (inline: a loop's copy of them then stays in registers)
  GranularStribeck::HertzSettings contact_settings() const
  {
    return GranularStribeck::HertzSettings(kn, kt, gamman, gammat, xmu, vc, dt, limit_damping);
  }

  void update_rigid_masses();

  // stock's compute() loop over the atoms ilist[iifrom..iito) of the neighbour list,
  // forces and torques added to f and torque; tally(i, j, evdwl, fx, fy, fz, delx, dely,
  // delz) for each contact when evflag (compute(): ev_tally_xyz; /omp: its thread's)
  template <class Tally>
  void compute_loop(int iifrom, int iito, int shearupdate, double **f, double **torque,
                    const Tally &tally);

  // a touching pair i, j (del = x_i - x_j, rsq < radsum^2; compute(),
  // single() and the /omp variant): its geometry, masses, velocities and normal force
  void contact_setup(const GranularStribeck::HertzSettings &, int i, int j, double delx,
                     double dely, double delz, double rsq, double radsum,
                     GranularStribeck::Contact<double> &) const;
  // then, in compute(): the history advanced and capped, force and torque (times
  // factor_lj) added to f and torque of i, and of j if newton_pair or j is owned
  void contact_apply(const GranularStribeck::HertzSettings &, int i, int j, int shearupdate,
                     int newton_pair, int nlocal, double factor_lj, double *shear,
                     GranularStribeck::Contact<double> &, double **f, double **torque,
                     double &fx, double &fy, double &fz) const;
};

/* ----------------------------------------------------------------------
   the loop of stock PairGranHertzHistory::compute() (LAMMPS 4Feb2025); STRIBECK: the
   contact is that of hertz_stribeck_contact.h and its elastic energy is tallied
------------------------------------------------------------------------- */

template <class Tally>
void PairGranHertzHistoryStribeck::compute_loop(int iifrom, int iito, int shearupdate,
                                                double **f, double **torque, const Tally &tally)
{
  // clang-format off
  int i,j,ii,jj,jnum;
  double xtmp,ytmp,ztmp,delx,dely,delz,fx,fy,fz;
  double radi,radj,radsum,rsq,factor_lj,evdwl;
  int *ilist,*jlist,*numneigh,**firstneigh;
  int *touch,**firsttouch;
  double *shear,*allshear,**firstshear;

  const GranularStribeck::HertzSettings s = contact_settings();
  evdwl = 0.0;
  double **x = atom->x;
  double *radius = atom->radius;
  int nlocal = atom->nlocal;
  int newton_pair = force->newton_pair;
  double *special_lj = force->special_lj;

  ilist = list->ilist;
  numneigh = list->numneigh;
  firstneigh = list->firstneigh;
  firsttouch = fix_history->firstflag;
  firstshear = fix_history->firstvalue;

  // loop over neighbors of my atoms

  for (ii = iifrom; ii < iito; ii++) {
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

        // STRIBECK: the contact of hertz_stribeck_contact.h (stock's operations, the cap
        // mu(vrel) |F_N|)

        GranularStribeck::Contact<double> c;
        contact_setup(s,i,j,delx,dely,delz,rsq,radsum,c);
        touch[jj] = 1;
        shear = &allshear[3*jj];
        contact_apply(s,i,j,shearupdate,newton_pair,nlocal,factor_lj,shear,c,f,torque,
                      fx,fy,fz);

        // STRIBECK: elastic energy of the contact, Hertz normal + tangential spring

        if (eflag_either)
          evdwl = factor_lj *
            GranularStribeck::hertz_elastic_energy(s.kn,s.kt,c.polyhertz,radsum-c.r,shear);

        if (evflag) tally(i,j,evdwl,fx,fy,fz,delx,dely,delz);
      }
    }
  }
  // clang-format on
}

/* ----------------------------------------------------------------------
   inline: the loop above and single() call them per contact
------------------------------------------------------------------------- */

GS_INLINE void PairGranHertzHistoryStribeck::contact_setup(const GranularStribeck::HertzSettings &s,
                                                        int i, int j, double delx, double dely,
                                                        double delz, double rsq, double radsum,
                                                        GranularStribeck::Contact<double> &c) const
{
  using namespace GranularStribeck;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  double **v = atom->v;
  double **omega = atom->omega;
  const double radi = radius[i], radj = radius[j];
  c.delx = delx;
  c.dely = dely;
  c.delz = delz;
  c.r = sqrt(rsq);
  c.rinv = 1.0 / c.r;
  c.rsqinv = 1.0 / rsq;
  c.radsum = radsum;

  // meff = effective mass of pair of particles
  // if I or J part of rigid body, use body mass
  // if I or J is frozen, meff is other particle

  double mi = rmass[i];
  double mj = rmass[j];
  if (fix_rigid) {
    if (mass_rigid[i] > 0.0) mi = mass_rigid[i];
    if (mass_rigid[j] > 0.0) mj = mass_rigid[j];
  }
  c.meff = effective_mass(mi, mj);
  if (atom->mask[i] & freeze_group_bit) c.meff = mj;
  if (atom->mask[j] & freeze_group_bit) c.meff = mi;
  c.polyhertz = hertz_factor(radi, radj, radsum, c.r);

  // relative translational and rotational velocity, normal force

  contact_normal(s, c, v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2],
                 radi * omega[i][0] + radj * omega[j][0], radi * omega[i][1] + radj * omega[j][1],
                 radi * omega[i][2] + radj * omega[j][2]);
}

GS_INLINE void PairGranHertzHistoryStribeck::contact_apply(
    const GranularStribeck::HertzSettings &s, int i, int j, int shearupdate, int newton_pair,
    int nlocal, double factor_lj, double *shear, GranularStribeck::Contact<double> &c,
    double **f, double **torque, double &fx, double &fy, double &fz) const
{
  using namespace GranularStribeck;

  // shear history effects, tangential force, rescaled to the cap if needed

  const double shrsq = contact_history<1>(s, c, shearupdate, shear[0], shear[1], shear[2]);
  contact_tangential<1, 1>(s, c, shear[0], shear[1], shear[2]);
  contact_cap<1>(s, c, shrsq, shear[0], shear[1], shear[2]);

  // forces & torques

  double tor1, tor2, tor3;
  contact_force(c, fx, fy, fz, tor1, tor2, tor3);
  fx *= factor_lj;
  fy *= factor_lj;
  fz *= factor_lj;
  f[i][0] += fx;
  f[i][1] += fy;
  f[i][2] += fz;

  tor1 *= factor_lj;
  tor2 *= factor_lj;
  tor3 *= factor_lj;
  const double radi = atom->radius[i], radj = atom->radius[j];
  torque[i][0] -= radi * tor1;
  torque[i][1] -= radi * tor2;
  torque[i][2] -= radi * tor3;

  if (newton_pair || j < nlocal) {
    f[j][0] -= fx;
    f[j][1] -= fy;
    f[j][2] -= fz;
    torque[j][0] -= radj * tor1;
    torque[j][1] -= radj * tor2;
    torque[j][2] -= radj * tor3;
  }
}

}    // namespace LAMMPS_NS

#endif
#endif
