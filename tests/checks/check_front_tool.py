#!/usr/bin/python3
"""tools/front.py on synthetic pulse dumps with a planted front: a 32 x 8
lattice (no overlaps, so the energy is the planted kinetic one), the most
energetic bead of every row at column floor(v t / a), v = 30 m/s. The run
starts at step 5000: the speed must be 30 m/s all the same (times count from
the first dump), the time step comes from the log, the row length from the
data; no time step, or a --dt against the log, is an error.
usage: check_front_tool.py TOOLS_DIR"""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

NX, NY, D, A = 32, 8, 1e-3, 1.01e-3      # A: the spacing, beads do not touch
V, DT, EVERY, START = 30.0, 1e-6, 10, 5000
r, c = np.mgrid[0:NY, 0:NX]
x = ((c + 0.5 * (r % 2)) * A).ravel()
y = (r * np.sqrt(3) / 2 * A).ravel()
col = c.ravel()


def write(tmp, start):
    prefix = os.path.join(tmp, "pulse%d" % start)
    for k in range(120):
        t = k * EVERY * DT
        kea = np.where(col == min(int(V * t / A), NX - 1), 1e-9, 1e-12)
        with open("%s.%d.dump" % (prefix, start + k * EVERY), "w") as f:
            f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff pp\n"
                    "0 1\n0 1\n0 1\nITEM: ATOMS id x y vx vy diameter c_kea\n"
                    % (start + k * EVERY, len(x)))
            for i in range(len(x)):
                f.write("%d %.12g %.12g 0 0 %g %.6g\n" % (i + 1, x[i], y[i], D, kea[i]))
    return prefix


def run(*args):
    return subprocess.run([sys.executable, os.path.join(sys.argv[1], "front.py"), "--Y", "8.2e7",
                           "--quiet", *args], capture_output=True, text=True)


def speed(out):
    return float(re.search(r"mean front speed \(NX-2\) D / t = (\S+) m/s", out).group(1))


with tempfile.TemporaryDirectory() as tmp:
    log = os.path.join(tmp, "log.lammps")
    with open(log, "w") as f:
        f.write("timestep        ${dt}\ntimestep        1e-06\n")
    late, early = write(tmp, START), write(tmp, 0)
    p = run("--log", log, late)
    assert p.returncode == 0, p.stderr
    assert "rows %d, rows crossed %d" % (NY, NY) in p.stdout, p.stdout
    # (NX-2) D over the planted crossing time (NX-2) A / V, to one frame
    expected = V * D / A
    assert abs(speed(p.stdout) / expected - 1) < 0.01, (speed(p.stdout), expected)
    q = run("--dt", "1e-6", early)
    assert q.returncode == 0 and speed(q.stdout) == speed(p.stdout), (q.stdout, p.stdout)
    bad = run(late)
    assert bad.returncode != 0 and "ERROR: give the run's log" in bad.stderr, bad.stderr
    bad = run("--log", log, "--dt", "2e-6", late)
    assert bad.returncode != 0 and "contradicts the log's timestep 1e-06" in bad.stderr, bad.stderr
print("front.py: %.2f m/s from a run starting at step %d (planted %.2f)"
      % (speed(p.stdout), START, expected))
