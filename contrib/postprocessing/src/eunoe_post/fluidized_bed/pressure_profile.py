"""Cross-section averaged pressure along the column axis, from a fluid field.

Each station is a plane normal to the axis; its average is the area integral of the
pressure over the plane's cut of the mesh divided by the cut's area (the same quantity
as the axial table of eunoe-fluid), so non-uniform cells weigh by their area."""

from __future__ import annotations

import numpy as np
import pyvista as pv

from ..geometry import axis_index, axis_vector


def default_stations(mesh: pv.DataSet, axis: str = "x", n_stations: int = 50,
                     axial_min: float | None = None, axial_max: float | None = None) -> np.ndarray:
    """``n_stations`` equally spaced planes between the mesh's ends along the axis,
    kept a hair inside so that no plane lies on the boundary faces."""
    a = axis_index(axis)
    lo, hi = mesh.bounds[2 * a], mesh.bounds[2 * a + 1]
    eps = 1e-6 * (hi - lo)
    lo = lo + eps if axial_min is None else max(axial_min, lo + eps)
    hi = hi - eps if axial_max is None else min(axial_max, hi - eps)
    if not hi > lo:
        raise ValueError(f"empty axial range [{lo}, {hi}] for the stations")
    return np.linspace(lo, hi, n_stations)


def axial_pressure_profile(mesh: pv.DataSet, stations: np.ndarray, axis: str = "x",
                           array: str = "pressure") -> np.ndarray:
    """Area-averaged ``array`` on each plane of ``stations``; NaN where a plane misses
    the mesh."""
    normal = axis_vector(axis)
    centre = np.array(mesh.center, dtype=float)
    a = axis_index(axis)
    out = np.full(len(stations), np.nan)
    for k, s in enumerate(stations):
        origin = centre.copy()
        origin[a] = s
        cut = mesh.slice(normal=normal, origin=origin)
        if cut.n_points == 0:
            continue
        integ = cut.integrate_data()
        area = float(integ.cell_data["Area"][0])
        if area > 0:
            out[k] = float(np.asarray(integ.point_data[array]).ravel()[0]) / area
    return out


def pressure_drop_profile(stations: np.ndarray, pressure: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Heights above the lowest station and the drop -Delta p(h) = p(z_0) - p(z_0 + h)."""
    order = np.argsort(stations)
    stations, pressure = np.asarray(stations)[order], np.asarray(pressure)[order]
    ok = np.isfinite(pressure)
    stations, pressure = stations[ok], pressure[ok]
    return stations - stations[0], pressure[0] - pressure
