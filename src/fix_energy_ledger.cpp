/* ----------------------------------------------------------------------
   granwave: fix energy/ledger

   Energy balance of the whole system (group all):
     K + U_el + U_g - E_0 = W_drive - E_n - E_s + R,
   K kinetic, U_el elastic (Hertz), U_g = -sum m g.x (fix gravity), W_drive
   the work of every fix wall/drive, E_n, E_s the energy dissipated by the
   normal and tangential damping, R the residual: what the numerics created
   (R > 0) or destroyed. Rates are sampled every N steps at the end of the
   step (corrected positions and velocities, ghosts refreshed) and
   integrated by the trapezoidal rule (second order in the sampling
   interval). The work of a step drive's instantaneous displacement is the
   jump of U_el + U_g it causes, evaluated by moving the wall atoms back.
------------------------------------------------------------------------- */

#include "fix_energy_ledger.h"

#include "fix_wall_drive.h"
#include "pair_hertz_lattice.h"
#include "hertz_kernel.h"
#include "stability_kernel.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// per-restart record: started, energy0, elastic0, gravity0, work_drive,
// dissipated_n, dissipated_s, rate_drive, rate_n, rate_s, last_step, last_dt
constexpr int NRESTART = 12;
}    // namespace

/* ---------------------------------------------------------------------- */

FixEnergyLedger::FixEnergyLedger(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), started(0), energy0(0.0), elastic0(0.0), gravity0(0.0),
    work_drive(0.0), dissipated_n(0.0), dissipated_s(0.0), rate_drive(0.0), rate_n(0.0),
    rate_s(0.0), last_step(-1), last_dt(0.0)
{
  if (igroup != 0)
    error->all(FLERR, "Fix energy/ledger must use group all: the balance is of the whole system");

  nevery = 1;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "every") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Illegal fix energy/ledger command: every needs N");
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nevery <= 0) error->all(FLERR, "Illegal fix energy/ledger every {}: must be > 0", nevery);
      iarg += 2;
    } else
      error->all(FLERR, "Illegal fix energy/ledger command: unknown keyword {}", arg[iarg]);
  }

  restart_global = 1;
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = nevery;
  extvector = 1;
  extlist = new int[NVECTOR];
  for (int k = 0; k < NVECTOR; ++k) extlist[k] = 1;
  extlist[RESIDUAL_REL] = 0;
  for (double &v : values) v = 0.0;
}

/* ---------------------------------------------------------------------- */

FixEnergyLedger::~FixEnergyLedger()
{
  delete[] extlist;
}

/* ---------------------------------------------------------------------- */

int FixEnergyLedger::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixEnergyLedger::init()
{
  pair = dynamic_cast<PairHertzLattice *>(force->pair_match("hertz/lattice", 1));
  if (!pair) error->all(FLERR, "Fix energy/ledger requires pair_style hertz/lattice");

  // wall/drive re-imposes the driven velocities at its end_of_step, which
  // must come first
  const int me_index = modify->find_fix(id);
  drives.clear();
  drive_bits.clear();
  drive_dims.clear();
  gravities.clear();
  for (int m = 0; m < modify->nfix; m++) {
    Fix *fix = modify->fix[m];
    if (auto drive = dynamic_cast<FixWallDrive *>(fix)) {
      if (m > me_index)
        error->all(FLERR, "Fix energy/ledger {} must be defined after fix wall/drive {}", id,
                   fix->id);
      drives.push_back(drive);
      drive_bits.push_back(drive->groupbit);
      drive_dims.push_back(drive->driven_dim());
    } else if (strcmp(fix->style, "gravity") == 0) {
      gravities.push_back(fix);
    } else if ((modify->fmask[m] & POST_FORCE) && strcmp(fix->style, "setforce") != 0 &&
               strcmp(fix->style, "enforce2d") != 0 && comm->me == 0) {
      error->warning(FLERR,
                     "Fix energy/ledger does not know the forces of fix {} ({}): their work "
                     "appears in the residual",
                     fix->id, fix->style);
    }
  }
  u_last.assign(drives.size(), {0.0, 0.0, 0.0});
}

/* ---------------------------------------------------------------------- */

void FixEnergyLedger::setup(int /*vflag*/)
{
  // mass and weight (m g along the driven component) of each drive's atoms
  const int nd = static_cast<int>(drives.size());
  std::vector<double> local(2 * nd, 0.0);
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    for (int k = 0; k < nd; k++) {
      if (!(mask[i] & drive_bits[k])) continue;
      local[k] += m;
      for (Fix *grav : gravities) {
        int dim;
        const auto gvec = static_cast<double *>(grav->extract("gvec", dim));
        if (mask[i] & grav->groupbit) local[nd + k] += m * gvec[drive_dims[k]];
      }
    }
  }
  std::vector<double> all(2 * nd, 0.0);
  MPI_Allreduce(local.data(), all.data(), 2 * nd, MPI_DOUBLE, MPI_SUM, world);
  drive_mass.assign(all.begin(), all.begin() + nd);
  drive_weight.assign(all.begin() + nd, all.end());

  sample(true);
}

