#!/usr/bin/env python3
"""Writes the fluidized case of run.sh (issue 19) into a folder: the validation run
alumina-U0.1570 (examples/lsfb-alumina/alumina-U0.1570.prm: the thesis's 72,400 alumina
particles, Table 6.4's liquid, 0.157033 m/s, rong drag, Saffman lift, B.2's solvers),
starting from its spread bed (contrib/validation's spread_bed with its fixed seed, at
the rong drag-balance voidage of doc/validation/predictions.csv, as run_case.py does),
with time end @p time_end, no output and no checkpoint (a timing run).

usage: fluidized_bed.py <folder> <time end (s)>
Writes <folder>/case.prm and <folder>/bed.csv; prints the bed's height."""

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "contrib" / "validation"))
import campaign  # noqa: E402
from run_case import start_voidage  # noqa: E402
from spread_bed import spread_bed, write_bed_csv  # noqa: E402

RUN = "alumina-U0.1570"


def substitute(text, key, value):
    """Sets `set <key> = <value>` (the one entry of that key); fails if it is missing."""
    pattern = re.compile(rf"^(\s*set {re.escape(key)}\s*=).*$", re.M)
    new, n = pattern.subn(lambda m: f"{m.group(1)} {value}", text)
    if n != 1:
        sys.exit(f"fluidized_bed.py: '{key}' found {n} times in {RUN}.prm, expected once")
    return new


def main(argv):
    folder, time_end = Path(argv[1]), float(argv[2])
    folder.mkdir(parents=True, exist_ok=True)
    run = campaign.RUNS_BY_NAME[RUN]
    eps = start_voidage(run)
    x, h = spread_bed(run.particle.number, run.particle.diameter, eps, campaign.RADIUS,
                      campaign.DISTRIBUTOR_X, campaign.N_SIDES)
    write_bed_csv(folder / "bed.csv", x)
    text = (ROOT / "examples" / run.folder / f"{RUN}.prm").read_text()
    for key, value in (("time end", f"{time_end:.6f}"), ("output frequency", "0"),
                       ("output path", "./output/"), ("checkpoint", "false"),
                       ("insertion file name", "bed.csv")):
        text = substitute(text, key, value)
    # The file's subsection timer is `type = end`: run.sh reads its sections.
    if not re.search(r"^subsection timer\n\s*set type\s*=\s*end$", text, re.M):
        sys.exit(f"fluidized_bed.py: {RUN}.prm has no `subsection timer / set type = end`")
    (folder / "case.prm").write_text(text)
    print(f"fluidized_bed.py: {len(x)} particles spread over {h:.4f} m (eps {eps:.4f}, "
          f"the rong drag balance at {run.U} m/s)")


if __name__ == "__main__":
    main(sys.argv)
