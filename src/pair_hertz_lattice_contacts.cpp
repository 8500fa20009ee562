/* ----------------------------------------------------------------------
   granwave: pair_style hertz/lattice, contact summary for the energy
   ledger and the stability guard. Kept apart from the force loop: it is
   called every few steps by other fixes, walks the partner lists (not the
   per-build bond list) and so does not depend on how the force loop is
   organised.
------------------------------------------------------------------------- */

#include "pair_hertz_lattice.h"

#include "fix_lattice_bonds.h"
#include "hertz_kernel.h"
#include "stability_kernel.h"

#include "atom.h"
#include "domain.h"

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
  const int *type = atom->type;
  const int *mask = atom->mask;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;

  for (int i = 0; i < atom->nlocal; ++i) {
    double ksum = 0.0, csum = 0.0;
    for (int n = 0; n < fix_bonds->npartner[i]; ++n) {
      const tagint jtag = fix_bonds->partner[i][n];
      int j = atom->map(jtag);
      if (j < 0) continue;
      j = domain->closest_image(i, j);
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) continue;

      const int itype = type[i], jtype = type[j];
      const double meff = granwave::effective_mass(rmass[i], rmass[j]);
      const double g = granwave::hertz_stiffness(Y[itype][jtype], radius[i], radius[j]);
      const double r = std::sqrt(rsq);
      const double d = radsum - r;
      const double k = granwave::hertz_tangent_stiffness(g, d);
      const double w = granwave::gershgorin_weight(rmass[i], rmass[j]);
      ksum += k * w;
      csum += std::max(gamma_n[itype][jtype], gamma_s[itype][jtype]) * meff * w;
      s.omega_contact = std::max(s.omega_contact, std::sqrt(k / meff));
      const double frac = d / std::min(radius[i], radius[j]);
      if (frac > s.overlap) {
        s.overlap = frac;
        s.overlap_tags[0] = std::min(tag[i], jtag);
        s.overlap_tags[1] = std::max(tag[i], jtag);
      }
      if (tag[i] > jtag) continue;

      // once per bond: energy, dissipation, force on driven atoms
      const double cn = gamma_n[itype][jtype] * meff, cs = gamma_s[itype][jtype] * meff;
      const double vij[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
      double fij[3];
      granwave::hertz_contact<true>(del, rsq, radsum, g, cn, cs, vij, fij);
      const double vn = (del[0] * vij[0] + del[1] * vij[1] + del[2] * vij[2]) / r;
      const double vt_sq = vij[0] * vij[0] + vij[1] * vij[1] + vij[2] * vij[2] - vn * vn;
      s.elastic += granwave::hertz_energy(g, d);
      s.dissipation_n += cn * vn * vn;
      s.dissipation_s += cs * std::max(vt_sq, 0.0);
      for (size_t m = 0; m < drive_bits.size(); ++m) {
        if (mask[i] & drive_bits[m]) drive_force[m] += fij[drive_dims[m]];
        if (mask[j] & drive_bits[m]) drive_force[m] -= fij[drive_dims[m]];
      }
    }
    s.omega_sq = std::max(s.omega_sq, ksum);
    s.gamma = std::max(s.gamma, csum);
  }
}
