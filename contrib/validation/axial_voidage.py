#!/usr/bin/env python3
"""The bed's axial voidage profile over time, from the particle frames (issue 20): the
voidage of slabs of the column, 1 - (the particles' volume whose centres lie in the slab)
/ (the mesh's section x the slab's height), written to doc/validation/<run>/
axial_voidage.csv (time_s, x_m above the distributor, eps).

    axial_voidage.py <run> [--run-dir DIR] [--slab 0.025] [--every 1.0] [--rings 3]

With ``--rings N`` (N > 1) it also writes axial_voidage_rings.csv: each slab cut into N
rings of equal area (the inner ones bounded by circles holding k/N of the mesh's
section, the outer one the rest of the polygon), with each ring's voidage and its
particles' mean axial velocity. Why: in the alginate beds the particles rise along the
wall and fall in the core, and the dense layer at the distributor sits under the core;
the section's mean hides both.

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


def ring_slab_voidage(x, r, diameter, vx, bottom, slab, n_slabs, area, n_rings):
    """Per slab (rows) and equal-area ring (columns, from the axis out): the voidage,
    1 - particle volume / (area / n_rings x slab), and the mean axial velocity of the
    particles whose centres lie there (nan where none). Ring k < n_rings - 1 is bounded
    by the circles holding k / n_rings and (k + 1) / n_rings of ``area``; the outer ring
    is the rest of the section, so every ring's area is area / n_rings exactly."""
    x, r = np.asarray(x, dtype=float), np.asarray(r, dtype=float)
    volume = np.pi * np.asarray(diameter, dtype=float)**3 / 6
    radii = np.sqrt(np.arange(n_rings + 1) / n_rings * area / np.pi)
    radii[-1] = np.inf
    x_edges = bottom + slab * np.arange(n_slabs + 1)
    solid, _, _ = np.histogram2d(x, r, [x_edges, radii], weights=volume)
    count, _, _ = np.histogram2d(x, r, [x_edges, radii])
    momentum, _, _ = np.histogram2d(x, r, [x_edges, radii], weights=np.asarray(vx, dtype=float))
    with np.errstate(invalid="ignore", divide="ignore"):
        v = np.where(count > 0, momentum / count, np.nan)
    return 1 - solid / (area / n_rings * slab), v


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", choices=sorted(campaign.RUNS_BY_NAME))
    p.add_argument("--run-dir", type=Path)
    p.add_argument("--slab", type=float, default=0.025, help="m")
    p.add_argument("--every", type=float, default=1.0, help="s between the frames taken")
    p.add_argument("--rings", type=int, default=1,
                   help="equal-area rings per slab (> 1: axial_voidage_rings.csv too)")
    a = p.parse_args(argv)
    run = campaign.RUNS_BY_NAME[a.run]
    out = (a.run_dir or RUNS_HOME / run.name) / f"output-{run.name}"
    pvd = out / f"{run.name}_particles.pvd"
    if not pvd.exists():
        raise SystemExit(f"{pvd}: no particle frames (run the case first)")
    import pyvista as pv
    col = read_pvd(pvd)
    n_slabs = int(round(0.5 / a.slab))  # the beds stay below 0.47 m
    if a.rings < 1:
        p.error(f"--rings {a.rings}: at least 1")
    rows, ring_rows, last = [], [], -np.inf
    for t, files in zip(col.times, col.files):
        if t < last + a.every - 1e-9:
            continue
        last = t
        points, d, v = [], [], []
        for f in files:
            m = pv.read(str(f))
            if m.n_points:
                points.append(np.asarray(m.points))
                d.append(np.asarray(m.point_data["diameter"]))
                if a.rings > 1:
                    v.append(np.asarray(m.point_data["velocity"])[:, 0])
        points, d = np.concatenate(points), np.concatenate(d)
        centre, eps = slab_voidage(points[:, 0], d, campaign.DISTRIBUTOR_X, a.slab,
                                   n_slabs, campaign.AREA_MESH)
        rows += [(t, c, e) for c, e in zip(centre, eps)]
        if a.rings > 1:
            ring_eps, ring_v = ring_slab_voidage(
                points[:, 0], np.hypot(points[:, 1], points[:, 2]), d, np.concatenate(v),
                campaign.DISTRIBUTOR_X, a.slab, n_slabs, campaign.AREA_MESH, a.rings)
            ring_rows += [(t, c, k, ring_eps[i, k], ring_v[i, k])
                          for i, c in enumerate(centre) for k in range(a.rings)]
        print(f"t = {t:6.2f} s: " + " ".join(f"{e:.3f}" for e in eps[:20]))
    dest = ROOT / "doc/validation" / run.name
    dest.mkdir(parents=True, exist_ok=True)
    write_csv(dest / "axial_voidage.csv", ["time_s", "x_m", "eps"],
              [[f"{t:.3f}", f"{c:.4f}", f"{e:.4f}"] for t, c, e in rows])
    if a.rings > 1:
        write_csv(dest / "axial_voidage_rings.csv",
                  ["time_s", "x_m", "ring", "eps", "v_x_m_s"],
                  [[f"{t:.3f}", f"{c:.4f}", k, f"{e:.4f}", f"{u:.5f}"]
                   for t, c, k, e, u in ring_rows])
    return 0


def write_csv(path, header, rows):
    def write(f):
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)
    campaign.write_atomically(path, write)


if __name__ == "__main__":
    sys.exit(main())
