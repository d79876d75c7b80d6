"""Fluid frames written by eunoe-fluid: .vtu/.pvtu with point data pressure,
velocity, void_fraction."""

from __future__ import annotations

from pathlib import Path

import pyvista as pv

from .errors import FormatError


def read_fluid_file(paths: Path | str | tuple[Path, ...], array: str = "pressure") -> pv.DataSet:
    """Reads one fluid frame (several parts are merged) and checks ``array`` exists."""
    if isinstance(paths, (str, Path)):
        paths = (Path(paths),)
    meshes = []
    for path in paths:
        path = Path(path)
        if not path.is_file():
            raise FormatError(f"{path}: no such file (listed in the collection)")
        try:
            mesh = pv.read(str(path))
        except Exception as err:
            raise FormatError(f"{path}: cannot be read as VTK XML ({err})") from err
        if array not in mesh.point_data:
            raise FormatError(f"{path}: point data array '{array}' missing (found: "
                              f"{', '.join(mesh.point_data.keys()) or 'none'}); eunoe-fluid "
                              f"writes pressure, velocity, void_fraction")
        meshes.append(mesh)
    if len(meshes) == 1:
        return meshes[0]
    return pv.merge(meshes)
