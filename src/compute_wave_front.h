/* -*- c++ -*- ----------------------------------------------------------
   granwave: compute wave/front, per layer (row of the packing) the x
   position of the atom of largest total energy, kinetic plus elastic
   (Melin, PRE 49, 2353 (1994), Sec. III), or of the leading atom displaced
   by a threshold. See doc/compute_wave_front.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(wave/front,ComputeWaveFront);
// clang-format on
#else

#ifndef LMP_COMPUTE_WAVE_FRONT_H
#define LMP_COMPUTE_WAVE_FRONT_H

#include "compute.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeWaveFront : public Compute {
 public:
  ComputeWaveFront(class LAMMPS *, int, char **);
  ~ComputeWaveFront() override;
  void init() override;
  void compute_vector() override;
  double memory_usage() override;

 private:
  std::string id_pe;        // per-atom elastic energy compute
  class Compute *pe;
  int subtract_static;      // 1: energy relative to the first invocation's elastic energy
  int have_first;           // 1 once the first invocation's energy and x are stored
  double threshold;         // > 0: the leading atom displaced by this much in x
  std::string id_store;     // fix property/atom with the per-atom row and static energy
  std::string name_row, name_static, name_x0;
  int index_row, index_static, index_x0;

  // per row: this proc's best energy and tag, then the global winner
  std::vector<double> emax, emax_all, xfront;
  std::vector<tagint> tagmin, tagmin_all;

  void find_store();
  void assign_rows(double spacing);
  void lead();
};

}    // namespace LAMMPS_NS

#endif
#endif
