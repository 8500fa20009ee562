#!/usr/bin/python3
"""The measures and verdict rules of Sec. IV (python/granwave/drive.py) on synthetic
lock-in maps of the real geometry: rows of NC beads, odd rows offset by
D/2, the driven wall (column 0) at 0.5 g, the far wall (last column) held
in x, the bottom row held in y. Each rule is shown to accept a field with
its feature planted and to reject the field without it.
usage: check_drive_analysis.py TOOLS_DIR"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[1])), "python"))
from granwave import drive  # noqa: E402
from granwave.io import BadInput, lattice  # noqa: E402
from granwave.drive import AGREES, DISAGREES, UNDECIDED  # noqa: E402

D = 1e-3
NR, NC = 64, 96
FREQ = 100.0
W = 2 * np.pi * FREQ
rng = np.random.default_rng(7)
r, c = np.mgrid[0:NR, 0:NC]
X = (c + 0.5 * (r % 2)) * D
Y = r * drive.ROW * D
WIDTH, HEIGHT = (NC - 1) * D, (NR - 1) * drive.ROW * D
# a smooth standing-wave trend of the x amplitude: the driven wall's 0.5 g,
# a node at the held far wall, larger towards the surface
TREND = 4.905 * np.cos(0.5 * np.pi * X / X[:, -1:]) * (1 + 0.5 * r / NR) + 1e-9


def grid(**fields):
    """Lock-in maps as drive.lockin_maps gives them, with the held components
    as in.drive leaves them: no x motion of the far wall, no y motion of the
    bottom row."""
    g = dict(id=(r * NC + c + 1).astype(float), x=X.copy(), y=Y.copy(),
             vx=np.zeros((NR, NC)), vy=np.zeros((NR, NC)),
             ax_amp=TREND.copy(), ax_phase=np.zeros((NR, NC)),
             ay_amp=np.ones((NR, NC)), ay_phase=np.zeros((NR, NC)),
             uy_mean=np.zeros((NR, NC)))
    g["dy"] = np.zeros((NR, NC))
    g.update(fields)
    g["ax_amp"][:, -1] = 0
    g["ax_phase"][:, -1] = 0
    g["ay_amp"][0] = 0
    g["ay_phase"][0] = 0
    g["uy_mean"][0] = 0
    g["dy"][0] = 0
    return g


def close(a, b, tol, what):
    print("%-58s %12.6g  (planted %g, tol %g)" % (what, a, b, tol))
    assert abs(a - b) <= tol, what


def verdict(rule, expected, what):
    v, why = rule
    print("%-58s %s: %s" % (what, v, why))
    assert v == expected, (what, v, why)


# --- the lattice's pairs on the interior grid --------------------------------
xi, yi = drive.interior(X), drive.interior(Y)
nr, nc = xi.shape
i, j = drive.checked_pairs(xi, yi, D)
dist = np.hypot(xi.ravel()[i] - xi.ravel()[j], yi.ravel()[i] - yi.ravel()[j]) / D
close(dist.min(), 1, 1e-12, "interior neighbour distance min / D")
close(dist.max(), 1, 1e-12, "interior neighbour distance max / D")
# every bead's neighbours: 6 inside, fewer at the edges, never a second neighbour
assert len(i) == nr * (nc - 1) + 2 * (nr - 1) * nc - (nr - 1), len(i)
deg = np.bincount(np.concatenate([i, j]), minlength=nr * nc).reshape(nr, nc)
assert (deg[1:-1, 1:-1] == 6).all(), "an inner bead without its 6 neighbours"
i4, j4 = drive.checked_pairs(xi, yi, D, drive.SHARP)
d4 = np.hypot(xi.ravel()[i4] - xi.ravel()[j4], yi.ravel()[i4] - yi.ravel()[j4]) / D
close(d4.min(), drive.SHARP, 1e-12, "pairs SHARP steps apart: min distance / D")
close(d4.max(), drive.SHARP, 1e-12, "pairs SHARP steps apart: max distance / D")
# the interior grid's row 0 is lattice row 1: taken as even (the old
# bug), a third of the inclined pairs are second neighbours, 1.73 D apart
ii, jj = drive.lattice_steps(nr, nc, 1, first_row=0)
dd = np.hypot(xi.ravel()[ii] - xi.ravel()[jj], yi.ravel()[ii] - yi.ravel()[jj]) / D
close(dd.max(), np.sqrt(3), 1e-12, "pairs with the wrong row parity: max distance / D")
try:
    drive.checked_pairs(X[2:, 1:-1], Y[2:, 1:-1], D)       # starts on an even row
    raise AssertionError("a grid starting on an even row passed as odd")
except ValueError as e:
    print("wrong row parity refused:", e)

# --- decline --------------------------------------------------------------
flat = np.ones((NR, NC))
flat[:, -5:] *= np.linspace(0.8, 0, 5)        # the held far wall's boundary layer
dnull = drive.decline(flat)
print("no decline: far/near %.3g (last interior column %.3g)" % (
    dnull["far_near"], dnull["profile"][-1]))
expo = np.exp(-X / (25 * D))
dexp = drive.decline(expo)
close(dexp["decay_length"], 25, 0.5, "planted decay length (D)")
verdict(drive.rule_decline(dnull, dnull), DISAGREES, "decline: a flat field with held far wall")
verdict(drive.rule_decline(dexp, dexp), AGREES, "decline: exponential over 25 D")
verdict(drive.rule_decline(dexp, dnull), DISAGREES, "decline: only one of the two")

# --- localisation and irregularity -------------------------------------------
smooth = TREND * (1 + 0.02 * rng.standard_normal((NR, NC)))
ps = drive.peaks(grid(ax_amp=smooth)["ax_amp"], X, Y, D)
verdict(drive.rule_localised(ps), DISAGREES, "localisation: smooth trend, 2 % noise")
verdict(drive.rule_irregular(ps), DISAGREES, "irregular: smooth trend, 2 % noise")
# a small bead next to the far wall, where the trend goes to zero: no peak
small = smooth.copy()
small[30, NC - 2] = 0.3 * np.median(drive.interior(smooth))
assert drive.peaks(grid(ax_amp=small)["ax_amp"], X, Y, D)["n_peaks"] == 0
# a cluster in flight at the surface (a linear response of 0 there, the
# decks' mono drive near its end), two of its beads touching each other and
# moving: where the trend is 0 there is nothing to measure a residual
# against, no peak, and the irregularity stays the field's
flight = smooth.copy()
flight[NR - 16:, 20:44] = 0
flight[NR - 8, 31:33] = 2 * np.median(drive.interior(smooth))
pf = drive.peaks(grid(ax_amp=flight)["ax_amp"], X, Y, D)
print("a cluster in flight with two moving beads: %d peaks, irregularity %.3g" % (
    pf["n_peaks"], pf["irregularity"]))
assert pf["n_peaks"] == 0 and np.isfinite(pf["irregularity"]), pf
speckle = TREND * np.abs(rng.standard_normal((NR, NC)) + 1j * rng.standard_normal((NR, NC)))
pw = drive.peaks(grid(ax_amp=speckle)["ax_amp"], X, Y, D)
print("white speckle: %d peaks, %d isolated beads above %g x trend, irregularity %.3g" % (
    pw["n_peaks"], pw["isolated"], drive.PEAK, pw["irregularity"]))
verdict(drive.rule_localised(pw), DISAGREES, "localisation: white speckle")
verdict(drive.rule_irregular(pw), AGREES, "irregular: white speckle")
spots = smooth.copy()
planted = [(8 + 5 * (k % 10), 8 + 8 * k) for k in range(10)] + \
          [(35 + 2 * (k % 10), 12 + 8 * k) for k in range(10)]
for pr, pc in planted:
    spots[pr, pc] *= 4
    for di, dj in ((0, -1), (0, 1)):
        spots[pr + di, pc + dj] *= 3.5
pp = drive.peaks(grid(ax_amp=spots)["ax_amp"], X, Y, D)
print("20 planted spots: %d peaks, share %.3g" % (pp["n_peaks"], pp["share"]))
assert sorted((p["row"], p["column"]) for p in pp["peaks"]) == sorted(planted), pp["peaks"][:5]
verdict(drive.rule_localised(pp), AGREES, "localisation: 20 planted 3.5-4x spots")
verdict(drive.rule_more_irregular(ps, pw), AGREES, "poly more irregular: speckle vs smooth")
verdict(drive.rule_more_irregular(pw, ps), DISAGREES, "poly more irregular: smooth vs speckle")
moved = [dict(row=p["row"] + 10, column=p["column"]) for p in pp["peaks"]]
assert drive.peak_persistence(pp["peaks"], pp["peaks"]) == 1
assert drive.peak_persistence(pp["peaks"], moved) == 0
verdict(drive.rule_peaks_change(pp, 0.0), AGREES, "peaks change: all moved")
verdict(drive.rule_peaks_change(pp, 1.0), DISAGREES, "peaks change: all stayed")
verdict(drive.rule_peaks_change(ps, float("nan")), UNDECIDED, "peaks change: no peaks")

# --- sharp phase shifts: a pi step along a 60-degree line ----------------------
p0 = np.array([70 * D, 30 * drive.ROW * D])
normal = np.array([np.sin(np.radians(60)), np.cos(np.radians(60))])
across = (X - p0[0]) * normal[0] + (Y - p0[1]) * normal[1]
gradient = -W * X / 30.0                        # a wave at 30 m/s
for width in (0.4, 2, 4):
    phase = drive.wrap(gradient + 0.5 * np.pi * (1 + np.tanh(across / (width * D / 2)))
                       + rng.uniform(-0.05, 0.05, (NR, NC)))
    j = drive.phase_jumps(grid(ax_phase=phase), D)
    ln = j["line"]
    print("step %.1f D wide: %d jumps, line %.3g D at %.3g deg, spread %.2g" % (
        width, j["n_jumps"], ln["length"] / D, ln["angle"], ln["spread"]))
    close(ln["angle"], -60, 3, "phase line angle (deg), step %g D wide" % width)
    verdict(drive.rule_phase_line(j, WIDTH, HEIGHT), AGREES, "phase line %g D wide" % width)
jg = drive.phase_jumps(grid(ax_phase=drive.wrap(gradient)), D)
assert jg["n_jumps"] == 0, jg["n_jumps"]
verdict(drive.rule_phase_line(jg, WIDTH, HEIGHT), DISAGREES, "phase line: a 30 m/s wave")
noisy = drive.wrap(gradient + rng.normal(0, 0.3, (NR, NC)))
verdict(drive.rule_phase_line(drive.phase_jumps(grid(ax_phase=noisy), D), WIDTH, HEIGHT),
        DISAGREES, "phase line: a wave with 0.3 rad noise")
left = drive.wrap(gradient + np.pi * (((X - 20 * D) * normal[0] + (Y - p0[1]) * normal[1]) > 0))
verdict(drive.rule_phase_line(drive.phase_jumps(grid(ax_phase=left), D), WIDTH, HEIGHT),
        DISAGREES, "phase line: in the left half")
# the y phase's shift: the same measure on ay
jy = drive.phase_jumps(grid(ay_phase=drive.wrap(np.pi * (across > 0))), D, "ay")
verdict(drive.rule_phase_line(jy, WIDTH, HEIGHT), AGREES, "y phase line")
# a shift that disappears into noise, and one that leaves a smooth field
early = grid(ax_phase=drive.wrap(gradient + np.pi * (across > 0)))
je = drive.phase_jumps(early, D)
later_noisy = grid(ax_phase=drive.wrap(gradient + np.where(np.abs(across) < 3 * D,
                                                           rng.uniform(-np.pi, np.pi, (NR, NC)),
                                                           0)))
later_smooth = grid(ax_phase=drive.wrap(gradient))
rn, rs = (drive.noisy_region(je["line"], g_, D) for g_ in (later_noisy, later_smooth))
verdict(drive.rule_replaced_by_noise(je, drive.phase_jumps(later_noisy, D), rn, HEIGHT), AGREES,
        "shift replaced by a noisy region")
verdict(drive.rule_replaced_by_noise(je, drive.phase_jumps(later_smooth, D), rs, HEIGHT),
        DISAGREES, "shift replaced by a smooth field")
verdict(drive.rule_replaced_by_noise(je, je, rs, HEIGHT), UNDECIDED, "shift still there")
verdict(drive.rule_replaced_by_noise(jg, jg, rs, HEIGHT), UNDECIDED, "no early shift")

# --- expansion and faults, from the window-mean displacement --------------------
rise = 2e-3 * D * (1 - 2 * c / (NC - 1)) * (r / NR)
fault = np.where(across > 0, -0.02 * D, 0)
osc = 5e-3 * D * np.cos(np.pi * c / (NC - 1))   # the oscillation at the window's end
ex = drive.expansion(grid(uy_mean=rise + fault), D)
verdict(drive.rule_expansion(ex), AGREES, "expansion near, shrinking far (window mean)")
snap = grid(dy=osc)
verdict(drive.rule_expansion(drive.expansion(snap, D)), DISAGREES,
        "expansion: none on average, the oscillation in the snapshot")
assert drive.expansion(snap, D, "dy")["near"] > 0 > \
    drive.expansion(snap, D, "dy")["far"], "the snapshot alone looks like expansion"
verdict(drive.rule_expansion(drive.expansion(grid(uy_mean=1e-3 * rise), D)), DISAGREES,
        "expansion: 1000 x smaller than RISE")
fa = drive.faults(grid(uy_mean=rise + fault), D)
close(fa["largest"][0]["offset"], 0.02, 1e-3, "largest neighbour offset (D)")
close(fa["line"]["angle"], -60, 3, "fault line angle (deg)")
verdict(drive.rule_fault(fa, HEIGHT), AGREES, "fault line at 60 degrees")
fs = drive.faults(grid(uy_mean=rise + 1e-6 * D * rng.standard_normal((NR, NC))), D)
verdict(drive.rule_fault(fs, HEIGHT), DISAGREES, "fault: a smooth expansion with noise")
whole = grid(uy_mean=1e-3 * D * (r / NR + 0.2) * (1 + 0.1 * c / NC))
verdict(drive.rule_poly_expands(drive.expansion(whole, D), fs, HEIGHT), AGREES,
        "the whole system expands, no fault")
verdict(drive.rule_poly_expands(ex, fa, HEIGHT), DISAGREES, "half rises, a fault")
verdict(drive.rule_poly_expands(drive.expansion(snap, D), fs, HEIGHT), DISAGREES,
        "whole expansion: only in the snapshot")
near_fault = grid(ax_phase=drive.wrap(np.pi * (across > 0)), uy_mean=rise + fault)
verdict(drive.rule_shift_on_fault(drive.phase_jumps(near_fault, D), fa, HEIGHT, D), AGREES,
        "the phase shift lies on the fault line")
off = ((X - p0[0] - 20 * D) * normal[0] + (Y - p0[1]) * normal[1]) > 0
verdict(drive.rule_shift_on_fault(drive.phase_jumps(grid(ax_phase=drive.wrap(np.pi * off)), D),
                                  fa, HEIGHT, D), DISAGREES, "the phase shift 17 D off the fault")

# the time course: rising from t = 0.3 s, or never
t = np.arange(0, 2.57, 0.01)
course = (np.arange(len(t)), t, 2e-3 * np.clip(t - 0.3, 0, None), -1e-3 * t, 1e-3 * t)
cc = drive.expansion_course(*course)
close(cc["onset"], 0.3 + drive.RISE / 2e-3, 0.011, "onset: near quarter above RISE from (s)")
verdict(drive.rule_starts_to_expand(cc), AGREES, "starts to expand at 0.3 s")
never = drive.expansion_course(t, t, 1e-3 * np.sin(40 * t), -1e-3 * t, 0 * t)
verdict(drive.rule_starts_to_expand(never), DISAGREES, "oscillates about zero")

# --- velocity, standing wave, vertical structure, mirage ------------------------
A = 1 + 0.3 * rng.random((NR, NC))
phi = rng.uniform(-np.pi, np.pi, (NR, NC))
vel = grid(ax_amp=A, ax_phase=phi, vx=-A * np.cos(phi) / W)
close(drive.velocity_phase(vel, FREQ)["corr"], 1, 1e-12, "velocity / phase correlation")
noise_v = drive.velocity_phase(grid(ax_amp=A, ax_phase=phi, vx=rng.standard_normal((NR, NC))),
                               FREQ)
verdict(drive.rule_velocity_phase(drive.velocity_phase(vel, FREQ), noise_v), DISAGREES,
        "velocity and phase: unrelated in one")
g1 = grid(ax_amp=A, ax_phase=phi)
g2 = grid(ax_amp=1 + 0.3 * rng.random((NR, NC)), ax_phase=rng.uniform(-np.pi, np.pi, (NR, NC)))
verdict(drive.rule_standing(drive.map_similarity(g1, g1)), AGREES, "standing: same maps")
verdict(drive.rule_standing(drive.map_similarity(g1, g2)), DISAGREES, "standing: unrelated maps")
vcol = grid(vx=np.sin(2 * np.pi * X / (60 * D)) + 0.1 * rng.standard_normal((NR, NC)))
vrow = grid(vx=np.sin(2 * np.pi * Y / (20 * D)) + 0.1 * rng.standard_normal((NR, NC)))
vrnd = grid(vx=rng.standard_normal((NR, NC)))
ec, er, en = (drive.explained(g_["vx"]) for g_ in (vcol, vrow, vrnd))
verdict(drive.rule_vertical_velocity(ec, ec), AGREES, "vertical velocity structure")
verdict(drive.rule_vertical_velocity(ec, er), DISAGREES, "velocity layered in depth")
verdict(drive.rule_vertical_velocity(ec, en), DISAGREES, "velocity random")
# the phase of a wave from the wall: speed uniform, or growing with depth as
# the continuum's h^(1/6) (the mirage the paper looks for)
depth = (NR - 1 - r) * drive.ROW * D + 0.5 * drive.ROW * D
straight = grid(ax_phase=drive.wrap(-W * X / 30.0))
mirage = grid(ax_phase=drive.wrap(-W * X / (30.0 * (depth / depth.max()) ** (1 / 6))))
slow = grid(ax_phase=drive.wrap(-W * X / 10.0))          # slower: more lines of equal phase
slow_mirage = grid(ax_phase=drive.wrap(-W * X / (10.0 * (depth / depth.max()) ** (1 / 6))))
vs, vm = (drive.borders(g_["ax_phase"], X, Y, D) for g_ in (slow, slow_mirage))
print("lines of equal phase: straight %d, tilt %.3g; mirage %d, tilt %.3g; coherence along "
      "columns %.3g / %.3g" % (vs["n_lines"], vs["tilt"], vm["n_lines"], vm["tilt"],
                               drive.verticality(slow["ax_phase"])["vertical"],
                               drive.verticality(slow_mirage["ax_phase"])["vertical"]))
verdict(drive.rule_vertical_phase(vs, vs), AGREES, "only vertical phase structure")
verdict(drive.rule_vertical_phase(vs, vm), DISAGREES, "a mirage")
uniform = drive.borders(np.zeros((NR, NC)), X, Y, D)
verdict(drive.rule_vertical_phase(uniform, uniform), UNDECIDED, "a uniform phase")
ss, sm = drive.phase_speed(straight, FREQ, D), drive.phase_speed(mirage, FREQ, D)
close(np.nanmedian(ss["speed"]), 30, 0.3, "phase speed of a 30 m/s wave (m/s)")
close(sm["exponent"], 1 / 6, 0.02, "mirage: exponent of speed ~ depth^b")
verdict(drive.rule_phase_speed(ss), AGREES, "phase speed without depth dependence")
verdict(drive.rule_phase_speed(sm), DISAGREES, "phase speed ~ depth^(1/6)")
standing = grid(ax_amp=np.abs(np.cos(2 * np.pi * X / (40 * D))) + 1e-3,
                ax_phase=np.where(np.cos(2 * np.pi * X / (40 * D)) > 0, 0.0, np.pi))
verdict(drive.rule_phase_speed(drive.phase_speed(standing, FREQ, D)), UNDECIDED,
        "phase speed of a standing wave")
dead = grid(ax_phase=straight["ax_phase"], ax_amp=TREND * np.where(r == NR - 1, 0.1, 1))
verdict(drive.rule_surface(ss, ss), AGREES, "sound along the surface")
verdict(drive.rule_surface(ss, drive.phase_speed(dead, FREQ, D)), DISAGREES,
        "a surface row at 0.1 of the amplitude")

# --- fuzzy borders: a sharp straight border on a gradient against a fuzzy one ---
border = 60 * D + 0.2 * (Y - Y.mean())           # a border steeper than 60 degrees
sharp = drive.wrap(-W * X / 300.0 + np.pi * (X > border))
jitter = np.repeat(rng.uniform(-2, 2, (NR, 1)), NC, axis=1) * D
fuzzy = drive.wrap(-W * X / 300.0 + np.pi * (X > border + jitter))
bs, bf = drive.borders(sharp, X, Y, D), drive.borders(fuzzy, X, Y, D)
bg = drive.borders(drive.wrap(-W * X / 10.0), X, Y, D)
print("borders: sharp %d lines, raggedness %.3g D; fuzzy %d, %.3g D; gradient %d, %.3g D" % (
    bs["n_lines"], bs["raggedness"], bf["n_lines"], bf["raggedness"], bg["n_lines"],
    bg["raggedness"]))
assert bs["raggedness"] < bf["raggedness"], "a sharp border scores as fuzzier than a fuzzy one"
verdict(drive.rule_fuzzier(bs, bf), AGREES, "poly fuzzier: fuzzy vs sharp border")
verdict(drive.rule_fuzzier(bf, bs), DISAGREES, "poly fuzzier: sharp vs fuzzy border")
verdict(drive.rule_fuzzier(bs, drive.borders(np.zeros((NR, NC)), X, Y, D)), UNDECIDED,
        "poly fuzzier: no borders")

# --- surface chains of loaded horizontal bonds ---------------------------------
ids = r * NC + c + 1
top = NR - 6
chain = (r >= top) & (c >= 10) & (c < 30)           # one chain of loaded bonds per row
bonds = [[ids[a, b], ids[a, b + 1], 1e-7, 1.0 if chain[a, b] and chain[a, b + 1] else 0.0, 0.0]
         for a in range(top, NR) for b in range(NC - 1)]
bonds += [[ids[a, b], ids[a + 1, b], 3e-7, 2.0, 60.0] for a in range(NR - 1) for b in range(NC)]
bonds = np.array(bonds)
loaded = drive.loaded_horizontal(bonds)
assert len(loaded) == 6 * 19, len(loaded)
rough = rng.uniform(-1, 1, (NR, NC))
coherent = grid(ax_phase=np.where(chain, 0.3, rough))
verdict(drive.rule_surface_chains(drive.surface_chains(coherent, loaded)), AGREES,
        "chains of loaded bonds oscillate together")
verdict(drive.rule_surface_chains(drive.surface_chains(grid(ax_phase=rough), loaded)),
        DISAGREES, "chains no more coherent than elsewhere")
verdict(drive.rule_surface_chains(drive.surface_chains(coherent, np.zeros((0, 2)))),
        UNDECIDED, "no loaded horizontal bonds")
whole_rows = drive.surface_chains(coherent, loaded, -1)
assert whole_rows["rows"] == NR - 1 and whole_rows["n_loaded"] == len(loaded), whole_rows
verdict(drive.rule_chains_cause_fuzziness(drive.rule_fuzzier(bs, bf), whole_rows), AGREES,
        "fuzzy borders and coherent chains")
verdict(drive.rule_chains_cause_fuzziness(drive.rule_fuzzier(bf, bs), whole_rows), UNDECIDED,
        "coherent chains, borders not fuzzier")
# --- the windows on the lattice of the drive's start ------------------------
# in.drive's window dumps (sorted by atom ID, which in.packing numbers by a
# spatial sort, not row by row): a surface bead of the last window has
# hopped 1.1 D along its row and one below it 0.6 D up, out of its row, as
# at 1/100 of the decks' damping; every other bead is within 1e-3 D of its site.
ids = rng.permutation(NR * NC) + 1
order = np.argsort(ids)
x0 = (X + rng.uniform(-1e-3, 1e-3, X.shape) * D).ravel()[order]
y0 = (Y + rng.uniform(-1e-3, 1e-3, Y.shape) * D).ravel()[order]
site = (r * NC + c).ravel()[order]          # each dump line's lattice site


def window(hop):
    """A window dump's columns; hop: the displacement since the start of the
    two hopping beads (sites (NR-1, 40) and (NR-3, 60))."""
    dx, dy = np.full(NR * NC, 1e-6), np.full(NR * NC, -2e-6)
    dx[site == (NR - 1) * NC + 40] = 1.1 * D * hop
    dy[site == (NR - 3) * NC + 60] = 0.6 * D * hop
    cols = {"id": np.sort(ids).astype(float), "x": x0 + dx, "y": y0 + dy,
            "vx": np.zeros(NR * NC), "vy": np.zeros(NR * NC), "diameter": np.full(NR * NC, D),
            "c_disp[1]": dx, "c_disp[2]": dy, "c_disp[4]": np.hypot(dx, dy)}
    for k in range(12):
        cols["f_locklast[%d]" % (k + 1)] = site + 1000.0 * k
    return cols


for hop in (0, 1):
    g = drive.lockin_maps(window(hop), NC)
    assert (g["ax_amp"] == r * NC + c).all(), "a bead off its start site (hop %d)" % hop
    close(float(np.abs(g["x"] - X).max() / D), 0, 1e-3, "lattice x of the start - site, hop %d" % hop)
    close(float(np.abs(g["y"] - Y).max() / D), 0, 1e-3, "lattice y of the start - site, hop %d" % hop)
    drive.checked_pairs(drive.interior(g["x"]), drive.interior(g["y"]), D)  # BadInput if off
# the window's end positions put the hopping beads on wrong sites and
# neighbours 0.6 D and more out of place, which the measures' pair check refuses
w = window(1)
end = lattice(w["x"], w["y"], NC)
assert (site[end] != r * NC + c).sum() >= 2, "the planted hops do not move a bead off its site"
try:
    drive.checked_pairs(drive.interior(w["x"][end]), drive.interior(w["y"][end]), D)
    raise AssertionError("the pair check took the end positions of hopped beads")
except BadInput as e:
    print("end positions refused:", e)
# the earlier windows take the last window's start; windows of other beads are refused
last = drive.window_columns(window(1), "last")
early = window(0)
del early["c_disp[1]"], early["c_disp[2]"], early["c_disp[4]"]
ge = drive.lockin_maps(early, NC, "early", False, drive.drive_start(last))
assert (ge["ax_amp"] == r * NC + c).all() and (ge["x"] == g["x"]).all()
early["id"] = early["id"] + 1
try:
    drive.lockin_maps(early, NC, "early", False, drive.drive_start(last))
    raise AssertionError("a window of other beads was taken")
except BadInput as e:
    print("other beads refused:", e)

print("all planted answers found, all null fields rejected")
