/* ----------------------------------------------------------------------
   granwave: the frozen bond topology of pair_style hertz/lattice
------------------------------------------------------------------------- */

#include "fix_lattice_bonds.h"

#include "cell_list.h"
#include "restart_args.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"

#include <algorithm>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixLatticeBonds::FixLatticeBonds(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), built(0), tolerance(-1.0), npartner(nullptr), partner(nullptr), nslot(0), nmax_grown(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix LATTICE_BONDS command");

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  // values per atom in pack_exchange, for the size of Comm's buffers: the
  // bound, not 1 + nslot, since Comm::init() reads it before the set-up
  // builds the topology; it only sizes buffers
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
   global state: restart_args.h's tag, then 0 before the topology is
   built, else 1 + the partner slots per atom, then the tolerance it was
   frozen with. Files of earlier versions hold the state alone (no tag), 1
   once built with the fixed 12 slots: read as such, tolerance unknown.
   Modify::add_fix() calls restart() before unpack_restart(), so the slots
   exist when the partner IDs arrive.
------------------------------------------------------------------------- */

void FixLatticeBonds::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double list[3] = {granwave::RESTART_TAG, built ? 1.0 + nslot : 0.0, tolerance};
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(list), 1, fp);
  }
}

void FixLatticeBonds::restart(char *buf)
{
  const double *list = reinterpret_cast<double *>(buf);
  const bool tagged = list[0] == granwave::RESTART_TAG;
  const double state = tagged ? list[1] : list[0];
  tolerance = tagged ? list[2] : -1.0;
  if (!(state >= 0.0 && state <= 1.0 + MAXPARTNER) || state != static_cast<int>(state))
    error->all(FLERR, "Fix LATTICE_BONDS: invalid topology record {} in the restart file", state);
  built = state > 0.0 ? 1 : 0;
  const int slots = static_cast<int>(state) - 1;
  set_slots(state == 1.0 ? MAXPARTNER : std::max(slots, 0));
}

/* ----------------------------------------------------------------------
   each atom stores the IDs of all its partners, in as many slots per atom
   as the most partners of any atom. A first pass counts them, a second
   stores them, in the order in which their first image is visited.
------------------------------------------------------------------------- */

void FixLatticeBonds::freeze(double tolerance_frozen, double maxrad)
{
  const tagint *tag = atom->tag;
  const double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const double factor = 1.0 + tolerance_frozen;
  const double cut = 2.0 * factor * maxrad;
  // periodic images of i itself are no bond
  auto within_reach = [&](int i, int j, double rsq) {
    const double reach = factor * (radius[i] + radius[j]);
    return rsq < reach * reach && tag[j] != tag[i];
  };

  // count each partner once, at its image closest to i
  for (int i = 0; i < nlocal; ++i) npartner[i] = 0;
  granwave::for_each_close_pair(atom->x, nlocal, nall, cut, [&](int i, int j, double rsq) {
    if (within_reach(i, j, rsq) && domain->closest_image(i, atom->map(tag[j])) == j)
      ++npartner[i];
  });
  int most = 0;
  bigint nends = 0;
  for (int i = 0; i < nlocal; ++i) {
    most = std::max(most, npartner[i]);
    nends += npartner[i];
    npartner[i] = 0;
  }
  int most_all;
  MPI_Allreduce(&most, &most_all, 1, MPI_INT, MPI_MAX, world);
  if (most_all > MAXPARTNER)
    error->all(FLERR,
               "Pair hertz/lattice: an atom has more than {} partners within tolerance {}; "
               "reduce the tolerance",
               MAXPARTNER, tolerance_frozen);
  set_slots(most_all);

  // a second image of a partner is no new bond
  granwave::for_each_close_pair(atom->x, nlocal, nall, cut, [&](int i, int j, double rsq) {
    if (within_reach(i, j, rsq) && !has_partner(i, tag[j])) partner[i][npartner[i]++] = tag[j];
  });

  bigint nends_all;
  MPI_Allreduce(&nends, &nends_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0)
    utils::logmesg(lmp, "Pair hertz/lattice: froze {} bonds (tolerance {})\n", nends_all / 2,
                   tolerance_frozen);
  built = 1;
  tolerance = tolerance_frozen;
}

/* ----------------------------------------------------------------------
   each pair counted once, by the owner of the lower ID
------------------------------------------------------------------------- */

bigint FixLatticeBonds::unbonded_contacts(double maxrad) const
{
  const tagint *tag = atom->tag;
  const double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  bigint count = 0;
  granwave::for_each_close_pair(atom->x, nlocal, nlocal + atom->nghost, 2.0 * maxrad,
                                [&](int i, int j, double rsq) {
                                  const double radsum = radius[i] + radius[j];
                                  if (tag[i] < tag[j] && rsq < radsum * radsum &&
                                      !has_partner(i, tag[j]))
                                    ++count;
                                });
  bigint count_all;
  MPI_Allreduce(&count, &count_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return count_all;
}

/* ---------------------------------------------------------------------- */

bool FixLatticeBonds::has_partner(int i, tagint jtag) const
{
  for (int n = 0; n < npartner[i]; n++)
    if (partner[i][n] == jtag) return true;
  return false;
}

/* ----------------------------------------------------------------------
   n partner slots per atom, keeping the partners of the owned atoms (each
   has at most n). Collective: every proc must hold the same number.
------------------------------------------------------------------------- */

void FixLatticeBonds::set_slots(int n)
{
  if (n == nslot) return;
  tagint **old = partner;
  partner = nullptr;
  if (n > 0) memory->create(partner, nmax_grown, n, "lattice/bonds:partner");
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < npartner[i]; k++) partner[i][k] = old[i][k];
  // unused entries may be stale: none may claim more than n partners
  for (int i = nlocal; i < nmax_grown; i++) npartner[i] = 0;
  memory->destroy(old);
  nslot = n;
}

/* ---------------------------------------------------------------------- */

// new entries start without bonds: atoms may migrate or be written to a
// restart file before the topology is built
void FixLatticeBonds::grow_arrays(int nmax)
{
  memory->grow(npartner, nmax, "lattice/bonds:npartner");
  if (nslot > 0) memory->grow(partner, nmax, nslot, "lattice/bonds:partner");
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
  if (static_cast<int>(extra[nlocal][m + 1]) > nslot)
    error->one(FLERR, "Fix LATTICE_BONDS: an atom in the restart file has more partners "
                      "than its global record allows (written by an earlier granwave version?)");
  unpack_exchange(nlocal, &extra[nlocal][m + 1]);
}

int FixLatticeBonds::size_restart(int nlocal)
{
  return npartner[nlocal] + 2;
}

int FixLatticeBonds::maxsize_restart()
{
  return nslot + 2;
}

/* ---------------------------------------------------------------------- */

double FixLatticeBonds::memory_usage()
{
  return static_cast<double>(atom->nmax) * (sizeof(int) + nslot * sizeof(tagint));
}
