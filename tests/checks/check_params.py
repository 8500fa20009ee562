#!/usr/bin/python3
"""The tools take D, g, dt, P and the drive's frequency and acceleration
from the decks (granwave.io.read_params of inputs/in.params, in.packing,
in.drive), not from copies of their own: in a copy of python/, tools/ and
inputs/ whose decks say D = 2 mm, g = 19.62, dt = 5e-7, P = 0.02, freq 200
and accel 9.81, granwave.report, granwave.pipeline and tools/packings see
those values.

usage: check_params.py TOOLS_DIR INPUTS_DIR"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

tools, inputs = sys.argv[1], sys.argv[2]
changed = {"in.params": {"D": "2.0e-3", "g": "19.62", "dt": "5e-7"},
           "in.packing": {"P": "0.02"}, "in.drive": {"freq": "200", "accel": "9.81"}}
with tempfile.TemporaryDirectory() as tmp:
    shutil.copytree(tools, os.path.join(tmp, "tools"))
    shutil.copytree(os.path.join(os.path.dirname(os.path.abspath(tools)), "python"),
                    os.path.join(tmp, "python"))
    shutil.copytree(inputs, os.path.join(tmp, "inputs"))
    for deck, values in changed.items():
        path = os.path.join(tmp, "inputs", deck)
        text = open(path).read()
        for name, value in values.items():
            text, n = re.subn(r"^(variable\s+%s\s+index\s+)\S+" % name, r"\g<1>" + value, text,
                              count=1, flags=re.M)
            assert n == 1, (deck, name)
        open(path, "w").write(text)
    probe = ("import sys, runpy; sys.path.insert(0, %r); from granwave import report, pipeline; "
             "pk = runpy.run_path(%r, run_name='packings'); "
             "print(report.D, pipeline.G, pipeline.DT, pipeline.POLY_P, pipeline.scenes('test')['freq'], pipeline.scenes('test')['accel'], "
             "pk['D'], pk['G'])" % (os.path.join(tmp, "python"), os.path.join(tmp, "tools", "packings")))
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    got = [float(v) for v in out.stdout.split()]
print("report D, pipeline g dt P, report freq accel, packings D g:", got)
assert got == [2e-3, 19.62, 5e-7, 0.02, 200.0, 9.81, 2e-3, 19.62], got
print("PASS")
