"""DIR/report.md: the paper's claims next to the numbers measured by the
runs of python/granwave/pipeline.py in DIR, with the figures of python/granwave/figures.py, and
DIR/results.json with the same numbers for tests."""
import math
import os
import re

import numpy as np

from . import ROOT
from . import analysis as an
from . import drive as dr
from . import figures as fg
from .io import (BadInput, inputs_params, read_course, read_dump, read_front, read_local,
                 read_json, read_maps, read_speed, read_timestep, write_json, write_maps)
from .pipeline import (DRIVE_VARS, G, LINEAR_VARS, MADE_REMEDY, POLY_P, drive_variables,
                       linear_variables, scenes)
from .scan import NEAR, against_end, against_linear, linear_correlation, response_grid

D = inputs_params("in.params")["D"]           # bead diameter (m)


def _by_id(d, key):
    a = np.zeros(int(d["id"].max()) + 1)
    a[d["id"].astype(int)] = d[key]
    return a


def timestep(out, name):
    """The time step the run NAME used (its log), so steps convert to time."""
    return read_timestep(os.path.join(out, "logs", name + ".log"))


def contact_modulus(out, name):
    """Y of the run NAME: the first value of the pair_coeff its log echoes."""
    with open(os.path.join(out, "logs", name + ".log")) as f:
        return float(re.findall(r"^pair_coeff\s+\*\s+\*\s+([-+0-9.eE]+)\s", f.read(), re.M)[-1])


