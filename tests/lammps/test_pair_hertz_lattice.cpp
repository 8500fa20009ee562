// pair_style hertz/lattice inside LAMMPS: analytic Hertz collision, stock
// pair granular agreement, newton on/off, energy/virial tallies, single(),
// partner storage and its restart.
// Runs serial and under mpirun -np 2 (every check holds on any rank count).

#include "lammps_fixture.h"

#include "fix_lattice_bonds.h"
#include "hertz_kernel.h"
#include "pair_hertz_lattice.h"

#include "atom.h"
#include "compute.h"
#include "modify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <mpi.h>
#include <string>
#include <vector>

using namespace granwave_test;

namespace {

const std::string decks = GRANWAVE_DECKS;

// the lattice scene of tests/decks with the given pair style commands
std::string scene(const std::string &pair, const std::string &newton = "on",
                  const std::string &falling = "delete")
{
  return "variable newton index " + newton + "\nvariable falling index " + falling +
      "\nvariable decks index " + decks + "\ninclude " + decks + "/hertz_lattice_scene.lmp\n" +
      pair;
}

const std::string ours = "include " + decks + "/hertz_lattice_ours.lmp\n";
// the same force law in stock LAMMPS (see doc/pair_hertz_lattice.rst)
const std::string stock = "pair_style granular\n"
                          "pair_coeff * * hertz 1e8 2e4 damping mass_velocity "
                          "tangential linear_nohistory 0.5 1e30\n";

// an empty 8 mm cube (SI units) for a few spheres
const std::string spheres_box = "units si\n"
                                "atom_style sphere\n"
                                "atom_modify map array\n"
                                "comm_modify vel yes\n"
                                "region box block -0.004 0.004 -0.004 0.004 -0.004 0.004\n"
                                "create_box 1 box\n";

// a perturbed, periodic fcc packing (12 bonds per sphere) with random velocities
const std::string fcc = "units si\n"
                        "boundary p p p\n"
                        "atom_style sphere\n"
                        "atom_modify map array sort 0 0\n"
                        "comm_modify vel yes\n"
                        "lattice fcc 1.4128e-3\n"    // nearest neighbours 0.999 mm
                        "region box block 0 3 0 3 0 3\n"
                        "create_box 1 box\n"
                        "create_atoms 1 box\n"
                        "variable d atom 1e-3*(1+0.002*sin(78.233*id))\n"
                        "variable vx atom 0.01*sin(12.9898*id)\n"
                        "variable vy atom 0.01*sin(4.1414*id)\n"
                        "variable vz atom 0.01*sin(7.7777*id)\n"
                        "set group all diameter v_d\n"
                        "set group all density 2500\n"
                        "displace_atoms all random 5e-7 5e-7 5e-7 2674 units box\n"
                        "velocity all set v_vx v_vy v_vz units box\n"
                        "timestep 5e-7\n"
                        "neighbor 0.0002 bin\n";

// max |a - b| over max |b|
double rel_to_max(const std::vector<double> &a, const std::vector<double> &b)
{
  double diff = 0.0, scale = 0.0;
  for (size_t i = 0; i < b.size(); ++i) {
    diff = std::fmax(diff, std::fabs(a[i] - b[i]));
    scale = std::fmax(scale, std::fabs(b[i]));
  }
  return diff / scale;
}

struct State {
  std::vector<double> x, v, f;
  double pe, pxx, pyy, pxy;
};

LAMMPS_NS::FixLatticeBonds *bonds_fix(LAMMPS_NS::LAMMPS *lmp)
{
  const int ifix = lmp->modify->find_fix(LAMMPS_NS::PairHertzLattice::FIX_ID);
  return ifix < 0 ? nullptr : dynamic_cast<LAMMPS_NS::FixLatticeBonds *>(lmp->modify->fix[ifix]);
}

// every atom's partner count and partner IDs in storage order, by atom ID,
// from all ranks
constexpr int table_cols = 1 + LAMMPS_NS::FixLatticeBonds::MAXPARTNER;
std::vector<LAMMPS_NS::tagint> partner_table(LAMMPS_NS::LAMMPS *lmp)
{
  const LAMMPS_NS::FixLatticeBonds *fix = bonds_fix(lmp);
  const auto natoms = static_cast<size_t>(lmp->atom->natoms);
  std::vector<LAMMPS_NS::tagint> local(natoms * table_cols, 0), global(local.size(), 0);
  for (int i = 0; i < lmp->atom->nlocal; ++i) {
    LAMMPS_NS::tagint *row = &local[static_cast<size_t>(lmp->atom->tag[i] - 1) * table_cols];
    row[0] = fix->npartner[i];
    for (int n = 0; n < fix->npartner[i]; ++n) row[1 + n] = fix->partner[i][n];
  }
  MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_LMP_TAGINT,
                MPI_SUM, MPI_COMM_WORLD);
  return global;
}

