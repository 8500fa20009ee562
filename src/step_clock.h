/* -*- c++ -*- ----------------------------------------------------------
   granwave: physical time of a fix's own clock, t = clock + (step -
   clock_step) clock_dt. This LAMMPS version neither writes update->atime
   to restart files nor keeps it through the first run after read_restart,
   so fixes that need the time across restarts keep it themselves and
   re-anchor it whenever the timestep size may change (init, reset_dt).
------------------------------------------------------------------------- */

#ifndef GRANWAVE_STEP_CLOCK_H
#define GRANWAVE_STEP_CLOCK_H

#include "lmptype.h"

namespace granwave {

struct StepClock {
  double clock = 0.0;                  // time at clock_step
  LAMMPS_NS::bigint clock_step = 0;
  double clock_dt = 0.0;               // timestep size since clock_step

  double time(LAMMPS_NS::bigint step) const { return clock + (step - clock_step) * clock_dt; }

  // keep the time of step, continue with timestep size dt
  void anchor(LAMMPS_NS::bigint step, double dt)
  {
    clock = time(step);
    clock_step = step;
    clock_dt = dt;
  }

  // start at time t0 at step
  void start(double t0, LAMMPS_NS::bigint step, double dt)
  {
    clock = t0;
    clock_step = step;
    clock_dt = dt;
  }
};

}    // namespace granwave

#endif
