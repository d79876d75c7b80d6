#!/usr/bin/env python3
"""The voidage the fluid sees at the distributor against the particles' own (issue 20's
pressure-drop aim), over a run's averaging window: writes doc/validation/bottom_layer.csv
(one row per run; rerun it for each run with frames).

    bottom_layer.py <run> [<run> ...] [--frames 8]

For each of ``frames`` fluid frames spread over the window (analyse_run.py's
`average_from_s` to the end) and the particle frame nearest it:
- the share of the fluid's solid volume, sum (1 - eps) V over the cells below the
  floating wall (the distributor), of the particles' volume: the L2 smoothing of the
  void fraction (doc/coupling.md) spreads solids across the wall, which the fluid does
  not see, into cells where no particle can be;
- the voidage of the lowest cell layer above the wall, from the fluid's field and from
  the particles whose centres lie in it;
- what the fluid carries of the lowest layer's particles: sum (fluid force - buoyancy)
  along +x over their buoyant weight, and the bed's weight share that this layer lacks,
  sum (buoyant weight - fluid force + buoyancy) over the bed's buoyant weight;
- the distributor's share of the buoyant weight over the window, from the run's time
  series (the momentum budget).
"""

import argparse
import csv
import json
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
LAYER = 1.1 / 132  # m: the B.2 mesh's axial cell size (1.1 m in 132 cells)
COLUMNS = ["run", "frames", "from_s", "to_s", "solids_below_share", "eps_fluid_layer0",
           "eps_particles_layer0", "eps_fluid_layer1", "eps_particles_layer1",
           "fluid_carries_layer0", "layer0_deficit_share", "fluid_carries_above",
           "distributor_share"]


def layer_voidages(x_cells, eps, volume, x_particles, particle_volume, bottom, layer, n):
    """(solids below ``bottom`` in the field, the fluid's and the particles' voidage of
    the ``n`` cell layers of height ``layer`` above it). Cell values are volume-weighted;
    a layer's volume is that of its cells."""
    below = x_cells < bottom
    solids_below = float(np.sum((1 - eps[below]) * volume[below]))
    fluid, particles = [], []
    for j in range(n):
        lo, hi = bottom + j * layer, bottom + (j + 1) * layer
        c = (x_cells >= lo) & (x_cells < hi)
        v = float(np.sum(volume[c]))
        fluid.append(float(np.sum(eps[c] * volume[c])) / v)
        p = (x_particles >= lo) & (x_particles < hi)
        particles.append(1 - float(np.sum(particle_volume[p])) / v)
    return solids_below, fluid, particles


def main(argv=None):
    import pyvista as pv
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("runs", nargs="+", choices=sorted(campaign.RUNS_BY_NAME))
    p.add_argument("--frames", type=int, default=8)
    a = p.parse_args(argv)
    dest = ROOT / "doc/validation/bottom_layer.csv"
    rows = {}
    if dest.exists():
        with open(dest) as f:
            rows = {r["run"]: r for r in csv.DictReader(f)}
    for name in a.runs:
        out = RUNS_HOME / name / f"output-{name}"
        summary = json.loads((ROOT / "doc/validation" / name / "summary_row.json")
                             .read_text())
        start, end = summary["extra"]["average_from_s"], summary["row"]["t_end_s"]
        fc = read_pvd(out / f"{name}.pvd").subset(start_time=start)
        pc = read_pvd(out / f"{name}_particles.pvd")
        picks = np.unique(np.linspace(0, len(fc) - 1, min(a.frames, len(fc))).astype(int))
        share, f0, p0, f1, p1, c0, d0, ca = [], [], [], [], [], [], [], []
        pt = campaign.RUNS_BY_NAME[name].particle
        for k in picks:
            files = fc.files[k]
            m = pv.merge([pv.read(str(f)) for f in files]) if len(files) > 1 else pv.read(
                str(files[0]))
            cells = m.point_data_to_cell_data()
            vol = np.asarray(m.compute_cell_sizes(length=False, area=False,
                                                  volume=True)["Volume"])
            xc = np.asarray(m.cell_centers().points)[:, 0]
            kp = int(np.argmin(np.abs(pc.times - fc.times[k])))
            xs, vs, fs = [], [], []
            for f in pc.files[kp]:
                q = pv.read(str(f))
                if q.n_points:
                    xs.append(np.asarray(q.points)[:, 0])
                    vs.append(np.pi * np.asarray(q.point_data["diameter"])**3 / 6)
                    fs.append(np.asarray(q.point_data["fluid_force"])[:, 0]
                              - np.asarray(q.point_data["buoyancy_force"])[:, 0])
            xp, vp, fp = np.concatenate(xs), np.concatenate(vs), np.concatenate(fs)
            w = (pt.density - campaign.RHO_F) * vp * campaign.G
            low = (xp >= campaign.DISTRIBUTOR_X) & (xp < campaign.DISTRIBUTOR_X + LAYER)
            c0.append(float(np.sum(fp[low]) / np.sum(w[low])))
            d0.append(float(np.sum(w[low] - fp[low]) / np.sum(w)))
            ca.append(float(np.sum(fp[~low]) / np.sum(w[~low])))
            below, fl, pl = layer_voidages(xc, np.asarray(cells.cell_data["void_fraction"]),
                                           vol, xp, vp, campaign.DISTRIBUTOR_X, LAYER, 2)
            share.append(below / float(np.sum(vp)))
            f0.append(fl[0]), p0.append(pl[0]), f1.append(fl[1]), p1.append(pl[1])
        series = ROOT / "doc/validation" / name / "time_series.csv"
        with open(series) as f:
            ts = list(csv.DictReader(f))
        sel = [r for r in ts if float(r["time"]) >= start - 1e-9]
        d_share = np.mean([float(r["distributor_carries_N"]) / float(r["buoyant_weight_N"])
                           for r in sel])
        rows[name] = {"run": name, "frames": len(picks), "from_s": f"{start:.2f}",
                      "to_s": f"{end:.2f}", "solids_below_share": f"{np.mean(share):.4f}",
                      "eps_fluid_layer0": f"{np.mean(f0):.3f}",
                      "eps_particles_layer0": f"{np.mean(p0):.3f}",
                      "eps_fluid_layer1": f"{np.mean(f1):.3f}",
                      "eps_particles_layer1": f"{np.mean(p1):.3f}",
                      "fluid_carries_layer0": f"{np.mean(c0):.3f}",
                      "layer0_deficit_share": f"{np.mean(d0):.4f}",
                      "fluid_carries_above": f"{np.mean(ca):.4f}",
                      "distributor_share": f"{d_share:.4f}"}
        print(rows[name])
    def write(f):
        w = csv.DictWriter(f, COLUMNS, lineterminator="\n")
        w.writeheader()
        for r in sorted(rows.values(), key=lambda r: r["run"]):
            w.writerow(r)
    campaign.write_atomically(dest, write)
    return 0


if __name__ == "__main__":
    sys.exit(main())
