// compute contact/local in LAMMPS, on any number of ranks: the bonds of a
// uniformly compressed triangular lattice, their overlaps, forces and
// directions.

#include "lammps_fixture.h"
#include "triangular_lattice.h"

#include "hertz_kernel.h"

#include <mpi.h>

#include <cmath>
#include <string>
#include <vector>

using granwave_test::LATTICE;
using granwave_test::NX;
using granwave_test::NY;
using LAMMPS_NS::Compute;
using granwave_test::find_compute;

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
