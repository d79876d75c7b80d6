"""Times (as N_flows) at which a mixing index first reaches a level (thesis 7.5:
70, 80, 90 and 95 %)."""

from __future__ import annotations

import numpy as np

LEVELS = (0.70, 0.80, 0.90, 0.95)


def time_to_reach(x: np.ndarray, index: np.ndarray, level: float) -> float:
    """First x at which ``index`` reaches ``level``, interpolated linearly between the
    two outputs that bracket the crossing; NaN if it never does."""
    x = np.asarray(x, dtype=float)
    index = np.asarray(index, dtype=float)
    hit = np.nonzero(index >= level)[0]
    if len(hit) == 0:
        return float("nan")
    k = int(hit[0])
    if k == 0:
        return float(x[0])
    x0, x1, m0, m1 = x[k - 1], x[k], index[k - 1], index[k]
    return float(x0 + (level - m0) * (x1 - x0) / (m1 - m0))


def mixing_times(x: np.ndarray, index: np.ndarray, levels=LEVELS) -> dict[float, float]:
    return {lv: time_to_reach(x, index, lv) for lv in levels}
