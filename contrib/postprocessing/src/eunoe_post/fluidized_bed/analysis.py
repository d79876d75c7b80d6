"""The `bed` analysis: pressure profiles per output time, total pressure drop, voidage
from the profile's slope and from the particles' bed height, pseudo-steady state."""

from __future__ import annotations

import csv
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from ..io import Collection, FormatError, iter_particle_frames, read_axial_pressure_table, read_fluid_file, read_pvd
from ..progress import progress
from .pressure_drop import analytic_pressure_drop, particle_mass
from .pressure_profile import axial_pressure_profile, default_stations, pressure_drop_profile
from .steady_state import SteadyState, TimeStatistics, find_pseudo_steady_state, time_statistics
from .voidage import SlopeFit, bed_bottom, bed_height, voidage_from_height, voidage_from_slope


@dataclass
class PressureProfiles:
    times: np.ndarray     # (T,)
    stations: np.ndarray  # (S,) axial positions, ascending
    pressure: np.ndarray  # (T, S) cross-section averaged dynamic pressure, Pa


@dataclass
class ParticleBed:
    times: np.ndarray
    heights: np.ndarray   # H_b
    voidage: np.ndarray   # Eq. 6.36
    bottom: float
    n_particles: np.ndarray
    mass: float           # M_p of the first frame


@dataclass
class BedResult:
    analytic_drop: float
    particle_mass: float
    profiles: PressureProfiles | None = None
    heights: np.ndarray | None = None       # (S,) above the lowest station
    drop: np.ndarray | None = None          # (T, S)
    total_drop: np.ndarray | None = None    # (T,)
    fits: list[SlopeFit] = field(default_factory=list)
    voidage_slope: np.ndarray | None = None  # (T,)
    particles: ParticleBed | None = None
    steady_state: SteadyState | None = None
    steady_state_of: str = ""
    statistics: dict[str, TimeStatistics] = field(default_factory=dict)


def fluid_pressure_profiles(pvd: str | Path | Collection, axis: str = "x", n_stations: int = 50,
                            axial_min: float | None = None, axial_max: float | None = None,
                            density: float | None = None, every: int = 1,
                            show_progress: bool = True) -> PressureProfiles:
    """Area-averaged pressure on ``n_stations`` planes for every fluid output time;
    ``density`` converts a kinematic pressure p/rho to Pa."""
    coll = pvd if isinstance(pvd, Collection) else read_pvd(pvd)
    coll = coll.subset(every)
    stations = None
    rows = []
    for files in progress(coll.files, label="fluid", enabled=show_progress):
        mesh = read_fluid_file(files)
        if stations is None:
            stations = default_stations(mesh, axis, n_stations, axial_min, axial_max)
        rows.append(axial_pressure_profile(mesh, stations, axis))
    p = np.array(rows)
    if density is not None:
        p = p * density
    return PressureProfiles(coll.times.copy(), stations, p)


def table_pressure_profiles(path: str | Path, density: float | None = None,
                            axial_min: float | None = None, axial_max: float | None = None) -> PressureProfiles:
    """The same from the axial pressure table of eunoe-fluid."""
    table = read_axial_pressure_table(path, density)
    keep = np.ones(len(table.positions), dtype=bool)
    if axial_min is not None:
        keep &= table.positions >= axial_min
    if axial_max is not None:
        keep &= table.positions <= axial_max
    if keep.sum() < 2:
        raise FormatError(f"{path}: fewer than 2 stations in the axial range chosen")
    return PressureProfiles(table.times, table.positions[keep], table.pressure[:, keep])


def particle_bed(pvd: str | Path | Collection, particle_density: float, area: float, axis: str = "x",
                 bottom: float | None = None, method: str = "mean", every: int = 1,
                 show_progress: bool = True) -> ParticleBed:
    """Bed height and voidage (Eq. 6.36) per particle output time. Without ``bottom``,
    the floor is the lowest particle surface of the first frame (the packed bed)."""
    times, heights, voids, counts = [], [], [], []
    mass = None
    for frame in iter_particle_frames(pvd, every=every, show_progress=show_progress):
        if mass is None:
            mass = particle_mass(frame.diameters, particle_density)
            if bottom is None:
                bottom = bed_bottom(frame.positions, frame.diameters, axis)
        m = particle_mass(frame.diameters, particle_density)
        h = bed_height(frame.positions, frame.diameters, axis, bottom, method)
        times.append(frame.time)
        heights.append(h)
        voids.append(voidage_from_height(m, particle_density, area, h))
        counts.append(len(frame))
    return ParticleBed(np.array(times), np.array(heights), np.array(voids), float(bottom),
                       np.array(counts), float(mass))


