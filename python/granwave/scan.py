"""The linear frequency response of a static packing, scanned: compute
linear/response (inputs/in.response, the frozen lattice solved in the
frequency domain) at log-spaced frequencies and at scaled damping rates,
and per response map the localisation measures of Sec. IV (granwave.drive:
peaks of >= 2 beads above 3 x the local trend and the rule that calls a
map localised, their share of sum a^2, the irregularity, the IPR of the
amplitude and of its residual over the trend, the decline far/near), the
sharp phase shift of Sec. IV in the x phase (phase_shift: a straight
60-degree line of phase jumps with the phase stepping across it) and the
response at three fixed detector beads, as Liu and Nagel measured it.

  tools/scan STATIC [--fmin 10] [--fmax 1000] [--n 40] [--freqs LIST]
             [--damping LIST] [--modes N] [--against DIR ...] [--out DIR]
             [--title TEXT] [--jobs J] [--lmp PATH]

STATIC is a static equilibrium (inputs/in.static). Writes DIR/scan.md (a
table per damping), DIR/scan.json and DIR/scan_detectors.png,
DIR/scan_localisation.png; the maps are DIR/maps/*.dump. A scan that was
stopped continues: a map already in DIR made from the same restart, decks
and binary (DIR/made.json) is not made again. Progress: one line per map
with the time left. A map that fails ends the scan with its log's end (the
maps not started are not run); a value given twice is one map.

Per map also where the linear response stops being the drive's
(bond_swings): the fraction of the touching bonds that the response's
oscillation of their overlap opens once a cycle at the decks' 0.5 g, and
the drive (in g) at which 1 % and 10 % of them open. against_linear
measures a drive's lock-in window so against the linear response of its
starting state, and against_end against that of the state near its end
(tools/paper's report: its drives' linear references).

--modes N adds the modal density: with the first damping's maps, the N
normal modes nearest each frequency (compute linear/modes, the same frozen
lattice undamped), their density (N - 1) / (f_N - f_1) in modes per Hz and
the distance to the nearest mode.

--against DIR compares this scan with the scans of rearranged packings in
the DIRs (the same lattice sites: other poly seeds, jittered mono), at the
frequencies and dampings both have: per frequency the complex correlation
of the x response maps over the interior beads and the median factor by
which a bead's |a_x| changes, and per detector the correlation of
ln |a_x| over the frequencies. Writes DIR/against.md and .json and
DIR/against.png."""
import json
import os
import subprocess
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from itertools import islice

import numpy as np

from . import ROOT, cli, drive, io, pipeline
from .front import row_length
from .modes import read_table
from .io import write_json

INPUTS = os.path.join(ROOT, "inputs")
COLUMNS = {"c_lin[1]": "ax_amp", "c_lin[2]": "ax_phase", "c_lin[3]": "ay_amp",
           "c_lin[4]": "ay_phase"}
# (row, column) of the detector beads as fractions of the grid
DETECTORS = {"centre": (0.5, 0.5), "far": (0.5, 0.75), "upper near": (0.75, 0.25)}


def frequencies(fmin, fmax, n):
    """n log-spaced frequencies from fmin to fmax (Hz), each to 4 digits."""
    if not (0 < fmin < fmax) or n < 2:
        raise ValueError("needs 0 < fmin < fmax and n >= 2, not fmin %g, fmax %g, n %d"
                         % (fmin, fmax, n))
    return sorted({float("%.4g" % f) for f in np.geomspace(fmin, fmax, n)})


def map_name(dscale, freq):
    return "d%g_f%g" % (dscale, freq)


def map_dump(outdir, dscale, freq):
    """The response map of (dscale, freq) in a scan's directory OUTDIR"""
    return os.path.join(outdir, "maps", map_name(dscale, freq) + ".dump")


def response_grid(path, D, ids=None):
    """A response dump of in.response on the lattice grid [row, column]:
    id, x, y, diameter and the x, y acceleration amplitude and phase, and
    the state's step; a BadInput naming the file if a column is missing or
    the beads are not rows. ids: the grid's IDs (another grid's "id") to
    place the beads by, for a state whose beads left their lattice sites
    (a drive's end)."""
    step, d = io.read_dump(path)
    missing = [c for c in ("id", "x", "y", "diameter") + tuple(COLUMNS) if c not in d]
    if missing:
        raise io.BadInput("%s: no column %s (in.response's dumps have id x y diameter "
                          "c_lin[1..4])" % (path, " ".join(missing)))
    if ids is None:
        nx = row_length(d["y"], D)
        try:
            idx = io.lattice(d["x"], d["y"], nx)
        except ValueError as e:
            raise io.BadInput("%s: %s" % (path, e))
    else:
        # read_dump sorts by id
        if not np.array_equal(np.sort(ids, axis=None), d["id"]):
            raise io.BadInput("%s: other beads than the drive's" % path)
        idx = np.searchsorted(d["id"], ids)
    g = {k: d[k][idx] for k in ("id", "x", "y", "diameter")}
    g["step"] = step
    for column, name in COLUMNS.items():
        g[name] = d[column][idx]
    return g


