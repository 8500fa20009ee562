/* ----------------------------------------------------------------------
   granwave tests: in-process LAMMPS helpers and an MPI-aware gtest main
------------------------------------------------------------------------- */

#include "lammps_fixture.h"

#include "granwave_register.h"
#include "launcher_plugin.h"

#include "atom.h"
#include "compute.h"
#include "input.h"
#include "modify.h"
#include "variable.h"

#include <cmath>
#include <cstdlib>
#include <mpi.h>
#include <sstream>

using namespace LAMMPS_NS;

namespace granwave_test {

LAMMPS *make_lammps()
{
  std::vector<const char *> args = {"granwave_test", "-log", "none", "-nocite"};
  if (!std::getenv("GRANWAVE_TEST_VERBOSE")) {
    args.push_back("-screen");
    args.push_back("none");
  }
  auto lmp = new LAMMPS(static_cast<int>(args.size()), const_cast<char **>(args.data()),
                        MPI_COMM_WORLD);
  granwave::register_styles(lmp, nullptr, &granwave::plugin_register);
  return lmp;
}

void commands(LAMMPS *lmp, const std::string &text)
{
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lmp->input->one(line);
}

std::vector<double> gather(LAMMPS *lmp, double **array, int ncol)
{
  const auto natoms = static_cast<int>(lmp->atom->natoms);
  std::vector<double> local(static_cast<size_t>(natoms) * ncol, 0.0);
  std::vector<double> global(local.size(), 0.0);
  for (int i = 0; i < lmp->atom->nlocal; ++i)
    for (int k = 0; k < ncol; ++k)
      local[static_cast<size_t>(lmp->atom->tag[i] - 1) * ncol + k] = array[i][k];
  MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_DOUBLE,
                MPI_SUM, MPI_COMM_WORLD);
  return global;
}

std::vector<double> gather(LAMMPS *lmp, const std::string &name)
{
  Atom *atom = lmp->atom;
  if (name == "x") return gather(lmp, atom->x, 3);
  if (name == "v") return gather(lmp, atom->v, 3);
  if (name == "f") return gather(lmp, atom->f, 3);
  ADD_FAILURE() << "unknown per-atom array " << name;
  return {};
}

double evaluate(LAMMPS *lmp, const std::string &expression)
{
  // an equal-style variable triggers thermo keywords and computes as needed
  commands(lmp, "variable granwave_eval equal " + expression);
  return lmp->input->variable->compute_equal("v_granwave_eval");
}

double local_sum(LAMMPS *lmp, const std::string &compute_id, int col)
{
  const int icompute = lmp->modify->find_compute(compute_id);
  EXPECT_GE(icompute, 0) << "no compute " << compute_id;
  if (icompute < 0) return 0.0;
  LAMMPS_NS::Compute *c = lmp->modify->compute[icompute];
  c->compute_local();
  double sum = 0.0;
  for (int n = 0; n < c->size_local_rows; ++n)
    sum += col == 0 ? c->vector_local[n] : c->array_local[n][col - 1];
  double total = 0.0;
  MPI_Allreduce(&sum, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

double max_rel_diff(const std::vector<double> &a, const std::vector<double> &b, double floor)
{
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    worst = std::fmax(worst, std::fabs(a[i] - b[i]) / (std::fabs(b[i]) + floor));
  return worst;
}

int comm_rank()
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me;
}

int comm_size()
{
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

}    // namespace granwave_test

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  // only rank 0 reports; every rank runs every test (LAMMPS is collective)
  if (granwave_test::comm_rank() != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int rc = RUN_ALL_TESTS();
  MPI_Finalize();
  return rc;
}
