"""Helpers for deck tests: run lmp_granwave on a deck (serial or under
mpirun) in a scratch directory and read its per-atom dumps.

Configured from the environment that ctest sets (see tests/CMakeLists.txt):
GRANWAVE_LMP (launcher) and GRANWAVE_MPIRUN (mpirun with its flags)."""
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "python"))
from granwave import io as granwave_io  # noqa: E402  (the one dump reader)
from granwave import pipeline  # noqa: E402  (the one LAMMPS command line; GRANWAVE_MPIRUN its mpirun)

LMP = os.environ["GRANWAVE_LMP"]
DECKS = os.path.join(ROOT, "tests", "decks")


def settle(cwd, inputs, decks=("in.packing", "in.equilibrate"), **variables):
    """A packing of inputs/ in CWD, serial, with the granwave engine: each of
    DECKS (in.packing and in.equilibrate; add in.static for a static one) with
    -var inputs INPUTS and the VARIABLES (NX, NY, disperse, ...)."""
    for deck in decks:
        run(os.path.join(inputs, deck), cwd, 1, inputs=inputs, engine="granwave", **variables)


def run(deck, cwd, np_=1, env=None, **variables):
    """Run DECK (a file in tests/decks) in CWD with -var NAME VALUE for
    each keyword and ENV (a dict) added to the environment; return the log
    text. Fails on a non-zero exit."""
    cmd = pipeline.lammps_command(LMP, os.path.join(DECKS, deck), "log.lammps", variables, np_)
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True,
                          env=dict(os.environ, **(env or {})))
    log = open(os.path.join(cwd, "log.lammps")).read() if os.path.exists(
        os.path.join(cwd, "log.lammps")) else ""
    if proc.returncode != 0:
        raise RuntimeError("%s failed (%d):\n%s\n%s" % (" ".join(cmd), proc.returncode,
                                                        proc.stdout[-2000:], log[-2000:]))
    return log


def read_dump(path):
    """Last snapshot of a text dump as (columns, array sorted by id), for
    column-wise comparisons: tools/granwave_io.read_dump as one array."""
    _, d = granwave_io.read_dump(path)
    columns = list(d)
    return columns, np.column_stack([d[c] for c in columns])


def scaled_diff(a, b):
    """Largest difference of two dumps, per column relative to that column's
    largest magnitude in b (positions, velocities and forces each on their
    own scale), over all columns."""
    scale = np.max(np.abs(b), axis=0)
    scale[scale == 0.0] = 1.0
    return float(np.max(np.abs(a - b) / scale))
