/* ----------------------------------------------------------------------
   granwave: per-atom frozen bond topology for pair_style hertz/lattice
------------------------------------------------------------------------- */

#include "fix_lattice_bonds.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixLatticeBonds::FixLatticeBonds(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), built(0), npartner(nullptr), partner(nullptr), nmax_grown(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix LATTICE_BONDS command");

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  // values per atom in pack_exchange: Comm sizes its buffers from this
  maxexchange = 1 + MAXPARTNER;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

/* ---------------------------------------------------------------------- */

FixLatticeBonds::~FixLatticeBonds()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(npartner);
  memory->destroy(partner);
}

/* ---------------------------------------------------------------------- */

int FixLatticeBonds::setmask()
{
  return 0;
}

/* ----------------------------------------------------------------------
   global state: whether the topology has been built (and frozen)
------------------------------------------------------------------------- */

void FixLatticeBonds::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double list[1] = {static_cast<double>(built)};
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(list), 1, fp);
  }
}

void FixLatticeBonds::restart(char *buf)
{
  built = static_cast<int>(reinterpret_cast<double *>(buf)[0]);
}

/* ---------------------------------------------------------------------- */

bool FixLatticeBonds::has_partner(int i, tagint jtag) const
{
  for (int n = 0; n < npartner[i]; n++)
    if (partner[i][n] == jtag) return true;
  return false;
}

/* ---------------------------------------------------------------------- */

// new slots start without bonds: atoms may migrate or be written to a
// restart file before the topology is built
void FixLatticeBonds::grow_arrays(int nmax)
{
  memory->grow(npartner, nmax, "lattice/bonds:npartner");
  memory->grow(partner, nmax, MAXPARTNER, "lattice/bonds:partner");
  for (int i = nmax_grown; i < nmax; i++) npartner[i] = 0;
  nmax_grown = nmax;
}

void FixLatticeBonds::copy_arrays(int i, int j, int /*delflag*/)
{
  npartner[j] = npartner[i];
  for (int n = 0; n < npartner[i]; n++) partner[j][n] = partner[i][n];
}

// atoms created after the topology was frozen have no bonds
void FixLatticeBonds::set_arrays(int i)
{
  npartner[i] = 0;
}

/* ----------------------------------------------------------------------
   migration: count, then the partner IDs
------------------------------------------------------------------------- */

int FixLatticeBonds::pack_exchange(int i, double *buf)
{
  int m = 0;
  buf[m++] = npartner[i];
  for (int n = 0; n < npartner[i]; n++) buf[m++] = ubuf(partner[i][n]).d;
  return m;
}

int FixLatticeBonds::unpack_exchange(int nlocal, double *buf)
{
  int m = 0;
  npartner[nlocal] = static_cast<int>(buf[m++]);
  for (int n = 0; n < npartner[nlocal]; n++) partner[nlocal][n] = (tagint) ubuf(buf[m++]).i;
  return m;
}

/* ----------------------------------------------------------------------
   restart: buf[0] is the length of this fix's record (read by other fixes)
------------------------------------------------------------------------- */

int FixLatticeBonds::pack_restart(int i, double *buf)
{
  const int m = 1 + pack_exchange(i, &buf[1]);
  buf[0] = m;
  return m;
}

void FixLatticeBonds::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  unpack_exchange(nlocal, &extra[nlocal][m + 1]);
}

int FixLatticeBonds::size_restart(int nlocal)
{
  return npartner[nlocal] + 2;
}

int FixLatticeBonds::maxsize_restart()
{
  return MAXPARTNER + 2;
}

/* ---------------------------------------------------------------------- */

double FixLatticeBonds::memory_usage()
{
  return static_cast<double>(atom->nmax) * (sizeof(int) + MAXPARTNER * sizeof(tagint));
}
