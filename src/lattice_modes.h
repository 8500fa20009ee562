/* -*- c++ -*- ----------------------------------------------------------
   granwave: normal modes of the undamped linear lattice (linear_lattice.h)
   nearest a target frequency. Header-only, no LAMMPS dependency (Eigen and
   Spectra), unit-tested against dense eigen-solves.

   With the held and prescribed components at rest, K_ff phi = w^2 M_ff phi
   is solved as the symmetric A = M^{-1/2} K_ff M^{-1/2}, A psi = w^2 psi,
   by shift-invert Lanczos (Spectra, on a sparse LU of A - s I). Lanczos
   alone can report a result that is wrong and "converged": a shift far
   beyond the spectrum leaves the inverted eigenvalues 1 / (w^2 - s) too
   close together to separate, and a shift at an eigenvalue (an LU on a
   round-off pivot) swamps the rest and repeats that mode. So the target is
   first clamped to the spectrum's Gershgorin bounds (beyond them the
   nearest modes are the same as at the bound), and every result is
   checked before it is returned:
     - each pair has a residual ||A psi - w^2 psi|| below MODE_RESIDUAL of
       the spectrum's scale, and the vectors are orthonormal (no mode twice);
     - no mode is missing: by Sylvester's law of inertia, the number of
       eigenvalues of A in [s - r, s + r] (r the distance of the farthest
       mode returned, plus the residual bound) is the number of negative
       pivots of an LDL^T of A - (s + r) I less that of A - (s - r) I, and
       must equal the number found there.
   Where the count exceeds the modes found (Lanczos finds one copy of a
   degenerate mode at a time) the found ones are deflated and the solve
   repeated; a result that fails a check is computed again from a shift
   nudged off the target (1e-7 to 1e-6 of the scale) with a larger basis.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_LATTICE_MODES_H
#define GRANWAVE_LATTICE_MODES_H

#include "linear_lattice.h"

#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace granwave {

// The spectrum's scale: the largest K_kk / m over the free components (the
// squared angular frequency of a component against its held neighbours).
// |w^2| below ZERO_MODE times it is round-off of a zero mode (a free body).
constexpr double ZERO_MODE = 1e-10;
// an eigenpair's residual bound, relative to the same scale
constexpr double MODE_RESIDUAL = 1e-9;

inline double stiffness_scale(const LatticeMatrices &m, const std::vector<double> &mass,
                              const std::vector<Dof> &dof)
{
  double scale = 0.0;
  for (int k = 0; k < static_cast<int>(dof.size()); ++k)
    if (dof[k] == Dof::FREE) scale = std::max(scale, m.K.coeff(k, k) / mass[k / 2]);
  return scale;
}

// every eigenvalue of the symmetric A lies in [lo, hi] (Gershgorin)
inline void gershgorin_bounds(const Eigen::SparseMatrix<double> &A, double &lo, double &hi)
{
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(A.rows()), off = Eigen::VectorXd::Zero(A.rows());
  for (int col = 0; col < A.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
      if (it.row() == col)
        diag[col] += it.value();
      else
        off[it.row()] += std::fabs(it.value());
  lo = (diag - off).minCoeff();
  hi = (diag + off).maxCoeff();
}

// A - s I
inline Eigen::SparseMatrix<double> shifted(const Eigen::SparseMatrix<double> &A, double s)
{
  Eigen::SparseMatrix<double> I(A.rows(), A.cols());
  I.setIdentity();
  return A - s * I;
}

// The number of eigenvalues of A below x: the negative pivots of an LDL^T
// of A - x I (Sylvester's law of inertia). False where a pivot is within
// round-off of 0 (x at an eigenvalue): the count cannot be trusted there.
inline bool eigenvalues_below(const Eigen::SparseMatrix<double> &A, double x, double scale,
                              int &count)
{
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(shifted(A, x));
  if (ldlt.info() != Eigen::Success) return false;
  const Eigen::VectorXd d = ldlt.vectorD();
  if (!d.allFinite() || d.cwiseAbs().minCoeff() <= 1e-13 * scale) return false;
  count = static_cast<int>((d.array() < 0.0).count());
  return true;
}

// (A - s I)^{-1} on the complement of the orthonormal columns of Q, as
// P (A - s I)^{-1} P with P = I - Q Q^T (Spectra's shift-solve operator):
// Lanczos finds one vector per distinct eigenvalue of its Krylov space, so
// a degenerate mode's other copies (two beads free of bonds: zero modes in
// x and y of each) are found with the copies already found deflated.
class DeflatedShiftSolve {
 public:
  using Scalar = double;
  explicit DeflatedShiftSolve(const Eigen::SparseMatrix<double> &A) : A_(A) {}
  Eigen::Index rows() const { return A_.rows(); }
  Eigen::Index cols() const { return A_.cols(); }
  void deflate(const Eigen::MatrixXd &Q) { Q_ = Q; }
  // one LU per shift, kept across deflation rounds
  void set_shift(const double &s)
  {
    if (factored_ && s == shift_) return;
    lu_.compute(shifted(A_, s));
    factored_ = lu_.info() == Eigen::Success;
    if (!factored_) throw std::invalid_argument("lattice modes: singular shift");
    shift_ = s;
  }
  void perform_op(const double *x_in, double *y_out) const
  {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, A_.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, A_.rows());
    if (Q_.cols() == 0) {
      y = lu_.solve(x);
      return;
    }
    y = lu_.solve(x - Q_ * (Q_.transpose() * x));
    y -= Q_ * (Q_.transpose() * y);
  }

 private:
  const Eigen::SparseMatrix<double> &A_;
  Eigen::MatrixXd Q_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;
  double shift_ = 0.0;
  bool factored_ = false;
};

// nev eigenpairs of A nearest the shift s outside op's deflated space
// (Lanczos, ncv vectors); false on any failure of the LU or of Lanczos
inline bool shift_invert(DeflatedShiftSolve &op, int nev, int ncv, double s, Eigen::VectorXd &w2,
                         Eigen::MatrixXd &psi)
{
  try {
    Spectra::SymEigsShiftSolver<DeflatedShiftSolve> eigs(op, nev, ncv, s);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12, Spectra::SortRule::SmallestAlge);
    if (eigs.info() != Spectra::CompInfo::Successful) return false;
    w2 = eigs.eigenvalues();
    psi = eigs.eigenvectors();
  } catch (const std::exception &) {    // a singular LU, a failed tridiagonal solve
    return false;
  }
  return w2.size() == nev && w2.allFinite() && psi.allFinite();
}

// the pairs are eigenpairs of A within tol, and the vectors orthonormal
inline bool eigenpairs_hold(const Eigen::SparseMatrix<double> &A, const Eigen::VectorXd &w2,
                            const Eigen::MatrixXd &psi, double tol)
{
  for (int j = 0; j < w2.size(); ++j)
    if ((A * psi.col(j) - w2[j] * psi.col(j)).norm() > tol) return false;
  const Eigen::MatrixXd gram = psi.transpose() * psi;
  return (gram - Eigen::MatrixXd::Identity(w2.size(), w2.size())).cwiseAbs().maxCoeff() <= 1e-8;
}

enum class ModesStatus { OK, TOO_FEW_FREE, NO_STIFFNESS, NOT_CONVERGED };

struct LatticeModes {
  Eigen::VectorXd w2;       // ascending
  Eigen::MatrixXd shape;    // 2n x nmodes, component 2 i + d
  double target_w2 = 0.0;   // the target, clamped to [lowest_w2, highest_w2]
  double lowest_w2 = 0.0, highest_w2 = 0.0;    // the spectrum's Gershgorin bounds
  int checked = 0;          // eigenvalues the inertia count found in the modes' window
  double window[2] = {0.0, 0.0};    // that window of w^2
  int attempts = 0;         // shifts tried
  bool degenerate = false;  // the farthest mode ties with one not returned
};

// The nmodes modes nearest w2_target: w2 ascending; shapes zero on held
// and prescribed components, phi = M^{-1/2} psi, phi^T M phi = 1.
// TOO_FEW_FREE: fewer than nmodes + 1 free components; NO_STIFFNESS: no
// loaded bond acts on a free component (A = 0); NOT_CONVERGED: no shift
// gave a result that passes the checks above.
inline ModesStatus lattice_modes(const LatticeMatrices &m, const std::vector<double> &mass,
                                 const std::vector<Dof> &dof, int nmodes, double w2_target,
                                 LatticeModes &out)
{
  const int ndof = static_cast<int>(dof.size());
  std::vector<int> index(ndof, -1), free;
  for (int k = 0; k < ndof; ++k)
    if (dof[k] == Dof::FREE) {
      index[k] = static_cast<int>(free.size());
      free.push_back(k);
    }
  const int nfree = static_cast<int>(free.size());
  if (nmodes < 1 || nfree < nmodes + 1) return ModesStatus::TOO_FEW_FREE;
  std::vector<Eigen::Triplet<double>> a;
  for (int col = 0; col < m.K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(m.K, col); it; ++it) {
      const int row = static_cast<int>(it.row());
      if (index[row] >= 0 && index[col] >= 0)
        a.emplace_back(index[row], index[col],
                       it.value() / std::sqrt(mass[row / 2] * mass[col / 2]));
    }
  Eigen::SparseMatrix<double> A(nfree, nfree);
  A.setFromTriplets(a.begin(), a.end());

  gershgorin_bounds(A, out.lowest_w2, out.highest_w2);
  const double scale = std::max(std::fabs(out.lowest_w2), std::fabs(out.highest_w2));
  if (!(scale > 0.0)) return ModesStatus::NO_STIFFNESS;
  if (std::isnan(w2_target)) return ModesStatus::NOT_CONVERGED;
  const double sigma = std::clamp(w2_target, out.lowest_w2, out.highest_w2);
  out.target_w2 = sigma;
  const double tol = MODE_RESIDUAL * scale;
  const double nudge[] = {0.0, 1e-7, -3e-7, 1e-6};
  for (int attempt = 0; attempt < 4; ++attempt) {
    out.attempts = attempt + 1;
    DeflatedShiftSolve op(A);
    // the pairs found so far; each round deflates them and adds the next
    Eigen::VectorXd w2(0);
    Eigen::MatrixXd psi(nfree, 0);
    for (int round = 0; round <= nmodes; ++round) {
      // two beyond the N: a tie at the N-th distance shows up in them
      const int nev = std::min(nmodes + 2, nfree - 1 - static_cast<int>(w2.size()));
      if (nev < 1) break;
      const int ncv = std::min(nfree - static_cast<int>(w2.size()),
                               std::max(2 * nev + 1, 20) << attempt);
      Eigen::VectorXd w2_new;
      Eigen::MatrixXd psi_new;
      op.deflate(psi);
      if (!shift_invert(op, nev, ncv, sigma + nudge[attempt] * scale, w2_new, psi_new)) break;
      Eigen::VectorXd w2_all(w2.size() + nev);
      Eigen::MatrixXd psi_all(nfree, w2.size() + nev);
      w2_all << w2, w2_new;
      psi_all << psi, psi_new;
      if (!eigenpairs_hold(A, w2_all, psi_all, tol)) break;
      w2 = w2_all;
      psi = psi_all;
      const int have = static_cast<int>(w2.size());
      if (have < nmodes) continue;
      std::vector<int> order(have);
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](int p, int q) {
        return std::fabs(w2[p] - sigma) < std::fabs(w2[q] - sigma);
      });
      const double r = std::fabs(w2[order[nmodes - 1]] - sigma) + tol;
      int found = 0;
      for (int j = 0; j < have; ++j) found += std::fabs(w2[j] - sigma) <= r ? 1 : 0;
      int above, below;
      if (!eigenvalues_below(A, sigma + r, scale, above) ||
          !eigenvalues_below(A, sigma - r, scale, below) || above - below < found)
        break;
      if (above - below > found) continue;    // copies of a degenerate mode still missing
      out.checked = found;
      out.window[0] = sigma - r;
      out.window[1] = sigma + r;
      out.degenerate = found > nmodes;
      order.resize(nmodes);
      std::sort(order.begin(), order.end(), [&](int p, int q) { return w2[p] < w2[q]; });
      out.w2.resize(nmodes);
      out.shape = Eigen::MatrixXd::Zero(ndof, nmodes);
      for (int j = 0; j < nmodes; ++j) {
        out.w2[j] = w2[order[j]];
        for (int f = 0; f < nfree; ++f)
          out.shape(free[f], j) = psi(f, order[j]) / std::sqrt(mass[free[f] / 2]);
      }
      return ModesStatus::OK;
    }
  }
  return ModesStatus::NOT_CONVERGED;
}

// participation ratio of a mode shape (component 2 i + d): with p_i the
// squared amplitude of bead i, (sum p)^2 / (n sum p^2) over the n beads
// that have a free component; 1 for a mode spread evenly, 1/n on one bead
inline double participation_ratio(const Eigen::VectorXd &shape, const std::vector<Dof> &dof)
{
  double s1 = 0.0, s2 = 0.0;
  int n = 0;
  for (int i = 0; 2 * i + 1 < static_cast<int>(shape.size()); ++i) {
    if (dof[2 * i] != Dof::FREE && dof[2 * i + 1] != Dof::FREE) continue;
    const double p = shape[2 * i] * shape[2 * i] + shape[2 * i + 1] * shape[2 * i + 1];
    s1 += p;
    s2 += p * p;
    ++n;
  }
  return s2 > 0.0 ? s1 * s1 / (n * s2) : 0.0;
}

}    // namespace granwave

#endif
