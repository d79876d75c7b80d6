"""The principal (slowest) mixing component (thesis 7.5.3)."""

from __future__ import annotations

import numpy as np

from .mixing_times import time_to_reach


NO_COMPONENT = "none"


def doucet_principal_component(index: np.ndarray, eigenvectors: np.ndarray, names: list[str],
                               level: float = 0.9) -> tuple[str, dict[str, int]]:
    """Frequency-based rule: over the outputs, count which component of |w_t| is the
    largest; if the index reaches ``level`` (90 %), count only up to that output.
    Outputs where |w_t| is not defined (NaN: no eigenvalue gap, doucet_spectrum) are not
    counted. Returns the most frequent component, or "none" when no output up to there
    has a defined eigenvector, and the counts."""
    index = np.asarray(index, dtype=float)
    w = np.asarray(eigenvectors, dtype=float)
    hit = np.nonzero(index >= level)[0]
    end = int(hit[0]) + 1 if len(hit) else len(index)
    w = w[:end]
    defined = ~np.isnan(w).any(axis=1)
    if not defined.any():
        return NO_COMPONENT, {n: 0 for n in names}
    counts = np.bincount(np.argmax(w[defined], axis=1), minlength=len(names))
    return names[int(np.argmax(counts))], {n: int(c) for n, c in zip(names, counts)}


def nnm_principal_component(n_flows: np.ndarray, indices: dict[str, np.ndarray],
                            level: float = 0.9) -> tuple[str, str, dict[str, float]]:
    """NNM rule: the component that needs the most flows-through to reach ``level``
    (N_flows^90); when some component never reaches it, the one with the smallest
    M_max / N_flows^max (N_flows^max the last output). Returns (component, criterion,
    values)."""
    t90 = {k: time_to_reach(n_flows, v, level) for k, v in indices.items()}
    if all(np.isfinite(list(t90.values()))):
        return max(t90, key=t90.get), f"N_flows^{round(100 * level)}", t90
    n_max = float(np.max(n_flows))
    rate = {k: float(np.nanmax(v)) / n_max for k, v in indices.items()}
    return min(rate, key=rate.get), "M_max/N_flows^max", rate
