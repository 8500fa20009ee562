/* ----------------------------------------------------------------------
   granwave: pair_style hertz/lattice
   Hertz repulsion g d^1.5 plus normal and tangential viscous dissipation,
   acting only between the bonded partners found at the start of the first
   run. The topology is owned by the internal fix LATTICE_BONDS (freezing,
   checking, migration, sorting, restart); each step loops over a local
   list of index pairs built from it.
------------------------------------------------------------------------- */

#include "pair_hertz_lattice.h"

#include "fix_lattice_bonds.h"
#include "hertz_bonds.h"
#include "hertz_kernel.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;
using granwave::hertz_contact;
using granwave::hertz_energy;

namespace {
// the largest Hertz constant pair_coeff takes, 1e14 Pa in the pressure
// unit of the unit style (0: no bound, for lj and the atomic styles)
double max_Y(const char *units)
{
  if (strcmp(units, "si") == 0) return 1e14;
  if (strcmp(units, "cgs") == 0) return 1e15;    // dyne/cm^2
  return 0.0;
}
}    // namespace

/* ---------------------------------------------------------------------- */

PairHertzLattice::PairHertzLattice(LAMMPS *lmp) :
    Pair(lmp), tolerance(0.05), unbonded_error(0), check_every(1000), Y(nullptr),
    gamma_n(nullptr), gamma_s(nullptr), damping(0), maxrad(0.0), fix_bonds(nullptr),
    bonds_ncalls(-1)
{
  single_enable = 1;
  restartinfo = 1;
  finitecutflag = 1;
  single_extra = 3;
  svector = new double[single_extra];
#if defined(GRANWAVE_AVX2)
  avx2 = granwave::use_avx2() ? 1 : 0;
#else
  avx2 = 0;
#endif
}

/* ---------------------------------------------------------------------- */

PairHertzLattice::~PairHertzLattice()
{
  delete[] svector;
  if (fix_bonds && modify->find_fix(FIX_ID) >= 0) modify->delete_fix(FIX_ID);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(Y);
    memory->destroy(gamma_n);
    memory->destroy(gamma_s);
  }
}

/* ---------------------------------------------------------------------- */

void PairHertzLattice::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  // the first force evaluation (setup of the first run) freezes the topology
  if (!fix_bonds->built) {
    fix_bonds->freeze(tolerance, maxrad);
    bonds_ncalls = -1;
  } else if (check_every && update->ntimestep % check_every == 0)
    check_unbonded();

  if (neighbor->ncalls != bonds_ncalls) build_bond_list();

  // the loop compiled for what this step needs: tallies, damping, newton,
  // dimension (2D skips the z components, which are zero)
  using Eval = void (PairHertzLattice::*)();
  static constexpr Eval eval_for[2][2][2][2] = {
      {{{&PairHertzLattice::eval<0, 0, 0, 2>, &PairHertzLattice::eval<0, 0, 0, 3>},
        {&PairHertzLattice::eval<0, 0, 1, 2>, &PairHertzLattice::eval<0, 0, 1, 3>}},
       {{&PairHertzLattice::eval<0, 1, 0, 2>, &PairHertzLattice::eval<0, 1, 0, 3>},
        {&PairHertzLattice::eval<0, 1, 1, 2>, &PairHertzLattice::eval<0, 1, 1, 3>}}},
      {{{&PairHertzLattice::eval<1, 0, 0, 2>, &PairHertzLattice::eval<1, 0, 0, 3>},
        {&PairHertzLattice::eval<1, 0, 1, 2>, &PairHertzLattice::eval<1, 0, 1, 3>}},
       {{&PairHertzLattice::eval<1, 1, 0, 2>, &PairHertzLattice::eval<1, 1, 0, 3>},
        {&PairHertzLattice::eval<1, 1, 1, 2>, &PairHertzLattice::eval<1, 1, 1, 3>}}}};
  (this->*eval_for[evflag ? 1 : 0][damping][force->newton_pair ? 1 : 0]
                  [domain->dimension == 2 ? 0 : 1])();

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ---------------------------------------------------------------------- */

