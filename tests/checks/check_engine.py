#!/usr/bin/python3
"""granwave's whole stack (pair hertz/lattice, fix gear5, fix wall/drive) on
a polydisperse packing under gravity with the paper's constraints:
- run 100; run 100 equals run 100, restart in a new process, run 100;
- mpirun -np 2 equals serial (atoms on both ranks, bonds across them).
usage: check_engine.py INPUTS_DIR"""
import sys
import tempfile

import deckcheck as dc

inputs = sys.argv[1]
for drive in ("step", "sine"):
    with tempfile.TemporaryDirectory() as tmp:
        run = lambda np_=1, **kw: dc.run("engine_scene.lmp", tmp, np_, inputs=inputs,
                                         drive=drive, **kw)
        run(phase="full", out="full.dump")
        run(phase="first", out="first.dump")
        log = run(phase="second", out="second.dump")
        run(2, phase="full", out="np2.dump")
        cols, full = dc.read_dump(tmp + "/full.dump")
        _, first = dc.read_dump(tmp + "/first.dump")
        _, second = dc.read_dump(tmp + "/second.dump")
        _, np2 = dc.read_dump(tmp + "/np2.dump")
        moved = float(abs(full - first)[:, 1:5].max())
        restart = dc.scaled_diff(second, full)
        parallel = dc.scaled_diff(np2, full)
        print("%s: %d atoms, moved %.3g; restart max scaled diff %.3g, np2 vs serial %.3g"
              % (drive, len(full), moved, restart, parallel))
        assert moved > 1e-8, "the pulse did not move anything: the check would be empty"
        assert restart < 1e-12, "restart does not continue the run"
        assert parallel < 1e-12, "np 2 differs from serial beyond round-off"
print("PASS")