def detectors(g):
    """The response of a grid at the DETECTORS beads: {name: row, column,
    amplitude, phase}."""
    nr, nc = g["ax_amp"].shape
    out = {}
    for name, (fr, fc) in DETECTORS.items():
        r, c = int(round(fr * (nr - 1))), int(round(fc * (nc - 1)))
        out[name] = dict(row=r, column=c, amplitude=float(g["ax_amp"][r, c]),
                         phase=float(g["ax_phase"][r, c]))
    return out


# a bond "near" a peak: its first bead within NEAR D of the peak's centre
NEAR = 5


def wall_amplitude(g):
    """The driven wall's acceleration amplitude |a_x| of a response grid or
    drive window (m/s^2): the median over its column 0."""
    return float(np.median(g["ax_amp"][:, 0]))


def bond_swings(g, freq, D):
    """Per lattice bond of a response grid's whole grid (walls and bottom row
    included): the atom IDs (id1, id2) and the flat grid index of the first
    bead (first), the static overlap (d_i + d_j)/2 -
    |r_j - r_i| of the map's positions (m; negative: a gap), the response's
    amplitude of its oscillation (m) and the wall acceleration (m/s^2) at
    which that amplitude reaches the overlap or the gap ("at": the bond
    opens or closes once a cycle from there on; inf if it does not move).
    The displacement u = -a / omega^2 is linear in the drive, whose
    amplitude is the driven wall's |a_x|."""
    i, j = drive.checked_pairs(g["x"], g["y"], D, 1, first_row=0)
    x, y, dia = g["x"].ravel(), g["y"].ravel(), g["diameter"].ravel()
    dx, dy = x[j] - x[i], y[j] - y[i]
    dist = np.hypot(dx, dy)
    w2 = (2 * np.pi * freq) ** 2
    ux = -(g["ax_amp"] * np.exp(1j * g["ax_phase"])).ravel() / w2
    uy = -(g["ay_amp"] * np.exp(1j * g["ay_phase"])).ravel() / w2
    out = dict(id1=g["id"].ravel()[i], id2=g["id"].ravel()[j], first=i,
               overlap=0.5 * (dia[i] + dia[j]) - dist,
               swing=np.abs((dx * (ux[j] - ux[i]) + dy * (uy[j] - uy[i])) / dist))
    wall = wall_amplitude(g)
    with np.errstate(divide="ignore"):
        out["at"] = np.where(out["swing"] > 0, wall * np.abs(out["overlap"]) / out["swing"],
                             np.inf)
    return out


def largest_move(g, h):
    """The largest distance of a bead's positions in two grids (m)."""
    return float(np.hypot(g["x"] - h["x"], g["y"] - h["y"]).max())


def linear_correlation(g, lin, D, state="starting"):
    """The complex correlation of a drive window's x map g with the linear
    response lin over the interior (1: the same map up to one complex
    factor); a BadInput unless both grids hold the same beads: the same IDs
    and diameters (to 1e-6) and, for the drive's "starting" state, the same
    positions (to within 1e-3 D; the packings of one size share their IDs,
    so the IDs alone do not tell another packing or state). For the "end"
    state, a state near the drive's end, the positions are where the drive
    took its beads and are not checked."""
    same = g["id"].shape == lin["id"].shape and (g["id"] == lin["id"]).all() and \
        np.allclose(g["diameter"], lin["diameter"], rtol=1e-6, atol=0) and \
        (state == "end" or largest_move(g, lin) < 1e-3 * D)
    if not same:
        raise io.BadInput("the drive's window and the linear response hold other beads or "
                          "diameters%s at the same lattice sites: not the drive's %s state" % (
                              "" if state == "end" else " or positions", state))
    return drive.complex_correlation(complex_x(lin), complex_x(g))


