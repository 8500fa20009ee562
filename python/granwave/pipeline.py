"""The runs behind the paper's figures: packings, equilibrations, pulses and
drives of inputs/, and each drive's linear references (inputs/in.response
at the drive's frequency, acceleration and damping on its starting state,
and on the state near its end: its last restart), as a task graph run with
build/lmp_granwave.

Every run is recorded in OUT/made.json with what it was made from (the
binary's, its decks' and its inputs' hashes, its variables): an output is
reused only if it was made from exactly that, so a changed binary, deck or
parameter reruns what depends on it. A drive interrupted by a stop or a
crash continues from its latest restart file (inputs/in.drive) when the
pipeline runs again. While runs go on, a line every `interval` seconds
shows k/N done, each running task's % and ETA (from its thermo) and an
overall ETA.

Sizes (see doc/paper.md for what each means and costs):
  test   32 x 16 pulses, 16 x 8 drive over 4 cycles (0.04 s)  - ctest
  quick  128 x 64 pulses, 32 x 16 drive over 20 cycles (0.2 s)
  medium 128 x 128 pulses and drive over 128 cycles (1.28 s)
  full   256 x 256 pulses and drive over 256 cycles (2.56 s)  - the paper
"""
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

from .io import BadInput, inputs_params, read_json

# The MPI launcher of the tools and benches (GRANWAVE_MPIRUN overrides it):
# OpenMPI with its shared-memory eager limit at 64 KiB, so that the 18 KB
# ghost messages of a 256 x 256 packing on 2 ranks go eagerly, not by
# rendezvous (doc/performance.md: 1.94x one rank against 1.77x)
MPIRUN = "mpirun --allow-run-as-root --oversubscribe --mca btl_vader_eager_limit 65536"


def mpirun(np_):
    """The command prefix of an NP-rank run."""
    return shlex.split(os.environ.get("GRANWAVE_MPIRUN", MPIRUN)) + ["-np", str(np_)]


def lammps_command(lmp, deck, log, variables=(), np_=1, prefix=(), screen=False):
    """The one command line of the project's LAMMPS runs (tools, benches,
    deck tests): mpirun() for np_ > 1, then PREFIX (e.g. /usr/bin/time -v),
    the launcher LMP on DECK with its log LOG, no citation reminder, no
    screen output unless SCREEN, and -var NAME VALUE for each item of
    VARIABLES (a dict), in order. A relative LMP path is made absolute (the
    runs' working directory is their own); a bare name is looked up in PATH."""
    if os.sep in lmp:
        lmp = os.path.abspath(lmp)
    cmd = (mpirun(np_) if np_ > 1 else []) + list(prefix)
    cmd += [lmp, "-in", deck, "-log", log, "-nocite"] + ([] if screen else ["-screen", "none"])
    for key, value in dict(variables).items():
        cmd += ["-var", key, str(value)]
    return cmd

G = inputs_params("in.params")["g"]
# window: cycles of each lock-in window of the drive (inputs/in.drive);
# g2: Fig. 3's second gravity in g, the paper's 4 where the packing stands:
# at 256 x 256 it has no static equilibrium above 2-3 g (doc/paper.md)
SIZES = {
    "test": dict(NX=32, NY=16, DNX=16, DNY=8, duration=0.04, window=1, g2=4),
    "quick": dict(NX=128, NY=64, DNX=32, DNY=16, duration=0.2, window=4, g2=4),
    "medium": dict(NX=128, NY=128, DNX=128, DNY=128, duration=1.28, window=8, g2=4),
    "full": dict(NX=256, NY=256, DNX=256, DNY=256, duration=2.56, window=16, g2=2),
}
AMPLITUDES = (0.005, 0.01, 0.02, 0.04)   # Fig. 4, in D
POLY_P = inputs_params("in.packing")["P"]
DT = inputs_params("in.params")["dt"]      # of the pulses; in.equilibrate: its own
DRIVE = inputs_params("in.drive")          # the drive's own defaults (dt, freq, accel, ...)
DRIVE_DT = DRIVE["dt"]
# what tools/paper --drive may change for both drives: the drive's own
# settings and the damping, which acts on velocities only, so that the
# drives still start from the decks' static equilibria (another Y, D or g
# would need other packings)
DRIVE_VARS = ("freq", "accel", "gamma_n", "gamma_s", "duration", "window")


