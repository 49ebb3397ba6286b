/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(gran/hertz/history/stribeck/opt,PairGranHertzHistoryStribeckOpt);
// clang-format on
#else

#ifndef LMP_PAIR_GRAN_HERTZ_HISTORY_STRIBECK_OPT_H
#define LMP_PAIR_GRAN_HERTZ_HISTORY_STRIBECK_OPT_H

#include "pair_gran_hertz_history_stribeck.h"

#include "atom.h"

namespace LAMMPS_NS {

// gran/hertz/history/stribeck with a compute() specialised at compile time on what the run
// uses (the OPT-package way); same settings, restart data, single() and results, digit for
// digit: see doc/pair_gran_hertz_history_stribeck_opt.rst

class PairGranHertzHistoryStribeckOpt : public PairGranHertzHistoryStribeck {
 public:
  PairGranHertzHistoryStribeckOpt(class LAMMPS *);
  ~PairGranHertzHistoryStribeckOpt() override;
  void compute(int, int) override;
  double memory_usage() override;

 protected:
  // the contacts of a block of atoms I (at most CAP neighbours): atoms j and i, shear
  // history, rsq, del x y z; one object, so that one pointer reaches all its arrays
  static constexpr int CAP = 256;
  struct Contacts {
    int cj[CAP], ci[CAP];
    double *csh[CAP];
    double rsq[CAP], dx[CAP], dy[CAP], dz[CAP];
  };
  Contacts *contact_buffer;

  // the per-atom arrays and the freeze group bit, as locals of eval()
  struct Block {
    const double *v, *omega;
    double *f, *torque;
    const double *radius, *mass;
    const int *mask;
    int nlocal, freeze_bit;
  };

  // special bonds scale or skip pairs, fix rigid replaces masses by body masses: then the
  // exact path (compute_loop()) instead of the kernel
  bool needs_exact_path() const { return atom->molecular != Atom::ATOMIC || fix_rigid; }

  // the kernel over the atoms ilist[iifrom..iito), forces and torques added to f and
  // torque, contacts gathered in cb: compute() runs it over all atoms, each thread of the
  // /omp variant over its share into its own arrays (thr: its ThrData, else nullptr)
  void eval_range(int iifrom, int iito, double **f, double **torque, Contacts &cb, void *thr);
  // energy and virial of one contact when evflag: ev_tally_xyz(); the /omp variant's
  // into its thread's accumulators
  virtual void tally_contact(int i, int j, int nlocal, int newton_pair, double evdwl, double fx,
                             double fy, double fz, double delx, double dely, double delz,
                             void * /*thr*/)
  {
    ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, delx, dely, delz);
  }

  template <int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
  void eval(int iifrom, int iito, double **f, double **torque, Contacts &cb, void *thr);
  template <class T, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
  void contacts(const GranularStribeck::HertzSettings &, const Block &, const Contacts &, int,
                int, void *thr);
};

}    // namespace LAMMPS_NS

#endif
#endif
