#!/usr/bin/python3
"""Time-domain lock-in against the linear response, per component, from a
dump of inputs/in.linear (columns f_lock[1..4] and c_lin[1..4], last
snapshot): the complex accelerations a e^{i phi} of both, over the beads
that move in that component, their complex correlation |<L, T>| / (|L| |T|)
(1: the same map up to one complex factor), the phase of that factor, and
the largest difference over the largest linear amplitude.

  tools/linear_compare.py DUMP [DUMP ...]

One line per dump and component."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import granwave_io  # noqa: E402


def compare(columns):
    """{component: (correlation, phase of the factor, largest difference, beads)}"""
    out = {}
    for comp, k in (("x", 1), ("y", 3)):
        amp_lin = columns["c_lin[%d]" % k]
        ok = amp_lin > 0
        t = columns["f_lock[%d]" % k][ok] * np.exp(1j * columns["f_lock[%d]" % (k + 1)][ok])
        lin = amp_lin[ok] * np.exp(1j * columns["c_lin[%d]" % (k + 1)][ok])
        inner = np.vdot(lin, t)
        corr = abs(inner) / np.sqrt(np.vdot(lin, lin).real * np.vdot(t, t).real)
        out[comp] = (float(corr), float(np.angle(inner)),
                     float(np.max(np.abs(t - lin)) / np.max(np.abs(lin))), int(ok.sum()))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("dumps", nargs="+", metavar="DUMP")
    args = ap.parse_args()
    for path in args.dumps:
        _, columns = granwave_io.read_dump(path)
        missing = [c for c in ("f_lock[1]", "c_lin[1]") if c not in columns]
        if missing:
            sys.exit("ERROR: %s has no column %s: a dump of inputs/in.linear?" % (path, missing[0]))
        for comp, (corr, phase, diff, n) in compare(columns).items():
            print("%s %s: correlation %.6f, phase %+.2e rad, largest difference %.3g, %d beads"
                  % (path, comp, corr, phase, diff, n))
    return 0


if __name__ == "__main__":
    sys.exit(main())
