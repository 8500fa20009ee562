// Analytic drive u(t): values, causality and derivatives.

#include "wall_drive_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

using granwave::drive_state;
using granwave::DriveShape;

TEST(WallDriveKernel, StepJumpsAtZeroAndStays)
{
  EXPECT_EQ(drive_state(DriveShape::STEP, 1e-5, 0.0, -1e-9).d[0], 0.0);
  for (double t : {0.0, 1e-7, 3.0}) {
    const auto s = drive_state(DriveShape::STEP, 1e-5, 0.0, t);
    EXPECT_EQ(s.d[0], 1e-5);
    for (int k = 1; k < 6; ++k) EXPECT_EQ(s.d[k], 0.0);
  }
}

TEST(WallDriveKernel, SineIsZeroBeforeStartAndASinAfter)
{
  const double A = 2e-6, w = 2.0 * M_PI * 100.0;
  const auto before = drive_state(DriveShape::SINE, A, w, -1e-3);
  for (double d : before.d) EXPECT_EQ(d, 0.0);
  const double t = 0.0123;
  const auto s = drive_state(DriveShape::SINE, A, w, t);
  EXPECT_DOUBLE_EQ(s.d[0], A * std::sin(w * t));
  EXPECT_DOUBLE_EQ(s.d[1], A * w * std::cos(w * t));
  // the paper's drive: acceleration amplitude 0.5 g at 100 Hz
  const double a = 0.5 * 9.81, amp = a / (w * w);
  const double tpeak = 0.75 / 100.0;    // sin = -1
  EXPECT_NEAR(drive_state(DriveShape::SINE, amp, w, tpeak).d[2], a, 1e-12 * a);
}

TEST(WallDriveKernel, SineDerivativesMatchFiniteDifferences)
{
  const double A = 1.5, w = 3.0, t = 0.7, h = 1e-5;
  for (int k = 0; k < 5; ++k) {
    const double fd = (drive_state(DriveShape::SINE, A, w, t + h).d[k] -
                       drive_state(DriveShape::SINE, A, w, t - h).d[k]) / (2.0 * h);
    const double exact = drive_state(DriveShape::SINE, A, w, t).d[k + 1];
    EXPECT_NEAR(fd, exact, 1e-8 * std::pow(w, k + 1) * A) << "derivative " << k + 1;
  }
}
