/* -*- c++ -*- ----------------------------------------------------------
   granwave: fix stability/guard, time-step advice at run start and checks
   every N steps that stop a run going bad (non-finite state, excessive
   overlap, energy created without a source). See
   doc/fix_stability_guard.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(stability/guard,FixStabilityGuard);
// clang-format on
#else

#ifndef LMP_FIX_STABILITY_GUARD_H
#define LMP_FIX_STABILITY_GUARD_H

#include "fix.h"
#include "stability_kernel.h"

#include <string>

namespace LAMMPS_NS {

class FixStabilityGuard : public Fix {
 public:
  enum { OMEGA_MAX, GAMMA_MAX, DT_STABLE, DT_ACCURATE, OVERLAP_MAX, NVECTOR };

  FixStabilityGuard(class LAMMPS *, int, char **);
  ~FixStabilityGuard() override;
  int setmask() override;
  void pre_exchange() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;

 private:
  double overlap_max;       // stop when d > overlap_max * min(Ri, Rj)
  char *ledger_id;          // fix energy/ledger whose residual is checked
  double growth_max;        // stop when residual / turnover > growth_max
  class FixEnergyLedger *ledger;
  class PairHertzLattice *pair;
  granwave::StabilityLimits limits;
  std::string integrator;
  int warned;               // dt > dt_stable already reported in this run
  double omega_contact;     // stiffest single contact, sqrt(k / m_eff)
  tagint overlap_tags[2];   // pair with the largest relative overlap
  double values[NVECTOR];

  void assess();
  std::string cause() const;
  void check_finite();
  void check_overlap();
  void check_energy();
};

}    // namespace LAMMPS_NS

#endif
#endif
