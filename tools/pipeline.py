"""The runs behind the paper's figures: packings, equilibrations, pulses and
drives of inputs/, as a task graph run with build/lmp_granwave, reusing
every output already present in the output directory.

Sizes (see doc/paper.md for what each means and costs):
  test   32 x 16 pulses, 16 x 8 drive over 4 cycles (0.04 s)  - ctest
  quick  128 x 64 pulses, 32 x 16 drive over 20 cycles (0.2 s)
  full   256 x 256 pulses and drive over 256 cycles (2.56 s)  - the paper
"""
import json
import os
import subprocess
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

G = 9.81
SIZES = {
    "test": dict(NX=32, NY=16, DNX=16, DNY=8, duration=0.04),
    "quick": dict(NX=128, NY=64, DNX=32, DNY=16, duration=0.2),
    "full": dict(NX=256, NY=256, DNX=256, DNY=256, duration=2.56),
}
GRAVITIES = (G, 4 * G)            # Fig. 3: overlaps under 4 g are 4^(2/3) = 2.5 times larger
AMPLITUDES = (0.005, 0.01, 0.02, 0.04)   # Fig. 4, in D
POLY_P = 0.01


def packing_name(disperse, nx, ny, g):
    return "%s_%dx%d_g%g" % (disperse, nx, ny, g)


def pulse_name(pack, A):
    return "pulse_%s_A%g" % (pack, A)


def drive_name(pack):
    return "drive_%s" % pack


def scenes(size):
    """Names of the runs of each figure for one size."""
    s = SIZES[size]
    nx, ny = s["NX"], s["NY"]
    mono, poly = packing_name("mono", nx, ny, G), packing_name("poly", nx, ny, G)
    return dict(
        mono=pulse_name(mono, 0.01), poly=pulse_name(poly, 0.01),
        amplitudes={A: pulse_name(mono, A) for A in AMPLITUDES},
        gravity={g: pulse_name(packing_name("mono", nx, ny, g), 0.01) for g in GRAVITIES},
        half=pulse_name(packing_name("mono", nx, ny // 2, G), 0.01),
        drive_mono=drive_name(packing_name("mono", s["DNX"], s["DNY"], G)),
        drive_poly=drive_name(packing_name("poly", s["DNX"], s["DNY"], G)),
        NX=nx, NY=ny, DNX=s["DNX"], DNY=s["DNY"], duration=s["duration"])


class Task:
    def __init__(self, name, deck, product, deps, **variables):
        self.name, self.deck, self.product, self.deps = name, deck, product, deps
        self.variables = variables


def tasks(size):
    """Every run of one size, in an order that starts the longest chains first."""
    s = SIZES[size]
    out = {}

    def packing(disperse, nx, ny, g):
        name = packing_name(disperse, nx, ny, g)
        if name not in out:
            out["pack_" + name] = Task("pack_" + name, "in.packing", name + ".pack", [],
                                       NX=nx, NY=ny, disperse=disperse, P=POLY_P, g=g,
                                       out=name + ".pack")
            out[name] = Task(name, "in.equilibrate", name + ".eq", ["pack_" + name], g=g,
                             out=name + ".eq", **{"in": name + ".pack"})
        return name

    for disperse in ("mono", "poly"):
        pack = packing(disperse, s["DNX"], s["DNY"], G)
        out[drive_name(pack)] = Task(drive_name(pack), "in.drive", drive_name(pack) + ".dump",
                                     [pack], duration=s["duration"], out=drive_name(pack),
                                     **{"in": pack + ".eq"})
    runs = [("mono", s["NY"], G, A) for A in AMPLITUDES]
    runs += [("poly", s["NY"], G, 0.01), ("mono", s["NY"], 4 * G, 0.01),
             ("mono", s["NY"] // 2, G, 0.01)]
    for disperse, ny, g, A in runs:
        pack = packing(disperse, s["NX"], ny, g)
        name = pulse_name(pack, A)
        network = "yes" if A == 0.01 and g == G and ny == s["NY"] else "no"
        out[name] = Task(name, "in.pulse", name + ".speed", [pack], A=A, g=g, out=name,
                         network=network, **{"in": pack + ".eq"})
    return list(out.values())


class Runner:
    def __init__(self, root, outdir, np_=1, lmp=None):
        self.root, self.outdir, self.np = root, outdir, np_
        self.lmp = lmp or os.path.join(root, "build", "lmp_granwave")
        self.timings_path = os.path.join(outdir, "timings.json")
        self.timings = json.load(open(self.timings_path)) if os.path.exists(
            self.timings_path) else {}
        self.lock = threading.Lock()
        os.makedirs(os.path.join(outdir, "logs"), exist_ok=True)

    def command(self, task):
        inputs = os.path.join(self.root, "inputs")
        cmd = []
        if self.np > 1:
            cmd = ["mpirun", "-np", str(self.np), "--oversubscribe"]
            if os.geteuid() == 0:
                cmd.insert(1, "--allow-run-as-root")
        cmd += [self.lmp, "-in", os.path.join(inputs, task.deck), "-nocite", "-screen", "none",
                "-log", os.path.join("logs", task.name + ".log"),
                "-var", "inputs", inputs, "-var", "engine", "granwave"]
        for key, value in task.variables.items():
            cmd += ["-var", key, str(value)]
        return cmd

    def run(self, task):
        start = time.time()
        proc = subprocess.run(self.command(task), cwd=self.outdir, capture_output=True,
                              text=True)
        wall = time.time() - start
        if proc.returncode != 0 or not os.path.exists(os.path.join(self.outdir, task.product)):
            log = os.path.join(self.outdir, "logs", task.name + ".log")
            tail = open(log).read()[-3000:] if os.path.exists(log) else proc.stdout[-3000:]
            raise RuntimeError("%s failed (exit %d), see %s:\n%s"
                               % (task.name, proc.returncode, log, tail))
        with self.lock:
            self.timings[task.name] = dict(wall=round(wall, 2), np=self.np)
            json.dump(self.timings, open(self.timings_path, "w"), indent=1, sort_keys=True)
        print("  %-44s %8.1f s" % (task.name, wall), flush=True)

    def run_all(self, todo, jobs):
        """Run the tasks whose product is missing, at most jobs at a time, each
        once its dependencies are done."""
        done = {t.name for t in todo if os.path.exists(os.path.join(self.outdir, t.product))}
        pending = [t for t in todo if t.name not in done]
        print("%d runs to do, %d reused from %s" % (len(pending), len(done), self.outdir),
              flush=True)
        with ThreadPoolExecutor(jobs) as pool:
            running = {}
            while pending or running:
                ready = [t for t in pending if all(d in done for d in t.deps)]
                for t in ready[:jobs - len(running)]:
                    pending.remove(t)
                    running[pool.submit(self.run, t)] = t
                finished, _ = wait(running, return_when=FIRST_COMPLETED)
                for f in finished:
                    done.add(running.pop(f).name)
                    f.result()
