#!/usr/bin/env python3
"""Writes a bed "spread over its drag-balance height" for eunoe's `insertion method = file`.

Issue 12 lets a validation run start from the particles spread, at random and without
overlap, over the height H that the drag balance predicts instead of from the packed bed
of Appendix B.1. This script draws such a bed in a vertical cylinder:

    H = N V_p / ((1 - eps) A)

with eps the predicted voidage and A the fluid mesh's section (the n-sided polygon with
its vertices on the circle of radius R, (n/2) R^2 sin(2 pi / n)): the bed of voidage eps
in that column. The centres may reach r_max, the polygon's inscribed radius R cos(pi / n)
less one particle radius, so that no particle starts across the mesh's boundary (the
ring outside r_max, about one diameter wide, fills within a few steps). The centres are a random subset of a
simple cubic lattice of spacing a > d filling that cylinder, each moved by a uniform random
offset of up to (a - d) / 2 along each axis. Two centres then differ by at least a - (a - d)
= d along the axis on which their lattice sites differ: no two particles overlap. Where
the bed is denser than the simple cubic lattice allows (solid fraction above pi/6 in the
inner cylinder), a body-centred cubic lattice, with smaller offsets, takes its place.

The column's axis is x (gravity along -x, as in the thesis's files), through the origin.
Output: CSV with the columns x, y, z (metres), read by `insertion file name`.
"""

import argparse
import math
import sys

import numpy as np


def spread_bed(n, d, eps, radius, bottom, n_sides=16, seed=1):
    """Returns (centres (n x 3), height H). Raises ValueError when they cannot fit."""
    if not 0 < eps < 1:
        raise ValueError(f"eps = {eps}: a voidage in (0, 1)")
    r_max = radius * math.cos(math.pi / n_sides) - 0.5 * d - 1e-6
    if r_max <= 0:
        raise ValueError("the particles are wider than the column")
    v_p = math.pi * d**3 / 6
    area = 0.5 * n_sides * radius**2 * math.sin(2 * math.pi / n_sides)
    height = n * v_p / ((1 - eps) * area)
    # Centres lie in the cylinder r <= r_max, bottom + d/2 <= x <= bottom + H - d/2.
    lo, hi = bottom + 0.5 * d, bottom + height - 0.5 * d
    if hi <= lo:
        raise ValueError(f"a bed of {n} particles is less than one diameter high")
    rng = np.random.default_rng(seed)
    for lattice in ("simple cubic", "body-centred cubic"):
        try:
            chosen = _lattice_bed(n, d, r_max, lo, hi, rng, lattice)
            return chosen, height
        except _NoFit:
            continue
    raise ValueError(f"{n} particles of {d} m do not fit a lattice at eps = {eps} (solid "
                     "fraction above that of the body-centred cubic lattice)")


class _NoFit(Exception):
    pass


def _lattice_bed(n, d, r_max, lo, hi, rng, lattice):
    """n random sites of the lattice (cubic cell a, nearest neighbours nn apart) in the
    cylinder r <= r_max, lo <= x <= hi, each moved by up to `half` along each axis:
    simple cubic, nn = a, half = (a - d) / 2 (two sites differ by >= a along some axis);
    body-centred cubic, nn = a sqrt(3) / 2, half = (nn - d) / (2 sqrt 3) (each centre
    moves by at most (nn - d) / 2)."""
    bcc = lattice != "simple cubic"
    # The largest cell whose lattice has at least n sites in that cylinder.
    a = ((2 if bcc else 1) * math.pi * r_max**2 * (hi - lo) / n) ** (1 / 3)
    while True:
        nn = a * math.sqrt(3) / 2 if bcc else a
        if nn <= d * (1 + 1e-9):
            raise _NoFit()
        half = (nn - d) / (2 * math.sqrt(3)) if bcc else 0.5 * (a - d)
        xs = np.arange(lo, hi + 1e-12, a)
        ys = np.arange(-r_max, r_max + 1e-12, a)
        ys = ys - ys.mean()
        X, Y, Z = np.meshgrid(xs, ys, ys, indexing="ij")
        sites = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
        if bcc:
            sites = np.vstack([sites, sites + 0.5 * a])
        # Keep sites whose whole jitter box stays inside the cylinder.
        keep = np.hypot(sites[:, 1], sites[:, 2]) + math.sqrt(2) * half <= r_max
        keep &= (sites[:, 0] - half >= lo - 1e-12) & (sites[:, 0] + half <= hi + 1e-12)
        sites = sites[keep]
        if len(sites) >= n:
            break
        a *= 0.995
    chosen = sites[rng.choice(len(sites), size=n, replace=False)]
    chosen += rng.uniform(-half, half, size=chosen.shape)
    return chosen


def write_bed_csv(path, centres):
    """The centres as the CSV of `insertion method = file` (columns x, y, z), written to
    a temporary file and renamed, so that no half-written bed is left."""
    import os
    tmp = str(path) + ".tmp"
    np.savetxt(tmp, centres, delimiter=",", header="x,y,z", comments="", fmt="%.9e")
    os.replace(tmp, path)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--number", type=int, required=True, help="number of particles")
    p.add_argument("--diameter", type=float, required=True, help="particle diameter (m)")
    p.add_argument("--voidage", type=float, required=True,
                   help="the bed voidage to spread the particles at (eunoe-bed-expansion)")
    p.add_argument("--radius", type=float, default=0.05, help="column radius (m)")
    p.add_argument("--bottom", type=float, default=-0.45,
                   help="x of the distributor (the floating wall) (m)")
    p.add_argument("--sides", type=int, default=16,
                   help="sides of the fluid mesh's polygonal section (16: "
                        "subdivided_cylinder at initial refinement 2)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("-o", "--output", required=True, help="CSV to write")
    a = p.parse_args(argv)
    try:
        x, h = spread_bed(a.number, a.diameter, a.voidage, a.radius, a.bottom, a.sides,
                          a.seed)
    except ValueError as e:
        print(f"spread_bed.py: {e}", file=sys.stderr)
        return 2
    write_bed_csv(a.output, x)
    print(f"{a.number} particles over H = {h:.4f} m above x = {a.bottom} m "
          f"(eps = {a.voidage}) -> {a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