// the same with each atom's partners sorted: the bonds, whatever their order
std::vector<LAMMPS_NS::tagint> sorted_rows(std::vector<LAMMPS_NS::tagint> table)
{
  for (size_t row = 0; row < table.size(); row += table_cols)
    std::sort(table.begin() + row + 1, table.begin() + row + 1 + table[row]);
  return table;
}

int most_partners(const std::vector<LAMMPS_NS::tagint> &table)
{
  LAMMPS_NS::tagint most = 0;
  for (size_t row = 0; row < table.size(); row += table_cols) most = std::max(most, table[row]);
  return static_cast<int>(most);
}

// the fix stores one count and `slots` partner IDs per atom
void expect_partner_slots(LAMMPS_NS::LAMMPS *lmp, int slots)
{
  const LAMMPS_NS::FixLatticeBonds *fix = bonds_fix(lmp);
  ASSERT_NE(fix, nullptr);
  EXPECT_EQ(fix->slots(), slots);
  EXPECT_EQ(const_cast<LAMMPS_NS::FixLatticeBonds *>(fix)->memory_usage(),
            static_cast<double>(lmp->atom->nmax) *
                (sizeof(int) + slots * sizeof(LAMMPS_NS::tagint)));
}

State run_scene(const std::string &setup, const std::string &steps)
{
  LAMMPS_NS::LAMMPS *lmp = make_lammps();
  commands(lmp, setup + "fix 1 all nve\n" + "thermo_style custom step pe pxx pyy pxy\n" + steps);
  State s{gather(lmp, "x"), gather(lmp, "v"), gather(lmp, "f"), evaluate(lmp, "pe"),
          evaluate(lmp, "pxx"), evaluate(lmp, "pyy"), evaluate(lmp, "pxy")};
  delete lmp;
  return s;
}

}    // namespace

// Forces and virial equal stock pair granular with the equivalent coefficients.
TEST(PairHertzLattice, ForcesEqualStockGranular)
{
  const State a = run_scene(scene(ours), "run 0");
  const State b = run_scene(scene(stock), "run 0");
  const double df = rel_to_max(a.f, b.f);
  if (comm_rank() == 0) std::printf("forces vs stock granular: max rel diff %.3g\n", df);
  EXPECT_LT(df, 1e-12);
  EXPECT_NEAR(a.pxx, b.pxx, 1e-12 * std::fabs(b.pxx));
  EXPECT_NEAR(a.pyy, b.pyy, 1e-12 * std::fabs(b.pyy));
  EXPECT_NEAR(a.pxy, b.pxy, 1e-12 * std::fabs(b.pxx));
}

// With fix nve for both, trajectories with damping, gravity and contacts that
// open and close stay equal over 400 steps.
TEST(PairHertzLattice, TrajectoryEqualsStockGranular)
{
  const State a = run_scene(scene(ours), "run 400");
  const State b = run_scene(scene(stock), "run 400");
  const double dx = rel_to_max(a.x, b.x), dv = rel_to_max(a.v, b.v);
  if (comm_rank() == 0)
    std::printf("400 steps vs stock granular: max rel diff x %.3g v %.3g\n", dx, dv);
  EXPECT_LT(dx, 1e-13);
  EXPECT_LT(dv, 1e-9);
}

