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

#include "pair_gran_hertz_history_stribeck.h"
#include "thr_omp.h"

namespace LAMMPS_NS {

// gran/hertz/history/stribeck on the threads of the OPENMP package, in the way of stock's
// gran/hertz/history/omp (ThrOMP: atoms I split among threads, per-thread force, torque
// and tallies reduced at the end); see doc/pair_gran_hertz_history_stribeck_omp.rst

class PairGranHertzHistoryStribeckOMP : public PairGranHertzHistoryStribeck, public ThrOMP {
 public:
  PairGranHertzHistoryStribeckOMP(class LAMMPS *);
  void compute(int, int) override;
  double memory_usage() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
