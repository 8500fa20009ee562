/* ----------------------------------------------------------------------
   granwave: the linear problem of the current state, gathered on proc 0
------------------------------------------------------------------------- */

#include "lattice_state.h"

#include "fix_gear5.h"
#include "fix_lattice_bonds.h"
#include "fix_lookup.h"
#include "fix_wall_drive.h"
#include "pair_hertz_lattice.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "lammps.h"
#include "modify.h"

#include <mpi.h>

using namespace LAMMPS_NS;

namespace {

// what each proc sends: per atom ID, mass, kind of x, kind of y, prescribed
// amplitude; per bond ID_i, ID_j, del_x, del_y, R_i + R_j, g, m_eff, c_n, c_s
constexpr int ATOM_VALUES = 5, BOND_VALUES = 9;

// all procs' values concatenated on proc 0
std::vector<double> gather(const std::vector<double> &mine, MPI_Comm world)
{
  int me, nprocs;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  for (int p = 1; p < nprocs; ++p) offsets[p] = offsets[p - 1] + counts[p - 1];
  std::vector<double> all(me == 0 ? offsets[nprocs - 1] + counts[nprocs - 1] : 0);
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
              MPI_DOUBLE, 0, world);
  return all;
}

}    // namespace

granwave::LatticeState granwave::gather_lattice_state(LAMMPS *lmp, PairHertzLattice *pair,
                                                      const FixWallDrive *drive, const char *who)
{
  // the linear problem is of x and y (component 2 i + d): 2d only
  if (lmp->domain->dimension != 2)
    lmp->error->all(FLERR, "{} supports 2d only (dimension 3 is not done yet)", who);
  if (!pair->topology() || !pair->topology()->built)
    lmp->error->all(FLERR, "{}: the bond topology is frozen at the first run; use run 0 before "
                           "the first output", who);
  Atom *atom = lmp->atom;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const std::vector<FixGear5 *> gears = granwave::fixes_of<FixGear5>(lmp->modify);
  const std::vector<FixWallDrive *> drives = granwave::fixes_of<FixWallDrive>(lmp->modify);

  std::vector<double> atoms;
  atoms.reserve(static_cast<size_t>(ATOM_VALUES) * nlocal);
  int nfree_mine = 0;
  for (int i = 0; i < nlocal; ++i) {
    atoms.push_back(static_cast<double>(tag[i]));
    atoms.push_back(atom->rmass[i]);
    double amplitude = 0.0;
    for (int d = 0; d < 2; ++d) {
      Dof kind = Dof::HELD;
      for (const auto *gear : gears)
        if (mask[i] & gear->groupbit)
          kind = (mask[i] & gear->constrained_groupbits(d)) ? Dof::HELD : Dof::FREE;
      for (const auto *other : drives)
        if ((mask[i] & other->groupbit) && d == other->driven_dim()) {
          kind = other == drive ? Dof::PRESCRIBED : Dof::HELD;
          if (other == drive) amplitude = drive->drive_amplitude();
        }
      atoms.push_back(static_cast<double>(static_cast<int>(kind)));
      nfree_mine += kind == Dof::FREE;
    }
    atoms.push_back(amplitude);
  }
  // with every component held there is nothing to solve for (the solvers
  // would divide by an empty system)
  int nfree = 0;
  MPI_Allreduce(&nfree_mine, &nfree, 1, MPI_INT, MPI_SUM, lmp->world);
  if (nfree == 0)
    lmp->error->all(FLERR, "{}: no atom component is free (fix gear5 holds every x and y, or no "
                           "fix gear5 integrates the atoms); integrate them with fix gear5 and "
                           "constrain fewer components", who);
  std::vector<double> bonds;
  double **x = atom->x;
  pair->topology()->for_each_partner([&](int i, int j, tagint jtag) {
    if (tag[i] > jtag) return;
    const BondLaw law = pair->bond_law(i, j);
    for (const double v : {static_cast<double>(tag[i]), static_cast<double>(jtag),
                           x[i][0] - x[j][0], x[i][1] - x[j][1],
                           atom->radius[i] + atom->radius[j], law.g, law.meff, law.cn, law.cs})
      bonds.push_back(v);
  });

  const std::vector<double> all_atoms = gather(atoms, lmp->world);
  const std::vector<double> all_bonds = gather(bonds, lmp->world);
  LatticeState state;
  const int n = static_cast<int>(all_atoms.size() / ATOM_VALUES);
  std::vector<int> index(atom->map_tag_max + 1, -1);
  state.tag.resize(n);
  state.mass.resize(n);
  state.dof.resize(2 * n);
  state.prescribed.assign(2 * n, 0.0);
  for (int k = 0; k < n; ++k) {
    const double *a = &all_atoms[ATOM_VALUES * k];
    state.tag[k] = static_cast<tagint>(a[0]);
    index[state.tag[k]] = k;
    state.mass[k] = a[1];
    for (int d = 0; d < 2; ++d) {
      state.dof[2 * k + d] = static_cast<Dof>(static_cast<int>(a[2 + d]));
      if (state.dof[2 * k + d] == Dof::PRESCRIBED) state.prescribed[2 * k + d] = a[4];
    }
  }
  for (size_t b = 0; b < all_bonds.size(); b += BOND_VALUES) {
    const double *v = &all_bonds[b];
    state.bonds.push_back({index[static_cast<tagint>(v[0])], index[static_cast<tagint>(v[1])],
                           {v[2], v[3]}, v[4], BondLaw{v[5], v[6], v[7], v[8]}});
  }
  return state;
}

void granwave::spread_by_tag(LAMMPS *lmp, std::vector<double> &by_tag, int ncol, int groupbit,
                             double **rows)
{
  MPI_Bcast(by_tag.data(), static_cast<int>(by_tag.size()), MPI_DOUBLE, 0, lmp->world);
  const tagint *tag = lmp->atom->tag;
  const int *mask = lmp->atom->mask;
  for (int i = 0; i < lmp->atom->nlocal; ++i) {
    const double *values = &by_tag[static_cast<size_t>(ncol) * (tag[i] - 1)];
    for (int c = 0; c < ncol; ++c) rows[i][c] = (mask[i] & groupbit) ? values[c] : 0.0;
  }
}
