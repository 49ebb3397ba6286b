/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(gran/hertz/history/stribeck/omp,PairGranHertzHistoryStribeckOMP);
// clang-format on
#else

#ifndef LMP_PAIR_GRAN_HERTZ_HISTORY_STRIBECK_OMP_H
#define LMP_PAIR_GRAN_HERTZ_HISTORY_STRIBECK_OMP_H

#include "pair_gran_hertz_history_stribeck_opt.h"
#include "thr_omp.h"

namespace LAMMPS_NS {

// gran/hertz/history/stribeck on the threads of the OPENMP package, in the way of stock's
// gran/hertz/history/omp (ThrOMP: atoms I split among threads, per-thread force, torque
// and tallies reduced at the end); each thread runs the kernel of the opt variant (digit
// for digit the serial style's contact) over its atoms; see
// doc/pair_gran_hertz_history_stribeck_omp.rst

class PairGranHertzHistoryStribeckOMP : public PairGranHertzHistoryStribeckOpt, public ThrOMP {
 public:
  PairGranHertzHistoryStribeckOMP(class LAMMPS *);
  ~PairGranHertzHistoryStribeckOMP() override;
  void compute(int, int) override;
  double memory_usage() override;

 protected:
  void tally_contact(int i, int j, int nlocal, int newton_pair, double evdwl, double fx,
                     double fy, double fz, double delx, double dely, double delz,
                     void *thr) override;

  Contacts *thread_buffers;    // one contact buffer per thread
  int nthread_buffers;
};

}    // namespace LAMMPS_NS

#endif
#endif
