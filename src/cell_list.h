/* -*- c++ -*- ----------------------------------------------------------
   granwave: the pairs of points closer than a cutoff, by binning them into
   cells at least the cutoff wide. Header-only, no LAMMPS dependency: used
   to freeze and check the topology of pair_style hertz/lattice, which has
   no neighbor list of its own (the frozen bonds need none).
------------------------------------------------------------------------- */

#ifndef GRANWAVE_CELL_LIST_H
#define GRANWAVE_CELL_LIST_H

#include <algorithm>
#include <vector>

namespace granwave {

// visit(i, j, rsq) for every pair with i < nlocal, j < nall, j != i and
// |x_i - x_j|^2 = rsq < cut^2, x[i] the 3 coordinates of point i. Both
// points of a pair below nlocal visit it, so every point i < nlocal sees
// all its close partners. Pairs are visited by i, then by the cells around
// i's in z, y, x order, then in increasing j within a cell.
template <class Visit>
void for_each_close_pair(const double *const *x, int nlocal, int nall, double cut, Visit visit)
{
  if (nlocal <= 0 || cut <= 0.0) return;

  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = x[0][k];
  for (int i = 1; i < nall; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], x[i][k]);
      hi[k] = std::max(hi[k], x[i][k]);
    }

  // bins at least cut wide; a flat extent (z in 2D) is a single bin
  int nbin[3];
  double binv[3];
  for (int k = 0; k < 3; ++k) {
    nbin[k] = std::max(1, static_cast<int>((hi[k] - lo[k]) / cut));
    binv[k] = nbin[k] > 1 ? nbin[k] / (hi[k] - lo[k]) : 0.0;
  }
  auto bin_of = [&](int i, int k) {
    return std::min(nbin[k] - 1, static_cast<int>((x[i][k] - lo[k]) * binv[k]));
  };

  // linked lists of the points in each bin
  std::vector<int> head(static_cast<size_t>(nbin[0]) * nbin[1] * nbin[2], -1);
  std::vector<int> next(nall);
  std::vector<int> ibin(nall);
  for (int i = nall - 1; i >= 0; --i) {
    const int b = (bin_of(i, 2) * nbin[1] + bin_of(i, 1)) * nbin[0] + bin_of(i, 0);
    ibin[i] = b;
    next[i] = head[b];
    head[b] = i;
  }

  const double cutsq = cut * cut;
  for (int i = 0; i < nlocal; ++i) {
    const int bx = ibin[i] % nbin[0];
    const int by = (ibin[i] / nbin[0]) % nbin[1];
    const int bz = ibin[i] / (nbin[0] * nbin[1]);
    for (int cz = std::max(bz - 1, 0); cz <= std::min(bz + 1, nbin[2] - 1); ++cz)
      for (int cy = std::max(by - 1, 0); cy <= std::min(by + 1, nbin[1] - 1); ++cy)
        for (int cx = std::max(bx - 1, 0); cx <= std::min(bx + 1, nbin[0] - 1); ++cx)
          for (int j = head[(cz * nbin[1] + cy) * nbin[0] + cx]; j >= 0; j = next[j]) {
            if (j == i) continue;
            const double dx = x[i][0] - x[j][0];
            const double dy = x[i][1] - x[j][1];
            const double dz = x[i][2] - x[j][2];
            const double rsq = dx * dx + dy * dy + dz * dz;
            if (rsq < cutsq) visit(i, j, rsq);
          }
  }
}

}    // namespace granwave

#endif
