// Unit tests of the lattice's normal modes (lattice_modes.h, no LAMMPS):
// a chain's analytic spectrum, and a triangular lattice's modes nearest
// every kind of target (zero, inside the spectrum, exactly at an
// eigenvalue, between its two closest ones, beyond either end, absurd)
// against a dense eigen-solve of the same matrices; degenerate modes.

#include "lattice_modes.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using namespace granwave;

namespace {

const double R = 5e-4, Y = 8.2e7, RHO = 2500.0;
const double MASS = RHO * M_PI / 6.0 * 8.0 * R * R * R;

BondLaw law()
{
  return bond_law(Y, 0.0, 0.0, R, R, MASS, MASS);
}

// the free block of M^{-1/2} K M^{-1/2}, dense
Eigen::MatrixXd dense_free(const LatticeMatrices &m, const std::vector<double> &mass,
                           const std::vector<Dof> &dof, std::vector<int> &free)
{
  free.clear();
  for (int k = 0; k < static_cast<int>(dof.size()); ++k)
    if (dof[k] == Dof::FREE) free.push_back(k);
  const Eigen::MatrixXd K = Eigen::MatrixXd(m.K);
  Eigen::MatrixXd A(free.size(), free.size());
  for (size_t p = 0; p < free.size(); ++p)
    for (size_t q = 0; q < free.size(); ++q)
      A(p, q) = K(free[p], free[q]) / std::sqrt(mass[free[p] / 2] * mass[free[q] / 2]);
  return A;
}

// nx x ny beads on the triangular lattice (odd rows offset by half a
// spacing), positions perturbed so that no two overlaps are equal, masses
// of three sizes, the bottom row held
struct Triangular {
  LatticeMatrices m;
  std::vector<double> mass;
  std::vector<Dof> dof;
  Eigen::VectorXd all;    // the dense spectrum, ascending
  double scale;
  Eigen::MatrixXd A;
  std::vector<int> free;
  Triangular(int nx, int ny)
  {
    std::vector<double> x, y;
    for (int row = 0; row < ny; ++row)
      for (int c = 0; c < nx; ++c) {
        x.push_back((c + 0.5 * (row % 2)) * (2 * R - 2e-7) + 1e-8 * std::sin(7.0 * c + row));
        y.push_back(row * std::sqrt(3.0) / 2 * (2 * R - 2e-7) + 1e-8 * std::cos(3.0 * c * row));
      }
    const int n = nx * ny;
    std::vector<LatticeBond> bonds;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) {
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        if (dx * dx + dy * dy < 1.05 * 4 * R * R) bonds.push_back({i, j, {dx, dy}, 2 * R, law()});
      }
    m = assemble(n, bonds);
    for (int i = 0; i < n; ++i) mass.push_back(MASS * (1.0 + 0.1 * (i % 3)));
    dof.assign(2 * n, Dof::FREE);
    for (int c = 0; c < nx; ++c) dof[2 * c] = dof[2 * c + 1] = Dof::HELD;
    A = dense_free(m, mass, dof, free);
    all = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues();
    scale = std::max(std::fabs(all[0]), std::fabs(all[all.size() - 1]));
  }
};

// the n eigenvalues of `all` nearest target (beyond the spectrum: the n at
// that end), ascending
std::vector<double> nearest(const Eigen::VectorXd &all, double target, int n)
{
  std::vector<double> v(all.data(), all.data() + all.size());
  if (target > v.back()) return {v.end() - n, v.end()};
  if (target < v.front()) return {v.begin(), v.begin() + n};
  std::stable_sort(v.begin(), v.end(), [&](double a, double c) {
    return std::fabs(a - target) < std::fabs(c - target);
  });
  v.resize(n);
  std::sort(v.begin(), v.end());
  return v;
}

