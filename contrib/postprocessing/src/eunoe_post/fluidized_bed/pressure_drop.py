"""Fluidized-bed pressure drop (thesis Eq. 6.35): when the bed is fluidized the
pressure difference across it carries the buoyant weight of all particles."""

from __future__ import annotations

import numpy as np


def particle_mass(diameters: np.ndarray, particle_density: float) -> float:
    """M_p = rho_p sum(pi d^3 / 6)."""
    return float(particle_density * np.pi / 6.0 * np.sum(np.asarray(diameters, dtype=float) ** 3))


def analytic_pressure_drop(particle_mass: float, particle_density: float, fluid_density: float,
                           area: float, gravity: float = 9.81) -> float:
    """-Delta p = M_p (rho_p - rho_f) g / (rho_p A_b)   (thesis Eq. 6.35), in Pa."""
    return particle_mass * (particle_density - fluid_density) * gravity / (particle_density * area)
