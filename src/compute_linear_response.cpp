/* ----------------------------------------------------------------------
   granwave: compute linear/response

   The linear lattice of the current state (assumed static): the frozen
   bonds' stiffness and damping (linear_lattice.h, constants from the pair's
   bond_law), the masses, the components fix gear5 constrains (held) and
   the one fix wall/drive prescribes (the drive's amplitude). Every proc
   sends its atoms and the bonds it owns (atom of lower ID) to proc 0, which
   solves the complex sparse system and sends back the acceleration
   amplitude and phase per atom ID.
------------------------------------------------------------------------- */

#include "compute_linear_response.h"

#include "fix_gear5.h"
#include "fix_lattice_bonds.h"
#include "fix_wall_drive.h"
#include "linear_lattice.h"
#include "pair_hertz_lattice.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <mpi.h>
#include <vector>

using namespace LAMMPS_NS;
using granwave::Dof;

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

/* ---------------------------------------------------------------------- */

ComputeLinearResponse::ComputeLinearResponse(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), drive(nullptr), nmax(0), result(nullptr)
{
  if (narg != 4)
    error->all(FLERR, "Illegal compute linear/response command: expected the ID of a fix "
                      "wall/drive");
  id_drive = arg[3];
  if (domain->dimension != 2)
    error->all(FLERR, "Compute linear/response supports 2d only (dimension 3 is not done yet)");
  peratom_flag = 1;
  size_peratom_cols = NCOL;
}

ComputeLinearResponse::~ComputeLinearResponse()
{
  memory->destroy(result);
}

/* ---------------------------------------------------------------------- */

void ComputeLinearResponse::init()
{
  pair = dynamic_cast<PairHertzLattice *>(force->pair_match("hertz/lattice", 1));
  if (!pair) error->all(FLERR, "Compute linear/response requires pair_style hertz/lattice");
  const int ifix = modify->find_fix(id_drive);
  drive = ifix >= 0 ? dynamic_cast<FixWallDrive *>(modify->fix[ifix]) : nullptr;
  if (!drive)
    error->all(FLERR, "Compute linear/response: {} is not the ID of a fix wall/drive", id_drive);
  if (!drive->is_sine())
    error->all(FLERR, "Compute linear/response: fix {} is a step; the response is to a sine drive",
               id_drive);
}

/* ---------------------------------------------------------------------- */

