#!/usr/bin/python3
"""Upstream's plugin loader gives granwave's results bit for bit: the lmp of
the LAMMPS granwave is built with (PLUGIN package) loads granwaveplugin.so
and runs bench/in.trajectories (every style; mono and poly packings, serial
and np 2, AVX2 and SSE2 loops); its atoms, bonds and thermo files equal
those of lmp_granwave byte for byte.

usage: check_upstream_loader.py TRAJECTORIES LMP_GRANWAVE UPSTREAM_LMP PLUGIN.so"""
import subprocess
import sys
import tempfile

trajectories, launcher, upstream, plugin = sys.argv[1:5]
size = ["--size", "24", "16", "--steps", "300"]
with tempfile.TemporaryDirectory() as tmp:
    subprocess.run([trajectories, "record", tmp + "/launcher", "--lmp", launcher] + size,
                   check=True)
    subprocess.run([trajectories, "record", tmp + "/upstream", "--lmp", upstream,
                    "--plugin", plugin] + size, check=True)
    same = subprocess.run([trajectories, "compare", tmp + "/launcher", tmp + "/upstream"])
assert same.returncode == 0, "upstream lmp + plugin differs from lmp_granwave"
print("PASS: upstream lmp + plugin load = lmp_granwave, bitwise")
