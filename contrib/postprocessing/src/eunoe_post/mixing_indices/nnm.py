"""Nearest Neighbours Method mixing index (Godlieb et al. 2007; thesis Eq. 7.22-7.23).

At the reference time the particles are split in two equal halves along one
cylindrical coordinate (r, theta or z); at time t each particle counts how many of its
N_neighbours nearest neighbours (in space, at time t) belong to the other half."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

N_NEIGHBOURS = 15  # thesis 7.4.2.1


def split_in_halves(coordinate: np.ndarray) -> np.ndarray:
    """Boolean group label: True for the upper half of ``coordinate``. The split is by
    rank, so that the halves have floor(N/2) and ceil(N/2) particles even with ties."""
    order = np.argsort(coordinate, kind="stable")
    groups = np.zeros(len(coordinate), dtype=bool)
    groups[order[len(coordinate) // 2:]] = True
    return groups


def nearest_neighbours(positions: np.ndarray, n_neighbours: int = N_NEIGHBOURS) -> np.ndarray:
    """(N, n_neighbours) indices of each particle's nearest others (KD-tree)."""
    n = len(positions)
    if n <= n_neighbours:
        raise ValueError(f"{n} particles: the NNM needs more than {n_neighbours} (the neighbour count)")
    tree = cKDTree(positions)
    _, idx = tree.query(positions, k=n_neighbours + 1, workers=-1)
    # The particle itself is normally column 0; with coincident particles it may sit
    # elsewhere, so drop it wherever it is (stable sort puts the self column last).
    is_self = idx == np.arange(n)[:, None]
    order = np.argsort(is_self, axis=1, kind="stable")
    return np.take_along_axis(idx, order, axis=1)[:, :n_neighbours]


def nnm_particle_indices(positions: np.ndarray, groups: np.ndarray,
                         n_neighbours: int = N_NEIGHBOURS) -> np.ndarray:
    """M_n = 2 N_n,diff / N_neighbours per particle (Eq. 7.22), in [0, 2]."""
    return particle_indices_from_neighbours(nearest_neighbours(positions, n_neighbours), groups)


def particle_indices_from_neighbours(neighbours: np.ndarray, groups: np.ndarray) -> np.ndarray:
    """M_n from a neighbour table, so that one KD-tree query serves the r, theta and z
    splits of a frame."""
    n_diff = np.count_nonzero(groups[neighbours] != groups[:, None], axis=1)
    return 2.0 * n_diff / neighbours.shape[1]


def nnm_index(positions: np.ndarray, groups: np.ndarray, n_neighbours: int = N_NEIGHBOURS) -> float:
    """System index: the mean of M_n (Eq. 7.22); 0 segregated, about 1 random."""
    return float(np.mean(nnm_particle_indices(positions, groups, n_neighbours)))


def normalise_nnm(index: np.ndarray | float, reference: float) -> np.ndarray | float:
    """(M_t - M_t0) / (1 - M_t0)   (Eq. 7.23): removes the neighbours that straddle
    the split plane at the reference time."""
    return (np.asarray(index) - reference) / (1.0 - reference)
