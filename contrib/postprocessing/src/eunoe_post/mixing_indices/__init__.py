"""Mixing indices (thesis 7.4.2): Nearest Neighbours Method and Doucet's index."""

from .analysis import MixingResult, analyse_mixing, mixing_step, write_mixing_outputs
from .doucet import correlation_matrix, doucet_eigen, doucet_index, doucet_spectrum, required_eigenvalue_gap
from .flows_through import flows_through
from .mixing_times import LEVELS, mixing_times, time_to_reach
from .nnm import N_NEIGHBOURS, nearest_neighbours, nnm_index, nnm_particle_indices, normalise_nnm, split_in_halves
from .principal_component import doucet_principal_component, nnm_principal_component

__all__ = ["LEVELS", "MixingResult", "N_NEIGHBOURS", "analyse_mixing", "correlation_matrix", "doucet_eigen",
           "doucet_index", "doucet_principal_component", "doucet_spectrum", "flows_through", "mixing_step", "mixing_times",
           "nearest_neighbours", "nnm_index", "nnm_particle_indices", "nnm_principal_component",
           "normalise_nnm", "required_eigenvalue_gap", "split_in_halves", "time_to_reach", "write_mixing_outputs"]
