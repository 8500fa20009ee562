/* ----------------------------------------------------------------------
   granwave: compute linear/response

   The linear lattice of the current state (assumed static): the frozen
   bonds' stiffness and damping (linear_lattice.h), gathered on proc 0 with
   the masses and the held and prescribed components (lattice_state.h);
   proc 0 solves the complex sparse system and sends back the acceleration
   amplitude and phase per atom ID.
------------------------------------------------------------------------- */

#include "compute_linear_response.h"

#include "fix_wall_drive.h"
#include "lattice_state.h"
#include "pair_hertz_lattice.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <mpi.h>
#include <vector>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeLinearResponse::ComputeLinearResponse(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), drive(nullptr), nmax(0), result(nullptr)
{
  if (narg != 4)
    error->all(FLERR, "Illegal compute linear/response command: expected the ID of a fix "
                      "wall/drive");
  id_drive = arg[3];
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
  if (atom->nmax > nmax) {
    memory->destroy(result);
    nmax = atom->nmax;
    memory->create(result, nmax, NCOL, "linear/response:result");
    array_atom = result;
  }

  const granwave::LatticeState state =
      granwave::gather_lattice_state(lmp, pair, drive, "Compute linear/response");

  // proc 0 solves; results by atom ID in lockin's layout: amp_x, phase_x,
  // amp_y, phase_y, and zero means
  std::vector<double> by_tag(NCOL * static_cast<size_t>(atom->map_tag_max), 0.0);
  int solved = 1;
  if (comm->me == 0) {
    const int n = state.natoms();
    const double w = drive->drive_omega();
    Eigen::VectorXcd U;
    const double start = MPI_Wtime();
    solved = granwave::drive_response(granwave::assemble(n, state.bonds), state.mass, state.dof,
                                      state.prescribed, w, U) ? 1 : 0;
    if (solved) {
      for (int k = 0; k < n; ++k)
        for (int d = 0; d < 2; ++d)
          granwave::acceleration_amplitude_phase(U[2 * k + d], w,
                                                 by_tag[NCOL * (state.tag[k] - 1) + 2 * d],
                                                 by_tag[NCOL * (state.tag[k] - 1) + 2 * d + 1]);
      utils::logmesg(lmp, "Compute linear/response: {} atoms, {} bonds, solved in {:.3g} s\n", n,
                     state.bonds.size(), MPI_Wtime() - start);
    }
  }
  MPI_Bcast(&solved, 1, MPI_INT, 0, world);
  if (!solved)
    error->all(FLERR, "Compute linear/response: the linear system is singular at this "
                      "frequency (a resonance of the undamped lattice)");
  granwave::spread_by_tag(lmp, by_tag, NCOL, groupbit, result);
}

/* ---------------------------------------------------------------------- */

double ComputeLinearResponse::memory_usage()
{
  return static_cast<double>(nmax) * NCOL * sizeof(double);
}
