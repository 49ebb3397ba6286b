/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   GRANULAR-STRIBECK plugin package; see its README.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the largest stable timestep of velocity Verlet (fix nve, nve/sphere) for the current
   contacts of gran/hooke, gran/hooke/history, gran/hertz/history and
   gran/hertz/history/stribeck (doc/compute_dt_granular.rst, doc/timestep.md)

   Each contact contributes a normal damping coefficient c = meff*gamma_n*p and a normal
   stiffness k = kn*p (Hooke, p = 1) or 1.5*kn*p (Hertz, p = sqrt(delta*R_eff)), plus a
   tangential spring kt*p and damping meff*gamma_t*p.  Velocity Verlet evaluates the
   damping with the half-step velocity; for one mode x'' = -w^2 x - c x' it is stable iff
   c dt < 2 and (w dt)^2 + 2 c dt < 4, i.e. dt < 4/(c + sqrt(c^2 + 4 w^2)).  The largest
   damping rate c and the largest squared frequency w^2 of the packing are the largest
   eigenvalues of M^-1/2 C M^-1/2 and M^-1/2 K M^-1/2 (frozen atoms do not move):
   method gershgorin bounds them grain by grain, method power finds them by power
   iteration.
------------------------------------------------------------------------- */

#include "compute_dt_granular.h"
#include "gs_lammps_compat.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_gran_hertz_history.h"
#include "pair_gran_hooke_history.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;

namespace {

// the settings of the granular pair style: the plugin's style by extract(), a stock one
// through the accessor of gs_lammps_compat.h

GSCompat::GranSettings settings_of(Pair *pair)
{
  int dim;
  auto kn = (double *) pair->extract("kn", dim);
  if (kn)
    return {*kn,
            *(double *) pair->extract("kt", dim),
            *(double *) pair->extract("gamman", dim),
            *(double *) pair->extract("gammat", dim),
            *(double *) pair->extract("mu0", dim),
            *(int *) pair->extract("freeze_group_bit", dim)};
  return GSCompat::stock_gran_settings(dynamic_cast<PairGranHookeHistory *>(pair));
}

// a translation plus a rotation of a solid sphere moves its contact point tangentially with
// the compliance 1/m + R^2/I = 3.5/m

constexpr double TANGENTIAL = 3.5;


// columns of the per-atom sums of the Gershgorin bound

enum { DC = 0, DK = 6, SC = 12, SK = 13, TC = 14, TK = 15, NC = 16, NCOL = 17 };

// largest eigenvalue of the symmetric 3x3 matrix (xx yy zz xy xz yz)

double eigmax3(const double *a)
{
  const double p1 = a[3] * a[3] + a[4] * a[4] + a[5] * a[5];
  const double q = (a[0] + a[1] + a[2]) / 3.0;
  if (p1 <= 1e-30 * q * q) return std::max(a[0], std::max(a[1], a[2]));
  const double p2 = (a[0] - q) * (a[0] - q) + (a[1] - q) * (a[1] - q) + (a[2] - q) * (a[2] - q) +
      2.0 * p1;
  const double p = sqrt(p2 / 6.0);
  const double b0 = (a[0] - q) / p, b1 = (a[1] - q) / p, b2 = (a[2] - q) / p;
  const double b3 = a[3] / p, b4 = a[4] / p, b5 = a[5] / p;
  const double detb = b0 * (b1 * b2 - b5 * b5) - b3 * (b3 * b2 - b5 * b4) + b4 * (b3 * b5 - b1 * b4);
  const double r = std::max(-1.0, std::min(1.0, 0.5 * detb));
  return q + 2.0 * p * cos(acos(r) / 3.0);
}

// the limit of one mode with damping rate c and squared frequency w2

double dtmode(double c, double w2)
{
  const double s = c + sqrt(c * c + 4.0 * w2);
  return (s > 0.0) ? 4.0 / s : std::numeric_limits<double>::infinity();
}

}    // namespace

/* ---------------------------------------------------------------------- */

