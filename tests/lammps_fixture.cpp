// Test helpers and the MPI-aware main() of the LAMMPS tests
#include "lammps_fixture.h"

#define LAMMPS_LIB_MPI
#include "library.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <regex>

namespace gstest {

static std::string program_name = "test";

std::string strf(const char *format, ...)
{
  char buf[4096];
  va_list ap;
  va_start(ap, format);
  std::vsnprintf(buf, sizeof(buf), format, ap);
  va_end(ap);
  return buf;
}

std::string scratch(const std::string &name)
{
  int np;
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  return program_name + "_np" + std::to_string(np) + "_" + name;
}

LammpsRun::LammpsRun(const std::string &log)
{
  std::vector<const char *> args = {"lmp", "-nocite", "-screen", "none", "-log", log.c_str()};
  handle = lammps_open((int) args.size(), (char **) args.data(), MPI_COMM_WORLD, nullptr);
  if (!handle) throw LammpsError("lammps_open failed");
}

LammpsRun::~LammpsRun()
{
  lammps_close(handle);
}

std::string LammpsRun::error_of(const std::string &cmds, int *type)
{
  lammps_commands_string(handle, cmds.c_str());
  if (type) *type = 0;
  if (!lammps_has_error(handle)) return "";
  char buf[2048];
  int t = lammps_get_last_error_message(handle, buf, sizeof(buf));
  if (type) *type = t;
  return buf;
}

void LammpsRun::command(const std::string &cmd)
{
  auto msg = error_of(cmd);
  if (!msg.empty()) throw LammpsError("LAMMPS error in '" + cmd + "': " + msg);
}

void LammpsRun::file(const std::string &path, const std::map<std::string, std::string> &vars)
{
  for (const auto &kv : vars) command("variable " + kv.first + " index " + kv.second);
  command("include " + path);
}

void LammpsRun::load_plugin(const std::string &path)
{
  // plugin load of a missing or broken file only prints "Open of file ... failed"; and
  // since LAMMPS 2026 the styles of a plugin loaded earlier in this process are known to
  // every later instance, so has_style alone cannot tell that this load failed
  if (!std::ifstream(path)) throw LammpsError("plugin file " + path + " not found");
  command("plugin load " + path);
  if (!lammps_has_style(handle, "pair", "gran/hertz/history/stribeck"))
    throw LammpsError("plugin load " + path + " did not register gran/hertz/history/stribeck");
}

double LammpsRun::thermo(const char *keyword)
{
  return lammps_get_thermo(handle, keyword);
}

std::vector<double> LammpsRun::gather3(const char *name)
{
  auto natoms = (int) lammps_get_natoms(handle);
  std::vector<double> out(3 * (size_t) natoms);
  lammps_gather_atoms(handle, (char *) name, 1, 3, out.data());
  return out;
}

int LammpsRun::me() const
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me;
}

void setup_two_spheres(LammpsRun &lmp, const TwoSpheres &spec)
{
  const int k = spec.axis - 'x';
  if (k < 0 || k > 2) throw std::invalid_argument("TwoSpheres: axis must be x, y or z");
  double lo[3] = {5.0, 5.0, 5.0}, hi[3] = {5.0, 5.0, 5.0};
  lo[k] -= 0.5 * spec.distance;
  hi[k] += 0.5 * spec.distance;
  lmp.command(strf(R"(
    units cgs
    atom_style %s
    atom_modify map array
    boundary %s
    newton %s
    %s
    region box block 0 10 0 10 0 10
    create_box 1 box
    create_atoms 1 single %.17g %.17g %.17g
    create_atoms 1 single %.17g %.17g %.17g
    group lower id 1
    group upper id 2)",
                   spec.atom_style.c_str(), spec.boundary.c_str(), spec.newton.c_str(),
                   spec.ghost_velocities ? "comm_modify vel yes" : "", lo[0], lo[1], lo[2],
                   hi[0], hi[1], hi[2]));
  if (spec.atom_style == "atomic")
    lmp.command("mass * 1.0");
  else
    lmp.command(strf("set atom * diameter %.17g\nset atom * density %.17g", spec.diameter,
                     spec.density));
}

std::vector<std::string> thermo_lines(const std::string &logfile)
{
  std::ifstream in(logfile);
  std::vector<std::string> lines;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (std::regex_search(line, std::regex("^\\s*Step\\s"))) {
      inside = true;
      lines.push_back(line);
    } else if (line.rfind("Loop time", 0) == 0) {
      inside = false;
    } else if (inside) {
      lines.push_back(line);
    }
  }
  return lines;
}

AtomState gather_atoms(LammpsRun &lmp)
{
  return {lmp.gather3("x"), lmp.gather3("v"), lmp.gather3("f"), lmp.gather3("omega"),
          lmp.gather3("torque")};
}

void expect_same_atoms(const AtomState &a, const AtomState &b)
{
  ASSERT_EQ(a.x.size(), b.x.size());
  size_t nx = 0, nf = 0, nt = 0;
  for (size_t i = 0; i < a.x.size(); i++) {
    nx += (a.x[i] != b.x[i]) + (a.v[i] != b.v[i]) + (a.omega[i] != b.omega[i]);
    nf += (a.f[i] != b.f[i]);
    nt += (a.torque[i] != b.torque[i]);
  }
  EXPECT_EQ(nx, 0u) << "positions/velocities/angular velocities differ";
  EXPECT_EQ(nf, 0u) << "forces differ";
  EXPECT_EQ(nt, 0u) << "torques differ";
}

}    // namespace gstest

// gtest main for MPI: every rank runs every test, only rank 0 prints
int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  std::string prog = argv[0];
  gstest::program_name = prog.substr(prog.find_last_of('/') + 1);
  ::testing::InitGoogleTest(&argc, argv);
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int rv = RUN_ALL_TESTS();
  MPI_Finalize();
  return rv;
}
