"""Nearest Neighbours Method (Eq. 7.22-7.23): segregated halves give 0, a random
shuffle gives about 1."""

import numpy as np
import pytest

from eunoe_post.geometry import cylindrical
from eunoe_post.mixing_indices import analyse_mixing, nnm_index, nnm_particle_indices, split_in_halves
from synthetic import write_particle_series


def cylinder_particles(n, radius=0.05, height=0.3, seed=0):
    """Uniform random particles in a cylinder about the x axis (the thesis's column)."""
    rng = np.random.default_rng(seed)
    r = radius * np.sqrt(rng.uniform(0, 1, n))
    th = rng.uniform(-np.pi, np.pi, n)
    x = rng.uniform(0, height, n)
    return np.column_stack([x, r * np.cos(th), r * np.sin(th)])


def test_split_gives_equal_halves():
    c = np.array([3.0, 1.0, 1.0, 1.0, 2.0, 5.0, 0.0])
    g = split_in_halves(c)
    assert g.sum() == 4 and (~g).sum() == 3
    assert c[g].min() >= c[~g].max()


def test_separated_halves_are_unmixed():
    """Two halves with a gap wider than the neighbour distance: no particle has a
    neighbour of the other group, M = 0 exactly."""
    pos = cylinder_particles(4000)
    groups = split_in_halves(pos[:, 0])
    pos[groups, 0] += 0.2
    assert nnm_index(pos, groups) == 0.0


def test_random_labels_give_one():
    """Labels independent of position: each neighbour is of the other group with
    probability 1/2, so <M_n> = 2 (15/2) / 15 = 1."""
    pos = cylinder_particles(20000, seed=1)
    groups = np.random.default_rng(2).permutation(split_in_halves(pos[:, 0]))
    m = nnm_particle_indices(pos, groups)
    assert m.min() >= 0.0 and m.max() <= 2.0
    assert np.mean(m) == pytest.approx(1.0, abs=0.02)


def frames_for(pos0, shuffles, seed=5):
    """Frames where the same particles (ids) move to the positions given by each
    permutation of pos0."""
    return [(np.arange(len(pos0)), pos0[p], np.full(len(pos0), 0.003)) for p in shuffles]


@pytest.mark.parametrize("ranks", [1, 3])
def test_shuffles_through_the_reader(tmp_path, ranks):
    """At t0 the bed is split in r, theta and z. Shuffling particles within their own
    half keeps every index at 0; a random shuffle of all particles gives ~1 (Eq. 7.23)
    and Doucet ~1 (Eq. 7.24)."""
    n = 6000
    pos0 = cylinder_particles(n, seed=7)
    cyl = cylindrical(pos0, "x")
    rng = np.random.default_rng(8)
    # within-half shuffle for the z split: permute indices inside each half
    gz = split_in_halves(cyl[:, 2])
    within = np.arange(n)
    for sel in (np.nonzero(gz)[0], np.nonzero(~gz)[0]):
        within[sel] = rng.permutation(sel)
    shuffles = [np.arange(n), within, rng.permutation(n)]
    pvd = write_particle_series(tmp_path, "bed", [10.0, 11.0, 12.0], frames_for(pos0, shuffles), ranks=ranks)
    res = analyse_mixing(pvd, reference_time=10.0, inlet_velocity=0.1, column_height=1.0, axis="x",
                         show_progress=False)
    assert res.reference_time == 10.0
    np.testing.assert_allclose(res.n_flows, [0.0, 0.1, 0.2], atol=1e-12)
    for s in ("r", "theta", "z"):
        assert res.nnm[s][0] == 0.0
        assert res.nnm_raw[s][0] > 0.0  # neighbours straddle the split plane at t0
        assert res.nnm[s][2] == pytest.approx(1.0, abs=0.05), s
    # the z halves were shuffled within themselves: same occupied positions per group
    assert res.nnm["z"][1] == pytest.approx(0.0, abs=1e-12)
    assert res.doucet[0] == pytest.approx(0.0, abs=1e-12)
    assert res.doucet[2] == pytest.approx(1.0, abs=0.05)
