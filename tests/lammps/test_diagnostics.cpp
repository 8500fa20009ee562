// The in-situ diagnostics in LAMMPS, on any number of ranks: fix lockin on
// prescribed accelerations and displacements, compute wave/front's rows and tie-break,
// compute contact/local on a uniformly compressed triangular lattice.

#include "lammps_fixture.h"

#include "compute.h"
#include "fix.h"
#include "hertz_kernel.h"
#include "modify.h"

#include <mpi.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using LAMMPS_NS::Compute;
using LAMMPS_NS::Fix;
using granwave_test::evaluate;
using granwave_test::gather;

namespace {

// NX x NY triangular lattice of 1 mm spheres laid out as inputs/in.packing
// (NX beads per row, odd rows shifted by D/2), lattice constant ${a}
const char *const LATTICE = R"(
units si
dimension 2
boundary f f p
atom_style sphere
atom_modify map array sort 0 0
comm_modify vel yes
variable a index 0.001
lattice hex ${a}
region box block -2 10 -1 4 -0.5 0.5
region pack block -0.1 7.6 -0.1 1.9 -0.5 0.5
create_box 1 box
create_atoms 1 region pack
reset_atom_ids sort yes
set group all diameter 0.001
set group all density 2500
timestep 3e-5
)";

constexpr int NX = 8, NY = 4;

Fix *find_fix(LAMMPS_NS::LAMMPS *lmp, const char *id)
{
  return lmp->modify->fix[lmp->modify->find_fix(id)];
}

Compute *find_compute(LAMMPS_NS::LAMMPS *lmp, const char *id)
{
  return lmp->modify->compute[lmp->modify->find_compute(id)];
}

double wrap(double phase)
{
  return std::atan2(std::sin(phase), std::cos(phase));
}

// a_x = 0.01 id sin(wt + 0.3 id), a_y = 0.02 sin(wt - 1) - 0.0981 at
// 100 Hz (small: the atoms stay in the box)
const char *const PLANTED_FORCE = "variable w equal 2*PI*100\n"
                                  "variable fx atom mass*0.01*id*sin(v_w*time+0.3*id)\n"
                                  "variable fy atom mass*(0.02*sin(v_w*time-1)-0.0981)\n"
                                  "fix push all addforce v_fx v_fy 0.0\n"
                                  "fix nve all nve\n";

// the lock-in of PLANTED_FORCE, per atom: amplitudes and means within
// 1e-13 m/s^2, phases within 1e-11 rad
void expect_planted_force(const std::vector<double> &out)
{
  ASSERT_EQ(out.size(), 6u * NX * NY);
  for (int k = 0; k < NX * NY; k++) {
    const double *r = &out[6 * k];
    const int id = k + 1;
    EXPECT_NEAR(r[0], 0.01 * id, 1e-13 * id);
    EXPECT_NEAR(wrap(r[1] - 0.3 * id), 0.0, 1e-11);
    EXPECT_NEAR(r[2], 0.02, 1e-13);
    EXPECT_NEAR(r[3], -1.0, 1e-11);
    EXPECT_NEAR(r[4], 0.0, 1e-13 * id);
    EXPECT_NEAR(r[5], -0.0981, 1e-13);
  }
}

}    // namespace

TEST_F(LammpsTest, LockinReturnsAmplitudeAndPhaseOfAnAppliedForce)
{
  // 333.3 steps per cycle (not a whole number), 6 whole cycles
  run(LATTICE);
  run(std::string(PLANTED_FORCE) + "fix lock all lockin 100\nrun 2000");
  EXPECT_EQ(evaluate(lmp, "f_lock[1]"), 6.0);
  EXPECT_EQ(evaluate(lmp, "f_lock[2]"), 2000.0);
  const auto out = gather(lmp, find_fix(lmp, "lock")->array_atom, 6);
  expect_planted_force(out);

  // half a cycle more: only whole cycles count, the output does not change
  run("run 150");
  EXPECT_EQ(evaluate(lmp, "f_lock[1]"), 6.0);
  EXPECT_EQ(gather(lmp, find_fix(lmp, "lock")->array_atom, 6), out);
}