def drive_variables(size, drive=None):
    """in.drive's -var settings of a size's two drives but in and out: the
    size's duration and window, and drive's ({variable of DRIVE_VARS: value
    as text}) over them."""
    s = SIZES[size]
    return dict(dict(duration=s["duration"], window=s["window"]), **dict(drive or {}))


# in.response's settings that a drive shares with the linear response of its
# starting state (the report's reference)
LINEAR_VARS = ("freq", "accel", "gamma_n", "gamma_s")


def linear_variables(drive=None):
    """in.response's -var settings of the drives' linear reference: the
    drives' frequency and acceleration (drive's, as drive_variables', or
    in.drive's) and drive's damping where it sets one (in.params' otherwise,
    as for the drives)."""
    drive = dict(drive or {})
    return dict({k: v for k, v in drive.items() if k in LINEAR_VARS},
                **{k: drive.get(k, repr(DRIVE[k])) for k in ("freq", "accel")})


def packing_name(disperse, nx, ny, g):
    return "%s_%dx%d_g%g" % (disperse, nx, ny, g)


def pulse_name(pack, A):
    return "pulse_%s_A%g" % (pack, A)


def drive_name(pack):
    return "drive_%s" % pack


def linear_name(pack, end=False):
    """The linear reference of pack's drive: of its starting state, or
    with end of the state the drive ends in."""
    return "linear_%s%s" % ("end_" if end else "", pack)


def gravities(size):
    """Fig. 3's two gravities (m/s^2) for one size."""
    return (G, SIZES[size]["g2"] * G)