// the modes are the dense solve's nearest target, their shapes are its
// eigenvectors (residual) and M-orthonormal, and zero where not free
void expect_dense_nearest(const Triangular &t, double target, int n, const char *what)
{
  LatticeModes modes;
  ASSERT_EQ(lattice_modes(t.m, t.mass, t.dof, n, target, modes), ModesStatus::OK) << what;
  const std::vector<double> want = nearest(t.all, target, n);
  ASSERT_EQ(modes.w2.size(), n);
  for (int j = 0; j < n; ++j) EXPECT_NEAR(modes.w2[j], want[j], 1e-9 * t.scale) << what << " " << j;
  Eigen::MatrixXd psi(t.free.size(), n);
  for (size_t f = 0; f < t.free.size(); ++f)
    psi.row(f) = modes.shape.row(t.free[f]) * std::sqrt(t.mass[t.free[f] / 2]);
  double held_part = 0.0;
  for (size_t k = 0; k < t.dof.size(); ++k)
    if (t.dof[k] != Dof::FREE) held_part += modes.shape.row(k).squaredNorm();
  for (int j = 0; j < n; ++j)
    EXPECT_LT((t.A * psi.col(j) - modes.w2[j] * psi.col(j)).norm(), 1e-8 * t.scale) << what;
  EXPECT_LT((psi.transpose() * psi - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-8)
      << what;
  EXPECT_EQ(held_part, 0.0) << what;
  EXPECT_GE(modes.checked, n) << what;
  EXPECT_LE(modes.window[0], want.front()) << what;
  EXPECT_GE(modes.window[1], want.back()) << what;
}

}    // namespace

TEST(LatticeModes, ChainModesAreTheAnalyticOnes)
{
  // fixed-fixed chain of L - 1 free beads (x only): w_k = 2 sqrt(k/m)
  // sin(k pi / (2 L)); the lowest four, and four near the band's middle
  const int N = 40, L = N - 1;
  const double d0 = 3e-7, r = 2 * R - d0;
  const double k = hertz_tangent_stiffness(law().g, d0);
  std::vector<LatticeBond> bonds;
  for (int i = 0; i + 1 < N; ++i) bonds.push_back({i + 1, i, {r, 0.0}, 2 * R, law()});
  const LatticeMatrices m = assemble(N, bonds);
  std::vector<double> mass(N, MASS);
  std::vector<Dof> dof(2 * N, Dof::FREE);
  for (int i = 0; i < N; ++i) dof[2 * i + 1] = Dof::HELD;
  dof[0] = dof[2 * (N - 1)] = Dof::HELD;
  auto w_of = [&](int mode) { return 2 * std::sqrt(k / MASS) * std::sin(mode * M_PI / (2 * L)); };
  // below the lowest (modes 1-4), and between modes 20 and 21 (19-22)
  const double mid = 0.5 * (w_of(20) * w_of(20) + w_of(21) * w_of(21));
  for (const auto &[target, first] : {std::pair<double, int>{0.0, 1}, {mid, 19}}) {
    LatticeModes modes;
    ASSERT_EQ(lattice_modes(m, mass, dof, 4, target, modes), ModesStatus::OK);
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(std::sqrt(modes.w2[j]), w_of(first + j), 1e-9 * w_of(first + j)) << j;
      // phi^T M phi = 1; a sine over the L - 1 free beads has participation
      // (L / 2)^2 / ((L - 1) 3 L / 8)
      EXPECT_NEAR(modes.shape.col(j).squaredNorm() * MASS, 1.0, 1e-9);
      EXPECT_NEAR(participation_ratio(modes.shape.col(j), dof), 2.0 * L / (3.0 * (L - 1)), 1e-9);
    }
  }
}

