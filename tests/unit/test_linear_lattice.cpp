// Unit tests of the linear lattice (no LAMMPS): a bond's stiffness and
// damping blocks are the derivatives of the Hertz kernel's force, and the
// harmonic response of a chain equals the analytic discrete chain.

#include "linear_lattice.h"


#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace granwave;

namespace {

const double R = 5e-4, Y = 8.2e7, RHO = 2500.0;
const double MASS = RHO * M_PI / 6.0 * 8.0 * R * R * R;

BondLaw law(double gn, double gs)
{
  return bond_law(Y, gn, gs, R, R, MASS, MASS);
}

// force on i of the kernel (hertz_kernel.h) at separation del, velocity vij
void kernel_force(const double del[2], const double vij[2], const BondLaw &b, double f[2])
{
  const double d3[3] = {del[0], del[1], 0.0}, v3[3] = {vij[0], vij[1], 0.0};
  double f3[3] = {0.0, 0.0, 0.0};
  hertz_contact<true, 2>(d3, del[0] * del[0] + del[1] * del[1], 2 * R, b.g, b.cn, b.cs, v3, f3);
  f[0] = f3[0];
  f[1] = f3[1];
}

// N beads on a line, each bond compressed by d0; bead 0 driven in x with
// amplitude A, bead N-1 held, y held
struct DrivenChain {
  static constexpr int N = 12;
  static constexpr double A = 1e-8;
  double k;
  LatticeMatrices m;
  std::vector<double> mass, prescribed;
  std::vector<Dof> dof;
  DrivenChain() : mass(N, MASS), prescribed(2 * N, 0.0), dof(2 * N, Dof::FREE)
  {
    const double d0 = 3e-7, r = 2 * R - d0;
    const BondLaw b = law(0.0, 0.0);
    k = hertz_tangent_stiffness(b.g, d0);
    std::vector<LatticeBond> bonds;
    for (int i = 0; i + 1 < N; ++i) bonds.push_back({i + 1, i, {r, 0.0}, 2 * R, b});
    m = assemble(N, bonds);
    for (int i = 0; i < N; ++i) dof[2 * i + 1] = Dof::HELD;
    dof[0] = Dof::PRESCRIBED;
    prescribed[0] = A;
    dof[2 * (N - 1)] = Dof::HELD;
  }
  // the analytic x amplitude of bead i at w: A sin((L - i) q) / sin(L q),
  // L = N - 1, cos q = 1 - w^2 m / (2 k)
  double analytic(int i, double w) const
  {
    const double q = std::acos(1.0 - w * w * MASS / (2.0 * k));
    return A * std::sin((N - 1 - i) * q) / std::sin((N - 1) * q);
  }
  bool response(double w, Eigen::VectorXcd &U) const
  {
    return drive_response(m, mass, dof, prescribed, w, U);
  }
};

}    // namespace

TEST(LinearLattice, BlocksAreTheDerivativesOfTheKernelForce)
{
  const BondLaw b = law(1e4, 5e3);
  for (const double angle : {0.0, 0.7, M_PI / 3, 2.0}) {
    const double r = 2 * R - 2e-7;    // overlap 0.2 um
    const LatticeBond bond{0, 1, {r * std::cos(angle), r * std::sin(angle)}, 2 * R, b};
    double K[4], C[4];
    ASSERT_TRUE(bond_blocks(bond, K, C));
    const double zero[2] = {0.0, 0.0};
    for (int c = 0; c < 2; ++c) {
      // dF_i / d(del_c) = -K[., c]; dF_i / d(vij_c) = -C[., c]
      const double h = 1e-12;
      double dp[2] = {bond.del[0], bond.del[1]}, dm[2] = {bond.del[0], bond.del[1]};
      dp[c] += h;
      dm[c] -= h;
      double fp[2], fm[2];
      kernel_force(dp, zero, b, fp);
      kernel_force(dm, zero, b, fm);
      double vp[2] = {0.0, 0.0};
      vp[c] = 1e-3;
      double fv[2];
      kernel_force(bond.del, vp, b, fv);
      double f0[2];
      kernel_force(bond.del, zero, b, f0);
      for (int a = 0; a < 2; ++a) {
        const double dfdx = (fp[a] - fm[a]) / (2 * h);
        EXPECT_NEAR(dfdx, -K[2 * a + c], 1e-6 * std::fabs(K[0] + K[3])) << angle << " " << a << c;
        EXPECT_NEAR((fv[a] - f0[a]) / 1e-3, -C[2 * a + c], 1e-9 * (b.cn + b.cs)) << a << c;
      }
    }
    // the static force's geometric stiffness: negative across the bond
    const double n[2] = {std::cos(angle), std::sin(angle)};
    const double across = K[0] * n[1] * n[1] - (K[1] + K[2]) * n[0] * n[1] + K[3] * n[0] * n[0];
    EXPECT_NEAR(across, -hertz_force(b.g, 2e-7) / r, 1e-12 * hertz_force(b.g, 2e-7) / r);
  }
  const LatticeBond open{0, 1, {2 * R + 1e-9, 0.0}, 2 * R, b};
  double K[4], C[4];
  EXPECT_FALSE(bond_blocks(open, K, C));
}

