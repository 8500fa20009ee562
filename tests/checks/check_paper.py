#!/usr/bin/python3
"""The paper pipeline at its `test` size (tools/paper test: 32 x 16 pulses,
16 x 8 drives over 4 cycles) in a scratch directory, serial and with
--np 2 (every number of results.json equal to round-off), and numbers of
its results.json that the physics fixes; the drive's window maps as data
(write, read back, redraw) and bad map input.
usage: check_paper.py TOOLS_DIR   (GRANWAVE_LMP in the environment)"""
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

tools = os.path.abspath(sys.argv[1])
FIGURES = ["fig1_network", "fig2_kinetic_energy", "fig3_depth_gravity", "fig4_amplitude",
           "fig5_speed_time", "fig6_amplitude_mono", "fig7_phase_mono",
           "fig8_displacement_velocity", "fig8b_expansion", "fig9_decline",
           "fig10_amplitude_poly", "fig11_phase_poly"]


def numbers(tree, prefix=""):
    """Every number (and text: verdicts) of a results.json tree, by its path
    (None where a measure found nothing, e.g. no phase line)."""
    items = tree.items() if isinstance(tree, dict) else enumerate(tree)
    for key, value in items:
        if key == "run":            # a drive's wall time and ranks: not a result
            continue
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
    absolute 1e-8 for PHASE_MEASURES; 0 for two Nones or two NaNs; for text
    (a verdict, the size) 0 if equal, else inf."""
    if isinstance(a, str) or isinstance(b, str):
        return 0.0 if a == b else float("inf")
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
    # strict JSON: no NaN or Infinity (a measure without a value is null)
    return json.load(open(os.path.join(out, "results.json")),
                     parse_constant=_not_json), proc.stdout


def _not_json(constant):
    raise AssertionError("results.json holds %s, which strict JSON readers refuse" % constant)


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
    course = granwave_io.read_course(os.path.join(out, name + ".ycourse"))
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
    resumed = granwave_io.read_course(os.path.join(out, name + ".ycourse"))
    assert all((a == b).all() for a, b in zip(course, resumed)), "the resumed time course"
    print("resume: interrupted drive continued to the same bits (3 window dumps, %d rows of "
          "the expansion's time course)" % len(course[0]))


def report_only(out):
    """tools/paper test --report-only --out OUT: (return code, output)."""
    proc = subprocess.run(["/usr/bin/python3", os.path.join(tools, "paper"), "test",
                           "--report-only", "--out", out], capture_output=True, text=True)
    return proc.returncode, proc.stdout + proc.stderr


def check_maps(out, scratch):
    """The drive's data as a map file (rp.save_maps) reads back to the
    float32 of every column (the snapshot displacement of the last window
    only); the report redrawn from map files alone gives
    the same verdicts; a map or window dump with a missing column, another
    packing's size, a NaN or a dump cut short stops with an ERROR naming
    file and column."""
    sc = pipeline.scenes("test")
    for key in ("mono", "poly"):
        data = rp.drive_data(out, sc, key)
        path = os.path.join(scratch, "drive_%s.npz" % key)
        rp.save_maps(path, *data)
        back = rp.load_maps(path)
        for w, cols in data[0].items():
            for k, v in cols.items():
                if w not in rp.SNAPSHOT_WINDOWS and k in dr.SNAPSHOT.values():
                    assert k not in back[0][w], (key, w, k)    # left out of the file
                    continue
                assert (back[0][w][k] == v.astype(np.float32)).all(), (key, w, k)
        assert all((a.astype(np.float32) == b).all() for a, b in zip(data[1], back[1]))
        assert (back[2] == data[2]).all() and back[3] == data[3]
    # the report from the map files alone: no window dumps in its directory
    maps_only = os.path.join(scratch, "maps_only")
    shutil.copytree(out, maps_only)
    for f in glob.glob(os.path.join(maps_only, "drive_*")):
        os.remove(f)
    old = rp.maps_file
    rp.maps_file = lambda size, key: os.path.join(scratch, "drive_%s.npz" % key)
    try:
        from_maps = rp.write(maps_only, "test")
    finally:
        rp.maps_file = old
    assert "nan" not in open(os.path.join(out, "report.md")).read(), "nan in the report"
    rows = [r for r in open(os.path.join(out, "report.md")).read().splitlines()
            if r.startswith("|") and "**" in r]
    again = [r for r in open(os.path.join(maps_only, "report.md")).read().splitlines()
             if r.startswith("|") and "**" in r]
    verdicts = [r.rsplit("|", 2)[-2].split(":")[0] for r in rows]
    assert verdicts == [r.rsplit("|", 2)[-2].split(":")[0] for r in again], "verdicts differ"
    assert from_maps["drive_mono"]["peaks_x"]["n_peaks"] == res["drive_mono"]["peaks_x"]["n_peaks"]
    print("maps: %d columns x 3 windows read back to float32; the report from the maps alone "
          "has the same %d verdicts" % (len(data[0]["last"]), len(verdicts)))

    # bad input, each in a copy of the run's directory
    dump = "drive_mono_16x8_g9.81.dump"
    cases = [("missing column", lambda t: t.replace("f_locklast[12]", "f_other[12]"),
              r"drive_mono_16x8_g9.81.dump: no column uy_mean"),
             ("NaN", lambda t: "\n".join(_nan_in(t.split("\n"), "f_locklast[2]")),
              r"drive_mono_16x8_g9.81.dump: column ax_phase is not finite for 1 beads"),
             ("cut short", lambda t: "\n".join(t.split("\n")[:-2]) + "\n",
              r"drive_mono_16x8_g9.81.dump: not a LAMMPS text dump .*127 of its 128 atoms"),
             ("another size", _one_atom_less,
              r"drive_mono_16x8_g9.81.dump.*not rows of 16")]
    for what, edit, pattern in cases:
        bad = os.path.join(scratch, "bad")
        shutil.rmtree(bad, ignore_errors=True)
        shutil.copytree(out, bad)
        p = os.path.join(bad, dump)
        text = edit(open(p).read())
        open(p, "w").write(text)
        before = open(os.path.join(bad, "report.md")).read()
        rc, text = report_only(bad)
        assert rc == 1 and re.search("^ERROR: .*" + pattern, text, re.M), (what, rc, text)
        assert open(os.path.join(bad, "report.md")).read() == before, "a report was written"
        print("bad window dump (%s): %s" % (what, text.strip().splitlines()[-1][:110]))
    # --from-maps without map files of that size
    proc = subprocess.run(["/usr/bin/python3", os.path.join(tools, "paper"), "test",
                           "--from-maps", "--out", os.path.join(scratch, "none")],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and "ERROR: --from-maps: no mono and poly window maps of size " \
        "test" in proc.stderr, proc.stdout + proc.stderr
    # --from-maps runs neither the drives nor what reads their restarts
    proc = subprocess.run(["/usr/bin/python3", os.path.join(tools, "paper"), "full",
                           "--from-maps", "--dry-run", "--out", os.path.join(scratch, "none")],
                          capture_output=True, text=True)
    planned = [ln.split()[0] for ln in proc.stdout.splitlines() if ln.startswith("  ")]
    assert proc.returncode == 0 and planned, proc.stdout + proc.stderr
    assert not [n for n in planned if n.startswith(("drive_", "linear_end_"))], planned
    assert {"linear_mono_256x256_g9.81", "linear_poly_256x256_g9.81"} <= set(planned), planned
    # bench/drive-dt --maps: two map files compared as the bench compares runs
    meta, w = granwave_io.read_maps(os.path.join(scratch, "drive_mono.npz"))
    for cols in w.values():
        if "ax_amp" in cols:
            cols["ax_amp"] = cols["ax_amp"] * np.float32(1.001)
    granwave_io.write_maps(os.path.join(scratch, "scaled.npz"), w, meta)
    bench = os.path.join(os.path.dirname(tools), "bench", "drive-dt")
    out_ = subprocess.run([bench, "--maps", os.path.join(scratch, "drive_mono.npz"),
                           os.path.join(scratch, "scaled.npz")], capture_output=True, text=True,
                          check=True).stdout
    rows = [r.split(" | ") for r in out_.splitlines() if r.startswith("| early") or
            r.startswith("| prev") or r.startswith("| last")]
    assert len(rows) == 3 and all(abs(float(r[2]) - 1e-3) < 2e-6 and float(r[4]) == 0
                                  for r in rows), out_
    print("bench/drive-dt --maps: x amplitudes x 1.001 read as a largest difference of 1e-3")
    # a map file without a column, or not a map file at all
    meta, w = granwave_io.read_maps(os.path.join(scratch, "drive_mono.npz"))
    del w["last"]["uy_mean"]
    granwave_io.write_maps(os.path.join(scratch, "cut.npz"), w, meta)
    for f, pattern in (("cut.npz", r"cut.npz \(last window\): no column uy_mean"),
                       ("bad", r"bad: not a granwave map file")):
        try:
            rp.load_maps(os.path.join(scratch, f))
            raise AssertionError(f + " was read")
        except ValueError as e:
            assert re.search(pattern, str(e)), e
            print("bad map file:", str(e)[:110])


def check_drive_settings(out, scratch):
    """tools/paper test --drive accel=9.81 --drive gamma_n=100 in a copy of a
    run: only the two drives run again, in.drive gets the settings (the pair's
    damping in the log), the report measures the wall against 1 g and says
    so; the report of a run made with other settings is refused."""
    other = os.path.join(scratch, "drive_settings")
    shutil.copytree(out, other)
    cmd = ["/usr/bin/python3", os.path.join(tools, "paper"), "test", "--out", other, "--lmp",
           os.environ["GRANWAVE_LMP"], "--drive", "accel=9.81", "--drive", "gamma_n=100"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    # the drives and the linear responses of their starting and end states at their settings
    assert proc.stdout.startswith("6 runs to do (0 resumed)"), proc.stdout
    for key in ("mono", "poly"):
        log = open(os.path.join(other, "logs", "drive_%s_16x8_g9.81.log" % key)).read()
        assert re.search(r"^pair_coeff \* \* (hertz )?\S+ 100 ", log, re.M), "damping not passed"
    got = json.load(open(os.path.join(other, "results.json")))
    for key in ("drive_mono", "drive_poly"):
        # against the decks' 0.5 g the wall would be 1.0 off
        assert got[key]["wall_amplitude_error"] < 1e-6, (key, got[key]["wall_amplitude_error"])
        assert got[key]["peaks_x"]["ipr"] != res[key]["peaks_x"]["ipr"]
    report = open(os.path.join(other, "report.md")).read()
    assert "continuous drive (100 Hz, 1 g)" in report and \
        "Both drives ran with in.drive -var accel 9.81 -var gamma_n 100" in report, report
    for argv, pattern in (([], r"ran with accel 9.81, not the accel of in.drive asked for "
                               r"\(--drive accel=9.81\)"),
                          (["--drive", "accel=9.81"], r"ran with gamma_n 100, not the gamma_n "
                           "of in.drive"),
                          (["--drive", "accel=9.81", "--drive", "gamma_n=100", "--drive",
                            "gamma_s=1"], r"ran with gamma_s of in.drive, not the gamma_s 1 "
                           r"asked for \(without --drive gamma_s\)")):
        proc = subprocess.run(cmd[:3] + ["--report-only", "--out", other] + argv,
                              capture_output=True, text=True)
        assert proc.returncode == 1 and re.search("ERROR: .*" + pattern, proc.stderr), \
            proc.stdout + proc.stderr
    # the linear reference was made at the drives' settings: one made at others is refused
    for key in ("mono", "poly"):
        assert set(got["drive_" + key]["linear"]) >= {"corr", "corr_early", "open_drive",
                                                      "open_linear", "swing_ratio"}
        logs = {name: open(os.path.join(other, "logs", "%s_%s_16x8_g9.81.log" % (name, key))).read()
                for name in ("linear", "linear_end")}
        for log in logs.values():
            wall = re.search(r"^fix +wall left wall/drive x sine 2\.48\d*e-05 100(\.0)?$", log,
                             re.M)
            damping = re.search(r"^pair_coeff +\* \* \S+ 100 5000$", log, re.M)
            assert wall and damping, "settings not passed"
        # near the end: from the drive's own last restart, at the start of its
        # last chunk (in.drive's 32 of 80000 steps: step 77500), its interior
        # beads at most as far from the start as the drive's thermo (the
        # largest displacement of any bead, walls included, 5 digits) says there
        assert re.search(r"^read_restart +drive_%s_16x8_g9\.81\.restart$" % key,
                         logs["linear_end"], re.M), logs["linear_end"]
        end = got["drive_" + key]["linear"]["end"]
        step = round(end["t"] / granwave_io.inputs_params("in.drive")["dt"])
        drive_log = open(os.path.join(other, "logs", "drive_%s_16x8_g9.81.log" % key)).read()
        dmax = float(re.search(r"^ +%d +(\S+ +){4}(\S+)" % step, drive_log, re.M).group(2))
        print("%s drive at 1 g: at t = %g s (step %d) an interior bead moved %.6g D, any bead "
              "%.6g D (the drive's thermo), the wall's amplitude %.3g D; %s" % (
                  key, end["t"], step, end["moved"], dmax / 1e-3, end["amplitude"], end))
        assert step == 77500 and 0 < end["moved"] <= dmax / 1e-3 * (1 + 1e-4), end
        assert abs(end["amplitude"] - 9.81 / (2 * math.pi * 100) ** 2 / 1e-3) < 1e-12, end
        # the state moved (settling, and its contacts clap at 1 g): another response
        assert end["corr_states"] < 1 - 1e-6, end
        assert 0 < end["swing"], end
    assert "### The drives against the linear response of their starting states" in report
    made = json.load(open(os.path.join(other, "made.json")))
    lin, lin_end = "linear_mono_16x8_g9.81", "linear_end_mono_16x8_g9.81"
    gamma_off = {k: v for k, v in made[lin]["made_from"]["variables"].items() if k != "gamma_n"}
    for name, key, value, pattern in (
            (lin, "variables", dict(made[lin]["made_from"]["variables"], accel="4.905"),
             "linear_mono_16x8_g9.81 ran with accel 4.905, not the accel 9.81 asked for"),
            (lin, "variables", gamma_off, "ran with gamma_n of in.response, not the gamma_n 100"),
            (lin, "deps", {"mono_16x8_g9.81": "0"}, "started from another state than "
             "drive_mono_16x8_g9.81"),
            # the end state of another run of the drive
            (lin_end, "deps", {"drive_mono_16x8_g9.81": "0"}, "linear_end_mono_16x8_g9.81 "
             "started from another state than drive_mono_16x8_g9.81")):
        record = made[name]["made_from"]
        kept = dict(record)
        record[key] = value
        json.dump(made, open(os.path.join(other, "made.json"), "w"))
        proc = subprocess.run(cmd[:3] + ["--report-only", "--out", other] + cmd[7:],
                              capture_output=True, text=True)
        assert proc.returncode == 1 and pattern in proc.stderr, (pattern, proc.stderr)
        record.update(kept)
    json.dump(made, open(os.path.join(other, "made.json"), "w"))
    # a drive whose last run did not finish may have left another run's dumps
    made = json.load(open(os.path.join(other, "made.json")))
    made["drive_mono_16x8_g9.81"]["state"] = "running"
    json.dump(made, open(os.path.join(other, "made.json"), "w"))
    proc = subprocess.run(cmd[:3] + ["--report-only", "--out", other] + cmd[7:],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and "its last run did not finish" in proc.stderr, proc.stderr
    made["drive_mono_16x8_g9.81"]["state"] = "done"
    json.dump(made, open(os.path.join(other, "made.json"), "w"))
    for bad in ("freq=inf", "accel=1e999", "accel=-4.905", "window=0", "duration=abc"):
        proc = subprocess.run(cmd[:3] + ["--drive", bad], capture_output=True, text=True)
        assert proc.returncode == 2 and "needs a finite number" in proc.stderr, (bad, proc.stderr)
    print("--drive: 2 drives rerun with the damping and 1 g, the wall measured against 1 g; "
          "a report asked of other settings or of an unfinished drive refused; infinite, "
          "negative and non-numeric settings refused")
    # the two runs' Sec. IV verdicts side by side, as their reports have them
    proc = subprocess.run(cmd[:3] + ["--matrix", out, other], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    lines = proc.stdout.splitlines()
    assert "%s: 1 g, 100 Hz, 0.04 s, windows of 1, gamma_n 100 |" % other in lines[0] and \
        "%s: 0.5 g, 100 Hz, 0.04 s, windows of 1 |" % out in lines[0], lines[0]
    for d, body in ((out, lines[2:]), (other, lines[2:])):
        rows = [r for r in open(os.path.join(d, "report.md")).read().splitlines()
                if r.startswith("|") and "**" in r and "continuous" not in r]
        sec4 = rows[-len(body):]
        col = 1 if d == out else 2
        assert [r.rsplit("| **", 1)[1].split("**")[0] for r in sec4] == \
            [b.split(" | ")[col].strip(" |") for b in body], d
    for bad, pattern in ((os.path.join(scratch, "none"), "no results.json"),):
        proc = subprocess.run(cmd[:3] + ["--matrix", out, bad], capture_output=True, text=True)
        assert proc.returncode == 1 and pattern in proc.stderr, proc.stderr
    proc = subprocess.run([cmd[0], cmd[1], "quick", "--matrix", out], capture_output=True,
                          text=True)
    assert proc.returncode == 1 and "a test run, not quick" in proc.stderr, proc.stderr
    print("--matrix: %d Sec. IV verdicts of 2 runs side by side, as in their reports; a "
          "directory without results and another size refused" % len(lines[2:]))


def check_dry_run(out, scratch):
    """--dry-run lists what a run would make and makes nothing: none of a
    finished run, its two drives and their four linear references under other
    settings, every run of a new
    directory (which it does not create); a bad argument is refused."""
    paper = ["/usr/bin/python3", os.path.join(tools, "paper"), "test", "--lmp",
             os.environ["GRANWAVE_LMP"], "--dry-run"]
    made = open(os.path.join(out, "made.json")).read()
    new = os.path.join(scratch, "dry")
    for argv, todo in ((["--out", out], []),
                       (["--out", out, "--drive", "accel=1"],
                        ["drive_mono_16x8_g9.81", "linear_mono_16x8_g9.81",
                         "linear_end_mono_16x8_g9.81", "drive_poly_16x8_g9.81",
                         "linear_poly_16x8_g9.81", "linear_end_poly_16x8_g9.81"]),
                       (["--out", new], [t.name for t in pipeline.tasks("test")])):
        proc = subprocess.run(paper + argv, capture_output=True, text=True)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        lines = proc.stdout.splitlines()
        assert lines[0].startswith("%d runs to do" % len(todo)) and \
            [w.strip() for w in lines[1:]] == todo, proc.stdout
    assert open(os.path.join(out, "made.json")).read() == made and not os.path.exists(new)
    for bad, pattern in ((["--bogus"], "unrecognized arguments: --bogus"),
                         (["--matrix", out], "--report-only and --matrix make none")):
        proc = subprocess.run(paper + ["--out", new] + bad, capture_output=True, text=True)
        assert proc.returncode == 2 and pattern in proc.stderr, proc.stderr
    print("--dry-run: 0, 6 and %d runs listed, nothing made; a bad argument and --matrix "
          "refused" % len(todo))


def _nan_in(lines, column):
    """The first atom line of a dump with nan in the given column."""
    head = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    col = lines[head].split()[2:].index(column)
    values = lines[head + 1].split()
    values[col] = "nan"
    lines[head + 1] = " ".join(values)
    return lines


def _one_atom_less(text):
    """A window dump of one atom less: its last row and count."""
    lines = text.rstrip("\n").split("\n")
    k = max(i for i, line in enumerate(lines) if line.startswith("ITEM: NUMBER OF ATOMS"))
    lines[k + 1] = str(int(lines[k + 1]) - 1)
    return "\n".join(lines[:-1]) + "\n"


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(tools)), "python"))
from granwave import drive as dr  # noqa: E402
from granwave import io as granwave_io  # noqa: E402
import numpy as np  # noqa: E402
from granwave import pipeline  # noqa: E402
from granwave import report as rp  # noqa: E402

with tempfile.TemporaryDirectory() as out, tempfile.TemporaryDirectory() as out2:
    res, _ = run_paper(out, 1)
    report = open(os.path.join(out, "report.md")).read()
    for f in FIGURES:
        assert os.path.getsize(os.path.join(out, f + ".png")) > 10000, f
        assert "(%s.png)" % f in report, f
    serial, parallel = dict(numbers(res)), dict(numbers(run_paper(out2, 2)[0]))
    check_records(out)
    check_resume(out)
    check_maps(out, out2)
    check_drive_settings(out, out2)
    check_dry_run(out, out2)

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
