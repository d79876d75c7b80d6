"""The `mixing` analysis over a particle collection: NNM along r, theta and z and
Doucet's index from a reference time on, flows-through, mixing times, principal
component."""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..geometry import component_names, coordinates, cylindrical, select_components
from ..io import Collection, ParticleFrame, read_particle_file, read_pvd
from ..progress import progress
from .doucet import doucet_index, doucet_spectrum
from .flows_through import flows_through
from .mixing_times import LEVELS, mixing_times
from .nnm import N_NEIGHBOURS, nearest_neighbours, normalise_nnm, particle_indices_from_neighbours, split_in_halves
from .principal_component import doucet_principal_component, nnm_principal_component

NNM_SPLITS = ("r", "theta", "z")


@dataclass
class MixingResult:
    reference_time: float
    times: np.ndarray
    n_flows: np.ndarray
    n_particles: np.ndarray
    nnm_raw: dict[str, np.ndarray]
    nnm: dict[str, np.ndarray]               # Eq. 7.23
    doucet_lambda: np.ndarray
    doucet: np.ndarray                        # Eq. 7.24
    doucet_eigenvectors: np.ndarray           # (T, d) |w_t|, NaN where not defined
    doucet_names: list[str]
    doucet_gap: np.ndarray                    # (lambda_1 - lambda_2) / lambda_1 per output
    times_to_mix: dict[str, dict[float, float]] = field(default_factory=dict)
    doucet_principal: tuple[str, dict[str, int]] | None = None
    nnm_principal: tuple[str, str, dict[str, float]] | None = None


def _align(reference: ParticleFrame, frame: ParticleFrame) -> tuple[np.ndarray, np.ndarray]:
    """Indices into the reference and into the frame of the particles present in both
    (frames are sorted by id, so this is a vectorised merge)."""
    _, i_ref, i_frame = np.intersect1d(reference.ids, frame.ids, assume_unique=True, return_indices=True)
    return i_ref, i_frame


def mixing_step(reference: ParticleFrame, frame: ParticleFrame, groups: dict[str, np.ndarray],
                axis: str, doucet_system: str, doucet_cols: list[int],
                n_neighbours: int = N_NEIGHBOURS) -> tuple[dict[str, float], float, np.ndarray, float, int]:
    """Raw NNM per split, lambda_t, |w_t| (NaN where not defined) and the relative
    eigenvalue gap of one frame against the reference, and the particles counted."""
    i_ref, i_fr = _align(reference, frame)
    pos = frame.positions[i_fr]
    nnm = {}
    if groups:
        nb = nearest_neighbours(pos, n_neighbours)
        nnm = {k: float(np.mean(particle_indices_from_neighbours(nb, g[i_ref]))) for k, g in groups.items()}
    names = tuple(component_names(doucet_system)[c] for c in doucet_cols)
    x_t = coordinates(pos, doucet_system, axis)[:, doucet_cols]
    x_0 = coordinates(reference.positions[i_ref], doucet_system, axis)[:, doucet_cols]
    lam, w, gap = doucet_spectrum(x_t, x_0, names)
    return nnm, lam, w, gap, len(i_ref)


