#!/usr/bin/env python3
"""Runs one run of the validation campaign (issue 12), or continues it.

    run_case.py <run> [--ranks N] [--time-end T] [--binary build/bin/eunoe-fluid-particles]

In examples/lsfb-<particle>/:
1. writes bed-<run>.csv (spread_bed.py: the particles spread over the run's drag-balance
   height, voidage from doc/validation/predictions.csv) unless it exists;
2. starts eunoe-fluid-particles on <run>.prm (mpirun with N ranks), its output in
   output-<run>/ and its log in output-<run>/log.txt. If output-<run>/ holds a coupled
   checkpoint, the run continues from it (a copy of the file with restart = true).
   --time-end stops earlier than the file's time end (the copy sets it).
"""

import argparse
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402
from spread_bed import spread_bed, write_bed_csv  # noqa: E402

ROOT = HERE.parent.parent


def start_voidage(run):
    row = campaign.prediction(run, ROOT / "doc/validation/predictions.csv")
    return float(row[f"eps_{run.drag}"])


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", choices=sorted(campaign.RUNS_BY_NAME))
    p.add_argument("--ranks", type=int, default=2)
    p.add_argument("--time-end", type=float)
    p.add_argument("--binary", default=str(ROOT / "build/bin/eunoe-fluid-particles"))
    a = p.parse_args(argv)
    run = campaign.RUNS_BY_NAME[a.run]
    folder = ROOT / "examples" / run.folder
    prm = folder / f"{run.name}.prm"
    bed = folder / f"bed-{run.name}.csv"
    if not bed.exists():
        eps = start_voidage(run)
        x, h = spread_bed(run.particle.number, run.particle.diameter, eps, campaign.RADIUS,
                          campaign.DISTRIBUTOR_X, campaign.N_SIDES)
        write_bed_csv(bed, x)
        print(f"{bed.name}: {len(x)} particles over {h:.4f} m (eps {eps:.4f})")
    out = folder / f"output-{run.name}"
    restart = (out / "restart.cfd-dem.checkpoint").exists()
    text = prm.read_text()
    if restart or a.time_end is not None:
        if restart:
            text = text.replace("set restart    = false", "set restart    = true")
        if a.time_end is not None:
            text = text.replace(f"set time end         = {run.particle.time_end!r}",
                                f"set time end         = {a.time_end!r}")
        prm = folder / f"{run.name}.continue.prm"
        prm.write_text(text)
    out.mkdir(exist_ok=True)
    cmd = [a.binary, prm.name]
    if a.ranks > 1:
        cmd = ["mpirun", "-np", str(a.ranks)] + cmd
    with open(out / "log.txt", "a") as log:
        log.write(f"# {' '.join(cmd)} (restart: {restart})\n")
        log.flush()
        return subprocess.run(cmd, cwd=folder, stdout=log, stderr=subprocess.STDOUT).returncode


if __name__ == "__main__":
    sys.exit(main())
