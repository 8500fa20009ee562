"""Readers for the small in-situ outputs of granwave's scene decks
(inputs/in.pulse, inputs/in.drive) and the triangular-lattice bookkeeping
that the analyses share.

  read_dump(path)    last snapshot of a LAMMPS text dump: (step, {column: array}), sorted by id
  read_frames(path)  every snapshot of one: (steps, {column: array[frame, atom]}), sorted by id
  read_front(path)   fix ave/time vector file of compute wave/front: (steps, x[frame, row])
  read_speed(path)   in.pulse's per-row fix front/speed table: (row, v, v_error, samples)
  read_local(path)   dump local of compute contact/local: (id1, id2, overlap, force, angle) rows
  read_timestep(log) the time step a run used, from its LAMMPS log
  lattice(x, y, nx)  atom indices as idx[row, column] (row 0 lowest, columns by x)
"""
import re

import numpy as np


def read_timestep(path):
    """Time step of the last `timestep` command a LAMMPS log echoes."""
    with open(path) as f:
        values = re.findall(r"^timestep\s+([-+0-9.eE]+)\s*$", f.read(), re.M)
    if not values:
        raise ValueError("no timestep command in " + path)
    return float(values[-1])


def read_dump(path):
    """Last snapshot of a text dump as (step, {column: array}), rows sorted by id."""
    with open(path) as f:
        lines = f.read().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    step = int(lines[start - 7])
    columns = lines[start].split()[2:]
    data = np.loadtxt(lines[start + 1:], ndmin=2)
    data = data[np.argsort(data[:, columns.index("id")])]
    return step, {c: data[:, k] for k, c in enumerate(columns)}


def read_frames(path):
    """Every snapshot of a text dump of a fixed set of atoms as (steps,
    {column: array[frame, atom]}), each frame's rows sorted by id."""
    with open(path) as f:
        lines = f.read().splitlines()
    heads = [i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")]
    columns = lines[heads[0]].split()[2:]
    natoms = int(lines[heads[0] - 5])
    steps = np.array([int(lines[i - 7]) for i in heads])
    data = np.empty((len(heads), natoms, len(columns)))
    for k, i in enumerate(heads):
        if lines[i].split()[2:] != columns or int(lines[i - 5]) != natoms:
            raise ValueError("%s: snapshot %d has other atoms or columns" % (path, k))
        frame = np.array(" ".join(lines[i + 1:i + 1 + natoms]).split(), dtype=float)
        frame = frame.reshape(natoms, len(columns))
        data[k] = frame[np.argsort(frame[:, columns.index("id")])]
    return steps, {c: data[:, :, j] for j, c in enumerate(columns)}


def read_front(path):
    """fix ave/time mode vector file: steps and x[frame, row]."""
    steps, frames = [], []
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    i = 0
    while i < len(lines):
        step, nrows = (int(v) for v in lines[i].split())
        steps.append(step)
        frames.append([float(line.split()[1]) for line in lines[i + 1:i + 1 + nrows]])
        i += 1 + nrows
    return np.array(steps), np.array(frames)


def read_speed(path):
    """Per-row front velocity table of in.pulse (row 0 at the bottom)."""
    a = np.loadtxt(path, ndmin=2)
    return a[:, 0].astype(int), a[:, 1], a[:, 2], a[:, 3].astype(int)


def read_local(path):
    """Entries of the last snapshot of a dump local, as a float array."""
    with open(path) as f:
        lines = f.read().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ENTRIES"))
    return np.loadtxt(lines[start + 1:], ndmin=2)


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


if __name__ == "__main__":
    import module_help
    module_help.main(__doc__, "import it (sys.path.insert(0, 'tools'); import granwave_io) to read "
                     "dumps, fronts, speeds and local dumps")
