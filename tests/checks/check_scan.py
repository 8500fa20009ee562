#!/usr/bin/python3
"""tools/scan (granwave.scan), the linear frequency response scanned.

Planted maps on the real geometry (odd rows offset by D/2, the driven wall
at 0.5 g, the far wall held in x): a smooth standing-wave response is not
localised (0 peaks), the same with four planted spots of two beads at 5 x
is (4 peaks), and the detectors read back the planted values; the
frequency grid at its edges. Then on a static 16 x 8 packing:
inputs/in.response equals compute linear/response of the same state by
another deck (tests/decks/linear_state.lmp) to the dump's digits, serial
and np 2; without damping (dscale 0) every phase is 0 or pi; tools/scan
writes its table and makes nothing again when rerun.

usage: check_scan.py INPUTS_DIR   (GRANWAVE_LMP, GRANWAVE_MPIRUN as deckcheck)"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

import deckcheck as dc
from granwave import io, scan

inputs = sys.argv[1]
D = 1e-3
NR, NC = 24, 40


def planted_dump(path, amp):
    """a response dump of in.response's columns for the amplitude grid AMP"""
    r, c = np.mgrid[0:NR, 0:NC]
    x = (c + 0.5 * (r % 2)) * D
    y = r * io.ROW * D
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff pp\n"
                "-1 1\n-1 1\n-1 1\nITEM: ATOMS id x y diameter c_lin[1] c_lin[2] c_lin[3] "
                "c_lin[4]\n" % (NR * NC))
        for k, (xi, yi, a) in enumerate(zip(x.ravel(), y.ravel(), amp.ravel())):
            f.write("%d %.12g %.12g %g %.12g 3.14159265359 0 0\n" % (k + 1, xi, yi, D, a))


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

    assert scan.frequencies(10, 1000, 5) == [10.0, 31.62, 100.0, 316.2, 1000.0]
    for bad in ((100, 10, 5), (10, 1000, 1), (0, 10, 5)):
        try:
            scan.frequencies(*bad)
        except ValueError:
            continue
        raise AssertionError("frequencies%r accepted" % (bad,))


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

    tool = [sys.executable, os.path.join(os.path.dirname(inputs), "tools", "scan"),
            os.path.join(tmp, "static.restart"), "--freqs", "80,300", "--out",
            os.path.join(tmp, "sc"), "--lmp", dc.LMP]
    first = subprocess.run(tool, capture_output=True, text=True, check=True).stdout
    again = subprocess.run(tool, capture_output=True, text=True, check=True).stdout
    assert "2 to make" in first and "0 to make, 2 reused" in again, (first, again)
    rows = json.load(open(os.path.join(tmp, "sc", "scan.json")))
    assert [r["freq"] for r in rows] == [80.0, 300.0]
    assert "| 300 |" in open(os.path.join(tmp, "sc", "scan.md")).read()
    print("tools/scan: 2 maps made, then 0 made and 2 reused")


with tempfile.TemporaryDirectory() as tmp:
    check_planted(tmp)
    check_deck(tmp)
print("PASS")