TEST(LinearLattice, UndampedChainIsTheAnalyticDiscreteChain)
{
  // N beads on a line, each bond compressed by d0; bead 0 driven in x with
  // amplitude A, bead N-1 held, y held: u_n = A sin((L - n) q) / sin(L q),
  // L = N - 1, cos q = 1 - w^2 m / (2 k), across the band (0.05 to 0.93
  // of its edge 2 sqrt(k / m))
  const DrivenChain c;
  const int N = DrivenChain::N;
  const double w_edge = 2.0 * std::sqrt(c.k / MASS);
  for (const double frac : {0.05, 0.4, 0.93}) {
    const double w = frac * w_edge;
    Eigen::VectorXcd U;
    ASSERT_TRUE(c.response(w, U));
    for (int i = 0; i < N; ++i) {
      EXPECT_NEAR(U[2 * i].real(), c.analytic(i, w), 1e-9 * DrivenChain::A)
          << "w/w_edge " << frac << " bead " << i;
      EXPECT_EQ(U[2 * i].imag(), 0.0);
      EXPECT_EQ(U[2 * i + 1], std::complex<double>(0.0));
    }
  }
}

TEST(LinearLattice, UndampedChainAtItsResonanceIsSingular)
{
  // the chain above at its lowest resonance, sin(L q) = 0, q = pi / L: no
  // response (false), where 1e-6 off it the response is the analytic one
  const DrivenChain c;
  const int N = DrivenChain::N;
  const double w_res = 2.0 * std::sqrt(c.k / MASS) * std::sin(M_PI / (2.0 * (N - 1)));
  Eigen::VectorXcd U;
  EXPECT_FALSE(c.response(w_res, U));
  EXPECT_FALSE(c.response(w_res * (1 + 1e-13), U));
  const double w = w_res * (1 + 1e-6);
  ASSERT_TRUE(c.response(w, U));
  for (int i = 0; i < N; ++i) {
    const double want = c.analytic(i, w);
    EXPECT_NEAR(U[2 * i].real(), want, 1e-6 * std::abs(want) + 1e-9 * DrivenChain::A)
        << "bead " << i;
  }
}

TEST(LinearLattice, DampedBeadBetweenTwoWalls)
{
  // one free bead between a driven and a held bead: (2k - w^2 m + 2 i w c) U
  // = (k + i w c) A along the line; the lock-in convention gives the driven
  // bead phase pi
  const double d0 = 3e-7, r = 2 * R - d0, A = 1e-8, gn = 2e4;
  const BondLaw b = law(gn, 0.0);
  const std::vector<LatticeBond> bonds = {{1, 0, {r, 0.0}, 2 * R, b}, {2, 1, {r, 0.0}, 2 * R, b}};
  const LatticeMatrices m = assemble(3, bonds);
  std::vector<double> mass(3, MASS), prescribed(6, 0.0);
  std::vector<Dof> dof = {Dof::PRESCRIBED, Dof::HELD, Dof::FREE, Dof::HELD, Dof::HELD, Dof::HELD};
  prescribed[0] = A;
  const double k = hertz_tangent_stiffness(b.g, d0), c = b.cn, w = 0.8 * std::sqrt(k / MASS);
  Eigen::VectorXcd U;
  ASSERT_TRUE(drive_response(m, mass, dof, prescribed, w, U));
  using cplx = std::complex<double>;
  const cplx want = (k + cplx(0.0, w * c)) * A / (2 * k - w * w * MASS + cplx(0.0, 2 * w * c));
  EXPECT_NEAR(std::abs(U[2] - want), 0.0, 1e-12 * std::abs(want));
  double amp, phase;
  acceleration_amplitude_phase(U[0], w, amp, phase);
  EXPECT_DOUBLE_EQ(amp, w * w * A);
  EXPECT_DOUBLE_EQ(phase, M_PI);
  acceleration_amplitude_phase(U[2], w, amp, phase);
  EXPECT_NEAR(amp, w * w * std::abs(want), 1e-12 * amp);
  EXPECT_NEAR(phase, std::arg(-want), 1e-12);
}
