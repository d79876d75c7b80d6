"""Bed pressure profile, pressure drop, voidage and pseudo-steady state (thesis 6.4-6.5)."""

from .analysis import (BedResult, ParticleBed, PressureProfiles, analyse_bed, fluid_pressure_profiles,
                       particle_bed, table_pressure_profiles, write_bed_outputs)
from .pressure_drop import analytic_pressure_drop, particle_mass
from .pressure_profile import axial_pressure_profile, default_stations, pressure_drop_profile
from .steady_state import (BatchMeans, SteadyState, TimeStatistics, batch_means, drift,
                           drift_free_start, find_pseudo_steady_state, MeanShift,
                           mean_shift, pseudo_steady_start, time_statistics, Trend, trend,
                           durbin_watson_critical, ResidualCorrelation,
                           residual_correlation)
from .voidage import SlopeFit, bed_bottom, bed_height, voidage_from_height, voidage_from_slope

__all__ = ["BatchMeans", "batch_means", "drift", "drift_free_start", "MeanShift", "mean_shift",
           "pseudo_steady_start", "Trend", "trend", "durbin_watson_critical",
           "ResidualCorrelation", "residual_correlation", "BedResult", "ParticleBed", "PressureProfiles", "SlopeFit", "SteadyState", "TimeStatistics",
           "analyse_bed", "analytic_pressure_drop", "axial_pressure_profile", "bed_bottom", "bed_height",
           "default_stations", "find_pseudo_steady_state", "fluid_pressure_profiles", "particle_bed",
           "particle_mass", "pressure_drop_profile", "table_pressure_profiles", "time_statistics",
           "voidage_from_height", "voidage_from_slope", "write_bed_outputs"]
