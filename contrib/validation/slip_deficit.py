#!/usr/bin/env python3
"""Why a run's bed is denser than its drag balance: the slip the particles see.

    slip_deficit.py <run> [--run-dir DIR] [--start T] [--every K]

The drag balance (MODELS.md "Bed expansion") puts every particle in a uniform bed, at
rest, with the fluid passing it at the superficial velocity U. In the coupled run each
particle i feels the drag of its own state: the void fraction eps_i and the fluid
velocity u_i interpolated at its centre, and its velocity v_i. Over the particles, the
superficial slip they see is

    U_eff = mean_i eps_i (u_i - v_i)_x = mean_i eps_i u_i,x - mean_i eps_i v_i,x.

Continuity makes the volume mean of eps u_x over a section equal U. The particle mean
is smaller when the flow passes where the particles are not (a core jet, or a noisy
void-fraction field whose looser cells draw the flow), and it is smaller still when the
particles that rise sit in the looser regions. The drag balance at U_eff instead of U
then says which voidage such a bed needs.

For each pair of fluid and particle frames at t >= start (default: the averaging
window's start in doc/validation/<run>/summary_row.json) this samples the fluid field at
the particles and writes doc/validation/<run>/slip.csv (one row per frame) and
slip_summary.json (their means):
- drag_share, pressure_share: sum of the particles' drag and pressure force along +x
  over their buoyant weight (the frames' own forces);
- drag_check: the drag law evaluated here at (eps_i, u_i - v_i), summed, over the frames'
  drag (1 when the sampling reproduces what the solver used; every law of LAWS);
- eps_p: the particle mean of eps_i; flux_p = mean eps_i u_i,x; solids_p = mean eps_i
  v_i,x; U_eff = flux_p - solids_p; flux_volume: the volume mean of eps u_x over the
  bed's cells (the continuity check, about U);
- the same per ring (core r < 0.5 R, middle, outer r > 0.8 R);
- block_<scale>: the particles' mean of their block's volume-mean flux eps u_x (BLOCKS;
  the whole bed's is flux_volume, the particles' own is flux_p);
- eps_db_U, eps_db_Ueff: the drag balance at U and at U_eff.
"""

import argparse
import csv
import json
import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(ROOT / "contrib/postprocessing/src"))
import campaign  # noqa: E402
from eunoe_post.io import read_pvd  # noqa: E402
from run_case import RUNS_HOME  # noqa: E402

# Ring edges over R: the core, the middle and the outer ring of doc/validation.md's
# channelling ratio (outer: r > 0.8 R).
RINGS = ((0.0, 0.5), (0.5, 0.8), (0.8, 1.01))
RING_NAMES = ("core", "middle", "outer")
# The scales of the flow's bypass: blocks of (sectors in theta, height in m) inside each
# ring, from about one cell of the 6 x 16 x 132 mesh (16 sectors, 1/132 m) to the whole
# ring over the bed. The particles' mean of their block's volume-mean flux, from the
# largest block to the smallest, says at which scale the flow leaves the particles.
BLOCKS = (("ring", 1, 10.0), ("ring_8_cells", 1, 8 / 132), ("quadrant_4_cells", 4, 4 / 132),
          ("sector_1_cell", 16, 1 / 132))


LAWS = ("rong", "difelice", "beetstra", "gidaspow", "gidaspow_lethe")


def chi(law, eps, re):
    """The exponent of the Di Felice family (MODELS.md "Fluid-particle forces")."""
    bump = np.exp(-(1.5 - np.log10(re)) ** 2 / 2)
    if law == "rong":
        return 2.65 * (eps + 1) - (5.3 - 3.5 * eps) * eps**2 * bump
    if law == "difelice":
        return 3.7 - 0.65 * bump
    raise ValueError(f"drag law '{law}': chi is defined for 'rong' and 'difelice' only")


