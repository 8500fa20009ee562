/* ----------------------------------------------------------------------
   granwave: fix stability/guard

   Advice: from the loaded contacts (pair hertz/lattice for_each_contact),
   omega_max and gamma_max are bounded per atom (Gershgorin, see
   stability_kernel.h) and dt_stable = 1/(omega_max/C_omega +
   gamma_max/C_gamma) with the integrator's measured C's (Gear-5 if a fix
   gear5 is defined, else velocity Verlet); dt_accurate = 0.1/omega_max.
   A warning at run start (and at the first check of a run where it
   becomes true) when dt > dt_stable. Guards every N steps, each an ERROR
   naming the step, an atom ID and the likely cause.
------------------------------------------------------------------------- */

#include "fix_stability_guard.h"

#include "fix_energy_ledger.h"
#include "fix_gear5.h"
#include "fix_lookup.h"
#include "hertz_kernel.h"
#include "pair_hertz_lattice.h"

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
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixStabilityGuard::FixStabilityGuard(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), overlap_max(0.1), ledger_id(nullptr), growth_max(0.0),
    ledger(nullptr), pair(nullptr), limits(granwave::VERLET_LIMITS), warned(0),
    omega_contact(0.0), overlap_tags{0, 0}
{
  if (narg < 4) error->all(FLERR, "Illegal fix stability/guard command: expected N");
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0) error->all(FLERR, "Illegal fix stability/guard N {}: must be > 0", nevery);

  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "overlap") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "Illegal fix stability/guard command: overlap needs a value");
      overlap_max = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (overlap_max <= 0.0)
        error->all(FLERR, "Illegal fix stability/guard overlap {}: must be > 0", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "energy") == 0) {
      if (iarg + 3 > narg)
        error->all(FLERR, "Illegal fix stability/guard command: energy needs a ledger ID and a "
                          "tolerance");
      delete[] ledger_id;
      ledger_id = utils::strdup(arg[iarg + 1]);
      growth_max = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (growth_max <= 0.0)
        error->all(FLERR, "Illegal fix stability/guard energy tolerance {}: must be > 0",
                   arg[iarg + 2]);
      iarg += 3;
    } else
      error->all(FLERR, "Illegal fix stability/guard command: unknown keyword {}", arg[iarg]);
  }

  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = nevery;
  extvector = 0;
  for (double &v : values) v = 0.0;
}

/* ---------------------------------------------------------------------- */

FixStabilityGuard::~FixStabilityGuard()
{
  delete[] ledger_id;
}

/* ---------------------------------------------------------------------- */

int FixStabilityGuard::setmask()
{
  return PRE_EXCHANGE | END_OF_STEP;
}

/* ----------------------------------------------------------------------
   atoms that crossed a fixed boundary are dropped at this exchange, and
   LAMMPS would stop later with "Lost atoms", without step or cause: a run
   blows up between two checks as well, so look at every re-neighboring
------------------------------------------------------------------------- */

