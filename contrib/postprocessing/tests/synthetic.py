"""Writers of synthetic output in the formats of eunoe-particles and eunoe-fluid (the
readers under test are written against the same specification)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyvista as pv

VTK_VERTEX = 1


def particle_grid(ids, positions, diameters, velocities=None) -> pv.UnstructuredGrid:
    """An UnstructuredGrid of VTK_VERTEX cells with the point data of eunoe-particles."""
    positions = np.asarray(positions, dtype=np.float64)
    n = len(positions)
    cells = np.column_stack([np.ones(n, dtype=np.int64), np.arange(n, dtype=np.int64)]).ravel()
    grid = pv.UnstructuredGrid(cells, np.full(n, VTK_VERTEX, dtype=np.uint8), positions)
    grid.point_data["id"] = np.asarray(ids, dtype=np.int64)
    grid.point_data["type"] = np.zeros(n, dtype=np.int32)
    grid.point_data["diameter"] = np.asarray(diameters, dtype=np.float64) * np.ones(n)
    vel = np.zeros((n, 3)) if velocities is None else np.asarray(velocities, dtype=np.float64)
    grid.point_data["velocity"] = vel
    grid.point_data["angular_velocity"] = np.zeros((n, 3))
    grid.point_data["force"] = np.zeros((n, 3))
    return grid


def write_pvd(path: Path, entries: list[tuple[float, str]]) -> Path:
    """A ParaView collection listing (time, file relative to the .pvd)."""
    lines = ['<?xml version="1.0"?>',
             '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
             "  <Collection>"]
    lines += [f'    <DataSet timestep="{t:.10g}" group="" part="0" file="{f}"/>' for t, f in entries]
    lines += ["  </Collection>", "</VTKFile>", ""]
    path.write_text("\n".join(lines))
    return path


def write_particle_series(folder: Path, name: str, times, frames, ranks: int = 1) -> Path:
    """<folder>/<name>_particles.pvd with particles/<name>_particles.<index>.vtu, or
    .pvtu with ``ranks`` pieces .<rank>.vtu. ``frames``: (ids, positions, diameters)."""
    folder = Path(folder)
    (folder / "particles").mkdir(parents=True, exist_ok=True)
    entries = []
    for k, (t, (ids, pos, dia)) in enumerate(zip(times, frames)):
        stem = f"{name}_particles.{k:05d}"
        if ranks == 1:
            particle_grid(ids, pos, dia).save(str(folder / "particles" / f"{stem}.vtu"))
            entries.append((t, f"particles/{stem}.vtu"))
            continue
        pieces = np.array_split(np.arange(len(ids)), ranks)
        for r, sel in enumerate(pieces):
            d = np.broadcast_to(np.asarray(dia, dtype=float), (len(ids),))
            particle_grid(np.asarray(ids)[sel], np.asarray(pos)[sel], d[sel]).save(
                str(folder / "particles" / f"{stem}.{r}.vtu"))
        write_pvtu(folder / "particles" / f"{stem}.pvtu", [f"{stem}.{r}.vtu" for r in range(ranks)])
        entries.append((t, f"particles/{stem}.pvtu"))
    return write_pvd(folder / f"{name}_particles.pvd", entries)


def write_pvtu(path: Path, pieces: list[str]) -> None:
    """The parallel header of the particle pieces (deal.II writes the same layout)."""
    arrays = [("id", "Int64", 1), ("type", "Int32", 1), ("diameter", "Float64", 1),
              ("velocity", "Float64", 3), ("angular_velocity", "Float64", 3), ("force", "Float64", 3)]
    lines = ['<?xml version="1.0"?>',
             '<VTKFile type="PUnstructuredGrid" version="0.1" byte_order="LittleEndian">',
             '  <PUnstructuredGrid GhostLevel="0">', "    <PPointData>"]
    lines += [f'      <PDataArray type="{t}" Name="{n}" NumberOfComponents="{c}" format="ascii"/>'
              for n, t, c in arrays]
    lines += ["    </PPointData>", '    <PPoints><PDataArray type="Float64" NumberOfComponents="3"/></PPoints>']
    lines += [f'    <Piece Source="{p}"/>' for p in pieces]
    lines += ["  </PUnstructuredGrid>", "</VTKFile>", ""]
    path.write_text("\n".join(lines))


def column_mesh(length: float, side: float, nx: int, ny: int) -> pv.UnstructuredGrid:
    """A square column along x from 0 to ``length``, centred on the x axis, with graded
    (non-uniform) cells across so that point averages and area averages differ."""
    x = np.linspace(0.0, length, nx + 1)
    s = np.linspace(-1.0, 1.0, ny + 1)
    y = 0.5 * side * np.sign(s) * np.abs(s) ** 1.6
    return pv.RectilinearGrid(x, y, y).cast_to_unstructured_grid()


def write_fluid_series(folder: Path, name: str, mesh: pv.UnstructuredGrid, times, pressures) -> Path:
    """<folder>/<name>.pvd of .vtu frames; ``pressures``: callables p(points)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    entries = []
    for k, (t, p) in enumerate(zip(times, pressures)):
        m = mesh.copy()
        m.point_data["pressure"] = p(np.asarray(m.points))
        m.point_data["velocity"] = np.zeros((m.n_points, 3))
        m.point_data["void_fraction"] = np.ones(m.n_points)
        fname = f"{name}.{k:05d}.vtu"
        m.save(str(folder / fname))
        entries.append((t, fname))
    return write_pvd(folder / f"{name}.pvd", entries)


def write_axial_table(path: Path, times, stations, pressures) -> Path:
    """<name>_axial_pressure.dat: '#' comments, then 'time axial_position pressure'."""
    with open(path, "w") as f:
        f.write("# axial pressure (cross-section average, dynamic)\n# time axial_position pressure\n")
        for t, p in zip(times, pressures):
            for s, v in zip(stations, p):
                f.write(f"{t:.10g} {s:.10g} {v:.12g}\n")
    return path
