#!/usr/bin/python3
"""Scene checks of the in-situ diagnostics with the launcher, serial and
mpirun -np 2 (each must equal serial to round-off).
  front    a single row, step at one end: fix front/speed's velocity equals
           the speed of the displacement front tracked directly (1 %), for
           the most energetic bead and for the leading bead displaced by
           half the step (compute wave/front threshold), one bead apart
  contacts contact/local on 16 x 8 packings of inputs/: exact bond counts;
           perfect lattice: no horizontal bond carries force; settled mono:
           horizontal forces small; polydisperse: most horizontal bonds load
  lockin   fix lockin: run, restart mid-cycle, run = one run; wall amplitude
usage: check_diagnostics.py front|contacts|lockin INPUTS_DIR"""
import os
import sys
import tempfile

import numpy as np

import deckcheck as dc
from granwave import analysis  # noqa: E402  (tools/, on the path through deckcheck)

mode, inputs = sys.argv[1], sys.argv[2]


def read_local(path):
    """The entries of a dump local (tools/granwave_io) sorted by their first two columns."""
    a = dc.granwave_io.read_local(path)
    return a[np.lexsort((a[:, 1], a[:, 0]))]


def check_front():
    nx, D, A, dt = 64, 1e-3, 0.01, 5e-7
    fronts = {}
    for lead in (0, 0.5):
        speeds = []
        with tempfile.TemporaryDirectory() as tmp:
            for np_ in (1, 2):
                log = dc.run("front_row.lmp", tmp, np_, NX=nx, out="row%d" % np_, frontat=lead)
                line = [l for l in log.splitlines() if l.startswith("front speed")][-1].split()
                speeds.append((float(line[2]), float(line[4]), float(line[6])))
                assert line[8] == "1", line    # the front went through the window
            a1 = open(os.path.join(tmp, "row1.front")).read()
            a2 = open(os.path.join(tmp, "row2.front")).read()
            fronts[lead] = dc.granwave_io.read_front(os.path.join(tmp, "row1.front"))[1][:, 0]
            steps, frames = dc.granwave_io.read_frames(os.path.join(tmp, "row1.dump"))
        assert a1 == a2, "front vector with np 2 differs from serial"
        assert speeds[0] == speeds[1], "front speed with np 2 differs from serial"
        v_front, v_err, nsamples = speeds[0]

        # direct tracking: the time each bead's displacement first exceeds the
        # threshold (linear interpolation between frames), fitted against its
        # position over the same 20-80 % window
        t = steps * dt
        x = frames["x"]
        u = x - x[0]
        x0 = x[0]
        window = (x0 >= 0.2 * nx * D) & (x0 <= 0.8 * nx * D)
        for fraction in (0.25, 0.5):
            thr = fraction * A * D
            arrival = []
            for k in np.nonzero(window)[0]:
                hit = np.nonzero(u[:, k] > thr)[0][0]
                f = (thr - u[hit - 1, k]) / (u[hit, k] - u[hit - 1, k])
                arrival.append(t[hit - 1] + f * (t[hit] - t[hit - 1]))
            v_track = np.polyfit(arrival, x0[window], 1)[0]
            rel = abs(v_front - v_track) / v_track
            print("front (%s) / speed %.4f +- %.3f m/s (%d samples), tracked at %.2f A: %.4f m/s, "
                  "rel. diff %.2e" % ("leading bead displaced by %g A" % lead if lead else
                                      "most energetic bead", v_front, v_err, nsamples, fraction,
                                      v_track, rel))
            assert rel < 0.01, "front speed differs from direct tracking by more than 1 %"
    # stopped with the front at 40 % of the row (0.5 ms at 50 m/s): a fit of
    # part of the window, column 4 says so
    with tempfile.TemporaryDirectory() as tmp:
        log = dc.run("front_row.lmp", tmp, 1, NX=nx, out="short", nsteps=1000)
        line = [l for l in log.splitlines() if l.startswith("front speed")][-1].split()
        print("stopped at 40 %%: %d samples, passed %s" % (float(line[6]), line[8]))
        assert float(line[6]) > 0 and line[8] == "0", line
    # a bead reaches half the step just after its energy peaks: the two
    # fronts differ, by at most one bead
    ahead = fronts[0.5] - fronts[0]
    print("leading displaced bead ahead of the most energetic one by %.2f ... %.2f D"
          % (ahead.min() / D, ahead.max() / D))
    assert np.abs(ahead).max() < 1.01 * D and np.abs(ahead).max() > 0.5 * D


