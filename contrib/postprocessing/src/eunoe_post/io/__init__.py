"""Readers of Eunoe's output: ParaView collections (.pvd), particle and fluid frames
(.vtu/.pvtu) and the axial pressure table of eunoe-fluid."""

from .axial_table import AxialPressureTable, read_axial_pressure_table
from .collection import Collection, read_pvd
from .errors import FormatError
from .fluid import read_fluid_file
from .particles import ParticleFrame, iter_particle_frames, read_particle_file

__all__ = ["AxialPressureTable", "Collection", "FormatError", "ParticleFrame",
           "iter_particle_frames", "read_axial_pressure_table", "read_fluid_file",
           "read_particle_file", "read_pvd"]
