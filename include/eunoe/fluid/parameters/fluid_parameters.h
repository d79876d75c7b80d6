#pragma once
// Every section eunoe-fluid reads (thesis Appendix B.2 with Lethe's names): simulation
// control, restart and timer (core), mesh (core), FEM, physical properties, initial
// conditions, boundary conditions, source term, mesh adaptation (none only), non-linear
// solver, linear solver, the fluid's keys of cfd-dem, void fraction, momentum exchange,
// post-processing, and the top-level 'dimension'.

#include <eunoe/core/mesh_parameters.h>
#include <eunoe/core/simulation_control.h>
#include <eunoe/fluid/parameters/boundary_conditions.h>
#include <eunoe/fluid/parameters/fem_parameters.h>
#include <eunoe/fluid/parameters/initial_conditions.h>
#include <eunoe/fluid/parameters/linear_solver_parameters.h>
#include <eunoe/fluid/parameters/momentum_exchange_parameters.h>
#include <eunoe/fluid/parameters/nonlinear_solver_parameters.h>
#include <eunoe/fluid/parameters/output_parameters.h>
#include <eunoe/fluid/parameters/physical_properties.h>
#include <eunoe/fluid/parameters/source_term.h>
#include <eunoe/fluid/parameters/vans_parameters.h>
#include <eunoe/fluid/parameters/void_fraction_parameters.h>

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::fluid
{
struct FluidParameters
{
  unsigned int dimension = 3;
  std::string file; ///< the parameter file, for error messages after parsing
  core::SimulationControlParameters simulation_control;
  core::RestartParameters restart;
  core::TimerParameters timer;
  core::MeshParameters mesh;
  FEMParameters fem;
  PhysicalProperties physical_properties;
  InitialConditionsParameters initial_conditions;
  BoundaryConditionsParameters boundary_conditions;
  SourceTermParameters source_term;
  VANSParameters vans;
  VoidFractionParameters void_fraction;
  MomentumExchangeParameters momentum_exchange;
  NonLinearSolverParameters non_linear_solver;
  LinearSolverParameters linear_solver;
  FluidOutputParameters output;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::fluid
