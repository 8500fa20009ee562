// fix lockin in LAMMPS, on any number of ranks: prescribed accelerations
// (every step and every N steps), the prescribed acceleration of a driven
// wall, and the window mean of a prescribed displacement.

#include "lammps_fixture.h"
#include "triangular_lattice.h"

#include <cmath>
#include <string>
#include <vector>

using granwave_test::LATTICE;
using granwave_test::NX;
using granwave_test::NY;
using granwave_test::evaluate;
using granwave_test::find_fix;
using granwave_test::gather;

namespace {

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
