#!/usr/bin/python3
"""compute linear/response is the small-amplitude limit of the time-domain
drive (tests/decks/linear_response.lmp): at 1 m/s^2 (a drive amplitude of
1e-9 m against static overlaps of 1e-6 m), after 30 cycles of start-up, fix
lockin's complex accelerations a e^{i phi} and the solve's agree with a
complex correlation above 0.99999 and a largest difference below 1e-3 of
the largest amplitude (measured: 0.99999999 and 2.8e-4 in x, 0.99999996 and
3.6e-4 in y); at
1000 m/s^2, where the drive amplitude equals the static overlap, they no
longer do (measured 0.98 and 0.94: the response is nonlinear). On 2 ranks
the solve equals serial to round-off.

usage: check_linear_response.py   (GRANWAVE_LMP, GRANWAVE_MPIRUN as deckcheck)"""
import tempfile

import numpy as np

import deckcheck as dc


def complex_maps(path):
    _, c = dc.read_dump(path)
    out = {}
    for comp, lock, lin in (("x", (3, 4), (7, 8)), ("y", (5, 6), (9, 10))):
        ok = c[:, lin[0]] > 0    # components that move (not held or driven)
        td = c[ok, lock[0]] * np.exp(1j * c[ok, lock[1]])
        fd = c[ok, lin[0]] * np.exp(1j * c[ok, lin[1]])
        out[comp] = td, fd, c[:, 7:11]
    return out


def agreement(td, fd):
    corr = abs(np.vdot(fd, td)) / np.sqrt(np.vdot(fd, fd).real * np.vdot(td, td).real)
    return corr, np.max(np.abs(td - fd)) / np.max(np.abs(fd))


with tempfile.TemporaryDirectory() as tmp:
    dc.run("linear_response.lmp", tmp, out="linear.dump")
    dc.run("linear_response.lmp", tmp, 2, out="linear_np2.dump")
    dc.run("linear_response.lmp", tmp, accel=1000, out="strong.dump")
    linear = complex_maps(tmp + "/linear.dump")
    for comp, (td, fd, _) in linear.items():
        corr, diff = agreement(td, fd)
        print("%s at 1 m/s^2: correlation %.8f, largest difference %.3g (%d beads)"
              % (comp, corr, diff, len(td)))
        assert len(td) > 300 and corr > 0.99999 and diff < 1e-3, comp
    for comp, (td, fd, _) in complex_maps(tmp + "/strong.dump").items():
        corr, diff = agreement(td, fd)
        print("%s at 1000 m/s^2: correlation %.4f, largest difference %.3g" % (comp, corr, diff))
        assert corr < 0.995, "the strong drive should be nonlinear"
    serial = linear["x"][2]
    parallel = complex_maps(tmp + "/linear_np2.dump")["x"][2]
    scale = np.abs(serial).max()
    worst = np.abs(parallel - serial).max() / scale
    print("np 2 against serial: largest difference %.2g of the largest value" % worst)
    assert worst < 1e-9
print("PASS")
