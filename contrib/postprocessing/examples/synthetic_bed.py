"""Writes a synthetic liquid fluidized bed in Eunoe's output formats, to try eunoe-post
(and to draw the pictures of doc/postprocessing.md) while the solvers are unfinished.

    python synthetic_bed.py OUTPUT_DIR

Fluid: OUTPUT_DIR/cfd.pvd, a 1 m column (axis x) of 10 cm x 10 cm cross-section whose
bed of alumina-like particles (rho_p = 3586, rho_f = 996.78 kg/m3, thesis Table 6.4)
expands from eps = 0.42 to 0.55 with a time constant of 1 s and oscillates by 0.004; the
bed surface is smeared over 2 cm. Particles: OUTPUT_DIR/cfd_particles.pvd, 20,000
particles that diffuse in the bed (radially faster than axially) between the
outputs, so that the mixing indices rise over time. Nothing here is a simulation."""

import sys
from pathlib import Path

import numpy as np
import pyvista as pv

RHO_P, RHO_F, G = 3586.0, 996.78, 9.81
SIDE, LENGTH = 0.1, 1.0
AREA = SIDE * SIDE
N, D = 20000, 0.0031


def pvd(path, entries):
    body = "\n".join(f'    <DataSet timestep="{t:.6g}" part="0" file="{f}"/>' for t, f in entries)
    path.write_text('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n'
                    f"{body}\n  </Collection>\n</VTKFile>\n")


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / "particles").mkdir(exist_ok=True)
    mass = N * RHO_P * np.pi / 6 * D**3
    rng = np.random.default_rng(0)
    x = np.linspace(0, LENGTH, 101)
    y = np.linspace(-SIDE / 2, SIDE / 2, 7)
    mesh = pv.RectilinearGrid(x, y, y).cast_to_unstructured_grid()
    times = np.arange(0.0, 15.0 + 1e-9, 0.25)
    eps = 0.55 - 0.13 * np.exp(-times / 1.0) + 0.004 * np.sin(5.3 * times) + 0.001 * rng.standard_normal(len(times))
    fluid, parts = [], []
    h_prev = None
    pos = np.column_stack([rng.uniform(D / 2, 0.1, N), rng.uniform(-SIDE / 2 + D / 2, SIDE / 2 - D / 2, (2, N)).T])
    for k, (t, e) in enumerate(zip(times, eps)):
        h = mass / (RHO_P * AREA * (1 - e))
        grad = (1 - e) * (RHO_P - RHO_F) * G
        s = 0.003  # the bed surface, smeared over about two particle diameters
        xs = mesh.points[:, 0]
        # dp/dx = -grad (1 - tanh((x - h)/s)) / 2: linear in the bed, flat above
        p = 0.5 * grad * (s * np.log(2 * np.cosh((xs - h) / s)) - xs)
        p = p - p.min() + 50.0 * mesh.points[:, 1] + 2.0 * rng.standard_normal(len(xs))
        m = mesh.copy()
        m.point_data["pressure"] = p
        m.point_data["velocity"] = np.zeros((m.n_points, 3))
        m.point_data["void_fraction"] = np.where(xs < h, e, 1.0)
        m.save(str(out / f"cfd.{k:05d}.vtu"))
        fluid.append((t, f"cfd.{k:05d}.vtu"))
        # particles: stretch to the bed height, then diffuse with reflecting walls
        if k > 0:
            pos[:, 0] *= h / h_prev
            step = np.array([0.006, 0.012, 0.012])
            pos += rng.standard_normal((N, 3)) * step
            lo = np.array([D / 2, -SIDE / 2 + D / 2, -SIDE / 2 + D / 2])
            hi = np.array([h - D / 2, SIDE / 2 - D / 2, SIDE / 2 - D / 2])
            pos = np.where(pos < lo, 2 * lo - pos, pos)
            pos = np.where(pos > hi, 2 * hi - pos, pos)
        else:
            pos[:, 0] = rng.uniform(D / 2, h - D / 2, N)
        h_prev = h
        cells = np.column_stack([np.ones(N, dtype=np.int64), np.arange(N)]).ravel()
        grid = pv.UnstructuredGrid(cells, np.ones(N, dtype=np.uint8), pos.copy())
        grid.point_data["id"] = np.arange(N, dtype=np.int64)
        grid.point_data["type"] = np.zeros(N, dtype=np.int32)
        grid.point_data["diameter"] = np.full(N, D)
        for name in ("velocity", "angular_velocity", "force"):
            grid.point_data[name] = np.zeros((N, 3))
        grid.save(str(out / "particles" / f"cfd_particles.{k:05d}.vtu"))
        parts.append((t, f"particles/cfd_particles.{k:05d}.vtu"))
    pvd(out / "cfd.pvd", fluid)
    pvd(out / "cfd_particles.pvd", parts)
    print(f"wrote {len(times)} fluid and particle outputs to {out}; M_p = {mass:.5g} kg, A = {AREA} m2")


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "synthetic-bed"))
