"""Readers for the small in-situ outputs of granwave's scene decks
(inputs/in.pulse, inputs/in.drive) and the triangular-lattice bookkeeping
that the analyses share.

  read_dump(path)    last snapshot of a LAMMPS text dump: (step, {column: array}), sorted by id
  read_frames(path)  every snapshot of one: (steps, {column: array[frame, atom]}), sorted by id
  read_front(path)   fix ave/time vector file of compute wave/front: (steps, x[frame, row])
  read_speed(path)   in.pulse's per-row fix front/speed table: (row, v, v_error, samples, passed)
  read_local(path)   dump local of compute contact/local: (id1, id2, overlap, force, angle) rows
  read_timestep(log) the time step a run used, from its LAMMPS log
  read_course(path)  in.drive's .ycourse: (steps, t, near, far, all), one row per step
  write_maps(path, windows, meta) / read_maps(path)
                     a drive's window maps as compressed float32 (doc/figures/full/maps)
  lattice(x, y, nx)  atom indices as idx[row, column] (row 0 lowest, columns by x)
  write_json(path, res)  the results of tools/paper, scan, packings as strict JSON
                     (a missing measure: null)
  BadInput           what the readers raise for a file that is not what they expect
"""
import functools
import json
import math
import os
import re
import zipfile

import numpy as np

from . import ROOT


class BadInput(ValueError):
    """An output that is not what its reader expects (missing column, other
    size, NaN, not the file it should be): the message names file and what."""


def _lines(path, what):
    """A file's lines, and a function that turns a parse error into a
    BadInput naming the file and what it should have been."""
    with open(path) as f:
        lines = f.read().splitlines()

    def bad(e):
        return BadInput("%s: not %s (%s)" % (path, what, e))
    return lines, bad


def read_timestep(path):
    """Time step of the last `timestep` command a LAMMPS log echoes."""
    with open(path) as f:
        values = re.findall(r"^timestep\s+([-+0-9.eE]+)\s*$", f.read(), re.M)
    if not values:
        raise BadInput("%s: no timestep command in the log" % path)
    return float(values[-1])


def _snapshot(lines, i):
    """The snapshot whose ITEM: ATOMS line is lines[i]: step, columns and
    its atom rows sorted by id (a ValueError or IndexError if it is not
    whole)."""
    step, natoms = int(lines[i - 7]), int(lines[i - 5])
    columns = lines[i].split()[2:]
    if "id" not in columns:
        raise ValueError("no id column")
    rows = lines[i + 1:i + 1 + natoms]
    if len(rows) != natoms:
        raise ValueError("%d of its %d atoms' rows" % (len(rows), natoms))
    data = np.array(" ".join(rows).split(), dtype=float)
    if data.size != natoms * len(columns):
        raise ValueError("rows of another length than its %d columns" % len(columns))
    data = data.reshape(natoms, len(columns))
    return step, columns, data[np.argsort(data[:, columns.index("id")])]


