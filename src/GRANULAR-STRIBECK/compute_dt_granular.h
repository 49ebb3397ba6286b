/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(dt/granular,ComputeDtGranular);
// clang-format on
#else

#ifndef LMP_COMPUTE_DT_GRANULAR_H
#define LMP_COMPUTE_DT_GRANULAR_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

// the stable timestep of velocity Verlet for the current contacts of the gran/hooke and
// gran/hertz pair styles: damping rate and contact stiffness, grain by grain (Gershgorin)
// or for the whole packing (power iteration)

class ComputeDtGranular : public Compute {
 public:
  ComputeDtGranular(class LAMMPS *, int, char **);
  ~ComputeDtGranular() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  double compute_scalar() override;
  void compute_vector() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  enum { GERSHGORIN, POWER };

 private:
  int method;        // GERSHGORIN or POWER
  int niter;         // power iterations
  bigint last;       // timestep of the last evaluation during a run, -1 otherwise
  class NeighList *list;
  class Pair *pair;

  int nmax;
  double **acc;      // per atom: the sums of the Gershgorin bound, then the power iterates
  double **uvec;     // per atom: the iterate of the power method
  int commcol;       // columns of acc packed by the reverse communication
  double **commbuf;  // the array the communication packs (acc or uvec)

  // contacts of the current configuration: local indices, unit normal, damping and normal
  // stiffness coefficients (force per velocity, force per length)

  std::vector<int> ci, cj;
  std::vector<double> cn, cdamp, cstiff;

  void evaluate();
  double power(const std::vector<double> &);
};

}    // namespace LAMMPS_NS

#endif
#endif
