/* ----------------------------------------------------------------------
   granwave: compute linear/modes

   The undamped frozen lattice of the current state (lattice_state.h:
   components fix gear5 constrains, or any fix wall/drive moves, held at
   rest), solved on proc 0 for the modes nearest the target frequency; the
   frequencies, participation ratios and mode shapes (phi^T M phi = 1) are
   sent to every proc. The global array and the per-atom array come from
   one solve per step.
------------------------------------------------------------------------- */

#include "compute_linear_modes.h"

#include "lattice_state.h"
#include "pair_hertz_lattice.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <mpi.h>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeLinearModes::ComputeLinearModes(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmodes(0), target(0.0), pair(nullptr), solved_step(-1), nmax(0),
    shapes(nullptr)
{
  if (narg != 5)
    error->all(FLERR, "Illegal compute linear/modes command: expected N FREQ (N modes "
                      "nearest FREQ Hz; FREQ 0: the lowest)");
  nmodes = utils::inumeric(FLERR, arg[3], false, lmp);
  target = utils::numeric(FLERR, arg[4], false, lmp);
  if (nmodes < 1) error->all(FLERR, "Compute linear/modes: N {} must be > 0", arg[3]);
  if (target < 0.0) error->all(FLERR, "Compute linear/modes: FREQ {} must be >= 0", arg[4]);
  if (domain->dimension != 2)
    error->all(FLERR, "Compute linear/modes supports 2d only (dimension 3 is not done yet)");
  array_flag = 1;
  size_array_rows = nmodes;
  size_array_cols = 2;
  extarray = 0;
  peratom_flag = 1;
  size_peratom_cols = 2 * nmodes;
  memory->create(array, nmodes, 2, "linear/modes:array");
}

ComputeLinearModes::~ComputeLinearModes()
{
  memory->destroy(array);
  memory->destroy(shapes);
}

/* ---------------------------------------------------------------------- */

void ComputeLinearModes::init()
{
  pair = dynamic_cast<PairHertzLattice *>(force->pair_match("hertz/lattice", 1));
  if (!pair) error->all(FLERR, "Compute linear/modes requires pair_style hertz/lattice");
}

/* ---------------------------------------------------------------------- */

void ComputeLinearModes::solve()
{
  if (solved_step == update->ntimestep) return;
  if (atom->nmax > nmax) {
    memory->destroy(shapes);
    nmax = atom->nmax;
    memory->create(shapes, nmax, 2 * nmodes, "linear/modes:shapes");
    array_atom = shapes;
  }
  const granwave::LatticeState state =
      granwave::gather_lattice_state(lmp, pair, nullptr, "Compute linear/modes");

  // proc 0: the modes; per atom ID the 2 nmodes shape values
  std::vector<double> by_tag(2 * nmodes * static_cast<size_t>(atom->map_tag_max), 0.0);
  int solved = 1, unstable = 0, free_bodies = 0;
  if (comm->me == 0) {
    const double w = 2.0 * M_PI * target;
    // below every mode for FREQ 0 (w^2 = 0 may be one: a floating bead)
    const double w2 = target > 0.0 ? w * w : -1.0;
    granwave::LatticeModes modes;
    const double start = MPI_Wtime();
    const granwave::LatticeMatrices matrices = granwave::assemble(state.natoms(), state.bonds);
    solved = granwave::lattice_modes(matrices, state.mass, state.dof, nmodes, w2, modes) ? 1 : 0;
    // |w^2| within round-off of 0: a body free of bonds (a bead whose bonds
    // all opened), not an instability
    const double zero = granwave::ZERO_MODE * granwave::stiffness_scale(matrices, state.mass,
                                                                        state.dof);
    if (solved) {
      for (int j = 0; j < nmodes; ++j) {
        // w^2 < 0, an unstable mode, as a negative frequency: never clipped to 0
        const double w2j = std::fabs(modes.w2[j]) <= zero ? 0.0 : modes.w2[j];
        array[j][0] = std::copysign(std::sqrt(std::fabs(w2j)), w2j) / (2.0 * M_PI);
        if (w2j < 0.0) ++unstable;
        if (w2j == 0.0) ++free_bodies;
        array[j][1] = granwave::participation_ratio(modes.shape.col(j), state.dof);
        for (int k = 0; k < state.natoms(); ++k)
          for (int d = 0; d < 2; ++d)
            by_tag[2 * nmodes * (state.tag[k] - 1) + 2 * j + d] = modes.shape(2 * k + d, j);
      }
      utils::logmesg(lmp, "Compute linear/modes: {} modes near {} Hz of {} atoms in {:.3g} s\n",
                     nmodes, target, state.natoms(), MPI_Wtime() - start);
      if (unstable)
        error->warning(FLERR,
                       "Compute linear/modes: {} of the {} modes have w^2 < 0 (negative "
                       "frequencies): the frozen lattice is unstable along them",
                       unstable, nmodes);
      if (free_bodies)
        error->warning(FLERR,
                       "Compute linear/modes: {} of the {} modes are zero modes (w^2 within "
                       "round-off of 0, reported as 0 Hz): beads or groups free of bonds, "
                       "not an instability", free_bodies, nmodes);
    }
  }
  MPI_Bcast(&solved, 1, MPI_INT, 0, world);
  if (!solved)
    error->all(FLERR, "Compute linear/modes: the eigensolver did not converge (or fewer than "
                      "N + 1 free components); try another N or FREQ");
  // (memory->create makes the global array one contiguous block)
  MPI_Bcast(array[0], 2 * nmodes, MPI_DOUBLE, 0, world);
  granwave::spread_by_tag(lmp, by_tag, 2 * nmodes, groupbit, shapes);
  solved_step = update->ntimestep;
}

void ComputeLinearModes::compute_array()
{
  invoked_array = update->ntimestep;
  solve();
}

void ComputeLinearModes::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  solve();
}

/* ---------------------------------------------------------------------- */

double ComputeLinearModes::memory_usage()
{
  return static_cast<double>(nmax) * 2 * nmodes * sizeof(double);
}
