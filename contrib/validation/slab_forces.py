#!/usr/bin/env python3
"""What carries each slab of a bed: the particles' momentum balance by height, from the
particle frames (issue 20). For slabs of 0.1 of the bed height H (H = 2 <x - bottom>),
as shares of the whole bed's buoyant weight, averaged over the frames from --from on:

- weight: the slab's particles' buoyant weight, sum (rho_p - rho_f) g V_p;
- fluid: the fluid's support of them, drag + pressure + lift + shear forces (axial; the
  buoyancy field is the rho_f g V_p already taken off the weight);
- net: their total axial force, sum m_p a_p (the frames' `force`);
- contacts: net - (fluid - weight), what the contacts and walls add.

Written to doc/validation/<run>/slab_forces.csv (slab_from_H, slab_to_H, weight, fluid,
net, contacts).

    slab_forces.py <run> [--run-dir DIR] [--from T]

Why: in every alumina run the pressure at mid-height lies 3-5 % of the bed's weight
below the weight of the particles above it (doc/validation.md, alumina-U0.0849). The
time mean of sum m_p a_p over a fixed slab is the net outflow of the momentum the
particles carry (their kinetic stress, sum m_p v_x v_x per unit height): where it is
not zero, the particles' own motion carries weight from one height to another, which
Eq. 6.37 (pressure slope = buoyant weight per volume) leaves out.
"""

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402
from campaign import write_atomically  # noqa: E402
from run_case import ROOT, RUNS_HOME  # noqa: E402

sys.path.insert(0, str(ROOT / "contrib/postprocessing/src"))
from eunoe_post.io import read_pvd  # noqa: E402

G = campaign.G
SUPPORT_FIELDS = ("drag_force", "pressure_force", "lift_force", "shear_force")


def slab_shares(x, volume, support, net, rho_p, rho_f, bottom, n_slabs=11):
    """Per slab of 0.1 H from ``bottom`` (n_slabs of them; the 11th holds what lies
    above H), the particles' buoyant weight, fluid support and net axial force, each
    summed over the slab and divided by the bed's buoyant weight, and the contacts'
    share net - (support - weight). ``x``: axial positions; ``volume``: particle
    volumes; ``support`` and ``net``: axial forces (N)."""
    x = np.asarray(x, dtype=float) - bottom
    weight = (rho_p - rho_f) * G * np.asarray(volume, dtype=float)
    total = weight.sum()
    height = 2 * x.mean()
    k = np.clip((x / (0.1 * height)).astype(int), 0, n_slabs - 1)
    sums = [np.bincount(k, w, minlength=n_slabs)[:n_slabs] / total
            for w in (weight, np.asarray(support, float), np.asarray(net, float))]
    w, f, n = sums
    return w, f, n, n - (f - w)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", choices=sorted(campaign.RUNS_BY_NAME))
    p.add_argument("--run-dir", type=Path)
    p.add_argument("--from", dest="start", type=float, default=0.0)
    a = p.parse_args(argv)
    run = campaign.RUNS_BY_NAME[a.run]
    pt = run.particle
    out = (a.run_dir or RUNS_HOME / run.name) / f"output-{run.name}"
    pvd = out / f"{run.name}_particles.pvd"
    if not pvd.exists():
        raise SystemExit(f"{pvd}: no particle frames")
    import pyvista as pv
    col = read_pvd(pvd)
    frames = [(t, files[0]) for t, files in zip(col.times, col.files)
              if t >= a.start - 1e-9]
    if not frames:
        raise SystemExit(f"{pvd}: no frame at or after --from {a.start}")
    acc = []
    for _, f in frames:
        m = pv.read(str(f))
        d = m.point_data
        support = sum(d[name][:, 0] for name in SUPPORT_FIELDS)
        acc.append(slab_shares(m.points[:, 0], np.pi / 6 * d["diameter"]**3, support,
                               d["force"][:, 0], pt.density, campaign.RHO_F,
                               campaign.DISTRIBUTOR_X))
    mean = np.mean(np.array(acc), axis=0)
    dest = ROOT / "doc/validation" / run.name / "slab_forces.csv"

    def write(fh):
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["slab_from_H", "slab_to_H", "weight", "fluid", "net", "contacts"])
        for i in range(mean.shape[1]):
            w.writerow([f"{0.1 * i:.1f}", f"{0.1 * (i + 1):.1f}"]
                       + [f"{v:.5f}" for v in mean[:, i]])
    write_atomically(dest, write)
    print(f"{dest}: {len(frames)} frames from {frames[0][0]:.2f} s")
    for i in range(mean.shape[1]):
        print(f"  {0.1 * i:.1f}-{0.1 * (i + 1):.1f} H: weight {mean[0, i]:.4f} fluid "
              f"{mean[1, i]:.4f} net {mean[2, i]:+.4f} contacts {mean[3, i]:+.4f}")


if __name__ == "__main__":
    main()
