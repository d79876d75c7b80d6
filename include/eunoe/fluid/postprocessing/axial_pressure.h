#pragma once
// The cross-section-averaged pressure along the column axis (x, the axis of deal.II's
// subdivided_cylinder), read by the bed-expansion post-processing (thesis 6.4.2.1:
// the bed porosity from the pressure slope). Format of
// <output path>/<output name>_axial_pressure.dat: comment lines start with '#', then
// rows "time axial_position pressure", one per output time and station; pressure in Pa
// (dynamic pressure, rho_f times the kinematic pressure, hydrostatic part excluded).
// Station k is the centre of the k-th of N slabs of equal thickness between the mesh's
// x-extremes; its pressure is the volume average over the slab, which is the
// cross-section average at the centre for a pressure linear in x across the slab.

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

#include <string>
#include <vector>

namespace eunoe::fluid
{
struct AxialProfile
{
  std::vector<double> position; ///< station centres (m)
  std::vector<double>
      pressure; ///< slab averages (same unit as the input field times scale)
};

/// Slab averages of component @p pressure_component of @p solution (ghosted) times @p
/// scale.
template <int dim>
AxialProfile compute_axial_pressure(const dealii::Mapping<dim> &mapping,
                                    const dealii::DoFHandler<dim> &dof_handler,
                                    const dealii::TrilinosWrappers::MPI::Vector &solution,
                                    unsigned int pressure_component,
                                    unsigned int n_stations, double scale);

/// Writes the header (truncating the file) on rank 0 of @p comm.
void write_axial_pressure_header(const std::string &file_name, double density,
                                 MPI_Comm comm);
/// Appends the rows of one output time on rank 0 of @p comm.
void append_axial_pressure(const std::string &file_name, double time,
                           const AxialProfile &profile, MPI_Comm comm);
} // namespace eunoe::fluid