def against_end(g, lin, lin_end, D, amplitude, freq):
    """A drive's last window g (at freq) against the linear response lin_end
    of a state near the drive's end (its last restart), beside lin of its
    start: lin_end's complex correlation with g and with lin, the largest
    move of an interior bead between the two states, the largest
    displacement amplitude of an interior bead in g (its first harmonic,
    swing) and the drive's at the wall (amplitude, given; all in D), and
    lin_end's x peaks (on the lattice of the start). The restart is a
    snapshot: its beads are where their oscillation has them at that step,
    each up to about its own amplitude from its mean, so the move is the
    packing's own change, and lin_end the response of its changed state,
    only where the move is well above the swing. A drive that follows its
    state's change (a settling packing) correlates with lin_end where it
    does not with lin; a BadInput unless lin_end holds the same beads (IDs
    and diameters: any positions, where the drive took them; a surface bead
    may hop by a diameter)."""
    inner = drive.interior(np.hypot(g["ax_amp"], g["ay_amp"]))
    return dict(corr=linear_correlation(g, lin_end, D, "end"),
                corr_states=drive.complex_correlation(complex_x(lin), complex_x(lin_end)),
                moved=largest_move({k: drive.interior(lin[k]) for k in "xy"},
                                   {k: drive.interior(lin_end[k]) for k in "xy"}) / D,
                swing=float(inner.max()) / (2 * np.pi * freq) ** 2 / D,
                amplitude=amplitude / D,
                # on the lattice of the drive's start, as the drive's windows
                peaks=drive.peaks(lin_end["ax_amp"], lin["x"], lin["y"], D)["n_peaks"])


def against_linear(g, lin, freq, D, accel=None):
    """A drive's lock-in window g (on the lattice of the drive's start)
    against the linear response lin of its starting state (response_grid
    of the same beads): the complex correlation of the x maps over the
    interior (1: the same map up to one complex factor), the x peaks of
    both (Sec. IV's measure), and of the touching bonds the fraction that
    the drive's first harmonic swings beyond their static overlap against
    the fraction the linear response predicts at the drive's wall
    amplitude, and the median of a bond's swing in the drive over its
    predicted swing. The static overlaps are the linear response's (its
    dump has the positions to 12 digits, the drive's windows to 9 or, from
    map files, float32); a BadInput unless the grids hold the same beads
    (linear_correlation). Given the imposed wall acceleration accel, also
    near_peaks: opening_near_peaks of lin at accel, from the same bonds and
    peaks."""
    corr = linear_correlation(g, lin, D)
    bd, bl = bond_swings(g, freq, D), bond_swings(lin, freq, D)
    peaks_lin = drive.peaks(lin["ax_amp"], lin["x"], lin["y"], D)
    overlap = bl["overlap"]
    touching = overlap > 0
    # a touching bond the linear response does not swing (in a cluster with
    # no contact to the rest) has no ratio
    swinging = touching & (bl["swing"] > 0)
    wall, wall_lin = wall_amplitude(g), wall_amplitude(lin)
    out = dict(corr=corr, peaks_drive=drive.peaks(g["ax_amp"], g["x"], g["y"], D)["n_peaks"],
               peaks_linear=peaks_lin["n_peaks"],
               open_drive=float(np.mean(bd["swing"][touching] > overlap[touching])),
               open_linear=float(np.mean(bl["at"][touching] < wall)),
               swing_ratio=float(np.median(bd["swing"][swinging] /
                                           (bl["swing"][swinging] * wall / wall_lin))),
               touching=int(touching.sum()))
    if accel is not None:
        out["near_peaks"] = _opening_near(lin, bl, peaks_lin, accel, D)
    return out


def opening_near_peaks(lin, accel, freq, D):
    """Where the bonds that the linear response lin opens at the wall
    acceleration accel lie against its x peaks (Sec. IV's measure): the
    number of such touching bonds, the median distance (in D) of their
    first bead from the nearest peak and the fraction within NEAR D of one,
    beside the same for all touching bonds (nan without peaks or opening
    bonds): opening bonds gathered at the peaks mean the drive's
    nonlinearity strikes the localised features first."""
    return _opening_near(lin, bond_swings(lin, freq, D),
                         drive.peaks(lin["ax_amp"], lin["x"], lin["y"], D), accel, D)


def _opening_near(lin, b, p, accel, D):
    """opening_near_peaks from lin's bond_swings b and x peaks p."""
    touching = b["overlap"] > 0
    opens = touching & (b["at"] < accel)
    centres = [(q["row"], q["column"]) for q in p["peaks"]]
    out = dict(opening=int(opens.sum()), peaks=len(centres))
    if not centres or not opens.any():
        return dict(out, median_open=float("nan"), median_all=float("nan"),
                    near_open=float("nan"), near_all=float("nan"))
    first = b["first"]
    px = np.array([lin["x"][rc] for rc in centres])
    py = np.array([lin["y"][rc] for rc in centres])
    dist = np.min(np.hypot(lin["x"].ravel()[first][:, None] - px,
                           lin["y"].ravel()[first][:, None] - py), axis=1) / D
    return dict(out, median_open=float(np.median(dist[opens])),
                median_all=float(np.median(dist[touching])),
                near_open=float(np.mean(dist[opens] < NEAR)),
                near_all=float(np.mean(dist[touching] < NEAR)))


