#!/usr/bin/env python3
"""The slip a frozen, statistically uniform bed sees: how much of slip_deficit.py's
U_eff / U is the void-fraction filter's, and not the bed's structure.

    frozen_bed.py [--run alumina-U0.1220] [--mode pcm] [--smoothing-length L]
                  [--refinement N] [--label NAME] [--time-end 0.15] [--from 0.1]
                  [--build build] [--run-dir DIR]

It takes the run's own file and start (examples/<folder>/<run>.prm and spread_bed.py's
bed at the run's drag-balance voidage, the bed the run starts from), and freezes the
particles: gravity 0 and the particles' density times 1e6, so that the fluid forces move
them by less than 1e-6 of what they would (their drag is independent of their density).
The fluid then flows through a fixed random bed, at the run's inlet velocity, with the
run's mesh, drag law and void-fraction settings, except --mode (pcm, qcm, spm),
--smoothing-length (m; default the file's) and --refinement (spm's particle refinement
factor). The drag laws are fitted to such beds: every particle of a uniform random bed at
rest should see the superficial velocity U. The fluid settles in about 0.1 s (its time
constant in the bed, rho_f eps / beta_V, is about 0.02 s).

Its folder is DIR = $HOME/eunoe-runs/frozen-<label>/ (with its own copy of the program);
slip_deficit.py's statistics over the frames from --from on go to
doc/validation/frozen-bed/<label>/ (slip.csv, slip_summary.json).
"""

import argparse
import os
import re
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402
import slip_deficit  # noqa: E402
from run_case import ROOT, RUNS_HOME, copy_binary, set_key, start_voidage  # noqa: E402
from spread_bed import spread_bed, write_bed_csv  # noqa: E402

FREEZE = 1e6  # the density factor


def frozen_prm(text, path, run, mode, length, refinement, time_end):
    """The run's file @p text with the particles frozen and the filter chosen."""
    text = set_key(text, "output frequency", "10", path)
    text = set_key(text, "time end", repr(time_end), path)
    text = set_key(text, "checkpoint", "false", path)
    text = set_key(text, "density particles", repr(run.particle.density * FREEZE), path)
    text = set_key(text, "mode", mode, path)
    if length is not None:
        text = set_key(text, "l2 smoothing length", repr(length), path)
    text, n = re.subn(r"^(\s*set g\s*=\s*).*$", r"\g<1>0, 0, 0", text, count=1, flags=re.M)
    if n != 1:
        raise SystemExit(f"{path}: no `set g` to change")
    if mode == "spm":
        text = text.replace("  set mode", f"  set particle refinement factor = {refinement}\n"
                            "  set mode", 1)
    return text


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--run", default="alumina-U0.1220", choices=sorted(campaign.RUNS_BY_NAME))
    p.add_argument("--mode", default="pcm", choices=["pcm", "qcm", "spm"])
    p.add_argument("--smoothing-length", type=float)
    p.add_argument("--refinement", type=int, default=1)
    p.add_argument("--label")
    p.add_argument("--time-end", type=float, default=0.15)
    p.add_argument("--from", dest="start", type=float, default=0.1)
    p.add_argument("--build", type=Path, default=ROOT / "build")
    p.add_argument("--run-dir", type=Path)
    a = p.parse_args(argv)
    run = campaign.RUNS_BY_NAME[a.run]
    if run.start != "spread":
        raise SystemExit(f"--run {a.run}: a spread start is needed (the frozen bed is its "
                         "start)")
    label = a.label or f"{a.run}-{a.mode}" + (
        f"-L{a.smoothing_length:g}" if a.smoothing_length is not None else "")
    run_dir = (a.run_dir or RUNS_HOME / f"frozen-{label}").resolve()
    if run_dir.is_relative_to(ROOT.resolve()):
        raise SystemExit(f"{run_dir}: a run's folder stays outside the work tree")
    run_dir.mkdir(parents=True, exist_ok=True)
    bindir = run_dir / "bin"
    if not (bindir / "eunoe-fluid-particles").exists():
        copy_binary(a.build.resolve(), bindir, "eunoe-fluid-particles")
    source = ROOT / "examples" / run.folder / f"{run.name}.prm"
    prm = run_dir / "frozen.prm"
    prm.write_text(frozen_prm(source.read_text(), source, run, a.mode, a.smoothing_length,
                              a.refinement, a.time_end))
    eps = start_voidage(run)
    x, height = spread_bed(run.particle.number, run.particle.diameter, eps,
                           campaign.RADIUS, campaign.DISTRIBUTOR_X, campaign.N_SIDES)
    write_bed_csv(run_dir / f"bed-{run.name}.csv", x)
    out = run_dir / f"output-{run.name}"
    out.mkdir(exist_ok=True)
    env = dict(os.environ, LD_LIBRARY_PATH=str(bindir))
    with open(out / "log.txt", "w") as log:
        rc = subprocess.run(["nice", "-n", "10", str(bindir / "eunoe-fluid-particles"),
                             prm.name], cwd=run_dir, stdout=log, stderr=subprocess.STDOUT,
                            env=env).returncode
    if rc != 0:
        raise SystemExit(f"{out / 'log.txt'}: eunoe-fluid-particles failed ({rc})")
    rows, summary = slip_deficit.analyse(run, out, a.start, height=height)
    summary.update({"label": label, "mode": a.mode, "smoothing_length_m":
                    a.smoothing_length, "bed_voidage": eps, "bed_height_m": height})
    slip_deficit.write_results(ROOT / "doc/validation/frozen-bed" / label, rows, summary)
    return 0


if __name__ == "__main__":
    sys.exit(main())
