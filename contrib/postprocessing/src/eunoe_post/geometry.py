"""Column axis and coordinate systems.

The column's centre line passes through the origin along ``axis`` (``x`` as in the
thesis, where gravity is along -x, or ``y``/``z``). Cylindrical coordinates are
(r, theta, z) with ``z`` the position along the column axis whatever its name, and
theta measured in the radial plane by the right-handed cyclic order (for axis x:
theta = atan2(z, y); axis y: atan2(x, z); axis z: atan2(y, x)).
"""

from __future__ import annotations

import numpy as np

AXES = ("x", "y", "z")
CYLINDRICAL = ("r", "theta", "z")
CARTESIAN = ("x", "y", "z")


def axis_index(axis: str) -> int:
    """0, 1 or 2 for 'x', 'y', 'z'; ValueError naming what is allowed otherwise."""
    if axis not in AXES:
        raise ValueError(f"axis '{axis}' is not one of x, y, z")
    return AXES.index(axis)


def radial_indices(axis: str) -> tuple[int, int]:
    """The two Cartesian indices spanning the cross-section, in cyclic order."""
    a = axis_index(axis)
    return (a + 1) % 3, (a + 2) % 3


def axis_vector(axis: str) -> np.ndarray:
    v = np.zeros(3)
    v[axis_index(axis)] = 1.0
    return v


def cylindrical(points: np.ndarray, axis: str = "x") -> np.ndarray:
    """(N, 3) array of (r, theta, z_axial) for Cartesian ``points`` (N, 3)."""
    points = np.asarray(points, dtype=float)
    i, j = radial_indices(axis)
    out = np.empty_like(points)
    out[:, 0] = np.hypot(points[:, i], points[:, j])
    out[:, 1] = np.arctan2(points[:, j], points[:, i])
    out[:, 2] = points[:, axis_index(axis)]
    return out


def coordinates(points: np.ndarray, system: str, axis: str = "x") -> np.ndarray:
    """Positions in ``system`` ('cylindrical' or 'cartesian'), columns named by
    :data:`CYLINDRICAL` or :data:`CARTESIAN`."""
    if system == "cylindrical":
        return cylindrical(points, axis)
    if system == "cartesian":
        return np.asarray(points, dtype=float)
    raise ValueError(f"coordinate system '{system}' is not one of cylindrical, cartesian")


def component_names(system: str) -> tuple[str, str, str]:
    return CYLINDRICAL if system == "cylindrical" else CARTESIAN


def select_components(system: str, components: list[str] | tuple[str, ...] | None) -> list[int]:
    """Column indices of ``components`` (names of ``system``); all three when None."""
    names = component_names(system)
    if not components:
        return [0, 1, 2]
    out = []
    for c in components:
        if c not in names:
            raise ValueError(f"component '{c}' is not one of {', '.join(names)} "
                             f"(coordinate system {system})")
        out.append(names.index(c))
    return out
