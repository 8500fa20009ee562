/* ----------------------------------------------------------------------
   granwave: pair_style hertz/lattice, contact summary for the energy
   ledger and the stability guard. Kept apart from the force loop: it is
   called every few steps by other fixes, visits the bonds through the
   topology (fix LATTICE_BONDS, not the per-build bond list) and so does
   not depend on how the force loop is organised.
------------------------------------------------------------------------- */

#include "pair_hertz_lattice.h"

#include "fix_lattice_bonds.h"
#include "hertz_kernel.h"
#include "stability_kernel.h"

#include "atom.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   every owned atom visits all its partners (per-atom Gershgorin sums);
   energies and rates are added by the owner of the lower ID only
------------------------------------------------------------------------- */

void PairHertzLattice::contact_summary(ContactSummary &s, const std::vector<int> &drive_bits,
                                       const std::vector<int> &drive_dims,
                                       double *drive_force) const
{
  s = ContactSummary{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, {0, 0}};
  for (size_t k = 0; k < drive_bits.size(); ++k) drive_force[k] = 0.0;
  if (!fix_bonds || !fix_bonds->built) return;

  double **x = atom->x;
  double **v = atom->v;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;

  for (int i = 0; i < atom->nlocal; ++i) {
    double ksum = 0.0, csum = 0.0;
    fix_bonds->for_each_partner_of(i, [&](int j, tagint jtag) {
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) return;

      const granwave::BondLaw b = bond_law(i, j);
      const double r = std::sqrt(rsq);
      const double d = radsum - r;
      const double k = granwave::hertz_tangent_stiffness(b.g, d);
      const double w = granwave::gershgorin_weight(rmass[i], rmass[j]);
      ksum += k * w;
      csum += std::max(b.cn, b.cs) * w;
      s.omega_contact = std::max(s.omega_contact, std::sqrt(k / b.meff));
      const double frac = d / std::min(radius[i], radius[j]);
      if (frac > s.overlap) {
        s.overlap = frac;
        s.overlap_tags[0] = std::min(tag[i], jtag);
        s.overlap_tags[1] = std::max(tag[i], jtag);
      }
      if (tag[i] > jtag) return;

      // once per bond: energy, dissipation, force on driven atoms
      const double vij[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
      double fij[3];
      granwave::hertz_contact<true>(del, rsq, radsum, b.g, b.cn, b.cs, vij, fij);
      const double vn = (del[0] * vij[0] + del[1] * vij[1] + del[2] * vij[2]) / r;
      const double vt_sq = vij[0] * vij[0] + vij[1] * vij[1] + vij[2] * vij[2] - vn * vn;
      s.elastic += granwave::hertz_energy(b.g, d);
      s.dissipation_n += b.cn * vn * vn;
      s.dissipation_s += b.cs * std::max(vt_sq, 0.0);
      for (size_t m = 0; m < drive_bits.size(); ++m) {
        if (mask[i] & drive_bits[m]) drive_force[m] += fij[drive_dims[m]];
        if (mask[j] & drive_bits[m]) drive_force[m] -= fij[drive_dims[m]];
      }
    });
    s.omega_sq = std::max(s.omega_sq, ksum);
    s.gamma = std::max(s.gamma, csum);
  }
}
