// Test helpers: one LAMMPS instance driven through the library interface
#ifndef GS_LAMMPS_FIXTURE_H
#define GS_LAMMPS_FIXTURE_H

#ifndef LAMMPS_LIB_MPI
#define LAMMPS_LIB_MPI    // lammps_open() with an MPI communicator
#endif
#include "library.h"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gstest {

// a LAMMPS error, with its message, raised by LammpsRun::command()
struct LammpsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// a test that makes LAMMPS stop with an ERROR needs a LAMMPS built with exceptions (always
// since 2023; an option before, off in Debian's 29Sep2021): without them the error ends the
// whole test process
#define GS_SKIP_WITHOUT_EXCEPTIONS()                                                         \
  if (!lammps_config_has_exceptions())                                                     \
  GTEST_SKIP() << "this LAMMPS was built without LAMMPS_EXCEPTIONS: an ERROR would end the " \
                  "test process"

class LammpsRun {
 public:
  // log to the file `log` ("none" for no log), screen output off
  explicit LammpsRun(const std::string &log = "none");
  ~LammpsRun();
  LammpsRun(const LammpsRun &) = delete;
  LammpsRun &operator=(const LammpsRun &) = delete;

  void command(const std::string &cmd);    // throws LammpsError on a LAMMPS error
  // the error message of the first failing command of `cmds` ("" if none) and, through
  // `type`, its kind: 1 for error->all() (every rank), 2 for error->one()
  std::string error_of(const std::string &cmds, int *type = nullptr);
  // run an input file with -var style index variables
  void file(const std::string &path, const std::map<std::string, std::string> &vars = {});
  // plugin load, and check that the pair style is then known (plugin load alone is silent)
  void load_plugin(const std::string &path = GS_PLUGIN);

  double thermo(const char *keyword);
  // per-atom vector quantity ("x", "v", "f", "omega", "torque"), ordered by atom ID
  std::vector<double> gather3(const char *name);
  int me() const;
  void *handle;
};

// the per-atom state of a run (gather3 of x, v, f, omega, torque), ordered by atom ID
struct AtomState {
  std::vector<double> x, v, f, omega, torque;
};
AtomState gather_atoms(LammpsRun &lmp);
// a and b the same to the last bit: counts of differing components, as gtest failures
void expect_same_atoms(const AtomState &a, const AtomState &b);

// two spheres in a 10 cm cubic box, cgs units, their centres `distance` apart along
// `axis` around the box centre (5, 5, 5): atom 1 below, atom 2 above; groups lower (atom 1)
// and upper (atom 2); atom_modify map array; both at rest
struct TwoSpheres {
  double distance = 0.99;               // centre distance (cm); < 1: overlapping
  char axis = 'x';
  double diameter = 1.0;                // cm
  double density = 1.0;                 // g/cm^3
  std::string atom_style = "sphere";    // "atomic": no radius, mass 1 instead
  std::string boundary = "p p p";
  std::string newton = "on";
  bool ghost_velocities = true;         // comm_modify vel yes
};
void setup_two_spheres(LammpsRun &lmp, const TwoSpheres &spec = {});

// the thermo lines (between the "Step" header and "Loop time") of a LAMMPS log file
std::vector<std::string> thermo_lines(const std::string &logfile);

// printf-style formatting into a std::string
std::string strf(const char *format, ...) __attribute__((format(printf, 1, 2)));

// a file name unique to this test program and its number of ranks: test programs, and the
// 1- and 2-rank runs of one program, may run at the same time in the same folder
std::string scratch(const std::string &name);

}    // namespace gstest

#endif
