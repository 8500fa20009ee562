#!/usr/bin/python3
"""Time-domain lock-in against the linear response of the state the drive
starts from, per component, from a dump of inputs/in.linear (columns
f_lock[1..4] and f_lin0[1..4], compute linear/response at step 0 kept by
fix store/state; last snapshot): the complex accelerations a e^{i phi} of
both, over the beads
that move in that component, their complex correlation |<L, T>| / (|L| |T|)
(1: the same map up to one complex factor), the phase of that factor, and
the largest difference over the largest linear amplitude.

  tools/linear_compare.py DUMP [DUMP ...]
  tools/linear_compare.py DUMP --bonds 'DUMP.bonds.*' [--figure PNG]

One line per dump and component. With --bonds (the local dumps of
in.linear -var bondsevery N, one drive cycle): how many bonds stay closed,
open and close, stay open; per bead the number of its bonds that open and
close, its Pearson correlation with the bead's difference |T - L| (x and y
together); --figure draws the two maps side by side at the beads'
positions."""
import glob
import sys

import numpy as np

from . import cli, drive
from . import io as granwave_io

# in.linear's columns of the linear response at step 0 (LINEAR % 1 ... % 4)
LINEAR = "f_lin0[%d]"


def compare(columns):
    """{component: (correlation, phase of the factor, largest difference, beads)}"""
    out = {}
    for comp, k in (("x", 1), ("y", 3)):
        amp_lin = columns[LINEAR % k]
        ok = amp_lin > 0
        t = columns["f_lock[%d]" % k][ok] * np.exp(1j * columns["f_lock[%d]" % (k + 1)][ok])
        lin = amp_lin[ok] * np.exp(1j * columns[LINEAR % (k + 1)][ok])
        out[comp] = (drive.complex_correlation(lin, t), float(np.angle(np.vdot(lin, t))),
                     float(np.max(np.abs(t - lin)) / np.max(np.abs(lin))), int(ok.sum()))
    return out


def clapping(paths, nbeads):
    """(closed, open-and-close, open) bond counts over the dumps of one
    cycle, and per bead (index id - 1) the number of its bonds that open and
    close."""
    overlaps = None
    for path in sorted(paths):
        d = granwave_io.read_local(path)
        d = d[np.lexsort((d[:, 1], d[:, 0]))]
        if overlaps is None:
            ids, overlaps = d[:, :2].astype(int), [d[:, 2]]
        elif len(d) != len(ids) or (d[:, :2].astype(int) != ids).any():
            sys.exit("ERROR: %s lists other bonds than %s" % (path, sorted(paths)[0]))
        else:
            overlaps.append(d[:, 2])
    ov = np.array(overlaps)
    claps = (ov.min(0) <= 0) & (ov.max(0) > 0)
    per_bead = np.zeros(nbeads)
    for k in (0, 1):
        np.add.at(per_bead, ids[claps, k] - 1, 1)
    return int((ov.min(0) > 0).sum()), int(claps.sum()), int((ov.max(0) <= 0).sum()), per_bead


def difference_per_bead(columns):
    """|T - L| per bead, x and y together (held components count 0)."""
    total = np.zeros(len(columns["id"]))
    for k in (1, 3):
        t = columns["f_lock[%d]" % k] * np.exp(1j * columns["f_lock[%d]" % (k + 1)])
        lin = columns[LINEAR % k] * np.exp(1j * columns[LINEAR % (k + 1)])
        total += np.where(columns[LINEAR % k] > 0, np.abs(t - lin) ** 2, 0.0)
    return np.sqrt(total)


def figure(path, columns, diff, per_bead):
    from . import figures
    from matplotlib.colors import Normalize
    import matplotlib.pyplot as plt
    g = {"x": columns["x"], "y": columns["y"], "diameter": columns["diameter"]}
    fig, axes = plt.subplots(1, 2, figsize=(13.5, 4.2), layout="constrained")
    figures.bead_map(axes[0], fig, g, diff, "|a_lock-in - a_linear| (m/s^2)", "magma",
                      Normalize(0, diff.max()))
    axes[0].set_title("lock-in minus linear response", fontsize=9)
    figures.bead_map(axes[1], fig, g, per_bead, "bonds that open and close", "Blues",
                      Normalize(0, max(per_bead.max(), 1)))
    axes[1].set_title("contacts that open and close during one drive cycle", fontsize=9)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def main():
    ap = cli.parser(__doc__)
    ap.add_argument("dumps", nargs="+", metavar="DUMP")
    ap.add_argument("--bonds", metavar="GLOB", help="the local dumps of one drive cycle")
    ap.add_argument("--figure", metavar="PNG", help="with --bonds: the difference and the "
                    "opening contacts, per bead")
    args = ap.parse_args()
    if (args.bonds or args.figure) and len(args.dumps) != 1:
        ap.error("--bonds and --figure take one DUMP")
    if args.figure and not args.bonds:
        ap.error("--figure needs --bonds")
    for path in args.dumps:
        _, columns = granwave_io.read_dump(path)
        if "c_lin[1]" in columns and LINEAR % 1 not in columns:
            sys.exit("ERROR: %s has c_lin columns, the linear response of the driven state at "
                     "its last step (in.linear before 2026-12-22), not f_lin0, that of the state "
                     "the drive starts from: run inputs/in.linear again" % path)
        missing = [c for c in ("f_lock[1]", LINEAR % 1) if c not in columns]
        if missing:
            sys.exit("ERROR: %s has no column %s: a dump of inputs/in.linear?" % (path, missing[0]))
        for comp, (corr, phase, diff, n) in compare(columns).items():
            print("%s %s: correlation %.6f, phase %+.2e rad, largest difference %.3g, %d beads"
                  % (path, comp, corr, phase, diff, n))
        if args.bonds:
            paths = glob.glob(args.bonds)
            if not paths:
                sys.exit("ERROR: no file matches %s" % args.bonds)
            closed, claps, open_, per_bead = clapping(paths, int(columns["id"].max()))
            per_bead = per_bead[columns["id"].astype(int) - 1]
            diff = difference_per_bead(columns)
            r = float(np.corrcoef(diff, per_bead)[0, 1]) if per_bead.std() > 0 else 0.0
            print("%s bonds over %d dumps: %d stay closed, %d open and close, %d stay open; "
                  "per bead, difference against opening bonds: correlation %.3f"
                  % (path, len(paths), closed, claps, open_, r))
            if args.figure:
                figure(args.figure, columns, diff, per_bead)
    return 0


if __name__ == "__main__":
    sys.exit(cli.run(main))
