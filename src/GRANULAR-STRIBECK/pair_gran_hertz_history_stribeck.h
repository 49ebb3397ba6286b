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

#include "pair_gran_hertz_history.h"
#include "hertz_stribeck_contact.h"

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

  GranularStribeck::HertzSettings contact_settings() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