def read_dump(path):
    """Last snapshot of a text dump as (step, {column: array}), rows sorted
    by id; a BadInput naming the file if it has no whole snapshot."""
    lines, bad = _lines(path, "a LAMMPS text dump with an id column")
    heads = [i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")]
    try:
        if not heads:
            raise ValueError("no snapshot")
        step, columns, data = _snapshot(lines, heads[-1])
    except (ValueError, IndexError) as e:
        raise bad(e)
    return step, {c: data[:, k] for k, c in enumerate(columns)}


def read_frames(path):
    """Every snapshot of a text dump of a fixed set of atoms as (steps,
    {column: array[frame, atom]}), each frame's rows sorted by id; a
    BadInput naming the file if a snapshot is not whole or has other atoms
    or columns than the first."""
    lines, bad = _lines(path, "a LAMMPS text dump of a fixed set of atoms")
    heads = [i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")]
    try:
        if not heads:
            raise ValueError("no snapshot")
        frames = [_snapshot(lines, i) for i in heads]
        columns, shape = frames[0][1], frames[0][2].shape
        for k, (_, c, data) in enumerate(frames):
            if c != columns or data.shape != shape:
                raise ValueError("snapshot %d has other atoms or columns" % k)
    except (ValueError, IndexError) as e:
        raise bad(e)
    steps = np.array([f[0] for f in frames])
    data = np.stack([f[2] for f in frames])
    return steps, {c: data[:, :, j] for j, c in enumerate(columns)}


def read_front(path):
    """fix ave/time mode vector file: steps and x[frame, row]; a BadInput
    naming the file if it is not one, or a frame is cut short."""
    lines, bad = _lines(path, "a fix ave/time vector file of the front")
    lines = [line for line in lines if not line.startswith("#")]
    steps, frames = [], []
    try:
        i = 0
        while i < len(lines):
            step, nrows = (int(v) for v in lines[i].split())
            rows = lines[i + 1:i + 1 + nrows]
            if len(rows) != nrows:
                raise ValueError("frame at step %d has %d of its %d rows"
                                 % (step, len(rows), nrows))
            steps.append(step)
            frames.append([float(line.split()[1]) for line in rows])
            i += 1 + nrows
        if not steps:
            raise ValueError("no frame")
    except (ValueError, IndexError) as e:
        raise bad(e)
    return np.array(steps), np.array(frames)


def read_speed(path):
    """Per-row front velocity table of in.pulse (row 0 at the bottom): row,
    v, v_error, samples, and passed (True where the front went beyond 80 %
    of the width, so that the fit spans the whole window). A BadInput for a
    table without the passed column (in.pulse before 2026-12-22)."""
    try:
        a = np.loadtxt(path, ndmin=2)
    except ValueError as e:
        raise BadInput("%s: not a .speed table of in.pulse (%s)" % (path, e))
    if a.shape[1] != 5 or not len(a):
        raise BadInput("%s: expected the columns row v v_error samples passed (a .speed of "
                       "in.pulse before 2026-12-22 lacks passed: run the pulse again)" % path)
    return a[:, 0].astype(int), a[:, 1], a[:, 2], a[:, 3].astype(int), a[:, 4] > 0


def read_course(path):
    """in.drive's expansion time course: steps, t (s) and the mean y
    displacement (D) of the near quarter, the far quarter and all columns.
    A drive resumed from its restart file appends, and every chunk's start
    repeats the line of its step: one row per step, the last written."""
    a = np.loadtxt(path, comments="#", ndmin=2)
    if a.shape[1] != 5 or not len(a):
        raise BadInput("%s: expected rows of step t near far all" % path)
    steps = a[:, 0].astype(np.int64)
    keep = np.sort(len(steps) - 1 - np.unique(steps[::-1], return_index=True)[1])
    a = a[keep]
    return a[:, 0].astype(np.int64), a[:, 1], a[:, 2], a[:, 3], a[:, 4]


def _planes(a):
    """float32 values as their four byte planes (most significant first):
    smooth fields compress far better so."""
    return np.ascontiguousarray(a.astype("<f4").view(np.uint8).reshape(-1, 4)[:, ::-1].T)


def write_maps(path, windows, meta):
    """A drive's window maps: windows {name: {column: array}} (per bead,
    sorted by id; the ids as int32, every other column as float32), meta a
    JSON-able dict (steps, time step, ...), in one compressed .npz."""
    arrays = {"meta": np.frombuffer(json.dumps(meta).encode(), np.uint8)}
    for w, cols in windows.items():
        for k, v in cols.items():
            arrays["%s/%s" % (w, k)] = (np.asarray(v, np.int32) if k == "id"
                                        else _planes(np.asarray(v)))
    np.savez_compressed(path, **arrays)


def read_maps(path):
    """write_maps' file back: (meta, {window: {column: float64 array}}); a
    BadInput naming the file if it is not one."""
    try:
        z = np.load(path)
        meta = json.loads(z["meta"].tobytes().decode())
    except (OSError, KeyError, ValueError, zipfile.BadZipFile) as e:
        raise BadInput("%s: not a granwave map file (%s)" % (path, e))
    windows = {}
    for key in z.files:
        if key == "meta":
            continue
        w, k = key.split("/", 1)
        v = z[key]
        windows.setdefault(w, {})[k] = (v.astype(float) if k == "id" else np.ascontiguousarray(
            v[::-1].T).view("<f4").ravel().astype(float))
    return meta, windows


def read_local(path):
    """Entries of the last snapshot of a dump local, as a float array; a
    BadInput naming the file if it has none or it is cut short."""
    lines, bad = _lines(path, "a LAMMPS dump local")
    heads = [i for i, line in enumerate(lines) if line.startswith("ITEM: ENTRIES")]
    try:
        if not heads:
            raise ValueError("no snapshot")
        start = heads[-1]
        n = int(lines[start - 5])
        rows = lines[start + 1:start + 1 + n]
        if len(rows) != n:
            raise ValueError("%d of its %d entries" % (len(rows), n))
        return np.loadtxt(rows, ndmin=2).reshape(n, len(lines[start].split()) - 2)
    except (ValueError, IndexError) as e:
        raise bad(e)


def read_params(deck):
    """The index variables a deck of inputs/ defines ({name: value}, a number
    where it is one), its first definition of each: what a run of it uses
    unless -var overrides it. The tools take D, g, dt and the drive's
    frequency and acceleration from here (in.params, in.drive), not from
    copies of their own."""
    values = {}
    with open(deck) as f:
        for name, value in re.findall(r"^variable\s+(\S+)\s+index\s+(\S+)", f.read(), re.M):
            try:
                values.setdefault(name, float(value))
            except ValueError:
                values.setdefault(name, value)
    return values


@functools.lru_cache(maxsize=None)
def inputs_params(name):
    """read_params of inputs/NAME in this repository, read once (the tools
    only read the values)."""
    return read_params(os.path.join(ROOT, "inputs", name))


# the triangular lattice's row spacing in units of its bead diameter D (the
# one place it is written)
ROW = np.sqrt(3) / 2


def lattice(x, y, nx):
    """idx[row, column] of a packing of rows of nx beads (row 0 lowest); a
    ValueError if the beads are not rows of nx (another box's nx)."""
    if nx < 1 or len(x) % nx:
        raise ValueError("%d beads are not rows of %d" % (len(x), nx))
    order = np.lexsort((x, y))
    idx = order.reshape(len(x) // nx, nx)
    yr = y[idx]
    if (yr.max(axis=1)[:-1] >= yr.min(axis=1)[1:]).any():
        raise ValueError("%d beads are not rows of %d: rows overlap in y" % (len(x), nx))
    # rows are ~0.87 D apart in y, far more than any bead's offset in a row
    for r in range(idx.shape[0]):
        idx[r] = idx[r][np.argsort(x[idx[r]])]
    return idx


def _plain(o):
    """A results tree as plain JSON values: without the lines' point sets (line_fit's
    "points"), which are the maps' business, not the results'; numpy arrays
    and scalars as lists and numbers; a number that is not finite (a measure
    that has none: nan; the decay length of a profile that does not decay:
    inf) as null, which strict JSON readers take."""
    if isinstance(o, dict):
        return {k: _plain(v) for k, v in o.items() if k != "points"}
    if isinstance(o, (list, tuple)):
        return [_plain(v) for v in o]
    if hasattr(o, "tolist"):
        return _plain(o.tolist())
    if isinstance(o, float) and not math.isfinite(o):
        return None
    return o


def read_json(path, remedy):
    """A JSON record (made.json, results.json); a BadInput that names it and
    REMEDY if it is not JSON (a run stopped while writing it)."""
    with open(path) as f:
        try:
            return json.load(f)
        except ValueError as e:
            raise BadInput("%s is not a JSON record (%s); %s" % (path, e, remedy))


def write_json(path, res):
    """res as strict JSON (_plain): the results files of tools/paper,
    tools/scan and tools/packings."""
    with open(path, "w") as f:
        json.dump(_plain(res), f, indent=1, allow_nan=False)


if __name__ == "__main__":
    from . import cli
    cli.main(__doc__, "import it (sys.path.insert(0, 'tools'); import granwave_io) to read "
                     "dumps, fronts, speeds and local dumps")
