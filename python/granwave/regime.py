#!/usr/bin/python3
"""The regime map of step pulses: the depth exponent b of the per-row front
velocity (v ~ h^b) against the pulse amplitude over the static overlap,
from a sweep of inputs/in.pulse runs on a static equilibrium (inputs/in.static).

  tools/regime.py run DIR --in EQUILIBRATED [--amplitudes A,A,...] [--frontat F]
                  [--lmp PATH] [--np N]
  tools/regime.py report DIR [DIR ...] [--figure PNG] [--json FILE]

run: inputs/in.static once (DIR/static.restart, kept if there), the bonds
of the static state once (DIR/network, compute contact/local), then for
each amplitude A (units of D) in.pulse twice, with the paper's front (the
most energetic bead of each row) and with the displacement front (the
leading bead displaced by F A D, in.pulse -var frontat F): DIR/A<A>_energy.*
and DIR/A<A>_displacement.*. report (one panel per DIR): per run, b and its standard error
over the rows below the surface where the front crossed the whole fit
window forwards (rows without samples, whose front did not pass 80 % of
the width, or with v <= 0 are counted; fewer than half with a front: none),
the mean front velocity, and A D over the mean static overlap of the loaded
inclined bonds (their smallest and largest row means too): the continuum
law b = 1/6 holds where the pulse is small against the static overlap;
the paper's flat profile is b near 0."""
import argparse
import glob
import json
import os
import re
import subprocess
import sys

import numpy as np

from . import ROOT
from . import analysis    
from . import io as granwave_io 
from . import cli 
from . import pipeline    

FRONTS = ("energy", "displacement")
AMPLITUDES = "1e-6,1e-5,1e-4,1e-3,0.003,0.01,0.02,0.04"


def lammps(lmp, np_, deck, cwd, log, **variables):
    """Run inputs/DECK in CWD (log file LOG) with -var NAME VALUE each; its screen output."""
    inputs = os.path.join(ROOT, "inputs")
    cmd = pipeline.lammps_command(lmp, os.path.join(inputs, deck), log,
                                  dict(dict(inputs=inputs, engine="granwave"), **variables), np_,
                                  screen=True)
    out = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if out.returncode:
        sys.exit("ERROR: %s failed:\n%s" % (" ".join(cmd), out.stdout[-3000:]))
    return out.stdout


def run(a):
    os.makedirs(a.dir, exist_ok=True)
    static = os.path.join(a.dir, "static.restart")
    if not os.path.exists(static):
        log = lammps(a.lmp, a.np, "in.static", a.dir, "static.log", out="static.restart",
                     **{"in": os.path.abspath(getattr(a, "in"))})
        print([line for line in log.splitlines() if line.startswith("static:")][-1])
    for k, amp in enumerate(a.amplitudes):
        for front in FRONTS:
            out = "A%g_%s" % (amp, front)
            extra = dict(network="yes") if k == 0 and front == "energy" else {}
            log = lammps(a.lmp, a.np, "in.pulse", a.dir, out + ".log", A=amp, out=out,
                         tmax=a.tmax, frontat=a.frontat if front == "displacement" else 0,
                         **{"in": "static.restart"}, **extra)
            if extra:
                for suffix in ("", ".dump"):
                    os.replace(os.path.join(a.dir, out + ".network" + suffix),
                               os.path.join(a.dir, "network" + suffix))
            # the deck's last word on the front: reached the far wall, or a
            # WARNING that it stopped at tmax before
            print("A = %g D, %s front: %s" % (amp, front, [
                line for line in log.splitlines()
                if line.startswith(("front reached", "WARNING: in.pulse stopped"))][-1]))


def overlaps(bonds, y_of_id, D):
    """Mean overlap of the loaded inclined bonds, and the smallest and largest
    of their means per row (row of the lower bead)."""
    angle, overlap = bonds[:, 4], bonds[:, 2]
    sel = ~analysis.horizontal(angle) & (overlap > 0)
    y = np.minimum(y_of_id[bonds[sel, 0].astype(int)], y_of_id[bonds[sel, 1].astype(int)])
    rows = np.round((y - y.min()) / (analysis.ROW * D)).astype(int)
    means = np.array([overlap[sel][rows == r].mean() for r in np.unique(rows)])
    return float(overlap[sel].mean()), float(means.min()), float(means.max())


def depth_exponent(row, v, samples, passed, D, nrows):
    """b, its error and the mean velocity over the rows below the surface whose
    front crossed the whole fit window forwards (samples, passed, v > 0);
    None if fewer than half of those rows have one; the number of rows
    without."""
    h = analysis.depth(nrows, D)[row]
    ok = (samples > 0) & passed & (v > 0) & analysis.fitted_rows(h)
    if ok.sum() < 0.5 * analysis.fitted_rows(h).sum() or ok.sum() < 3:
        return None, None, None, int((~ok & analysis.fitted_rows(h)).sum())
    b, err = analysis.power_law(h[ok], v[ok])
    return b, err, float(v[ok].mean()), int((~ok & analysis.fitted_rows(h)).sum())