template <int EVFLAG, int DAMP, int NEWTON_PAIR, int DIM> void PairHertzLattice::eval()
{
  double *const *x = atom->x;
  double *const *v = atom->v;
  double *const *f = atom->f;
  const double *radius = atom->radius;
  const int nlocal = atom->nlocal;

  // one shared entry of constants (stride 0) when all bonds have the same
  const granwave::BondIndex *bond = bonds.data();
  const granwave::BondConstants *coeffs = bond_coeffs.data();
  const int nbonds = static_cast<int>(bonds.size());
  const int stride = bond_coeffs.size() > 1 ? 1 : 0;

  // 2D without tallies: several bonds per iteration share the packed
  // square roots and division, bitwise the forces of the scalar loop below,
  // which does the rest
  int n = 0;
  if constexpr (DIM == 2 && !EVFLAG) {
#if defined(GRANWAVE_AVX2)
    if (avx2)
      n = granwave::hertz_bonds_2d_avx2(DAMP, NEWTON_PAIR, bond, nbonds, coeffs, stride, x[0],
                                        v[0], radius, f[0], nlocal);
    else
#endif
      n = granwave::hertz_bonds_2d<DAMP, NEWTON_PAIR, granwave::double2>(
          bond, nbonds, coeffs, stride, x[0], v[0], radius, f[0], nlocal);
  }

  for (; n < nbonds; ++n) {
    const int i = bond[n].i;
    const int j = bond[n].j;
    const granwave::BondConstants &b = coeffs[n * stride];
    const double *xi = x[i], *xj = x[j];
    double del[3] = {0.0, 0.0, 0.0}, vij[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < DIM; ++k) del[k] = xi[k] - xj[k];
    double rsq = 0.0;
    for (int k = 0; k < DIM; ++k) rsq += del[k] * del[k];
    if (DAMP)
      for (int k = 0; k < DIM; ++k) vij[k] = v[i][k] - v[j][k];

    double fij[3] = {0.0, 0.0, 0.0};
    const double d = hertz_contact<DAMP, DIM>(del, rsq, radius[i] + radius[j], b.g, b.cn, b.cs,
                                              vij, fij);
    if (d == 0.0) continue;

    for (int k = 0; k < DIM; ++k) f[i][k] += fij[k];
    if (NEWTON_PAIR || j < nlocal)
      for (int k = 0; k < DIM; ++k) f[j][k] -= fij[k];
    // the tangential force is not central: tally from the force components
    if (EVFLAG)
      ev_tally_xyz(i, j, nlocal, NEWTON_PAIR, eflag_either ? hertz_energy(b.g, d) : 0.0, 0.0,
                   fij[0], fij[1], fij[2], del[0], del[1], del[2]);
  }
}

/* ----------------------------------------------------------------------
   touching pairs that are not bonded: a warning or an error
------------------------------------------------------------------------- */

void PairHertzLattice::check_unbonded()
{
  const bigint count = fix_bonds->unbonded_contacts(maxrad);
  if (count == 0) return;
  const std::string msg = fmt::format(
      "Pair hertz/lattice: {} non-bonded pairs in contact at step {}; the frozen topology "
      "no longer describes the packing",
      count, update->ntimestep);
  if (unbonded_error) error->all(FLERR, msg);
  if (comm->me == 0) error->warning(FLERR, msg);
}

/* ----------------------------------------------------------------------
   local bond list from the partner IDs. newton on: each bond once
   globally, by the owner of the lower ID (ghost forces are reverse
   communicated); newton off: also every bond to a ghost, forces on owned
   atoms only. j is the image of the partner closest to i.
------------------------------------------------------------------------- */

void PairHertzLattice::build_bond_list()
{
  const tagint *tag = atom->tag;
  const double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;

  // every bond this proc computes, visited in list order
  auto for_each_bond = [&](auto visit) {
    fix_bonds->for_each_partner([&](int i, int j, tagint jtag) {
      if (tag[i] < jtag || (!newton_pair && j >= nlocal)) visit(i, j);
    });
  };
  auto constants = [&](const granwave::BondIndex &b) {
    const granwave::BondLaw law = bond_law(b.i, b.j);
    return granwave::BondConstants{law.g, law.cn, law.cs};
  };

  // counted first and allocated once: no transient copies at the peak
  // memory of a rebuild
  size_t nbonds = 0;
  for_each_bond([&](int, int) { ++nbonds; });
  std::vector<granwave::BondIndex>().swap(bonds);
  bonds.reserve(nbonds);
  for_each_bond([&](int i, int j) { bonds.push_back({i, j}); });

  // a monodisperse packing needs one set of constants, not one per bond,
  // and the bond loop then takes one radius sum for all bonds too
  std::vector<granwave::BondConstants>().swap(bond_coeffs);
  bool uniform = true;
  const granwave::BondConstants first = nbonds ? constants(bonds[0]) : granwave::BondConstants{};
  const double first_rsum = nbonds ? radius[bonds[0].i] + radius[bonds[0].j] : 0.0;
  for (const auto &b : bonds) {
    const granwave::BondConstants c = constants(b);
    if (c.g != first.g || c.cn != first.cn || c.cs != first.cs ||
        radius[b.i] + radius[b.j] != first_rsum) {
      uniform = false;
      break;
    }
  }
  if (uniform) {
    if (nbonds) bond_coeffs.assign(1, first);
  } else {
    bond_coeffs.reserve(nbonds);
    for (const auto &b : bonds) bond_coeffs.push_back(constants(b));
  }
  bonds_ncalls = neighbor->ncalls;
}

