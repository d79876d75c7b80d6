"""Doucet's index (Eq. 7.24) on the Lamb-like vortex of thesis Fig. 7.6-7.7 (velocity
Eq. 7.26): v_r = 0, v_theta = (1 - exp(-r^2)) / r. Particles keep their radius and turn
at omega(r) = (1 - exp(-r^2)) / r^2, so the bed is never mixed in r."""

import numpy as np
import pytest

from eunoe_post.mixing_indices import analyse_mixing, doucet_eigen, doucet_index, doucet_principal_component
from synthetic import write_particle_series

TIMES = np.array([0.0, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0])


def vortex_positions(n=3000, radius=3.0, seed=11):
    rng = np.random.default_rng(seed)
    r = radius * np.sqrt(rng.uniform(1e-6, 1, n))
    th0 = rng.uniform(-np.pi, np.pi, n)
    frames = []
    for t in TIMES:
        # exact trajectory of Eq. 7.26 (dtheta/dt = v_theta / r); checked against RK4 below
        th = th0 + t * (1.0 - np.exp(-r**2)) / r**2
        frames.append(np.column_stack([r * np.cos(th), r * np.sin(th), np.zeros(n)]))
    return r, th0, frames


def test_trajectory_solves_eq_7_26():
    """RK4 on the Cartesian velocity field gives the same positions at t = 10."""
    r, th0, frames = vortex_positions(n=50)
    x = frames[0][:, :2].copy()

    def vel(p):
        rr2 = np.sum(p**2, axis=1)
        vt_over_r = (1.0 - np.exp(-rr2)) / rr2  # v_theta / r
        return np.column_stack([-p[:, 1], p[:, 0]]) * vt_over_r[:, None]

    dt = 0.01
    for _ in range(1000):
        k1 = vel(x)
        k2 = vel(x + 0.5 * dt * k1)
        k3 = vel(x + 0.5 * dt * k2)
        k4 = vel(x + dt * k3)
        x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    np.testing.assert_allclose(x, frames[3][:, :2], atol=1e-8)


def test_vortex_false_mixing_in_cartesian_no_mixing_in_cylindrical(tmp_path):
    _, _, frames = vortex_positions()
    n = len(frames[0])
    pvd = write_particle_series(tmp_path, "vortex", TIMES,
                                [(np.arange(n), f, np.full(n, 0.01)) for f in frames])
    cart = analyse_mixing(pvd, 0.0, 1.0, 1.0, axis="z", doucet_system="cartesian",
                          doucet_components=["x", "y"], nnm_splits=(), show_progress=False)
    cyl = analyse_mixing(pvd, 0.0, 1.0, 1.0, axis="z", doucet_system="cylindrical",
                         doucet_components=["r", "theta"], nnm_splits=(), show_progress=False)
    # Fig. 7.7a: the Cartesian index reports mixing that is not there
    assert cart.doucet[-1] > 0.8
    # Fig. 7.7b: in (r, theta) the index stays near 0, eigenvector [1, 0]: r
    assert np.all(np.abs(cyl.doucet) < 0.05)
    np.testing.assert_allclose(cyl.doucet_eigenvectors[-1], [1.0, 0.0], atol=0.05)
    assert cyl.doucet_principal[0] == "r"
    assert cyl.doucet_principal[1]["r"] == len(TIMES)


def test_identical_positions_give_zero_and_independent_give_one():
    rng = np.random.default_rng(4)
    x0 = rng.normal(size=(50000, 3))
    lam0, _ = doucet_eigen(x0, x0)
    lam_ind, _ = doucet_eigen(rng.normal(size=(50000, 3)), x0)
    assert doucet_index(lam0, lam0) == 0.0
    # independent positions: correlations ~ N^-1/2, lambda ~ 3/N
    assert doucet_index(lam_ind, lam0) == pytest.approx(1.0, abs=1e-3)


def test_zero_variance_component_is_named():
    x = np.column_stack([np.arange(10.0), np.arange(10.0) ** 2, np.zeros(10)])
    with pytest.raises(ValueError, match="component z"):
        doucet_eigen(x, x, ("r", "theta", "z"))


def test_frequency_rule_counts_only_up_to_90_percent():
    index = np.array([0.0, 0.3, 0.6, 0.91, 0.95, 0.99])
    w = np.array([[0, 0, 1], [0, 0, 1], [1, 0, 0], [0, 0, 1], [1, 0, 0], [1, 0, 0]], float)
    comp, counts = doucet_principal_component(index, w, ["r", "theta", "z"])
    assert comp == "z" and counts == {"r": 1, "theta": 0, "z": 3}
