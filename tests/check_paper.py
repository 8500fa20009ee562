#!/usr/bin/python3
"""The paper pipeline at its `test` size (tools/paper test: 32 x 16 pulses,
16 x 8 drives over 4 cycles) in a scratch directory, serial and with
--np 2 (every number of results.json equal to round-off), and numbers of
its results.json that the physics fixes.
usage: check_paper.py TOOLS_DIR   (GRANWAVE_LMP in the environment)"""
import json
import math
import os
import subprocess
import sys
import tempfile

tools = sys.argv[1]
FIGURES = ["fig1_network", "fig2_kinetic_energy", "fig3_depth_gravity", "fig4_amplitude",
           "fig5_speed_time", "fig6_amplitude_mono", "fig7_phase_mono",
           "fig8_displacement_velocity", "fig9_decline", "fig10_amplitude_poly",
           "fig11_phase_poly"]



def numbers(tree, prefix=""):
    """Every number of a results.json tree, by its path."""
    for key, value in tree.items():
        if isinstance(value, dict):
            yield from numbers(value, prefix + key + ".")
        elif isinstance(value, list):
            for i, v in enumerate(value):
                yield "%s%s[%d]" % (prefix, key, i), v
        else:
            yield prefix + key, value


def pipeline(out, np_):
    subprocess.run(["/usr/bin/python3", os.path.join(tools, "paper"), "test", "--out", out,
                    "--np", str(np_), "--lmp", os.environ["GRANWAVE_LMP"]], check=True)
    return json.load(open(os.path.join(out, "results.json")))


with tempfile.TemporaryDirectory() as out, tempfile.TemporaryDirectory() as out2:
    res = pipeline(out, 1)
    report = open(os.path.join(out, "report.md")).read()
    for f in FIGURES:
        assert os.path.getsize(os.path.join(out, f + ".png")) > 10000, f
        assert "(%s.png)" % f in report, f
    serial, parallel = dict(numbers(res)), dict(numbers(pipeline(out2, 2)))

assert serial.keys() == parallel.keys()
# means of overlaps that are ~0 on average are the most sensitive: 6e-12 measured
worst = max(abs(serial[k] - parallel[k]) / (abs(serial[k]) + 1e-300) for k in serial)
print("np 2 vs serial: %d numbers, largest relative difference %.2g" % (len(serial), worst))
assert worst < 1e-9, "tools/paper --np 2 differs from serial beyond round-off"

g = res["depth_g9.81"]
print("front: <v> %.2f m/s, exponent %.4f +- %.4f, surface/bottom %.4f"
      % (g["mean"], g["exponent"], g["exponent_err"], g["ratio"]))
# calibration (doc/calibration.md): 43.5 m/s at 64 x 32, faster in shorter boxes
assert 38 < g["mean"] < 58, "front speed outside the calibrated band"
assert math.isfinite(g["exponent"]) and 0 < g["exponent_err"] < 0.05
assert g["exponent"] + 3 * g["exponent_err"] < 1 / 6, "v(h) as steep as the continuum law"
means = [res["depth_A%g" % A]["mean"] for A in (0.005, 0.01, 0.02, 0.04)]
print("mean front speed for A = 0.005 .. 0.04 D:", ["%.2f" % v for v in means])
assert all(a < b for a, b in zip(means, means[1:])), "front speed must grow with amplitude"

cm, cp = res["contacts_mono"], res["contacts_poly"]
print("horizontal/60-degree force sum: mono %.3g, poly %.3g; poly carrying %.3f"
      % (cm["force_ratio"], cp["force_ratio"], cp["carrying"]))
assert cm["n_horizontal"] == 16 * 31 and cm["force_ratio"] < 0.02 and cm["max_ratio"] < 0.06
assert cp["carrying"] > 0.5 and cp["force_ratio"] > 1

for key in ("drive_mono", "drive_poly"):
    d = res[key]
    print("%s: %d cycles, wall amplitude error %.2g, phase error %.2g, IPR x %.3f"
          % (key, d["cycles"], d["wall_amplitude_error"], d["wall_phase_error"], d["ipr_x"]))
    assert d["cycles"] == 4
    assert d["wall_amplitude_error"] < 1e-6 and d["wall_phase_error"] < 1e-6
    assert d["ipr_x"] >= 1 and d["far_near"] < 1, "amplitude must decline away from the wall"
print("PASS")
