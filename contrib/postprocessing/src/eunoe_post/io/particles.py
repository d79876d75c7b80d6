"""Particle frames written by eunoe-particles: VTK_VERTEX unstructured grids, one point
per particle, with point data id, type, diameter, velocity, angular_velocity, force."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyvista as pv

from ..progress import progress
from .collection import Collection, read_pvd
from .errors import FormatError

REQUIRED = ("id", "diameter")


@dataclass
class ParticleFrame:
    """One output time, particles sorted by id (so frames align by index when the
    particle set does not change)."""

    time: float
    ids: np.ndarray          # (N,) int64, ascending
    positions: np.ndarray    # (N, 3) float64
    diameters: np.ndarray    # (N,) float64
    velocities: np.ndarray | None = None  # (N, 3) when written

    def __len__(self) -> int:
        return len(self.ids)

    def volumes(self) -> np.ndarray:
        return np.pi / 6.0 * self.diameters**3


def _read_one(path: Path) -> pv.DataSet:
    if not path.is_file():
        raise FormatError(f"{path}: no such file (listed in the collection)")
    try:
        return pv.read(str(path))
    except Exception as err:  # VTK raises various errors on broken files
        raise FormatError(f"{path}: cannot be read as VTK XML ({err})") from err


def read_particle_file(paths: Path | str | tuple[Path, ...], time: float = 0.0) -> ParticleFrame:
    """Reads one frame (.vtu or .pvtu, or several parts) into a ParticleFrame."""
    if isinstance(paths, (str, Path)):
        paths = (Path(paths),)
    ids, pos, dia, vel = [], [], [], []
    for path in paths:
        mesh = _read_one(Path(path))
        for name in REQUIRED:
            if name not in mesh.point_data:
                raise FormatError(
                    f"{path}: point data array '{name}' missing (found: "
                    f"{', '.join(mesh.point_data.keys()) or 'none'}); eunoe-particles writes "
                    f"id, type, diameter, velocity, angular_velocity, force")
        ids.append(np.asarray(mesh.point_data["id"], dtype=np.int64).ravel())
        pos.append(np.asarray(mesh.points, dtype=np.float64).reshape(-1, 3))
        dia.append(np.asarray(mesh.point_data["diameter"], dtype=np.float64).ravel())
        if "velocity" in mesh.point_data:
            vel.append(np.asarray(mesh.point_data["velocity"], dtype=np.float64).reshape(-1, 3))
    ids_a = np.concatenate(ids)
    order = np.argsort(ids_a, kind="stable")
    velocities = np.concatenate(vel)[order] if len(vel) == len(ids) and vel else None
    return ParticleFrame(time=float(time), ids=ids_a[order], positions=np.concatenate(pos)[order],
                         diameters=np.concatenate(dia)[order], velocities=velocities)


def iter_particle_frames(pvd: str | Path | Collection, every: int = 1,
                         start_time: float | None = None, show_progress: bool = True,
                         label: str = "particles") -> Iterator[ParticleFrame]:
    """Yields the frames of a particle collection, with a progress bar."""
    coll = pvd if isinstance(pvd, Collection) else read_pvd(pvd)
    coll = coll.subset(every, start_time)
    for t, files in progress(list(zip(coll.times, coll.files)), label=label, enabled=show_progress):
        yield read_particle_file(files, t)
