// fix wall/drive in LAMMPS: against stock fix move wiggle, the step pulse,
// and the drive winning over the integrator regardless of fix order.

#include "lammps_fixture.h"

#include "fix.h"
#include "modify.h"

#include <cmath>

using granwave_test::gather;

namespace {

// Perturbed 2D triangular packing of 1 mm spheres, slightly compressed so
// contacts are loaded, with gravity; stock granular Hertz contacts.
const char *const SCENE = R"(
units si
dimension 2
boundary f f p
atom_style sphere
atom_modify map array
comm_modify vel yes
lattice hex 0.000999
region box block -2 10 -2 10 -0.5 0.5
region pack block 0 8 0 5 -0.5 0.5
create_box 1 box
create_atoms 1 region pack
set group all diameter 0.001
set group all density 2500
displace_atoms all random 2e-6 2e-6 0 4711 units box
velocity all set 0 0 0
pair_style granular
variable gamma_n index 300
pair_coeff * * hertz 1e7 ${gamma_n} damping mass_velocity tangential linear_nohistory 0.5 1e30
fix grav all gravity 9.81 vector 0 -1 0
fix 2d all enforce2d
timestep 1e-6
variable xmin equal bound(all,xmin)
region leftwall block INF 0.0003 INF INF INF INF units box
group left region leftwall
group inner subtract all left
)";

}    // namespace

// Fixture with fresh LAMMPS instances per trajectory, for comparisons.
class WallDriveTest : public LammpsTest {
 protected:
  // x and v, by tag, after SCENE and then commands in a fresh instance;
  // settings are run before SCENE (e.g. its index variables)
  std::pair<std::vector<double>, std::vector<double>> trajectory(const std::string &commands,
                                                                 const std::string &settings = "")
  {
    TearDown();
    SetUp();
    run(settings);
    run(SCENE);
    run(commands);
    return {gather(lmp, "x"), gather(lmp, "v")};
  }
};

TEST_F(WallDriveTest, SineDriveMatchesFixMoveWiggle)
{
  // Reference: stock fix move wiggle on the wall (it integrates y itself).
  // fix move leaves v = 0 at step 0 where the sine has v = A w, which only
  // matters through velocity damping: compare without it, to the bit.
  const std::string undamped = "variable gamma_n index 0";
  const auto ref = trajectory("fix drive left move wiggle 1e-5 NULL NULL 0.001 units box\n"
                              "fix nve inner nve\n"
                              "run 300",
                              undamped);
  const auto got = trajectory("fix nve all nve\n"
                              "fix drive left wall/drive x sine 1e-5 1000\n"
                              "run 300",
                              undamped);
  EXPECT_EQ(got.first, ref.first);
  EXPECT_EQ(got.second, ref.second);
}

TEST_F(WallDriveTest, DriveWinsWhateverTheFixOrder)
{
  // wall/drive defined before the integrator: same result as after it
  const auto before = trajectory("fix drive left wall/drive x sine 1e-5 1000\n"
                                 "fix nve all nve\n"
                                 "run 200");
  const auto after = trajectory("fix nve all nve\n"
                                "fix drive left wall/drive x sine 1e-5 1000\n"
                                "run 200");
  EXPECT_EQ(before.first, after.first);
  EXPECT_EQ(before.second, after.second);
}

TEST_F(LammpsTest, StepIsInPlaceFromTheFirstForceEvaluation)
{
  run(SCENE);
  const auto x0 = gather(lmp, "x");
  run("fix nve all nve\n"
      "fix drive left wall/drive x step 1e-5\n"
      "compute leftx left reduce sum x\n"
      "thermo_style custom step c_leftx f_drive[1] f_drive[2]\n"
      "run 0");
  const auto xs = gather(lmp, "x");
  int nleft = 0;
  for (size_t i = 0; i < x0.size(); i += 3) {
    const bool wall = x0[i] < 0.0003;
    nleft += wall;
    EXPECT_EQ(xs[i], wall ? x0[i] + 1e-5 : x0[i]) << "atom " << i / 3 + 1;
    EXPECT_EQ(xs[i + 1], x0[i + 1]);
  }
  EXPECT_GT(nleft, 3);
  EXPECT_EQ(granwave_test::evaluate(lmp, "f_drive[1]"), 1e-5);
  EXPECT_EQ(granwave_test::evaluate(lmp, "f_drive[2]"), 0.0);

  // during the run the wall holds x0 + A exactly, v_x = 0, and moves in y
  run("run 500");
  const auto x = gather(lmp, "x"), v = gather(lmp, "v");
  double ymove = 0.0;
  for (size_t i = 0; i < x0.size(); i += 3)
    if (x0[i] < 0.0003) {
      EXPECT_EQ(x[i], x0[i] + 1e-5);
      EXPECT_EQ(v[i], 0.0);
      ymove = std::fmax(ymove, std::fabs(x[i + 1] - x0[i + 1]));
    }
  EXPECT_GT(ymove, 1e-9);
}