def bond_changes(g, freq, D):
    """Where the linear response stops being the drive's (bond_swings): the
    wall accelerations (m/s^2) of the first change of any bond and at which
    the first, 1 % and 10 % of the touching bonds open, their number and
    the fraction of them that open at the decks' drive (in.drive's accel),
    the number of gaps."""
    b = bond_swings(g, freq, D)
    touching = b["at"][b["overlap"] > 0]
    opens = np.sort(touching)

    def quantile(q):
        return float(opens[max(int(np.ceil(q * len(opens))), 1) - 1]) if len(opens) else \
            float("inf")
    return dict(first_change=float(b["at"].min()) if len(b["at"]) else float("inf"),
                first_open=quantile(0), open_1pct=quantile(0.01), open_10pct=quantile(0.1),
                open_at_drive=float(np.mean(touching < pipeline.DRIVE["accel"]))
                if len(touching) else 0.0, touching=len(touching),
                gaps=int((b["overlap"] <= 0).sum()))


def phase_shift(g, D):
    """Sec. IV's sharp phase shift in a response grid's x phase
    (drive.phase_jumps): the fraction of the pairs that jump, the longest
    line of jumps (length in D, angle in degrees; None without one) and
    where a shift the paper's way (drive.is_shift: a straight 60-degree line
    of >= 1/4 of the height, the phase stepping across it) lies: "right"
    (the paper's, drive.rule_phase_line), "left" or "none"."""
    nr, nc = g["x"].shape
    width, height = (nc - 1) * D, (nr - 1) * drive.ROW * D
    j = drive.phase_jumps(g, D)
    ln = j["line"]
    where = "none" if not drive.is_shift(j, height) else \
        "right" if drive.rule_phase_line(j, width, height)[0] == drive.AGREES else "left"
    return dict(jump_fraction=j["fraction"], noisy=j["noisy"], shift=where, step=j["step"],
                line=None if ln is None else dict(length=ln["length"] / D, angle=ln["angle"],
                                                  spread=ln["spread"]))


def measures(g, D):
    """The localisation measures, the x phase's sharp shift and the
    detectors of one response grid."""
    p = drive.peaks(g["ax_amp"], g["x"], g["y"], D)
    verdict, why = drive.rule_localised(p)
    return dict(n_peaks=p["n_peaks"], peak_share=p["share"], irregularity=p["irregularity"],
                ipr=p["ipr"], residual_ipr=p["residual_ipr"],
                far_near=drive.decline(g["ax_amp"])["far_near"], detectors=detectors(g),
                localised=verdict == drive.AGREES, rule=why, phase=phase_shift(g, D))


def modal_density(path, freq):
    """Of the modes in one in.response modes table (compute linear/modes, the
    N nearest freq): their density (N - 1) / (f_max - f_min) in modes per
    Hz, the nearest mode's frequency and participation ratio."""
    f, pr = read_table(path)
    if len(f) < 2 or f.max() <= f.min():
        raise io.BadInput("%s: needs at least two distinct modes for a density, not %d"
                          % (path, len(f)))
    k = int(np.argmin(np.abs(f - freq)))
    return dict(density=float((len(f) - 1) / (f.max() - f.min())), nearest=float(f[k]),
                nearest_pr=float(pr[k]), n=len(f))


def complex_x(g):
    """a_x e^{i phi_x} over the interior beads"""
    return drive.interior(g["ax_amp"] * np.exp(1j * g["ax_phase"]))


def rearranged(g, h):
    """How a rearrangement changes a response map: the complex correlation
    |<a, b>| / (|a| |b|) of the x maps over the interior (1: the same map up
    to a factor) and the median over the interior beads of |ln(|b| / |a|)|
    (a bead's typical change, as a factor e^m)."""
    a, b = complex_x(g), complex_x(h)
    if a.shape != b.shape:
        raise io.BadInput("the maps compared have %s and %s interior beads: not the same "
                          "lattice" % (a.shape, b.shape))
    ok = (np.abs(a) > 0) & (np.abs(b) > 0)
    change = np.median(np.abs(np.log(np.abs(b[ok]) / np.abs(a[ok])))) if ok.any() else np.nan
    return dict(correlation=drive.complex_correlation(a, b), median_log_change=float(change))