def beta(law, eps, slip, d, rho_f=campaign.RHO_F, mu=campaign.MU):
    """The per-particle drag coefficient, F_d = beta (u - v), of each law of MODELS.md
    "Fluid-particle forces", written here from the equations (not from the C++), so that
    drag_check tests the solver's forces; Re_p = eps rho_f d |u - v| / mu (Eq. 6.23).
    - Di Felice, Rong: 1/2 C_D0 rho_f pi d^2/4 |u - v| eps^(2 - chi) (Eq. 2.50);
    - Beetstra: 3 pi mu d eps F(eps, Re_p), with sqrt(1 - eps) (MODELS.md's correction);
    - Gidaspow: beta_V V_p / (1 - eps), Ergun below eps = 0.8, Wen-Yu above;
    - gidaspow_lethe: Gidaspow's beta / eps (Lethe's form, which the thesis ran)."""
    eps = np.clip(np.asarray(eps, dtype=float), 1e-12, 1.0)
    slip = np.asarray(slip, dtype=float)
    re = np.maximum(eps * rho_f * d * slip / mu, 1e-12)
    if law in ("rong", "difelice"):
        cd0 = (0.63 + 4.8 / np.sqrt(re)) ** 2
        return 0.5 * cd0 * rho_f * math.pi * d**2 / 4 * slip * eps ** (2 - chi(law, eps, re))
    if law == "beetstra":
        phi = 1 - eps
        f = (10 * phi / eps**2 + eps**2 * (1 + 1.5 * np.sqrt(phi))
             + 0.413 * re / (24 * eps**2) * (1 / eps + 3 * eps * phi + 8.4 * re**-0.343)
             / (1 + 10 ** (3 * phi) * re ** (-(1 + 4 * phi) / 2)))
        return 3 * math.pi * mu * d * eps * f
    if law in ("gidaspow", "gidaspow_lethe"):
        vp = math.pi * d**3 / 6
        cd = np.where(re < 1000, 24 / re * (1 + 0.15 * re**0.687), 0.44)
        ergun = vp * (150 * (1 - eps) * mu / (eps * d**2) + 1.75 * rho_f * slip / d)
        wen_yu = vp * 0.75 * cd * rho_f * slip / d * eps ** (1 - 2.65)
        b = np.where(eps < 0.8, ergun, wen_yu)
        return b / eps if law == "gidaspow_lethe" else b
    raise ValueError(f"drag law '{law}': one of {', '.join(LAWS)}")


def drag_x(law, eps, rel, d, rho_f=campaign.RHO_F, mu=campaign.MU):
    """Axial drag on each particle, beta (u - v)_x, at its void fraction eps and slip
    rel = u - v (one row per particle)."""
    slip = np.linalg.norm(rel, axis=1)
    return beta(law, eps, slip, d, rho_f, mu) * rel[:, 0]


def balance_drag(law, eps, U, d, rho_f=campaign.RHO_F, mu=campaign.MU):
    """The drag balance's drag at superficial velocity U (MODELS.md "Bed expansion"): a
    particle at rest in a uniform bed of void fraction eps, passed at u = U / eps."""
    return float(beta(law, eps, U / eps, d, rho_f, mu) * U / eps)


