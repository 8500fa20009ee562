/* ----------------------------------------------------------------------
   granwave: compute contact/local

   The bonds are the frozen topology of pair_style hertz/lattice (its
   internal fix LATTICE_BONDS); the force law is that of hertz_kernel.h.
   Each bond is listed once globally, by the proc that owns its atom of
   lower ID, and only if both atoms are in the group.
------------------------------------------------------------------------- */

#include "compute_contact_local.h"

#include "fix_lattice_bonds.h"
#include "hertz_kernel.h"
#include "pair_hertz_lattice.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeContactLocal::ComputeContactLocal(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0), array(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute contact/local command: no arguments expected");
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = NCOL;
}

/* ---------------------------------------------------------------------- */

ComputeContactLocal::~ComputeContactLocal()
{
  memory->destroy(array);
}

/* ---------------------------------------------------------------------- */

void ComputeContactLocal::init()
{
  pair = dynamic_cast<PairHertzLattice *>(force->pair_match("hertz/lattice", 1));
  if (!pair) error->all(FLERR, "Compute contact/local requires pair_style hertz/lattice");
  if (!pair->topology())
    error->all(FLERR, "Compute contact/local: pair hertz/lattice has no bond topology");
}

/* ----------------------------------------------------------------------
   visit(i, j, jtag) for every bond this proc lists: i owned, tag[i] < jtag,
   j the image of the partner closest to i, both atoms in the group
------------------------------------------------------------------------- */

template <class Visit> void ComputeContactLocal::for_each_bond(Visit visit)
{
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  pair->topology()->for_each_partner([&](int i, int j, tagint jtag) {
    if (tag[i] < jtag && (mask[i] & groupbit) && (mask[j] & groupbit)) visit(i, j, jtag);
  });
}

/* ---------------------------------------------------------------------- */

void ComputeContactLocal::compute_local()
{
  invoked_local = update->ntimestep;
  if (!pair->topology()->built)
    error->all(FLERR, "Compute contact/local: the bond topology is frozen at the first run; "
                      "use run 0 before the first output");

  int count = 0;
  for_each_bond([&](int, int, tagint) { count++; });
  if (count > nmax) {
    nmax = count;
    memory->destroy(array);
    memory->create(array, nmax, NCOL, "contact/local:array");
  }
  size_local_rows = count;
  array_local = array;

  double **x = atom->x;
  const double *radius = atom->radius;
  const tagint *tag = atom->tag;
  int m = 0;
  for_each_bond([&](int i, int j, tagint jtag) {
    const double dx = x[j][0] - x[i][0];
    const double dy = x[j][1] - x[i][1];
    const double dz = x[j][2] - x[i][2];
    const double d = radius[i] + radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
    // direction of the bond line in the xy plane, in [0, 180) degrees
    double angle = std::atan2(dy, dx) * 180.0 / M_PI;
    if (angle < 0.0) angle += 180.0;
    if (angle >= 180.0) angle -= 180.0;
    double *row = array[m++];
    row[0] = static_cast<double>(tag[i]);
    row[1] = static_cast<double>(jtag);
    row[2] = d;
    row[3] = granwave::hertz_force(pair->bond_law(i, j).g, d);
    row[4] = angle;
  });
}

/* ---------------------------------------------------------------------- */

double ComputeContactLocal::memory_usage()
{
  return static_cast<double>(nmax) * NCOL * sizeof(double);
}
