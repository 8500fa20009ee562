#!/usr/bin/python3
"""pair_style hertz/lattice with the launcher, checked against itself:

  mpi:     mpirun -np 2 equals serial (positions, velocities, energies) over
           300 steps of the periodic test lattice, bonds crossing the ranks,
           the lattice drifting at 5 m/s so atoms migrate between ranks and
           through the periodic boundary.
  restart: run 200 equals run 100 + write_restart + read_restart in a new
           process + run 100, also when the restart is read on 2 ranks; the
           topology stays the frozen one (the falling sphere, within the
           bonding tolerance only at step 100, stays unbonded).

usage: check_pair_hertz_lattice.py mpi|restart LMP_GRANWAVE DECKDIR MPIRUN..."""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

mode, launcher, decks, mpirun = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
UNDAMPED = ["-var", "gamma_n", "0", "-var", "gamma_s", "0"]


def run(tmp, out, deck, variables, nprocs=1):
    log = os.path.join(tmp, out + ".log")
    cmd = (mpirun + ["-np", str(nprocs)] if nprocs > 1 else []) + [
        launcher, "-in", os.path.join(decks, deck), "-var", "decks", decks,
        "-var", "out", os.path.join(tmp, out), "-log", log, "-screen", "none", "-nocite"]
    subprocess.run(cmd + variables, check=True, cwd=tmp)
    with open(log) as f:
        text = f.read()
    pe, ke = map(float, re.search(r"^FINAL_PE (\S+) FINAL_KE (\S+)$", text, re.M).groups())
    state = np.loadtxt(os.path.join(tmp, out + ".dump"), skiprows=9)
    return state, np.array([pe, ke]), text


def rel(a, b):
    return np.max(np.abs(a - b)) / np.max(np.abs(b))


def same(a, b):
    """per-atom state bitwise equal; energies are sums over atoms whose order
    (atom sorting) may differ, so equal to round-off"""
    return np.array_equal(a[0], b[0]) and rel(a[1], b[1]) < 1e-14


def warning_steps(log):
    return [(int(n), int(s)) for n, s in
            re.findall(r"WARNING: Pair hertz/lattice: (\d+) non-bonded pairs in contact at step (\d+)", log)]


with tempfile.TemporaryDirectory() as tmp:
    if mode == "mpi":
        drift = ["-var", "n1", "300", "-var", "drift", "5"]
        ref = run(tmp, "serial", "hertz_lattice_run.lmp", drift)
        got = run(tmp, "np2", "hertz_lattice_run.lmp", drift, nprocs=2)
        dx, de = rel(got[0][:, 1:3], ref[0][:, 1:3]), rel(got[1], ref[1])
        dv = rel(got[0][:, 3:5], ref[0][:, 3:5])
        print("np2 vs serial after 300 steps: rel diff x %.3g v %.3g energies %.3g" % (dx, dv, de))
        assert np.array_equal(got[0][:, 0], ref[0][:, 0])
        assert dx < 1e-14 and dv < 1e-13 and de < 1e-13, "np2 differs from serial"
        assert warning_steps(got[2]) == warning_steps(ref[2]) != []
    elif mode == "restart":
        # without damping the forces depend on positions only: exact continuation
        full = run(tmp, "full", "hertz_lattice_run.lmp", ["-var", "n1", "200"] + UNDAMPED)
        run(tmp, "first", "hertz_lattice_run.lmp", ["-var", "n1", "100"] + UNDAMPED)
        cont = run(tmp, "cont", "hertz_lattice_restarted.lmp",
                   ["-var", "n1", "100", "-var", "restart", os.path.join(tmp, "first.restart")])
        assert same(cont, full), "undamped restart differs from run 200"
        # with damping, fix nve's set-up force uses v(n) instead of v(n-1/2),
        # so the reference is run 100 + run 100 in one process
        full = run(tmp, "dfull", "hertz_lattice_run.lmp", ["-var", "n1", "100", "-var", "n2", "100"])
        run(tmp, "dfirst", "hertz_lattice_run.lmp", ["-var", "n1", "100"])
        restart = ["-var", "n1", "100", "-var", "restart", os.path.join(tmp, "dfirst.restart")]
        cont = run(tmp, "dcont", "hertz_lattice_restarted.lmp", restart)
        assert same(cont, full), "damped restart differs from run 100 + run 100"
        # frozen topology: no new bonds after the restart, the falling sphere
        # keeps touching its unbonded neighbour (one warning every 10 steps)
        assert "hertz/lattice: froze" in full[2] and "hertz/lattice: froze" not in cont[2]
        assert warning_steps(cont[2]) == warning_steps(full[2]) == \
            [(1, s) for s in range(120, 201, 10)], warning_steps(cont[2])
        np2 = run(tmp, "dcont2", "hertz_lattice_restarted.lmp", restart, nprocs=2)
        dx, dv = rel(np2[0][:, 1:3], full[0][:, 1:3]), rel(np2[0][:, 3:5], full[0][:, 3:5])
        print("restart read on 2 ranks vs serial: rel diff x %.3g v %.3g" % (dx, dv))
        assert dx < 1e-14 and dv < 1e-13
        print("restart continuation: per-atom state bitwise identical (serial)")
    else:
        sys.exit("unknown mode " + mode)
print("PASS")
