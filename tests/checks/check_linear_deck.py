#!/usr/bin/python3
"""inputs/in.linear compares the drive against the linear response of the
state it starts from: on a settled 16 x 8 packing driven at 0.5 g for two
cycles, its dump's f_lin0 columns (at the last step) equal compute
linear/response evaluated at step 0 by another deck (tests/decks/
linear_state.lmp -var cycles 0) to 1e-10 of the largest amplitude (the
dump's 12 digits), and differ from the response of the driven state at
the last step (cycles 2, the same trajectory) by more than 1e-3 of it;
serial and on 2 ranks.

usage: check_linear_deck.py INPUTS_DIR   (GRANWAVE_LMP, GRANWAVE_MPIRUN as deckcheck)"""
import os
import sys
import tempfile

import numpy as np

import deckcheck as dc

inputs = sys.argv[1]
ACCEL, FREQ = 4.905, 100
with tempfile.TemporaryDirectory() as tmp:
    dc.settle(tmp, inputs, NX=16, NY=8)
    common = dict(inputs=inputs, accel=ACCEL, freq=FREQ, **{"in": "equilibrated.restart"})
    for np_ in (1, 2):
        dc.run(os.path.join(inputs, "in.linear"), tmp, np_, startcycles=1, window=1,
               out="lin.dump", **common)
        _, lin = dc.granwave_io.read_dump(os.path.join(tmp, "lin.dump"))
        stored = np.array([lin["f_lin0[%d]" % k] for k in range(1, 5)])
        for cycles in (0, 2):
            out = "state%d.dump" % cycles
            dc.run("linear_state.lmp", tmp, np_, cycles=cycles, out=out, **common)
            _, st = dc.granwave_io.read_dump(os.path.join(tmp, out))
            assert (st["id"] == lin["id"]).all()
            state = np.array([st["c_lin[%d]" % k] for k in range(1, 5)])
            # complex amplitudes, x and y, relative to the largest
            z = lambda a: np.concatenate([a[0] * np.exp(1j * a[1]), a[2] * np.exp(1j * a[3])])
            diff = np.abs(z(stored) - z(state)).max() / np.abs(z(state)).max()
            print("np %d: in.linear's f_lin0 against the response after %d cycles: largest "
                  "difference %.3g of the largest amplitude" % (np_, cycles, diff))
            assert (diff <= 1e-10) if cycles == 0 else (diff > 1e-3), diff
print("PASS")
