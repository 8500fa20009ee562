#!/usr/bin/python3
"""tools/scan (granwave.scan), the linear frequency response scanned.

Planted maps on the real geometry (odd rows offset by D/2, the driven wall
at 0.5 g, the far wall held in x): a smooth standing-wave response is not
localised (0 peaks), the same with four planted spots of two beads at 5 x
is (4 peaks), and the detectors read back the planted values; a pi step
of the x phase across a 60-degree line is the paper's sharp shift in the
right half and not in the left, a travelling wave or noise has none; the
frequency grid at its edges; the rearrangement measures (a map against
itself, against itself scaled by 2, against the same with its spots moved);
where the response opens bonds (bond_swings, bond_changes: a rigid
translation opens none, a uniform strain the horizontal bonds at the
planted threshold and the inclined ones at 4 x, gaps close there; the
first bonds to open lie at the planted spots, opening_near_peaks).
Then on a static 16 x 8 packing: inputs/in.response equals compute
linear/response of the same state by another deck
(tests/decks/linear_state.lmp) to the dump's digits, serial and np 2;
without damping (dscale 0) every phase is 0 or pi; tools/scan writes its
table and makes nothing again when rerun; --modes gives the density of
inputs/in.modes' modes near the same frequency; in.static -var jitter
finds an equilibrium again, and --against compares a scan with the
jittered packing's and with itself (correlation 1); Y x 8 is the same
response at twice the frequency with twice the damping (Hertz contacts
under a fixed weight: stiffness ~ Y^(2/3), so omega ~ Y^(1/3)), to the
static overlaps' change of the geometry; the bonds' overlaps in the time
domain swing as bond_swings predicts, to 5 % at half the first change, and
at 3 x the acceleration where 10 % open, only bonds predicted to open do;
a drive from the static state is its linear response at 1e-5 g
(scan.against_linear) and not at 0.5 g; the state of its last restart
(scan.against_end, in.response on the drive's restart) is the start
displaced by the oscillation, each bead at most about its own amplitude
(within 1.5 x the largest interior amplitude), at 0.5 g with another
response; a map that fails ends tools/scan at once.

usage: check_scan.py INPUTS_DIR   (GRANWAVE_LMP, GRANWAVE_MPIRUN as deckcheck)"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

import deckcheck as dc
from granwave import io, report, scan

inputs = sys.argv[1]
D = 1e-3
NR, NC = 24, 40


def planted_dump(path, amp, diameter=D, phase=None):
    """a response dump of in.response's columns for the amplitude grid AMP
    and the x phase grid PHASE (default pi: in phase with the wall's
    displacement), beads of DIAMETER"""
    r, c = np.mgrid[0:NR, 0:NC]
    x = (c + 0.5 * (r % 2)) * D
    y = r * io.ROW * D
    phase = np.full(amp.shape, np.pi) if phase is None else phase
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff pp\n"
                "-1 1\n-1 1\n-1 1\nITEM: ATOMS id x y diameter c_lin[1] c_lin[2] c_lin[3] "
                "c_lin[4]\n" % (NR * NC))
        for k, (xi, yi, a, ph) in enumerate(zip(x.ravel(), y.ravel(), amp.ravel(),
                                                 phase.ravel())):
            f.write("%d %.12g %.12g %.12g %.12g %.12g 0 0\n" % (k + 1, xi, yi, diameter, a, ph))


def check_planted_phase(tmp, amp):
    """scan.phase_shift on planted x phases over the smooth amplitude AMP: a
    wave travelling at 30 m/s at 150 Hz (its phase turning by 1.9 degrees
    per bead) has no shift; a pi step across a line at 60 degrees through
    the right half is the paper's shift, the same line through the left
    half is a shift on the wrong side; 0.3 rad of noise on the step keeps
    it; a phase of pure noise is noise, no line looked for."""
    r, c = np.mgrid[0:NR, 0:NC]
    x, y = (c + 0.5 * (r % 2)) * D, r * io.ROW * D
    rng = np.random.default_rng(5)
    t = np.radians(60)

    def step(x0):
        return np.where((x - x0) * np.sin(t) - (y - 0.5 * y.max()) * np.cos(t) > 0, np.pi, 0.0)
    cases = {"wave": (2 * np.pi * 150 * x / 30, "none"), "right": (step(28 * D), "right"),
             "left": (step(11 * D), "left"),
             "right, noisy": (step(28 * D) + rng.normal(0, 0.3, x.shape), "right"),
             "noise": (rng.uniform(-np.pi, np.pi, x.shape), "none")}
    for name, (phase, want) in cases.items():
        path = os.path.join(tmp, "phase.dump")
        planted_dump(path, amp, phase=phase)
        ph = scan.measures(scan.response_grid(path, D), D)["phase"]
        print("planted x phase %s: %s" % (name, ph))
        assert ph["shift"] == want, (name, ph)
        assert ph["noisy"] == (name == "noise"), (name, ph)
        if want != "none":
            assert abs(abs(ph["line"]["angle"]) - 60) < 5 and ph["step"] > 2.5, (name, ph)


def check_planted(tmp):
    r, c = np.mgrid[0:NR, 0:NC]
    smooth = 2.0 + np.cos(np.pi * c / NC) * (1 - 0.3 * r / NR)
    smooth[:, 0] = 4.905          # the driven wall
    smooth[:, -1] = 0.0           # the far wall holds x
    spots = smooth.copy()
    for row, col in ((5, 8), (9, 25), (16, 12), (19, 30)):
        spots[row, col:col + 2] *= 5
    results = {}
    for name, amp in (("smooth", smooth), ("spots", spots)):
        path = os.path.join(tmp, name + ".dump")
        planted_dump(path, amp)
        m = scan.measures(scan.response_grid(path, D), D)
        results[name] = m
        print("planted %s: %d peaks, residual IPR %.3g, localised %s" % (
            name, m["n_peaks"], m["residual_ipr"], m["localised"]))
        for det in m["detectors"].values():
            assert abs(det["amplitude"] - amp[det["row"], det["column"]]) < 1e-11, (name, det)
    assert results["smooth"]["n_peaks"] == 0 and not results["smooth"]["localised"]
    assert results["spots"]["n_peaks"] == 4 and results["spots"]["localised"]
    assert results["spots"]["residual_ipr"] > results["smooth"]["residual_ipr"]

    # where the first bonds to open lie (the beads overlapping by 1e-4 D): at
    # the four spots when there are any (the 30 first within 5 D of one,
    # against 38 % of all touching bonds); nowhere to measure without peaks
    for name, amp in (("smooth", smooth), ("spots", spots)):
        path = os.path.join(tmp, name + "_touching.dump")
        planted_dump(path, amp, D * (1 + 1e-4))
        g = scan.response_grid(path, D)
        b = scan.bond_swings(g, 150.0, D)
        first = np.sort(b["at"][b["overlap"] > 0])[29]
        near = scan.opening_near_peaks(g, first * (1 + 1e-9), 150.0, D)
        print("planted %s: bonds opening first against the peaks: %s" % (name, near))
        # the report's way, from against_linear's own bonds and peaks
        assert repr(scan.against_linear(g, g, 150.0, D, first * (1 + 1e-9))["near_peaks"]) == \
            repr(near)
        assert near["opening"] == 30
        if name == "smooth":
            assert near["peaks"] == 0 and np.isnan(near["median_open"])
        else:
            assert near["peaks"] == 4 and near["near_open"] == 1 and near["median_open"] < 1.5
            assert near["near_all"] < 0.5 and near["median_all"] > 4

    # rearrangement measures on the same grids
    g = scan.response_grid(os.path.join(tmp, "smooth.dump"), D)
    h = scan.response_grid(os.path.join(tmp, "spots.dump"), D)
    same = scan.rearranged(g, g)
    twice = scan.rearranged(g, dict(g, ax_amp=2 * g["ax_amp"]))
    moved = scan.rearranged(h, dict(h, ax_amp=np.roll(h["ax_amp"], 7, axis=1)))
    print("rearranged: itself %.12f / %.3g, x 2 %.12f / %.6f, spots moved %.4f / %.3g"
          % (same["correlation"], same["median_log_change"], twice["correlation"],
             twice["median_log_change"], moved["correlation"], moved["median_log_change"]))
    assert abs(same["correlation"] - 1) < 1e-12 and same["median_log_change"] == 0
    assert abs(twice["correlation"] - 1) < 1e-12
    assert abs(twice["median_log_change"] - np.log(2)) < 1e-12
    assert moved["correlation"] < 0.99 and moved["median_log_change"] > 0.05
    amps = [{n: a for n in scan.DETECTORS} for a in (1.0, 3.0, 2.0, 5.0)]
    assert all(abs(c - 1) < 1e-12 for c in scan.detector_correlation(amps, amps).values())
    flipped = [{n: 1 / r[n] for n in r} for r in amps]
    assert all(abs(c + 1) < 1e-12 for c in scan.detector_correlation(amps, flipped).values())

    check_planted_bonds(tmp)
    check_planted_phase(tmp, smooth)

    assert scan.frequencies(10, 1000, 5) == [10.0, 31.62, 100.0, 316.2, 1000.0]
    for bad in ((100, 10, 5), (10, 1000, 1), (0, 10, 5)):
        try:
            scan.frequencies(*bad)
        except ValueError:
            continue
        raise AssertionError("frequencies%r accepted" % (bad,))


def check_planted_bonds(tmp):
    """bond_changes on planted responses: beads overlapping by 1e-4 D; a
    rigid translation moves no bond; a uniform x strain (a_x linear in x,
    0 at the far wall) swings each horizontal bond 4 times as much as an
    inclined one (n_x = 1/2 over half the x distance), so that at 150 Hz the
    horizontal ones open at the planted threshold and the inclined ones
    at 4 times it, beyond the decks' 0.5 g; with a gap of 1e-4 D instead
    no bond touches and the gaps close at the same accelerations."""
    r, c = np.mgrid[0:NR, 0:NC]
    x = (c + 0.5 * (r % 2)) * D
    L, F = (NC - 1) * D, 150.0
    strain = 4.905 * (1 - x / L)
    horizontal, inclined = NR * (NC - 1), 2 * (NR - 1) * NC - (NR - 1)
    for name, amp, dia in (("translation", np.full((NR, NC), 4.905), D * (1 + 1e-4)),
                           ("strain", strain, D * (1 + 1e-4)), ("gaps", strain, D * (1 - 1e-4))):
        path = os.path.join(tmp, "bonds_%s.dump" % name)
        planted_dump(path, amp, dia)
        g = scan.response_grid(path, D)
        b, changes = scan.bond_swings(g, F, D), scan.bond_changes(g, F, D)
        print("planted %s: %s" % (name, ", ".join("%s %.6g" % kv for kv in changes.items())))
        assert len(b["at"]) == horizontal + inclined
        if name == "translation":
            assert changes["first_change"] == np.inf and changes["open_at_drive"] == 0
            assert changes["touching"] == horizontal + inclined and changes["gaps"] == 0
            continue
        # the planted threshold: the wall's |a_x| (the median of column 0) x overlap / swing
        w2 = (2 * np.pi * F) ** 2
        at_h = np.median(strain[:, 0]) * 1e-4 * D / (4.905 * D / L / w2)
        flat = b["id2"] - b["id1"] == 1          # same row, next column
        assert flat.sum() == horizontal
        assert np.allclose(b["at"][flat], at_h, rtol=1e-6), (b["at"][flat].min(), at_h)
        assert np.allclose(b["at"][~flat], 4 * at_h, rtol=1e-6)
        assert at_h < 4.905 < 4 * at_h
        if name == "strain":
            for k in ("first_change", "first_open", "open_1pct", "open_10pct"):
                assert abs(changes[k] / at_h - 1) < 1e-6, (k, changes[k], at_h)
            assert changes["open_at_drive"] == horizontal / (horizontal + inclined)
        else:
            assert changes["touching"] == 0 and changes["gaps"] == horizontal + inclined
            assert abs(changes["first_change"] / at_h - 1) < 1e-6
            assert changes["open_1pct"] == np.inf and changes["open_at_drive"] == 0


def check_bonds_in_time(tmp):
    """bond_swings against the time domain (tests/decks/bond_swing.lmp: the
    left wall driven from the static state for 10 cycles at 150 Hz,
    contact/local every 50 steps of the last cycle): at half the
    acceleration where the first bond changes, every bond's overlap swings
    by the predicted amplitude to 5 % and none opens or closes; at 3 x the
    acceleration where 10 % of the touching bonds open, no bond predicted to
    hold to 3 x that opens, and at least 80 % of those predicted to open
    below a third of it do (the drive is not linear there: the prediction
    says where the linear response stops, not the nonlinear count)."""
    F = 150
    dc.run(os.path.join(inputs, "in.response"), tmp, 1, inputs=inputs, freq=F, out="bresp.dump",
           **{"in": "static.restart"})
    g = scan.response_grid(os.path.join(tmp, "bresp.dump"), D)
    b, changes = scan.bond_swings(g, F, D), scan.bond_changes(g, F, D)
    key = {(min(i, j), max(i, j)): k for k, (i, j) in
           enumerate(zip(b["id1"].astype(int), b["id2"].astype(int)))}
    wall = scan.wall_amplitude(g)
    touching = b["overlap"] > 0
    for A in (0.5 * changes["first_change"], 3 * changes["open_10pct"]):
        out = os.path.join(tmp, "swing%g" % A)
        os.makedirs(out)
        dc.run("bond_swing.lmp", out, 1, inputs=inputs, accel=A, freq=F, cycles=10, every=50,
               out="sw", **{"in": os.path.join(tmp, "static.restart")})
        files = sorted(os.listdir(out))
        snaps = [io.read_local(os.path.join(out, f)) for f in files if f.endswith(".local")]
        overlap = np.full((len(snaps), len(b["at"])), np.nan)
        for k, entries in enumerate(snaps):
            for i, j, d in entries:
                overlap[k, key[(min(int(i), int(j)), max(int(i), int(j)))]] = d
        assert len(snaps) > 100 and not np.isnan(overlap).any()
        opened = touching & (overlap.min(0) <= 0)
        closed = ~touching & (overlap.max(0) > 0)
        if A < changes["first_change"]:
            swing = 0.5 * (overlap.max(0) - overlap.min(0))
            pred = b["swing"] * A / wall
            moving = pred > 1e-3 * pred.max()
            ratio = swing[moving] / pred[moving]
            print("%.3g g (half the first change): overlap swing / predicted %.4f - %.4f over "
                  "%d bonds; %d opened, %d closed" % (A / 9.81, ratio.min(), ratio.max(),
                                                     moving.sum(), opened.sum(), closed.sum()))
            assert abs(ratio - 1).max() < 0.05 and opened.sum() == closed.sum() == 0
        else:
            strong, weak = touching & (b["at"] < A / 3), touching & (b["at"] > 3 * A)
            print("%.3g g (3 x 10 %% open): %d of %d touching bonds opened; of those predicted "
                  "below A/3 %d of %d, above 3 A %d of %d" % (
                      A / 9.81, opened.sum(), touching.sum(), (opened & strong).sum(),
                      strong.sum(), (opened & weak).sum(), weak.sum()))
            assert (opened & weak).sum() == 0 and strong.sum() > 10
            assert (opened & strong).sum() >= 0.8 * strong.sum()


def check_against_linear(tmp):
    """scan.against_linear, a drive's window against the linear response of
    its starting state: a response map against itself is the same map with
    the same bonds; against a map of other diameters or positions (another
    packing or state of the same IDs) it is refused. In time
    (inputs/in.drive from the static 16 x 8 state, 125 Hz, 0.4 s, windows
    of 5 cycles, the report's grids): at 1e-5 g the drive is the linear
    response (correlation 1 to 1e-6, a bond's swing as predicted to 2e-3,
    none opens); at the decks' 0.5 g it is not (correlation below
    0.99, more than 10 % of the touching bonds open)."""
    # in.drive's windows end on its samples (every 10 steps): 150 Hz's do not
    F = 125
    dc.run(os.path.join(inputs, "in.response"), tmp, 1, inputs=inputs, freq=F, accel=9.81e-5,
           out="alresp.dump", **{"in": "static.restart"})
    lin = scan.response_grid(os.path.join(tmp, "alresp.dump"), D)
    same = scan.against_linear(lin, lin, F, D)
    assert abs(same["corr"] - 1) < 1e-12 and same["swing_ratio"] == 1, same
    assert same["open_drive"] == same["open_linear"] and same["peaks_drive"] == same["peaks_linear"]
    # the end state's reference: the same state is correlation 1, moved 0;
    # a state moved by 2 D is compared (beads hop), one of other diameters
    # (another packing) is not
    e = scan.against_end(lin, lin, lin, D, 0.0, F)
    assert abs(e["corr"] - 1) < 1e-12 and abs(e["corr_states"] - 1) < 1e-12 and e["moved"] == 0
    hop = scan.against_end(lin, lin, dict(lin, y=lin["y"] + 2 * D), D, 0.0, F)
    assert abs(hop["moved"] - 2) < 1e-9, hop
    # the swing is the largest interior |a|/omega^2 of the window (here the response's)
    inner = np.hypot(lin["ax_amp"], lin["ay_amp"])[1:, 1:-1]
    assert e["swing"] == inner.max() / (2 * np.pi * F) ** 2 / D > 0, e
    try:
        scan.against_end(lin, lin, dict(lin, diameter=lin["diameter"] * 1.01), D, 0.0, F)
        raise AssertionError("an end state of other diameters was compared")
    except io.BadInput as e:
        assert "not the drive's end state" in str(e), e
    # the packings of a size share their IDs: another packing (other
    # diameters) or another state (positions moved by 0.01 D) is refused
    for what, other in (("diameters", dict(lin, diameter=lin["diameter"] * 1.01)),
                        ("positions", dict(lin, y=lin["y"] + 0.01 * D))):
        try:
            scan.against_linear(other, lin, F, D)
            raise AssertionError("a map of other %s was compared" % what)
        except io.BadInput as e:
            assert "not the drive's starting state" in str(e), e
    dt = io.inputs_params("in.drive")["dt"]
    for accel in (9.81e-5, 4.905):
        out = "aldrive%g" % accel
        dc.run(os.path.join(inputs, "in.drive"), tmp, 1, inputs=inputs, engine="granwave",
               freq=F, accel=accel, duration=0.4, window=5, out=out,
               **{"in": "static.restart"})
        windows, meta = report.read_windows(os.path.join(tmp, out), dt)
        g = report.drive_grids(windows, meta, 16, lambda w: out)["last"]
        r = scan.against_linear(g, lin, F, D)
        print("in.drive at %.3g g against the linear response: %s" % (accel / 9.81, ", ".join(
            "%s %.10g" % kv for kv in sorted(r.items()))))
        # in.response on the drive's own restart: the state it ended in
        dc.run(os.path.join(inputs, "in.response"), tmp, 1, inputs=inputs, freq=F, accel=9.81e-5,
               out=out + "_end.dump", **{"in": out + ".restart"})
        end = os.path.join(tmp, out + "_end.dump")
        e = scan.against_end(g, lin, scan.response_grid(end, D), D,
                             accel / (2 * np.pi * F) ** 2, F)
        print("  its end state: %s" % e)
        # placed by the start's IDs (for beads that left their sites): the same
        # grid here; the IDs of other beads are refused
        by_ids = scan.response_grid(end, D, lin["id"])
        assert all(np.array_equal(v, scan.response_grid(end, D)[k]) for k, v in by_ids.items())
        try:
            scan.response_grid(end, D, lin["id"][:, :-1])
            raise AssertionError("a grid of other IDs was read")
        except io.BadInput as err:
            assert "other beads than the drive's" in str(err), err
        # from the static state nothing settles: the last restart (1.5625
        # cycles per chunk, mid-cycle) holds the beads where their oscillation
        # has them, each at most about its amplitude from the start (the
        # first harmonic's; the rest of the start-up and the harmonics add a
        # little: within 1.5 x the largest interior amplitude)
        assert e["moved"] < 1.5 * e["swing"], e
        if accel < 1e-3:
            assert abs(e["corr_states"] - 1) < 1e-5 and abs(e["corr"] - 1) < 1e-5, e
        else:
            # at 0.5 g the snapshot's open contacts make another response (0.87)
            assert e["corr_states"] < 0.99, e
        if accel < 1e-3:
            # what is left of the start-up after 50 cycles: 1.8e-8 and 2.3e-4 measured
            # (from a static poly 16 x 8 state over 160 cycles: 1e-12 and 1.2e-8)
            assert abs(r["corr"] - 1) < 1e-6 and abs(r["swing_ratio"] - 1) < 2e-3, r
            assert r["open_drive"] == r["open_linear"] == 0, r
        else:
            assert r["corr"] < 0.99 and r["open_drive"] > 0.1, r


def complex_maps(d, prefix):
    a = [d["%s[%d]" % (prefix, k)] for k in range(1, 5)]
    return np.concatenate([a[0] * np.exp(1j * a[1]), a[2] * np.exp(1j * a[3])])


def check_deck(tmp):
    dc.settle(tmp, inputs, decks=("in.packing", "in.equilibrate", "in.static"), NX=16, NY=8)
    common = dict(inputs=inputs, accel=4.905, freq=150, **{"in": "static.restart"})
    for np_ in (1, 2):
        dc.run(os.path.join(inputs, "in.response"), tmp, np_, out="resp.dump", **common)
        dc.run("linear_state.lmp", tmp, np_, cycles=0, out="state.dump", **common)
        _, resp = io.read_dump(os.path.join(tmp, "resp.dump"))
        _, state = io.read_dump(os.path.join(tmp, "state.dump"))
        a, b = complex_maps(resp, "c_lin"), complex_maps(state, "c_lin")
        diff = np.abs(a - b).max() / np.abs(b).max()
        print("np %d: in.response against linear_state.lmp: %.3g of the largest amplitude"
              % (np_, diff))
        assert diff < 1e-10, diff
    dc.run(os.path.join(inputs, "in.response"), tmp, 1, out="undamped.dump", dscale=0, **common)
    _, und = io.read_dump(os.path.join(tmp, "undamped.dump"))
    phases = np.concatenate([und["c_lin[2]"], und["c_lin[4]"][und["c_lin[3]"] > 0]])
    off = np.abs(np.sin(phases)).max()
    print("dscale 0: largest |sin(phase)| %.3g (in phase or against it)" % off)
    assert off < 1e-9, off

    def tool(restart, out, *extra):
        return subprocess.run([sys.executable, os.path.join(os.path.dirname(inputs), "tools",
                                                            "scan"),
                               os.path.join(tmp, restart), "--freqs", "80,300", "--out",
                               os.path.join(tmp, out), "--lmp", dc.LMP] + list(extra),
                              capture_output=True, text=True, check=True).stdout
    first = tool("static.restart", "sc", "--modes", "4")
    again = tool("static.restart", "sc", "--modes", "4", "--title", "a 16 x 8 packing")
    assert "2 to make" in first and "0 to make, 2 reused" in again, (first, again)
    head = open(os.path.join(tmp, "sc", "scan.md")).readline()
    assert head == "# Linear frequency response of a 16 x 8 packing\n", head
    rows = json.load(open(os.path.join(tmp, "sc", "scan.json")))
    assert [r["freq"] for r in rows] == [80.0, 300.0]
    assert "| 300 |" in open(os.path.join(tmp, "sc", "scan.md")).read()
    print("tools/scan: 2 maps made, then 0 made and 2 reused")
    # a map that fails ends the scan at once: the maps after it are not run;
    # a frequency given twice is one map
    fake = os.path.join(tmp, "failing_lmp")
    with open(fake, "w") as f:
        f.write("#!/bin/sh\necho \"$*\" >> %s.calls\nexit 3\n" % fake)
    os.chmod(fake, 0o755)
    proc = subprocess.run([sys.executable, os.path.join(os.path.dirname(inputs), "tools", "scan"),
                           os.path.join(tmp, "static.restart"), "--freqs", "50,60,60,70,80",
                           "--jobs", "1", "--out", os.path.join(tmp, "sc_fail"), "--lmp", fake],
                          capture_output=True, text=True)
    calls = open(fake + ".calls").read().splitlines()
    print("a failing map: exit %d, %d of 4 maps run; %s" % (
        proc.returncode, len(calls), proc.stderr.strip().splitlines()[0]))
    assert proc.returncode == 1 and len(calls) == 1, (proc.returncode, calls)
    assert proc.stdout.startswith("scan: 4 maps, 4 to make"), proc.stdout
    assert proc.stderr.startswith("ERROR: in.response at 50 Hz, damping x 1 failed (exit 3)"), \
        proc.stderr
    # the modal density from the modes in.modes finds near the same frequency
    dc.run(os.path.join(inputs, "in.modes"), tmp, 1, inputs=inputs, freq=80, nmodes=4,
           out="m80", **{"in": "static.restart"})
    f, _ = scan.read_table(os.path.join(tmp, "m80.near.txt"))
    want = 3 / (f.max() - f.min())
    got = rows[0]["modes"]["density"]
    print("modal density at 80 Hz: %.9g per Hz, in.modes' 4 modes %.9g" % (got, want))
    assert abs(got - want) < 1e-9 * want and rows[0]["modes"]["n"] == 4
    assert min(abs(f - rows[0]["modes"]["nearest"])) < 1e-9 * f.max()

    # a slight rearrangement: jittered by 1e-8 m and minimised again
    log = dc.run(os.path.join(inputs, "in.static"), tmp, 1, inputs=inputs, jitter=1e-8, seed=7,
                 out="jittered.restart", **{"in": "static.restart"})
    assert "\nWARNING: in.static" not in log and "\nstatic: largest force" in log, log[-800:]
    tool("jittered.restart", "sc_j")
    tool("static.restart", "sc", "--against", os.path.join(tmp, "sc_j"), os.path.join(tmp, "sc"))
    res = json.load(open(os.path.join(tmp, "sc", "against.json")))["rows"]
    itself = [r for r in res if r["other"] == os.path.join(tmp, "sc")]
    jittered = [r for r in res if r["other"] == os.path.join(tmp, "sc_j")]
    print("against: itself %s, jittered %s" % (
        ["%.12f" % r["correlation"] for r in itself],
        ["%.9f / %.3g" % (r["correlation"], r["median_log_change"]) for r in jittered]))
    assert len(itself) == len(jittered) == 2
    assert all(abs(r["correlation"] - 1) < 1e-12 and r["median_log_change"] == 0 for r in itself)
    # slight: the maps stay alike (1e-8 m: 1 - 4e-16 measured), but a bead's
    # amplitude changes (by 8e-9 and 5e-8 of itself measured)
    assert all(0.9 < r["correlation"] <= 1 + 1e-12 and r["median_log_change"] > 1e-10
               for r in jittered), jittered

    # Y scaled: the response at f of Y is the response at 2 f of 8 Y with the
    # damping rates doubled (the accelerations, at the same 0.5 g drive)
    Y = io.inputs_params("in.params")["Y"]
    dc.run(os.path.join(inputs, "in.static"), tmp, 1, inputs=inputs, Y=8 * Y,
           out="static8.restart", **{"in": "static.restart"})
    dc.run(os.path.join(inputs, "in.response"), tmp, 1, out="f1.dump", **common)
    dc.run(os.path.join(inputs, "in.response"), tmp, 1, out="f2.dump", Y=8 * Y, dscale=2,
           **dict(common, freq=2 * common["freq"], **{"in": "static8.restart"}))
    _, r1 = io.read_dump(os.path.join(tmp, "f1.dump"))
    _, r2 = io.read_dump(os.path.join(tmp, "f2.dump"))
    a, b = complex_maps(r1, "c_lin"), complex_maps(r2, "c_lin")
    diff = np.abs(a - b).max() / np.abs(a).max()
    print("Y x 8 at 2 f, damping x 2, against Y at f: %.3g of the largest amplitude" % diff)
    assert diff < 1e-2, diff
    check_bonds_in_time(tmp)
    check_against_linear(tmp)


with tempfile.TemporaryDirectory() as tmp:
    check_planted(tmp)
    check_deck(tmp)
print("PASS")