// 3D: the fcc packing, where the tangential force is the full tangential
// part of vij.
TEST(PairHertzLattice, Fcc3DEqualsStockGranular)
{
  const State a0 = run_scene(fcc + ours, "run 0");
  const State b0 = run_scene(fcc + stock, "run 0");
  const State a = run_scene(fcc + ours, "run 300");
  const State b = run_scene(fcc + stock, "run 300");
  const double df = rel_to_max(a0.f, b0.f), dx = rel_to_max(a.x, b.x), dv = rel_to_max(a.v, b.v);
  if (comm_rank() == 0)
    std::printf("3D fcc vs stock granular: forces %.3g; after 300 steps x %.3g v %.3g\n", df, dx,
                dv);
  EXPECT_LT(df, 1e-12);
  EXPECT_LT(dx, 1e-13);
  EXPECT_LT(dv, 1e-9);
  EXPECT_NEAR(a0.pxy, b0.pxy, 1e-12 * std::fabs(b0.pxx));
}

// newton_pair on (each bond once, ghost forces reverse-communicated) and off
// (bonds to ghosts from both sides) give the same run.
TEST(PairHertzLattice, NewtonOnEqualsOff)
{
  const State a = run_scene(scene(ours, "on", "keep"), "run 400");
  const State b = run_scene(scene(ours, "off", "keep"), "run 400");
  const double dx = rel_to_max(a.x, b.x), dv = rel_to_max(a.v, b.v);
  if (comm_rank() == 0) std::printf("newton on vs off: max rel diff x %.3g v %.3g\n", dx, dv);
  EXPECT_LT(dx, 1e-14);
  EXPECT_LT(dv, 1e-10);
  EXPECT_NEAR(a.pe, b.pe, 1e-12 * b.pe);
  EXPECT_NEAR(a.pxx, b.pxx, 1e-12 * std::fabs(b.pxx));
}

// Per-atom energy and stress sum to the global tallies, with newton on and
// off; compute pair/local (single()) reports the same energy, and 0 for the
// non-bonded sphere that has fallen into the surface.
TEST(PairHertzLattice, PerAtomTalliesAndSingle)
{
  for (const std::string newton : {"on", "off"}) {
    LAMMPS_NS::LAMMPS *lmp = make_lammps();
    commands(lmp, scene(ours, newton, "keep") +
                 "fix 1 all nve\n"
                 "run 130\n"    // the falling sphere now overlaps a surface sphere
                 "compute pea all pe/atom pair\n"
                 "compute sa all stress/atom NULL pair\n"
                 "compute pv all pressure NULL pair\n"
                 "compute pl all pair/local eng force p1 p2 p3\n"
                 "compute sums all reduce sum c_pea c_sa[1] c_sa[2] c_sa[4]\n"
                 "compute fall falling reduce sum c_pea\n"
                 "variable area equal lx*ly\n"
                 "thermo_style custom step pe c_sums[1] c_pv[1] c_sums[2] c_fall\n"
                 "run 0\n");
    const double pe = evaluate(lmp, "pe");
    const double area = evaluate(lmp, "v_area");
    EXPECT_GT(pe, 0.0);
    EXPECT_NEAR(evaluate(lmp, "c_sums[1]"), pe, 1e-13 * pe) << newton;
    EXPECT_NEAR(granwave_test::local_sum(lmp, "pl", 1), pe, 1e-13 * pe) << newton;
    for (const auto &[sum, p] : {std::pair<std::string, std::string>{"c_sums[2]", "c_pv[1]"},
                                 {"c_sums[3]", "c_pv[2]"},
                                 {"c_sums[4]", "c_pv[4]"}}) {
      const double ref = -evaluate(lmp, p) * area;
      EXPECT_NEAR(evaluate(lmp, sum), ref, 1e-12 * std::fabs(evaluate(lmp, "c_pv[1]") * area))
          << newton << " " << sum;
    }
    // the unbonded sphere has no contact energy although it overlaps
    EXPECT_EQ(evaluate(lmp, "c_fall"), 0.0);
    // ... (sphere 74 is the one below it; every radius sum is >= 1.0e-3 m)
    EXPECT_LT(evaluate(lmp, "y[81]-y[74]"), 1.0e-3);
    delete lmp;
  }
}

