#!/usr/bin/python3
"""fix wall/drive: restart continuity (run 100 + restart in a new process +
run 100 = run 100; run 100) for step and sine, and mpirun -np 2 = serial,
on a run whose second half moves the atoms."""
import tempfile

import deckcheck as dc

for drive in ("step", "sine"):
    with tempfile.TemporaryDirectory() as tmp:
        dc.run("wall_drive_scene.lmp", tmp, phase="full", drive=drive, out="full.dump")
        dc.run("wall_drive_scene.lmp", tmp, phase="first", drive=drive, out="first.dump")
        dc.run("wall_drive_scene.lmp", tmp, phase="second", drive=drive, out="second.dump")
        dc.run("wall_drive_scene.lmp", tmp, np_=2, phase="full", drive=drive, out="np2.dump")
        _, full = dc.read_dump(tmp + "/full.dump")
        _, first = dc.read_dump(tmp + "/first.dump")
        _, second = dc.read_dump(tmp + "/second.dump")
        _, np2 = dc.read_dump(tmp + "/np2.dump")
        restart = dc.scaled_diff(second, full)
        parallel = dc.scaled_diff(np2, full)
        # the second half moved the atoms: else the comparisons would be empty
        moved = float(abs(full - first)[:, 1:3].max())    # x, y (m)
        print("%s: moved %.3g; restart max scaled diff %.3g, np2 vs serial %.3g"
              % (drive, moved, restart, parallel))
        assert moved > 1e-10, "the drive moved no atom: the check would be empty"
        # atoms come back from a restart file in another order, so force sums
        # differ in the last bits
        assert restart < 1e-13, "restart does not continue the run"
        assert parallel < 1e-12, "np 2 differs from serial beyond round-off"
print("PASS")