def sweep(path):
    """The static overlaps and the runs of one sweep directory."""
    bonds = granwave_io.read_local(os.path.join(path, "network"))
    _, beads = granwave_io.read_dump(os.path.join(path, "network.dump"))
    D = float(np.mean(beads["diameter"]))
    y_of_id = np.zeros(int(beads["id"].max()) + 1)
    y_of_id[beads["id"].astype(int)] = beads["y"]
    mean_d, low_d, high_d = overlaps(bonds, y_of_id, D)
    runs = []
    for speed in sorted(glob.glob(os.path.join(path, "A*_*.speed"))):
        m = re.match(r"A([-+.0-9e]+)_(%s)\.speed$" % "|".join(FRONTS), os.path.basename(speed))
        if not m:
            print("WARNING: %s is not a run of the sweep (A<amplitude>_<front>.speed): left out"
                  % speed, file=sys.stderr)
            continue
        row, v, _, samples, passed = granwave_io.read_speed(speed)
        b, err, mean, missing = depth_exponent(row, v, samples, passed, D, len(row))
        runs.append(dict(A=float(m.group(1)), front=m.group(2),
                         ratio=float(m.group(1)) * D / mean_d, b=b, b_err=err, mean=mean,
                         rows_without_front=missing))
    if not runs:
        sys.exit("ERROR: no A*_*.speed in %s; run tools/regime.py run %s first" % (path, path))
    runs.sort(key=lambda r: (r["front"], r["A"]))
    return dict(overlap=dict(mean=mean_d, row_min=low_d, row_max=high_d), runs=runs)


def report(a):
    result = {}
    for path in a.dirs:
        name = os.path.basename(os.path.normpath(path))
        res = result[name] = sweep(path)
        o = res["overlap"]
        print("%s: static overlap of the loaded inclined bonds: mean %.4g m, row means %.4g ... "
              "%.4g m" % (name, o["mean"], o["row_min"], o["row_max"]))
        for r in res["runs"]:
            print("  A %8.2g D (A D / overlap %8.3g), %-12s front: %s" % (
                r["A"], r["ratio"], r["front"],
                "no front in %d rows" % r["rows_without_front"] if r["b"] is None else
                "b = %.4f +- %.4f, <v> = %.2f m/s, %d rows without front"
                % (r["b"], r["b_err"], r["mean"], r["rows_without_front"])))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(result, f, indent=1)
    if a.figure:
        figure(a.figure, result)
    return 0


def figure(path, result):
    """One panel per sweep: b against A D over the mean static overlap, both
    fronts; runs without a front as open markers at b = 0; shaded where A D
    equals a row's mean overlap."""
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(result), figsize=(6.0 * len(result), 4.2),
                             layout="constrained", squeeze=False, sharey=True)
    for ax, (name, res) in zip(axes[0], result.items()):
        runs, o = res["runs"], res["overlap"]
        for front, style in zip(FRONTS, ("C0o-", "C3s-")):
            sel = [r for r in runs if r["front"] == front and r["b"] is not None]
            if sel:
                ax.errorbar([r["ratio"] for r in sel], [r["b"] for r in sel],
                            yerr=[r["b_err"] for r in sel], fmt=style, ms=4, capsize=2,
                            label="%s front" % front)
            none = [r["ratio"] for r in runs if r["front"] == front and r["b"] is None]
            if none:
                ax.plot(none, [0] * len(none), marker=style[2], color=style[:2], mfc="none",
                        ms=8, ls="none", label="%s front: none crosses" % front)
        ax.axhline(1 / 6, color="0.4", ls="--", lw=0.8, label="continuum 1/6")
        ax.axhline(0, color="0.6", lw=0.6)
        ax.axvspan(o["row_min"] / o["mean"], o["row_max"] / o["mean"], color="0.9", zorder=0,
                   label="A D = a row's mean overlap")
        ax.set_xscale("log")
        ax.set_xlabel("A D / mean static overlap of the loaded inclined bonds")
        ax.set_title("%s (mean overlap %.3g m)" % (name, o["mean"]), fontsize=9)
        ax.legend(fontsize=7, loc="center right")
    axes[0][0].set_ylabel("depth exponent b of v ~ h^b")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def amplitudes(text):
    """argparse type of --amplitudes: a comma-separated list of step sizes,
    each a finite number > 0, checked before any run."""
    try:
        return [cli.positive(v) for v in text.split(",")]
    except argparse.ArgumentTypeError as e:
        raise argparse.ArgumentTypeError("%s (in %r)" % (e, text))


def fraction(text):
    """argparse type of --frontat: in (0, 1] (0 would be in.pulse's energy
    front, which the sweep runs anyway)."""
    value = cli.positive(text)
    if value > 1:
        raise argparse.ArgumentTypeError("%s must be at most 1 (a fraction of the step)" % text)
    return value


def main():
    ap = cli.parser(__doc__)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="the sweep's LAMMPS runs into DIR")
    r.add_argument("dir", metavar="DIR")
    r.add_argument("--in", required=True, metavar="RESTART", help="an equilibrated packing")
    r.add_argument("--amplitudes", type=amplitudes, default=amplitudes(AMPLITUDES),
                   help="step sizes in D, each > 0 (default %s)" % AMPLITUDES)
    r.add_argument("--frontat", type=fraction, default=0.5, metavar="F",
                   help="the displacement front's threshold in units of the step (default 0.5)")
    r.add_argument("--tmax", type=cli.positive, default=0.0234, help="longest pulse run (s)")
    r.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp_granwave"))
    r.add_argument("--np", type=cli.count, default=1, help="MPI ranks per run")
    p = sub.add_parser("report", help="b against A over the static overlap from DIRs")
    p.add_argument("dirs", nargs="+", metavar="DIR")
    p.add_argument("--figure", metavar="PNG")
    p.add_argument("--json", metavar="FILE")
    a = ap.parse_args()
    if a.cmd == "run":
        run(a)
        return 0
    return report(a)


if __name__ == "__main__":
    sys.exit(cli.run(main))
