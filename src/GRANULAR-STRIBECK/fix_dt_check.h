/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dt/check,FixDtCheck);
// clang-format on
#else

#ifndef LMP_FIX_DT_CHECK_H
#define LMP_FIX_DT_CHECK_H

#include "fix.h"

namespace LAMMPS_NS {

// stops a run with an error naming the timestep when it exceeds a factor times the stable
// limit of a compute dt/granular, when atoms are lost or when a position or velocity is not
// finite

class FixDtCheck : public Fix {
 public:
  FixDtCheck(class LAMMPS *, int, char **);
  ~FixDtCheck() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;

 private:
  char *idcompute;
  class Compute *compute;
  double factor;
  double limit;    // the limit at the last check, 0 before the first
  bigint natoms0;
  int nlimit;      // evaluate the limit on every nlimit-th check
  bigint ncheck;   // checks in this run

  void check();
};

}    // namespace LAMMPS_NS

#endif
#endif
