#include <eunoe/fluid/parameters/fluid_parameters.h>

namespace eunoe::fluid
{
void FluidParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.declare_entry("dimension", "3", Patterns::Integer(2, 3), "2 or 3");
  core::SimulationControlParameters::declare_parameters(prm);
  core::RestartParameters::declare_parameters(prm);
  core::TimerParameters::declare_parameters(prm);
  core::MeshParameters::declare_parameters(prm);
  FEMParameters::declare_parameters(prm);
  PhysicalProperties::declare_parameters(prm);
  InitialConditionsParameters::declare_parameters(prm);
  BoundaryConditionsParameters::declare_parameters(prm);
  SourceTermParameters::declare_parameters(prm);
  VANSParameters::declare_parameters(prm);
  VoidFractionParameters::declare_parameters(prm);
  MomentumExchangeParameters::declare_parameters(prm);
  NonLinearSolverParameters::declare_parameters(prm);
  LinearSolverParameters::declare_parameters(prm);
  FluidOutputParameters::declare_parameters(prm);
  prm.enter_subsection("mesh adaptation");
  prm.declare_entry("type", "none", Patterns::Selection("none"),
                    "mesh adaptation: only none is supported");
  prm.leave_subsection();
}

void FluidParameters::parse_parameters(dealii::ParameterHandler &prm,
                                       const std::string &file_name)
{
  file = file_name;
  dimension = prm.get_integer("dimension");
  simulation_control.parse_parameters(prm, file);
  restart.parse_parameters(prm, file);
  timer.parse_parameters(prm);
  mesh.parse_parameters(prm, file);
  fem.parse_parameters(prm, file);
  physical_properties.parse_parameters(prm, file);
  initial_conditions.parse_parameters(prm);
  boundary_conditions.parse_parameters(prm, file);
  source_term.parse_parameters(prm);
  vans.parse_parameters(prm);
  void_fraction.parse_parameters(prm, file);
  momentum_exchange.parse_parameters(prm);
  non_linear_solver.parse_parameters(prm, file);
  linear_solver.parse_parameters(prm, file);
  output.parse_parameters(prm);
}
} // namespace eunoe::fluid
