/* -*- c++ -*- ----------------------------------------------------------
   granwave: fix energy/ledger, running energy balance of a Hertz packing
   (kinetic, elastic, gravitational energy, work of wall drives, energy
   dissipated by the normal and the tangential damping, and the residual
   that the numerics created or destroyed). See doc/fix_energy_ledger.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(energy/ledger,FixEnergyLedger);
// clang-format on
#else

#ifndef LMP_FIX_ENERGY_LEDGER_H
#define LMP_FIX_ENERGY_LEDGER_H

#include "fix.h"

#include <array>
#include <vector>

namespace LAMMPS_NS {

class FixEnergyLedger : public Fix {
 public:
  // components of the global vector (0-based here, f_ID[k+1] in a deck)
  enum { KINETIC, ELASTIC, GRAVITY, WORK_DRIVE, DISSIPATED_N, DISSIPATED_S, RESIDUAL,
         RESIDUAL_REL, NVECTOR };
  // the residual's floor of round-off, relative to the energies held
  static constexpr double ROUNDOFF = 1e-10;

  FixEnergyLedger(class LAMMPS *, int, char **);
  ~FixEnergyLedger() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // for fix stability/guard: the latest values, valid after a sample
  double value(int k) const { return values[k]; }
  bigint sampled_step() const { return last_step; }

 private:
  class PairHertzLattice *pair;
  std::vector<class FixWallDrive *> drives;
  std::vector<int> drive_bits, drive_dims;
  std::vector<double> drive_mass;     // total mass of each drive's atoms
  std::vector<double> drive_weight;   // their weight m g along the driven component
  std::vector<class Fix *> gravities;

  // accumulated state, written to restart files
  int started;                    // 1 once the reference energy is set
  double energy0, elastic0, gravity0;    // reference (before any set-up jump)
  double work_drive, dissipated_n, dissipated_s;
  double rate_drive, rate_n, rate_s;     // rates at the last sample
  bigint last_step;
  double last_dt;
  std::vector<std::array<double, 3>> u_last;    // u, u', u'' of each drive at the last sample

  double values[NVECTOR];

  void sample(bool at_setup);
  double elastic_energy();
  std::array<double, 3> bond_sums(double *force) const;
  double gravity_energy() const;
  double kinetic_energy() const;
  double jump_work(const std::vector<double> &jumps);
};

}    // namespace LAMMPS_NS

#endif
#endif
