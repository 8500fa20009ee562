// Unit tests of the Hertz contact kernel (no LAMMPS).

#include "hertz_kernel.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace granwave;

namespace {

double dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// contact of two spheres Ri + Rj = 2 at separation del (in contact)
const double del3[3] = {0.9, -0.8, 0.5};
const double del2[3] = {1.2, -0.9, 0.0};
const double radsum = 2.0;

}    // namespace

TEST(HertzKernel, StiffnessAndEffectiveMass)
{
  EXPECT_DOUBLE_EQ(hertz_stiffness(3.0, 1.0, 1.0), 3.0 * std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(hertz_stiffness(2.0, 1.0, 3.0), 2.0 * std::sqrt(0.75));
  EXPECT_DOUBLE_EQ(effective_mass(2.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(effective_mass(1.0, 3.0), 0.75);
  // a much heavier partner acts like a wall
  EXPECT_NEAR(effective_mass(1.0, 1e12), 1.0, 1e-12);
}

TEST(HertzKernel, BondLawOfTwoBeads)
{
  // R = 1 and 3, m = 1 and 3: Reff = 3/4, m_eff = 3/4
  const BondLaw b = bond_law(2.0, 10.0, 4.0, 1.0, 3.0, 1.0, 3.0);
  EXPECT_DOUBLE_EQ(b.g, 2.0 * std::sqrt(0.75));
  EXPECT_DOUBLE_EQ(b.meff, 0.75);
  EXPECT_DOUBLE_EQ(b.cn, 7.5);
  EXPECT_DOUBLE_EQ(b.cs, 3.0);
}

TEST(HertzKernel, ForceIsMinusEnergyDerivative)
{
  const double g = 7.3;
  for (double d : {1e-4, 1e-2, 0.3}) {
    const double h = 1e-6 * d;
    const double dEdd = (hertz_energy(g, d + h) - hertz_energy(g, d - h)) / (2.0 * h);
    // force pushes apart (along +u) = -dE/dr = +dE/dd
    EXPECT_NEAR(hertz_force(g, d), dEdd, 1e-9 * hertz_force(g, d)) << "d = " << d;
    EXPECT_DOUBLE_EQ(hertz_force(g, d), g * std::pow(d, 1.5));
    EXPECT_DOUBLE_EQ(hertz_energy(g, d), 0.4 * g * std::pow(d, 2.5));
  }
}

TEST(HertzKernel, NoForceWithoutContact)
{
  EXPECT_EQ(hertz_force(1.0, 0.0), 0.0);
  EXPECT_EQ(hertz_force(1.0, -0.1), 0.0);
  EXPECT_EQ(hertz_energy(1.0, -0.1), 0.0);
  const double v[3] = {1.0, 2.0, 3.0};
  for (double r : {radsum, radsum + 1e-9, 3.0}) {
    const double del[3] = {r, 0.0, 0.0};
    double f[3] = {-7.0, -7.0, -7.0};
    EXPECT_EQ(hertz_contact<true>(del, r * r, radsum, 1.0, 1.0, 1.0, v, f), 0.0);
    EXPECT_EQ(f[0], -7.0);    // untouched
  }
}

TEST(HertzKernel, ElasticForceAlongUnitVector)
{
  const double g = 2.5;
  const double rsq = dot(del3, del3);
  const double r = std::sqrt(rsq);
  const double v[3] = {0.3, 0.1, -0.2};
  double f[3];
  const double d = hertz_contact<false>(del3, rsq, radsum, g, 5.0, 5.0, v, f);
  EXPECT_DOUBLE_EQ(d, radsum - r);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[k], hertz_force(g, d) * del3[k] / r, 1e-15);
}

TEST(HertzKernel, NormalDampingOpposesApproach)
{
  const double rsq = dot(del3, del3);
  const double r = std::sqrt(rsq);
  const double u[3] = {del3[0] / r, del3[1] / r, del3[2] / r};
  const double cn = 0.7;
  double f0[3], f[3];
  const double vapproach[3] = {-0.2 * u[0], -0.2 * u[1], -0.2 * u[2]};    // u.vij < 0
  hertz_contact<false>(del3, rsq, radsum, 1.0, 0.0, 0.0, vapproach, f0);
  hertz_contact<true>(del3, rsq, radsum, 1.0, cn, 0.0, vapproach, f);
  // approaching: extra repulsion cn |u.vij|, along u
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[k] - f0[k], cn * 0.2 * u[k], 1e-15);
  const double vseparate[3] = {0.2 * u[0], 0.2 * u[1], 0.2 * u[2]};
  hertz_contact<true>(del3, rsq, radsum, 1.0, cn, 0.0, vseparate, f);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[k] - f0[k], -cn * 0.2 * u[k], 1e-15);
}

TEST(HertzKernel, TangentialDamping3D)
{
  const double rsq = dot(del3, del3);
  const double r = std::sqrt(rsq);
  const double u[3] = {del3[0] / r, del3[1] / r, del3[2] / r};
  const double cs = 0.4;
  const double v[3] = {0.3, 0.1, -0.2};
  double f0[3], f[3];
  hertz_contact<true>(del3, rsq, radsum, 1.0, 0.0, 0.0, v, f0);
  hertz_contact<true>(del3, rsq, radsum, 1.0, 0.0, cs, v, f);
  const double vn = dot(u, v);
  double ft[3];
  for (int k = 0; k < 3; ++k) {
    ft[k] = f[k] - f0[k];
    EXPECT_NEAR(ft[k], -cs * (v[k] - vn * u[k]), 1e-15);
  }
  // the tangential force is perpendicular to u and opposes the sliding velocity
  EXPECT_NEAR(dot(ft, u), 0.0, 1e-15);
  EXPECT_LT(dot(ft, v), 0.0);
}

