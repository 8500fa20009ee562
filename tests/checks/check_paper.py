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

tools = os.path.abspath(sys.argv[1])
FIGURES = ["fig1_network", "fig2_kinetic_energy", "fig3_depth_gravity", "fig4_amplitude",
           "fig5_speed_time", "fig6_amplitude_mono", "fig7_phase_mono",
           "fig8_displacement_velocity", "fig9_decline", "fig10_amplitude_poly",
           "fig11_phase_poly"]



def numbers(tree, prefix=""):
    """Every number of a results.json tree, by its path (None where a measure
    found nothing, e.g. no phase line)."""
    items = tree.items() if isinstance(tree, dict) else enumerate(tree)
    for key, value in items:
        path = "%s%s" % (prefix, key if isinstance(tree, dict) else "[%d]" % key)
        if isinstance(value, (dict, list)):
            yield from numbers(value, path + ("." if isinstance(value, dict) else ""))
        else:
            yield path, value


# measures of the phase maps (correlations, mean cosines, coherences, mean
# phase differences: all of order 1) include beads whose amplitude is near
# zero, and so the round-off of their phases: these are compared absolutely,
# everything else relative to its own size
PHASE_MEASURES = ("corr", "corr_cos", "amplitude_corr", "phase_cos", "column_phase_cos",
                  "vertical", "horizontal", "roughness")


def differ(key, a, b):
    """Difference of two results over its tolerance: relative 1e-9, or
    absolute 1e-8 for PHASE_MEASURES; 0 for two Nones or two NaNs."""
    if a is None or b is None:
        return 0.0 if a is b else float("inf")
    if math.isnan(a) or math.isnan(b):
        return 0.0 if math.isnan(a) and math.isnan(b) else float("inf")
    if key.rsplit(".", 1)[-1] in PHASE_MEASURES:
        return abs(a - b) / 1e-8
    return abs(a - b) / (abs(a) + 1e-300) / 1e-9


def run_paper(out, np_):
    proc = subprocess.run(["/usr/bin/python3", os.path.join(tools, "paper"), "test", "--out", out,
                           "--np", str(np_), "--lmp", os.environ["GRANWAVE_LMP"]],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    print(proc.stdout.splitlines()[0])
    return json.load(open(os.path.join(out, "results.json"))), proc.stdout


def check_records(out):
    """made.json: a task's stamp changes with its variables and its inputs'
    records, and with the binary; nothing else's does."""
    root = os.path.dirname(tools)
    todo = pipeline.tasks("test")
    base = pipeline.Runner(root, out, lmp=os.environ["GRANWAVE_LMP"]).stamps(todo)
    pack = next(t for t in todo if t.name == "pack_poly_32x16_g9.81")
    pack.variables["P"] = 0.02
    changed = {k for k, v in pipeline.Runner(root, out, lmp=os.environ["GRANWAVE_LMP"])
               .stamps(todo).items() if v != base[k]}
    assert changed == {"pack_poly_32x16_g9.81", "poly_32x16_g9.81",
                       "pulse_poly_32x16_g9.81_A0.01"}, changed
    # inputs that change after the pipeline planned its runs stop the run
    runner = pipeline.Runner(root, out, lmp=os.environ["GRANWAVE_LMP"])
    runner.stamp = base
    try:
        runner.run(pack)
        raise AssertionError("a run whose inputs changed after planning went ahead")
    except RuntimeError as e:
        assert "changed while tools/paper ran" in str(e), e
    pack.variables["P"] = pipeline.POLY_P
    copy = os.path.join(out, "lmp_copy")
    with open(os.environ["GRANWAVE_LMP"], "rb") as f, open(copy, "wb") as g:
        g.write(f.read() + b"\0")
    os.chmod(copy, 0o755)
    other = pipeline.Runner(root, out, lmp=copy).stamps(todo)
    assert all(other[k] != base[k] for k in base), "a changed binary must rerun everything"
    print("records: a packing's P reruns its 3 dependants only; a changed binary reruns all; "
          "inputs changed after planning stop the run")


def check_resume(out):
    """The mono drive, interrupted after step 25000 of 40000 (between two of
    its windows), is continued by tools/paper to the same bits."""
    name = "drive_mono_16x8_g9.81"
    suffixes = (".dump", ".prev.dump", ".early.dump")
    whole = {s: open(os.path.join(out, name + s), "rb").read() for s in suffixes}
    task = next(t for t in pipeline.tasks("test") if t.name == name)
    runner = pipeline.Runner(os.path.dirname(tools), out, lmp=os.environ["GRANWAVE_LMP"])
    for s in suffixes:
        os.remove(os.path.join(out, name + s))
    subprocess.run(runner.command(task) + ["-var", "stopafter", "25000"], cwd=out, check=True)
    assert not os.path.exists(os.path.join(out, name + ".dump"))
    made = json.load(open(os.path.join(out, "made.json")))
    made[name]["state"] = "running"
    json.dump(made, open(os.path.join(out, "made.json"), "w"))
    _, log = run_paper(out, 1)
    assert "1 resumed" in log and "start %s (resumed)" % name in log, log
    for s in suffixes:
        assert open(os.path.join(out, name + s), "rb").read() == whole[s], name + s
    print("resume: interrupted drive continued to the same bits (3 window dumps)")


sys.path.insert(0, tools)
import pipeline  # noqa: E402

with tempfile.TemporaryDirectory() as out, tempfile.TemporaryDirectory() as out2:
    res, _ = run_paper(out, 1)
    report = open(os.path.join(out, "report.md")).read()
    for f in FIGURES:
        assert os.path.getsize(os.path.join(out, f + ".png")) > 10000, f
        assert "(%s.png)" % f in report, f
    serial, parallel = dict(numbers(res)), dict(numbers(run_paper(out2, 2)[0]))
    check_records(out)
    check_resume(out)

assert serial.keys() == parallel.keys()
# means of overlaps that are ~0 on average are the most sensitive: 6e-12 measured
worst, key = max((differ(k, serial[k], parallel[k]), k) for k in serial)
print("np 2 vs serial: %d numbers, largest difference %.2g of its tolerance (%s)"
      % (len(serial), worst, key))
assert worst < 1, "tools/paper --np 2 differs from serial beyond round-off"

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
    print("%s: %d-cycle windows, wall amplitude error %.2g, phase error %.2g, IPR x %.3f"
          % (key, d["window_cycles"], d["wall_amplitude_error"], d["wall_phase_error"],
             d["peaks_x"]["ipr"]))
    assert d["window_cycles"] == 1
    assert d["wall_amplitude_error"] < 1e-6 and d["wall_phase_error"] < 1e-6
    assert d["peaks_x"]["ipr"] >= 1 and d["decline_x"]["far_near"] < 1, \
        "amplitude must decline away from the wall"
    # the windows end at half the drive, one window before the end and at the end
    assert abs(d["time_early"] - 0.02) < 1e-12 and abs(d["time_prev"] - 0.03) < 1e-12
    assert abs(d["time"] - 0.04) < 1e-12
print("PASS")
