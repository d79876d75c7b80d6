#include <eunoe/fluid/postprocessing/axial_pressure.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <fstream>
#include <iomanip>
#include <limits>

namespace eunoe::fluid
{
using namespace dealii;

template <int dim>
AxialProfile compute_axial_pressure(const Mapping<dim> &mapping,
                                    const DoFHandler<dim> &dof_handler,
                                    const TrilinosWrappers::MPI::Vector &solution,
                                    const unsigned int pressure_component,
                                    const unsigned int n_stations, const double scale)
{
  const MPI_Comm comm = dof_handler.get_communicator();
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (const auto &cell : dof_handler.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const unsigned int v : cell->vertex_indices())
      {
        lo = std::min(lo, cell->vertex(v)[0]);
        hi = std::max(hi, cell->vertex(v)[0]);
      }
  lo = Utilities::MPI::min(lo, comm);
  hi = Utilities::MPI::max(hi, comm);
  const double dx = (hi - lo) / n_stations;

  const QGauss<dim> quadrature(dof_handler.get_fe().degree + 2);
  FEValues<dim> fv(mapping, dof_handler.get_fe(), quadrature,
                   update_values | update_quadrature_points | update_JxW_values);
  const FEValuesExtractors::Scalar pres(pressure_component);
  std::vector<double> p(quadrature.size());
  std::vector<double> sums(2 * n_stations, 0.);
  for (const auto &cell : dof_handler.active_cell_iterators())
  {
    if (!cell->is_locally_owned())
      continue;
    fv.reinit(cell);
    fv[pres].get_function_values(solution, p);
    for (unsigned int q = 0; q < quadrature.size(); ++q)
    {
      const int k = std::min<int>(n_stations - 1,
                                  std::max(0, int((fv.quadrature_point(q)[0] - lo) / dx)));
      sums[2 * k] += p[q] * fv.JxW(q);
      sums[2 * k + 1] += fv.JxW(q);
    }
  }
  Utilities::MPI::sum(sums, comm, sums);
  AxialProfile out;
  for (unsigned int k = 0; k < n_stations; ++k)
    if (sums[2 * k + 1] > 0)
    {
      out.position.push_back(lo + (k + 0.5) * dx);
      out.pressure.push_back(scale * sums[2 * k] / sums[2 * k + 1]);
    }
  return out;
}

void write_axial_pressure_header(const std::string &file_name, const double density,
                                 MPI_Comm comm)
{
  if (Utilities::MPI::this_mpi_process(comm) != 0)
    return;
  std::ofstream out(file_name);
  out << "# eunoe-fluid: cross-section-averaged pressure along the axis x\n"
      << "# pressure in Pa: dynamic pressure (hydrostatic part excluded), rho_f = "
      << density << " kg/m^3 times the solved kinematic pressure\n"
      << "# axial_position: centre of a slab of equal thickness (m); pressure: its volume "
         "average\n"
      << "# time axial_position pressure\n";
}

void append_axial_pressure(const std::string &file_name, const double time,
                           const AxialProfile &profile, MPI_Comm comm)
{
  if (Utilities::MPI::this_mpi_process(comm) != 0)
    return;
  std::ofstream out(file_name, std::ios::app);
  out << std::setprecision(10);
  for (unsigned int k = 0; k < profile.position.size(); ++k)
    out << time << ' ' << profile.position[k] << ' ' << profile.pressure[k] << '\n';
}

template AxialProfile compute_axial_pressure<2>(const Mapping<2> &, const DoFHandler<2> &,
                                                const TrilinosWrappers::MPI::Vector &,
                                                unsigned int, unsigned int, double);
template AxialProfile compute_axial_pressure<3>(const Mapping<3> &, const DoFHandler<3> &,
                                                const TrilinosWrappers::MPI::Vector &,
                                                unsigned int, unsigned int, double);
} // namespace eunoe::fluid
