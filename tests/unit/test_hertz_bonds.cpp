// Unit tests of the packed 2D bond loop (src/hertz_bonds.h, no LAMMPS):
// the SSE2 (two bonds) and AVX2 (four bonds) loops give the forces of a
// plain scalar loop over the same bonds bit for bit.

#include "hertz_bonds.h"

#include <gtest/gtest.h>
#include <random>
#include <vector>

using namespace granwave;

namespace {

// A jiggled triangular patch of 12 x 10 atoms, bonds to the right and up
// (each atom's bonds consecutive, as pair hertz/lattice lists them), some
// touching, some apart, the last atoms playing ghosts. Radii vary with
// per-bond constants; one shared set of constants means equal radii too
// (the packed loops then take the first bond's radius sum for all).
struct Patch {
  std::vector<double> x, v, radius;
  std::vector<BondIndex> bonds;
  std::vector<BondConstants> coeffs;
  int nlocal;

  explicit Patch(bool per_bond_coeffs)
  {
    const int nx = 12, ny = 10;
    const double D = 1e-3;
    std::mt19937_64 rng(49);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        x.push_back(D * (i + 0.5 * (j % 2)) + 2e-6 * unit(rng));
        x.push_back(D * 0.8660254037844386 * j + 2e-6 * unit(rng));
        x.push_back(0.0);
        for (int k = 0; k < 2; ++k) v.push_back(unit(rng));
        v.push_back(0.0);
        const double jiggle = 1e-3 * unit(rng);
        radius.push_back(0.5 * D * (1.0 + (per_bond_coeffs ? jiggle : 0.0)));
      }
    nlocal = nx * (ny - 1);
    auto id = [&](int i, int j) { return j * nx + i; };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int up = i + (j % 2);
        if (i + 1 < nx) bonds.push_back({id(i, j), id(i + 1, j)});
        if (j + 1 < ny && up - 1 >= 0) bonds.push_back({id(i, j), id(up - 1, j + 1)});
        if (j + 1 < ny && up < nx) bonds.push_back({id(i, j), id(up, j + 1)});
      }
    for (std::size_t n = 0; n < (per_bond_coeffs ? bonds.size() : 1); ++n)
      coeffs.push_back({8.2e7 * (1.0 + 0.1 * unit(rng)), 3e-3 * (1.0 + 0.5 * unit(rng)),
                        1.5e-3 * (1.0 + 0.5 * unit(rng))});
  }
};

template <bool DAMP> std::vector<double> scalar_forces(const Patch &p, bool newton_pair)
{
  std::vector<double> f(p.x.size(), 0.0);
  const int stride = p.coeffs.size() > 1 ? 1 : 0;
  for (std::size_t n = 0; n < p.bonds.size(); ++n) {
    const int i = p.bonds[n].i, j = p.bonds[n].j;
    const BondConstants &c = p.coeffs[n * stride];
    const double del[3] = {p.x[3 * i] - p.x[3 * j], p.x[3 * i + 1] - p.x[3 * j + 1], 0.0};
    const double vij[3] = {p.v[3 * i] - p.v[3 * j], p.v[3 * i + 1] - p.v[3 * j + 1], 0.0};
    double fij[3];
    const double rsq = del[0] * del[0] + del[1] * del[1];
    if (hertz_contact<DAMP, 2>(del, rsq, p.radius[i] + p.radius[j], c.g, c.cn, c.cs, vij, fij) ==
        0.0)
      continue;
    for (int k = 0; k < 2; ++k) f[3 * i + k] += fij[k];
    if (newton_pair || j < p.nlocal)
      for (int k = 0; k < 2; ++k) f[3 * j + k] -= fij[k];
  }
  return f;
}

// the packed loop, then the scalar loop for the remainder, as the pair does
template <bool DAMP, class Packed>
std::vector<double> packed_forces(const Patch &p, bool newton_pair, Packed packed)
{
  std::vector<double> f(p.x.size(), 0.0);
  const int stride = p.coeffs.size() > 1 ? 1 : 0;
  const int nbonds = static_cast<int>(p.bonds.size());
  const int done = packed(p.bonds.data(), nbonds, p.coeffs.data(), stride, p.x.data(),
                          p.v.data(), p.radius.data(), f.data(), p.nlocal);
  EXPECT_GT(done, nbonds - 4);
  Patch rest = p;
  rest.bonds.erase(rest.bonds.begin(), rest.bonds.begin() + done);
  if (stride) rest.coeffs.erase(rest.coeffs.begin(), rest.coeffs.begin() + done);
  const auto fr = scalar_forces<DAMP>(rest, newton_pair);
  for (std::size_t k = 0; k < f.size(); ++k) f[k] += fr[k];
  return f;
}

template <bool DAMP> void expect_bitwise(bool per_bond_coeffs, bool newton_pair)
{
  const Patch p(per_bond_coeffs);
  const auto ref = scalar_forces<DAMP>(p, newton_pair);
  int loaded = 0;
  for (double fk : ref) loaded += fk != 0.0;
  EXPECT_GT(loaded, static_cast<int>(ref.size()) / 3);

  const auto sse2 = packed_forces<DAMP>(p, newton_pair, [&](auto... a) {
    return newton_pair ? hertz_bonds_2d<DAMP, true, double2>(a...)
                       : hertz_bonds_2d<DAMP, false, double2>(a...);
  });
  for (std::size_t k = 0; k < ref.size(); ++k) ASSERT_EQ(sse2[k], ref[k]) << "SSE2, value " << k;

#if defined(GRANWAVE_AVX2)
  if (!use_avx2()) GTEST_SKIP() << "no AVX2 on this CPU (or GRANWAVE_NO_AVX2 set)";
  const auto avx2 = packed_forces<DAMP>(
      p, newton_pair, [&](auto... a) { return hertz_bonds_2d_avx2(DAMP, newton_pair, a...); });
  for (std::size_t k = 0; k < ref.size(); ++k) ASSERT_EQ(avx2[k], ref[k]) << "AVX2, value " << k;
#endif
}

}    // namespace

TEST(HertzBonds, PackedLoopsAreBitwiseTheScalarLoop)
{
  expect_bitwise<true>(false, true);
}

TEST(HertzBonds, PerBondConstantsAndNoDamping)
{
  expect_bitwise<true>(true, true);
  expect_bitwise<false>(true, true);
}

TEST(HertzBonds, NewtonOffLeavesGhostsAlone)
{
  expect_bitwise<true>(false, false);
}

// Fewer bonds than lanes (a proc with no or few bonds): nothing is done
// and nothing is read, not even the constants (an empty list has none).
TEST(HertzBonds, FewerBondsThanLanesReadNothing)
{
  double f[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ((hertz_bonds_2d<true, true, double2>(nullptr, 0, nullptr, 0, nullptr, nullptr,
                                                 nullptr, f, 0)),
            0);
  const BondIndex one[1] = {{0, 1}};
  EXPECT_EQ((hertz_bonds_2d<true, true, double2>(one, 1, nullptr, 0, nullptr, nullptr, nullptr,
                                                 f, 2)),
            0);
#if defined(GRANWAVE_AVX2)
  if (!use_avx2()) GTEST_SKIP() << "no AVX2 on this CPU (or GRANWAVE_NO_AVX2 set)";
  const BondIndex three[3] = {{0, 1}, {0, 1}, {0, 1}};
  EXPECT_EQ(hertz_bonds_2d_avx2(true, true, three, 3, nullptr, 0, nullptr, nullptr, nullptr, f, 2),
            0);
#endif
  for (double fk : f) EXPECT_EQ(fk, 0.0);
}
