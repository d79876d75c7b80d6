"""Doucet et al. (2008) mixing index (thesis 7.4.2.2, Eq. 7.24).

C_t[i][j] = corr(x_t,i, x_t0,j) over the particles, B_t = C_t C_t^T, lambda_t its
largest eigenvalue and w_t the eigenvector: the component with the largest |w_t| is
the one that mixes worst. M = 1 - lambda_t / lambda_t0 rises from 0 to 1 with mixing."""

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


def doucet_eigen(x_t: np.ndarray, x_0: np.ndarray, names: tuple[str, ...] | None = None) -> tuple[float, np.ndarray]:
    """lambda_t (largest eigenvalue of C C^T) and |w_t| (its unit eigenvector, made
    non-negative since its sign is arbitrary)."""
    c = correlation_matrix(x_t, x_0, names)
    vals, vecs = np.linalg.eigh(c @ c.T)
    k = int(np.argmax(vals))
    return float(vals[k]), np.abs(vecs[:, k])


def doucet_index(lambda_t: np.ndarray | float, lambda_0: float) -> np.ndarray | float:
    """M = 1 - lambda_t / lambda_t0   (Eq. 7.24)."""
    return 1.0 - np.asarray(lambda_t) / lambda_0
