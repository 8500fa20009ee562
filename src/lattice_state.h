/* -*- c++ -*- ----------------------------------------------------------
   granwave: the linear problem of the current state, gathered on proc 0
   for the frequency-domain computes (linear/response, linear/modes): per
   atom its ID, mass and the kind of each component (held where fix gear5
   constrains it or no fix gear5 integrates the atom, prescribed where a
   fix wall/drive moves it), per bond of the frozen topology its blocks'
   inputs (linear_lattice.h). The one place that reads these from LAMMPS.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_LATTICE_STATE_H
#define GRANWAVE_LATTICE_STATE_H

#include "linear_lattice.h"
#include "lmptype.h"

#include <vector>

namespace LAMMPS_NS {
class FixWallDrive;
class LAMMPS;
class PairHertzLattice;
}    // namespace LAMMPS_NS

namespace granwave {

struct LatticeState {
  std::vector<LAMMPS_NS::tagint> tag;    // atom k's ID
  std::vector<double> mass;
  std::vector<Dof> dof;                  // component 2 k + d
  std::vector<double> prescribed;        // amplitude of prescribed components
  std::vector<LatticeBond> bonds;
  int natoms() const { return static_cast<int>(tag.size()); }
};

// Collective; filled on proc 0 only (empty elsewhere). The components that
// `drive` moves are prescribed with its amplitude; those of any other fix
// wall/drive (all of them if drive is null, as for modes) are held. An
// ERROR naming `who` (the calling style) in 3d or before the topology is
// frozen.
LatticeState gather_lattice_state(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairHertzLattice *pair,
                                  const LAMMPS_NS::FixWallDrive *drive, const char *who);

// The results of proc 0, ncol values per atom ID (by_tag[ncol (ID - 1) + c],
// significant on proc 0 only), sent to every proc and written into the rows
// of its atoms: rows[i][c] for the atoms in groupbit, 0 for the others.
// Collective.
void spread_by_tag(LAMMPS_NS::LAMMPS *lmp, std::vector<double> &by_tag, int ncol, int groupbit,
                   double **rows);

}    // namespace granwave

#endif
