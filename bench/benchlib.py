"""What the benches of bench/ share: the launcher and the cached
equilibrated scene they run on, how they run LAMMPS and read its timers."""
import hashlib
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INPUTS = os.path.join(ROOT, "inputs")
sys.path.insert(0, os.path.join(ROOT, "python"))
from granwave import pipeline  # noqa: E402  (the tools' MPI launcher)
SECTIONS = ("Pair", "Neigh", "Comm", "Modify", "Output", "Other")


def mpirun(nproc):
    """The tools' MPI launcher for nproc ranks (python/granwave/pipeline.py's mpirun:
    GRANWAVE_MPIRUN, else OpenMPI with the 64 KiB eager limit)."""
    return pipeline.mpirun(nproc)


def lammps(lmp, deck, log, variables, nproc=1, timed=False):
    """The command line of a bench's LAMMPS run (python/granwave/pipeline.py's
    lammps_command), under /usr/bin/time -v with TIMED (read by cpu_share
    and max_rss)."""
    return pipeline.lammps_command(lmp, deck, log, variables, nproc,
                                   prefix=["/usr/bin/time", "-v"] if timed else ())


class RunFailed(SystemExit):
    """A LAMMPS run of a bench failed: stops the bench with the tail of its
    log unless the bench catches it; error is the log's last ERROR line."""

    def __init__(self, message, error):
        super().__init__(message)
        self.error = error


def sh(cmd, cwd, log, accept=None):
    """Run cmd in cwd; on failure raise RunFailed with the tail of its log,
    unless accept() says the run's exit is one the caller takes."""
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if proc.returncode != 0 and not (accept and accept()):
        text = open(os.path.join(cwd, log)).read() if os.path.exists(os.path.join(cwd, log)) else ""
        errors = [line for line in text.splitlines() if line.startswith("ERROR")]
        raise RunFailed("failed (%d): %s\n%s\n%s\n%s" % (proc.returncode, " ".join(cmd),
                                                         proc.stdout[-1500:], proc.stderr[-1500:],
                                                         text[-1500:]),
                        errors[-1] if errors else "exit %d" % proc.returncode)
    return proc


def ensure_launcher(lmp):
    if os.path.exists(lmp):
        return
    build = os.path.join(ROOT, "build")
    print("building %s" % lmp, flush=True)
    subprocess.run(["cmake", "-S", ROOT, "-B", build], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", build, "-j2", "--target", "lmp_granwave"], check=True,
                   stdout=subprocess.DEVNULL)


def ensure_scene(lmp, work, nx, ny, disperse, engine="stock", nproc=1, tmax=None):
    """The equilibrated nx x ny packing (inputs/in.packing + in.equilibrate
    with ENGINE, on nproc ranks), made once and cached in work under a name
    that holds the decks' digest (and the ranks, if more than one: the
    settled state differs from the serial one by round-off). With TMAX (s)
    the equilibration stops there, settled or not (tall packings settle
    slowly: 512 x 512 is still at 1.6e-12 J per bead after 0.2 s), and
    its state is the scene."""
    digest = hashlib.sha1()
    for deck in ("in.params", "in.packing", "in.equilibrate", "in.engine"):
        with open(os.path.join(INPUTS, deck), "rb") as f:
            digest.update(f.read())
    tag = ("" if disperse == "mono" else "_" + disperse) + ("" if engine == "stock" else
                                                             "_" + engine)
    tag += "_np%d" % nproc if nproc > 1 else ""
    tag += "_t%g" % tmax if tmax else ""
    scene = os.path.join(work, "scene_%dx%d%s_%s.restart" % (nx, ny, tag, digest.hexdigest()[:10]))
    if os.path.exists(scene):
        return scene
    print("making the %d x %d %s equilibrated scene in %s (once)" % (nx, ny, disperse, work),
          flush=True)
    pack = "scene_%dx%d%s.pack" % (nx, ny, tag)
    sh(lammps(lmp, os.path.join(INPUTS, "in.packing"), pack + ".log",
              dict(inputs=INPUTS, disperse=disperse, NX=nx, NY=ny, out=pack), nproc), work,
       pack + ".log")
    variables = dict(inputs=INPUTS, engine=engine, out=scene + ".tmp", **{"in": pack})
    cmd = lammps(lmp, os.path.join(INPUTS, "in.equilibrate"), pack + ".eq.log",
                 dict(variables, tmax=tmax) if tmax else variables, nproc)
    # with tmax, in.equilibrate's exit 'not settled' after writing its state
    sh(cmd, work, pack + ".eq.log",
       accept=(lambda: os.path.exists(scene + ".tmp")) if tmax else None)
    os.rename(scene + ".tmp", scene)
    return scene