void ComputeLinearResponse::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  FixLatticeBonds *topology = pair->topology();
  if (!topology || !topology->built)
    error->all(FLERR, "Compute linear/response: the bond topology is frozen at the first run; "
                      "use run 0 before the first output");
  if (atom->nmax > nmax) {
    memory->destroy(result);
    nmax = atom->nmax;
    memory->create(result, nmax, NCOL, "linear/response:result");
    array_atom = result;
  }

  // this proc's atoms: integrated by a fix gear5 (else held), constrained
  // or prescribed per component
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  std::vector<const FixGear5 *> gears;
  for (int m = 0; m < modify->nfix; m++)
    if (auto gear = dynamic_cast<const FixGear5 *>(modify->fix[m])) gears.push_back(gear);
  std::vector<double> atoms;
  atoms.reserve(static_cast<size_t>(ATOM_VALUES) * nlocal);
  for (int i = 0; i < nlocal; ++i) {
    atoms.push_back(static_cast<double>(tag[i]));
    atoms.push_back(atom->rmass[i]);
    double amplitude = 0.0;
    for (int d = 0; d < 2; ++d) {
      Dof kind = Dof::HELD;
      for (const auto *gear : gears)
        if (mask[i] & gear->groupbit)
          kind = (mask[i] & gear->constrained_groupbits(d)) ? Dof::HELD : Dof::FREE;
      if ((mask[i] & drive->groupbit) && d == drive->driven_dim()) {
        kind = Dof::PRESCRIBED;
        amplitude = drive->drive_amplitude();
      }
      atoms.push_back(static_cast<double>(static_cast<int>(kind)));
    }
    atoms.push_back(amplitude);
  }
  std::vector<double> bonds;
  double **x = atom->x;
  topology->for_each_partner([&](int i, int j, tagint jtag) {
    if (tag[i] > jtag) return;
    const granwave::BondLaw law = pair->bond_law(i, j);
    for (const double v : {static_cast<double>(tag[i]), static_cast<double>(jtag),
                           x[i][0] - x[j][0], x[i][1] - x[j][1],
                           atom->radius[i] + atom->radius[j], law.g, law.meff, law.cn, law.cs})
      bonds.push_back(v);
  });

  const std::vector<double> all_atoms = gather(atoms, world);
  const std::vector<double> all_bonds = gather(bonds, world);

  // proc 0 solves; results by atom ID: amp_x, phase_x, amp_y, phase_y
  const tagint maxtag = atom->map_tag_max;
  std::vector<double> by_tag(4 * static_cast<size_t>(maxtag), 0.0);
  int solved = 1;
  if (comm->me == 0) {
    const int n = static_cast<int>(all_atoms.size() / ATOM_VALUES);
    std::vector<int> index(maxtag + 1, -1);
    std::vector<double> mass(n), prescribed(2 * n, 0.0);
    std::vector<Dof> dof(2 * n);
    for (int k = 0; k < n; ++k) {
      const double *a = &all_atoms[ATOM_VALUES * k];
      index[static_cast<tagint>(a[0])] = k;
      mass[k] = a[1];
      for (int d = 0; d < 2; ++d) {
        dof[2 * k + d] = static_cast<Dof>(static_cast<int>(a[2 + d]));
        if (dof[2 * k + d] == Dof::PRESCRIBED) prescribed[2 * k + d] = a[4];
      }
    }
    std::vector<granwave::LatticeBond> lattice;
    for (size_t b = 0; b < all_bonds.size(); b += BOND_VALUES) {
      const double *v = &all_bonds[b];
      lattice.push_back({index[static_cast<tagint>(v[0])], index[static_cast<tagint>(v[1])],
                         {v[2], v[3]}, v[4], granwave::BondLaw{v[5], v[6], v[7], v[8]}});
    }
    const double w = drive->drive_omega();
    Eigen::VectorXcd U;
    const double start = MPI_Wtime();
    solved = granwave::drive_response(granwave::assemble(n, lattice), mass, dof, prescribed, w,
                                      U) ? 1 : 0;
    if (solved) {
      for (int k = 0; k < n; ++k) {
        const tagint t = static_cast<tagint>(all_atoms[ATOM_VALUES * k]);
        for (int d = 0; d < 2; ++d)
          granwave::acceleration_amplitude_phase(U[2 * k + d], w, by_tag[4 * (t - 1) + 2 * d],
                                                 by_tag[4 * (t - 1) + 2 * d + 1]);
      }
      utils::logmesg(lmp, "Compute linear/response: {} atoms, {} bonds, solved in {:.3g} s\n", n,
                     lattice.size(), MPI_Wtime() - start);
    }
  }
  MPI_Bcast(&solved, 1, MPI_INT, 0, world);
  if (!solved)
    error->all(FLERR, "Compute linear/response: the linear system is singular at this "
                      "frequency (a resonance of the undamped lattice)");
  MPI_Bcast(by_tag.data(), static_cast<int>(by_tag.size()), MPI_DOUBLE, 0, world);

  for (int i = 0; i < nlocal; ++i) {
    for (int c = 0; c < NCOL; ++c) result[i][c] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    for (int c = 0; c < 4; ++c) result[i][c] = by_tag[4 * (tag[i] - 1) + c];
  }
}

/* ---------------------------------------------------------------------- */

double ComputeLinearResponse::memory_usage()
{
  return static_cast<double>(nmax) * NCOL * sizeof(double);
}
