#!/usr/bin/env python3
"""Runs one run of the validation campaign (issues 12 and 20), or continues it.

    run_case.py <run> [--ranks N] [--time-end T] [--run-dir DIR] [--build build]
                [--new-binary]
    run_case.py packing-<particle> [...]     (the DEM packing a packed run starts from)

Each run lives in its own folder outside the work tree, DIR = $HOME/eunoe-runs/<run>/ by
default (issue 20):
1. DIR/bin holds the run's own copy of the programs and of Eunoe's shared libraries,
   taken from --build the first time (--new-binary replaces them: a run's binary does not
   change under it otherwise). The run starts with LD_LIBRARY_PATH=DIR/bin, at nice 10.
2. DIR holds its own copy of examples/lsfb-<particle>/<run>.prm, taken once.
3. A spread start writes DIR/bed-<run>.csv (spread_bed.py: the particles spread over the
   run's drag-balance height, voidage from doc/validation/predictions.csv) unless it
   exists. A packed start copies the packing's final checkpoint
   ($HOME/eunoe-runs/packing-<particle>/packing-<particle>.checkpoint, once that folder
   says `finished`) unless DIR has it.
4. The output goes to DIR/output-<run>/ and the log to DIR/output-<run>/log.txt. If the
   output holds a coupled checkpoint (a packing: its DEM checkpoint), the run continues
   from it (a copy of the file with restart = true). --time-end stops earlier than the
   file's time end (the copy sets it). A run that reaches its file's time end writes
   DIR/finished.
"""

import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402
from spread_bed import spread_bed, write_bed_csv  # noqa: E402

ROOT = HERE.parent.parent
RUNS_HOME = Path(os.environ.get("HOME", "/tmp")) / "eunoe-runs"
PACKINGS = {f"packing-{name}": p for name, p in campaign.PARTICLES.items()}


def coupled_checkpoint(run):
    """A coupled run's checkpoint index, relative to its folder (run.prm.in's output
    path and restart filename)."""
    return f"output-{run}/restart.cfd-dem.checkpoint"


def start_voidage(run):
    row = campaign.prediction(run, ROOT / "doc/validation/predictions.csv")
    return float(row[f"eps_{run.drag}"])


def copy_binary(build, bindir, program):
    """The program and Eunoe's shared libraries of @p build into @p bindir."""
    bindir.mkdir(parents=True, exist_ok=True)
    src = build / "bin" / program
    if not src.exists():
        raise SystemExit(f"{src}: no such program; build it first (scripts/build.sh)")
    shutil.copy2(src, bindir / program)
    libs = sorted(build.glob("libeunoe_*.so"))
    if not libs:
        raise SystemExit(f"{build}: no libeunoe_*.so beside bin/")
    for lib in libs:
        shutil.copy2(lib, bindir / lib.name)


def set_key(text, key, value, path):
    """@p text with the first `set <key> = ...` set to @p value."""
    new, n = re.subn(r"^(\s*set " + re.escape(key) + r"\s*=\s*)\S+", r"\g<1>" + value, text,
                     count=1, flags=re.M)
    if n != 1:
        raise SystemExit(f"{path}: no `set {key}` to change")
    return new


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", choices=sorted(campaign.RUNS_BY_NAME) + sorted(PACKINGS))
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--time-end", type=float)
    p.add_argument("--run-dir", type=Path)
    p.add_argument("--build", type=Path, default=ROOT / "build")
    p.add_argument("--new-binary", action="store_true")
    a = p.parse_args(argv)
    packing = a.run in PACKINGS
    if packing:
        particle = PACKINGS[a.run]
        folder = ROOT / "examples" / f"lsfb-{particle.name}"
        program = "eunoe-particles"
        checkpoint = f"{a.run}.checkpoint"  # restart/filename, relative to DIR
    else:
        run = campaign.RUNS_BY_NAME[a.run]
        folder = ROOT / "examples" / run.folder
        program = "eunoe-fluid-particles"
        checkpoint = coupled_checkpoint(a.run)
    run_dir = (a.run_dir or RUNS_HOME / a.run).resolve()
    if run_dir.is_relative_to(ROOT.resolve()):
        raise SystemExit(f"{run_dir}: a run's folder stays outside the work tree (issue 20)")
    run_dir.mkdir(parents=True, exist_ok=True)
    bindir = run_dir / "bin"
    if a.new_binary or not (bindir / program).exists():
        copy_binary(a.build.resolve(), bindir, program)
    prm = run_dir / f"{a.run}.prm"
    if not prm.exists():
        shutil.copy2(folder / f"{a.run}.prm", prm)
    if not packing and run.start == "spread":
        bed = run_dir / f"bed-{run.name}.csv"
        if not bed.exists():
            eps = start_voidage(run)
            x, h = spread_bed(run.particle.number, run.particle.diameter, eps,
                              campaign.RADIUS, campaign.DISTRIBUTOR_X, campaign.N_SIDES)
            write_bed_csv(bed, x)
            print(f"{bed}: {len(x)} particles over {h:.4f} m (eps {eps:.4f})")
    elif not packing:
        mine = run_dir / f"{run.packing}.checkpoint"
        if not mine.exists():
            src = RUNS_HOME / run.packing / f"{run.packing}.checkpoint"
            if not (RUNS_HOME / run.packing / "finished").exists():
                raise SystemExit(f"{src}: the packing has not finished; run "
                                 f"`run_case.py {run.packing}` first")
            shutil.copy2(src, mine)
    restart = (run_dir / checkpoint).exists()
    text = prm.read_text()
    if restart or a.time_end is not None:
        if restart:
            text = set_key(text, "restart", "true", prm)
        if a.time_end is not None:
            text = set_key(text, "time end", repr(a.time_end), prm)
        prm = run_dir / f"{a.run}.continue.prm"
        prm.write_text(text)
    out = run_dir / f"output-{a.run}"
    out.mkdir(exist_ok=True)
    cmd = ["nice", "-n", "10", str(bindir / program), prm.name]
    if a.ranks > 1:
        cmd = ["mpirun", "-np", str(a.ranks)] + cmd
    env = dict(os.environ, LD_LIBRARY_PATH=str(bindir))
    with open(out / "log.txt", "a") as log:
        log.write(f"# {' '.join(cmd)} (restart: {restart})\n")
        log.flush()
        written = log.tell()
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        rc = subprocess.run(cmd, cwd=run_dir, stdout=log, stderr=subprocess.STDOUT,
                            env=env).returncode
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if not packing:
        record_cpu(out, after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime,
                   (out / "log.txt").read_bytes()[written:].decode(errors="replace"))
    if rc == 0 and a.time_end is None:
        # The file's own time end reached: a packing's checkpoint is now its final bed.
        (run_dir / "finished").write_text(f"{' '.join(cmd)}\n")
    return rc


def record_cpu(out, cpu_s, log_text):
    """Appends `cpu_s simulated_s` of one invocation to out/cpu.txt (analyse_run.py's
    cost): the CPU time of the run's processes, which neither a pause (SIGSTOP) nor the
    other lane's load inflates, over the simulated time its progress lines covered."""
    segments = campaign.progress_segments("# invocation\n" + log_text)
    if segments and segments[-1][0] > 0:
        with open(out / "cpu.txt", "a") as f:
            f.write(f"{cpu_s:.3f} {segments[-1][0]:.6f}\n")


if __name__ == "__main__":
    sys.exit(main())