def scene_energy(scene):
    """The kinetic energy per bead (J) at the end of a scene's equilibration
    (its .pack.eq.log beside it): settled or how far from it."""
    base = os.path.basename(scene)
    log = os.path.join(os.path.dirname(scene), base[:base.rindex("_")] + ".pack.eq.log")
    found = re.findall(r"KE per bead (\S+) J", open(log).read()) if os.path.exists(log) else []
    return float(found[-1]) if found else float("nan")


def runs(text):
    """Every run of a LAMMPS log, in order: loop time, ranks, steps, atoms and
    the timer breakdown's averages (s)."""
    out = []
    for m in re.finditer(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                         text):
        block = text[m.end():]
        block = block[:block.find("Loop time of")] if "Loop time of" in block else block
        timers = {}
        for name in SECTIONS:
            t = re.search(r"^%s\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|" % name, block, re.M)
            timers[name] = float(t.group(2)) if t else 0.0
        out.append({"loop": float(m.group(1)), "np": int(m.group(2)), "steps": int(m.group(3)),
                    "atoms": int(m.group(4)), "timers": timers})
    return out


def ns(run, seconds):
    """seconds of a run -> ns per atom-step per core"""
    return seconds * run["np"] / (run["steps"] * run["atoms"]) * 1e9


def cpu_share(stderr):
    """The smallest CPU share of /usr/bin/time -v's reports (%): below ~95 the
    cores were shared with other work and times are inflated."""
    return min(int(c) for c in re.findall(r"Percent of CPU this job got: (\d+)%", stderr))


def max_rss(stderr):
    """The largest resident set of /usr/bin/time -v's reports (MB)."""
    return max(int(k) for k in re.findall(r"Maximum resident set size \(kbytes\): (\d+)",
                                          stderr)) / 1024.0


COMPARE = os.path.join(ROOT, "bench", "in.compare")


def bare_step(lmp, work, scene, engine, nproc, steps, diag="none", log=None):
    """bench/in.compare (the bare step: a step pulse A = 0.01 D at the left
    wall) with ENGINE on nproc ranks under /usr/bin/time -v: the run's loop
    time, ranks, steps, atoms and timers (runs), LAMMPS' memory per rank
    (mem_lammps, MB), the thermo rows (step, cpu) of the run (cpu), max RSS
    per rank (rss, MB) and the CPU share (cpu_pct, %)."""
    log = log or "%s_np%d.log" % (engine, nproc)
    cmd = lammps(lmp, COMPARE, log, dict(inputs=INPUTS, scene=scene, engine=engine, steps=steps,
                                         diag=diag), nproc, timed=True)
    proc = sh(cmd, work, log)
    text = open(os.path.join(work, log)).read()
    res = runs(text)[-1]
    mem = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| \S+ \| (\S+) "
                     r"Mbytes", text)
    res["mem_lammps"] = float(mem[-1])
    # thermo rows "step time cpu" of the last run
    block = text[text.rfind("Step Time CPU"):text.rfind("Loop time")]
    res["cpu"] = [(int(a), float(c)) for a, _, c in re.findall(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s*$",
                                                              block, re.M)]
    res["rss"] = max_rss(proc.stderr)
    res["cpu_pct"] = cpu_share(proc.stderr)
    res["engine"] = engine
    return res
