#!/usr/bin/python3
"""The Python front door: examples/python/drive_lockin.py, with Debian's
python3-lammps and python/granwave, registers granwave's styles in a
lammps() instance, drives a 16 x 8 packing and reads fix lockin's per-atom
array as numpy: the driven wall's x amplitude is the prescribed A w^2 =
0.5 g to round-off, the beads next to the far wall move with a smaller,
nonzero amplitude, and the array has one row per bead and 6 columns; a
./packing.restart of the user's is left alone and nothing is written there.

usage: check_python.py EXAMPLE PYTHON_DIR PLUGIN.so"""
import os
import re
import subprocess
import sys
import tempfile

example, python_dir, plugin = sys.argv[1:4]
env = dict(os.environ, PYTHONPATH=python_dir, GRANWAVE_PLUGIN=plugin)
with tempfile.TemporaryDirectory() as tmp:
    # a file of the user's where the example runs: left as it was, and
    # nothing written beside it
    mine = os.path.join(tmp, "packing.restart")
    open(mine, "w").write("the user's own file\n")
    out = subprocess.run([sys.executable, example], cwd=tmp, env=env, capture_output=True,
                         text=True)
    assert open(mine).read() == "the user's own file\n", "the example overwrote ./packing.restart"
    assert os.listdir(tmp) == ["packing.restart"], os.listdir(tmp)
print(out.stdout, out.stderr)
assert out.returncode == 0, "the example failed"
shape = re.search(r"beads (\d+), lock-in columns (\d+)", out.stdout)
wall = re.search(r"driven wall: x amplitude (\S+) m/s\^2 \(0.5 g = (\S+)\), (\d+) beads", out.stdout)
far = re.search(r"far side: +x amplitude (\S+) m/s\^2, (\d+) beads", out.stdout)
assert shape and wall and far, "unexpected output"
assert shape.groups() == ("128", "6"), shape.groups()
amplitude, half_g = float(wall.group(1)), 0.5 * 9.81
assert int(wall.group(3)) == 8 and int(far.group(2)) == 8
assert abs(amplitude - half_g) < 1e-9 * half_g, "wall amplitude %r, not 0.5 g" % amplitude
assert 0.0 < float(far.group(1)) < amplitude, far.group(1)
# register() on a closed instance: a Python error, not a segfault
closed = subprocess.run([sys.executable, "-c", "from lammps import lammps; import granwave\n"
                         "lmp = lammps(cmdargs=['-log', 'none', '-screen', 'none'])\n"
                         "lmp.close()\ngranwave.register(lmp)"], env=env, capture_output=True,
                        text=True)
assert closed.returncode == 1 and "this lammps instance is closed" in closed.stderr, \
    (closed.returncode, closed.stderr)
print("PASS: styles registered from Python, lock-in read as numpy, wall at 0.5 g; a closed "
      "instance refused")
