/* ----------------------------------------------------------------------
   granwave: the one link between a fix that prescribes the motion of some
   atoms' components (fix wall/drive) and an integrator that keeps a
   derivative history for them (fix gear5). The integrator implements this
   interface; the prescriber finds it among the fixes and calls it, so the
   integrator knows no prescriber and neither includes the other's header.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_PRESCRIBED_MOTION_H
#define GRANWAVE_PRESCRIBED_MOTION_H

namespace granwave {

class PrescribedMotion {
 public:
  // Component dim of the atoms in the group groupbit is moved by the caller
  // in the coming run: the integrator neither integrates it nor puts it at
  // rest. The integrator forgets every hold in its init(), so call this
  // from setup_pre_exchange(), which LAMMPS runs after the init() of every
  // fix and before any setup(), whatever the order the fixes were defined.
  virtual void hold(int dim, int groupbit) = 0;
  // Overwrite the stored derivatives of component dim of local atom i: a =
  // x'', b = x''', c = x'''', d = x^(5). From setup() on.
  virtual void prescribe(int i, int dim, double a, double b, double c, double d) = 0;
  // Forget the derivative history of every atom (after a discontinuity of
  // the state, e.g. a step): each starts again from a = f/m.
  virtual void reset_history() = 0;

 protected:
  ~PrescribedMotion() = default;
};

}    // namespace granwave

#endif
