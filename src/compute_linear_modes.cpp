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

#include "lattice_modes.h"
#include "lattice_state.h"
#include "pair_hertz_lattice.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <mpi.h>

using namespace LAMMPS_NS;

namespace {
// w^2 as a frequency in Hz, negative for w^2 < 0
double hertz(double w2)
{
  return std::copysign(std::sqrt(std::fabs(w2)), w2) / (2.0 * M_PI);
}
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeLinearModes::ComputeLinearModes(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmodes(0), target(0.0), pair(nullptr), solved_step(-1), nmax(0),
    shapes(nullptr)
{
  if (narg != 5)
    error->all(FLERR, "Illegal compute linear/modes command: expected N FREQ (the N modes "
                      "nearest FREQ Hz; FREQ 0: those nearest 0 Hz, the lowest of a stable "
                      "lattice)");
  nmodes = utils::inumeric(FLERR, arg[3], false, lmp);
  target = utils::numeric(FLERR, arg[4], false, lmp);
  if (nmodes < 1) error->all(FLERR, "Compute linear/modes: N {} must be > 0", arg[3]);
  // before the per-atom arrays of N modes are allocated
  if (nmodes + 1 > 2 * atom->natoms)
    error->all(FLERR, "Compute linear/modes: fewer than N + 1 = {} components ({} atoms, 2 "
                      "each); use a smaller N", static_cast<bigint>(nmodes) + 1, atom->natoms);
  if (!(target >= 0.0) || !std::isfinite(target))
    error->all(FLERR, "Compute linear/modes: FREQ {} must be a finite frequency >= 0 (Hz)", arg[4]);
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
  // a run (run 0 too) may follow a change of the state within one step:
  // constraints, diameters, positions; solve again
  solved_step = -1;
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
  int status = static_cast<int>(granwave::ModesStatus::OK), unstable = 0, free_bodies = 0;
  if (comm->me == 0) {
    // FREQ 0: the modes nearest w^2 = 0; w^2 beyond the spectrum (up to
    // inf for an absurd FREQ) is clamped to its bound by lattice_modes
    const double w = 2.0 * M_PI * target;
    granwave::LatticeModes modes;
    const double start = MPI_Wtime();
    const granwave::LatticeMatrices matrices = granwave::assemble(state.natoms(), state.bonds);
    const granwave::ModesStatus solved =
        granwave::lattice_modes(matrices, state.mass, state.dof, nmodes, w * w, modes);
    status = static_cast<int>(solved);
    // |w^2| within round-off of 0: a body free of bonds (a bead whose bonds
    // all opened), not an instability
    const double zero = granwave::ZERO_MODE * granwave::stiffness_scale(matrices, state.mass,
                                                                        state.dof);
    if (solved == granwave::ModesStatus::OK) {
      for (int j = 0; j < nmodes; ++j) {
        // w^2 < 0, an unstable mode, as a negative frequency: never clipped to 0
        const double w2j = std::fabs(modes.w2[j]) <= zero ? 0.0 : modes.w2[j];
        array[j][0] = hertz(w2j);
        if (w2j < 0.0) ++unstable;
        if (w2j == 0.0) ++free_bodies;
        array[j][1] = granwave::participation_ratio(modes.shape.col(j), state.dof);
        for (int k = 0; k < state.natoms(); ++k)
          for (int d = 0; d < 2; ++d)
            by_tag[2 * nmodes * (state.tag[k] - 1) + 2 * j + d] = modes.shape(2 * k + d, j);
      }
      utils::logmesg(lmp,
                     "Compute linear/modes: {} modes near {} Hz of {} atoms in {:.3g} s; checked: "
                     "residuals below {:g} of the spectrum's scale, orthonormal, and {} "
                     "eigenvalues in [{:.10g}, {:.10g}] Hz by an inertia count ({} shift(s))\n",
                     nmodes, target, state.natoms(), MPI_Wtime() - start, granwave::MODE_RESIDUAL,
                     modes.checked, hertz(modes.window[0]), hertz(modes.window[1]),
                     modes.attempts);
      if (modes.target_w2 != w * w)
        utils::logmesg(lmp,
                       "Compute linear/modes: FREQ {} Hz is {} every mode (the spectrum's bound "
                       "is {:.10g} Hz): the {} {} modes\n",
                       target, modes.target_w2 < w * w ? "above" : "below",
                       hertz(modes.target_w2), nmodes,
                       modes.target_w2 < w * w ? "highest" : "lowest");
      if (modes.degenerate)
        error->warning(FLERR,
                       "Compute linear/modes: the farthest of the {} modes ties with a mode "
                       "not returned, so the {} nearest {} Hz are not unique; N {} takes the "
                       "whole tie", nmodes, nmodes, target, modes.checked);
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
  MPI_Bcast(&status, 1, MPI_INT, 0, world);
  switch (static_cast<granwave::ModesStatus>(status)) {
    case granwave::ModesStatus::OK:
      break;
    case granwave::ModesStatus::TOO_FEW_FREE:
      error->all(FLERR, "Compute linear/modes: fewer than N + 1 = {} free components; use a "
                        "smaller N (or free more atoms from fix gear5's constraints)", nmodes + 1);
    case granwave::ModesStatus::NO_STIFFNESS:
      error->all(FLERR, "Compute linear/modes: no loaded bond acts on a free component (every "
                        "mode is a zero mode); run with overlapping beads first");
    case granwave::ModesStatus::NOT_CONVERGED:
      error->all(FLERR, "Compute linear/modes: no result of the eigensolver passed its checks "
                        "(residual, orthogonality, inertia count) in 4 shifts near FREQ; try "
                        "another N or FREQ");
  }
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
