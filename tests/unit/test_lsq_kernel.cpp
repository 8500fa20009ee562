// Least-squares kernels of the diagnostics: straight-line fit of the front
// and the lock-in fit a cos + b sin + c, against exact data.

#include "lsq_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace granwave;

TEST(LineFit, ExactLineFarFromTimeZero)
{
  // late in a run: t ~ 1e-2 s with 1e-6 s spacing, x ~ 1e-2 m
  double sums[LINE_NSUMS] = {};
  for (int k = 0; k < 500; ++k) {
    const double t = 0.02 + k * 1e-6;
    line_fit_add(sums, t, 3e-3 + 33.3 * t);
  }
  const LineFit fit = line_fit(sums);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.v, 33.3, 33.3 * 1e-8);
  EXPECT_NEAR(fit.x0, 3e-3, 1e-9);
  EXPECT_LT(fit.v_error, 1e-6);
}

TEST(LineFit, SlopeErrorMatchesTheScatter)
{
  // x = v t + noise of rms s: the slope's standard error is s / sqrt(Stt)
  std::mt19937 gen(4711);
  std::normal_distribution<double> noise(0.0, 1e-4);
  double sums[LINE_NSUMS] = {};
  double stt = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const double t = k * 1e-5;
    line_fit_add(sums, t, 10.0 * t + noise(gen));
    stt += (t - 0.5 * (n - 1) * 1e-5) * (t - 0.5 * (n - 1) * 1e-5);
  }
  const LineFit fit = line_fit(sums);
  const double expected = 1e-4 / std::sqrt(stt);
  EXPECT_NEAR(fit.v_error, expected, 0.05 * expected);
  EXPECT_NEAR(fit.v, 10.0, 4.0 * expected);
}

TEST(LineFit, DegenerateSamplesAreInvalid)
{
  double sums[LINE_NSUMS] = {};
  EXPECT_FALSE(line_fit(sums).valid);
  line_fit_add(sums, 1.0, 2.0);
  line_fit_add(sums, 1.0, 3.0);
  EXPECT_FALSE(line_fit(sums).valid);
}

TEST(Lockin, ExactForAnySamplingOfWholeOrPartialCycles)
{
  // 2.7 cycles sampled at a step that does not divide the period
  const double w = 2.0 * M_PI * 100.0, dt = 3.1e-5;
  const double amp = 4.9, phase = -2.2, mean = -9.81;
  Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
  double rhs[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k * dt < 0.027; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d phi = lockin_basis(w * t);
    gram += phi * phi.transpose();
    const double a = amp * std::sin(w * t + phase) + mean;
    for (int b = 0; b < 3; ++b) rhs[b] += a * phi(b);
  }
  const LockinResult r = lockin_result(gram.inverse(), rhs);
  EXPECT_NEAR(r.amplitude, amp, 1e-12 * amp);
  EXPECT_NEAR(r.phase, phase, 1e-12);
  EXPECT_NEAR(r.mean, mean, 1e-12 * std::abs(mean));
}

TEST(Lockin, PhaseConvention)
{
  // a = A sin(theta + phi): cos theta alone is phi = pi/2, -sin theta is pi
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const double cosine[3] = {2.0, 0.0, 0.0};
  const double minus_sine[3] = {0.0, -2.0, 0.0};
  EXPECT_DOUBLE_EQ(lockin_result(identity, cosine).phase, M_PI / 2);
  EXPECT_DOUBLE_EQ(lockin_result(identity, cosine).amplitude, 2.0);
  EXPECT_DOUBLE_EQ(std::abs(lockin_result(identity, minus_sine).phase), M_PI);
}
