/* ----------------------------------------------------------------------
   granwave: compute wave/front

   Rows are assigned once, when the compute is defined: the y positions of
   the group are sorted and split wherever two consecutive ones differ by
   more than half the row spacing, so a packing compressed by gravity (rows
   closer than sqrt(3)/2 D, more so at the bottom) is split correctly. The
   row of every atom and its static elastic energy are per-atom values of
   an internal fix property/atom, so they migrate and follow sorting.
------------------------------------------------------------------------- */

#include "compute_wave_front.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeWaveFront::ComputeWaveFront(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pe(nullptr), subtract_static(1), have_first(0), threshold(0.0),
    index_row(-1), index_static(-1), index_x0(-1)
{
  if (narg < 4)
    error->all(FLERR, "Illegal compute wave/front command: expected c_ID of a per-atom energy");
  if (strncmp(arg[3], "c_", 2) != 0 || !arg[3][2])
    error->all(FLERR, "Illegal compute wave/front command: {} is not c_ID", arg[3]);
  id_pe = &arg[3][2];

  double diameter = 0.0;
  for (int iarg = 4; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "diameter") != 0 && strcmp(arg[iarg], "static") != 0 &&
        strcmp(arg[iarg], "threshold") != 0)
      error->all(FLERR, "Illegal compute wave/front command: unknown keyword {} (diameter, "
                        "static or threshold)", arg[iarg]);
    if (iarg + 2 > narg)
      error->all(FLERR, "Illegal compute wave/front command: missing value for {}", arg[iarg]);
    if (strcmp(arg[iarg], "diameter") == 0) {
      diameter = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (diameter <= 0.0) error->all(FLERR, "Compute wave/front diameter must be > 0");
    } else if (strcmp(arg[iarg], "static") == 0) {
      if (strcmp(arg[iarg + 1], "yes") == 0)
        subtract_static = 1;
      else if (strcmp(arg[iarg + 1], "no") == 0)
        subtract_static = 0;
      else
        error->all(FLERR, "Illegal compute wave/front static {}: must be yes or no", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "threshold") == 0) {
      threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (threshold <= 0.0)
        error->all(FLERR, "Compute wave/front threshold {} must be > 0 (distance units)",
                   arg[iarg + 1]);
    }
  }

  const bigint natoms = group->count(igroup);
  if (natoms == 0) error->all(FLERR, "Compute wave/front group {} is empty", arg[1]);
  if (diameter == 0.0) {
    if (!atom->radius_flag)
      error->all(FLERR, "Compute wave/front needs the diameter keyword without atom radii");
    double sum = 0.0;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & groupbit) sum += 2.0 * atom->radius[i];
    MPI_Allreduce(&sum, &diameter, 1, MPI_DOUBLE, MPI_SUM, world);
    diameter /= natoms;
  }

  // the row and the static energy of each atom, kept by a fix property/atom
  id_store = std::string("WAVE_FRONT_") + id;
  name_row = id_store + "_row";
  name_static = id_store + "_static";
  name_x0 = id_store + "_x0";
  modify->add_fix(fmt::format("{} all property/atom d_{} d_{} d_{}", id_store, name_row,
                              name_static, name_x0));
  find_store();
  assign_rows(0.5 * std::sqrt(3.0) * diameter);

  vector_flag = 1;
  extvector = 0;
  vector = xfront.data();
}

/* ---------------------------------------------------------------------- */

ComputeWaveFront::~ComputeWaveFront()
{
  if (modify->find_fix(id_store) >= 0) modify->delete_fix(id_store);
}

/* ---------------------------------------------------------------------- */

void ComputeWaveFront::find_store()
{
  int flag, cols;
  index_row = atom->find_custom(name_row.c_str(), flag, cols);
  index_static = atom->find_custom(name_static.c_str(), flag, cols);
  index_x0 = atom->find_custom(name_x0.c_str(), flag, cols);
  if (index_row < 0 || index_static < 0 || index_x0 < 0)
    error->all(FLERR, "Compute wave/front {}: its fix property/atom {} was deleted", id, id_store);
}

/* ----------------------------------------------------------------------
   rows from the y positions of the whole group (gathered once)
------------------------------------------------------------------------- */

void ComputeWaveFront::assign_rows(double spacing)
{
  double **x = atom->x;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  std::vector<double> ylocal;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) ylocal.push_back(x[i][1]);
  const int nmine = static_cast<int>(ylocal.size());
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> yall(displs.back() + counts.back());
  MPI_Allgatherv(ylocal.data(), nmine, MPI_DOUBLE, yall.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);
  std::sort(yall.begin(), yall.end());

  // a gap wider than half the spacing separates two rows; the boundary
  // between them is the middle of the gap
  std::vector<double> boundary;
  for (size_t k = 1; k < yall.size(); k++)
    if (yall[k] - yall[k - 1] > 0.5 * spacing) boundary.push_back(0.5 * (yall[k] + yall[k - 1]));

  double *row = atom->dvector[index_row];
  for (int i = 0; i < nlocal; i++)
    row[i] = (mask[i] & groupbit)
        ? static_cast<double>(std::upper_bound(boundary.begin(), boundary.end(), x[i][1]) -
                              boundary.begin())
        : -1.0;

  size_vector = static_cast<int>(boundary.size()) + 1;
  emax.resize(size_vector);
  emax_all.resize(size_vector);
  xfront.assign(size_vector, 0.0);
  tagmin.resize(size_vector);
  tagmin_all.resize(size_vector);
  if (comm->me == 0)
    utils::logmesg(lmp, "Compute wave/front {}: {} rows (spacing {:.6g})\n", id, size_vector,
                   spacing);
}