def analyse_mixing(pvd: str | Path | Collection, reference_time: float, inlet_velocity: float,
                   column_height: float, axis: str = "x", n_neighbours: int = N_NEIGHBOURS,
                   doucet_system: str = "cylindrical", doucet_components: list[str] | None = None,
                   nnm_splits: tuple[str, ...] = NNM_SPLITS, every: int = 1,
                   show_progress: bool = True) -> MixingResult:
    """Mixing indices for every output from the one nearest ``reference_time`` on.

    NNM halves are split along the cylindrical coordinates (r, theta, z about the
    column axis) at the reference time; neighbours are found in space at each time.
    Doucet's index uses ``doucet_system`` coordinates ('cylindrical' as in the thesis,
    or 'cartesian'), restricted to ``doucet_components`` (all three by default)."""
    coll = pvd if isinstance(pvd, Collection) else read_pvd(pvd)
    k0 = coll.nearest(reference_time)
    t0 = float(coll.times[k0])
    coll = coll.subset(every, start_time=t0)
    ref = read_particle_file(coll.files[0], t0)
    cyl = cylindrical(ref.positions, axis)
    groups = {}
    for s in nnm_splits:
        if s not in NNM_SPLITS:
            raise ValueError(f"NNM split '{s}' is not one of {', '.join(NNM_SPLITS)}")
        groups[s] = split_in_halves(cyl[:, NNM_SPLITS.index(s)])
    cols = select_components(doucet_system, doucet_components)
    names = [component_names(doucet_system)[c] for c in cols]
    raw = {s: [] for s in groups}
    lams, ws, gaps, counts = [], [], [], []
    for t, files in progress(list(zip(coll.times, coll.files)), label="mixing", enabled=show_progress):
        frame = ref if t == t0 else read_particle_file(files, t)
        nnm, lam, w, gap, n = mixing_step(ref, frame, groups, axis, doucet_system, cols, n_neighbours)
        for s in groups:
            raw[s].append(nnm[s])
        lams.append(lam)
        ws.append(w)
        gaps.append(gap)
        counts.append(n)
    raw_a = {s: np.array(v) for s, v in raw.items()}
    nnm_n = {s: np.asarray(normalise_nnm(v, v[0])) for s, v in raw_a.items()}
    lams_a = np.array(lams)
    doucet = np.asarray(doucet_index(lams_a, lams_a[0]))
    nf = flows_through(coll.times, t0, inlet_velocity, column_height)
    res = MixingResult(t0, coll.times.copy(), nf, np.array(counts), raw_a, nnm_n, lams_a, doucet,
                       np.array(ws), names, np.array(gaps))
    res.times_to_mix = {f"nnm_{s}": mixing_times(nf, v) for s, v in nnm_n.items()}
    res.times_to_mix["doucet"] = mixing_times(nf, doucet)
    res.doucet_principal = doucet_principal_component(doucet, res.doucet_eigenvectors, names)
    if nnm_n and len(nf) > 1:
        res.nnm_principal = nnm_principal_component(nf, nnm_n)
    return res


def write_mixing_outputs(res: MixingResult, out_dir: str | Path) -> list[Path]:
    """mixing.csv (per output) and mixing_summary.json in ``out_dir``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "mixing.csv"
    splits = list(res.nnm)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", "n_flows", "n_particles"] + [f"nnm_{s}" for s in splits]
                   + [f"nnm_raw_{s}" for s in splits] + ["doucet", "doucet_lambda"]
                   + [f"doucet_w_{n}" for n in res.doucet_names] + ["doucet_gap"])
        for k, t in enumerate(res.times):
            w.writerow([f"{t:.9g}", f"{res.n_flows[k]:.9g}", res.n_particles[k]]
                       + [f"{res.nnm[s][k]:.9g}" for s in splits]
                       + [f"{res.nnm_raw[s][k]:.9g}" for s in splits]
                       + [f"{res.doucet[k]:.9g}", f"{res.doucet_lambda[k]:.9g}"]
                       + [f"{x:.9g}" for x in res.doucet_eigenvectors[k]]
                       + [f"{res.doucet_gap[k]:.9g}"])
    summary = {
        "reference_time": res.reference_time,
        "n_flows_to_mix": {k: {f"{round(100 * lv)}%": (None if np.isnan(v) else v) for lv, v in d.items()}
                           for k, d in res.times_to_mix.items()},
        "levels": list(LEVELS),
        "doucet_principal_component": res.doucet_principal[0] if res.doucet_principal else None,
        "doucet_principal_counts": res.doucet_principal[1] if res.doucet_principal else None,
        "nnm_principal_component": res.nnm_principal[0] if res.nnm_principal else None,
        "nnm_principal_criterion": res.nnm_principal[1] if res.nnm_principal else None,
        "nnm_principal_values": ({k: (None if np.isnan(v) else v) for k, v in res.nnm_principal[2].items()}
                                 if res.nnm_principal else None),
        "max_index": {**{f"nnm_{s}": float(np.max(v)) for s, v in res.nnm.items()},
                      "doucet": float(np.max(res.doucet))},
    }
    spath = out / "mixing_summary.json"
    spath.write_text(json.dumps(summary, indent=2) + "\n")
    return [path, spath]
