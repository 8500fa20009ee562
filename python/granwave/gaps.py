#!/usr/bin/python3
"""Horizontal gaps between neighbours in each row of a packing: where a
packing opens along a slip line (doc/paper.md, "The 4 g packing at
256 x 256").

usage: tools/gaps.py [--nx NX] [--D 1e-3] [--every 50] DUMP
DUMP: a text dump with columns id x y (and diameter, else all beads are D),
e.g. from a restart file:
  lmp -in in.look, with  read_restart X.restart  and
  write_dump all custom X.dump id x y diameter modify format float %.10g
Prints, every EVERY rows, the row's largest gap x[j+1] - x[j] - (d[j] + d[j+1])/2
(m, negative = overlap), where it lies, and the largest over all rows."""

import sys

import numpy as np

from . import cli
from .io import lattice, read_dump


def row_gaps(d, nx, diameter):
    """gap[row, j] between beads j and j+1 of each row (m)."""
    idx = lattice(d["x"], d["y"], nx)
    x = d["x"][idx]
    dia = d["diameter"][idx] if "diameter" in d else np.full(x.shape, diameter)
    return idx, np.diff(x, axis=1) - 0.5 * (dia[:, 1:] + dia[:, :-1])


def main():
    ap = cli.parser(__doc__)
    ap.add_argument("dump", metavar="DUMP", help="text dump with id x y [diameter]")
    ap.add_argument("--nx", type=int, metavar="NX",
                    help="beads per row (default: the square root of the count, a square box)")
    ap.add_argument("--D", type=float, default=1e-3, metavar="M",
                    help="bead diameter when the dump has none (default 1e-3)")
    ap.add_argument("--every", type=int, default=50, metavar="N", help="print every N rows")
    a = ap.parse_args()
    if a.every < 1 or (a.nx is not None and a.nx < 1) or a.D <= 0:
        ap.error("--every and --nx must be at least 1 and --D positive")
    try:
        _, d = read_dump(a.dump)
    except (OSError, ValueError, UnicodeDecodeError) as e:
        sys.exit("ERROR: %s: not a text dump (%s)" % (a.dump, e))
    if not {"id", "x", "y"} <= set(d):
        sys.exit("ERROR: %s needs the columns id x y" % a.dump)
    nx = a.nx or int(round(np.sqrt(len(d["x"]))))
    try:
        idx, gap = row_gaps(d, nx, a.D)
    except ValueError as e:
        sys.exit("ERROR: %s; give --nx" % e)
    for r in range(0, len(gap), a.every):
        j = int(np.argmax(gap[r]))
        print("row %4d  largest gap %10.3e m at x = %.5f m" % (r, gap[r, j], d["x"][idx[r, j]]))
    r, j = np.unravel_index(np.argmax(gap), gap.shape)
    print("largest  %10.3e m in row %d at x = %.5f m" % (gap[r, j], r, d["x"][idx[r, j]]))


if __name__ == "__main__":
    main()
