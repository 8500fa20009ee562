"""DIR/report.md: the paper's claims next to the numbers measured by the
runs of tools/pipeline.py in DIR, with the figures of tools/figures.py, and
DIR/results.json with the same numbers for tests."""
import json
import os
import re

import numpy as np

import analysis as an
import drive as dr
import figures as fg
from granwave_io import read_dump, read_front, read_local, read_speed, read_timestep
from pipeline import POLY_P, scenes

D = 1e-3      # bead diameter (m), inputs/in.params
ACCEL = 4.905  # drive acceleration amplitude (m/s^2), inputs/in.drive
FREQ = 100     # drive frequency (Hz), inputs/in.drive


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
        row, v, err, n = read_speed(path(name, ".speed"))
        return an.depth(len(v), D), v, err

    # Fig. 3: two gravities and the half-height box
    curves = []
    gravities = sc["gravities"]
    for g in gravities:
        if g != gravities[0] and not os.path.exists(path(sc["gravity"][g], ".speed")):
            # a stronger gravity's run that did not finish: the report says so
            res.setdefault("not_run", []).append(sc["gravity"][g])
            continue
        h, v, err = profile(sc["gravity"][g])
        res["depth_g%g" % g] = an.depth_profile(v, D)
        curves.append(("%dx%d, g = %g m/s^2" % (sc["NX"], sc["NY"], g), h, v, err))
    h2, v2, e2 = profile(sc["half"])
    res["depth_half"] = an.depth_profile(v2, D)
    h1, v1, _ = profile(sc["gravity"][gravities[0]])
    k = len(v2)
    diff = v2 - v1[-k:]          # same depths: the top k rows of the full box
    res["half_vs_full"] = dict(mean_offset=float(diff.mean()),
                               shape_rms=float(np.std(diff)),
                               full_range=float(np.ptp(v1[-k:])))
    curves.append(("%dx%d (half height), g = %g m/s^2" % (sc["NX"], sc["NY"] // 2, gravities[0]),
                   h2, v2, e2))
    figs.append(fg.depth_curves(out, "fig3_depth_gravity.png",
                                "front velocity vs depth (fix front/speed, 20-80 % of the width)",
                                curves, "front velocity (m/s)"))

    # Fig. 4: amplitudes, mean removed
    curves = []
    for A, name in sc["amplitudes"].items():
        h, v, err = profile(name)
        res["depth_A%g" % A] = an.depth_profile(v, D)
        mean = res["depth_A%g" % A]["mean"]
        curves.append(("A = %g D, <v> = %.2f m/s" % (A, mean), h, v - mean, err))
    figs.append(fg.depth_curves(out, "fig4_amplitude.png",
                                "front velocity vs depth, mean <v> removed, g = 9.81 m/s^2",
                                curves, "v - <v> (m/s)"))
    res["depth_poly"] = an.depth_profile(profile(sc["poly"])[1], D)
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


def drive_windows(out, name, nx):
    """The lock-in grids of one drive's windows (inputs/in.drive), with the
    time at each window's end."""
    dt = timestep(out, name)
    grids = {}
    for key, suffix in WINDOWS:
        step, d = read_dump(os.path.join(out, name + suffix))
        grids[key] = dr.lockin_maps(d, nx)
        grids[key]["time"] = step * dt
    return grids


def drive_numbers(w, D, freq):
    """Every Sec. IV measure (tools/drive.py) of one drive's windows w."""
    last, prev, early = w["last"], w["prev"], w["early"]
    px, py, pe = dr.peaks(last["ax_amp"]), dr.peaks(last["ay_amp"]), dr.peaks(early["ax_amp"])
    wall = last["ax_amp"][1:, 0]          # left column above the bottom corner
    return dict(
        time=last["time"], time_prev=prev["time"], time_early=early["time"],
        wall_amplitude_error=float(np.max(np.abs(wall / ACCEL - 1))),
        wall_phase_error=float(np.max(np.abs(np.abs(last["ax_phase"][1:, 0]) - np.pi))),
        decline_x=dr.decline(px.pop("profile")), decline_y=dr.decline(py.pop("profile")),
        peaks_x=px, peaks_y=py, peaks_x_early=dict(pe, profile=None),
        peak_persistence=dr.peak_persistence(px["peaks"], pe["peaks"]),
        standing_x=dr.map_similarity(prev, last, "ax"),
        standing_y=dr.map_similarity(prev, last, "ay"),
        jumps=dr.phase_jumps(last, D), jumps_early=dr.phase_jumps(early, D),
        expansion=dr.expansion(last, D), faults=dr.faults(last, D),
        velocity_phase=dr.velocity_phase(last, freq),
        verticality=dr.verticality(last["ax_phase"]),
        roughness=dr.phase_roughness(last["ax_phase"]),
        max_displacement=float(last["c_disp[4]"].max()))


def drives(out, sc, res):
    figs, declines, grids = [], [], {}
    for key, fig_a, fig_p, title in (
            ("mono", "fig6_amplitude_mono.png", "fig7_phase_mono.png", "monodisperse"),
            ("poly", "fig10_amplitude_poly.png", "fig11_phase_poly.png", "polydisperse")):
        name = sc["drive_" + key]
        w = drive_windows(out, name, sc["DNX"])
        grids[key] = w["last"]
        log = open(os.path.join(out, "logs", name + ".log")).read()
        cycles = int(float(re.findall(r"^drive: (\S+) whole cycles", log, re.M)[-1]))
        res["drive_" + key] = dict(drive_numbers(w, D, FREQ), window_cycles=cycles)
        label = "%s, %d x %d, cycles %d-%d of %d at 100 Hz" % (
            title, sc["DNX"], sc["DNY"], round((w["last"]["time"]) * FREQ) - cycles,
            round(w["last"]["time"] * FREQ), round(sc["duration"] * FREQ))
        figs.append(fg.amplitude_maps(out, fig_a, label, w["last"]))
        figs.append(fg.phase_maps(out, fig_p, label, w["last"]))
        if key == "mono":
            figs.append(fg.displacement_velocity(out, w["last"], w["last"]["time"]))
        declines.append((title, w["last"]["ax_amp"]))
    res["drive_mono_vs_poly"] = dr.phase_similarity(grids["mono"]["ax_phase"],
                                                    grids["poly"]["ax_phase"])
    figs.append(fg.decline(out, declines, D))
    return figs


def _f(x, digits=3):
    return "%.*g" % (digits, x)


AGREES, DISAGREES, UNDECIDED = "agrees", "disagrees", "not decidable"


def _verdict(ok, yes, no):
    """The verdict of a rule, with why: yes when it holds, no when not."""
    return "**%s**: %s" % (AGREES, yes) if ok else "**%s**: %s" % (DISAGREES, no)


def _line(ln, height):
    """A sharp line as the paper describes them: at least a quarter of the box
    height long, straight (spread across/along < 0.2), 60 +- 10 degrees."""
    return (ln is not None and ln["length"] >= 0.25 * height and ln["spread"] < 0.2
            and 50 <= abs(ln["angle"]) <= 70)


def _line_text(ln, D):
    if ln is None:
        return "no line"
    return ("longest line %s D long at %s deg to the horizontal (spread %s), centred at "
            "x = %s D, y = %s D" % (_f(ln["length"] / D), _f(ln["angle"]), _f(ln["spread"], 2),
                                    _f(ln["x"] / D), _f(ln["y"] / D)))


def drive_rows(res, sc):
    """The claims of Sec. IV, each with its measure (doc/paper.md) and a verdict."""
    dm, dp, mp = res["drive_mono"], res["drive_poly"], res["drive_mono_vs_poly"]
    width, height = (sc["DNX"] - 1) * D, (sc["DNY"] - 1) * np.sqrt(3) / 2 * D
    rows = ["## Sec. IV: continuous drive (100 Hz, 0.5 g)", "",
            "Maps of the lock-in window of the last %d cycles (t = %s - %s s); \"prev\" "
            "is the window before it, \"early\" the one ending at t = %s s. Measures and "
            "verdict rules: doc/paper.md." % (dm["window_cycles"], _f(dm["time_prev"], 4),
                                               _f(dm["time"], 4), _f(dm["time_early"], 4)),
            "", "| paper's claim | measured | verdict |", "|---|---|---|"]

    def row(claim, measured, verdict):
        rows.append("| %s | %s | %s |" % (claim, measured, verdict))

    dx = (dm["decline_x"], dp["decline_x"])
    def dec(d):
        return "%s D, %s (quarters %s)" % (_f(d["decay_length"]), _f(d["far_near"], 2),
                                           _f(d["far_near_quarter"], 2))
    row("the amplitudes decline with the distance from the driven wall (Fig. 9)",
        "column-mean amplitude: exponential decay length, far/near of the last and first "
        "interior column (of the last and first quarter of the columns): x %s mono, %s poly; "
        "y %s mono, %s poly" % (dec(dx[0]), dec(dx[1]), dec(dm["decline_y"]),
                                dec(dp["decline_y"])),
        _verdict(all(d["far_near"] < 0.5 for d in dx), "far/near of x below 0.5 in both",
                 "far/near of x not below 0.5"))
    for key, d in (("mono", dm), ("poly", dp)):
        px, py = d["peaks_x"], d["peaks_y"]
        strong = px["ipr_residual"] > 2 and px["n_peaks"] > 0
        row("strong localisation of the amplitude peaks (%s)" % key,
            "amplitude / smooth trend (row x column means): IPR x %s, y %s (random speckle: 2; "
            "trend alone: 1); peaks above %g x trend: x %d, y %d%s; IPR of the raw x amplitude "
            "%s, of its trend %s"
            % (_f(px["ipr_residual"]), _f(py["ipr_residual"]), dr.PEAK, px["n_peaks"],
               py["n_peaks"], "; largest x peaks at (row, column) " + ", ".join(
                   "(%d, %d) %s x" % (p["row"], p["column"], _f(p["residual"], 2))
                   for p in px["peaks"][:5]) if px["peaks"] else "", _f(px["ipr"]),
               _f(px["ipr_smooth"])),
            _verdict(strong, "residual IPR > 2 and %d peaks" % px["n_peaks"],
                     "residual IPR %s 2, %d peaks" % (
                         ">" if px["ipr_residual"] > 2 else "<=", px["n_peaks"])))
    for key, d in (("mono", dm), ("poly", dp)):
        pe, px = d["peaks_x_early"], d["peaks_x"]
        persist = d["peak_persistence"]
        row("the distribution and size of the peaks still change with time (%s)" % key,
            "x peaks: %d at t = %s s, %d at t = %s s; residual IPR %s -> %s; %s"
            % (pe["n_peaks"], _f(d["time_early"], 4), px["n_peaks"], _f(d["time"], 4),
               _f(pe["ipr_residual"]), _f(px["ipr_residual"]),
               "%.0f %% of the late peaks within 2 beads of an early one" % (100 * persist)
               if px["n_peaks"] else "no late peaks"),
            "**%s**: no peaks in the last window" % UNDECIDED if not px["n_peaks"] else
            _verdict(persist < 0.5, "fewer than half of the peaks stayed",
                     "at least half of the peaks stayed"))
    for key, d in (("mono", dm), ("poly", dp)):
        sx, sy = d["standing_x"], d["standing_y"]
        ok = sx["amplitude_corr"] > 0.9 and sx["phase_cos"] > 0.9
        row("a standing wave: the structure hardly changes after some time (%s)" % key,
            "last against previous window: correlation of log amplitude x %s, y %s; mean cos "
            "of the phase difference x %s, y %s"
            % (_f(sx["amplitude_corr"]), _f(sy["amplitude_corr"]), _f(sx["phase_cos"]),
               _f(sy["phase_cos"])),
            _verdict(ok, "x correlation and phase cos both above 0.9",
                     "x correlation or phase cos not above 0.9"))
    j = dm["jumps"]
    ln = j["line"]
    ok = _line(ln, height) and ln["x"] > 0.5 * width
    row("mono: a very sharp phase shift on the right side, extending downwards at 60 degrees "
        "(Fig. 7)",
        "x-phase jumps above pi/2 between neighbours: %d (%s of the pairs); %s"
        % (j["n_jumps"], _f(j["fraction"], 2), _line_text(ln, D)),
        _verdict(ok, "a straight 60-degree line in the right half",
                 "no straight line of >= 1/4 of the height at 60 +- 10 degrees in the right half"))
    je = dm["jumps_early"]
    row("the sharp phase shifts in most cases disappeared after a while (mono)",
        "x-phase jumps at t = %s s: %d, %s; at t = %s s: %d, %s"
        % (_f(dm["time_early"], 4), je["n_jumps"], _line_text(je["line"], D), _f(dm["time"], 4),
           j["n_jumps"], _line_text(ln, D)),
        "**%s**: the paper says so of other parameters; one parameter set here" % UNDECIDED)
    ex = dm["expansion"]
    ok = ex["near"] > 0 > ex["far"]
    row("mono: the packing expands in y near the driven wall and shrinks opposite it (Fig. 8)",
        "mean y displacement of the columns, quarter next to the wall %s D, opposite quarter "
        "%s D; %s of the columns rose; first sinking column %d"
        % (_f(ex["near"], 2), _f(ex["far"], 2), _f(ex["rising"], 2), ex["first_sinking"]),
        _verdict(ok, "near > 0 > far", "not near > 0 > far"))
    fa = dm["faults"]
    ok = _line(fa["line"], height)
    row("mono: a fault line of vertical offsets between neighbours, typically at 60 degrees",
        "y-displacement offsets of horizontal neighbours: largest %s D at (row, column) %s; "
        "median %s D; %d pairs above 10 x the median, %s"
        % (_f(fa["largest"][0]["offset"], 2), ", ".join(
            "(%d, %d)" % (f["row"], f["column"]) for f in fa["largest"][:5]),
           _f(fa["median"], 2), fa["n_strong"], _line_text(fa["line"], D)),
        _verdict(ok, "a straight 60-degree line of >= 1/4 of the height",
                 "no straight line of >= 1/4 of the height at 60 +- 10 degrees"))
    vm, vp = dm["velocity_phase"], dp["velocity_phase"]
    ok = vm["corr"] > 0.5 and vp["corr"] > 0.5
    row("the velocity field is correlated with the x-phase field (mono and poly)",
        "correlation of vx at the end with -A_x cos(phi_x)/omega: %s (mono), %s (poly); with "
        "-cos(phi_x) alone: %s, %s" % (_f(vm["corr"]), _f(vp["corr"]), _f(vm["corr_cos"]),
                                       _f(vp["corr_cos"])),
        _verdict(ok, "both above 0.5", "not both above 0.5"))
    vtm, vtp = dm["verticality"], dp["verticality"]
    ok = vtm["vertical"] > vtm["horizontal"] and vtp["vertical"] > vtp["horizontal"]
    uniform = min(vtm["horizontal"], vtp["horizontal"]) > 0.9
    row("the x phase shows only vertical structures (no mirage: no bands bending upwards)",
        "phase coherence along columns / along rows: %s / %s (mono), %s / %s (poly)"
        % (_f(vtm["vertical"]), _f(vtm["horizontal"]), _f(vtp["vertical"]),
           _f(vtp["horizontal"])),
        "**%s**: the phase is nearly uniform (coherence along rows > 0.9)" % UNDECIDED
        if uniform else _verdict(ok, "columns more coherent than rows in both",
                                 "columns not more coherent than rows in both"))
    ok = mp["column_phase_cos"] > 0.5
    row("poly: the x phase keeps the vertical structure of the mono case",
        "mono against poly x phase: mean cos of the difference per bead %s, of the column "
        "means %s" % (_f(mp["phase_cos"]), _f(mp["column_phase_cos"])),
        _verdict(ok, "column means agree (cos > 0.5)", "column means differ (cos <= 0.5)"))
    ok = dp["roughness"] > dm["roughness"]
    row("poly: fuzzier borders of the areas of the same phase",
        "mean abs(x-phase difference) of neighbours: %s rad (poly), %s rad (mono)"
        % (_f(dp["roughness"]), _f(dm["roughness"])),
        _verdict(ok, "poly rougher", "poly not rougher"))
    exp_, fp = dp["expansion"], dp["faults"]
    ok = exp_["rising"] >= 0.95 and not _line(fp["line"], height)
    row("poly: no apparent faults, because the whole system expands",
        "%s of the columns rose (mean y displacement %s D near the wall, %s D opposite); "
        "largest neighbour offset %s D (mono %s D); %s"
        % (_f(exp_["rising"], 2), _f(exp_["near"], 2), _f(exp_["far"], 2),
           _f(fp["largest"][0]["offset"], 2), _f(fa["largest"][0]["offset"], 2),
           _line_text(fp["line"], D)),
        _verdict(ok, ">= 95 % of the columns rose and no fault line",
                 "fewer than 95 % of the columns rose or a fault line"))
    row("driven wall: 0.5 g at 100 Hz",
        "lock-in at the wall: max of abs(A/(0.5 g) - 1) = %s (mono), %s (poly); phase within "
        "%s rad of pi" % (_f(dm["wall_amplitude_error"], 2), _f(dp["wall_amplitude_error"], 2),
                          _f(max(dm["wall_phase_error"], dp["wall_phase_error"]), 2)),
        _verdict(max(dm["wall_amplitude_error"], dp["wall_amplitude_error"]) < 1e-6,
                 "the imposed drive, to round-off", "the wall is off the imposed drive"))
    return rows + [""]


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
        "D = 1 mm, Y = %g Pa, dt = %g s (doc/calibration.md). All numbers below were "
        "measured by this run (tools/paper %s); the paper's own values are qualitative."
        % (sc["NX"], sc["NY"], sc["NX"], sc["NY"] // 2, sc["DNX"], sc["DNY"], sc["duration"],
           res["Y"], res["dt"], size), "",
        "Front velocity of a row: fix front/speed's least-squares slope of the front "
        "position (compute wave/front: the bead of maximum kinetic + elastic energy above the "
        "static one) while the front is in 20-80 %% of the width. Depth h = rows above x "
        "sqrt(3)/2 D. Exponent b: fit v = c h^b over the rows with h > 0 (standard error of "
        "the log-log least squares; in brackets b of the lower and the upper half of the "
        "rows). All fits, means <v> and slopes dv/dh use the rows below the free surface "
        "(h > 0). Surface/bottom: mean v of the %d rows below the surface row and of the "
        "bottom %d rows, next to the continuum law's (h_top/h_bottom)^(1/6) for the same rows."
        % (r1["band"], r1["band"]), "",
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
    ] + drive_rows(res, sc)
    for f in figs:
        lines += ["![%s](%s)" % (f[:-4], f), ""]
    lines += ["## Run times (wall clock, this machine)", "", "| run | s | ranks |", "|---|---|---|"]
    for name, t in sorted(timings.items()):
        lines.append("| %s | %.1f | %d |" % (name, t["wall"], t["np"]))
    lines.append("| total | %.1f | |" % sum(t["wall"] for t in timings.values()))
    return "\n".join(lines) + "\n"


def write_json(path, res):
    """res as JSON; numpy arrays as lists, numpy scalars as floats."""
    with open(path, "w") as f:
        json.dump(res, f, indent=1, default=lambda o: o.tolist() if hasattr(o, "tolist")
                  else float(o))


def write(out, size):
    sc = scenes(size)
    res = {}
    figs = pulses(out, sc, res) + drives(out, sc, res)
    timings = json.load(open(os.path.join(out, "made.json")))
    write_json(os.path.join(out, "results.json"), res)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(markdown(size, sc, res, figs, timings))
    return res


if __name__ == "__main__":
    import module_help
    module_help.main(__doc__,
                     "tools/paper writes the report; tools/paper --report-only --out DIR "
                     "rewrites it from DIR")
