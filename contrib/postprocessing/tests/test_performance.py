"""A 100,000-particle frame is read and its mixing indices (NNM in r, theta, z with
15 neighbours, Doucet) computed in seconds (issue 5)."""

import time

import numpy as np

from eunoe_post.geometry import cylindrical
from eunoe_post.io import read_pvd, read_particle_file
from eunoe_post.mixing_indices import mixing_step, split_in_halves
from synthetic import write_particle_series

LIMIT_S = 10.0  # per frame, on the 2 shared cores of a developer machine


def test_100k_particles_per_frame(tmp_path):
    n = 100_000
    rng = np.random.default_rng(0)
    r = 0.05 * np.sqrt(rng.uniform(size=n))
    th = rng.uniform(-np.pi, np.pi, n)
    pos = np.column_stack([rng.uniform(0, 0.5, n), r * np.cos(th), r * np.sin(th)])
    pvd = write_particle_series(tmp_path, "big", [0.0, 1.0],
                                [(np.arange(n), pos, np.full(n, 0.003)),
                                 (np.arange(n), pos[rng.permutation(n)], np.full(n, 0.003))])
    coll = read_pvd(pvd)
    ref = read_particle_file(coll.files[0], 0.0)
    cyl = cylindrical(ref.positions, "x")
    groups = {s: split_in_halves(cyl[:, k]) for k, s in enumerate(("r", "theta", "z"))}
    start = time.perf_counter()
    frame = read_particle_file(coll.files[1], 1.0)
    nnm, lam, w, _, count = mixing_step(ref, frame, groups, "x", "cylindrical", [0, 1, 2])
    elapsed = time.perf_counter() - start
    print(f"100k-particle frame: {elapsed:.2f} s")
    assert count == n
    assert all(abs(v - 1.0) < 0.02 for v in nnm.values())  # a full shuffle: raw NNM ~ 1
    assert elapsed < LIMIT_S