def pulses(out, sc, res):
    def path(name, ext):
        return os.path.join(out, name + ext)

    res["Y"] = contact_modulus(out, sc["mono"])
    res["dt"] = timestep(out, sc["mono"])

    # Fig. 1: contact networks of the equilibrated packings
    panels = []
    for key in ("mono", "poly"):
        bonds = read_local(path(sc[key], ".network"))
        _, d = read_dump(path(sc[key], ".network.dump"))
        xi, yi = _by_id(d, "x"), _by_id(d, "y")
        res["contacts_" + key] = an.contact_stats(bonds, yi, D)
        panels.append((key + "disperse", bonds, xi, yi))
    figs = [fg.network(out, panels, (min(sc["NX"], 40), min(sc["NY"], 20)))]

    # Fig. 2: kinetic energy shortly before the front reaches the far wall
    panels = []
    for key in ("mono", "poly"):
        step, d = read_dump(path(sc[key], ".kemap.dump"))
        panels.append(("%sdisperse, A = 0.01 D" % key, d["x"], d["y"], an.kinetic_energy(d),
                       step * timestep(out, sc[key])))
    figs.append(fg.kemap(out, panels))

    def profile(name):
        """h, v and its error per row (nan where the front did not pass the
        fit window, left out of fits and figures) and the depth profile"""
        row, v, err, n, passed = read_speed(path(name, ".speed"))
        try:
            prof = an.depth_profile(v, D, passed)
        except ValueError as e:
            raise BadInput("%s: %s" % (path(name, ".speed"), e))
        res["rows_not_passed"][name] = prof["rows_not_passed"]
        return an.depth(len(v), D), np.where(passed, v, np.nan), np.where(passed, err, np.nan), prof

    res["rows_not_passed"] = {}

    # Fig. 3: two gravities and the half-height box
    curves = []
    gravities = sc["gravities"]
    for g in gravities:
        if g != gravities[0] and not os.path.exists(path(sc["gravity"][g], ".speed")):
            # a stronger gravity's run that did not finish: the report says so
            res.setdefault("not_run", []).append(sc["gravity"][g])
            continue
        h, v, err, res["depth_g%g" % g] = profile(sc["gravity"][g])
        curves.append(("%dx%d, g = %g m/s^2" % (sc["NX"], sc["NY"], g), h, v, err))
    h2, v2, e2, res["depth_half"] = profile(sc["half"])
    h1, v1, _, _ = profile(sc["gravity"][gravities[0]])
    k = len(v2)
    diff = v2 - v1[-k:]          # same depths: the top k rows of the full box
    res["half_vs_full"] = dict(mean_offset=float(np.nanmean(diff)),
                               shape_rms=float(np.nanstd(diff)),
                               full_range=float(np.nanmax(v1[-k:]) - np.nanmin(v1[-k:])))
    curves.append(("%dx%d (half height), g = %g m/s^2" % (sc["NX"], sc["NY"] // 2, gravities[0]),
                   h2, v2, e2))
    figs.append(fg.depth_curves(out, "fig3_depth_gravity.png",
                                "front velocity vs depth (fix front/speed, 20-80 % of the width)",
                                curves, "front velocity (m/s)"))

    # Fig. 4: amplitudes, mean removed
    curves = []
    for A, name in sc["amplitudes"].items():
        h, v, err, res["depth_A%g" % A] = profile(name)
        mean = res["depth_A%g" % A]["mean"]
        curves.append(("A = %g D, <v> = %.2f m/s" % (A, mean), h, v - mean, err))
    figs.append(fg.depth_curves(out, "fig4_amplitude.png",
                                "front velocity vs depth, mean <v> removed, g = %g m/s^2"
                                % sc["gravities"][0],
                                curves, "v - <v> (m/s)"))
    res["depth_poly"] = profile(sc["poly"])[3]
    res["poly_vs_mono_speed"] = res["depth_poly"]["mean"] / res["depth_A0.01"]["mean"]

    # Fig. 5: front speed versus time
    curves = []
    width = (sc["NX"] - 1) * D
    for label, name in [("mono A = %g D" % A, n) for A, n in sc["amplitudes"].items()] + \
            [("poly A = 0.01 D", sc["poly"])]:
        steps, xf = read_front(path(name, ".front"))
        tc, v, e, _, _ = an.speed_vs_time(steps, xf, timestep(out, name), width)
        curves.append((label, tc, v, e))
        res["speed_time_" + label.replace(" = ", "").replace(" ", "_")] = dict(
            t=tc.tolist(), v=v.tolist(), first=float(v[0]), last=float(v[-1]),
            decrease=float(1 - v[-1] / v[0]))
    figs.append(fg.speed_time(out, curves))
    return figs


WINDOWS = (("last", ".dump"), ("prev", ".prev.dump"), ("early", ".early.dump"))
# the windows whose snapshot displacement (drive.SNAPSHOT) the measures read;
# the map files leave it out of the others
SNAPSHOT_WINDOWS = ("last",)


def maps_file(size, key):
    """The committed window maps of a size's drive (doc/figures/SIZE/maps)."""
    return os.path.join(ROOT, "doc", "figures", size, "maps", "drive_%s.npz" % key)


def read_windows(prefix, dt):
    """A drive's three window dumps PREFIX.dump, .prev.dump, .early.dump
    ({window: columns, as drive.window_columns}) and meta: their steps and
    end times at the time step dt."""
    windows, meta = {}, {}
    for w, suffix in WINDOWS:
        path = prefix + suffix
        step, d = read_dump(path)
        windows[w] = dr.window_columns(d, path)
        meta[w + "_step"], meta[w + "_time"] = step, step * dt
    return windows, meta


def drive_data(out, sc, key):
    """One drive's data for Sec. IV: its windows ({window: columns, as
    drive.window_columns}), the expansion's time course, the loaded
    horizontal bonds of its packing and meta (steps and times of the
    windows' ends, the last window's whole cycles, the time step), from
    the run's outputs in out."""
    name = sc["drive_" + key]
    dt = timestep(out, name)
    windows, meta = read_windows(os.path.join(out, name), dt)
    meta["dt"] = dt
    log = open(os.path.join(out, "logs", name + ".log")).read()
    meta["window_cycles"] = int(float(re.findall(r"^drive: (\S+) whole cycles", log, re.M)[-1]))
    course = read_course(os.path.join(out, name + ".ycourse"))
    # the contact network of the drive's packing: the pulse's, where the
    # pulses run on the same packing (the full size); else none (the bond
    # rows are then not decidable)
    same = (sc["NX"], sc["NY"]) == (sc["DNX"], sc["DNY"])
    bonds = dr.loaded_horizontal(read_local(os.path.join(out, sc[key] + ".network"))) \
        if same else np.zeros((0, 2), int)
    meta["network"] = bool(same)
    made = made_record(out).get(name, {})
    meta["run"] = dict(wall=made.get("wall", float("nan")), np=made.get("np", 0))
    if "made_from" in made:
        # the report's drive settings are those the drive ran with, and a
        # drive that did not finish may have left another run's window dumps
        check_settings(name, made, drive_variables(sc["size"], sc["drive"]), DRIVE_VARS,
                       "in.drive")
    return windows, course, bonds, meta


def check_settings(name, made, asked, keys, deck):
    """A BadInput unless the run NAME (its made.json record) finished and ran
    with ASKED's settings of KEYS ({key: value as text}; a key set in both
    or in neither, equal as numbers), DECK's defaults otherwise."""
    if made.get("state") != "done":
        raise BadInput("%s: its last run did not finish (made.json: %s); tools/paper with "
                       "its settings continues it" % (name, made.get("state")))
    ran = made["made_from"]["variables"]
    for k in keys:
        want, got = asked.get(k), ran.get(k)
        if (want is None) != (got is None) or (got is not None and float(got) != float(want)):
            raise BadInput("%s ran with %s %s, not the %s %s asked for (%s)" % (
                name, k, got or "of " + deck, k, want or "of " + deck,
                "without --drive %s" % k if got is None else "--drive %s=%s" % (k, got)))


def made_record(out):
    """out's record of its runs (made.json)."""
    return read_json(os.path.join(out, "made.json"), MADE_REMEDY)


def _linear_record(out, sc, name):
    """The dump and the deps of out's linear response task NAME, (None,
    None) where out has none; a BadInput if it has no record, was made with
    other settings than the drive's or did not finish."""
    path = os.path.join(out, name + ".dump")
    if not os.path.exists(path):
        return None, None
    made = made_record(out)
    if "made_from" not in made.get(name, {}):
        raise BadInput("%s: no record in %s; tools/paper %s --out %s remakes it" % (
            path, os.path.join(out, "made.json"), sc["size"], out))
    check_settings(name, made[name], linear_variables(sc["drive"]), LINEAR_VARS, "in.response")
    return path, made[name]["made_from"]["deps"]


def _other_state(name, drive, sc, out):
    return BadInput("%s started from another state than %s (made.json); tools/paper %s --out %s "
                    "remakes it" % (name, drive, sc["size"], out))


def linear_start(out, sc, key):
    """The linear response of a drive's starting state (pipeline's linear
    task: in.response at the drive's settings) on the lattice grid; None
    where out has none; a BadInput as _linear_record's, or if it started
    from another state than the drive's record did."""
    name, drive = sc["linear_" + key], sc["drive_" + key]
    path, deps = _linear_record(out, sc, name)
    if path is None:
        return None
    drive_rec = made_record(out).get(drive, {}).get("made_from")
    if drive_rec and drive_rec["deps"] != deps:
        raise _other_state(name, drive, sc, out)
    return response_grid(path, D)


def linear_end(out, sc, key, start):
    """The linear response of the state near a drive's end (its last
    restart, written at in.drive's last stop before the end, a chunk's or a
    window's end) on the grid of start (linear_start's); None where out has
    none; a BadInput as _linear_record's, or if it was made from another
    run of the drive."""
    name, drive = sc["linear_end_" + key], sc["drive_" + key]
    path, deps = _linear_record(out, sc, name)
    if path is None:
        return None
    if deps != {drive: made_record(out).get(drive, {}).get("stamp")}:
        raise _other_state(name, drive, sc, out)
    return response_grid(path, D, start["id"])


def save_maps(path, windows, course, bonds, meta):
    """drive_data's output as one map file (granwave_io.write_maps), the
    snapshot displacement of the last window only."""
    kept = {w: {k: v for k, v in cols.items()
                if w in SNAPSHOT_WINDOWS or k not in dr.SNAPSHOT.values()}
            for w, cols in windows.items()}
    write_maps(path, dict(kept, course=dict(zip(("step", "t", "near", "far", "all"), course)),
                          bonds=dict(id1=bonds[:, 0], id2=bonds[:, 1])), meta)


def load_maps(path):
    """save_maps' file back as drive_data's tuple."""
    meta, w = read_maps(path)
    for k in ("course", "bonds") + tuple(x for x, _ in WINDOWS):
        if k not in w:
            raise BadInput("%s: no %s in the map file" % (path, k))
    c = w.pop("course")
    b = w.pop("bonds")
    windows = {k: dr.window_columns(v, "%s (%s window)" % (path, k), k in SNAPSHOT_WINDOWS)
               for k, v in w.items()}
    return (windows, tuple(c[k] for k in ("step", "t", "near", "far", "all")),
            np.stack([b["id1"], b["id2"]], 1).astype(int), meta)


def drive_grids(windows, meta, nx, where):
    """The windows on the lattice grid of the beads' positions at the
    drive's start (drive.lockin_maps), each with its end time; where(w):
    the window's file, for errors."""
    grids = {}
    start = dr.drive_start(dr.window_columns(windows["last"], where("last")))
    for w, _ in WINDOWS:
        grids[w] = dr.lockin_maps(windows[w], nx, where(w), w in SNAPSHOT_WINDOWS, start)
        grids[w]["time"] = meta[w + "_time"]
    return grids


def drive_numbers(w, course, bonds, D, freq, accel):
    """Every Sec. IV measure (python/granwave/drive.py) of one drive's windows w, its
    expansion's time course and its packing's loaded horizontal bonds; the
    drive at freq (Hz) and accel (m/s^2)."""
    last, prev, early = w["last"], w["prev"], w["early"]
    x, y = last["x"], last["y"]
    px, py = dr.peaks(last["ax_amp"], x, y, D), dr.peaks(last["ay_amp"], x, y, D)
    pe = dr.peaks(early["ax_amp"], early["x"], early["y"], D)
    wall = last["ax_amp"][1:, 0]          # left column above the bottom corner
    jumps_early = dr.phase_jumps(early, D)
    decl_x, decl_y = dr.decline(last["ax_amp"]), dr.decline(last["ay_amp"])
    return dict(
        time=last["time"], time_prev=prev["time"], time_early=early["time"],
        wall_amplitude_error=float(np.max(np.abs(wall / accel - 1))),
        wall_phase_error=float(np.max(np.abs(np.abs(last["ax_phase"][1:, 0]) - np.pi))),
        decline_x=decl_x, decline_y=decl_y, peaks_x=px, peaks_y=py, peaks_x_early=pe,
        peak_persistence=dr.peak_persistence(px["peaks"], pe["peaks"]),
        standing_x=dr.map_similarity(prev, last, "ax"),
        standing_y=dr.map_similarity(prev, last, "ay"),
        early_last_x=dr.map_similarity(early, last, "ax"),
        jumps=dr.phase_jumps(last, D), jumps_y=dr.phase_jumps(last, D, "ay"),
        jumps_early=jumps_early, noisy=dr.noisy_region(jumps_early["line"], last, D),
        expansion=dr.expansion(last, D), expansion_snapshot=dr.expansion(last, D, "dy"),
        course=dr.expansion_course(*course), faults=dr.faults(last, D),
        velocity_phase=dr.velocity_phase(last, freq),
        velocity_structure=dr.explained(last["vx"]),
        verticality=dr.verticality(last["ax_phase"]),
        borders=dr.borders(last["ax_phase"], x, y, D),
        phase_speed=dr.phase_speed(last, freq, D),
        chains_surface=dr.surface_chains(last, bonds),
        chains_all=dr.surface_chains(last, bonds, -1),
        max_displacement=float(last["d"].max()))


def drives(out, size, sc, res, maps=False):
    figs, declines, grids, courses = [], [], {}, {}
    for key, fig_a, fig_p, title in (
            ("mono", "fig6_amplitude_mono.png", "fig7_phase_mono.png", "monodisperse"),
            ("poly", "fig10_amplitude_poly.png", "fig11_phase_poly.png", "polydisperse")):
        name = sc["drive_" + key]
        suffix = dict(WINDOWS)
        if not maps and os.path.exists(os.path.join(out, name + ".dump")):
            data = drive_data(out, sc, key)

            def where(w):
                return os.path.join(out, name + suffix[w])
        else:
            path = maps_file(size, key)
            if sc["drive"] or not os.path.exists(path):   # the maps are of the decks' drive
                raise FileNotFoundError(2, "no drive output", os.path.join(out, name + ".dump"))
            data = load_maps(path)

            def where(w):
                return "%s (%s window)" % (path, w)
        windows, course, bonds, meta = data
        w = drive_grids(windows, meta, sc["DNX"], where)
        grids[key], courses[title] = w["last"], course
        cycles = meta["window_cycles"]
        res["drive_" + key] = dict(drive_numbers(w, course, bonds, D, sc["freq"], sc["accel"]),
                                   window_cycles=cycles, network=meta["network"],
                                   run=dict(meta["run"], name=name), dt=float(meta["dt"]))
        lin = linear_start(out, sc, key)
        if lin is not None:
            res["drive_" + key]["linear"] = dict(
                against_linear(w["last"], lin, sc["freq"], D, sc["accel"]),
                corr_early=linear_correlation(w["early"], lin, D))
            lin_end = linear_end(out, sc, key, lin)
            if lin_end is not None:
                res["drive_" + key]["linear"]["end"] = dict(
                    against_end(w["last"], lin, lin_end, D,
                                sc["accel"] / (2 * math.pi * sc["freq"]) ** 2, sc["freq"]),
                    t=lin_end["step"] * float(meta["dt"]))
        label = "%s, %d x %d, cycles %d-%d of %d at %g Hz" % (
            title, sc["DNX"], sc["DNY"], round((w["last"]["time"]) * sc["freq"]) - cycles,
            round(w["last"]["time"] * sc["freq"]), round(sc["duration"] * sc["freq"]), sc["freq"])
        figs.append(fg.amplitude_maps(out, fig_a, label, w["last"]))
        figs.append(fg.phase_maps(out, fig_p, label, w["last"]))
        if key == "mono":
            figs.append(fg.displacement_velocity(out, w["last"], w["last"]["time"]))
        declines.append((title, w["last"]["ax_amp"]))
    res["drive_mono_vs_poly"] = dr.phase_similarity(grids["mono"]["ax_phase"],
                                                    grids["poly"]["ax_phase"])
    figs.append(fg.expansion(out, [("monodisperse", grids["mono"]),
                                   ("polydisperse", grids["poly"])], courses, D))
    figs.append(fg.decline(out, declines, D))
    return figs


def _f(x, digits=3):
    """A number for the report; "-" for a measure that has none (nan or
    infinite)."""
    return "-" if not math.isfinite(x) else "%.*g" % (digits, x)


def _verdict(rule):
    """A rule's (verdict, why) as the report's cell."""
    return "**%s**: %s" % rule


def _line_text(ln, D):
    if ln is None:
        return "no line"
    return ("longest line %s D long at %s deg to the horizontal (spread %s), centred at "
            "x = %s D, y = %s D" % (_f(ln["length"] / D), _f(ln["angle"]), _f(ln["spread"], 2),
                                    _f(ln["x"] / D), _f(ln["y"] / D)))


def _jumps_text(j, D):
    return "%d pairs (neighbours or %d steps apart) differ by more than pi/2; %s%s" % (
        j["n_jumps"], dr.SHARP, _line_text(j["line"], D),
        ", phase step across it %s rad" % _f(j["step"], 2) if j["line"] else "")


def _peaks_text(p):
    return "%d peaks (%d isolated beads above %g x trend), largest %s; share of sum a^2 %s" % (
        p["n_peaks"], p["isolated"], dr.PEAK, ", ".join(
            "(%d, %d) %s x, %d beads" % (q["row"], q["column"], _f(q["residual"], 2), q["size"])
            for q in p["peaks"][:3]) or "none", _f(p["share"], 2))


def drive_rows(res, sc):
    """The claims of Sec. IV, each with its measure and its rule's verdict
    (python/granwave/drive.py; doc/paper.md)."""
    dm, dp, mp = res["drive_mono"], res["drive_poly"], res["drive_mono_vs_poly"]
    width, height = (sc["DNX"] - 1) * D, (sc["DNY"] - 1) * dr.ROW * D
    rows = ["## Sec. IV: continuous drive (%g Hz, %g g)" % (sc["freq"], sc["accel"] / G), "",
            "Maps of the lock-in window of the last %d cycles (t = %s - %s s); \"prev\" "
            "is the window before it, \"early\" the one ending at t = %s s; displacements "
            "are window means (in.drive's displacement lock-in) unless called a snapshot. "
            "Measures and verdict rules: doc/paper.md.%s" % (
                dm["window_cycles"], _f(dm["time_prev"], 4), _f(dm["time"], 4),
                _f(dm["time_early"], 4), " Both drives ran with in.drive %s (tools/paper "
                "--drive), not the decks' values." % " ".join(
                    "-var %s %s" % kv for kv in sorted(sc["drive"].items()))
                if sc["drive"] else ""),
            "", "| paper's claim | measured | verdict |", "|---|---|---|"]

    res["sec4"] = []

    def row(claim, measured, rule):
        rows.append("| %s | %s | %s |" % (claim, measured, _verdict(rule)))
        res["sec4"].append(dict(claim=claim, verdict=rule[0]))

    def dec(d):
        length = d["decay_length"]
        return "%s, %s" % ("%s D" % _f(length) if math.isfinite(length) else "no decay",
                           _f(d["far_near"], 2))
    row("the amplitudes decline with the distance from the driven wall (Fig. 9)",
        "column-mean amplitude, %d columns next to each wall left out: exponential decay "
        "length, far/near quarter: x %s mono, %s poly; y %s mono, %s poly" % (
            dm["decline_x"]["wall_layer"], dec(dm["decline_x"]), dec(dp["decline_x"]),
            dec(dm["decline_y"]), dec(dp["decline_y"])),
        dr.rule_decline(dm["decline_x"], dp["decline_x"]))
    for key, d in (("mono", dm), ("poly", dp)):
        row("strong localisation of the amplitude peaks (%s)" % key,
            "x: %s; y: %s; IPR of the raw x amplitude %s" % (
                _peaks_text(d["peaks_x"]), _peaks_text(d["peaks_y"]), _f(d["peaks_x"]["ipr"])),
            dr.rule_localised(d["peaks_x"]))
    row("the resulting patterns are far from regular (mono, Figs. 6, 7)",
        "robust rms of ln(x amplitude / local trend): %s (y %s); white speckle 0.57" % (
            _f(dm["peaks_x"]["irregularity"]), _f(dm["peaks_y"]["irregularity"])),
        dr.rule_irregular(dm["peaks_x"]))
    for key, d in (("mono", dm), ("poly", dp)):
        pe, px = d["peaks_x_early"], d["peaks_x"]
        el = d["early_last_x"]
        row("the distribution and size of the peaks still change with time (%s)" % key,
            "x peaks: %d at t = %s s, %d at t = %s s; %s; early against last window: "
            "correlation of log amplitude %s, phase cos %s" % (
                pe["n_peaks"], _f(d["time_early"], 4), px["n_peaks"], _f(d["time"], 4),
                "%.0f %% of the late peaks within 2 beads of an early one"
                % (100 * d["peak_persistence"]) if px["n_peaks"] else "no late peaks",
                _f(el["amplitude_corr"], 4), _f(el["phase_cos"], 4)),
            dr.rule_peaks_change(px, d["peak_persistence"]))
    for key, d in (("mono", dm), ("poly", dp)):
        sx, sy = d["standing_x"], d["standing_y"]
        row("a standing wave: the structure hardly changes after some time (%s)" % key,
            "last against previous window: correlation of log amplitude x %s, y %s; mean cos "
            "of the phase difference x %s, y %s" % (
                _f(sx["amplitude_corr"]), _f(sy["amplitude_corr"]), _f(sx["phase_cos"]),
                _f(sy["phase_cos"])),
            dr.rule_standing(sx))
    row("mono: a very sharp phase shift on the right side, extending downwards at 60 degrees "
        "(Fig. 7, x phase)", "x phase: " + _jumps_text(dm["jumps"], D),
        dr.rule_phase_line(dm["jumps"], width, height))
    row("mono: the same in the y phase (Fig. 7, right)", "y phase: " + _jumps_text(dm["jumps_y"], D),
        dr.rule_phase_line(dm["jumps_y"], width, height))
    row("mono: the sharp phase shift lies on the fault line (its cause)",
        "phase-shift line: %s; fault line: %s%s" % (
            _line_text(dm["jumps"]["line"], D), _line_text(dm["faults"]["line"], D),
            "; mean distance %s D, angle %s deg" % tuple(
                _f(v) for v in (lambda a: (a[0] / D, a[1]))(
                    dr.line_distance(dm["jumps"]["line"], dm["faults"]["line"])))
            if dm["jumps"]["line"] and dm["faults"]["line"] else ""),
        dr.rule_shift_on_fault(dm["jumps"], dm["faults"], height, D))
    row("sharp phase shifts in most cases disappeared after a while, replaced by a noisy "
        "region (mono; the paper: other parameters)",
        "early window (t = %s s): %s; last window: %s; phase roughness where the early line "
        "was / average %s" % (_f(dm["time_early"], 4), _jumps_text(dm["jumps_early"], D),
                              _jumps_text(dm["jumps"], D), _f(dm["noisy"])),
        dr.rule_replaced_by_noise(dm["jumps_early"], dm["jumps"], dm["noisy"], height))
    c = dm["course"]
    row("mono: when the drive starts, the packing starts to expand in y (its time course)",
        "mean y displacement once a cycle (fig8b): near quarter above %g D from t = %s on; "
        "at the end near %s D, far %s D, all %s D" % (
            dr.RISE, "%s s" % _f(c["onset"], 3) if c["onset"] == c["onset"] else "- (never)",
            _f(c["near_end"], 2), _f(c["far_end"], 2),
            _f(c["whole_end"], 2)),
        dr.rule_starts_to_expand(c))
    ex, es = dm["expansion"], dm["expansion_snapshot"]
    row("mono: the packing expands in y near the driven wall and shrinks opposite it (Fig. 8)",
        "window-mean y displacement of the columns: quarter next to the wall %s D, opposite "
        "quarter %s D; %s of the columns rose by more than %g D; first sinking column %d "
        "(snapshot at the end: %s D, %s D)" % (
            _f(ex["near"], 2), _f(ex["far"], 2), _f(ex["rising"], 2), dr.RISE,
            ex["first_sinking"], _f(es["near"], 2), _f(es["far"], 2)),
        dr.rule_expansion(ex))
    fa = dm["faults"]
    row("mono: a fault line of vertical offsets between neighbours, typically at 60 degrees",
        "window-mean y-displacement offsets of horizontal neighbours: largest %s D at (row, "
        "column) %s; median %s D; %d pairs above 10 x the median and %g D, %s" % (
            _f(fa["largest"][0]["offset"], 2), ", ".join(
                "(%d, %d)" % (f["row"], f["column"]) for f in fa["largest"][:5]),
            _f(fa["median"], 2), fa["n_strong"], dr.FAULT_FLOOR, _line_text(fa["line"], D)),
        dr.rule_fault(fa, height))
    vm, vp = dm["velocity_phase"], dp["velocity_phase"]
    row("the velocity field is correlated with the x-phase field (mono and poly)",
        "correlation of vx at the end with -A_x cos(phi_x)/omega: %s (mono), %s (poly); with "
        "-cos(phi_x) alone: %s, %s" % (_f(vm["corr"]), _f(vp["corr"]), _f(vm["corr_cos"]),
                                       _f(vp["corr_cos"])),
        dr.rule_velocity_phase(vm, vp))
    sm, sp = dm["velocity_structure"], dp["velocity_structure"]
    row("the velocity field shows the same vertical structure (Fig. 8)",
        "share of the variance of vx explained by column means / by row means: %s / %s "
        "(mono), %s / %s (poly)" % (_f(sm["columns"]), _f(sm["rows"]), _f(sp["columns"]),
                                    _f(sp["rows"])),
        dr.rule_vertical_velocity(sm, sp))
    bm, bp = dm["borders"], dp["borders"]
    vtm, vtp = dm["verticality"], dp["verticality"]
    row("the x phase shows only vertical structures (no mirage: no bands bending upwards)",
        "lines of equal x phase: %d (mono), %d (poly), median tilt abs(dx/dy) %s, %s; phase "
        "coherence along columns / rows %s / %s (mono), %s / %s (poly)" % (
            bm["n_lines"], bp["n_lines"], _f(bm["tilt"], 2), _f(bp["tilt"], 2),
            _f(vtm["vertical"]), _f(vtm["horizontal"]), _f(vtp["vertical"]),
            _f(vtp["horizontal"])),
        dr.rule_vertical_phase(bm, bp))
    for key, d in (("mono", dm), ("poly", dp)):
        s = d["phase_speed"]
        row("the depth dependence of the speed during the drive is not the power law "
            "h^(1/6) (%s)" % key,
            "x phase along the rows, near half: %s of the rows travel; b of speed ~ depth^b "
            "%s; median speed %s m/s" % (
                _f(s["travelling"], 2), _f(s["exponent"], 2),
                _f(np.nanmedian(s["speed"])) if np.isfinite(s["speed"]).any() else "-"),
            dr.rule_phase_speed(s))
    row("still there is sound propagation on the surface",
        "surface row's mean x amplitude (near half) over all rows': %s (mono), %s (poly)" % (
            _f(dm["phase_speed"]["surface_amplitude"]), _f(dp["phase_speed"]["surface_amplitude"])),
        dr.rule_surface(dm["phase_speed"], dp["phase_speed"]))
    row("poly: more irregular than mono",
        "robust rms of ln(x amplitude / trend): %s (poly), %s (mono)" % (
            _f(dp["peaks_x"]["irregularity"]), _f(dm["peaks_x"]["irregularity"])),
        dr.rule_more_irregular(dm["peaks_x"], dp["peaks_x"]))
    row("poly: the x phase keeps the vertical structure of the mono case",
        "mono against poly x phase: mean cos of the difference per bead %s, of the column "
        "means %s" % (_f(mp["phase_cos"]), _f(mp["column_phase_cos"])),
        dr.rule_similar_phase(mp))
    fuzzier = dr.rule_fuzzier(bm, bp)
    row("poly: fuzzier borders of the areas of the same phase",
        "raggedness of the lines of equal x phase (rms about a smooth curve): %s D (poly, %d "
        "lines), %s D (mono, %d)" % (_f(bp["raggedness"]), bp["n_lines"], _f(bm["raggedness"]),
                                     bm["n_lines"]), fuzzier)

    def chains(s):
        if not res["drive_poly"]["network"]:
            return "no contact network of the drive's packing at this size (the pulses' " \
                "packings are another size)"
        return "%d loaded horizontal bonds in %d rows: x-phase difference across them %s rad, " \
            "across other horizontal pairs %s rad (ln amplitude ratio %s, %s)" % (
                s["n_loaded"], s["rows"], _f(s["phase_loaded"], 2), _f(s["phase_other"], 2),
                _f(s["amp_loaded"], 2), _f(s["amp_other"], 2))
    row("poly: the fuzziness is due to chains of horizontal bonds, along which sound travels "
        "faster", "all rows: " + chains(dp["chains_all"]),
        dr.rule_chains_cause_fuzziness(fuzzier, dp["chains_all"]))
    row("poly: at the surface, small chains of horizontal bonds oscillate coherently in x",
        "top rows: " + chains(dp["chains_surface"]), dr.rule_surface_chains(dp["chains_surface"]))
    exp_, fp = dp["expansion"], dp["faults"]
    row("poly: no apparent faults, because the whole system expands",
        "%s of the columns rose by more than %g D (window-mean y displacement %s D near the "
        "wall, %s D opposite); largest neighbour offset %s D (mono %s D); %s" % (
            _f(exp_["rising"], 2), dr.RISE, _f(exp_["near"], 2), _f(exp_["far"], 2),
            _f(fp["largest"][0]["offset"], 2), _f(fa["largest"][0]["offset"], 2),
            _line_text(fp["line"], D)),
        dr.rule_poly_expands(exp_, fp, height))
    err = max(dm["wall_amplitude_error"], dp["wall_amplitude_error"])
    row("driven wall: 0.5 g at 100 Hz (here: the drive imposed)",
        "lock-in at the wall: max of abs(A/(%g m/s^2) - 1) = %s (mono), %s (poly); phase within "
        "%s rad of pi" % (sc["accel"], _f(dm["wall_amplitude_error"], 2),
                          _f(dp["wall_amplitude_error"], 2),
                          _f(max(dm["wall_phase_error"], dp["wall_phase_error"]), 2)),
        (dr.AGREES, "the imposed drive, to round-off") if err < 1e-6 else
        (dr.DISAGREES, "the wall is off the imposed drive"))
    return rows + [""]


def linear_rows(res, sc):
    """The drives against the linear response of their starting states and
    of the states near their ends."""
    rows = ["### The drives against the linear response of their starting states", ""]
    lm, lp = (res["drive_%s" % k].get("linear") for k in ("mono", "poly"))
    if lm is None or lp is None:
        return rows + ["Not computed: tools/paper %s --out DIR (without --report-only) runs the "
                       "responses (compute linear/response, seconds)." % sc["size"], ""]
    rows += ["compute linear/response (inputs/in.response) of the equilibrated state each "
             "drive starts from, at the drive's frequency, acceleration and damping, against "
             "the drive's last window (the correlation also against the early one, which ends "
             "at half the drive); a bond opens where its oscillation (the drive's first "
             "harmonic) reaches its static overlap. The response of the state near each "
             "drive's end (its last restart, at in.drive's last stop before the end) tells the "
             "packing's own change (settling) from the drive's nonlinearity: a drive that "
             "follows its changed state correlates with that state's response. The restart is "
             "a snapshot, each bead displaced by its oscillation there (up to about its "
             "amplitude), so it tells the state's own change only where the move is well "
             "above the largest amplitude of an interior bead in the last window.", "",
             "| | mono | poly |", "|---|---|---|"]
    for label, fmt in (
            ("complex correlation of the x maps (interior; 1: the same map): last window "
             "/ early window", lambda d: "%s / %s" % (_f(d["corr"], 4), _f(d["corr_early"], 4))),
            ("x peaks (Sec. IV's measure): drive / linear response",
             lambda d: "%d / %d" % (d["peaks_drive"], d["peaks_linear"])),
            ("touching bonds that open every cycle: drive / linear prediction",
             lambda d: "%s / %s of %d" % (_f(d["open_drive"], 3), _f(d["open_linear"], 3),
                                          d["touching"])),
            ("a bond's swing in the drive over the linear prediction (median)",
             lambda d: _f(d["swing_ratio"], 3)),
            ("the bonds the linear response opens: median distance to its nearest x peak, "
             "theirs / all touching bonds' (share within %g D)" % NEAR, _near_text),
            ("the state near the drive's end (its last restart): time; largest move of an "
             "interior bead from the start (the largest displacement amplitude of an interior "
             "bead in the last window); correlation of its linear response with the last "
             "window / with the start's linear response; its x peaks", _end_text)):
        rows.append("| %s | %s | %s |" % (label, fmt(lm), fmt(lp)))
    return rows + [""]


def _end_text(d):
    e = d.get("end")
    if e is None:
        return "not computed"
    return "t = %s s; %s D (%s D); %s / %s; %d peaks" % (
        _f(e["t"], 4), _f(e["moved"], 3), _f(e["swing"], 2), _f(e["corr"], 4),
        _f(e["corr_states"], 4), e["peaks"])


def _near_text(d):
    n = d["near_peaks"]
    if not n["peaks"] or not n["opening"]:
        return "no linear peaks" if not n["peaks"] else "none open"
    return "%s / %s D (%s / %s)" % (_f(n["median_open"], 3), _f(n["median_all"], 3),
                                    _f(n["near_open"], 2), _f(n["near_all"], 2))


def not_passed_text(rows):
    """The rows left out of the depth fits, per run; "in every row" if none."""
    out = ["%s: rows %s" % (name, ", ".join(map(str, r))) for name, r in sorted(rows.items()) if r]
    return ("it did so in every row of every pulse" if not out else
            "left out, rows from 0 at the bottom: " + "; ".join(out))


def markdown(size, sc, res, figs, timings):
    gravities = sc["gravities"]
    g1, g4 = ("depth_g%g" % g for g in gravities)
    r1, rh = res[g1], res["depth_half"]
    r4 = res.get(g4)
    cm, cp = res["contacts_mono"], res["contacts_poly"]
    st = res["speed_time_mono_A0.01_D"]
    A = sorted(k for k in res if k.startswith("depth_A"))
    slopes = {k[7:]: res[k]["slope"] for k in A}
    others = [res[k]["slope"] for k in A if k != "depth_A0.005"]
    lines = [
        "# granwave: S. Melin, PRE 49, 2353 (1994), `%s` run" % size, "",
        "Pulses on %d x %d packings (half height %d x %d), drives on %d x %d over %g s; "
        "D = %g mm, Y = %g Pa (doc/calibration.md), time step %g s for the pulses and %s s "
        "for the drives (the drive's lock-in maps within 1e-3 of a run at a quarter of "
        "the step at 5e-7 s, 2.2e-3 off at 1e-6 s: doc/accuracy.md). All numbers below were "
        "measured by this run (tools/paper %s); the paper's own values are qualitative."
        % (sc["NX"], sc["NY"], sc["NX"], sc["NY"] // 2, sc["DNX"], sc["DNY"], sc["duration"],
           D * 1e3, res["Y"], res["dt"],
           " and ".join(sorted({"%g" % res[k]["dt"] for k in ("drive_mono", "drive_poly")})),
           size), "",
        "Front velocity of a row: fix front/speed's least-squares slope of the front "
        "position (compute wave/front: the bead of maximum kinetic + elastic energy above the "
        "static one) while the front is in 20-80 %% of the width. Depth h = rows above x "
        "sqrt(3)/2 D. Exponent b: fit v = c h^b over the rows with h > 0 (standard error of "
        "the log-log least squares; in brackets b of the lower and the upper half of the "
        "rows). All fits, means <v> and slopes dv/dh use the rows below the free surface "
        "(h > 0) whose front passed 80 %% of the width (%s). Surface/bottom: mean v of the %d "
        "rows below the surface row and of the "
        "bottom %d rows, next to the continuum law's (h_top/h_bottom)^(1/6) for the same rows."
        % (not_passed_text(res["rows_not_passed"]), r1["band"], r1["band"]), "",
        "| paper's claim | measured |", "|---|---|",
        "| v(h) much weaker than the continuum v ~ h^(1/6) (b = 0.167) | b = %s +- %s "
        "[%s, %s] at g; surface/bottom = %s (continuum: %s) |"
        % (_f(r1["exponent"]), _f(r1["exponent_err"], 2), _f(r1["exponent_lower_half"], 2),
           _f(r1["exponent_upper_half"], 2), _f(r1["ratio"], 4), _f(r1["ratio_continuum"])),
        "| depth dependence grows with gravity%s | g = %g: b = %s +- %s, dv/dh = %s +- %s "
        "(m/s)/m, <v> = %s m/s; g = %g: %s |"
        % ("" if gravities[1] == 4 * gravities[0] else
           " (paper: g and 4 g; here %g g, as at %d x %d the 4 g packing has no static "
           "equilibrium, doc/paper.md)" % (gravities[1] / gravities[0], sc["NX"], sc["NY"]),
           gravities[0], _f(r1["exponent"]), _f(r1["exponent_err"], 2), _f(r1["slope"]),
           _f(r1["slope_err"], 2), _f(r1["mean"], 4), gravities[1],
           "b = %s +- %s, dv/dh = %s +- %s (m/s)/m, <v> = %s m/s"
           % (_f(r4["exponent"]), _f(r4["exponent_err"], 2), _f(r4["slope"]),
              _f(r4["slope_err"], 2), _f(r4["mean"], 4)) if r4 else
           "**not measured**: %s has no output (its packing did not settle, see logs/)"
           % sc["gravity"][gravities[1]]),
        "| the bottom boundary hardly changes the curve (half-height box) | half height: "
        "b = %s +- %s; v_half - v_full at the same depths: mean %s m/s, rms about the mean "
        "%s m/s (full box's range over those rows %s m/s) |"
        % (_f(rh["exponent"]), _f(rh["exponent_err"], 2),
           _f(res["half_vs_full"]["mean_offset"]), _f(res["half_vs_full"]["shape_rms"], 2),
           _f(res["half_vs_full"]["full_range"], 2)),
        "| v depends on amplitude; curves parallel at larger A, slope changes at A = 0.005 D "
        "| dv/dh ((m/s)/m): %s; A = 0.005 D slope / mean of the others = %s |"
        % (", ".join("A = %s D: %s +- %s" % (k[7:], _f(res[k]["slope"]),
                                               _f(res[k]["slope_err"], 2)) for k in A),
           _f(slopes["0.005"] / np.mean(others))),
        "| mean v per amplitude (surface row) | %s |"
        % ", ".join("A = %s D: %s m/s (%s)" % (k[7:], _f(res[k]["mean"], 4),
                                              _f(res[k]["surface_row"], 4)) for k in A),
        "| sound propagates along the surface | surface row v / <v> = %s (g), %s (%g g) |"
        % (_f(r1["surface_row"] / r1["mean"], 4),
           _f(r4["surface_row"] / r4["mean"], 4) if r4 else "not measured",
           gravities[1] / gravities[0]),
        "| the front slows down with time | A = 0.01 D: %s m/s in the first, %s m/s in the "
        "last window, %s %% less |" % (_f(st["first"], 4), _f(st["last"], 4),
                                       _f(100 * st["decrease"], 2)),
        "| monodisperse: no horizontal bonds carry force after equilibration | %d horizontal "
        "bonds: %s carry > 0.1 (%s > 1e-3) of the mean 60-degree force; horizontal / 60-degree "
        "force sum = %s (largest force: %s) |"
        % (cm["n_horizontal"], _f(cm["strong"]), _f(cm["carrying"]), _f(cm["force_ratio"], 2),
           _f(cm["max_ratio"], 2)),
        "| polydisperse (R^2 within +-%g %%): horizontal bonds, mean horizontal overlap not "
        "depth dependent | %s carry > 0.1 (%s > 1e-3) of the mean 60-degree force; force sum "
        "ratio %s; 60-degree bonds open %s; lower / upper half of the packing: mean "
        "horizontal overlap %s / %s D, mean horizontal force %s / %s N, mean 60-degree force "
        "%s / %s N (mono: %s / %s N) |"
        % (100 * POLY_P, _f(cp["strong"]), _f(cp["carrying"]), _f(cp["force_ratio"]),
           _f(cp["inclined_open"]), _f(cp["overlap_lower"], 2), _f(cp["overlap_upper"], 2),
           _f(cp["force_h_halves"][0]), _f(cp["force_h_halves"][1]),
           _f(cp["force_d_halves"][0]), _f(cp["force_d_halves"][1]),
           _f(cm["force_d_halves"][0]), _f(cm["force_d_halves"][1])),
        "| polydisperse front a little faster | <v> poly / <v> mono = %s |"
        % _f(res["poly_vs_mono_speed"], 4),
        "",
    ] + drive_rows(res, sc) + linear_rows(res, sc)
    for f in figs:
        lines += ["![%s](%s)" % (f[:-4], f), ""]
    lines += ["## Run times (wall clock, this machine)", "", "| run | s | ranks |", "|---|---|---|"]
    for name, t in sorted(timings.items()):
        lines.append("| %s | %.1f | %d |" % (name, t["wall"], t["np"]))
    lines.append("| total | %.1f | |" % sum(t["wall"] for t in timings.values()))
    return "\n".join(lines) + "\n"


def write(out, size, maps=False, drive=None):
    """DIR/report.md, its figures and results.json; Sec. IV from the
    committed window maps if maps or if out has no drive outputs (of the
    decks' drive only; drive: as pipeline.scenes')."""
    sc = scenes(size, drive)
    res = {}
    figs = pulses(out, sc, res) + drives(out, size, sc, res, maps)
    timings = made_record(out)
    for key in ("drive_mono", "drive_poly"):      # drives read from their map files
        run = res[key]["run"]
        timings.setdefault(run["name"], dict(wall=run["wall"], np=run["np"]))
    res["size"] = size
    res["drive_settings"] = dict(sc["drive"], freq=sc["freq"], accel=sc["accel"],
                                 duration=sc["duration"], window=sc["window"])
    text = markdown(size, sc, res, figs, timings)     # and res["sec4"], its verdicts
    write_json(os.path.join(out, "results.json"), res)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(text)
    return res


def verdict_matrix(size, dirs):
    """The Sec. IV verdicts of the SIZE runs in DIRS (their results.json)
    side by side, a markdown table with a column per run, headed by its
    drive settings; a BadInput if one has no results.json, is of another
    size or its claims differ."""
    runs = []
    for d in dirs:
        path = os.path.join(d, "results.json")
        if not os.path.exists(path):
            raise BadInput("%s: no results.json (tools/paper SIZE --out %s makes it)" % (d, d))
        res = read_json(path, "tools/paper %s --report-only --out %s redraws it" % (size, d))
        if "sec4" not in res:
            raise BadInput("%s: no Sec. IV verdicts (a report before they were recorded: "
                           "tools/paper %s --report-only --out %s redraws it)" % (path, size, d))
        if res.get("size") != size:
            raise BadInput("%s: a %s run, not %s" % (path, res.get("size"), size))
        runs.append((d, res))
    claims = [v["claim"] for v in runs[0][1]["sec4"]]
    for d, res in runs[1:]:
        if [v["claim"] for v in res["sec4"]] != claims:
            raise BadInput("%s: other Sec. IV claims than %s's" % (d, dirs[0]))

    def head(d, res):
        s = res["drive_settings"]
        return "%s: %g g, %g Hz, %g s, windows of %d%s" % (
            d, s["accel"] / G, s["freq"], s["duration"], s["window"], "".join(
                ", %s %s" % (k, s[k]) for k in sorted(s) if k in ("gamma_n", "gamma_s")))
    lines = ["| paper's claim | " + " | ".join(head(d, r) for d, r in runs) + " |",
             "|---" * (1 + len(runs)) + "|"]
    for k, claim in enumerate(claims):
        lines.append("| %s | %s |" % (claim, " | ".join(r["sec4"][k]["verdict"] for _, r in runs)))
    return lines