def drag_balance(law, U, particle):
    """The voidage at which drag carries the share eps of the buoyant weight,
    F_D(eps, U) = eps V_p (rho_p - rho_f) g, by bisection in (0.3, 1); 1 when U is at or
    above the law's terminal velocity."""
    d = particle.diameter
    w = math.pi * d**3 / 6 * (particle.density - campaign.RHO_F) * campaign.G

    def f(e):
        return balance_drag(law, e, U, d) - e * w

    lo, hi = 0.3, 1.0
    if f(hi) >= 0:
        return 1.0
    if f(lo) <= 0:
        return lo
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if f(mid) > 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def block_flux(c, q, vol, points, bottom, n_theta, dz, radius=campaign.RADIUS):
    """The particles' mean of the volume-mean flux q of the block they lie in; blocks are
    a ring of RINGS x n_theta sectors x dz in height, the cells taken by their centres c
    (bottom < x counted from the bed's bottom)."""
    def key(x):
        ring = np.digitize(np.hypot(x[:, 1], x[:, 2]) / radius, [hi for _, hi in RINGS])
        sector = np.floor((np.arctan2(x[:, 2], x[:, 1]) + math.pi) / (2 * math.pi)
                          * n_theta).astype(int) % n_theta
        layer = np.floor((x[:, 0] - bottom) / dz).astype(int)
        return (ring * 1000 + sector) * 100000 + layer
    keys, inv = np.unique(key(c), return_inverse=True)
    mean = np.bincount(inv, weights=q * vol) / np.bincount(inv, weights=vol)
    kp = key(points)
    at = np.minimum(np.searchsorted(keys, kp), keys.size - 1)
    found = keys[at] == kp
    return float(mean[at[found]].mean()) if found.any() else float("nan")


def frame_slip(fluid, particles, law, particle, bottom, height, radius=campaign.RADIUS):
    """The slip statistics of one frame (pyvista meshes: the fluid with point data
    void_fraction and velocity, the particles with velocity, diameter, drag_force and
    pressure_force); the bed is bottom < x < bottom + height."""
    sampled = particles.sample(fluid)
    eps = np.asarray(sampled.point_data["void_fraction"], dtype=float)
    u = np.asarray(sampled.point_data["velocity"], dtype=float)
    v = np.asarray(particles.point_data["velocity"], dtype=float)
    d = np.asarray(particles.point_data["diameter"], dtype=float)
    drag = np.asarray(particles.point_data["drag_force"], dtype=float)[:, 0]
    pressure = np.asarray(particles.point_data["pressure_force"], dtype=float)[:, 0]
    w = (particle.density - campaign.RHO_F) * math.pi * d**3 / 6 * campaign.G
    row = {"drag_share": float(drag.sum() / w.sum()),
           "pressure_share": float(pressure.sum() / w.sum()),
           "eps_p": float(eps.mean())}
    row["drag_check"] = float(drag_x(law, eps, u - v, d).sum() / drag.sum())
    flux, solids = eps * u[:, 0], eps * v[:, 0]
    row["flux_p"] = float(flux.mean())
    row["solids_p"] = float(solids.mean())
    row["U_eff"] = row["flux_p"] - row["solids_p"]
    # The flux at the vertices, then each cell's vertex mean (the product of the cell
    # means of eps and u would differ where eps varies across the cell).
    nodes = fluid.copy(deep=False)
    eps_nodes = np.asarray(fluid.point_data["void_fraction"], dtype=float)
    u_nodes = np.asarray(fluid.point_data["velocity"], dtype=float)
    nodes.point_data["flux"] = eps_nodes * u_nodes[:, 0]
    q = np.asarray(nodes.point_data_to_cell_data().cell_data["flux"])
    vol = fluid.compute_cell_sizes(length=False, area=False, volume=True)["Volume"]
    c = fluid.cell_centers().points
    inside = (c[:, 0] > bottom) & (c[:, 0] < bottom + height)
    row["flux_volume"] = float(np.sum(q[inside] * vol[inside]) / np.sum(vol[inside]))
    in_bed = (particles.points[:, 0] > bottom) & (particles.points[:, 0] < bottom + height)
    for name, n_theta, dz in BLOCKS:
        row[f"block_{name}"] = block_flux(c[inside], q[inside], vol[inside],
                                          np.asarray(particles.points)[in_bed], bottom,
                                          n_theta, dz, radius)
    r_p = np.hypot(particles.points[:, 1], particles.points[:, 2]) / radius
    r_c = np.hypot(c[:, 1], c[:, 2]) / radius
    for name, (lo, hi) in zip(RING_NAMES, RINGS):
        m = (r_p >= lo) & (r_p < hi)
        mc = inside & (r_c >= lo) & (r_c < hi)
        row[f"{name}_share"] = float(m.mean())
        row[f"{name}_eps_p"] = float(eps[m].mean()) if m.any() else float("nan")
        row[f"{name}_flux_p"] = float(flux[m].mean()) if m.any() else float("nan")
        row[f"{name}_solids_p"] = float(solids[m].mean()) if m.any() else float("nan")
        row[f"{name}_flux_volume"] = (float(np.sum(q[mc] * vol[mc]) / np.sum(vol[mc]))
                                      if mc.any() else float("nan"))
    return row


