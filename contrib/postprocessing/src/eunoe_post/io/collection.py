"""ParaView collection files (.pvd): the list of (time, data file) of a run."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import FormatError


@dataclass(frozen=True)
class Collection:
    """Output times (ascending) and, per time, the data files (absolute paths)."""

    path: Path
    times: np.ndarray
    files: list[tuple[Path, ...]]

    def __len__(self) -> int:
        return len(self.times)

    def subset(self, every: int = 1, start_time: float | None = None) -> "Collection":
        """Every ``every``-th output, optionally from ``start_time`` on."""
        keep = np.arange(len(self.times))
        if start_time is not None:
            keep = keep[self.times >= start_time]
        keep = keep[::max(1, every)]
        return Collection(self.path, self.times[keep], [self.files[k] for k in keep])

    def nearest(self, time: float) -> int:
        """Index of the output time closest to ``time``."""
        return int(np.argmin(np.abs(self.times - time)))


def read_pvd(path: str | Path) -> Collection:
    """Reads a .pvd collection. DataSets sharing a timestep (several parts) are kept
    together; files are resolved relative to the .pvd's folder."""
    path = Path(path)
    if not path.is_file():
        raise FormatError(f"{path}: no such file (a ParaView .pvd collection is expected)")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as err:
        raise FormatError(f"{path}: not valid XML ({err}); a ParaView .pvd collection is expected") from err
    collection = root.find("Collection")
    if root.tag != "VTKFile" or collection is None:
        raise FormatError(f"{path}: no <VTKFile type=\"Collection\"><Collection> element")
    by_time: dict[float, list[Path]] = {}
    for k, ds in enumerate(collection.findall("DataSet")):
        if "timestep" not in ds.attrib or "file" not in ds.attrib:
            raise FormatError(f"{path}: DataSet {k} lacks the attribute 'timestep' or 'file'")
        try:
            t = float(ds.attrib["timestep"])
        except ValueError as err:
            raise FormatError(f"{path}: DataSet {k}: timestep '{ds.attrib['timestep']}' is not a number") from err
        by_time.setdefault(t, []).append((path.parent / ds.attrib["file"]).resolve())
    if not by_time:
        raise FormatError(f"{path}: the collection lists no DataSet")
    times = np.array(sorted(by_time))
    return Collection(path, times, [tuple(by_time[t]) for t in times])
