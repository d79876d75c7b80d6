#include <eunoe/core/input_error.h>
#include <eunoe/dem/dem_parameters.h>

namespace eunoe::dem
{
void DEMParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  prm.declare_entry("dimension", "3", dealii::Patterns::Integer(2, 3),
                    "space dimension; the DEM is three-dimensional (3)");
  core::SimulationControlParameters::declare_parameters(prm);
  core::RestartParameters::declare_parameters(prm);
  core::TimerParameters::declare_parameters(prm);
  core::MeshParameters::declare_parameters(prm);
  ModelParameters::declare_parameters(prm);
  LagrangianPhysicalProperties::declare_parameters(prm);
  InsertionParameters::declare_parameters(prm);
  FloatingWallParameters::declare_parameters(prm);
}

void DEMParameters::parse_parameters(dealii::ParameterHandler &prm, const std::string &file)
{
  parameter_file = file;
  if (prm.get_integer("dimension") != 3)
    core::throw_input_error(file, "dimension", "the DEM solver is three-dimensional", "3");
  simulation_control.parse_parameters(prm, file);
  restart.parse_parameters(prm, file);
  timer.parse_parameters(prm);
  mesh.parse_parameters(prm, file);
  model.parse_parameters(prm, file);
  physical_properties.parse_parameters(prm, file);
  insertion.parse_parameters(prm, file);
  floating_walls.parse_parameters(prm, file);
}
} // namespace eunoe::dem