def detector_correlation(ours, theirs):
    """Per detector, the correlation over frequency of ln |a_x| of two scans
    of one damping: OURS, THEIRS lists of {detector: |a_x|} sorted by
    frequency (nan with fewer than 3 frequencies)."""
    out = {}
    for name in DETECTORS:
        a = np.log([r[name] for r in ours])
        b = np.log([r[name] for r in theirs])
        out[name] = float(np.corrcoef(a, b)[0, 1]) if len(a) > 2 else float("nan")
    return out


class Scan:
    """The maps of one static restart in DIR, made with LMP."""

    def __init__(self, restart, outdir, lmp, jobs, nmodes=0, modes_dscale=None):
        self.restart, self.outdir, self.lmp, self.jobs = restart, outdir, lmp, jobs
        # the maps of damping modes_dscale carry the nmodes modes nearest their frequency
        self.nmodes, self.modes_dscale = nmodes, modes_dscale
        os.makedirs(os.path.join(outdir, "maps"), exist_ok=True)
        self.made_path = os.path.join(outdir, "made.json")
        self.made = io.read_json(self.made_path, pipeline.MADE_REMEDY) \
            if os.path.exists(self.made_path) else {}
        # what every map is made from
        self.source = dict(restart=pipeline.file_hash(restart), binary=pipeline.file_hash(lmp),
                           decks={d: pipeline.file_hash(os.path.join(INPUTS, d))
                                  for d in pipeline.deck_files(INPUTS, "in.response")})

    def dump(self, dscale, freq):
        return map_dump(self.outdir, dscale, freq)

    def modes(self, name):
        return os.path.join(self.outdir, "maps", name + ".modes.txt")

    def nmodes_of(self, dscale):
        return self.nmodes if dscale == self.modes_dscale else 0

    def source_of(self, dscale):
        n = self.nmodes_of(dscale)
        return dict(self.source, nmodes=n) if n else self.source

    def done(self, dscale, freq):
        name = map_name(dscale, freq)
        return self.made.get(name) == self.source_of(dscale) and os.path.exists(
            self.dump(dscale, freq))

    def make(self, dscale, freq):
        name = map_name(dscale, freq)
        log = os.path.join(self.outdir, "maps", name + ".log")
        cmd = pipeline.lammps_command(self.lmp, os.path.join(INPUTS, "in.response"), log,
                                      {"inputs": INPUTS, "in": os.path.abspath(self.restart),
                                       "freq": freq, "dscale": dscale,
                                       "nmodes": self.nmodes_of(dscale),
                                       "modesout": self.modes(name),
                                       "out": self.dump(dscale, freq)})
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            tail = open(log).read()[-1500:] if os.path.exists(log) else proc.stdout[-1500:]
            raise RuntimeError("in.response at %g Hz, damping x %g failed (exit %d); the end "
                               "of %s:\n%s" % (freq, dscale, proc.returncode, log, tail))
        return dscale, name

    def run(self, points):
        """Make the maps of (dscale, freq) POINTS not made yet, JOBS at a time."""
        todo = [(d, f) for d, f in points if not self.done(d, f)]
        print("scan: %d maps, %d to make, %d reused from %s" % (len(points), len(todo),
                                                              len(points) - len(todo),
                                                              self.outdir), flush=True)
        start = time.time()
        # JOBS maps at a time, the next one started as one is made: the
        # first failure ends the scan (the ones running finish; a rerun
        # makes the rest)
        waiting = iter(todo)
        with ThreadPoolExecutor(self.jobs) as pool:
            running = {pool.submit(self.make, d, f) for d, f in islice(waiting, self.jobs)}
            k = 0
            while running:
                finished, running = wait(running, return_when=FIRST_COMPLETED)
                for fut in finished:
                    dscale, name = fut.result()
                    self.made[name] = self.source_of(dscale)
                    with open(self.made_path + ".part", "w") as out:
                        json.dump(self.made, out, indent=1)
                    os.replace(self.made_path + ".part", self.made_path)
                    k += 1
                    spent = time.time() - start
                    print("  [%d/%d] %s  %.0f s, about %.0f s left" % (
                        k, len(todo), name, spent, spent / k * (len(todo) - k)), flush=True)
                    running |= {pool.submit(self.make, d, f) for d, f in islice(waiting, 1)}


