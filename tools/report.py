"""DIR/report.md: the paper's claims next to the numbers measured by the
runs of tools/pipeline.py in DIR, with the figures of tools/figures.py, and
DIR/results.json with the same numbers for tests."""
import json
import os
import re

import numpy as np

import analysis as an
import figures as fg
from granwave_io import read_dump, read_front, read_local, read_speed, read_timestep
from pipeline import GRAVITIES, POLY_P, scenes

D = 1e-3      # bead diameter (m), inputs/in.params
ACCEL = 4.905  # drive acceleration amplitude (m/s^2), inputs/in.drive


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
    figs = [fg.network(out, panels, (min(sc["NX"], 40), min(sc["NY"], 24)))]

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
    for g in GRAVITIES:
        h, v, err = profile(sc["gravity"][g])
        res["depth_g%g" % g] = an.depth_profile(v, D)
        curves.append(("%dx%d, g = %g m/s^2" % (sc["NX"], sc["NY"], g), h, v, err))
    h2, v2, e2 = profile(sc["half"])
    res["depth_half"] = an.depth_profile(v2, D)
    h1, v1, _ = profile(sc["gravity"][GRAVITIES[0]])
    k = len(v2)
    diff = v2 - v1[-k:]          # same depths: the top k rows of the full box
    res["half_vs_full"] = dict(mean_offset=float(diff.mean()),
                               shape_rms=float(np.std(diff)),
                               full_range=float(np.ptp(v1[-k:])))
    curves.append(("%dx%d (half height), g = %g m/s^2" % (sc["NX"], sc["NY"] // 2, GRAVITIES[0]),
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


def drives(out, sc, res):
    figs, declines = [], []
    for key, fig_a, fig_p, title in (
            ("mono", "fig6_amplitude_mono.png", "fig7_phase_mono.png", "monodisperse"),
            ("poly", "fig10_amplitude_poly.png", "fig11_phase_poly.png", "polydisperse")):
        name = sc["drive_" + key]
        step, d = read_dump(os.path.join(out, name + ".dump"))
        g = an.lockin_maps(d, sc["DNX"])
        log = open(os.path.join(out, "logs", name + ".log")).read()
        cycles = int(float(re.findall(r"^drive: (\S+) whole cycles", log, re.M)[-1]))
        loc = an.localisation(g["ax_amp"])
        wall = g["ax_amp"][1:, 0]          # left column above the bottom corner
        res["drive_" + key] = dict(
            cycles=cycles, time=step * timestep(out, name),
            wall_amplitude_error=float(np.max(np.abs(wall / ACCEL - 1))),
            wall_phase_error=float(np.max(np.abs(np.abs(g["ax_phase"][1:, 0]) - np.pi))),
            ipr_x=loc["ipr"], ipr_x_smooth=loc["ipr_smooth"], half_fraction_x=loc["half_fraction"],
            ipr_y=an.ipr(g["ay_amp"][1:, 1:-1]),
            max_displacement=float(g["c_disp[4]"].max()),
            **an.decline(loc["profile"], D))
        label = "%s, %d x %d, %d cycles of 100 Hz" % (title, sc["DNX"], sc["DNY"], cycles)
        figs.append(fg.amplitude_maps(out, fig_a, label, g))
        figs.append(fg.phase_maps(out, fig_p, label, g))
        if key == "mono":
            figs.append(fg.displacement_velocity(out, g, step * timestep(out, name)))
        declines.append((title, g["ax_amp"]))
    figs.append(fg.decline(out, declines, D))
    return figs


def _f(x, digits=3):
    return "%.*g" % (digits, x)


def markdown(size, sc, res, figs, timings):
    g1, g4 = ("depth_g%g" % g for g in GRAVITIES)
    r1, r4, rh = res[g1], res[g4], res["depth_half"]
    cm, cp = res["contacts_mono"], res["contacts_poly"]
    st = res["speed_time_mono_A0.01_D"]
    A = sorted(k for k in res if k.startswith("depth_A"))
    slopes = {k[7:]: res[k]["slope"] for k in A}
    others = [res[k]["slope"] for k in A if k != "depth_A0.005"]
    dm, dp = res["drive_mono"], res["drive_poly"]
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
        "| depth dependence grows with gravity | g = %g: b = %s +- %s, dv/dh = %s +- %s "
        "(m/s)/m, <v> = %s m/s; g = %g: b = %s +- %s, dv/dh = %s +- %s (m/s)/m, <v> = %s m/s |"
        % (GRAVITIES[0], _f(r1["exponent"]), _f(r1["exponent_err"], 2), _f(r1["slope"]),
           _f(r1["slope_err"], 2), _f(r1["mean"], 4), GRAVITIES[1], _f(r4["exponent"]),
           _f(r4["exponent_err"], 2), _f(r4["slope"]), _f(r4["slope_err"], 2),
           _f(r4["mean"], 4)),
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
        "| sound propagates along the surface | surface row v / <v> = %s (g), %s (4 g) |"
        % (_f(r1["surface_row"] / r1["mean"], 4), _f(r4["surface_row"] / r4["mean"], 4)),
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
        "| drive: amplitudes decline with distance | column mean of the x amplitude: decay "
        "length %s D, far/near %s (mono); %s D, %s (poly) |"
        % (_f(dm["decay_length"]), _f(dm["far_near"]), _f(dp["decay_length"]),
           _f(dp["far_near"])),
        "| strongly localised amplitude peaks | IPR of the x amplitude (uniform field: 1): "
        "mono %s, poly %s; IPR of the smooth decline alone (column means): %s, %s; half of sum a_x^2 "
        "on %s / %s of the beads; IPR of the y amplitude: %s, %s |"
        % (_f(dm["ipr_x"]), _f(dp["ipr_x"]), _f(dm["ipr_x_smooth"]), _f(dp["ipr_x_smooth"]),
           _f(dm["half_fraction_x"], 2), _f(dp["half_fraction_x"], 2), _f(dm["ipr_y"]),
           _f(dp["ipr_y"])),
        "| driven wall: 0.5 g at 100 Hz | lock-in at the wall: max of abs(A/(0.5 g) - 1) = %s "
        "(mono), %s (poly); phase within %s rad of pi |"
        % (_f(dm["wall_amplitude_error"], 2), _f(dp["wall_amplitude_error"], 2),
           _f(max(dm["wall_phase_error"], dp["wall_phase_error"]), 2)),
        "",
    ]
    for f in figs:
        lines += ["![%s](%s)" % (f[:-4], f), ""]
    lines += ["## Run times (wall clock, this machine)", "", "| run | s | ranks |", "|---|---|---|"]
    for name, t in sorted(timings.items()):
        lines.append("| %s | %.1f | %d |" % (name, t["wall"], t["np"]))
    lines.append("| total | %.1f | |" % sum(t["wall"] for t in timings.values()))
    return "\n".join(lines) + "\n"


def write(out, size):
    sc = scenes(size)
    res = {}
    figs = pulses(out, sc, res) + drives(out, sc, res)
    timings = json.load(open(os.path.join(out, "made.json")))
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump(res, f, indent=1, default=float)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(markdown(size, sc, res, figs, timings))
    return res