/* ---------------------------------------------------------------------- */

void ComputeWaveFront::init()
{
  const int icompute = modify->find_compute(id_pe);
  if (icompute < 0) error->all(FLERR, "Compute wave/front: compute {} does not exist", id_pe);
  pe = modify->compute[icompute];
  if (!pe->peratom_flag || pe->size_peratom_cols != 0)
    error->all(FLERR, "Compute wave/front: compute {} does not compute a per-atom vector", id_pe);
  find_store();
}

/* ---------------------------------------------------------------------- */

void ComputeWaveFront::compute_vector()
{
  invoked_vector = update->ntimestep;

  if (!(pe->invoked_flag & Compute::INVOKED_PERATOM)) {
    pe->compute_peratom();
    pe->invoked_flag |= Compute::INVOKED_PERATOM;
  }
  const double *epot = pe->vector_atom;
  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const double *row = atom->dvector[index_row];
  double *estatic = atom->dvector[index_static];
  const int nlocal = atom->nlocal;

  // the first invocation's elastic energy is the static one, its x the origin
  // of the displacements
  if (!have_first) {
    double *x0 = atom->dvector[index_x0];
    for (int i = 0; i < nlocal; i++) {
      estatic[i] = (subtract_static && (mask[i] & groupbit)) ? epot[i] : 0.0;
      x0[i] = x[i][0];
    }
    have_first = 1;
  }

  // per row: largest energy, and among equal ones the lowest tag, so the
  // winner does not depend on the decomposition
  std::fill(emax.begin(), emax.end(), -DBL_MAX);
  std::vector<double> energy(nlocal, 0.0);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    const double vsq = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    energy[i] = 0.5 * force->mvv2e * m * vsq + epot[i] - (subtract_static ? estatic[i] : 0.0);
    const int r = static_cast<int>(row[i]);
    if (r >= 0 && r < size_vector) emax[r] = std::max(emax[r], energy[i]);
  }
  MPI_Allreduce(emax.data(), emax_all.data(), size_vector, MPI_DOUBLE, MPI_MAX, world);

  std::fill(tagmin.begin(), tagmin.end(), MAXTAGINT);
  for (int i = 0; i < nlocal; i++) {
    const int r = static_cast<int>(row[i]);
    if ((mask[i] & groupbit) && r >= 0 && r < size_vector && energy[i] == emax_all[r])
      tagmin[r] = std::min(tagmin[r], tag[i]);
  }
  MPI_Allreduce(tagmin.data(), tagmin_all.data(), size_vector, MPI_LMP_TAGINT, MPI_MIN, world);

  // the owner of each winner contributes its x; rows without atoms give 0
  std::vector<double> xmine(size_vector, 0.0);
  for (int i = 0; i < nlocal; i++) {
    const int r = static_cast<int>(row[i]);
    if ((mask[i] & groupbit) && r >= 0 && r < size_vector && tag[i] == tagmin_all[r])
      xmine[r] = x[i][0];
  }
  MPI_Allreduce(xmine.data(), xfront.data(), size_vector, MPI_DOUBLE, MPI_SUM, world);
  if (threshold > 0.0) lead();
}

/* ----------------------------------------------------------------------
   the leading edge: per row, the largest x among the atoms displaced in x
   by threshold or more since the first invocation (the maximum of x is the
   same on any decomposition); a row where none is keeps the winner's x
------------------------------------------------------------------------- */

void ComputeWaveFront::lead()
{
  double **x = atom->x;
  const int *mask = atom->mask;
  const double *row = atom->dvector[index_row];
  const double *x0 = atom->dvector[index_x0];
  std::vector<double> xmine(size_vector, -DBL_MAX), xlead(size_vector);
  for (int i = 0; i < atom->nlocal; i++) {
    const int r = static_cast<int>(row[i]);
    if ((mask[i] & groupbit) && r >= 0 && r < size_vector && x[i][0] - x0[i] >= threshold)
      xmine[r] = std::max(xmine[r], x[i][0]);
  }
  MPI_Allreduce(xmine.data(), xlead.data(), size_vector, MPI_DOUBLE, MPI_MAX, world);
  for (int r = 0; r < size_vector; r++)
    if (xlead[r] > -DBL_MAX) xfront[r] = xlead[r];
}

/* ---------------------------------------------------------------------- */

double ComputeWaveFront::memory_usage()
{
  return 6.0 * size_vector * sizeof(double) + 3.0 * atom->nmax * sizeof(double);
}
