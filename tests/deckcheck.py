"""Helpers for deck tests: run lmp_granwave on a deck (serial or under
mpirun) in a scratch directory and read its per-atom dumps.

Configured from the environment that ctest sets (see tests/CMakeLists.txt):
GRANWAVE_LMP (launcher) and GRANWAVE_MPIRUN (mpirun with its flags)."""
import os
import shlex
import subprocess

import numpy as np

LMP = os.environ["GRANWAVE_LMP"]
MPIRUN = shlex.split(os.environ.get("GRANWAVE_MPIRUN", "mpirun"))
DECKS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "decks")


def run(deck, cwd, np_=1, env=None, **variables):
    """Run DECK (a file in tests/decks) in CWD with -var NAME VALUE for
    each keyword and ENV (a dict) added to the environment; return the log
    text. Fails on a non-zero exit."""
    cmd = [] if np_ == 1 else MPIRUN + ["-np", str(np_)]
    cmd += [LMP, "-in", os.path.join(DECKS, deck), "-log", "log.lammps", "-screen", "none",
            "-nocite"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True,
                          env=dict(os.environ, **(env or {})))
    log = open(os.path.join(cwd, "log.lammps")).read() if os.path.exists(
        os.path.join(cwd, "log.lammps")) else ""
    if proc.returncode != 0:
        raise RuntimeError("%s failed (%d):\n%s\n%s" % (" ".join(cmd), proc.returncode,
                                                        proc.stdout[-2000:], log[-2000:]))
    return log


def read_dump(path):
    """Last snapshot of a text dump as (columns, array sorted by id)."""
    with open(path) as f:
        lines = f.read().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    columns = lines[start].split()[2:]
    data = np.array([[float(v) for v in line.split()] for line in lines[start + 1:]])
    data = data[np.argsort(data[:, columns.index("id")])]
    return columns, data


def scaled_diff(a, b):
    """Largest difference of two dumps, per column relative to that column's
    largest magnitude in b (positions, velocities and forces each on their
    own scale), over all columns."""
    scale = np.max(np.abs(b), axis=0)
    scale[scale == 0.0] = 1.0
    return float(np.max(np.abs(a - b) / scale))