/* ---------------------------------------------------------------------- */

void PairHertzLattice::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(Y, n + 1, n + 1, "pair:Y");
  memory->create(gamma_n, n + 1, n + 1, "pair:gamma_n");
  memory->create(gamma_s, n + 1, n + 1, "pair:gamma_s");
}

/* ----------------------------------------------------------------------
   pair_style hertz/lattice [tolerance s] [unbonded warn|error] [check N]
------------------------------------------------------------------------- */

void PairHertzLattice::settings(int narg, char **arg)
{
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "tolerance") != 0 && strcmp(arg[iarg], "unbonded") != 0 &&
        strcmp(arg[iarg], "check") != 0)
      error->all(FLERR, "Unknown pair_style hertz/lattice keyword: {} (tolerance, unbonded or "
                        "check)", arg[iarg]);
    if (iarg + 2 > narg)
      error->all(FLERR, "Illegal pair_style hertz/lattice command: missing value for {}",
                 arg[iarg]);
    if (strcmp(arg[iarg], "tolerance") == 0) {
      tolerance = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (tolerance < 0.0)
        error->all(FLERR, "Illegal pair_style hertz/lattice tolerance {}: must be >= 0",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "unbonded") == 0) {
      if (strcmp(arg[iarg + 1], "warn") == 0)
        unbonded_error = 0;
      else if (strcmp(arg[iarg + 1], "error") == 0)
        unbonded_error = 1;
      else
        error->all(FLERR, "Illegal pair_style hertz/lattice unbonded {}: must be warn or error",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "check") == 0) {
      // as a bigint: an int would wrap a large N to a negative one
      const bigint n = utils::bnumeric(FLERR, arg[iarg + 1], false, lmp);
      if (n < 0 || n > MAXSMALLINT)
        error->all(FLERR, "Illegal pair_style hertz/lattice check {}: must be in 0..{} (steps)",
                   arg[iarg + 1], MAXSMALLINT);
      check_every = static_cast<int>(n);
    }
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J Y gamma_n gamma_s
------------------------------------------------------------------------- */

void PairHertzLattice::coeff(int narg, char **arg)
{
  if (narg != 5)
    error->all(FLERR, "Incorrect args for pair coefficients: pair_coeff I J Y gamma_n gamma_s");
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const double Y_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double gamma_n_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double gamma_s_one = utils::numeric(FLERR, arg[4], false, lmp);
  if (!(Y_one > 0.0)) error->all(FLERR, "Incorrect args for pair coefficients: Y must be > 0");
  // a bound far above any solid (diamond: about 1e12 Pa); 1e300 Pa ran to
  // nan forces within a step unless fix stability/guard stopped it
  const double bound = max_Y(update->unit_style);
  if (bound > 0.0 && Y_one > bound)
    error->all(FLERR,
               "Incorrect args for pair coefficients: Y = {:.6g} is above {:.0g} ({} units), "
               "1e14 Pa, stiffer than any solid (diamond: about 1e12 Pa)",
               Y_one, bound, update->unit_style);
  if (gamma_n_one < 0.0 || gamma_s_one < 0.0)
    error->all(FLERR, "Incorrect args for pair coefficients: gamma_n, gamma_s must be >= 0");

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      Y[i][j] = Y_one;
      gamma_n[i][j] = gamma_n_one;
      gamma_s[i][j] = gamma_s_one;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

/* ---------------------------------------------------------------------- */

void PairHertzLattice::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Pair style hertz/lattice requires atom attributes radius and rmass "
                      "(atom_style sphere)");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Pair style hertz/lattice requires ghost atoms store velocity: "
                      "use comm_modify vel yes");
  if (atom->tag_enable == 0) error->all(FLERR, "Pair style hertz/lattice requires atom IDs");
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "Pair style hertz/lattice requires an atom map: "
                      "use atom_modify map array (or map yes) before the box is created");

  // the ghost cutoff 2 (1 + tolerance) maxrad covers every pair that can be
  // bonded at set-up and every pair that can touch
  double maxrad_one = 0.0;
  for (int i = 0; i < atom->nlocal; i++) maxrad_one = std::max(maxrad_one, atom->radius[i]);
  MPI_Allreduce(&maxrad_one, &maxrad, 1, MPI_DOUBLE, MPI_MAX, world);

  // after read_restart, a fix with this ID and style gets its restart data
  if (modify->find_fix(FIX_ID) < 0) {
    // this pair's topology deleted by unfix: a new one would be frozen from
    // the current positions, silently
    if (fix_bonds)
      error->all(FLERR,
                 "Pair hertz/lattice: its topology fix {} was deleted (unfix); the frozen bonds "
                 "are lost. Do not unfix it (a new pair_style hertz/lattice after clear, or "
                 "after another pair style, freezes a new topology)",
                 FIX_ID);
    modify->add_fix(fmt::format("{} all LATTICE_BONDS", FIX_ID));
  }
  fix_bonds = dynamic_cast<FixLatticeBonds *>(modify->fix[modify->find_fix(FIX_ID)]);
  if (!fix_bonds) error->all(FLERR, "Fix ID {} is reserved for pair style hertz/lattice", FIX_ID);
  // a redefined pair style (or one after read_restart) keeps the bonds
  if (fix_bonds->built && fix_bonds->tolerance >= 0.0 && fix_bonds->tolerance != tolerance &&
      comm->me == 0)
    error->warning(FLERR,
                   "Pair hertz/lattice: tolerance {} is not the {} the topology was frozen "
                   "with; the frozen bonds stay (a topology is frozen once, at the first run of "
                   "a system that has none)",
                   tolerance, fix_bonds->tolerance);

  damping = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && (gamma_n[i][j] > 0.0 || gamma_s[i][j] > 0.0)) damping = 1;

  // coefficients or atoms may have changed since the last run
  bonds_ncalls = -1;
}

