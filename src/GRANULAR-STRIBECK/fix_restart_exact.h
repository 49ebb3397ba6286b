/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(restart/exact,FixRestartExact);
// clang-format on
#else

#ifndef LMP_FIX_RESTART_EXACT_H
#define LMP_FIX_RESTART_EXACT_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

// writes restart files during a run from which a run continues digit for digit: only at
// steps where the run has just reneighboured and sorted its atoms (what the setup of the
// continuing run does), with the forces and torques of the step; the continuing run's
// setup puts those back, and the contact histories as they were before the setup capped
// them (doc/reliability.md, "Faults and resume")

class FixRestartExact : public Fix {
 public:
  FixRestartExact(class LAMMPS *, int, char **);
  ~FixRestartExact() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void pre_force(int) override {}
  void end_of_step() override;
  double compute_vector(int) override;

  void write_restart(FILE *) override;
  void restart(char *) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 private:
  bigint every;          // aim at a restart file every this many steps
  bigint avoid;          // never at a multiple of this (a sample step of the deck), 0: any
  bigint next;           // first step at which the next file may be written
  bigint last_nextsort;  // atom->nextsort at the end of the previous step
  char *file;
  char *idsave;          // fix whose global vector is saved with the file
  class Fix *fsave;
  int nsave;

  double **ft;           // per atom: force and torque at the step of the file
  bigint saved_step;     // step of the file written last
  double *saved;         // the saved vector at that step
  double *from;          // the saved vector of the file this run was read from
  int restored;          // per-atom and global data came from a restart file
  bigint restored_step;  // the step of that file, 0: none

  std::vector<int> hflag;     // contact histories after the setup's neighbour build
  std::vector<double> hvalue;
  double ncontact_file;       // touching contacts in the history fixes at the file's step
  double ncontacts();
  void history(bool);
  void write_file();
};

}    // namespace LAMMPS_NS

#endif
#endif