def analyse_bed(particle_density: float, fluid_density: float, area: float,
                profiles: PressureProfiles | None = None, particles: ParticleBed | None = None,
                mass: float | None = None, gravity: float = 9.81, fraction: float = 0.9,
                window: float = 5.0, band: float | None = None, n_sigma: float = 3.0,
                delay: float = 0.0) -> BedResult:
    """Combines the fluid profiles and the particle bed into the reported quantities.

    The pseudo-steady state is found on the voidage from the slope when fluid output is
    given, else on the voidage from the bed height; statistics run from its time plus
    ``delay`` on."""
    if mass is None:
        if particles is None:
            raise ValueError("the particle mass is needed: give --particle-mass or --particles")
        mass = particles.mass
    drop_analytic = analytic_pressure_drop(mass, particle_density, fluid_density, area, gravity)
    res = BedResult(analytic_drop=drop_analytic, particle_mass=mass, profiles=profiles, particles=particles)
    series: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    if profiles is not None:
        drops, fits = [], []
        heights = None
        for p in profiles.pressure:
            heights, d = pressure_drop_profile(profiles.stations, p)
            drops.append(d)
            fits.append(voidage_from_slope(heights, d, drop_analytic, particle_density, fluid_density,
                                           gravity, fraction))
        res.heights = heights
        res.drop = np.array(drops)
        res.total_drop = res.drop[:, -1]
        res.fits = fits
        res.voidage_slope = np.array([f.voidage for f in fits])
        series["voidage_slope"] = (profiles.times, res.voidage_slope)
        series["pressure_drop"] = (profiles.times, res.total_drop)
    if particles is not None:
        series["voidage_height"] = (particles.times, particles.voidage)
        series["bed_height"] = (particles.times, particles.heights)
    key = "voidage_slope" if "voidage_slope" in series else "voidage_height"
    if key in series:
        t, v = series[key]
        res.steady_state = find_pseudo_steady_state(t, v, window, band, n_sigma)
        res.steady_state_of = key
        if res.steady_state.reached:
            start = res.steady_state.time + delay
            res.statistics = {name: time_statistics(t, v, start) for name, (t, v) in series.items()}
    return res


def write_bed_outputs(res: BedResult, out_dir: str | Path) -> list[Path]:
    """bed_time_series.csv, bed_profiles.csv and bed_summary.json in ``out_dir``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    if res.profiles is not None:
        path = out / "bed_time_series.csv"
        with path.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time", "pressure_drop", "analytic_pressure_drop", "voidage_slope",
                        "fit_slope", "fit_points", "fit_threshold_reached"])
            for t, d, fit in zip(res.profiles.times, res.total_drop, res.fits):
                w.writerow([f"{t:.9g}", f"{d:.9g}", f"{res.analytic_drop:.9g}", f"{fit.voidage:.9g}",
                            f"{fit.slope:.9g}", fit.n_points, int(fit.reached)])
        written.append(path)
        path = out / "bed_profiles.csv"
        with path.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time", "axial_position", "height", "pressure", "pressure_drop"])
            for k, t in enumerate(res.profiles.times):
                for s, h, p, d in zip(res.profiles.stations, res.heights, res.profiles.pressure[k], res.drop[k]):
                    w.writerow([f"{t:.9g}", f"{s:.9g}", f"{h:.9g}", f"{p:.9g}", f"{d:.9g}"])
        written.append(path)
    if res.particles is not None:
        path = out / "bed_particles.csv"
        with path.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time", "n_particles", "bed_height", "voidage_height"])
            for t, n, h, e in zip(res.particles.times, res.particles.n_particles, res.particles.heights,
                                  res.particles.voidage):
                w.writerow([f"{t:.9g}", n, f"{h:.9g}", f"{e:.9g}"])
        written.append(path)
    summary = {
        "particle_mass": res.particle_mass,
        "analytic_pressure_drop": None if np.isnan(res.analytic_drop) else res.analytic_drop,
        "steady_state_of": res.steady_state_of,
        "steady_state": asdict(res.steady_state) if res.steady_state else None,
        "statistics": {k: asdict(v) for k, v in res.statistics.items()},
    }
    path = out / "bed_summary.json"
    path.write_text(json.dumps(summary, indent=2, default=float) + "\n")
    written.append(path)
    return written