TEST_F(LammpsTest, SineFollowsAnalyticMotionAcrossTimestepChange)
{
  run(SCENE);
  run("fix nve all nve\n"
      "fix drive left wall/drive x sine 1e-5 1000\n"
      "run 100\n"
      "timestep 5e-7\n"
      "run 100");
  // t = 100 * 1e-6 + 100 * 5e-7 = 1.5e-4 s
  const double t = 1.5e-4, w = 2.0 * M_PI * 1000.0;
  EXPECT_NEAR(granwave_test::evaluate(lmp, "f_drive[1]"), 1e-5 * std::sin(w * t), 1e-18);
  EXPECT_NEAR(granwave_test::evaluate(lmp, "f_drive[2]"), 1e-5 * w * std::cos(w * t), 1e-14);
  EXPECT_NEAR(granwave_test::evaluate(lmp, "f_drive[3]"), -1e-5 * w * w * std::sin(w * t), 1e-10);
}

TEST_F(LammpsTest, StartDelaysTheDrive)
{
  run(SCENE);
  run("fix nve all nve\n"
      "fix drive left wall/drive x sine 1e-5 1000 start 5e-5\n"
      "run 50");
  EXPECT_EQ(granwave_test::evaluate(lmp, "f_drive[1]"), 0.0);
  run("run 30");
  const double t = 3e-5, w = 2.0 * M_PI * 1000.0;
  EXPECT_NEAR(granwave_test::evaluate(lmp, "f_drive[1]"), 1e-5 * std::sin(w * t), 1e-18);
}

namespace {

// Run the scene under fix gear5 with the left wall driven in x; gear5's
// constraint line and the fix order vary. Returns x, v and gear5's a.
struct GearRun {
  std::vector<double> x0, x, v, a;
};

GearRun run_with_gear5(LAMMPS_NS::LAMMPS *lmp, const std::string &fixes)
{
  granwave_test::commands(lmp, SCENE);
  GearRun r;
  r.x0 = gather(lmp, "x");
  granwave_test::commands(lmp, "unfix 2d\n" + fixes + "\nrun 200");
  r.x = gather(lmp, "x");
  r.v = gather(lmp, "v");
  auto gear = lmp->modify->fix[lmp->modify->find_fix("gear")];
  r.a = gather(lmp, gear->array_atom, 3);
  return r;
}

}    // namespace

TEST_F(LammpsTest, Gear5FollowsTheDriveInAnyOrder)
{
  const std::string drive = "fix drive left wall/drive x sine 1e-5 1000";
  const auto ref =
      run_with_gear5(lmp, "fix gear all gear5 constrain left x\n" + drive);
  const double t = 200 * 1e-6, w = 2.0 * M_PI * 1000.0;
  int nwall = 0;
  for (size_t i = 0; i < ref.x0.size(); i += 3)
    if (ref.x0[i] < 0.0003) {
      ++nwall;
      EXPECT_DOUBLE_EQ(ref.x[i], ref.x0[i] + 1e-5 * std::sin(w * t));
      EXPECT_DOUBLE_EQ(ref.v[i], 1e-5 * w * std::cos(w * t));
      EXPECT_DOUBLE_EQ(ref.a[i], -1e-5 * w * w * std::sin(w * t));
      EXPECT_NE(ref.x[i + 1], ref.x0[i + 1]);    // free in y
    }
  EXPECT_GT(nwall, 3);

  // drive defined first, and a driven component that gear5 does not constrain
  for (const std::string fixes : {drive + "\nfix gear all gear5 constrain left x",
                                  "fix gear all gear5\n" + drive}) {
    TearDown();
    SetUp();
    const auto other = run_with_gear5(lmp, fixes);
    EXPECT_EQ(other.x, ref.x) << fixes;
    EXPECT_EQ(other.v, ref.v) << fixes;
  }
}

TEST_F(LammpsTest, Gear5IntegratesTheWallAgainAfterUnfix)
{
  // the drive holds its component for the runs it exists in, no longer
  const auto driven = run_with_gear5(lmp, "fix gear all gear5\nfix drive left wall/drive x step 1e-5");
  granwave_test::commands(lmp, "unfix drive\nrun 200");
  const auto x = gather(lmp, "x");
  int nwall = 0, moved = 0;
  for (size_t i = 0; i < driven.x0.size(); i += 3)
    if (driven.x0[i] < 0.0003) {
      ++nwall;
      EXPECT_EQ(driven.x[i], driven.x0[i] + 1e-5);
      moved += x[i] != driven.x[i];
    }
  EXPECT_GT(nwall, 3);
  EXPECT_EQ(moved, nwall);
}
