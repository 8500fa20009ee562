/* -*- c++ -*- ----------------------------------------------------------
   granwave: fix gear5, fifth-order (six-value) Gear predictor-corrector
   with per-group constrained components. See doc/fix_gear5.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(gear5,FixGear5);
// clang-format on
#else

#ifndef LMP_FIX_GEAR5_H
#define LMP_FIX_GEAR5_H

#include "fix.h"
#include "gear5_atoms.h"
#include "prescribed_motion.h"

#include <string>

namespace LAMMPS_NS {

class FixGear5 : public Fix, public granwave::PrescribedMotion {
 public:
  FixGear5(class LAMMPS *, int, char **);
  ~FixGear5() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  // what fix wall/drive tells the integrator (prescribed_motion.h)
  void hold(int dim, int groupbit) override;
  void prescribe(int i, int dim, double a, double b, double c, double d) override;
  void reset_history() override;
  // group bits of the atoms whose component d (0..2) this fix constrains
  int constrained_groupbits(int d) const { return constrained_bits[d]; }
  // Stored derivative x^(order) of local atom i, dim 0 .. dimension - 1,
  // order 2..5.
  double derivative(int i, int dim, int order) const;

 private:
  // Per atom one row, also the per-atom output: a = x'', x''', x'''',
  // x^(5) with `dimension` components each, 8 doubles in 2d (64 bytes, one
  // cache line), 12 in 3d; and whether the atom is initialised.
  // A restart record is its length, this version of the layout, the flag,
  // the row: never the length of an earlier layout's record in the same
  // dimension (layout 1: 14 values in 2d and 3d; layout 2, with a_z and
  // the flag in the row: 12 in 2d, 15 in 3d).
  static constexpr double RESTART_LAYOUT = 3.0;

  const int dimension;
  const int nrow;    // (1 + GEAR5_NHIGH) * dimension

  double c0;
  granwave::Gear5Coeffs coeffs;
  int constrained_bits[3];    // OR of the group bits constraining x, y, z
  int prescribed_bits[3];     // OR of the group bits held by prescribers in x, y, z, this run
  int held_bits[3];           // not integrated: constrained or prescribed

  // keyword gravity: the acceleration of a fix gravity (defined with its
  // keyword disable) added in the corrector, for the atoms of its group
  std::string id_gravity;
  class Fix *gravity;
  const double *gvec;    // its acceleration vector, updated by it every step
  bool gravity_unchecked;    // the first corrector of a run checks the gravity fixes
  void check_gravity();

  double **state;
  int *initialised;    // 0 until the atom's a = f/m is set

  void initialise(int i);
  // column of x^(order) of component dim in a row, order 2..5
  int column(int dim, int order) const { return (order - 2) * dimension + dim; }
  // the constants of one pass over the atoms (gear5_atoms.h)
  granwave::Gear5Sweep sweep() const;
  template <int DIM, granwave::Gear5Stage S> void pass();
  int avx2;    // 1 if the CPU has AVX2: 2d passes take atoms in pairs
};

}    // namespace LAMMPS_NS

#endif
#endif
