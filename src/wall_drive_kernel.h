/* -*- c++ -*- ----------------------------------------------------------
   granwave kernel: prescribed wall displacement u(t) and its derivatives.

   step: u = A for t >= 0 (the paper's pulse: the wall is moved
         instantaneously by A and stays), u = 0 before.
   sine: u = A sin(w t) for t >= 0, w = 2 pi f, u = 0 before.
   The derivatives up to fifth order are returned so a Gear integrator can
   carry the driven component's exact state.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_WALL_DRIVE_KERNEL_H
#define GRANWAVE_WALL_DRIVE_KERNEL_H

#include <cmath>

namespace granwave {

enum class DriveShape { STEP, SINE };

struct DriveState {
  double d[6];    // d[k] = k-th time derivative of u, k = 0..5
};

inline DriveState drive_state(DriveShape shape, double amplitude, double omega, double t)
{
  DriveState s = {{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}};
  if (t < 0.0) return s;
  if (shape == DriveShape::STEP) {
    s.d[0] = amplitude;
    return s;
  }
  // d^k/dt^k sin(w t) cycles through sin, cos, -sin, -cos scaled by w^k
  const double sn = std::sin(omega * t), cs = std::cos(omega * t);
  const double cycle[4] = {sn, cs, -sn, -cs};
  double scale = amplitude;
  for (int k = 0; k < 6; ++k) {
    s.d[k] = scale * cycle[k % 4];
    scale *= omega;
  }
  return s;
}

}    // namespace granwave

#endif
