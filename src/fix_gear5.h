/* -*- c++ -*- ----------------------------------------------------------
   granwave: fix gear5, fifth-order (six-value) Gear predictor-corrector
   with per-group constrained components. See doc/fix_gear5.rst.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_GEAR5_H
#define LMP_FIX_GEAR5_H

#include "atom.h"
#include "fix.h"
#include "gear5_kernel.h"

namespace LAMMPS_NS {

class FixGear5 : public Fix {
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

  // For fixes that prescribe motion (fix wall/drive), local atom i, dim 0..2.
  // Overwrites the stored unscaled derivatives of one component:
  // a = x'', b = x''', c = x'''', d = x^(5). Call from setup() or later (an
  // atom not yet initialised is first initialised from its current force).
  void prescribe(int i, int dim, double a, double b, double c, double d);
  // Forget the derivative history of every atom (after a discontinuity of
  // the state, e.g. a step of fix wall/drive): each starts again from a =
  // f/m and zero higher derivatives at its next set-up or step.
  void reset_history();
  // Stored derivative x^(order) of local atom i, order 2..5.
  double derivative(int i, int dim, int order) const;

 private:
  static constexpr int FLAG = 3 * granwave::GEAR5_NHIGH;    // column of the flag in high
  static constexpr int NHIGH = FLAG + 1;
  static constexpr int NVALUES = 3 + NHIGH;    // per atom in exchange and restart

  double c0;
  granwave::Gear5Coeffs coeffs;
  int constrained_bits[3];    // OR of the group bits constraining x, y, z
  int prescribed_bits[3];     // OR of the group bits fix wall/drive moves in x, y, z
  int held_bits[3];           // not integrated: constrained or prescribed

  // per atom: accel = x'' (x y z), also the per-atom output, which must be
  // a contiguous 3-column array; high = x''', x'''', x^(5), each as x y z,
  // then the flag (0 = not yet initialised)
  double **accel;
  double **high;

  void initialise(int i);
  template <int DIM> void predict();
  template <int DIM> void correct();
  double inverse_mass(int i) const
  {
    return atom->rmass ? 1.0 / atom->rmass[i] : 1.0 / atom->mass[atom->type[i]];
  }
};

}    // namespace LAMMPS_NS

#endif