TEST(LatticeModes, EveryTargetGivesTheDenseSolvesNearest)
{
  const Triangular t(8, 6);
  const Eigen::VectorXd &all = t.all;
  const int last = static_cast<int>(all.size()) - 1;
  // the two closest eigenvalues
  int close = 0;
  for (int j = 1; j < last; ++j)
    if (all[j + 1] - all[j] < all[close + 1] - all[close]) close = j;
  const double inf = std::numeric_limits<double>::infinity();
  const std::pair<double, const char *> targets[] = {
      {0.0, "zero"},
      {all[20] * 0.999 + all[21] * 0.001, "inside"},
      {all[0], "at the lowest eigenvalue"},
      {all[17], "at eigenvalue 17"},
      {all[last / 2], "at the middle eigenvalue"},
      {all[last], "at the highest eigenvalue"},
      {0.6 * all[close] + 0.4 * all[close + 1], "between the two closest"},
      {all[last] * 1.001, "just above the top"},
      {all[last] * 4.0, "far above the top"},
      {1e20, "1e20"},
      {1e300, "1e300"},
      {inf, "inf"},
      {-1e30, "far below the bottom"},
  };
  for (const auto &[target, what] : targets)
    for (const int n : {1, 2, 8}) expect_dense_nearest(t, target, n, what);
  // every free component but one
  expect_dense_nearest(t, 0.0, last, "N = nfree - 1");
  LatticeModes modes;
  EXPECT_EQ(lattice_modes(t.m, t.mass, t.dof, last + 1, 0.0, modes), ModesStatus::TOO_FEW_FREE);
  EXPECT_EQ(lattice_modes(t.m, t.mass, t.dof, 4, std::nan(""), modes),
            ModesStatus::NOT_CONVERGED);
  // beyond the top the target is clamped to the spectrum's bound
  lattice_modes(t.m, t.mass, t.dof, 4, 1e20, modes);
  EXPECT_EQ(modes.target_w2, modes.highest_w2);
  EXPECT_GE(modes.highest_w2, all[last]);
  EXPECT_LE(modes.lowest_w2, all[0]);
}

TEST(LatticeModes, DegenerateModesAreAllFound)
{
  // two identical chains side by side without bonds between them (every
  // mode twice) and two beads free of bonds (four zero modes, x and y):
  // Lanczos alone finds one copy of each
  const int N = 12;
  const double d0 = 3e-7, r = 2 * R - d0;
  std::vector<LatticeBond> bonds;
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i + 1 < N; ++i) bonds.push_back({c * N + i + 1, c * N + i, {r, 0.0}, 2 * R, law()});
  const int n = 2 * N + 2;
  const LatticeMatrices m = assemble(n, bonds);
  std::vector<double> mass(n, MASS);
  std::vector<Dof> dof(2 * n, Dof::FREE);
  for (int c = 0; c < 2; ++c) {
    for (int i = 0; i < N; ++i) dof[2 * (c * N + i) + 1] = Dof::HELD;
    dof[2 * c * N] = dof[2 * (c * N + N - 1)] = Dof::HELD;
  }
  std::vector<int> free;
  const Eigen::VectorXd all =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense_free(m, mass, dof, free)).eigenvalues();
  const double scale = all[all.size() - 1];
  // 6 nearest 0: four zero modes and both copies of the lowest chain mode
  LatticeModes modes;
  ASSERT_EQ(lattice_modes(m, mass, dof, 6, 0.0, modes), ModesStatus::OK);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(modes.w2[j], all[j], 1e-9 * scale) << j;
  EXPECT_NEAR(modes.w2[3], 0.0, 1e-9 * scale);
  EXPECT_GT(modes.w2[4], 1e-3 * scale);
  EXPECT_FALSE(modes.degenerate);
  // 5: the fifth ties with the sixth, said so
  ASSERT_EQ(lattice_modes(m, mass, dof, 5, 0.0, modes), ModesStatus::OK);
  EXPECT_TRUE(modes.degenerate);
  EXPECT_EQ(modes.checked, 6);
  // at a doubled eigenvalue inside the band: both copies
  ASSERT_EQ(lattice_modes(m, mass, dof, 2, all[12], modes), ModesStatus::OK);
  EXPECT_NEAR(modes.w2[0], all[12], 1e-9 * scale);
  EXPECT_NEAR(modes.w2[1], all[12], 1e-9 * scale);
}

TEST(LatticeModes, NoBondNoModes)
{
  // beads free of bonds only: A = 0, every mode a zero mode
  const LatticeMatrices m = assemble(3, {});
  const std::vector<double> mass(3, MASS);
  const std::vector<Dof> dof(6, Dof::FREE);
  LatticeModes modes;
  EXPECT_EQ(lattice_modes(m, mass, dof, 2, 0.0, modes), ModesStatus::NO_STIFFNESS);
}
