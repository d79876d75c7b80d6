"""eunoe-post: post-processing of Eunoe CFD-DEM output (thesis 6.4-6.5 and 7.4-7.5).

The sub-commands of the ``eunoe-post`` command are the functions :func:`bed` and
:func:`mixing`; the pieces they are made of live in :mod:`eunoe_post.fluidized_bed`,
:mod:`eunoe_post.mixing_indices` and :mod:`eunoe_post.io`."""

from .commands import bed, cross_section_area, mixing
from .fluidized_bed import (analytic_pressure_drop, axial_pressure_profile, bed_height,
                            find_pseudo_steady_state, time_statistics, voidage_from_height,
                            voidage_from_slope)
from .geometry import coordinates, cylindrical
from .io import (FormatError, iter_particle_frames, read_axial_pressure_table, read_fluid_file,
                 read_particle_file, read_pvd)
from .mixing_indices import (doucet_eigen, doucet_index, flows_through, nnm_index, normalise_nnm,
                             split_in_halves, time_to_reach)

__version__ = "0.1.0"

__all__ = ["FormatError", "analytic_pressure_drop", "axial_pressure_profile", "bed", "bed_height",
           "coordinates", "cross_section_area", "cylindrical", "doucet_eigen", "doucet_index",
           "find_pseudo_steady_state", "flows_through", "iter_particle_frames", "mixing", "nnm_index",
           "normalise_nnm", "read_axial_pressure_table", "read_fluid_file", "read_particle_file",
           "read_pvd", "split_in_halves", "time_statistics", "time_to_reach", "voidage_from_height",
           "voidage_from_slope"]
