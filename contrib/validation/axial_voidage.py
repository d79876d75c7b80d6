#!/usr/bin/env python3
"""The bed's axial voidage profile over time, from the particle frames (issue 20): the
voidage of slabs of the column, 1 - (the particles' volume whose centres lie in the slab)
/ (the mesh's section x the slab's height), written to doc/validation/<run>/
axial_voidage.csv (time_s, x_m above the distributor, eps).

    axial_voidage.py <run> [--run-dir DIR] [--slab 0.025] [--every 1.0]

Why: the two voidages of the time series, the bed height's and the pressure slope's
(Eq. 6.37, fitted over the bed's middle), agree only in a uniform bed. Where they drift
apart (the alginate runs: a dense layer at the distributor, a wave of compaction), the
profile shows where the particles went. Centres binned, not volumes split: a slab of
2.5 cm holds 9-10 diameters, so the error is the few particles at its faces.
"""

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402

ROOT = HERE.parent.parent
sys.path.insert(0, str(ROOT / "contrib/postprocessing/src"))
from eunoe_post.io import read_pvd  # noqa: E402

RUNS_HOME = Path.home() / "eunoe-runs"


def slab_voidage(x, diameter, bottom, slab, n_slabs, area):
    """The voidage of ``n_slabs`` slabs of height ``slab`` from ``bottom`` up: the
    volume of the particles whose centre ``x`` lies in each, over area x slab."""
    edges = bottom + slab * np.arange(n_slabs + 1)
    solid, _ = np.histogram(x, edges, weights=np.pi * np.asarray(diameter)**3 / 6)
    return 0.5 * (edges[1:] + edges[:-1]) - bottom, 1 - solid / (area * slab)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", choices=sorted(campaign.RUNS_BY_NAME))
    p.add_argument("--run-dir", type=Path)
    p.add_argument("--slab", type=float, default=0.025, help="m")
    p.add_argument("--every", type=float, default=1.0, help="s between the frames taken")
    a = p.parse_args(argv)
    run = campaign.RUNS_BY_NAME[a.run]
    out = (a.run_dir or RUNS_HOME / run.name) / f"output-{run.name}"
    pvd = out / f"{run.name}_particles.pvd"
    if not pvd.exists():
        raise SystemExit(f"{pvd}: no particle frames (run the case first)")
    import pyvista as pv
    col = read_pvd(pvd)
    n_slabs = int(round(0.5 / a.slab))  # the beds stay below 0.47 m
    rows, last = [], -np.inf
    for t, files in zip(col.times, col.files):
        if t < last + a.every - 1e-9:
            continue
        last = t
        x, d = [], []
        for f in files:
            m = pv.read(str(f))
            if m.n_points:
                x.append(np.asarray(m.points)[:, 0])
                d.append(np.asarray(m.point_data["diameter"]))
        centre, eps = slab_voidage(np.concatenate(x), np.concatenate(d),
                                   campaign.DISTRIBUTOR_X, a.slab, n_slabs,
                                   campaign.AREA_MESH)
        rows += [(t, c, e) for c, e in zip(centre, eps)]
        print(f"t = {t:6.2f} s: " + " ".join(f"{e:.3f}" for e in eps[:20]))
    dest = ROOT / "doc/validation" / run.name
    dest.mkdir(parents=True, exist_ok=True)
    with open(dest / "axial_voidage.csv", "w") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["time_s", "x_m", "eps"])
        w.writerows([f"{t:.3f}", f"{c:.4f}", f"{e:.4f}"] for t, c, e in rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