/* ---------------------------------------------------------------------- */

void FixEnergyLedger::end_of_step()
{
  sample(false);
}

/* ----------------------------------------------------------------------
   energies now; rates now, integrated since the last sample
------------------------------------------------------------------------- */

void FixEnergyLedger::sample(bool at_setup)
{
  const int nd = static_cast<int>(drives.size());

  // work of instantaneous displacements, which the power misses: at set-up
  // against where the wall was before it; during a run at the drive's onset
  // (a delayed step or sine; before it, u = u' = u'' = 0), which also gives
  // the wall atoms their velocity u' at once
  std::vector<double> jumps(nd, 0.0);
  bool any_jump = false;
  double onset_kinetic = 0.0;
  for (int k = 0; k < nd; k++) {
    double u[3];
    for (int n = 0; n < 3; n++) u[n] = drives[k]->compute_vector(n);
    if (at_setup)
      jumps[k] = u[0] - drives[k]->displacement_before_setup();
    else if (u_last[k][0] == 0.0 && u_last[k][1] == 0.0 && u_last[k][2] == 0.0) {
      jumps[k] = u[0];
      onset_kinetic += 0.5 * force->mvv2e * drive_mass[k] * u[1] * u[1];
    }
    for (int n = 0; n < 3; n++) u_last[k][n] = u[n];
    if (jumps[k] != 0.0) any_jump = true;
  }
  double jump_elastic = 0.0, jump_gravity = 0.0;
  if (any_jump) {
    jump_elastic = -jump_work(jumps);
    for (int k = 0; k < nd; k++) jump_gravity -= drive_weight[k] * jumps[k];
  }

  // ghosts at the corrected positions and velocities of this step
  comm->forward_comm();
  std::vector<double> force_local(nd), force_all(nd);
  const std::array<double, 3> sums = bond_sums(force_local.data());
  double sums_all[3];
  MPI_Allreduce(sums.data(), sums_all, 3, MPI_DOUBLE, MPI_SUM, world);
  if (nd) MPI_Allreduce(force_local.data(), force_all.data(), nd, MPI_DOUBLE, MPI_SUM, world);
  const double elastic = sums_all[0];
  if (any_jump) jump_elastic += elastic;
  const double kinetic = kinetic_energy();
  const double potential_g = gravity_energy();

  // the wall's force on its atoms, m u'' minus the pair and gravity forces,
  // times the prescribed velocity
  double power = 0.0;
  for (int k = 0; k < nd; k++)
    power += (drive_mass[k] * drives[k]->compute_vector(2) - force_all[k] - drive_weight[k]) *
        drives[k]->compute_vector(1);

  if (!started) {
    // the reference is the state before any set-up jump
    energy0 = kinetic + elastic + potential_g - jump_elastic - jump_gravity;
    elastic0 = elastic - jump_elastic;
    gravity0 = potential_g - jump_gravity;
    started = 1;
  } else if (update->ntimestep > last_step) {
    const double interval = (update->ntimestep - last_step) * last_dt;
    work_drive += granwave::trapezoid(rate_drive, power, interval);
    dissipated_n += granwave::trapezoid(rate_n, sums_all[1], interval);
    dissipated_s += granwave::trapezoid(rate_s, sums_all[2], interval);
  }
  work_drive += jump_elastic + jump_gravity + onset_kinetic;
  rate_drive = power;
  rate_n = sums_all[1];
  rate_s = sums_all[2];
  last_step = update->ntimestep;
  last_dt = update->dt;

  values[KINETIC] = kinetic;
  values[ELASTIC] = elastic;
  values[GRAVITY] = potential_g;
  values[WORK_DRIVE] = work_drive;
  values[DISSIPATED_N] = dissipated_n;
  values[DISSIPATED_S] = dissipated_s;
  values[RESIDUAL] =
      kinetic + elastic + potential_g - energy0 - work_drive + dissipated_n + dissipated_s;
  // relative to the energy turned over; a packing at rest turns over
  // less than the round-off of the energies it holds, so not below that
  const double turnover = kinetic + std::fabs(elastic - elastic0) +
      std::fabs(potential_g - gravity0) + std::fabs(work_drive) + dissipated_n + dissipated_s;
  const double held = ROUNDOFF * (kinetic + std::fabs(elastic) + std::fabs(potential_g) +
                                  std::fabs(energy0));
  const double scale = std::max(turnover, held);
  values[RESIDUAL_REL] = scale > 0.0 ? values[RESIDUAL] / scale : 0.0;
}

