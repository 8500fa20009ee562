// Least-squares kernels of the diagnostics: straight-line fit of the front
// and the lock-in fit a cos + b sin + c, against exact data.

#include "lsq_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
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

// u(t) = A sin(wt + phi) + m + c t + q t^2 + B sin(r w t + psi), and its
// derivatives: a displacement that drifts and carries another frequency
struct PlantedDisplacement {
  double w, A = 1.2e-5, phi = 0.7, m = -3e-6, c = 4e-5, q = -2e-4, B = 3e-6, r = 2.37,
            psi = -1.1;
  double u(double t) const
  {
    return A * std::sin(w * t + phi) + m + c * t + q * t * t + B * std::sin(r * w * t + psi);
  }
  double v(double t) const
  {
    return A * w * std::cos(w * t + phi) + c + 2 * q * t +
        B * r * w * std::cos(r * w * t + psi);
  }
  double a(double t) const
  {
    return -A * w * w * std::sin(w * t + phi) + 2 * q -
        B * r * r * w * w * std::sin(r * w * t + psi);
  }
};

// the least-squares fit of a over [t0, t1] by composite Simpson on a
// itself (2e5 intervals), projections and Gram matrix: the independent
// reference
static LockinResult simpson_reference(const PlantedDisplacement &p, double t0, double t1)
{
  const int n = 200000;
  const double dx = (t1 - t0) / n;
  Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
  Eigen::Vector3d proj = Eigen::Vector3d::Zero();
  for (int k = 0; k <= n; ++k) {
    const double t = t0 + k * dx;
    const double wgt = ((k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0)) * dx / 3.0;
    const Eigen::Vector3d phi = lockin_basis(p.w * t);
    gram += wgt * phi * phi.transpose();
    proj += wgt * p.a(t) * phi;
  }
  const Eigen::Vector3d c = gram.ldlt().solve(proj);
  return lockin_coefficients(c(0), c(1), c(2));
}

using Signal = std::function<double(double)>;

// sample u every h from t0 to t0 + m h (the sums up to the sample before
// it), as fix lockin displace does, and derive the acceleration
static LockinResult from_samples(const Signal &u, const Signal &v, double w, double t0, int m,
                                 double h)
{
  double rhs[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < m; ++k) {
    const double t = t0 + k * h;
    const Eigen::Vector3d phi = lockin_basis(w * t);
    for (int b = 0; b < 3; ++b) rhs[b] += u(t) * phi(b);
  }
  const double t1 = t0 + m * h;
  const LockinEnds e = {t0, u(t0), v(t0), t1, u(t1), v(t1)};
  return lockin_second_derivative(w, h, rhs, e);
}

static double complex_error(const LockinResult &x, const LockinResult &ref)
{
  // |A e^{i phi} - A_ref e^{i phi_ref}| over A_ref
  return std::hypot(x.amplitude * std::cos(x.phase) - ref.amplitude * std::cos(ref.phase),
                    x.amplitude * std::sin(x.phase) - ref.amplitude * std::sin(ref.phase)) /
      ref.amplitude;
}

TEST(LockinSecondDerivative, ExactForTheFittedFormWholeCyclesOrNot)
{
  // over whole cycles from three samples per period on; over 2.7 cycles, at
  // a step that does not divide the period, to the fourth-order rule's
  // error, (w h)^4 / 720 relative: 2e-12 at 1000 samples per period
  const double w = 2.0 * M_PI * 100.0, P = 0.01, A = 1.2e-5, phi = 0.7, m = -3e-6;
  auto u = [&](double t) { return A * std::sin(w * t + phi) + m; };
  auto v = [&](double t) { return A * w * std::cos(w * t + phi); };
  for (int per_cycle : {3, 4, 10, 1000})
    for (double t0 : {0.0, 0.013, 2.4})
      for (double span : {5.0, 2.7}) {
        if (span == 2.7 && per_cycle < 1000) continue;
        const double h = span == 5.0 ? P / per_cycle : 3.1e-5 * 100.0 / per_cycle;
        const double m_real = span * P / h;
        const int steps = static_cast<int>(span == 5.0 ? std::lround(m_real) : m_real);
        const LockinResult r = from_samples(u, v, w, t0, steps, h);
        EXPECT_NEAR(r.amplitude, A * w * w, 1e-9 * A * w * w) << per_cycle << " " << t0;
        EXPECT_NEAR(std::remainder(r.phase - (phi + M_PI), 2 * M_PI), 0.0, 1e-9);
        EXPECT_NEAR(r.mean, 0.0, 1e-9 * A * w * w);
      }
}

TEST(LockinSecondDerivative, NothingFromRestOrConstantOffset)
{
  const double w = 2.0 * M_PI * 100.0;
  auto zero = [](double) { return 0.0; };
  auto offset = [](double) { return 7e-6; };
  const Signal z(zero), o(offset);
  const LockinResult r0 = from_samples(z, z, w, 0.3, 40, 0.001);
  EXPECT_EQ(r0.amplitude, 0.0);
  EXPECT_EQ(r0.mean, 0.0);
  const LockinResult r1 = from_samples(o, z, w, 0.3, 40, 0.001);
  EXPECT_LT(r1.amplitude, 1e-12 * 7e-6 * w * w);
  EXPECT_LT(std::abs(r1.mean), 1e-12 * 7e-6 * w * w);
}

TEST(LockinSecondDerivative, DriftAndOtherFrequencyAgainstSimpsonOnTheAcceleration)
{
  // fourth order in h; at the drive's sampling (1000 per cycle: every 10
  // steps of 1 us at 100 Hz) within 1e-9 of the amplitude; whole cycles
  // and 2.7 of them
  PlantedDisplacement p;
  p.w = 2.0 * M_PI * 100.0;
  const Signal u = [&](double t) { return p.u(t); };
  const Signal v = [&](double t) { return p.v(t); };
  for (double t0 : {0.0, 1.28})
    for (double span : {0.03, 0.027}) {
      const LockinResult ref = simpson_reference(p, t0, t0 + span);
      double previous = 0.0;
      for (int m : {60, 120, 240}) {
        const LockinResult r = from_samples(u, v, p.w, t0, m, span / m);
        const double err = complex_error(r, ref);
        if (previous > 0.0) {
          EXPECT_LT(err, previous / 10.0) << m;    // 1/16 for fourth order
          EXPECT_GT(err, previous / 25.0) << m;
        }
        previous = err;
      }
      const LockinResult fine = from_samples(u, v, p.w, t0, 3000, span / 3000);
      EXPECT_LT(complex_error(fine, ref), 1e-9);
      EXPECT_NEAR(fine.mean, ref.mean, 1e-9 * ref.amplitude);
    }
}