ComputeDtGranular::ComputeDtGranular(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), method(POWER), niter(50), last(-1), list(nullptr),
    pair(nullptr), nmax(0), acc(nullptr), uvec(nullptr), commcol(0), commbuf(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "method") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute dt/granular method", error);
      if (strcmp(arg[iarg + 1], "gershgorin") == 0)
        method = GERSHGORIN;
      else if (strcmp(arg[iarg + 1], "power") == 0)
        method = POWER;
      else
        error->all(FLERR, "Compute dt/granular method {}: must be gershgorin or power",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "iterations") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "compute dt/granular iterations", error);
      niter = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (niter < 1)
        error->all(FLERR, "Compute dt/granular iterations {}: must be at least 1", niter);
      iarg += 2;
    } else
      error->all(FLERR, "Compute dt/granular: unknown keyword {}", arg[iarg]);
  }

  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Compute dt/granular requires atom attributes radius and rmass");

  scalar_flag = vector_flag = 1;
  size_vector = 7;
  extscalar = extvector = 0;
  comm_forward = 3;
  comm_reverse = NCOL;
  vector = new double[size_vector];
  for (int m = 0; m < size_vector; m++) vector[m] = 0.0;
  scalar = 0.0;
}

/* ---------------------------------------------------------------------- */

ComputeDtGranular::~ComputeDtGranular()
{
  memory->destroy(acc);
  memory->destroy(uvec);
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeDtGranular::init()
{
  last = -1;
  pair = force->pair;
  if (!pair || !dynamic_cast<PairGranHookeHistory *>(pair))
    error->all(FLERR,
               "Compute dt/granular requires pair style gran/hooke, gran/hooke/history, "
               "gran/hertz/history or gran/hertz/history/stribeck, not {}",
               force->pair_style ? force->pair_style : "none");

  GSCompat::request_neighbors(neighbor, this, instance_me,
                              GSCompat::NEIGH_SIZE | GSCompat::NEIGH_OCCASIONAL);
}

/* ---------------------------------------------------------------------- */

void ComputeDtGranular::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

double ComputeDtGranular::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  evaluate();
  return scalar;
}

/* ----------------------------------------------------------------------
   vector[0] = the timestep limit of the method (= the scalar)
   vector[1] = its damping part 2/c, vector[2] = its elastic part 2/w
   vector[3] = the Gershgorin limit (= vector[0] for method gershgorin)
   vector[4] = ID of the grain with the smallest Gershgorin limit, vector[5] its contacts
   vector[6] = the largest overlap of a contact of a group atom
------------------------------------------------------------------------- */

void ComputeDtGranular::compute_vector()
{
  invoked_vector = update->ntimestep;
  evaluate();
}

/* ---------------------------------------------------------------------- */

