/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(stress/wall,ComputeStressWall);
// clang-format on
#else

#ifndef LMP_COMPUTE_STRESS_WALL_H
#define LMP_COMPUTE_STRESS_WALL_H

#include "compute.h"

namespace LAMMPS_NS {

// traction that the other atoms exert through granular pair forces (normal and tangential,
// from Pair::single()) on a wall made of the atoms of the group, per x-y cross-section area

class ComputeStressWall : public Compute {
 public:
  ComputeStressWall(class LAMMPS *, int, char **);
  ~ComputeStressWall() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_vector() override;

 private:
  enum { AUTO, LOWER, UPPER };
  int side;    // which side of the packing the wall is on, AUTO: decided in init()
  int nz;      // outward normal of the wall along z, +1 (upper) or -1 (lower)

  class NeighList *list;
  class Pair *pair;

  int outward_normal();
};

}    // namespace LAMMPS_NS

#endif
#endif