def scenes(size, drive=None):
    """Names of the runs of each figure for one size; drive: {variable of
    DRIVE_VARS: value as text} for both drives, else the decks' drive
    (sc["drive"] holds it, sc["freq"] and sc["accel"] the drive's)."""
    s = SIZES[size]
    drive = dict(drive or {})
    nx, ny = s["NX"], s["NY"]
    mono, poly = packing_name("mono", nx, ny, G), packing_name("poly", nx, ny, G)
    return dict(
        size=size, mono=pulse_name(mono, 0.01), poly=pulse_name(poly, 0.01),
        amplitudes={A: pulse_name(mono, A) for A in AMPLITUDES},
        gravities=gravities(size),
        gravity={g: pulse_name(packing_name("mono", nx, ny, g), 0.01) for g in gravities(size)},
        half=pulse_name(packing_name("mono", nx, ny // 2, G), 0.01),
        drive_mono=drive_name(packing_name("mono", s["DNX"], s["DNY"], G)),
        drive_poly=drive_name(packing_name("poly", s["DNX"], s["DNY"], G)),
        linear_mono=linear_name(packing_name("mono", s["DNX"], s["DNY"], G)),
        linear_poly=linear_name(packing_name("poly", s["DNX"], s["DNY"], G)),
        linear_end_mono=linear_name(packing_name("mono", s["DNX"], s["DNY"], G), True),
        linear_end_poly=linear_name(packing_name("poly", s["DNX"], s["DNY"], G), True),
        NX=nx, NY=ny, DNX=s["DNX"], DNY=s["DNY"],
        duration=float(drive.get("duration", s["duration"])),
        window=int(float(drive.get("window", s["window"]))),
        freq=float(drive.get("freq", DRIVE["freq"])), accel=float(drive.get("accel", DRIVE["accel"])),
        drive=drive)


class Task:
    """One LAMMPS run. steps: its length in timesteps, or an upper bound
    (pulses stop at the far wall, equilibrations once settled), for the ETA;
    resume: the restart file it continues from after an interruption."""

    def __init__(self, name, deck, product, deps, atoms, steps, resume=None, **variables):
        self.name, self.deck, self.product, self.deps = name, deck, product, deps
        self.atoms, self.steps, self.resume = atoms, steps, resume
        self.variables = variables


def tasks(size, drive=None):
    """Every run of one size, in an order that starts the longest chains
    first; drive: as scenes'."""
    s = SIZES[size]
    sc = scenes(size, drive)
    out = {}

    def packing(disperse, nx, ny, g):
        name = packing_name(disperse, nx, ny, g)
        if name not in out:
            out["pack_" + name] = Task("pack_" + name, "in.packing", name + ".pack", [],
                                       nx * ny, 0, NX=nx, NY=ny, disperse=disperse, P=POLY_P,
                                       g=g, out=name + ".pack")
            # in.equilibrate: tmax 0.2 s at dt 2e-6 s at most; typically a quarter
            out[name] = Task(name, "in.equilibrate", name + ".eq", ["pack_" + name], nx * ny,
                             25000, g=g, out=name + ".eq", **{"in": name + ".pack"})
        return name

    for disperse in ("mono", "poly"):
        pack = packing(disperse, s["DNX"], s["DNY"], G)
        name = drive_name(pack)
        out[name] = Task(name, "in.drive", name + ".dump", [pack], s["DNX"] * s["DNY"],
                         round(sc["duration"] / DRIVE_DT), resume=name + ".restart",
                         **dict(drive_variables(size, drive), out=name,
                                **{"in": pack + ".eq"}))
        # the linear response of the drive's starting state at its frequency,
        # acceleration and damping (compute linear/response, seconds), and of
        # the state near its end (its last restart, written at in.drive's last
        # stop before the end): what the state's own change does to the response,
        # apart from the drive's nonlinearity
        for lin, deps, start in ((linear_name(pack), [pack], pack + ".eq"),
                                 (linear_name(pack, True), [name], name + ".restart")):
            out[lin] = Task(lin, "in.response", lin + ".dump", deps, s["DNX"] * s["DNY"], 0,
                            **dict(linear_variables(drive), out=lin + ".dump", **{"in": start}))
    runs = [("mono", s["NY"], G, A) for A in AMPLITUDES]
    runs += [("poly", s["NY"], G, 0.01), ("mono", s["NY"] // 2, G, 0.01),
             ("mono", s["NY"], gravities(size)[1], 0.01)]
    for disperse, ny, g, A in runs:
        pack = packing(disperse, s["NX"], ny, g)
        name = pulse_name(pack, A)
        network = "yes" if A == 0.01 and g == G and ny == s["NY"] else "no"
        # the front crosses at about 30 m/s
        out[name] = Task(name, "in.pulse", name + ".speed", [pack], s["NX"] * ny,
                         round(s["NX"] * 1e-3 / 30 / DT), A=A, g=g, out=name,
                         network=network, **{"in": pack + ".eq"})
    return list(out.values())


# what to do with a record of runs (made.json) that is not JSON
MADE_REMEDY = "remove it, and its runs are made again"


def file_hash(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def deck_files(inputs, deck):
    """A deck and the decks it includes (include ${inputs}/in.NAME)."""
    files, todo = [], [deck]
    while todo:
        d = todo.pop()
        if d not in files:
            files.append(d)
            todo += re.findall(r"^\s*include\s+\$\{inputs\}/(\S+)",
                               open(os.path.join(inputs, d)).read(), re.M)
    return sorted(files)


def progress(log):
    """(% done, ETA in s or None) from the last thermo line of a run whose
    thermo has v_pct (and v_eta), or None."""
    if not os.path.exists(log):
        return None
    columns, found = None, None
    for line in open(log, errors="replace"):
        words = line.split()
        if words[:1] == ["Step"]:
            columns = words
        elif columns and len(words) == len(columns):
            try:
                values = dict(zip(columns, map(float, words)))
            except ValueError:
                columns = None
                continue
            if "v_pct" in values:
                found = (values["v_pct"], values.get("v_eta"))
        else:
            columns = None
    return found


def _duration(s):
    s = int(round(s))
    return "%d:%02d:%02d" % (s // 3600, s // 60 % 60, s % 60)


class Runner:
    def __init__(self, root, outdir, np_=1, lmp=None, interval=60):
        self.root, self.outdir, self.np, self.interval = root, outdir, np_, interval
        self.inputs = os.path.join(root, "inputs")
        self.lmp = lmp or os.path.join(root, "build", "lmp_granwave")
        if not (os.path.isfile(self.lmp) and os.access(self.lmp, os.X_OK)):
            sys.exit("ERROR: %s is not an executable; build it (tools/test) or give --lmp PATH"
                     % self.lmp)
        self.made_path = os.path.join(outdir, "made.json")
        try:
            self.made = read_json(self.made_path, MADE_REMEDY) \
                if os.path.exists(self.made_path) else {}
        except BadInput as e:
            sys.exit("ERROR: %s" % e)
        self.lock = threading.Lock()
        self.binary = file_hash(self.lmp)

    def made_from(self, task, stamps):
        """What an output of task is made from; stamps: the stamps of its deps."""
        decks = {d: file_hash(os.path.join(self.inputs, d))
                 for d in deck_files(self.inputs, task.deck)}
        return dict(binary=self.binary, decks=decks,
                    variables={k: str(v) for k, v in sorted(task.variables.items())},
                    deps={d: stamps[d] for d in sorted(task.deps)})

    @staticmethod
    def hash(made_from):
        return hashlib.sha256(json.dumps(made_from, sort_keys=True).encode()).hexdigest()[:16]

    def stamps(self, todo):
        """Every task's stamp: a hash of what it is made from, its deps' stamps included."""
        out, byname = {}, {t.name: t for t in todo}

        def stamp(name):
            if name not in out:
                t = byname[name]
                for d in t.deps:
                    stamp(d)
                out[name] = self.hash(self.made_from(t, out))
            return out[name]
        for t in todo:
            stamp(t.name)
        return out

    def record(self, task, **entry):
        with self.lock:
            self.made[task.name] = dict(entry, stamp=self.stamp[task.name])
            with open(self.made_path + ".part", "w") as f:
                json.dump(self.made, f, indent=1, sort_keys=True)
            os.replace(self.made_path + ".part", self.made_path)

    def is_done(self, task):
        m = self.made.get(task.name, {})
        return (m.get("state") == "done" and m.get("stamp") == self.stamp[task.name]
                and os.path.exists(os.path.join(self.outdir, task.product)))

    def resumable(self, task):
        m = self.made.get(task.name, {})
        return (task.resume is not None and m.get("state") == "running"
                and m.get("stamp") == self.stamp[task.name]
                and os.path.exists(os.path.join(self.outdir, task.resume)))

    def command(self, task, resume=False):
        variables = dict(dict(inputs=self.inputs, engine="granwave"), **task.variables)
        if resume:
            variables.update({"in": task.resume, "resume": "yes"})
        return lammps_command(self.lmp, os.path.join(self.inputs, task.deck), self.log(task),
                              variables, self.np)

    def log(self, task):
        return os.path.join(self.outdir, "logs", task.name + ".log")

    def run(self, task):
        made_from = self.made_from(task, self.stamp)
        if file_hash(self.lmp) != self.binary or self.hash(made_from) != self.stamp[task.name]:
            raise RuntimeError("%s: its binary or decks changed while tools/paper ran; run it "
                               "again to remake what depends on them" % task.name)
        resume = self.resumable(task)
        if resume:
            # the log of the interrupted part stays beside the new one
            os.replace(self.log(task), self.log(task) + ".%d" % int(time.time()))
        start = time.time()
        # a resumed run counts the time up to the restart file it continues
        m = self.made.get(task.name, {})
        if resume:
            kept = os.path.getmtime(os.path.join(self.outdir, task.resume))
            wall0 = m["wall"] + kept - m.get("started", kept)
        else:
            wall0 = 0.0
        self.record(task, state="running", np=self.np, wall=wall0, started=start,
                    made_from=made_from)
        print("  start %s%s" % (task.name, " (resumed)" if resume else ""), flush=True)
        proc = subprocess.run(self.command(task, resume), cwd=self.outdir, capture_output=True,
                              text=True)
        wall = wall0 + time.time() - start
        if proc.returncode != 0 or not os.path.exists(os.path.join(self.outdir, task.product)):
            log = self.log(task)
            tail = open(log).read()[-3000:] if os.path.exists(log) else proc.stdout[-3000:]
            raise RuntimeError("%s failed (exit %d), see %s:\n%s"
                               % (task.name, proc.returncode, log, tail))
        self.record(task, state="done", np=self.np, wall=round(wall, 2), started=start,
                    made_from=made_from)
        print("  done  %-44s %8.1f s" % (task.name, wall), flush=True)

    def status(self, todo, done, running, rate):
        """One line: k/N, the running tasks' % and ETA, the overall ETA (running
        tasks from their thermo, waiting ones from atoms x steps at the rate of
        the runs finished so far)."""
        parts, left = [], 0.0
        for t in running:
            p = progress(self.log(t))
            if p:
                parts.append("%s %.0f%%%s" % (t.name, p[0],
                                              "" if p[1] is None else " ETA " + _duration(p[1])))
                left += p[1] if p[1] is not None else t.atoms * t.steps * (1 - p[0] / 100) * rate
            else:
                parts.append(t.name)
                left += t.atoms * t.steps * rate
        left += sum(t.atoms * t.steps * rate for t in todo
                    if t.name not in done and t not in running)
        return "[%d/%d] %s | overall ETA ~%s" % (len(done), len(todo), ", ".join(parts),
                                                _duration(left / self.jobs))

    def plan(self, todo):
        """(the tasks to run, the names of those of them that resume, the names
        of the tasks reused) against OUT/made.json; prints the one-line summary."""
        self.stamp = self.stamps(todo)
        done = {t.name for t in todo if self.is_done(t)}
        pending = [t for t in todo if t.name not in done]
        resumed = [t.name for t in pending if self.resumable(t)]
        print("%d runs to do (%s), %d reused from %s"
              % (len(pending), "%d resumed" % len(resumed), len(done), self.outdir), flush=True)
        return pending, resumed, done

    def run_all(self, todo, jobs):
        """Run the tasks not made from exactly today's inputs, at most jobs at a
        time, each once its dependencies are done."""
        self.jobs = jobs
        try:
            os.makedirs(os.path.join(self.outdir, "logs"), exist_ok=True)
        except OSError as e:
            sys.exit("ERROR: cannot create the output directory %s: %s" % (self.outdir, e.strerror))
        pending, _, done = self.plan(todo)
        # seconds per atom-step for the ETA: 25 ns serial until runs have finished
        rate, work, spent = 25e-9 / self.np, 0.0, 0.0
        with ThreadPoolExecutor(jobs) as pool:
            running = {}
            last = time.time()
            while pending or running:
                ready = [t for t in pending if all(d in done for d in t.deps)]
                for t in ready[:jobs - len(running)]:
                    pending.remove(t)
                    running[pool.submit(self.run, t)] = t
                finished, _ = wait(running, timeout=self.interval, return_when=FIRST_COMPLETED)
                for f in finished:
                    t = running.pop(f)
                    f.result()
                    done.add(t.name)
                    if t.steps:
                        work += t.atoms * t.steps
                        spent += self.made[t.name]["wall"]
                        rate = spent / work
                if time.time() - last >= self.interval and (pending or running):
                    print(self.status(todo, done, list(running.values()), rate), flush=True)
                    last = time.time()