void ComputeDtGranular::evaluate()
{
  // during a run the atoms do not move between two invocations on one timestep (fix
  // dt/check and thermo output on the same step): the scalar and vector stay valid

  if (update->whichflag && last == update->ntimestep) return;

  const bool hertz = dynamic_cast<PairGranHertzHistory *>(pair) != nullptr;
  const GSCompat::GranSettings gs = settings_of(pair);
  const double kn = gs.kn, kt = gs.kt, gamman = gs.gamman, gammat = gs.gammat, xmu = gs.xmu;
  const int freeze = gs.freeze_group_bit;

  // the tangential spring acts only where friction can hold it

  const double ktan = (xmu > 0.0) ? kt : 0.0;

  if (atom->nmax > nmax) {
    memory->destroy(acc);
    memory->destroy(uvec);
    nmax = atom->nmax;
    memory->create(acc, nmax, NCOL, "dt/granular:acc");
    memory->create(uvec, nmax, 3, "dt/granular:uvec");
  }

  neighbor->build_one(list);

  double **x = atom->x;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton = force->newton_pair;

  for (int i = 0; i < nall; i++)
    for (int m = 0; m < NCOL; m++) acc[i][m] = 0.0;

  ci.clear();
  cj.clear();
  cn.clear();
  cdamp.clear();
  cstiff.clear();
  double dmax = 0.0;

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const bool frozi = mask[i] & freeze;
      const bool frozj = mask[j] & freeze;
      if (frozi && frozj) continue;
      const double delx = x[i][0] - x[j][0];
      const double dely = x[i][1] - x[j][1];
      const double delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) continue;

      const double r = sqrt(rsq);
      const double delta = radsum - r;
      const double rinv = (r > 0.0) ? 1.0 / r : 0.0;
      const double n[3] = {delx * rinv, dely * rinv, delz * rinv};
      const double mi = rmass[i], mj = rmass[j];
      double meff = mi * mj / (mi + mj);
      if (frozi) meff = mj;
      if (frozj) meff = mi;
      const double p = hertz ? sqrt(delta * radius[i] * radius[j] / radsum) : 1.0;
      const double c = meff * gamman * p;
      const double k = (hertz ? 1.5 : 1.0) * kn * p;
      const double ct = TANGENTIAL * meff * gammat * p;
      const double kk = TANGENTIAL * ktan * p;

      if ((mask[i] & groupbit) || (mask[j] & groupbit)) dmax = std::max(dmax, delta);

      ci.push_back(i);
      cj.push_back(j);
      cn.insert(cn.end(), n, n + 3);
      cdamp.push_back(c);
      cstiff.push_back(k);

      const double nn[6] = {n[0] * n[0], n[1] * n[1], n[2] * n[2],
                            n[0] * n[1], n[0] * n[2], n[1] * n[2]};
      const double mij = sqrt(mi * mj);
      const int side[2] = {i, j};
      const bool froz[2] = {frozi, frozj};
      const double mass[2] = {mi, mj};
      for (int s = 0; s < 2; s++) {
        const int a = side[s];
        if (froz[s]) continue;
        if (s == 1 && !newton && a >= nlocal) continue;
        const bool other = !froz[1 - s];
        double *ac = acc[a];
        for (int m = 0; m < 6; m++) {
          ac[DC + m] += c * nn[m] / mass[s];
          ac[DK + m] += k * nn[m] / mass[s];
        }
        if (other) {
          ac[SC] += c / mij;
          ac[SK] += k / mij;
        }
        ac[TC] += ct * (1.0 / mass[s] + (other ? 1.0 / mij : 0.0));
        ac[TK] += kk * (1.0 / mass[s] + (other ? 1.0 / mij : 0.0));
        ac[NC] += 1.0;
      }
    }
  }

  if (newton) {
    commbuf = acc;
    commcol = NCOL;
    GSCompat::reverse_comm(comm, this);
  }

  // grain by grain: block Gershgorin bounds of the largest damping rate and squared frequency

  struct {
    double value;
    int rank;
  } mine = {std::numeric_limits<double>::infinity(), comm->me}, best;
  double gmax[4] = {0.0, 0.0, 0.0, 0.0};    // c, w^2, tangential c, tangential w^2
  tagint idmin = 0;
  double ncmin = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || (mask[i] & freeze)) continue;
    const double c = eigmax3(acc[i] + DC) + acc[i][SC] + acc[i][TC];
    const double w2 = eigmax3(acc[i] + DK) + acc[i][SK] + acc[i][TK];
    gmax[0] = std::max(gmax[0], c);
    gmax[1] = std::max(gmax[1], w2);
    gmax[2] = std::max(gmax[2], acc[i][TC]);
    gmax[3] = std::max(gmax[3], acc[i][TK]);
    const double dti = dtmode(c, w2);
    if (dti < mine.value) {
      mine.value = dti;
      idmin = tag[i];
      ncmin = acc[i][NC];
    }
  }
  MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  double info[2] = {(double) idmin, ncmin};
  MPI_Bcast(info, 2, MPI_DOUBLE, best.rank, world);
  double all[4];
  MPI_Allreduce(gmax, all, 4, MPI_DOUBLE, MPI_MAX, world);
  double dmaxall;
  MPI_Allreduce(&dmax, &dmaxall, 1, MPI_DOUBLE, MPI_MAX, world);

  double c = all[0], w2 = all[1];
  if (method == POWER) {
    c = power(cdamp) + all[2];
    w2 = power(cstiff) + all[3];
  }

  const double inf = std::numeric_limits<double>::infinity();
  vector[0] = (method == POWER) ? dtmode(c, w2) : best.value;
  vector[1] = (c > 0.0) ? 2.0 / c : inf;
  vector[2] = (w2 > 0.0) ? 2.0 / sqrt(w2) : inf;
  vector[3] = best.value;
  vector[4] = info[0];
  vector[5] = info[1];
  vector[6] = dmaxall;
  scalar = vector[0];
  last = update->whichflag ? update->ntimestep : -1;
}

