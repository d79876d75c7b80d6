"""Dimensionless time of the mixing results (thesis Eq. 7.25)."""

from __future__ import annotations

import numpy as np


def flows_through(times: np.ndarray, reference_time: float, inlet_velocity: float,
                  column_height: float) -> np.ndarray:
    """N_flows = (t - t0) U / H_C."""
    return (np.asarray(times, dtype=float) - reference_time) * inlet_velocity / column_height