/* ---------------------------------------------------------------------- */

double PairHertzLattice::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "Pair hertz/lattice: pair_coeff {} {} is not set (no mixing)", i, j);
  Y[j][i] = Y[i][j];
  gamma_n[j][i] = gamma_n[i][j];
  gamma_s[j][i] = gamma_s[i][j];
  return 2.0 * (1.0 + tolerance) * maxrad;
}

/* ---------------------------------------------------------------------- */

void PairHertzLattice::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        fwrite(&Y[i][j], sizeof(double), 1, fp);
        fwrite(&gamma_n[i][j], sizeof(double), 1, fp);
        fwrite(&gamma_s[i][j], sizeof(double), 1, fp);
      }
    }
}

void PairHertzLattice::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (me == 0) {
          utils::sfread(FLERR, &Y[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &gamma_n[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &gamma_s[i][j], sizeof(double), 1, fp, nullptr, error);
        }
        MPI_Bcast(&Y[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&gamma_n[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&gamma_s[i][j], 1, MPI_DOUBLE, 0, world);
      }
    }
}

void PairHertzLattice::write_restart_settings(FILE *fp)
{
  fwrite(&tolerance, sizeof(double), 1, fp);
  fwrite(&unbonded_error, sizeof(int), 1, fp);
  fwrite(&check_every, sizeof(int), 1, fp);
}

void PairHertzLattice::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &tolerance, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &unbonded_error, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &check_every, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&tolerance, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&unbonded_error, 1, MPI_INT, 0, world);
  MPI_Bcast(&check_every, 1, MPI_INT, 0, world);
}

/* ----------------------------------------------------------------------
   force of a bonded, touching pair: fforce is its normal part / r, svector
   the full force on i (fx, fy, fz); zero for non-bonded pairs
------------------------------------------------------------------------- */

double PairHertzLattice::single(int i, int j, int /*itype*/, int /*jtype*/, double rsq,
                                double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  fforce = 0.0;
  svector[0] = svector[1] = svector[2] = 0.0;
  if (!fix_bonds || !fix_bonds->has_partner(i, atom->tag[j])) return 0.0;

  double **x = atom->x;
  double **v = atom->v;
  const double *radius = atom->radius;
  const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  const double vij[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
  const granwave::BondLaw b = bond_law(i, j);
  const double d = hertz_contact<true>(del, rsq, radius[i] + radius[j], b.g, b.cn, b.cs, vij,
                                       svector);
  if (d == 0.0) return 0.0;
  fforce = (svector[0] * del[0] + svector[1] * del[1] + svector[2] * del[2]) / rsq;
  return hertz_energy(b.g, d);
}

/* ---------------------------------------------------------------------- */

double PairHertzLattice::memory_usage()
{
  return Pair::memory_usage() +
         static_cast<double>(bonds.capacity()) * sizeof(granwave::BondIndex) +
         static_cast<double>(bond_coeffs.capacity()) * sizeof(granwave::BondConstants);
}