TEST(HertzKernel, TangentialDamping2DIsAlongInPlanePerpendicular)
{
  const double rsq = dot(del2, del2);
  const double r = std::sqrt(rsq);
  const double u[3] = {del2[0] / r, del2[1] / r, 0.0};
  double t[3];
  perpendicular_2d(u, t);
  EXPECT_NEAR(dot(t, u), 0.0, 1e-15);
  EXPECT_NEAR(dot(t, t), 1.0, 1e-15);

  const double g = 1.3, cn = 0.6, cs = 0.4;
  const double v[3] = {0.25, -0.45, 0.0};
  double f[3];
  const double d = hertz_contact<true>(del2, rsq, radsum, g, cn, cs, v, f);
  // the paper's 2D form: g d^1.5 u - cn (u.v) u - cs (t.v) t
  const double un = dot(u, v), tv = dot(t, v);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(f[k], hertz_force(g, d) * u[k] - cn * un * u[k] - cs * tv * t[k], 1e-15);
  EXPECT_EQ(f[2], 0.0);
}

TEST(HertzKernel, DampingScalesWithEffectiveMass)
{
  // same gammas, doubled m_eff: doubled dissipative force
  const double rsq = dot(del3, del3);
  const double v[3] = {0.3, 0.1, -0.2};
  const double gn = 3.0, gs = 2.0;
  double f1[3], f2[3], fel[3];
  const double m1 = effective_mass(1.0, 1.0), m2 = effective_mass(2.0, 2.0);
  hertz_contact<false>(del3, rsq, radsum, 1.0, 0.0, 0.0, v, fel);
  hertz_contact<true>(del3, rsq, radsum, 1.0, gn * m1, gs * m1, v, f1);
  hertz_contact<true>(del3, rsq, radsum, 1.0, gn * m2, gs * m2, v, f2);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f2[k] - fel[k], 2.0 * (f1[k] - fel[k]), 1e-14);
}

// The packed kernel of the 2D hot loop must give the scalar kernel's
// forces bit for bit, lane by lane: bonds touching or not in every
// combination, overlaps from 1e-12 to 1e-2 of the radius sum, the exact
// contact distance, and a neighbouring lane whose result must not leak.
TEST(HertzKernel, PackedLanesAreBitwiseTheScalarKernel)
{
  std::mt19937_64 rng(2353);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), unit(-1.0, 1.0),
      logd(-12.0, -2.0);
  int touching = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    double del[2][3], v[2][3], radsum[2], g[2], cn[2], cs[2];
    for (int k = 0; k < 2; ++k) {
      // kind 0: touching, 1: apart, 2: exactly at contact (no force)
      const int kind = k == 0 ? trial % 3 : (trial / 3) % 3;
      radsum[k] = 1e-3 * (1.0 + 0.01 * unit(rng));
      g[k] = 1e8 * (1.0 + 0.1 * unit(rng));
      cn[k] = 1e-3 * (1.0 + unit(rng));
      cs[k] = 5e-4 * (1.0 + unit(rng));
      const double r = kind == 0   ? radsum[k] * (1.0 - std::pow(10.0, logd(rng)))
                       : kind == 1 ? radsum[k] * (1.0 + std::pow(10.0, logd(rng)))
                                   : radsum[k];
      const double phi = kind == 2 ? 0.0 : angle(rng);
      del[k][0] = r * std::cos(phi);
      del[k][1] = r * std::sin(phi);
      v[k][0] = unit(rng);
      v[k][1] = unit(rng);
      del[k][2] = v[k][2] = 0.0;
    }
    for (const bool damp : {false, true}) {
      double fs[2][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}, ds[2];
      for (int k = 0; k < 2; ++k) {
        const double rsq = del[k][0] * del[k][0] + del[k][1] * del[k][1];
        ds[k] = damp ? hertz_contact<true, 2>(del[k], rsq, radsum[k], g[k], cn[k], cs[k], v[k],
                                              fs[k])
                     : hertz_contact<false, 2>(del[k], rsq, radsum[k], g[k], cn[k], cs[k], v[k],
                                               fs[k]);
      }
      auto pack = [](const double a[2]) { return double2{a[0], a[1]}; };
      const double2 dx = {del[0][0], del[1][0]}, dy = {del[0][1], del[1][1]};
      const double2 vx = {v[0][0], v[1][0]}, vy = {v[0][1], v[1][1]};
      double2 fx = {-7.0, -7.0}, fy = {-7.0, -7.0};
      const int bits = damp ? hertz_contact_2d_lanes<true>(dx, dy, pack(radsum), pack(g),
                                                           pack(cn), pack(cs), vx, vy, fx, fy)
                            : hertz_contact_2d_lanes<false>(dx, dy, pack(radsum), pack(g),
                                                            pack(cn), pack(cs), vx, vy, fx, fy);
      ASSERT_EQ(bits, (ds[0] > 0.0 ? 1 : 0) | (ds[1] > 0.0 ? 2 : 0)) << "trial " << trial;
      if (bits == 0) {
        EXPECT_EQ(fx[0], -7.0);    // untouched
        continue;
      }
      touching += (bits & 1) + (bits >> 1);
      for (int k = 0; k < 2; ++k) {
        EXPECT_EQ(fx[k], fs[k][0]) << "trial " << trial << " damp " << damp;
        EXPECT_EQ(fy[k], fs[k][1]) << "trial " << trial << " damp " << damp;
      }
    }
  }
  EXPECT_GT(touching, 1500);
}