def read_frame(files):
    import pyvista as pv
    meshes = [pv.read(str(f)) for f in files]
    meshes = [m for m in meshes if m.n_points > 0]
    return pv.merge(meshes) if len(meshes) > 1 else meshes[0]


def analyse(run, out, start, every=1, bottom=campaign.DISTRIBUTOR_X, height=None):
    """Rows of every frame pair at t >= start and their summary."""
    fluid = read_pvd(out / f"{run.name}.pvd").subset(start_time=start)
    parts = read_pvd(out / f"{run.name}_particles.pvd")
    rows = []
    for k in range(0, len(fluid), every):
        t = float(fluid.times[k])
        j = parts.nearest(t)
        if abs(parts.times[j] - t) > 1e-6:
            continue
        row = {"time": t}
        row.update(frame_slip(read_frame(fluid.files[k]), read_frame(parts.files[j]),
                              run.drag, run.particle, bottom, height))
        rows.append(row)
    if not rows:
        raise SystemExit(f"{out}: no fluid and particle frames at the same time after "
                         f"{start} s")
    summary = {k: float(np.mean([r[k] for r in rows])) for k in rows[0] if k != "time"}
    summary.update({"frames": len(rows), "from_s": rows[0]["time"],
                    "to_s": rows[-1]["time"], "U": run.U,
                    "U_eff_over_U": summary["U_eff"] / run.U,
                    "U_eff_std": float(np.std([r["U_eff"] for r in rows]))})
    summary["eps_db_U"] = drag_balance(run.drag, run.U, run.particle)
    summary["eps_db_Ueff"] = drag_balance(run.drag, summary["U_eff"], run.particle)
    return rows, summary


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", choices=sorted(campaign.RUNS_BY_NAME))
    p.add_argument("--run-dir", type=Path)
    p.add_argument("--start", type=float, help="first frame time (s); default: the "
                   "averaging window's start in summary_row.json")
    p.add_argument("--every", type=int, default=1, help="use every K-th frame")
    a = p.parse_args(argv)
    run = campaign.RUNS_BY_NAME[a.run]
    out = (a.run_dir or RUNS_HOME / run.name) / f"output-{run.name}"
    dest = ROOT / "doc/validation" / run.name
    summary_row = dest / "summary_row.json"
    extra = json.loads(summary_row.read_text())["extra"] if summary_row.exists() else {}
    start = a.start if a.start is not None else extra.get("average_from_s")
    height = extra.get("bed_height_m")
    if start is None or height is None:
        raise SystemExit(f"{summary_row}: no averaging window (average_from_s, "
                         "bed_height_m); run analyse_run.py first or give --start")
    rows, summary = analyse(run, out, start, a.every, height=height)
    summary["eps_run"] = json.loads(summary_row.read_text())["row"]["eps"]
    write_results(dest, rows, summary)
    return 0


def write_results(dest, rows, summary):
    """dest/slip.csv (a row per frame) and dest/slip_summary.json; prints the summary."""
    dest.mkdir(parents=True, exist_ok=True)
    with open(dest / "slip.csv", "w") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(list(rows[0]))
        for r in rows:
            w.writerow([f"{r[k]:.6g}" for k in r])
    with open(dest / "slip_summary.json", "w") as f:
        json.dump(summary, f, indent=1)
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    sys.exit(main())
