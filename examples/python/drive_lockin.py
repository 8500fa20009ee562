#!/usr/bin/python3
"""A small packing driven at its left wall, read as numpy arrays in Python.

Builds a 16 x 8 triangular packing (inputs/in.packing), lets it settle under
gravity for 5 ms with granwave's engine (inputs/in.engine), drives the left
wall at 500 Hz, 0.5 g, and reads fix lockin's per-atom array (amplitude and
phase of the x and y accelerations) with lammps.numpy, without dumps. Prints
the x amplitude of the driven wall (prescribed: 0.5 g) and of the mobile
beads next to the far wall (which moves in y only).

  PYTHONPATH=python examples/python/drive_lockin.py [--plugin build/granwaveplugin.so]

Needs Debian's python3-lammps and granwave built against the same LAMMPS.
"""
import argparse
import os
import sys
import tempfile

import numpy as np
from lammps import LMP_STYLE_ATOM, LMP_TYPE_ARRAY, lammps

import granwave

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--plugin", help="granwaveplugin.so (default $GRANWAVE_PLUGIN or "
                    "build/granwaveplugin.so)")
    ap.add_argument("--cycles", type=int, default=4, help="drive cycles locked in (default 4)")
    args = ap.parse_args()
    if args.cycles < 1:
        ap.error("--cycles must be at least 1")

    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    granwave.register(lmp, args.plugin)
    inputs = os.path.join(ROOT, "inputs")
    freq, g = 500.0, 9.81
    # in.packing writes its restart file; into a scratch directory, never
    # over a file of the user's
    scratch = tempfile.TemporaryDirectory()
    lmp.commands_list([
        "variable inputs index " + inputs,
        "variable NX index 16", "variable NY index 8", "variable engine index granwave",
        "variable out index " + os.path.join(scratch.name, "packing.restart"),
        "include ${inputs}/in.packing",
        "include ${inputs}/in.params",
        "include ${inputs}/in.engine",
        "run 5000",                                  # 5 ms of settling
        # A w^2 = 0.5 g at the wall, locked in over whole cycles
        "fix drive left wall/drive x sine %.17g %g" % (0.5 * g / (2 * np.pi * freq) ** 2, freq),
        "fix lock all lockin %g accel f_integ" % freq,
        "run %d" % round(args.cycles / freq / 1e-6),
    ])
    scratch.cleanup()
    lock = lmp.numpy.extract_fix("lock", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
    x = lmp.numpy.extract_atom("x")
    nlocal = lmp.extract_global("nlocal")
    lock, x = np.array(lock[:nlocal]), np.array(x[:nlocal])
    xmin, xmax = x[:, 0].min(), x[:, 0].max()
    # the first bead of each row (odd rows start half a diameter in) and the
    # beads just inside the last one
    wall = x[:, 0] < xmin + 0.6e-3
    far = (x[:, 0] > xmax - 1.6e-3) & (x[:, 0] < xmax - 0.6e-3)
    print("beads %d, lock-in columns %d" % lock.shape)
    print("driven wall: x amplitude %.6g m/s^2 (0.5 g = %.6g), %d beads"
          % (lock[wall, 0].mean(), 0.5 * g, wall.sum()))
    print("far side:    x amplitude %.6g m/s^2, %d beads" % (lock[far, 0].mean(), far.sum()))
    lmp.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
