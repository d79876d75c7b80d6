#!/usr/bin/env python3
"""Writes the campaign's predictions and parameter files (issue 12, doc/validation.md).

For every run of campaign.RUNS:
- asks eunoe-bed-expansion for the bed voidage at the run's inlet velocity by the drag
  balance of each law and by Richardson-Zaki (k of Eq. 5.4 and k = 1), with Table 6.4's
  liquid and the measured terminal velocity of Table 6.2 -> doc/validation/predictions.csv;
- writes examples/lsfb-<particle>/<run>.prm from contrib/validation/run.prm.in. Each run
  starts from the bed spread over its own law's drag-balance height (bed-<run>.csv,
  written by spread_bed.py; see the folder's README).

Usage: make_runs.py [--bed-expansion build/bin/eunoe-bed-expansion]
"""

import argparse
import csv
import io
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402

ROOT = HERE.parent.parent
LAWS = ("rong", "difelice", "beetstra", "gidaspow", "gidaspow_lethe")


def predictions(binary, particle, velocities):
    """Rows of eunoe-bed-expansion's CSV for @p particle at @p velocities (m/s)."""
    out = ROOT / "build" / f"predictions-{particle.name}.csv"
    cmd = [str(binary), "--name", particle.name, "--diameter", repr(particle.diameter),
           "--density", repr(particle.density), "--terminal-velocity",
           repr(particle.terminal_velocity), "--mass", repr(particle.mass),
           "--velocities", ",".join(repr(u) for u in velocities), "--fluid-density",
           repr(campaign.RHO_F), "--viscosity", repr(campaign.MU), "--column-diameter",
           repr(2 * campaign.RADIUS), "--output", str(out)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return list(csv.DictReader(f))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--bed-expansion", default=str(ROOT / "build/bin/eunoe-bed-expansion"))
    a = p.parse_args(argv)
    rows = []
    for particle in campaign.PARTICLES.values():
        us = sorted({r.U for r in campaign.RUNS if r.particle is particle})
        for row in predictions(a.bed_expansion, particle, us):
            rows.append(row)
    # The curves of the voidage plot (thesis Fig. 6.9): 40 velocities up to 0.9 U_0.
    curves = []
    for particle in campaign.PARTICLES.values():
        us = [particle.terminal_velocity * (0.05 + 0.85 * i / 39) for i in range(40)]
        curves += predictions(a.bed_expansion, particle, us)
    keep = ["particle", "U_m_s", "U_over_U0", "eps_rz", "eps_rz_k1"] + [
        f"eps_{law}" for law in LAWS] + ["n", "k", "Umf_m_s", "dp_Pa"]
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(keep)
    for r in rows:
        w.writerow([r[k] for k in keep])
    dest = ROOT / "doc/validation/predictions.csv"
    dest.parent.mkdir(parents=True, exist_ok=True)
    dest.write_text(out.getvalue())
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(keep)
    for r in curves:
        w.writerow([r[k] for k in keep])
    (dest.parent / "curves.csv").write_text(out.getvalue())
    template = (HERE / "run.prm.in").read_text()
    for run in campaign.RUNS:
        row = next(r for r in rows if r["particle"] == run.particle.name
                   and abs(float(r["U_m_s"]) - run.U) < 1e-9)
        eps = float(row[f"eps_{run.drag}"])
        pt = run.particle
        text = template
        subs = {
            "TITLE": f"{run.name}: {pt.name} at U = {run.U} m/s, {run.drag} drag, "
                     f"Saffman lift {'on' if run.lift else 'off'}",
            "PARTICLE_TEXT": f"{pt.number} {pt.name} particles of {pt.diameter} m, "
                             f"{pt.density} kg/m3 ({pt.mass:.4f} kg)",
            "U": repr(run.U), "DRAG": run.drag, "DRAG_BALANCE_LAW": run.drag,
            "LIFT": "true" if run.lift else "false", "EPS_START": f"{eps:.4f}",
            "BED_CSV": f"bed-{run.name}.csv", "NAME": run.name,
            "OUTPUT_FREQUENCY": str(pt.output_frequency), "TIME_END": repr(pt.time_end),
            "DIAMETER": repr(pt.diameter), "NUMBER": str(pt.number),
            "DENSITY": repr(pt.density),
        }
        for k, v in subs.items():
            text = text.replace("@" + k + "@", v)
        assert "@" not in text, run.name
        folder = ROOT / "examples" / run.folder
        folder.mkdir(exist_ok=True)
        (folder / f"{run.name}.prm").write_text(text)
        print(f"{run.folder}/{run.name}.prm: start eps {eps:.4f}")
    print(f"predictions: {dest.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