void FixStabilityGuard::pre_exchange()
{
  double **x = atom->x;
  const double *lo = domain->boxlo, *hi = domain->boxhi;
  tagint bad = MAXTAGINT;
  for (int i = 0; i < atom->nlocal; i++)
    for (int d = 0; d < domain->dimension; d++) {
      const bool out = !std::isfinite(x[i][d]) || (domain->boundary[d][0] == 1 && x[i][d] < lo[d]) ||
          (domain->boundary[d][1] == 1 && x[i][d] >= hi[d]);
      if (out) bad = std::min(bad, atom->tag[i]);
    }
  tagint bad_all;
  MPI_Allreduce(&bad, &bad_all, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (bad_all == MAXTAGINT) return;
  // the estimates of the last check: the state now has flown apart
  error->all(FLERR,
             "Fix stability/guard: atom {} left the box at step {}, between two checks (every "
             "{} steps); {}",
             bad_all, update->ntimestep, nevery, cause());
}

/* ---------------------------------------------------------------------- */

void FixStabilityGuard::init()
{
  pair = dynamic_cast<PairHertzLattice *>(force->pair_match("hertz/lattice", 1));
  if (!pair) error->all(FLERR, "Fix stability/guard requires pair_style hertz/lattice");

  ledger = nullptr;
  if (ledger_id) {
    const int m = modify->find_fix(ledger_id);
    if (m < 0) error->all(FLERR, "Fix stability/guard: fix ID {} does not exist", ledger_id);
    ledger = dynamic_cast<FixEnergyLedger *>(modify->fix[m]);
    if (!ledger)
      error->all(FLERR, "Fix stability/guard: fix {} is not an energy/ledger", ledger_id);
    if (m > modify->find_fix(id))
      error->all(FLERR, "Fix stability/guard {} must be defined after fix energy/ledger {}", id,
                 ledger_id);
    if (nevery % ledger->nevery)
      error->all(FLERR, "Fix stability/guard N {} must be a multiple of the ledger's every {}",
                 nevery, ledger->nevery);
  }

  integrator = "velocity Verlet";
  limits = granwave::VERLET_LIMITS;
  if (!granwave::fixes_of<FixGear5>(modify).empty()) {
    integrator = "gear5";
    limits = granwave::GEAR5_LIMITS;
  }
}

/* ---------------------------------------------------------------------- */

void FixStabilityGuard::setup(int /*vflag*/)
{
  warned = 0;
  check_finite();
  assess();
  if (comm->me == 0) {
    std::string msg = fmt::format(
        "Fix stability/guard: omega_max <= {:.4g} rad/s (stiffest contact sqrt(k/m_eff) = "
        "{:.4g}), gamma_max <= {:.4g} 1/s; {} dt_stable = {:.4g}, dt_accurate = {:.4g}, "
        "dt = {:.4g} (omega_max dt = {:.3g})\n",
        values[OMEGA_MAX], omega_contact, values[GAMMA_MAX], integrator, values[DT_STABLE],
        values[DT_ACCURATE], update->dt, values[OMEGA_MAX] * update->dt);
    utils::logmesg(lmp, msg);
  }
  check_overlap();
}

/* ---------------------------------------------------------------------- */

void FixStabilityGuard::end_of_step()
{
  check_finite();
  assess();
  check_overlap();
  if (ledger) check_energy();
}

/* ----------------------------------------------------------------------
   current bounds and the time-step estimates; warns once per run when dt
   is above the stable estimate
------------------------------------------------------------------------- */

void FixStabilityGuard::assess()
{
  // the Gershgorin bounds of the linearised lattice (stability_kernel.h):
  // per atom the sums over its bonds, then their maxima; the largest
  // contact frequency and relative overlap
  double omega_sq = 0.0, gamma = 0.0, omega_contact_local = 0.0, overlap = 0.0;
  tagint overlap_local[2] = {0, 0};
  const double *rmass = atom->rmass;
  const tagint *tag = atom->tag;
  const double *radius = atom->radius;
  int current = -1;
  double ksum = 0.0, csum = 0.0;
  auto end_of_atom = [&]() {
    omega_sq = std::max(omega_sq, ksum);
    gamma = std::max(gamma, csum);
    ksum = csum = 0.0;
  };
  pair->for_each_contact([&](const PairHertzLattice::Contact &c) {
    if (c.i != current) {
      end_of_atom();
      current = c.i;
    }
    const double k = granwave::hertz_tangent_stiffness(c.law.g, c.d);
    const double w = granwave::gershgorin_weight(rmass[c.i], rmass[c.j]);
    ksum += k * w;
    csum += std::max(c.law.cn, c.law.cs) * w;
    omega_contact_local = std::max(omega_contact_local, std::sqrt(k / c.law.meff));
    const double frac = c.d / std::min(radius[c.i], radius[c.j]);
    if (frac > overlap) {
      overlap = frac;
      overlap_local[0] = std::min(tag[c.i], c.jtag);
      overlap_local[1] = std::max(tag[c.i], c.jtag);
    }
  });
  end_of_atom();

  struct {
    double value;
    int rank;
  } local = {overlap, comm->me}, worst;
  MPI_Allreduce(&local, &worst, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  tagint tags[2] = {overlap_local[0], overlap_local[1]};
  MPI_Bcast(tags, 2, MPI_LMP_TAGINT, worst.rank, world);
  overlap_tags[0] = tags[0];
  overlap_tags[1] = tags[1];

  const double maxes[3] = {omega_sq, gamma, omega_contact_local};
  double all[3];
  MPI_Allreduce(maxes, all, 3, MPI_DOUBLE, MPI_MAX, world);
  omega_contact = all[2];
  values[OMEGA_MAX] = std::sqrt(all[0]);
  values[GAMMA_MAX] = all[1];
  values[DT_STABLE] = granwave::stable_timestep(values[OMEGA_MAX], values[GAMMA_MAX], limits);
  values[DT_ACCURATE] = values[OMEGA_MAX] > 0.0
      ? granwave::ACCURATE_OMEGA_DT / values[OMEGA_MAX]
      : std::numeric_limits<double>::infinity();
  values[OVERLAP_MAX] = worst.value;

  if (update->dt > values[DT_STABLE] && !warned) {
    warned = 1;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix stability/guard: dt = {:.4g} exceeds the {} stable estimate {:.4g} at "
                     "step {} (omega_max = {:.4g} rad/s, gamma_max = {:.4g} 1/s); accurate dt is "
                     "{:.4g}",
                     update->dt, integrator, values[DT_STABLE], update->ntimestep,
                     values[OMEGA_MAX], values[GAMMA_MAX], values[DT_ACCURATE]);
  }
}

/* ---------------------------------------------------------------------- */

std::string FixStabilityGuard::cause() const
{
  if (update->dt > values[DT_STABLE])
    return fmt::format("likely cause: time step {:.4g} too large for this stiffness (stable "
                       "estimate {:.4g}, accurate {:.4g})",
                       update->dt, values[DT_STABLE], values[DT_ACCURATE]);
  return fmt::format("dt = {:.4g} is below the stable estimate {:.4g}: check the load "
                     "(drive amplitude, Y, gravity) and the initial overlaps",
                     update->dt, values[DT_STABLE]);
}

/* ---------------------------------------------------------------------- */

void FixStabilityGuard::check_finite()
{
  double **x = atom->x;
  double **v = atom->v;
  tagint bad = MAXTAGINT;
  for (int i = 0; i < atom->nlocal; i++)
    for (int d = 0; d < 3; d++)
      if (!std::isfinite(x[i][d]) || !std::isfinite(v[i][d])) bad = std::min(bad, atom->tag[i]);
  tagint bad_all;
  MPI_Allreduce(&bad, &bad_all, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (bad_all == MAXTAGINT) return;
  assess();
  error->all(FLERR, "Fix stability/guard: non-finite position or velocity of atom {} at step "
             "{}; {}",
             bad_all, update->ntimestep, cause());
}

/* ---------------------------------------------------------------------- */

void FixStabilityGuard::check_overlap()
{
  if (values[OVERLAP_MAX] <= overlap_max) return;
  error->all(FLERR,
             "Fix stability/guard: overlap of atoms {} and {} is {:.3g} of the smaller radius "
             "(limit {}) at step {}; {}",
             overlap_tags[0], overlap_tags[1], values[OVERLAP_MAX], overlap_max,
             update->ntimestep, cause());
}

/* ----------------------------------------------------------------------
   energy created without a source: the ledger's residual relative to the
   energy turned over; names the atom with the largest kinetic energy
------------------------------------------------------------------------- */

void FixStabilityGuard::check_energy()
{
  if (ledger->sampled_step() != update->ntimestep) return;
  const double growth = ledger->value(FixEnergyLedger::RESIDUAL_REL);
  if (!(growth > growth_max) && std::isfinite(growth)) return;

  double **v = atom->v;
  struct {
    double value;
    int rank;
  } local = {-1.0, comm->me}, fastest;
  tagint tag = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    const double ke = m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    if (ke > local.value) {
      local.value = ke;
      tag = atom->tag[i];
    }
  }
  MPI_Allreduce(&local, &fastest, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  MPI_Bcast(&tag, 1, MPI_LMP_TAGINT, fastest.rank, world);
  error->all(FLERR,
             "Fix stability/guard: energy grows without a source at step {}: residual {:.4g} = "
             "{:.3g} of the energy turned over (limit {}); fastest atom {}; {}",
             update->ntimestep, ledger->value(FixEnergyLedger::RESIDUAL), growth, growth_max, tag,
             cause());
}

/* ---------------------------------------------------------------------- */

double FixStabilityGuard::compute_vector(int n)
{
  return values[n];
}
