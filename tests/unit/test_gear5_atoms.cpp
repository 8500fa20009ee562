// Unit tests of fix gear5's atom step (no LAMMPS): the 3d scalar path, the
// 2d SSE2 path (x and y in one vector) and the 2d AVX2 path (two atoms per
// vector) give the bits of the Gear kernel applied one component at a time,
// with atoms outside the group, held components, atoms to initialise, a
// partial gravity group, per-atom and per-type masses, and higher
// derivatives small enough to be flushed.

#include "gear5_atoms.h"

#include <cstring>
#include <gtest/gtest.h>
#include <random>
#include <vector>

using namespace granwave;

namespace {

constexpr int GROUP = 1, HELD_X = 2, HELD_Y = 4, GRAVITY = 8;

// a LAMMPS-layout system of n atoms in DIM dimensions
struct System {
  int dim, n;
  std::vector<double> x, v, f, state, rmass, mass;
  std::vector<int> initialised, mask, type;
  bool per_atom_mass;

  System(int dim_, int n_, bool per_atom, unsigned seed) :
      dim(dim_), n(n_), x(3 * n), v(3 * n), f(3 * n), state(4 * dim * n), rmass(n), mass{0.0, 2e-3, 5e-4},
      initialised(n), mask(n), type(n), per_atom_mass(per_atom)
  {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) {
        x[3 * i + d] = 1e-3 * u(gen);
        v[3 * i + d] = 1e-2 * u(gen);
      }
      for (int k = 0; k < 4 * dim; ++k) {
        // x''' .. x^(5) of some atoms tiny enough for the flush
        const double scale = (i % 7 == 3 && k >= dim) ? 1e-240 : 10.0;
        state[4 * dim * i + k] = scale * u(gen);
      }
      rmass[i] = 1e-3 * (1.5 + u(gen));
      type[i] = 1 + i % 2;
      initialised[i] = i % 5 != 0;
      mask[i] = (i % 6 != 5 ? GROUP : 0) | (i % 4 == 1 ? HELD_X : 0) | (i % 9 == 2 ? HELD_Y : 0) |
          (i % 3 != 0 ? GRAVITY : 0);
    }
    new_forces(seed + 1);
  }

  void new_forces(unsigned seed)
  {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (double &fi : f) fi = 1e-2 * u(gen);
  }

  Gear5Sweep sweep(bool gravity)
  {
    Gear5Sweep s;
    s.x = x.data();
    s.v = v.data();
    s.f = f.data();
    s.state = state.data();
    s.initialised = initialised.data();
    s.nrow = 4 * dim;
    s.gbit = GROUP;
    s.mask = mask.data();
    s.type = type.data();
    s.held[0] = HELD_X;
    s.held[1] = HELD_Y;
    s.held[2] = 0;
    s.c = gear5_coeffs(1e-6, GEAR5_C0_3_20);
    s.ftm2v = 1.0;
    s.rmass = per_atom_mass ? rmass.data() : nullptr;
    s.mass = mass.data();
    s.g[0] = 0.3;
    s.g[1] = -9.81;
    s.g[2] = 0.1;
    s.gravbit = gravity ? GRAVITY : 0;
    return s;
  }

  bool same_bits(const System &o) const
  {
    auto same = [](const auto &a, const auto &b) {
      return std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
    };
    return same(x, o.x) && same(v, o.v) && same(state, o.state) && same(initialised, o.initialised);
  }
};

// the corrector, the kernel one component at a time: a_new = f/m, f
// plus the weight m g (0 outside the gravity group) with gravity
void reference_correct(const Gear5Sweep &s, int dim, int n, bool weighed)
{
  for (int i = 0; i < n; ++i) {
    if (!(s.mask[i] & s.gbit)) continue;
    const double m = s.rmass ? s.rmass[i] : s.mass[s.type[i]];
    double *row = s.state + s.nrow * i;
    for (int d = 0; d < dim; ++d) {
      const double on = (s.mask[i] & s.held[d]) ? 0.0 : 1.0;
      const double weight = (s.mask[i] & s.gravbit) ? m * s.g[d] : 0.0;
      const double fd = weighed ? s.f[3 * i + d] + weight : s.f[3 * i + d];
      const double a_new = (s.ftm2v * (1.0 / m)) * fd;
      if (dim == 2)
        gear5_correct<2>(s.c, a_new, s.x[3 * i + d], s.v[3 * i + d], row[d], &row[dim + d], on);
      else
        gear5_correct<3>(s.c, a_new, s.x[3 * i + d], s.v[3 * i + d], row[d], &row[dim + d], on);
    }
  }
}

