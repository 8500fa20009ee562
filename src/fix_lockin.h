/* -*- c++ -*- ----------------------------------------------------------
   granwave: fix lockin, per-atom amplitude and phase of the x and y
   acceleration (or of another per-atom signal) at a drive frequency, from least-squares sums accumulated
   over whole drive cycles (Melin, PRE 49, 2353 (1994), Figs. 6, 7, 10, 11).
   See doc/fix_lockin.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(lockin,FixLockin);
// clang-format on
#else

#ifndef LMP_FIX_LOCKIN_H
#define LMP_FIX_LOCKIN_H

#include "fix.h"
#include "lsq_kernel.h"
#include "restart_args.h"
#include "step_clock.h"

#include <string>

namespace LAMMPS_NS {

class FixLockin : public Fix {
 public:
  FixLockin(class LAMMPS *, int, char **);
  ~FixLockin() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void reset_dt() override;
  void end_of_step() override;
  double compute_vector(int) override;

  void write_restart(FILE *) override;
  void restart(char *) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

 private:
  // per atom: projections on the basis of the committed whole cycles (x
  // then y), then those of the current, incomplete cycle; with displace
  // then u and v (x, y) at the start and at the end of the committed cycles
  static constexpr int NB = granwave::LOCKIN_NBASIS;
  static constexpr int NSUMS = 4 * NB;
  static constexpr int NENDS = 8;    // u0x u0y v0x v0y u1x u1y v1x v1y
  static constexpr int NFIT = 6;     // amp_x phase_x amp_y phase_y mean_x mean_y

  double freq, omega, tstart;
  std::string id_signal;           // signal (or accel, displace) f_ID or c_ID; "" for the default
  bool displace;                   // fit the acceleration as the signal's second derivative
  int nsums, nresult;              // per atom: sums (and ends); output columns
  double t_first, t_last;          // displace: times of the first sample and of the committed end
  double h_sampled;                // displace: the sampling interval of the sums
  class Fix *accel_fix;            // the signal's fix, or the default's fix gear5
  class Compute *signal_compute;   // the signal's compute
  std::string id_accel_logged;     // the fix gear5 taken without accel, said once
  granwave::StepClock clock;       // t = 0 when the fix is defined
  bigint last_step;                // last sampled step, -1 if none
  bigint cycle;                    // index of the current cycle, -1 before the first
  bigint ncycles;                  // committed whole cycles
  double nsamples, nsamples_partial;
  Eigen::Matrix3d gram, gram_partial, gram_inverse;

  double **sums;
  double **result;

  granwave::RestartArgs restart_args() const;
  class Fix *default_accel();
  void check_displace_sampling();
  void sample();
  void store_ends(double *const *u, int at);
  void commit(double *const *signal, double t);
  void finish(int i);
};

}    // namespace LAMMPS_NS

#endif
#endif