// compute pair/local through single(): a bonded touching pair reports the
// kernel's energy, normal force and force vector; a touching pair that is
// not bonded (sphere 3, moved in after the topology froze) reports zeros.
TEST(PairHertzLattice, PairLocalReportsBondForces)
{
  const double R = 5e-4, m = 1.3e-6, Y = 1e8, gn = 2e4, gs = 1e4;
  LAMMPS_NS::LAMMPS *lmp = make_lammps();
  commands(lmp, spheres_box);
  commands(lmp, fmt::format("create_atoms 1 single 0 0 0 units box\n"
                            "create_atoms 1 single 0.99e-3 0.1e-3 0 units box\n"
                            "create_atoms 1 single -3e-3 0 0 units box\n"
                            "set group all diameter {}\n"
                            "set group all mass {}\n"
                            "set atom 1 vx 0.01 vy 0.02 vz -0.03\n"
                            "pair_style hertz/lattice\n"
                            "pair_coeff * * {} {} {}\n"
                            "run 0\n"
                            "set atom 3 x -0.995e-3\n"
                            "compute pl all pair/local dist eng force p1 p2 p3\n"
                            "run 0\n",
                            2 * R, m, Y, gn, gs));
  LAMMPS_NS::Compute *pl = lmp->modify->compute[lmp->modify->find_compute("pl")];
  pl->compute_local();

  const double del[3] = {-0.99e-3, -0.1e-3, 0.0};    // x1 - x2
  const double vij[3] = {0.01, 0.02, -0.03};
  const double rsq = del[0] * del[0] + del[1] * del[1];
  const double meff = granwave::effective_mass(m, m), g = granwave::hertz_stiffness(Y, R, R);
  double f[3];
  const double d = granwave::hertz_contact<true>(del, rsq, 2 * R, g, gn * meff, gs * meff, vij, f);
  ASSERT_GT(d, 0.0);
  const double fn = (f[0] * del[0] + f[1] * del[1]) / std::sqrt(rsq);

  double seen[2] = {0.0, 0.0}, seen_all[2];
  for (int n = 0; n < pl->size_local_rows; ++n) {
    const double *row = pl->array_local[n];
    if (std::fabs(row[0] - std::sqrt(rsq)) < 1e-12) {
      seen[0] += 1.0;
      EXPECT_NEAR(row[1], granwave::hertz_energy(g, d), 1e-14 * row[1]);
      EXPECT_NEAR(row[2], fn, 1e-13 * std::fabs(fn));
      // p1..p3 = force on the pair's first atom: f if that is atom 1, else -f
      const double sign = row[3] * f[0] > 0.0 ? 1.0 : -1.0;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(row[3 + k], sign * f[k], 1e-13 * std::fabs(fn));
    } else if (std::fabs(row[0] - 0.995e-3) < 1e-12) {
      seen[1] += 1.0;
      for (int k = 1; k < 6; ++k) EXPECT_EQ(row[k], 0.0);
    }
  }
  MPI_Allreduce(seen, seen_all, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(seen_all[0], 1.0);
  EXPECT_EQ(seen_all[1], 1.0);
  delete lmp;
}

// Head-on collision of two equal spheres without damping against Hertz's
// solution: maximum overlap, contact time, restitution 1.
TEST(PairHertzLattice, HeadOnCollisionIsHertzian)
{
  const double R = 5e-4, m = 1.3e-6, Y = 1e8, v = 0.1;
  const double meff = 0.5 * m, g = Y * std::sqrt(0.5 * R);
  const double dmax = std::pow(5.0 * meff * v * v / (4.0 * g), 0.4);
  const double tc = 2.9432753 * std::pow(5.0 * meff / (4.0 * g), 0.4) * std::pow(v, -0.2);
  const double dt = tc / 4000.0;
  const double gap = 2e-6;
  const int nsteps = static_cast<int>((gap / v + 1.1 * tc) / dt);
  const std::string file = "hertz_collision_" + std::to_string(comm_size()) + ".txt";

  LAMMPS_NS::LAMMPS *lmp = make_lammps();
  commands(lmp, spheres_box);
  commands(lmp, fmt::format("create_atoms 1 single {0} 0 0 units box\n"
                            "create_atoms 1 single {1} 0 0 units box\n"
                            "set group all diameter {2}\n"
                            "set group all mass {3}\n"
                            "velocity all set {4} 0 0 units box\n"
                            "group right id 2\n"
                            "velocity right set {5} 0 0 units box\n"
                            "pair_style hertz/lattice\n"
                            "pair_coeff * * {6} 0 0\n"
                            "fix 1 all nve\n"
                            "timestep {7:.17g}\n"
                            "variable d equal {8:.17g}-(x[2]-x[1])\n"
                            "fix out all print 1 \"${{d}}\" file {9} screen no\n"
                            "thermo 0\n"
                            "run {10}\n",
                            -R - 0.5 * gap, R + 0.5 * gap, 2 * R, m, 0.5 * v, -0.5 * v, Y, dt,
                            2 * R, file, nsteps));
  const double restitution = evaluate(lmp, "(vx[2]-vx[1])") / v;
  delete lmp;    // closes the file (rank 0 writes it)

  MPI_Barrier(MPI_COMM_WORLD);
  std::vector<double> d;
  {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);    // header
    for (double value; in >> value;) d.push_back(value);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (comm_rank() == 0) std::remove(file.c_str());
  ASSERT_EQ(static_cast<int>(d.size()), nsteps + 1);
  // onset and end of contact: linear interpolation of d through 0
  size_t on = 0, off = 0, top = 0;
  for (size_t n = 1; n < d.size(); ++n) {
    if (d[n - 1] <= 0.0 && d[n] > 0.0) on = n;
    if (d[n - 1] > 0.0 && d[n] <= 0.0) off = n;
    if (d[n] > d[top]) top = n;
  }
  ASSERT_GT(on, 0u);
  ASSERT_GT(off, on);
  auto zero = [&](size_t n) { return (n - 1) + d[n - 1] / (d[n - 1] - d[n]); };
  const double tc_sim = (zero(off) - zero(on)) * dt;
  // maximum: vertex of the parabola through the three samples around it
  const double a = d[top - 1], b = d[top], c = d[top + 1];
  const double dmax_sim = b + 0.125 * (a - c) * (a - c) / (2 * b - a - c);
  if (comm_rank() == 0)
    std::printf("collision: rel err dmax %.3g, contact time %.3g, restitution - 1 = %.3g\n",
                dmax_sim / dmax - 1, tc_sim / tc - 1, restitution - 1);
  EXPECT_NEAR(dmax_sim / dmax, 1.0, 1e-6);
  EXPECT_NEAR(tc_sim / tc, 1.0, 1e-6);
  EXPECT_NEAR(restitution, 1.0, 1e-6);
}

// The partner storage is as wide as the most partners of any atom: 6 in the
// triangular lattice, 12 in fcc.
TEST(PairHertzLattice, PartnerSlotsAreTheMostPartners)
{
  for (const auto &[setup, slots] :
       {std::pair<std::string, int>{scene(ours), 6}, {fcc + ours, 12}}) {
    LAMMPS_NS::LAMMPS *lmp = make_lammps();
    commands(lmp, setup + "run 0\n");
    expect_partner_slots(lmp, slots);
    EXPECT_EQ(most_partners(partner_table(lmp)), slots);
    delete lmp;
  }
}

// Restart files keep the slots and the bonds: one written before the
// topology is built has no partner storage and the same bonds are built
// after reading it (their order follows the atoms' order in memory at the
// build); one written later restores the frozen bonds in their order,
// although the falling sphere is then within the bonding tolerance of a
// surface sphere and a new build would bond them.
TEST(PairHertzLattice, RestartKeepsPartnerSlotsAndBonds)
{
  const std::string tag = std::to_string(comm_size()) + ".restart";
  const std::string before = "hertz_slots_before_" + tag, after = "hertz_slots_after_" + tag;

  LAMMPS_NS::LAMMPS *lmp = make_lammps();
  commands(lmp, scene(ours, "on", "keep") + "write_restart " + before + "\n");
  expect_partner_slots(lmp, 0);
  commands(lmp, "run 0\n");
  const std::vector<LAMMPS_NS::tagint> frozen = partner_table(lmp);
  commands(lmp, "fix 1 all nve\nrun 130\nwrite_restart " + after + "\n");
  EXPECT_EQ(partner_table(lmp), frozen);
  delete lmp;
  EXPECT_EQ(most_partners(frozen), 6);

  for (const std::string &file : {before, after}) {
    lmp = make_lammps();
    commands(lmp, "read_restart " + file + "\ncomm_modify vel yes\nrun 0\n");
    expect_partner_slots(lmp, 6);
    if (file == before)
      EXPECT_EQ(sorted_rows(partner_table(lmp)), sorted_rows(frozen));
    else
      EXPECT_EQ(partner_table(lmp), frozen);
    delete lmp;
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (comm_rank() == 0) {
    std::remove(before.c_str());
    std::remove(after.c_str());
  }
}
