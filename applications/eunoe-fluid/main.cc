// eunoe-fluid: stabilised Qk-Qk Navier-Stokes / VANS solver (thesis 2.2.3, 2.2.4.4,
// 6.3.2) with a prescribed void fraction. The solver lives in libeunoe_fluid.
#include <eunoe/core/application.h>
#include <eunoe/core/input_error.h>
#include <eunoe/fluid/parameters/fluid_parameters.h>
#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <memory>

namespace
{
template <int dim>
void run(const eunoe::fluid::FluidParameters &parameters)
{
  // A failed solve is rethrown after the solver is gone: destroyed during the unwinding,
  // its deal.II TimerOutput would print a warning about the uncaught exception instead
  // of a clean end.
  std::unique_ptr<eunoe::fluid::FluidSolverFailure> failure;
  {
    eunoe::fluid::FluidDynamicsVANS<dim> solver(MPI_COMM_WORLD, parameters);
    solver.setup();
    try
    {
      solver.run();
    }
    catch (const eunoe::fluid::FluidSolverFailure &e)
    {
      failure = std::make_unique<eunoe::fluid::FluidSolverFailure>(e);
    }
  }
  if (failure)
    throw *failure;
}
} // namespace

int main(int argc, char **argv)
{
  eunoe::core::Application app;
  app.name = "eunoe-fluid";
  app.description =
      "stabilised Navier-Stokes / VANS solver with a prescribed void fraction";
  app.declare_parameters = &eunoe::fluid::FluidParameters::declare_parameters;
  app.run = [](dealii::ParameterHandler &prm, const std::string &file)
  {
    eunoe::fluid::FluidParameters parameters;
    parameters.parse_parameters(prm, file);
    if (parameters.void_fraction.mode != "function" &&
        parameters.void_fraction.mode != "file")
      eunoe::core::throw_input_error(file, "void fraction/mode",
                                     "'" + parameters.void_fraction.mode +
                                         "' needs particles (the CFD-DEM coupling)",
                                     "function | file");
    if (parameters.dimension == 2)
      run<2>(parameters);
    else
      run<3>(parameters);
  };
  return eunoe::core::run_application(argc, argv, app);
}