def table(results, dscale):
    """The markdown table of one damping's frequencies."""
    names = list(DETECTORS)
    out = ["### Damping x %g" % dscale, "",
           "| f (Hz) | peaks | peak share | irregularity | IPR | residual IPR | far/near | "
           + " | ".join("|a_x| %s" % n for n in names) + " | localised | x-phase jumps | "
           "longest jump line (D, deg) | 60-deg phase shift | touching bonds open at %g g | "
           "1 %% open at (g) | 10 %% open at (g) |" % (pipeline.DRIVE["accel"] / pipeline.G),
           "|---" * (14 + len(names)) + "|"]
    for r in sorted((r for r in results if r["dscale"] == dscale), key=lambda r: r["freq"]):
        m, b = r["measures"], r["bonds"]
        ph = m["phase"]
        line = "noise" if ph["noisy"] else "-" if ph["line"] is None else "%.3g, %.3g" % (
            ph["line"]["length"], ph["line"]["angle"])
        out.append("| %g | %d | %.3g | %.3g | %.3g | %.3g | %.3g | %s | %s | %.3g | %s | %s | "
                   "%.3g | %.3g | %.3g |" % (
                       r["freq"], m["n_peaks"], m["peak_share"], m["irregularity"], m["ipr"],
                       m["residual_ipr"], m["far_near"],
                       " | ".join("%.3g" % m["detectors"][n]["amplitude"] for n in names),
                       "yes" if m["localised"] else "no", ph["jump_fraction"], line,
                       {"right": "right half (the paper's)", "left": "left half",
                        "none": "no"}[ph["shift"]], b["open_at_drive"],
                       b["open_1pct"] / pipeline.G, b["open_10pct"] / pipeline.G))
    return out


def modes_table(results):
    """The modal density beside the response (the maps that carry modes)."""
    out = ["### Modal density (compute linear/modes, undamped)", "",
           "| f (Hz) | modes | density (1/Hz) | nearest mode (Hz) | its participation ratio | "
           "peaks at this damping | residual IPR |", "|---" * 7 + "|"]
    for r in sorted((r for r in results if "modes" in r), key=lambda r: r["freq"]):
        m, q = r["modes"], r["measures"]
        out.append("| %g | %d | %.3g | %.6g | %.3g | %d | %.3g |" % (
            r["freq"], m["n"], m["density"], m["nearest"], m["nearest_pr"], q["n_peaks"],
            q["residual_ipr"]))
    return out


def _frequency_axis(ax, freqs):
    """Log frequencies over a decade or more; a narrower band (a scan near a
    mode) on a linear axis, whose log ticks would crowd into each other."""
    ax.set_xscale("log" if max(freqs) >= 10 * min(freqs) else "linear")
    ax.set_xlabel("f (Hz)")


