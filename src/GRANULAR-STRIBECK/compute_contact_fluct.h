/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(contact/fluct,ComputeContactFluct);
// clang-format on
#else

#ifndef LMP_COMPUTE_CONTACT_FLUCT_H
#define LMP_COMPUTE_CONTACT_FLUCT_H

#include "compute.h"

namespace LAMMPS_NS {

// mean contact number Z of a group, its spread over the atoms and the rattler fraction, of
// the current configuration (no state: time statistics belong to fix ave/time)

class ComputeContactFluct : public Compute {
 public:
  ComputeContactFluct(class LAMMPS *, int, char **);
  ~ComputeContactFluct() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_vector() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  int nmax;
  class NeighList *list;
  double *contact;    // contact number of each owned and ghost atom
};

}    // namespace LAMMPS_NS

#endif
#endif
