"""Doucet's index (Eq. 7.24) on the Lamb-like vortex of thesis Fig. 7.6-7.7 (velocity
Eq. 7.26): v_r = 0, v_theta = (1 - exp(-r^2)) / r. Particles keep their radius and turn
at omega(r) = (1 - exp(-r^2)) / r^2, so the bed is never mixed in r."""

import numpy as np
import pytest

from eunoe_post.mixing_indices import (analyse_mixing, doucet_eigen, doucet_index, doucet_principal_component,
                                      doucet_spectrum, required_eigenvalue_gap)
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
    # Fig. 7.7b: in (r, theta) the index stays near 0 ...
    assert np.all(np.abs(cyl.doucet) < 0.05)
    # ... and Eq. 7.24's eigenvector exists only where lambda_t is separated from the next
    # eigenvalue. At t0, C C^T of uncorrelated r and theta is the identity up to sampling
    # noise: no eigenvector and no component (which one LAPACK returned first was
    # round-off: it changed with the numpy / LAPACK build).
    gap_needed = required_eigenvalue_gap(n)
    assert cyl.doucet_gap[0] < gap_needed
    assert np.all(np.isnan(cyl.doucet_eigenvectors[0]))
    # From t = 1 on theta decorrelates and r does not: a clear gap, eigenvector [1, 0]: r
    assert np.all(cyl.doucet_gap[1:] > 0.4)
    np.testing.assert_allclose(cyl.doucet_eigenvectors[1:], np.tile([1.0, 0.0], (len(TIMES) - 1, 1)), atol=0.05)
    assert cyl.doucet_principal == ("r", {"r": len(TIMES) - 1, "theta": 0})


def test_no_principal_component_where_nothing_moves(tmp_path):
    """A bed that does not move has lambda_t = lambda_t0 and, with uncorrelated
    components, no separated eigenvalue: the package reports no principal component."""
    _, _, frames = vortex_positions()
    n = len(frames[0])
    pvd = write_particle_series(tmp_path, "still", TIMES[:4],
                                [(np.arange(n), frames[0], np.full(n, 0.01)) for _ in range(4)])
    res = analyse_mixing(pvd, 0.0, 1.0, 1.0, axis="z", doucet_system="cylindrical",
                         doucet_components=["r", "theta"], nnm_splits=(), show_progress=False)
    np.testing.assert_allclose(res.doucet, 0.0, atol=1e-12)
    assert np.all(np.isnan(res.doucet_eigenvectors))
    assert res.doucet_principal == ("none", {"r": 0, "theta": 0})


def test_required_gap_is_three_standard_deviations_of_sampling_noise():
    """Two uncorrelated components over N particles: the relative gap of C C^T at t0 is
    about 4 |c_12|, c_12 ~ N(0, 1/N), so 12 / sqrt(N) is passed by noise 0.27 % of the
    time; over 400 independent beds at most 4 may pass (Poisson mean 1.1)."""
    n = 2000
    assert required_eigenvalue_gap(n) == pytest.approx(12 / np.sqrt(n))
    assert required_eigenvalue_gap(10**6) == 0.1
    rng = np.random.default_rng(21)
    passed = 0
    gaps = []
    for _ in range(400):
        x0 = rng.normal(size=(n, 2))
        _, w, gap = doucet_spectrum(x0, x0)
        gaps.append(gap)
        passed += int(not np.isnan(w).any())
    assert passed <= 4
    # the noise model itself: the median gap is 4 * 0.674 / sqrt(N) within 15 %
    assert np.median(gaps) == pytest.approx(4 * 0.6745 / np.sqrt(n), rel=0.15)


def test_single_component_always_defined():
    rng = np.random.default_rng(5)
    x0 = rng.normal(size=(100, 1))
    lam, w, gap = doucet_spectrum(x0, x0)
    assert lam == pytest.approx(1.0) and gap == 1.0 and w.tolist() == [1.0]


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
    # outputs without a defined eigenvector are not counted
    w[0] = np.nan
    comp, counts = doucet_principal_component(index, w, ["r", "theta", "z"])
    assert comp == "z" and counts == {"r": 1, "theta": 0, "z": 2}