// the predictor, the kernel one component at a time (the row's stride is
// the kernel's S); atoms seen for the first time start from a = f/m
void reference_predict(const Gear5Sweep &s, int dim, int n)
{
  for (int i = 0; i < n; ++i) {
    if (!(s.mask[i] & s.gbit)) continue;
    const double m = s.rmass ? s.rmass[i] : s.mass[s.type[i]];
    double *row = s.state + s.nrow * i;
    if (!s.initialised[i]) {
      for (int d = 0; d < dim; ++d) {
        const double fd = (s.mask[i] & s.gravbit) ? s.f[3 * i + d] + m * s.g[d] : s.f[3 * i + d];
        row[d] = (s.mask[i] & s.held[d]) ? 0.0 : (s.ftm2v * (1.0 / m)) * fd;
      }
      for (int k = dim; k < s.nrow; ++k) row[k] = 0.0;
      s.initialised[i] = 1;
    }
    for (int d = 0; d < dim; ++d) {
      const double on = (s.mask[i] & s.held[d]) ? 0.0 : 1.0;
      if (dim == 2)
        gear5_predict<2>(s.c, s.x[3 * i + d], s.v[3 * i + d], row[d], &row[dim + d], on);
      else
        gear5_predict<3>(s.c, s.x[3 * i + d], s.v[3 * i + d], row[d], &row[dim + d], on);
    }
  }
}

void step_reference(System &sys, Gear5Stage stage, bool gravity)
{
  const Gear5Sweep s = sys.sweep(gravity);
  if (stage == Gear5Stage::PREDICT)
    reference_predict(s, sys.dim, sys.n);
  else
    reference_correct(s, sys.dim, sys.n, stage == Gear5Stage::CORRECT_GRAVITY);
}

template <int DIM> void step_packed(System &sys, Gear5Stage stage, bool gravity, bool pairs)
{
  const Gear5Sweep s = sys.sweep(gravity);
  int first = 0;
#if defined(GRANWAVE_AVX2)
  if (pairs) first = gear5_atom_pairs_2d_avx2(stage, s, sys.n);
#else
  (void) pairs;
#endif
  switch (stage) {
    case Gear5Stage::PREDICT:
      gear5_atoms<DIM, Gear5Stage::PREDICT>(s, first, sys.n);
      break;
    case Gear5Stage::CORRECT:
      gear5_atoms<DIM, Gear5Stage::CORRECT>(s, first, sys.n);
      break;
    case Gear5Stage::CORRECT_GRAVITY:
      gear5_atoms<DIM, Gear5Stage::CORRECT_GRAVITY>(s, first, sys.n);
      break;
  }
}

// several steps of predictor and corrector with new forces in between;
// every path must keep the reference's bits after each stage
template <int DIM> void compare_paths(bool per_atom_mass, bool gravity, bool pairs)
{
  System ref(DIM, 37, per_atom_mass, 4711), got = ref;
  const System start = ref;
  const Gear5Stage correct = gravity ? Gear5Stage::CORRECT_GRAVITY : Gear5Stage::CORRECT;
  for (int step = 0; step < 4; ++step) {
    for (const Gear5Stage stage : {Gear5Stage::PREDICT, correct}) {
      step_reference(ref, stage, gravity);
      step_packed<DIM>(got, stage, gravity, pairs);
      ASSERT_TRUE(got.same_bits(ref)) << "step " << step << " stage " << static_cast<int>(stage);
    }
    ref.new_forces(100 + step);
    got.new_forces(100 + step);
  }
  // the check is not empty: free components moved, held ones kept their
  // bits, atoms outside the group were not touched, a flush happened
  int moved = 0, flushed = 0;
  for (int i = 0; i < ref.n; ++i)
    for (int d = 0; d < DIM; ++d) {
      const bool held = (start.mask[i] & (d == 0 ? HELD_X : HELD_Y)) || !(start.mask[i] & GROUP);
      if (DIM == 3 && d == 2) continue;
      if (held)
        EXPECT_EQ(ref.x[3 * i + d], start.x[3 * i + d]);
      else
        moved += ref.x[3 * i + d] != start.x[3 * i + d];
      for (int k = 1; k < 4; ++k) flushed += ref.state[4 * DIM * i + k * DIM + d] == 0.0;
    }
  EXPECT_GT(moved, 20);
  EXPECT_GT(flushed, 0);
}

}    // namespace

TEST(Gear5Atoms, ScalarThreeDimensionsIsTheKernel)
{
  for (const bool per_atom : {true, false})
    for (const bool gravity : {true, false}) compare_paths<3>(per_atom, gravity, false);
}

TEST(Gear5Atoms, Sse2IsTheKernel)
{
  for (const bool per_atom : {true, false})
    for (const bool gravity : {true, false}) compare_paths<2>(per_atom, gravity, false);
}

TEST(Gear5Atoms, Avx2PairsAreTheKernel)
{
#if defined(GRANWAVE_AVX2)
  if (!use_avx2()) GTEST_SKIP() << "no AVX2 on this CPU (or GRANWAVE_NO_AVX2 set)";
  for (const bool per_atom : {true, false})
    for (const bool gravity : {true, false}) compare_paths<2>(per_atom, gravity, true);
#else
  GTEST_SKIP() << "built without the AVX2 unit";
#endif
}