def settle(tmp, disperse):
    dc.settle(tmp, inputs, NX=16, NY=8, disperse=disperse)


def network(tmp, np_, restart, out):
    dc.run("contacts_scene.lmp", tmp, np_, inputs=inputs, engine="granwave", out=out,
           **{"in": restart})
    return read_local(os.path.join(tmp, out))


def classify(bonds):
    angle = bonds[:, 4]
    horizontal = analysis.horizontal(angle)
    return bonds[horizontal, 3], bonds[~horizontal, 3]


def check_contacts():
    nx, ny = 16, 8
    for disperse in ("mono", "poly"):
        with tempfile.TemporaryDirectory() as tmp:
            settle(tmp, disperse)
            initial = network(tmp, 1, "packing.restart", "initial.local")
            settled = network(tmp, 1, "equilibrated.restart", "settled.local")
            np2 = network(tmp, 2, "equilibrated.restart", "np2.local")
        assert np2.shape == settled.shape and np.array_equal(np2[:, :2], settled[:, :2])
        parallel = float(np.max(np.abs(np2 - settled)[:, 2:4] / np.abs(settled[:, 2:4]).max(0)))
        assert parallel < 1e-9, "np 2 contact list differs from serial: %g" % parallel
        for name, bonds in (("initial", initial), ("settled", settled)):
            fh, fd = classify(bonds)
            assert len(fh) == ny * (nx - 1) and len(fd) == (ny - 1) * (2 * nx - 1), \
                "bond counts %d horizontal, %d at 60 degrees" % (len(fh), len(fd))
            loaded = fd > 0
            carrying = fh > 1e-3 * fd[loaded].mean()
            print("%s %s: %d horizontal, %d at +-60 deg; loaded 60-deg bonds %.3f; "
                  "horizontal carrying force (> 1e-3 mean 60-deg) %.3f; "
                  "sum F horizontal / sum F 60-deg %.3g, max ratio %.3g; np2 vs serial %.2g"
                  % (disperse, name, len(fh), len(fd), loaded.mean(), carrying.mean(),
                     fh.sum() / fd.sum(), fh.max() / fd.max(), parallel))
            if disperse == "mono" and name == "initial":
                # the perfect pre-compressed lattice: horizontal bonds touch, no force
                assert loaded.all() and fh.max() < 1e-12 * fd.max()
            elif disperse == "mono":
                # settled: the side walls leave a small horizontal load (edge
                # effect, 0.4 % of the 60-degree sum at 64 x 8)
                assert loaded.all() and fh.sum() < 0.02 * fd.sum() and fh.max() < 0.06 * fd.max()
            elif name == "settled":
                assert carrying.mean() > 0.5, "polydisperse: horizontal bonds should load"


def check_lockin():
    every_step = lockin_restart_np2(1, 1500, "accel")
    lockin_restart_np2(7, 1503, "accel")
    sparse = lockin_restart_np2(10, 1505, "displace")
    with tempfile.TemporaryDirectory() as tmp:
        dc.run("lockin_scene.lmp", tmp, 1, inputs=inputs, every=1, signal="displace",
               result="dense.dump")
        _, dense = dc.read_dump(tmp + "/dense.dump")
    # the acceleration from the displacement sampled every 10 steps against
    # every step: within 1e-5 of the largest amplitude. Against the
    # acceleration sampled every step: that fit weighs the window's first
    # sample fully and its end not at all (rectangle rule), a bias of order
    # dt/T of the accelerations (3000 steps here: 3.3e-4) that halves with
    # each doubling of the window (doc/fix_lockin.rst); within 5 dt/T
    sampling = lockin_difference(sparse, dense)
    rectangle = lockin_difference(sparse, every_step)
    print("lockin displace every 10 vs every step: %.2g of the largest amplitude; vs accel "
          "every step %.2g (5 dt/T = %.2g)" % (sampling, rectangle, 5 / 3000))
    assert sampling < 1e-5, "the displacement sampled every 10 steps is not the dense one"
    assert rectangle < 5 / 3000, "the acceleration from the displacement is not the sampled one"