def figures(results, outdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    dscales = sorted({r["dscale"] for r in results})
    fig, axes = plt.subplots(1, len(DETECTORS), figsize=(4 * len(DETECTORS), 3.2), squeeze=False)
    for ax, name in zip(axes[0], DETECTORS):
        for d in dscales:
            rs = sorted((r for r in results if r["dscale"] == d), key=lambda r: r["freq"])
            ax.loglog([r["freq"] for r in rs],
                      [r["measures"]["detectors"][name]["amplitude"] for r in rs],
                      ".-", label="damping x %g" % d)
        ax.set_title("detector %s" % name, fontsize=9)
        _frequency_axis(ax, [r["freq"] for r in results])
    axes[0][0].set_ylabel("|a_x| (m/s^2)")
    axes[0][0].legend(fontsize=7)
    fig.savefig(os.path.join(outdir, "scan_detectors.png"), dpi=110, bbox_inches="tight")
    plt.close(fig)
    withmodes = sorted((r for r in results if "modes" in r), key=lambda r: r["freq"])
    fig, axes = plt.subplots(1, 3 if withmodes else 2, figsize=(12 if withmodes else 8, 3.2))
    for d in dscales:
        rs = sorted((r for r in results if r["dscale"] == d), key=lambda r: r["freq"])
        f = [r["freq"] for r in rs]
        axes[0].semilogx(f, [r["measures"]["n_peaks"] for r in rs], ".-", label="x %g" % d)
        axes[1].semilogx(f, [r["measures"]["residual_ipr"] for r in rs], ".-")
    axes[0].axhline(3, color="grey", lw=0.8)
    axes[0].set_ylabel("peaks (localised: >= 3)")
    axes[1].set_ylabel("IPR of |a_x| over its trend")
    if withmodes:
        axes[2].loglog([r["freq"] for r in withmodes],
                       [r["modes"]["density"] for r in withmodes], "k.-")
        axes[2].set_ylabel("modal density (modes per Hz)")
    for ax in axes:
        _frequency_axis(ax, [r["freq"] for r in results])
    axes[0].legend(fontsize=7, title="damping")
    fig.savefig(os.path.join(outdir, "scan_localisation.png"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def measure(scan, points, D):
    """Every map's measures (measures, bond_changes, with the scan's modes
    its modal_density), one result per (damping, frequency) of points."""
    results = []
    for d, f in points:
        g = response_grid(scan.dump(d, f), D)
        results.append(dict(dscale=d, freq=f, measures=measures(g, D),
                            bonds=bond_changes(g, f, D)))
        if scan.nmodes_of(d):
            results[-1]["modes"] = modal_density(scan.modes(map_name(d, f)), f)
    return results


def write_scan(scan, results, title=None):
    """measure's results as DIR/scan.md, scan.json and the figures."""
    lines = ["# Linear frequency response of %s" % (title or scan.restart), "",
             "compute linear/response (inputs/in.response) of the static state, the left wall "
             "driven in x at 0.5 g; localisation of |a_x| as Sec. IV measures it "
             "(granwave.drive: peaks of >= 2 beads above %g x the local trend; localised: >= 3 "
             "peaks); detectors at (row, column) %s of the grid." % (
                 drive.PEAK, ", ".join("%s %s" % (n, (r["row"], r["column"])) for n, r in
                                       results[0]["measures"]["detectors"].items())), ""]
    for d in sorted({r["dscale"] for r in results}):
        lines += table(results, d) + [""]
    if any("modes" in r for r in results):
        lines += modes_table(results) + [""]
    with open(os.path.join(scan.outdir, "scan.md"), "w") as out:
        out.write("\n".join(lines))
    write_json(os.path.join(scan.outdir, "scan.json"), results)
    figures(results, scan.outdir)


def _their(rows, other, d):
    """OTHER's rows at damping scale d, by frequency."""
    return sorted((r for r in rows if r["other"] == other and r["dscale"] == d),
                  key=lambda r: r["freq"])


def _ours(results, theirs):
    """This scan's results at the points of theirs (_their's), by frequency."""
    compared = {(r["dscale"], r["freq"]) for r in theirs}
    return sorted((r for r in results if (r["dscale"], r["freq"]) in compared),
                  key=lambda r: r["freq"])


def _amplitudes(dets):
    """{detector: |a_x|} of detectors' (or a result's measures') detectors."""
    return {n: v["amplitude"] for n, v in dets.items()}


def compare(scan, results, others, D):
    """This scan against the scans of rearranged packings in OTHERS (their
    maps of the same points): a row per other and point (rearranged, and
    the other's detectors) and per other and damping the detectors'
    correlation over frequency (detector_correlation)."""
    rows, grids = [], {}
    for other in others:
        common = [(r["dscale"], r["freq"]) for r in results
                  if os.path.exists(map_dump(other, r["dscale"], r["freq"]))]
        if not common:
            raise io.BadInput("%s: no map at this scan's frequencies and dampings (scan it "
                              "with the same --freqs and --damping)" % other)
        for d, f in common:
            if (d, f) not in grids:
                grids[(d, f)] = response_grid(scan.dump(d, f), D)
            h = response_grid(map_dump(other, d, f), D)
            rows.append(dict(other=other, dscale=d, freq=f,
                             detectors=_amplitudes(detectors(h)),
                             **rearranged(grids[(d, f)], h)))
    summary = []
    for other in others:
        for d in sorted({r["dscale"] for r in rows if r["other"] == other}):
            theirs = _their(rows, other, d)
            ours = [_amplitudes(r["measures"]["detectors"]) for r in _ours(results, theirs)]
            det = detector_correlation(ours, [r["detectors"] for r in theirs])
            summary.append(dict(other=other, dscale=d, detector_correlation=det))
    return rows, summary


def write_against(scan, results, rows, summary, title=None):
    """compare's rows and summary as DIR/against.md, .json and .png."""
    lines = ["# %s against rearranged packings" % (title or scan.restart), "",
             "Per frequency: the complex correlation of the x response maps over the interior "
             "beads (1: the same map) and the median over the beads of |ln(|a_x'| / |a_x|)| "
             "(a bead's typical change, as a factor e^m); per detector and damping the "
             "correlation of ln |a_x| over the frequencies.", ""]
    for s in summary:
        theirs = _their(rows, s["other"], s["dscale"])
        lines += ["### %s, damping x %g" % (s["other"], s["dscale"]), "",
                  "detectors' ln |a_x| correlated over frequency: " +
                  ", ".join("%s %.3f" % kv for kv in s["detector_correlation"].items()), "",
                  "| f (Hz) | map correlation | median bead change | " +
                  " | ".join("|a_x'| / |a_x| %s" % n for n in DETECTORS) + " |",
                  "|---" * (3 + len(DETECTORS)) + "|"]
        for o, t in zip(_ours(results, theirs), theirs):
            lines.append("| %g | %.4f | %.3g | %s |" % (
                t["freq"], t["correlation"], t["median_log_change"], " | ".join(
                    "%.3g" % (t["detectors"][n] / o["measures"]["detectors"][n]["amplitude"])
                    for n in DETECTORS)))
        lines.append("")
    with open(os.path.join(scan.outdir, "against.md"), "w") as out:
        out.write("\n".join(lines))
    write_json(os.path.join(scan.outdir, "against.json"), dict(rows=rows, summary=summary))
    against_figure(rows, summary, scan.outdir)


def against_figure(rows, summary, outdir):
    """DIR/against.png: compare's map correlation and median bead change
    against frequency, a line per other scan and damping."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.2))
    for s in summary:
        rs = _their(rows, s["other"], s["dscale"])
        label = "%s, x %g" % (os.path.basename(os.path.normpath(s["other"])), s["dscale"])
        f = [r["freq"] for r in rs]
        axes[0].plot(f, [r["correlation"] for r in rs], ".-", label=label)
        axes[1].plot(f, [r["median_log_change"] for r in rs], ".-")
    axes[0].set_ylabel("map correlation")
    axes[1].set_ylabel("median |ln(a'/a)| per bead")
    for ax in axes:
        _frequency_axis(ax, [r["freq"] for r in rows])
    axes[0].legend(fontsize=6)
    fig.savefig(os.path.join(outdir, "against.png"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def numbers(text):
    """argparse type: a comma-separated list of numbers > 0"""
    return [cli.positive(v) for v in text.split(",")]


def distinct(values):
    """values in their order without repeats, as their maps are named (%g):
    one map, one row each"""
    first = {}
    for v in values:
        first.setdefault("%g" % v, v)
    return list(first.values())


def main():
    ap = cli.parser(__doc__)
    ap.add_argument("restart", metavar="STATIC", help="a static equilibrium (in.static)")
    ap.add_argument("--fmin", type=cli.positive, default=10.0, help="lowest frequency (Hz)")
    ap.add_argument("--fmax", type=cli.positive, default=1000.0, help="highest frequency (Hz)")
    ap.add_argument("--n", type=cli.count, default=40, help="log-spaced frequencies (default 40)")
    ap.add_argument("--freqs", type=numbers, metavar="LIST",
                    help="these frequencies instead (Hz, comma-separated)")
    ap.add_argument("--damping", type=lambda t: [float(v) for v in t.split(",")], default=[1.0],
                    metavar="LIST", help="scales of gamma_n, gamma_s (comma-separated, >= 0; "
                    "default 1)")
    ap.add_argument("--modes", type=int, default=0, metavar="N",
                    help="the N modes nearest each frequency, with the first damping's maps: "
                    "the modal density (default 0: none; N >= 2)")
    ap.add_argument("--against", nargs="+", default=[], metavar="DIR",
                    help="scans of rearranged packings to compare with (same points)")
    ap.add_argument("--out", default="scan", metavar="DIR", help="output directory (default scan)")
    ap.add_argument("--title", metavar="TEXT",
                    help="what the tables' headings call the packing (default: STATIC's path)")
    ap.add_argument("--jobs", type=cli.count, default=2, help="LAMMPS runs at a time (default 2)")
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp_granwave"),
                    help="launcher (default build/lmp_granwave)")
    a = ap.parse_args()
    if any(not (d >= 0 and np.isfinite(d)) for d in a.damping):
        ap.error("--damping scales must be finite and >= 0")
    if a.modes == 1 or a.modes < 0:
        ap.error("--modes: N >= 2 modes make a density (0: none), not %d" % a.modes)
    for other in a.against:
        if not os.path.isdir(os.path.join(other, "maps")):
            ap.error("--against %s: not a scan's directory (no maps/)" % other)
    try:
        freqs = a.freqs or frequencies(a.fmin, a.fmax, a.n)
    except ValueError as e:
        ap.error(str(e))
    if not os.path.isfile(a.restart):
        raise io.BadInput("%s: no such restart file (make one with inputs/in.static)"
                          % a.restart)
    D = io.inputs_params("in.params")["D"]
    points = [(d, f) for d in distinct(a.damping) for f in distinct(freqs)]
    scan = Scan(a.restart, a.out, a.lmp, a.jobs, a.modes, a.damping[0])
    try:
        scan.run(points)
    except RuntimeError as e:
        raise io.BadInput(str(e))
    results = measure(scan, points, D)
    write_scan(scan, results, a.title)
    print("scan: %s" % os.path.join(a.out, "scan.md"))
    if a.against:
        write_against(scan, results, *compare(scan, results, a.against, D), a.title)
        print("scan: %s" % os.path.join(a.out, "against.md"))
    return 0