TEST_F(LammpsTest, LockinSampledEveryNStepsFitsTheSameSine)
{
  // sampled every 7 steps (47.6 samples per cycle): the fit of a signal of
  // the fitted form is exact whatever the sampling; the samples are the
  // multiples of 7 in the 6 whole cycles (steps 0-1999)
  run(LATTICE);
  run(std::string(PLANTED_FORCE) + "fix lock all lockin 100 every 7\nrun 2000");
  EXPECT_EQ(evaluate(lmp, "f_lock[1]"), 6.0);
  EXPECT_EQ(evaluate(lmp, "f_lock[2]"), 286.0);    // steps 0, 7, ..., 1995
  expect_planted_force(gather(lmp, find_fix(lmp, "lock")->array_atom, 6));
}

TEST_F(LammpsTest, LockinReadsThePrescribedAccelerationOfAWall)
{
  // wall u = A sin(wt): a = A w^2 sin(wt + pi), from fix gear5's per-atom
  // accelerations; the free atoms feel nothing
  run(LATTICE);
  run("region rleft block INF 0.0003 INF INF INF INF units box\n"
      "group left region rleft\n"
      "fix integ all gear5\n"
      "fix drive left wall/drive x sine 1e-5 100\n"
      "fix lock all lockin 100 start 0.01 accel f_integ\n"
      // without accel the accelerations are the integrating gear5's too
      "fix lock2 all lockin 100 start 0.01\n"
      "run 2000");
  EXPECT_EQ(evaluate(lmp, "f_lock[1]"), 5.0);
  EXPECT_EQ(gather(lmp, find_fix(lmp, "lock2")->array_atom, 6),
            gather(lmp, find_fix(lmp, "lock")->array_atom, 6));
  const double w = 2.0 * M_PI * 100.0;
  const auto out = gather(lmp, find_fix(lmp, "lock")->array_atom, 6);
  const auto x = gather(lmp, "x");
  int nwall = 0;
  for (size_t k = 0; k < out.size() / 6; k++) {
    const double *r = &out[6 * k];
    if (x[3 * k] < 0.0003) {
      nwall++;
      EXPECT_NEAR(r[0], 1e-5 * w * w, 1e-12 * 1e-5 * w * w);
      EXPECT_NEAR(std::abs(r[1]), M_PI, 1e-12);
    } else {
      EXPECT_EQ(r[0], 0.0);
    }
    EXPECT_EQ(r[2], 0.0);
  }
  EXPECT_EQ(nwall, NY / 2);
}

TEST_F(LammpsTest, LockinOfADisplacementGivesItsWindowMean)
{
  // fix move prescribes u_x = 1e-6 id sin(wt + 0.3 id) + 2e-7 id and
  // u_y = 5e-7 sin(wt - 1) - 3e-7 exactly; fix lockin signal c_disp fits the
  // displacement of compute displace/atom over whole cycles: its mean is the
  // window-mean displacement, as in inputs/in.drive (from one cycle on: fix
  // move leaves the atoms at rest at step 0, where u is not yet planted)
  run(LATTICE);
  run("variable w equal 2*PI*100\n"
      "variable ux atom 1e-6*id*sin(v_w*time+0.3*id)+2e-7*id\n"
      "variable uy atom 5e-7*sin(v_w*time-1)-3e-7\n"
      "compute disp all displace/atom\n"
      "fix move all move variable v_ux v_uy NULL NULL NULL NULL\n"
      "fix lock all lockin 100 start 0.01 signal c_disp\n"
      "run 2000");
  EXPECT_EQ(evaluate(lmp, "f_lock[1]"), 5.0);
  const auto out = gather(lmp, find_fix(lmp, "lock")->array_atom, 6);
  ASSERT_EQ(out.size(), 6u * NX * NY);
  for (int k = 0; k < NX * NY; k++) {
    const double *r = &out[6 * k];
    const int id = k + 1;
    EXPECT_NEAR(r[0], 1e-6 * id, 1e-17 * id);
    EXPECT_NEAR(wrap(r[1] - 0.3 * id), 0.0, 1e-9);
    EXPECT_NEAR(r[2], 5e-7, 1e-17);
    EXPECT_NEAR(r[3], -1.0, 1e-9);
    EXPECT_NEAR(r[4], 2e-7 * id, 1e-17 * id);
    EXPECT_NEAR(r[5], -3e-7, 1e-17);
  }
}

