/* -*- c++ -*- ----------------------------------------------------------
   granwave: fix wall/drive, prescribed step or sine motion of one
   component of a wall group (S. Melin, PRE 49, 2353 (1994): the left wall
   is the source of the pulse and of the 100 Hz drive).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/drive,FixWallDrive);
// clang-format on
#else

#ifndef LMP_FIX_WALL_DRIVE_H
#define LMP_FIX_WALL_DRIVE_H

#include "fix.h"
#include "prescribed_motion.h"
#include "restart_args.h"
#include "step_clock.h"
#include "wall_drive_kernel.h"

#include <vector>

namespace LAMMPS_NS {

class FixWallDrive : public Fix {
 public:
  FixWallDrive(class LAMMPS *, int, char **);
  ~FixWallDrive() override;
  int setmask() override;
  void init() override;
  void reset_dt() override;
  void setup_pre_exchange() override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  void setup(int) override;
  void post_integrate() override;
  void end_of_step() override;
  double compute_vector(int) override;
  int driven_dim() const { return dim; }
  bool is_sine() const { return shape == granwave::DriveShape::SINE; }
  double drive_amplitude() const { return amplitude; }
  double drive_omega() const { return omega; }    // 2 pi FREQ (sine)
  // displacement in place before the latest run's set-up moved the wall to
  // u(t): a step drive's jump at set-up is u(t) minus this (energy ledger)
  double displacement_before_setup() const { return u_before_setup; }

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
  int dim;                        // driven component: 0, 1, 2
  granwave::DriveShape shape;
  double amplitude, omega;        // A and 2 pi f (omega unused for step)
  double freq, start;             // as given (0 for step, 0 without start)
  granwave::StepClock clock;      // drive time t, 0 when the fix is defined
  double *xorigin;                // per-atom reference position x0 of component dim
  double u_imposed;               // displacement u last imposed on the atoms
  double u_before_setup;          // u_imposed before the latest set-up
  std::vector<granwave::PrescribedMotion *> gears;    // integrators whose stored derivatives follow u(t)
  std::vector<int> members;    // local indices of the group's atoms, until atoms move between
                               // procs or are sorted (at the next neighbor build)

  granwave::RestartArgs restart_args() const;
  void find_members();
  double drive_time() const;
  void impose(double t, bool derivatives);
};

}    // namespace LAMMPS_NS

#endif
#endif
