"""The two analyses as functions named like the sub-commands of ``eunoe-post`` (same
keyword names as the options, with underscores), for notebooks and scripts."""

from __future__ import annotations

import math
from pathlib import Path

from .fluidized_bed import (BedResult, analyse_bed, fluid_pressure_profiles, particle_bed,
                            table_pressure_profiles, write_bed_outputs)
from .fluidized_bed.plots import plot_bed
from .mixing_indices import MixingResult, analyse_mixing, write_mixing_outputs
from .mixing_indices.plots import plot_mixing


def cross_section_area(area: float | None = None, column_diameter: float | None = None) -> float:
    """A_b from --area or from --column-diameter (pi D^2 / 4)."""
    if area is not None and column_diameter is not None:
        raise ValueError("give either --area or --column-diameter, not both")
    if area is not None:
        if area <= 0:
            raise ValueError(f"--area {area}: must be > 0 (m^2)")
        return area
    if column_diameter is not None:
        if column_diameter <= 0:
            raise ValueError(f"--column-diameter {column_diameter}: must be > 0 (m)")
        return math.pi * column_diameter**2 / 4.0
    raise ValueError("the cross-section is needed: give --area (m^2) or --column-diameter (m)")


def bed(*, particle_density: float, area: float | None = None, column_diameter: float | None = None,
        fluid: str | Path | None = None, axial_table: str | Path | None = None,
        particles: str | Path | None = None, fluid_density: float | None = None,
        density: float | None = None, particle_mass: float | None = None, gravity: float = 9.81,
        axis: str = "x", stations: int = 50, axial_min: float | None = None,
        axial_max: float | None = None, fraction: float = 0.9, window: float = 5.0,
        band: float | None = None, n_sigma: float = 3.0, delay: float = 0.0,
        bed_bottom: float | None = None, height_method: str = "mean", every: int = 1,
        output_dir: str | Path = "eunoe-post-bed", plots: bool = True,
        show_progress: bool = True) -> BedResult:
    """``eunoe-post bed``: pressure drop, profile, voidage (Eq. 6.35-6.37) and the
    pseudo-steady state; writes CSV, JSON and PNG files to ``output_dir``."""
    if fluid is not None and axial_table is not None:
        raise ValueError("give either --fluid or --axial-table, not both")
    if fluid is None and axial_table is None and particles is None:
        raise ValueError("nothing to analyse: give --fluid, --axial-table and/or --particles")
    if particle_density <= 0:
        raise ValueError(f"--particle-density {particle_density}: must be > 0 (kg/m^3)")
    if fluid_density is None:
        fluid_density = density
    if (fluid is not None or axial_table is not None) and fluid_density is None:
        raise ValueError("the fluid density is needed for Eq. 6.35 and 6.37: give --fluid-density (kg/m^3)")
    if fluid_density is None:
        # particles alone: Eq. 6.36 needs no rho_f, and Eq. 6.35 is then not reported
        fluid_density = float("nan")
    if not 0.0 < fraction <= 1.0:
        raise ValueError(f"--fraction {fraction}: must be in (0, 1]")
    a = cross_section_area(area, column_diameter)
    profiles = None
    if fluid is not None:
        profiles = fluid_pressure_profiles(fluid, axis, stations, axial_min, axial_max, density, every, show_progress)
    elif axial_table is not None:
        profiles = table_pressure_profiles(axial_table, density, axial_min, axial_max)
    pbed = None
    if particles is not None:
        pbed = particle_bed(particles, particle_density, a, axis, bed_bottom, height_method, every, show_progress)
    res = analyse_bed(particle_density, fluid_density, a, profiles, pbed, particle_mass, gravity, fraction,
                      window, band, n_sigma, delay)
    write_bed_outputs(res, output_dir)
    if plots:
        plot_bed(res, output_dir)
    return res


def mixing(*, particles: str | Path, reference_time: float, inlet_velocity: float, column_height: float,
           axis: str = "x", neighbours: int = 15, doucet_coordinates: str = "cylindrical",
           doucet_components: list[str] | None = None, every: int = 1,
           output_dir: str | Path = "eunoe-post-mixing", plots: bool = True,
           show_progress: bool = True) -> MixingResult:
    """``eunoe-post mixing``: NNM (r, theta, z) and Doucet indices against N_flows
    (Eq. 7.22-7.25), times to 70/80/90/95 % and the principal component; writes
    mixing.csv, mixing_summary.json and mixing.png to ``output_dir``."""
    if column_height <= 0:
        raise ValueError(f"--column-height {column_height}: must be > 0 (m)")
    if neighbours < 1:
        raise ValueError(f"--neighbours {neighbours}: must be >= 1")
    res = analyse_mixing(particles, reference_time, inlet_velocity, column_height, axis, neighbours,
                         doucet_coordinates, doucet_components, every=every, show_progress=show_progress)
    write_mixing_outputs(res, output_dir)
    if plots:
        plot_mixing(res, output_dir)
    return res
