/* -*- c++ -*- ----------------------------------------------------------
   granwave: the linear lattice of a packing about its static state (2d).
   Header-only, no LAMMPS dependency (Eigen only), unit-tested.

   A loaded bond (overlap d > 0, unit vector n from j to i, length r,
   static force f = g d^1.5) linearised about the static state gives the
   force on i
       dF_i = -K (du_i - du_j) - C (dv_i - dv_j),
       K = k_n n n^T - (f / r) (I - n n^T),  k_n = 1.5 g sqrt(d),
       C = c_n n n^T + c_s (I - n n^T),
   the Hertz tangent stiffness along the bond, the geometric stiffness of
   the static force across it (a compressed bond softens sideways) and the
   dashpots of hertz_kernel.h. An open bond (d <= 0) adds nothing. For a
   drive u(t) = Im(U e^{i w t}) of some prescribed components, the others
   held at 0 or free, the free components solve
       (K_ff - w^2 M_ff + i w C_ff) U_f = -(K_fp + i w C_fp) U_p.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_LINEAR_LATTICE_H
#define GRANWAVE_LINEAR_LATTICE_H

#include "hertz_kernel.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <complex>
#include <tuple>
#include <vector>

namespace granwave {

// one bond of the frozen topology at the static state: atoms i, j (indices
// 0..n-1 of the linear system), del = x_i - x_j (2d), radsum = R_i + R_j
struct LatticeBond {
  int i, j;
  double del[2];
  double radsum;
  BondLaw law;
};

// what a component is in the linear problem
enum class Dof { FREE, HELD, PRESCRIBED };

// the 2x2 blocks of one bond, row-major: K and C as above; false for an
// open bond
inline bool bond_blocks(const LatticeBond &b, double K[4], double C[4])
{
  const double r = std::sqrt(b.del[0] * b.del[0] + b.del[1] * b.del[1]);
  const double d = b.radsum - r;
  if (d <= 0.0) return false;
  const double n[2] = {b.del[0] / r, b.del[1] / r};
  const double kn = hertz_tangent_stiffness(b.law.g, d);
  const double kt = -hertz_force(b.law.g, d) / r;
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) {
      const double nn = n[a] * n[c], t = (a == c ? 1.0 : 0.0) - nn;
      K[2 * a + c] = kn * nn + kt * t;
      C[2 * a + c] = b.law.cn * nn + b.law.cs * t;
    }
  return true;
}

// K and C of n atoms (2n x 2n, component 2 i + d), each bond adding its
// blocks to (i,i), (j,j) and their negatives to (i,j), (j,i)
struct LatticeMatrices {
  Eigen::SparseMatrix<double> K, C;
};

inline LatticeMatrices assemble(int n, const std::vector<LatticeBond> &bonds)
{
  std::vector<Eigen::Triplet<double>> k, c;
  k.reserve(16 * bonds.size());
  c.reserve(16 * bonds.size());
  for (const auto &b : bonds) {
    double Kb[4], Cb[4];
    if (!bond_blocks(b, Kb, Cb)) continue;
    for (int a = 0; a < 2; ++a)
      for (int e = 0; e < 2; ++e) {
        const double kv = Kb[2 * a + e], cv = Cb[2 * a + e];
        for (const auto &[p, q, sign] : {std::tuple<int, int, double>{b.i, b.i, 1.0},
                                         {b.j, b.j, 1.0}, {b.i, b.j, -1.0}, {b.j, b.i, -1.0}}) {
          k.emplace_back(2 * p + a, 2 * q + e, sign * kv);
          c.emplace_back(2 * p + a, 2 * q + e, sign * cv);
        }
      }
  }
  LatticeMatrices m{Eigen::SparseMatrix<double>(2 * n, 2 * n),
                    Eigen::SparseMatrix<double>(2 * n, 2 * n)};
  m.K.setFromTriplets(k.begin(), k.end());
  m.C.setFromTriplets(c.begin(), c.end());
  return m;
}

// The complex amplitudes U (2n, component 2 i + d) of a harmonic drive at
// angular frequency w: prescribed components take prescribed[k], held ones
// 0, free ones solve the system above (sparse LU). mass[i] per atom.
// Returns false (U untouched) if the free system is singular, or so close
// to it (a drive within about 1e-10 of a resonance of the undamped lattice)
// that its amplification ||A|| ||U_f|| / ||rhs|| exceeds DRIVE_SINGULAR.
constexpr double DRIVE_SINGULAR = 1e10;

inline bool drive_response(const LatticeMatrices &m, const std::vector<double> &mass,
                           const std::vector<Dof> &dof, const std::vector<double> &prescribed,
                           double w, Eigen::VectorXcd &U)
{
  using cplx = std::complex<double>;
  const int ndof = static_cast<int>(dof.size());
  std::vector<int> index(ndof, -1);
  int nfree = 0;
  for (int k = 0; k < ndof; ++k)
    if (dof[k] == Dof::FREE) index[k] = nfree++;

  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(nfree);
  std::vector<Eigen::Triplet<cplx>> a;
  for (const auto *mat : {&m.K, &m.C}) {
    const cplx scale = mat == &m.K ? cplx(1.0, 0.0) : cplx(0.0, w);
    for (int col = 0; col < mat->outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(*mat, col); it; ++it) {
        const int row = static_cast<int>(it.row());
        if (index[row] < 0) continue;
        if (index[col] >= 0)
          a.emplace_back(index[row], index[col], scale * it.value());
        else if (dof[col] == Dof::PRESCRIBED)
          rhs[index[row]] -= scale * it.value() * prescribed[col];
      }
  }
  for (int k = 0; k < ndof; ++k)
    if (index[k] >= 0) a.emplace_back(index[k], index[k], -w * w * mass[k / 2]);

  Eigen::SparseMatrix<cplx> A(nfree, nfree);
  A.setFromTriplets(a.begin(), a.end());
  Eigen::SparseLU<Eigen::SparseMatrix<cplx>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) return false;
  const Eigen::VectorXcd Uf = lu.solve(rhs);
  if (lu.info() != Eigen::Success) return false;
  // at a resonance of the undamped lattice the LU still succeeds, on a
  // pivot of round-off: ||A|| ||U_f|| / ||rhs|| (a lower bound of A's
  // condition number) above SINGULAR leaves U_f undetermined beyond 1e-6
  const double rhs_norm = rhs.cwiseAbs().maxCoeff();
  if (rhs_norm > 0.0) {
    Eigen::VectorXd row_sum = Eigen::VectorXd::Zero(nfree);
    for (int col = 0; col < A.outerSize(); ++col)
      for (Eigen::SparseMatrix<cplx>::InnerIterator it(A, col); it; ++it)
        row_sum[it.row()] += std::abs(it.value());
    if (row_sum.maxCoeff() * Uf.cwiseAbs().maxCoeff() > DRIVE_SINGULAR * rhs_norm) return false;
  }
  U = Eigen::VectorXcd::Zero(ndof);
  for (int k = 0; k < ndof; ++k)
    U[k] = index[k] >= 0 ? Uf[index[k]] : (dof[k] == Dof::PRESCRIBED ? cplx(prescribed[k]) : 0.0);
  return true;
}

// fix lockin's convention for a component's response a(t) = amp sin(w t +
// phase) to u(t) = Im(U e^{i w t}): amp = w^2 |U|, phase = arg(-U) in (-pi, pi]
inline void acceleration_amplitude_phase(std::complex<double> U, double w, double &amp,
                                         double &phase)
{
  amp = w * w * std::abs(U);
  phase = amp > 0.0 ? std::arg(-U) : 0.0;
  if (phase <= -M_PI) phase = M_PI;    // -U = (-A, -0.0): the same angle
}

}    // namespace granwave

#endif