def lockin_difference(a, b):
    """largest |A e^{i phi} - B e^{i phi_B}| of the x and y maps (dump
    columns 3-6), over the largest amplitude of b"""
    worst = 0.0
    for amp, phase in ((2, 3), (4, 5)):
        za = a[:, amp] * np.exp(1j * a[:, phase])
        zb = b[:, amp] * np.exp(1j * b[:, phase])
        worst = max(worst, float(np.max(np.abs(za - zb)) / np.max(np.abs(zb))))
    return worst


def lockin_restart_np2(every, n1, signal):
    """run, restart after n1 steps and continue, np 2; sampled every EVERY
    steps (n1 = 1503, between two samples of every 7); the full run's dump"""
    with tempfile.TemporaryDirectory() as tmp:
        run = lambda np_=1, **kw: dc.run("lockin_scene.lmp", tmp, np_, inputs=inputs,
                                         every=every, n1=n1, n2=3000 - n1, signal=signal, **kw)
        run(phase="full", result="full.dump")
        run(phase="first", result="first.dump")
        run(phase="second", result="second.dump")
        run(2, phase="full", result="np2.dump")
        cols, full = dc.read_dump(tmp + "/full.dump")
        _, first = dc.read_dump(tmp + "/first.dump")
        _, second = dc.read_dump(tmp + "/second.dump")
        _, np2 = dc.read_dump(tmp + "/np2.dump")
    # phases compared modulo 2 pi: the wall's phase pi is -pi up to round-off
    phases = [cols.index("f_lock[2]"), cols.index("f_lock[4]")]

    def unwrapped(a):
        a = a.copy()
        a[:, phases] = full[:, phases] + np.angle(np.exp(1j * (a[:, phases] - full[:, phases])))
        return a
    restart = dc.scaled_diff(unwrapped(second), full)
    parallel = dc.scaled_diff(unwrapped(np2), full)
    amp_x = full[:, cols.index("f_lock[1]")]
    phase_x = full[:, cols.index("f_lock[2]")]
    x = full[:, cols.index("x")]
    wall = x < 0.75e-3
    inner = ~wall & (x < x.max() - 0.75e-3)    # the right wall does not move in x
    wall_err = float(np.max(np.abs(amp_x[wall] / (0.5 * 9.81) - 1)))
    print("lockin %s every %d: %d atoms; restart after %d steps max scaled diff %.3g, np2 vs "
          "serial %.3g; left wall amp_x / 0.5 g - 1 = %.2g, |phase| - pi = %.2g; interior amp_x "
          "%.3g..%.3g m/s^2"
          % (signal, every, len(full), n1, restart, parallel, wall_err,
             float(np.max(np.abs(np.abs(phase_x[wall]) - np.pi))),
             amp_x[inner].min(), amp_x[inner].max()))
    assert float(np.abs(first[:, 2:]).max()) > 0, "first half committed no cycle"
    assert restart < 1e-12, "restarted lock-in does not continue the run"
    assert parallel < 1e-12, "np 2 lock-in differs from serial beyond round-off"
    assert wall_err < 1e-12 and np.all(np.abs(np.abs(phase_x[wall]) - np.pi) < 1e-9)
    assert amp_x[inner].min() > 0
    return full


{"front": check_front, "contacts": check_contacts, "lockin": check_lockin}[mode]()
print("PASS")
