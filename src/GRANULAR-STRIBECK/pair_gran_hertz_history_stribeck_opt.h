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
  void init_style() override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

 protected:
  // the contacts of a block of atoms I (at most CAP neighbours): atoms j and i, shear
  // history, rsq, del x y z; one object, so that one pointer reaches all its arrays.
  // MAXLANES more entries: the last vector of a block is filled up with copies of its
  // last contact
  static constexpr int CAP = 256, MAXLANES = 8;
  struct Contacts {
    int cj[CAP + MAXLANES], ci[CAP + MAXLANES];
    double *csh[CAP + MAXLANES];
    double rsq[CAP + MAXLANES], dx[CAP + MAXLANES], dy[CAP + MAXLANES], dz[CAP + MAXLANES];
  };
  Contacts *contact_buffer;

  // the kernel compute() runs: the contacts 1, 2, 4 or 8 at a time (lanes), in code for
  // the x86-64 baseline, AVX2 or AVX-512F (kernel); chosen in init_style(): the widest
  // the CPU has, or the width in the environment variable GRANULAR_STRIBECK_LANES
  enum Kernel { BASE_1, BASE_2, AVX2_4, AVX2_8, AVX512_8 };
  int kernel, lanes;
  const char *kernel_isa;
  bool kernel_logged;
  void choose_kernel();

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

  // eval<W, ...>: the kernel with W lanes, inlined into one function per instruction set
  // (eval_base, eval_avx2, eval_avx512: the same code in registers of that width)
  template <int W, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
  void eval(int iifrom, int iito, double **f, double **torque, Contacts &cb, void *thr);
  template <int W, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
  void eval_base(int iifrom, int iito, double **f, double **torque, Contacts &cb, void *thr);
  template <int W, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
  void eval_avx2(int iifrom, int iito, double **f, double **torque, Contacts &cb, void *thr);
  template <int W, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
  void eval_avx512(int iifrom, int iito, double **f, double **torque, Contacts &cb, void *thr);
  // the contacts k .. k+W-1 of the block, of which the first m are stored
  template <class T, int NEWTON_PAIR, int EVFLAG, int TDAMP, int STRIBECK>
  void contacts(const GranularStribeck::HertzSettings &, const Block &, const Contacts &, int k,
                int m, int shearupdate, void *thr);
};

}    // namespace LAMMPS_NS

#endif
#endif
