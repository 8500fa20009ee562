/* -*- c++ -*- ----------------------------------------------------------
   granwave: fix front/speed, per layer the least-squares velocity of the
   wave front given by compute wave/front, accumulated during the run.
   See doc/fix_front_speed.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(front/speed,FixFrontSpeed);
// clang-format on
#else

#ifndef LMP_FIX_FRONT_SPEED_H
#define LMP_FIX_FRONT_SPEED_H

#include "fix.h"
#include "lsq_kernel.h"
#include "restart_args.h"
#include "step_clock.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixFrontSpeed : public Fix {
 public:
  FixFrontSpeed(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void reset_dt() override;
  void end_of_step() override;
  double compute_array(int, int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  std::string id_front;
  class Compute *front;
  int nrows;
  double xlo, xhi;                  // front positions that enter the fit
  granwave::StepClock clock;        // t = 0 when the fix is defined
  std::vector<double> sums;         // per row granwave::LINE_NSUMS sums
  std::vector<int> passed;          // 1 once the row's front went beyond xhi

  granwave::RestartArgs restart_args() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