TEST_F(LammpsTest, WaveFrontRowsAndDeterministicTieBreak)
{
  // rows compressed by 3 % more towards the bottom, as under gravity
  run(LATTICE);
  run("variable dy atom -0.03*y*(2e-3-y)/2e-3\n"
      "displace_atoms all move 0 v_dy 0 units box\n"
      "pair_style hertz/lattice\n"
      "pair_coeff * * 1e8 0 0\n"
      "compute pe all pe/atom pair\n"
      "compute front all wave/front c_pe\n"
      "fix nve all nve\n"
      "thermo_style custom step c_front[1] c_front[4]\n"
      "run 0");
  Compute *front = find_compute(lmp, "front");
  ASSERT_EQ(front->size_vector, NY);
  // at rest every energy is 0 relative to the static one: the lowest ID wins
  const auto x = gather(lmp, "x");
  std::map<int, double> lowest_id_x;
  for (int k = static_cast<int>(x.size() / 3) - 1; k >= 0; k--)
    lowest_id_x[static_cast<int>(std::lround(x[3 * k + 1] / (0.5 * std::sqrt(3.0) * 1e-3)))] =
        x[3 * k];
  for (int r = 0; r < NY; r++) EXPECT_EQ(front->vector[r], lowest_id_x[r]) << "row " << r;

  // one moving atom per row, the one of highest ID, is the front
  std::map<int, int> highest_id;
  for (int k = 0; k < static_cast<int>(x.size() / 3); k++)
    highest_id[static_cast<int>(std::lround(x[3 * k + 1] / (0.5 * std::sqrt(3.0) * 1e-3)))] =
        k + 1;
  run(fmt::format("group kick id {} {} {} {}\n", highest_id[0], highest_id[1], highest_id[2],
                  highest_id[3]) +
      "velocity kick set 1e-3 0 0 units box\n"
      "run 0");
  for (int r = 0; r < NY; r++)
    EXPECT_EQ(front->vector[r], x[3 * (highest_id[r] - 1)]) << "row " << r;
}

TEST_F(LammpsTest, ContactLocalOnACompressedLattice)
{
  // lattice constant 0.999 D: every bond overlaps by 1e-6 m
  run("variable a index 0.000999");
  run(LATTICE);
  run("pair_style hertz/lattice\n"
      "pair_coeff * * 1e8 0 0\n"
      "compute bonds all contact/local\n"
      "fix nve all nve\n"
      "run 0");
  Compute *bonds = find_compute(lmp, "bonds");
  bonds->compute_local();
  const double fexpect = granwave::hertz_force(granwave::hertz_stiffness(1e8, 5e-4, 5e-4), 1e-6);
  // bonds per direction: horizontal NY (NX-1); 60 and 120 degrees together
  // (NY-1)(2 NX-1), for NY = 4: 23 at 60, 22 at 120
  int count[3] = {0, 0, 0};
  double maxerr = 0.0;
  for (int m = 0; m < bonds->size_local_rows; m++) {
    const double *row = bonds->array_local[m];
    EXPECT_LT(row[0], row[1]);
    maxerr = std::max(maxerr, std::abs(row[2] - 1e-6) / 1e-6);
    maxerr = std::max(maxerr, std::abs(row[3] - fexpect) / fexpect);
    const int dir = static_cast<int>(std::lround(row[4] / 60.0));
    ASSERT_TRUE(dir >= 0 && dir <= 2 && std::abs(row[4] - 60.0 * dir) < 1e-6) << row[4];
    count[dir]++;
  }
  int total[3];
  MPI_Allreduce(count, total, 3, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total[0], NY * (NX - 1));
  EXPECT_EQ(total[1], 23);
  EXPECT_EQ(total[2], 22);
  EXPECT_LT(maxerr, 1e-9);
}
