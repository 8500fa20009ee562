// compute wave/front in LAMMPS, on any number of ranks: one front per row
// and the deterministic tie-break.

#include "lammps_fixture.h"
#include "triangular_lattice.h"

#include <map>
#include <string>
#include <vector>

using granwave_test::LATTICE;
using granwave_test::NX;
using granwave_test::NY;
using LAMMPS_NS::Compute;
using granwave_test::find_compute;
using granwave_test::gather;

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
