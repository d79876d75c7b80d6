"""Doucet et al. (2008) mixing index (thesis 7.4.2.2, Eq. 7.24).

C_t[i][j] = corr(x_t,i, x_t0,j) over the particles, B_t = C_t C_t^T, lambda_t its
largest eigenvalue and w_t the eigenvector: the component with the largest |w_t| is
the one that mixes worst. M = 1 - lambda_t / lambda_t0 rises from 0 to 1 with mixing.
The eigenvector exists only where lambda_t is separated from the next eigenvalue
(required_eigenvalue_gap); elsewhere the package reports none."""

from __future__ import annotations

import numpy as np


def correlation_matrix(x_t: np.ndarray, x_0: np.ndarray, names: tuple[str, ...] | None = None) -> np.ndarray:
    """d x d Pearson correlations between the columns of x_t and of x_0 (same particles,
    same order). A column without variance has no correlation: ValueError names it."""
    x_t = np.asarray(x_t, dtype=float)
    x_0 = np.asarray(x_0, dtype=float)
    zt = x_t - x_t.mean(axis=0)
    z0 = x_0 - x_0.mean(axis=0)
    st = np.sqrt(np.mean(zt**2, axis=0))
    s0 = np.sqrt(np.mean(z0**2, axis=0))
    for label, s in (("current", st), ("reference", s0)):
        bad = np.nonzero(s <= 1e-14 * (1.0 + np.abs(x_t).max()))[0]
        if len(bad):
            which = ", ".join(names[k] if names else str(k) for k in bad)
            raise ValueError(f"Doucet index: component {which} has no variance in the {label} "
                             f"positions; leave it out of the components")
    return (zt / st).T @ (z0 / s0) / len(x_t)


def required_eigenvalue_gap(n_particles: int) -> float:
    """The relative gap (lambda_1 - lambda_2) / lambda_1 that Eq. 7.24's eigenvector needs
    before it names a component: max(0.1, 12 / sqrt(N)).

    The eigenvector of the largest eigenvalue is defined only where that eigenvalue is
    separated from the next. At t0, and whenever components mix alike, B_t has (nearly)
    equal eigenvalues and which eigenvector comes first is up to LAPACK's round-off. The
    correlations of uncorrelated components are N(0, 1/N) over N particles, and they split
    two equal eigenvalues of B_t by a relative 4 |c_ij|: 12 / sqrt(N) is three standard
    deviations of that noise, and 0.1 the floor for large beds."""
    return max(0.1, 12.0 / np.sqrt(max(int(n_particles), 1)))


def doucet_spectrum(x_t: np.ndarray, x_0: np.ndarray, names: tuple[str, ...] | None = None
                    ) -> tuple[float, np.ndarray, float]:
    """lambda_t (largest eigenvalue of C C^T), |w_t| and the relative gap
    (lambda_1 - lambda_2) / lambda_1 (1 for a single component).

    |w_t| is the unit eigenvector made non-negative (its sign is arbitrary), or NaN in
    every component where the gap is below required_eigenvalue_gap(N): there the
    eigenvector, and so the worst-mixed component, is not defined."""
    c = correlation_matrix(x_t, x_0, names)
    vals, vecs = np.linalg.eigh(c @ c.T)  # ascending
    lam = float(vals[-1])
    if len(vals) == 1:
        return lam, np.ones(1), 1.0
    gap = float((vals[-1] - vals[-2]) / vals[-1]) if lam > 0 else 0.0
    if gap < required_eigenvalue_gap(len(x_t)):
        return lam, np.full(len(vals), np.nan), gap
    return lam, np.abs(vecs[:, -1]), gap


def doucet_eigen(x_t: np.ndarray, x_0: np.ndarray, names: tuple[str, ...] | None = None) -> tuple[float, np.ndarray]:
    """lambda_t and |w_t| of doucet_spectrum (|w_t| NaN where it is not defined)."""
    lam, w, _ = doucet_spectrum(x_t, x_0, names)
    return lam, w


def doucet_index(lambda_t: np.ndarray | float, lambda_0: float) -> np.ndarray | float:
    """M = 1 - lambda_t / lambda_t0   (Eq. 7.24)."""
    return 1.0 - np.asarray(lambda_t) / lambda_0
