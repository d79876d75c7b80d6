"""Bed voidage: from the slope of the pressure profile (thesis Eq. 6.37, fitted as in
Appendix C.2) and from the bed height (thesis Eq. 6.36)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import axis_index


@dataclass
class SlopeFit:
    voidage: float        # eps = 1 - (-dp/dz) / ((rho_p - rho_f) g)
    slope: float          # -dp/dz, Pa/m, of the fitted part
    intercept: float      # Pa
    n_points: int         # stations in the fit
    threshold: float      # the drop below which stations were fitted, Pa
    reached: bool         # whether the profile reached fraction * analytic drop


def voidage_from_slope(heights: np.ndarray, drop: np.ndarray, analytic_drop: float,
                       particle_density: float, fluid_density: float, gravity: float = 9.81,
                       fraction: float = 0.9) -> SlopeFit:
    """Least-squares line through the linear part of -Delta p(h) and Eq. 6.37.

    The linear part is the profile from the bottom up to the first station where the
    drop reaches ``fraction`` (0.9) of the analytic drop (Eq. 6.35): above it the
    profile bends towards the flat freeboard (Appendix C.2 method). A profile that
    never reaches it (part of the bed rests on the bottom) is cut at ``fraction`` of
    its own largest drop instead, and ``reached`` is False."""
    heights = np.asarray(heights, dtype=float)
    drop = np.asarray(drop, dtype=float)
    threshold = fraction * analytic_drop
    reached = bool(np.any(drop >= threshold))
    if not reached:
        threshold = fraction * float(np.max(drop))
    above = np.nonzero(drop >= threshold)[0]
    end = int(above[0]) if len(above) else len(drop)
    if end < 2:
        raise ValueError("fewer than 2 stations below the threshold: add stations "
                         "(--stations) or lower the first one (--axial-min)")
    slope, intercept = np.polyfit(heights[:end], drop[:end], 1)
    eps = 1.0 - slope / ((particle_density - fluid_density) * gravity)
    return SlopeFit(float(eps), float(slope), float(intercept), end, float(threshold), reached)


def voidage_from_height(particle_mass: float, particle_density: float, area: float,
                        bed_height: float) -> float:
    """eps = 1 - M_p / (rho_p A_b H_b)   (thesis Eq. 6.36)."""
    return 1.0 - particle_mass / (particle_density * area * bed_height)


def bed_bottom(positions: np.ndarray, diameters: np.ndarray, axis: str = "x") -> float:
    """Lowest particle surface along the axis: the floor of a packed bed at rest."""
    a = axis_index(axis)
    return float(np.min(positions[:, a] - 0.5 * diameters))


def bed_height(positions: np.ndarray, diameters: np.ndarray, axis: str = "x",
               bottom: float = 0.0, method: str = "mean") -> float:
    """Height H_b of the bed above ``bottom``.

    ``mean``: H_b = 2 (<x_axial> - bottom), exact for a bed of uniform concentration
    (liquid fluidized beds are uniform, thesis 6.6.2.2) and insensitive to the few
    particles thrown above the surface. ``top``: highest particle surface. A number
    q in (0, 1) (e.g. '0.99'): the q-quantile of the centres plus a radius."""
    a = axis_index(axis)
    h = positions[:, a] - bottom
    if method == "mean":
        return float(2.0 * np.mean(h))
    if method == "top":
        return float(np.max(h + 0.5 * diameters))
    try:
        q = float(method)
    except ValueError as err:
        raise ValueError(f"bed height method '{method}' is not one of mean, top, or a quantile in (0, 1)") from err
    if not 0.0 < q < 1.0:
        raise ValueError(f"bed height quantile {q} is not in (0, 1)")
    return float(np.quantile(h, q) + 0.5 * np.mean(diameters))
