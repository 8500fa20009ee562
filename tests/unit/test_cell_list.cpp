// Unit tests of the cell list (no LAMMPS): every close pair, once per
// visiting point, against the all-pairs loop.

#include "cell_list.h"

#include <gtest/gtest.h>
#include <random>
#include <set>
#include <tuple>
#include <vector>

using granwave::for_each_close_pair;

namespace {

struct Points {
  std::vector<double> xyz;
  std::vector<const double *> rows;
  explicit Points(std::vector<double> c) : xyz(std::move(c))
  {
    for (size_t i = 0; i < xyz.size(); i += 3) rows.push_back(&xyz[i]);
  }
  int size() const { return static_cast<int>(rows.size()); }
};

using Pairs = std::set<std::tuple<int, int, double>>;

Pairs binned(const Points &p, int nlocal, double cut)
{
  Pairs got;
  for_each_close_pair(p.rows.data(), nlocal, p.size(), cut, [&](int i, int j, double rsq) {
    EXPECT_TRUE(got.insert({i, j, rsq}).second) << "pair " << i << " " << j << " visited twice";
  });
  return got;
}

Pairs all_pairs(const Points &p, int nlocal, double cut)
{
  Pairs want;
  for (int i = 0; i < nlocal; ++i)
    for (int j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      const double dx = p.rows[i][0] - p.rows[j][0];
      const double dy = p.rows[i][1] - p.rows[j][1];
      const double dz = p.rows[i][2] - p.rows[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (rsq < cut * cut) want.insert({i, j, rsq});
    }
  return want;
}

Points random_points(int n, double lx, double ly, double lz, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> c;
  for (int i = 0; i < n; ++i) {
    c.push_back(lx * u(gen));
    c.push_back(ly * u(gen));
    c.push_back(lz * u(gen));
  }
  return Points(c);
}

}    // namespace

TEST(CellList, ThreeDimensionsAgainstAllPairs)
{
  const Points p = random_points(600, 7.0, 5.0, 3.0, 4711);
  for (double cut : {0.3, 1.0, 2.5, 20.0}) {
    const Pairs want = all_pairs(p, p.size(), cut);
    EXPECT_EQ(binned(p, p.size(), cut), want) << "cut " << cut;
    if (cut == 1.0) EXPECT_GT(want.size(), 1000u);
  }
}

TEST(CellList, FlatZAndGhostsVisitOnlyFromOwnedPoints)
{
  // 2D: all z equal, one bin in z; the last 100 points are ghosts, which
  // are partners but never visit
  Points p = random_points(500, 9.0, 4.0, 0.0, 17);
  const int nlocal = 400;
  const Pairs got = binned(p, nlocal, 0.7);
  EXPECT_EQ(got, all_pairs(p, nlocal, 0.7));
  bool ghost_partner = false;
  for (const auto &[i, j, rsq] : got) {
    EXPECT_LT(i, nlocal);
    ghost_partner |= j >= nlocal;
  }
  EXPECT_TRUE(ghost_partner);
}

TEST(CellList, ExactlyAtTheCutoffIsOutAndCoincidentPointsAreIn)
{
  // a hexagonal row at spacing 1: neighbours at exactly the cutoff are not
  // visited, a point on top of another is (rsq = 0), a lone point has none
  const Points p({0, 0, 0, 1, 0, 0, 2, 0, 0, 2, 0, 0, 40, 0, 0});
  const Pairs got = binned(p, p.size(), 1.0);
  EXPECT_EQ(got, (Pairs{{2, 3, 0.0}, {3, 2, 0.0}}));
  EXPECT_EQ(binned(p, p.size(), 1.0 + 1e-12).size(), 8u);
}

TEST(CellList, NothingToVisit)
{
  const Points p({0, 0, 0, 0.5, 0, 0});
  EXPECT_TRUE(binned(p, 0, 1.0).empty());
  EXPECT_TRUE(binned(p, p.size(), 0.0).empty());
}