/* ----------------------------------------------------------------------
   largest eigenvalue of M^-1/2 W M^-1/2, W the normal-contact matrix with the coefficients
   w of the current contacts, by power iteration from a fixed pseudo-random start: the
   Rayleigh quotient, a lower bound that rises with the iterations
------------------------------------------------------------------------- */

double ComputeDtGranular::power(const std::vector<double> &w)
{
  const int freeze = settings_of(pair).freeze_group_bit;
  double *rmass = atom->rmass;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton = force->newton_pair;
  const int ncontact = ci.size();

  // the start: a hash of the atom ID per component (the same on any number of ranks).
  // Kept rather than LAMMPS' RanPark: another start changes the limit's last digits,
  // hence the timestep of every in.shear run and the runs of the campaigns

  for (int i = 0; i < nlocal; i++)
    for (int d = 0; d < 3; d++) {
      const double s = sin(12.9898 * tag[i] + 78.233 * (d + 1)) * 43758.5453;
      uvec[i][d] = (mask[i] & freeze) ? 0.0 : s - floor(s) - 0.5;
    }

  double lambda = 0.0;
  for (int it = 0; it < niter; it++) {
    commbuf = uvec;
    GSCompat::forward_comm(comm, this);

    for (int i = 0; i < nall; i++) acc[i][0] = acc[i][1] = acc[i][2] = 0.0;
    for (int q = 0; q < ncontact; q++) {
      const int i = ci[q], j = cj[q];
      const double *n = &cn[3 * q];
      const double si = (mask[i] & freeze) ? 0.0 : 1.0 / sqrt(rmass[i]);
      const double sj = (mask[j] & freeze) ? 0.0 : 1.0 / sqrt(rmass[j]);
      const double d = n[0] * (si * uvec[i][0] - sj * uvec[j][0]) +
          n[1] * (si * uvec[i][1] - sj * uvec[j][1]) + n[2] * (si * uvec[i][2] - sj * uvec[j][2]);
      const double f = w[q] * d;
      for (int m = 0; m < 3; m++) {
        acc[i][m] += si * f * n[m];
        if (newton || j < nlocal) acc[j][m] -= sj * f * n[m];
      }
    }
    if (newton) {
      commbuf = acc;
      commcol = 3;
      GSCompat::reverse_comm(comm, this);
    }

    double one[3] = {0.0, 0.0, 0.0}, sum[3];
    for (int i = 0; i < nlocal; i++)
      for (int m = 0; m < 3; m++) {
        one[0] += uvec[i][m] * acc[i][m];
        one[1] += uvec[i][m] * uvec[i][m];
        one[2] += acc[i][m] * acc[i][m];
      }
    MPI_Allreduce(one, sum, 3, MPI_DOUBLE, MPI_SUM, world);
    if (sum[1] <= 0.0 || sum[2] <= 0.0) return 0.0;
    lambda = std::max(lambda, sum[0] / sum[1]);
    const double scale = 1.0 / sqrt(sum[2]);
    for (int i = 0; i < nlocal; i++)
      for (int m = 0; m < 3; m++) uvec[i][m] = acc[i][m] * scale;
  }
  return lambda;
}

/* ---------------------------------------------------------------------- */

int ComputeDtGranular::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                         int * /*pbc*/)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = list[i];
    buf[m++] = commbuf[j][0];
    buf[m++] = commbuf[j][1];
    buf[m++] = commbuf[j][2];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void ComputeDtGranular::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  const int end = first + n;
  for (int i = first; i < end; i++) {
    commbuf[i][0] = buf[m++];
    commbuf[i][1] = buf[m++];
    commbuf[i][2] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

int ComputeDtGranular::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  const int end = first + n;
  for (int i = first; i < end; i++)
    for (int k = 0; k < commcol; k++) buf[m++] = commbuf[i][k];
  return m;
}

/* ---------------------------------------------------------------------- */

void ComputeDtGranular::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = list[i];
    for (int k = 0; k < commcol; k++) commbuf[j][k] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double ComputeDtGranular::memory_usage()
{
  double bytes = (double) nmax * (NCOL + 3) * sizeof(double);
  bytes += (double) ci.capacity() * 2 * sizeof(int);
  bytes += (double) cn.capacity() * 5 / 3 * sizeof(double);
  return bytes;
}
