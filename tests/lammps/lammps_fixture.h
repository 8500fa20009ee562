/* -*- c++ -*- ----------------------------------------------------------
   granwave tests: LAMMPS in-process through its library API, with every
   granwave style registered exactly as the launcher does it.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_LAMMPS_FIXTURE_H
#define GRANWAVE_LAMMPS_FIXTURE_H

#include "lammps.h"

#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace granwave_test {

// New LAMMPS instance on MPI_COMM_WORLD, quiet (no log, no screen) unless
// GRANWAVE_TEST_VERBOSE is set, with granwave's styles registered.
LAMMPS_NS::LAMMPS *make_lammps();

// Run one or more newline-separated commands.
void commands(LAMMPS_NS::LAMMPS *lmp, const std::string &text);

// Per-atom array (x, v, f, or any double** with ncol columns) gathered from
// all ranks and ordered by atom tag: result[(tag-1)*ncol + k].
std::vector<double> gather(LAMMPS_NS::LAMMPS *lmp, double **array, int ncol);

// Same for the built-in per-atom arrays by name: "x", "v", "f".
std::vector<double> gather(LAMMPS_NS::LAMMPS *lmp, const std::string &name);

// Current value of a thermo keyword or equal-style variable expression,
// e.g. evaluate(lmp, "pe") or evaluate(lmp, "c_myke").
double evaluate(LAMMPS_NS::LAMMPS *lmp, const std::string &expression);

// Sum over all ranks of column col (1-based; 0 for a local vector) of a
// compute's local data, computed now. (compute reduce of local data needs
// the keyword `inputs local` in current LAMMPS, which 2021's lacks.)
double local_sum(LAMMPS_NS::LAMMPS *lmp, const std::string &compute_id, int col);

// Largest |a-b| / (|b| + floor) over two arrays of equal size.
double max_rel_diff(const std::vector<double> &a, const std::vector<double> &b,
                    double floor);

int comm_rank();
int comm_size();

}    // namespace granwave_test

// Fixture: a fresh LAMMPS instance per test.
class LammpsTest : public ::testing::Test {
 protected:
  LAMMPS_NS::LAMMPS *lmp = nullptr;
  void SetUp() override { lmp = granwave_test::make_lammps(); }
  void TearDown() override { delete lmp; }
  void run(const std::string &text) { granwave_test::commands(lmp, text); }
};

#endif