/* ----------------------------------------------------------------------
   elastic energy with every drive's atoms moved back by its jump (the
   configuration before the jump), positions restored afterwards
------------------------------------------------------------------------- */

double FixEnergyLedger::jump_work(const std::vector<double> &jumps)
{
  double **x = atom->x;
  const int *mask = atom->mask;
  const int nd = static_cast<int>(drives.size());
  auto shift = [&](double sign) {
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < nd; k++)
        if (mask[i] & drive_bits[k]) x[i][drive_dims[k]] += sign * jumps[k];
    comm->forward_comm();
  };
  shift(-1.0);
  const double before = elastic_energy();
  shift(1.0);
  return before;
}

/* ---------------------------------------------------------------------- */

double FixEnergyLedger::elastic_energy()
{
  std::vector<double> force(drive_bits.size());
  const double local = bond_sums(force.data())[0];
  double all;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   this proc's elastic energy and normal and tangential dissipation rates
   of the bonds, each bond counted once over all procs (by the owner of
   its lower ID), and in force[k] the pair force on drive k's atoms along
   its component
------------------------------------------------------------------------- */

std::array<double, 3> FixEnergyLedger::bond_sums(double *force) const
{
  std::array<double, 3> sums = {0.0, 0.0, 0.0};
  for (size_t k = 0; k < drive_bits.size(); ++k) force[k] = 0.0;
  double **v = atom->v;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  pair->for_each_contact([&](const PairHertzLattice::Contact &c) {
    if (tag[c.i] > c.jtag) return;
    const int i = c.i, j = c.j;
    const double vij[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
    double fij[3];
    granwave::hertz_contact<true>(c.del, c.rsq, c.radsum, c.law.g, c.law.cn, c.law.cs, vij, fij);
    const double vn = (c.del[0] * vij[0] + c.del[1] * vij[1] + c.del[2] * vij[2]) / c.r;
    const double vt_sq = vij[0] * vij[0] + vij[1] * vij[1] + vij[2] * vij[2] - vn * vn;
    sums[0] += granwave::hertz_energy(c.law.g, c.d);
    sums[1] += c.law.cn * vn * vn;
    sums[2] += c.law.cs * std::max(vt_sq, 0.0);
    for (size_t m = 0; m < drive_bits.size(); ++m) {
      if (mask[i] & drive_bits[m]) force[m] += fij[drive_dims[m]];
      if (mask[j] & drive_bits[m]) force[m] -= fij[drive_dims[m]];
    }
  });
  return sums;
}

/* ----------------------------------------------------------------------
   -sum m g.x over each fix gravity's group, unwrapped positions relative
   to the lower box corner (smaller round-off than from the origin)
------------------------------------------------------------------------- */

double FixEnergyLedger::gravity_energy() const
{
  double local = 0.0;
  double **x = atom->x;
  const int *mask = atom->mask;
  const imageint *image = atom->image;
  for (Fix *grav : gravities) {
    int dim;
    const auto gvec = static_cast<double *>(grav->extract("gvec", dim));
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & grav->groupbit)) continue;
      const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
      double xu[3];
      domain->unmap(x[i], image[i], xu);
      for (int d = 0; d < 3; d++) local -= m * gvec[d] * (xu[d] - domain->boxlo[d]);
    }
  }
  double all;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

double FixEnergyLedger::kinetic_energy() const
{
  double local = 0.0;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    local += m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
  }
  double all;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return 0.5 * force->mvv2e * all;
}

/* ---------------------------------------------------------------------- */

double FixEnergyLedger::compute_vector(int n)
{
  return values[n];
}

/* ---------------------------------------------------------------------- */

void FixEnergyLedger::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double list[NRESTART] = {static_cast<double>(started), energy0, elastic0, gravity0,
                                 work_drive, dissipated_n, dissipated_s, rate_drive, rate_n,
                                 rate_s, static_cast<double>(last_step), last_dt};
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), NRESTART, fp);
}

void FixEnergyLedger::restart(char *buf)
{
  const auto list = reinterpret_cast<double *>(buf);
  started = static_cast<int>(list[0]);
  energy0 = list[1];
  elastic0 = list[2];
  gravity0 = list[3];
  work_drive = list[4];
  dissipated_n = list[5];
  dissipated_s = list[6];
  rate_drive = list[7];
  rate_n = list[8];
  rate_s = list[9];
  last_step = static_cast<bigint>(list[10]);
  last_dt = list[11];
}
