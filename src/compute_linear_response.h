/* -*- c++ -*- ----------------------------------------------------------
   granwave: compute linear/response, the small-amplitude response of the
   packing's frozen lattice to a sine drive of fix wall/drive, solved in
   the frequency domain (linear_lattice.h), per atom in fix lockin's
   layout. See doc/compute_linear_response.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(linear/response,ComputeLinearResponse);
// clang-format on
#else

#ifndef LMP_COMPUTE_LINEAR_RESPONSE_H
#define LMP_COMPUTE_LINEAR_RESPONSE_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class ComputeLinearResponse : public Compute {
 public:
  static constexpr int NCOL = 6;    // fix lockin's: x amp, x phase, y amp, y phase, 0, 0

  ComputeLinearResponse(class LAMMPS *, int, char **);
  ~ComputeLinearResponse() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  std::string id_drive;
  class PairHertzLattice *pair;
  class FixWallDrive *drive;
  int nmax;
  double **result;
};

}    // namespace LAMMPS_NS

#endif
#endif
