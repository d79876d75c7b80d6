"""The axial pressure table of eunoe-fluid, <output name>_axial_pressure.dat: comment
lines start with '#', then columns "time axial_position pressure", one row per (output
time, axial station); pressure is the cross-section average of the dynamic pressure."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import FormatError


@dataclass
class AxialPressureTable:
    times: np.ndarray      # (T,)
    positions: np.ndarray  # (S,) ascending
    pressure: np.ndarray   # (T, S), Pa


def read_axial_pressure_table(path: str | Path, density: float | None = None) -> AxialPressureTable:
    """Reads the table; ``density`` converts a kinematic pressure p/rho to Pa.

    Every output time must list the same stations (the solver samples fixed planes)."""
    path = Path(path)
    if not path.is_file():
        raise FormatError(f"{path}: no such file (an axial pressure table is expected)")
    rows = []
    with path.open() as f:
        for lineno, line in enumerate(f, start=1):
            text = line.split("#", 1)[0].strip()
            if not text:
                continue
            fields = text.split()
            if len(fields) != 3:
                raise FormatError(f"{path}:{lineno}: {len(fields)} columns; expected 3: "
                                  f"time axial_position pressure")
            try:
                rows.append([float(v) for v in fields])
            except ValueError as err:
                raise FormatError(f"{path}:{lineno}: not a number ({err}); expected 3 numbers: "
                                  f"time axial_position pressure") from err
    if not rows:
        raise FormatError(f"{path}: no data rows (expected: time axial_position pressure)")
    data = np.array(rows)
    order = np.lexsort((data[:, 1], data[:, 0]))
    data = data[order]
    times, counts = np.unique(data[:, 0], return_counts=True)
    if np.any(counts != counts[0]):
        raise FormatError(f"{path}: output times list different numbers of stations "
                          f"({counts.min()} to {counts.max()}); each time must list the same ones")
    positions = data[:, 1].reshape(len(times), counts[0])
    if not np.allclose(positions, positions[0], rtol=0, atol=1e-12 + 1e-9 * np.abs(positions[0]).max()):
        raise FormatError(f"{path}: the axial stations differ between output times")
    pressure = data[:, 2].reshape(len(times), counts[0])
    if density is not None:
        pressure = pressure * density
    return AxialPressureTable(times=times, positions=positions[0].copy(), pressure=pressure)
