/* ----------------------------------------------------------------------
   granwave tests: fix gear5 inside LAMMPS. One atom on stock fix
   spring/self + fix viscous against the analytic damped oscillator,
   constrained components, 2d, time step changes, the stored
   derivatives of a long SI run staying clear of subnormal numbers, and
   the per-atom row (output columns, memory, restart) in 2d and 3d.
   Runs serially and under mpirun -np 2 (every rank runs every test).
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

#include "fix_gear5.h"

#include "atom.h"
#include "input.h"
#include "modify.h"
#include "variable.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <mpi.h>

using namespace LAMMPS_NS;
using granwave_test::gather;

namespace {

FixGear5 *gear5(LAMMPS *lmp, const char *id = "g")
{
  const int ifix = lmp->modify->find_fix(id);
  EXPECT_GE(ifix, 0);
  return dynamic_cast<FixGear5 *>(lmp->modify->fix[ifix]);
}

// local index of the atom with this tag on this rank, or -1
int owned(LAMMPS *lmp, int tag)
{
  const int i = lmp->atom->map(tag);
  return (i >= 0 && i < lmp->atom->nlocal) ? i : -1;
}

// x'' = -w^2 x - 2 z w x' with w = 1 (unit mass, spring/self k = 1, fix
// viscous gamma = 2 z), x(0) = 1, v(0) = 0.
double oscillator_x(double z, double t)
{
  const double wd = std::sqrt(1.0 - z * z);
  return std::exp(-z * t) * (std::cos(wd * t) + z / wd * std::sin(wd * t));
}

std::string oscillator_deck(double z, const std::string &c0)
{
  return "units lj\n"
         "atom_style atomic\n"
         "atom_modify map array\n"
         "region box block -2 2 -2 2 -2 2\n"
         "create_box 1 box\n"
         "create_atoms 1 single 0 0 0\n"
         "mass 1 1.0\n"
         "fix s all spring/self 1.0 x\n" +
         (z > 0.0 ? fmt::format("fix d all viscous {}\n", 2.0 * z) : std::string()) +
         "set atom 1 x 1.0\n"
         "fix g all gear5 c0 " + c0 + "\n";
}

// With exact_start the stored x''' .. x^(5) are set to the ODE's values
// through FixGear5::prescribe (as fix wall/drive does), else they start at 0.
void exact_start(LAMMPS *lmp, double z)
{
  granwave_test::commands(lmp, "run 0");
  std::array<double, 6> k{1.0, 0.0, 0, 0, 0, 0};
  for (int n = 2; n < 6; ++n) k[n] = -k[n - 2] - 2.0 * z * k[n - 1];
  const int i = owned(lmp, 1);
  if (i >= 0) gear5(lmp)->prescribe(i, 0, k[2], k[3], k[4], k[5]);
}

// |x(T=10) - analytic| for dt = 0.1, 0.05, 0.025, 0.0125 and the orders
std::vector<double> oscillator_orders(double z, const std::string &c0, bool exact)
{
  std::vector<double> err, ord;
  for (int n = 0; n < 4; ++n) {
    const double dt = 0.1 / (1 << n);
    LAMMPS *lmp = granwave_test::make_lammps();
    granwave_test::commands(lmp, oscillator_deck(z, c0) + fmt::format("timestep {}\n", dt));
    if (exact) exact_start(lmp, z);
    granwave_test::commands(lmp, fmt::format("run {}", 10 * (10 << n)));
    err.push_back(std::fabs(gather(lmp, "x")[0] - oscillator_x(z, 10.0)));
    delete lmp;
  }
  if (granwave_test::comm_rank() == 0) {
    std::printf("z=%g c0=%s %s start: |x-x_exact|(10) =", z, c0.c_str(), exact ? "exact" : "zero");
    for (double e : err) std::printf(" %.3e", e);
  }
  for (size_t n = 0; n + 1 < err.size(); ++n) ord.push_back(std::log2(err[n] / err[n + 1]));
  if (granwave_test::comm_rank() == 0) {
    std::printf("  orders:");
    for (double o : ord) std::printf(" %.2f", o);
    std::printf("\n");
  }
  return ord;
}

}    // namespace

// The method's order inside LAMMPS, derivatives started exactly: as the
// kernel (3/20: 6 without and 5 with damping; 3/16: 5 for both).
TEST(FixGear5Oscillator, OrdersWithExactStart)
{
  const struct {
    double z;
    const char *c0;
    double order, tol;
  } cases[] = {{0.0, "3/20", 6.0, 0.25}, {0.0, "3/16", 5.0, 0.15},
               {0.1, "3/20", 5.0, 0.1}, {0.1, "3/16", 5.0, 0.1}};
  for (const auto &c : cases) {
    const auto ord = oscillator_orders(c.z, c.c0, true);
    EXPECT_NEAR(ord[1], c.order, c.tol) << "z=" << c.z << " c0=" << c.c0;
    EXPECT_NEAR(ord[2], c.order, c.tol) << "z=" << c.z << " c0=" << c.c0;
  }
}

// The fix's own start (x''' .. x^(5) = 0): order 4 from rest without
// damping, order 2 with damping (x''' = -2 z w a != 0 at t = 0), and the
// analytic solution to the accuracy the kernel test measured.
TEST(FixGear5Oscillator, ZeroStartMatchesAnalytic)
{
  EXPECT_NEAR(oscillator_orders(0.0, "3/20", false).back(), 4.0, 0.15);
  EXPECT_NEAR(oscillator_orders(0.1, "3/20", false).back(), 2.0, 0.05);

  LAMMPS *lmp = granwave_test::make_lammps();
  granwave_test::commands(lmp, oscillator_deck(0.1, "3/20") + "timestep 0.01\nrun 1000");
  EXPECT_NEAR(gather(lmp, "x")[0], oscillator_x(0.1, 10.0), 4e-7);
  delete lmp;
}

// Two runs with different time steps: the second run continues correctly
// (error no larger than a whole run at the coarser step), and splitting a
// run into two with the same step changes nothing.
TEST(FixGear5Oscillator, TimestepChangeBetweenRuns)
{
  auto error = [](const std::string &runs) {
    LAMMPS *lmp = granwave_test::make_lammps();
    granwave_test::commands(lmp, oscillator_deck(0.1, "3/20"));
    exact_start(lmp, 0.1);
    granwave_test::commands(lmp, runs);
    const double x = gather(lmp, "x")[0];
    delete lmp;
    return x - oscillator_x(0.1, 10.0);
  };
  const double coarse = error("timestep 0.02\nrun 500");
  const double fine = error("timestep 0.01\nrun 1000");
  const double mixed = error("timestep 0.02\nrun 250\ntimestep 0.01\nrun 500");
  const double split = error("timestep 0.02\nrun 200\nrun 300");
  if (granwave_test::comm_rank() == 0)
    std::printf("error at t=10: dt 0.02 %.3e, dt 0.01 %.3e, 0.02 then 0.01 %.3e\n", coarse, fine,
                mixed);
  EXPECT_LT(std::fabs(fine), std::fabs(coarse) / 20.0);    // order 5: 32x
  EXPECT_LT(std::fabs(mixed), std::fabs(coarse));
  EXPECT_GT(std::fabs(mixed), std::fabs(fine));
  EXPECT_EQ(split, coarse);
}

namespace {

// four unit-mass atoms on unit springs (spring/self) at the corners of a
// unit square, in `dim` dimensions
std::string four_springs(int dim)
{
  return fmt::format("units lj\n"
                     "dimension {}\n"
                     "atom_style atomic\n"
                     "atom_modify map array\n"
                     "region box block -2 3 -2 3 -2 3\n"
                     "create_box 1 box\n"
                     "create_atoms 1 single 0 0 0\n"
                     "create_atoms 1 single 1 0 0\n"
                     "create_atoms 1 single 0 1 0\n"
                     "create_atoms 1 single 1 1 0\n"
                     "mass 1 1.0\n"
                     "fix s all spring/self 1.0\n",
                     dim);
}

}    // namespace

// 3d: constrained components never move (bitwise), have v = 0 and a = 0;
// the others follow the harmonic solution x0 + A cos(t).
TEST_F(LammpsTest, FixGear5ConstrainedComponents)
{
  run(four_springs(3) +
      "displace_atoms all move 0.1 0.2 0.3 units box\n"
      "group bottom id 1 3\n"
      "group walls id 2 3\n"
      "fix g all gear5 constrain bottom y constrain walls xz\n"
      "timestep 0.01");
  const auto x0 = gather(lmp, "x");
  run("run 250\nrun 250");
  const auto x = gather(lmp, "x");
  const auto v = gather(lmp, "v");
  const auto a = gather(lmp, gear5(lmp)->array_atom, 3);
  // per tag: which of x, y, z are constrained
  const bool fixed[4][3] = {{false, true, false}, {true, false, true}, {true, true, true},
                            {false, false, false}};
  const double amplitude[3] = {0.1, 0.2, 0.3};
  for (int t = 0; t < 4; ++t)
    for (int d = 0; d < 3; ++d) {
      const int n = 3 * t + d;
      if (fixed[t][d]) {
        EXPECT_EQ(x[n], x0[n]) << "tag " << t + 1 << " dim " << d;
        EXPECT_EQ(v[n], 0.0);
        EXPECT_EQ(a[n], 0.0);
      } else {
        const double anchor = x0[n] - amplitude[d];
        EXPECT_NEAR(x[n], anchor + amplitude[d] * std::cos(5.0), 1e-9) << "tag " << t + 1;
        EXPECT_NEAR(a[n], -(x[n] - anchor), 1e-12);    // per-atom output = f/m
      }
    }
}

// 2d: z is never integrated, even with a nonzero vz, and no enforce2d is
// needed; x and y follow the analytic solution, y constraint included.
TEST_F(LammpsTest, FixGear5TwoDimensions)
{
  run("units lj\n"
      "dimension 2\n"
      "atom_style atomic\n"
      "atom_modify map array\n"
      "region box block -2 3 -2 3 -0.5 0.5\n"
      "create_box 1 box\n"
      "create_atoms 1 single 0 0 0\n"
      "create_atoms 1 single 1 1 0\n"
      "mass 1 1.0\n"
      "fix s all spring/self 1.0\n"
      "displace_atoms all move 0.1 0.2 0 units box\n"
      "set group all vz 0.5\n"
      "group bottom id 2\n"
      "fix g all gear5 constrain bottom y\n"
      "timestep 0.01\n"
      "run 500");
  const auto x = gather(lmp, "x");
  const auto v = gather(lmp, "v");
  EXPECT_EQ(x[2], 0.0);
  EXPECT_EQ(x[5], 0.0);
  EXPECT_EQ(v[2], 0.5);
  EXPECT_EQ(v[5], 0.5);
  EXPECT_NEAR(x[0], 0.1 * std::cos(5.0), 1e-9);
  EXPECT_NEAR(x[1], 0.2 * std::cos(5.0), 1e-9);
  EXPECT_NEAR(x[3], 1.0 + 0.1 * std::cos(5.0), 1e-9);
  EXPECT_EQ(x[4], 1.2);
  EXPECT_EQ(v[4], 0.0);
}

namespace {

// a jiggled 2d hex packing of 1 mm spheres in SI units on stock Hertz
// contacts, its bottom row in the group bottom (no gravity, no integrator)
const std::string settling_packing =
    "units si\n"
    "dimension 2\n"
    "boundary p f p\n"
    "atom_style sphere\n"
    "atom_modify map array sort 0 0\n"
    "comm_modify vel yes\n"
    "lattice hex 1e-3\n"
    "region box block 0 6 -0.5 6 -0.5 0.5\n"
    "create_box 1 box\n"
    "region packing block 0 6 0 3 -0.5 0.5\n"
    "create_atoms 1 region packing\n"
    "set group all diameter 1e-3\n"
    "set group all density 2500\n"
    "displace_atoms all random 1e-6 1e-6 0 4711 units box\n"
    "pair_style granular\n"
    "pair_coeff * * hertz 1e9 1e4 damping mass_velocity tangential linear_nohistory 1.0 1e30\n"
    "region low block INF INF INF 0.3e-3 INF INF units box\n"
    "group bottom region low\n";

}    // namespace

// A packing settling under gravity in SI units with dt = 1e-7 s for 20000
// steps: none of the stored derivatives (nor x, v) is ever subnormal, so
// the arithmetic never takes the slow denormal path (scaled derivatives
// dt^k/k! x^(k) underflow there: a plain Gear-5 kernel ran 7x slower).
TEST_F(LammpsTest, FixGear5NoSubnormalsInLongSiRun)
{
  run(settling_packing + "fix grav all gravity 9.81 vector 0 -1 0\n"
      "fix g all gear5 constrain bottom y\n"
      "timestep 1e-7\n"
      "run 20000");
  FixGear5 *fix = gear5(lmp);
  const Atom *atom = lmp->atom;
  int subnormal = 0, values = 0;
  double smallest = INFINITY;
  auto inspect = [&](double value) {
    ++values;
    if (std::fpclassify(value) == FP_SUBNORMAL) ++subnormal;
    if (value != 0.0) smallest = std::fmin(smallest, std::fabs(value));
  };
  for (int i = 0; i < atom->nlocal; ++i)
    for (int d = 0; d < 2; ++d) {
      inspect(atom->x[i][d]);
      inspect(atom->v[i][d]);
      for (int order = 2; order <= 5; ++order) inspect(fix->derivative(i, d, order));
    }
  int total = 0;
  MPI_Allreduce(&subnormal, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  std::printf("rank %d: %d values, smallest nonzero magnitude %.3e\n", granwave_test::comm_rank(),
              values, smallest);
  EXPECT_GT(lmp->atom->natoms, 10);
  EXPECT_EQ(total, 0);
}

namespace {

// Four atoms on springs (spring/self, unit mass and stiffness: x''' = -v,
// x'''' = -a, x^(5) = v about the anchors), displaced and moving, some
// components held; `dim` is 2 or 3.
std::string springs_deck(int dim)
{
  return four_springs(dim) +
         fmt::format("displace_atoms all move 0.1 0.2 {} units box\n"
                     "velocity all set 0.3 -0.1 {} units box\n"
                     "group bottom id 1\n"
                     "group walls id 2\n"
                     "timestep 0.01\n",
                     dim == 3 ? 0.3 : 0.0, dim == 3 ? 0.2 : 0.0);
}

const std::string springs_gear5 = "fix g all gear5 constrain bottom y constrain walls x\n";

}    // namespace

// The per-atom output is fix gear5's whole per-atom row: x'', x''', x'''',
// x^(5) with one value per dimension each (8 columns in 2d, 12 in 3d).
// LAMMPS reads a per-atom array with a stride of size_peratom_cols
// (F_ID[tag][col] in formulas, atom-style variables): every entry read that
// way is the row's. memory_usage() is the row and the initialised flag per
// atom: 64 + 4 bytes in 2d.
TEST(FixGear5Layout, PerAtomRowIsTheOutput)
{
  for (int dim : {2, 3}) {
    LAMMPS *lmp = granwave_test::make_lammps();
    granwave_test::commands(lmp, springs_deck(dim) + springs_gear5 + "run 0");
    FixGear5 *fix = gear5(lmp);
    const bool held[4][3] = {{false, true, false}, {true, false, false}, {}, {}};
    // exact start, so the stored derivatives follow the analytic ones
    for (int i = 0; i < lmp->atom->nlocal; ++i)
      for (int d = 0; d < dim; ++d)
        if (!held[lmp->atom->tag[i] - 1][d]) {
          const double a = fix->derivative(i, d, 2), v = lmp->atom->v[i][d];
          fix->prescribe(i, d, a, -v, -a, v);
        }
    granwave_test::commands(lmp, "run 300");
    const int ncol = 4 * dim;
    EXPECT_EQ(fix->size_peratom_cols, ncol);
    EXPECT_EQ(fix->memory_usage(),
              static_cast<double>(lmp->atom->nmax) * (ncol * sizeof(double) + sizeof(int)))
        << dim << "d";
    const auto row = gather(lmp, fix->array_atom, ncol);
    const auto v = gather(lmp, "v");
    for (int t = 0; t < 4; ++t) {
      const double *r = &row[t * ncol];
      for (int c = 0; c < ncol; ++c)
        EXPECT_EQ(lmp->input->variable->compute_equal(fmt::format("F_g[{}][{}]", t + 1, c + 1)),
                  r[c])
            << dim << "d tag " << t + 1 << " column " << c + 1;
      for (int d = 0; d < dim; ++d) {
        const double a = r[d], h3 = r[dim + d], h4 = r[2 * dim + d], h5 = r[3 * dim + d];
        if (held[t][d]) {
          EXPECT_EQ(a, 0.0);
          EXPECT_EQ(h3, 0.0);
          EXPECT_EQ(h4, 0.0);
          EXPECT_EQ(h5, 0.0);
        } else {
          // Gear's x^(k) is accurate to O(dt^(6-k)): measured 7e-8, 2e-5,
          // 4e-3 at dt = 0.01 and amplitudes 0.2-0.4
          EXPECT_NEAR(h3, -v[3 * t + d], 1e-6) << dim << "d tag " << t + 1 << " dim " << d;
          EXPECT_NEAR(h4, -a, 1e-4) << dim << "d tag " << t + 1 << " dim " << d;
          EXPECT_NEAR(h5, v[3 * t + d], 1e-2) << dim << "d tag " << t + 1 << " dim " << d;
        }
        const int i = owned(lmp, t + 1);
        if (i >= 0) {
          EXPECT_EQ(fix->derivative(i, d, 2), a);
          EXPECT_EQ(fix->derivative(i, d, 3), h3);
          EXPECT_EQ(fix->derivative(i, d, 4), h4);
          EXPECT_EQ(fix->derivative(i, d, 5), h5);
        }
      }
    }
    delete lmp;
  }
}

// run 200 == run 100, write_restart, new instance, read_restart, run 100,
// bitwise, in 2d and 3d: the rows (x'' .. x^(5), flag) come back exactly.
TEST(FixGear5Layout, RestartContinuesExactly)
{
  for (int dim : {2, 3}) {
    const std::string file =
        fmt::format("fix_gear5_{}d_np{}.restart", dim, granwave_test::comm_size());
    const int ncol = 4 * dim;
    LAMMPS *lmp = granwave_test::make_lammps();
    granwave_test::commands(lmp, springs_deck(dim) + springs_gear5 + "run 200");
    const auto x_ref = gather(lmp, "x"), v_ref = gather(lmp, "v");
    const auto row_ref = gather(lmp, gear5(lmp)->array_atom, ncol);
    delete lmp;

    lmp = granwave_test::make_lammps();
    granwave_test::commands(lmp,
                            springs_deck(dim) + springs_gear5 + "run 100\nwrite_restart " + file);
    delete lmp;
    lmp = granwave_test::make_lammps();
    granwave_test::commands(lmp, "read_restart " + file + "\nfix s all spring/self 1.0\n" +
                                     springs_gear5 + "timestep 0.01\nrun 100");
    EXPECT_EQ(gather(lmp, "x"), x_ref) << dim << "d";
    EXPECT_EQ(gather(lmp, "v"), v_ref) << dim << "d";
    EXPECT_EQ(gather(lmp, gear5(lmp)->array_atom, ncol), row_ref) << dim << "d";
    delete lmp;
    MPI_Barrier(MPI_COMM_WORLD);
    if (granwave_test::comm_rank() == 0) std::remove(file.c_str());
  }
}

namespace {

// x, v and the per-atom row of fix gear5 after a deck, by tag
std::vector<double> trajectory_end(const std::string &deck)
{
  LAMMPS *lmp = granwave_test::make_lammps();
  granwave_test::commands(lmp, deck);
  auto values = gather(lmp, "x");
  const auto v = gather(lmp, "v");
  const auto row = gather(lmp, gear5(lmp)->array_atom, gear5(lmp)->size_peratom_cols);
  values.insert(values.end(), v.begin(), v.end());
  values.insert(values.end(), row.begin(), row.end());
  delete lmp;
  return values;
}

// a deck that sets the group `heavy` and ends with "fix grav heavy gravity"
// (arguments to follow) and "fix g ... gear5" (keywords to follow) lines
void expect_gravity_keyword_is_fix_gravity(const std::string &scene, const std::string &gear5,
                                           const std::string &run)
{
  const std::string gravity = "fix grav heavy gravity v_gm vector 1 -2 0.5";
  const auto stock = trajectory_end(scene + gravity + "\n" + gear5 + "\n" + run);
  const auto folded =
      trajectory_end(scene + gravity + " disable\n" + gear5 + " gravity grav\n" + run);
  const auto none = trajectory_end(scene + gravity + " disable\n" + gear5 + "\n" + run);
  ASSERT_EQ(folded.size(), stock.size());
  for (std::size_t n = 0; n < stock.size(); ++n) EXPECT_EQ(folded[n], stock[n]) << "value " << n;
  EXPECT_NE(none, stock);    // the disabled fix alone applies nothing
}

}    // namespace

// Keyword gravity: the weight of a disabled fix gravity, added in the
// corrector, gives bitwise the trajectory of fix gravity adding it to f,
// for a gravity group that is not gear5's, a magnitude that changes every
// step (an equal-style variable) and per-type masses (2d and 3d).
TEST(FixGear5Gravity, SameBitsAsFixGravity)
{
  for (int dim : {2, 3})
    expect_gravity_keyword_is_fix_gravity(springs_deck(dim) +
                                              "variable gm equal 0.5+1e-3*step\n"
                                              "group heavy id 1 2 4\n",
                                          "fix g all gear5 constrain bottom y constrain walls x", "run 300");
}

// The same with per-atom masses (rmass) on a settling 2d Hertz packing,
// whose atoms the 2d pass takes two at a time.
TEST(FixGear5Gravity, SameBitsOnAPacking)
{
  expect_gravity_keyword_is_fix_gravity(
      settling_packing +
      "region upper block INF INF 1.2e-3 INF INF INF units box\n"
      "group heavy region upper\n"
      "variable gm equal 9.81\n"
      "timestep 1e-7\n",
      "fix g all gear5 constrain bottom y", "run 1000");
}
