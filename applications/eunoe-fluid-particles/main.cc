// eunoe-fluid-particles: unresolved CFD-DEM of liquid-solid fluidized beds (thesis 6.3;
// doc/coupling.md). The coupling lives in libeunoe_coupling.
#include <eunoe/core/application.h>
#include <eunoe/core/input_error.h>
#include <eunoe/coupling/cfd_dem_solver.h>

#include <memory>

int main(int argc, char **argv)
{
  eunoe::core::Application app;
  app.name = "eunoe-fluid-particles";
  app.description = "unresolved CFD-DEM: VANS fluid coupled with the soft-sphere DEM";
  app.declare_parameters = &eunoe::coupling::CFDDEMSolver::declare_parameters;
  app.run = [](dealii::ParameterHandler &prm, const std::string &file)
  {
    // A failed solve or a run guard is rethrown after the solver is gone: destroyed
    // during the unwinding, the fluid's TimerOutput would print a warning about the
    // uncaught exception instead of a clean end (exit status 1, the message).
    std::unique_ptr<std::runtime_error> failure;
    std::unique_ptr<eunoe::core::InputError> input_error; // found in set-up: exit 2
    {
      eunoe::coupling::CFDDEMSolver solver(MPI_COMM_WORLD);
      solver.parse_parameters(prm, file);
      try
      {
        solver.run();
      }
      catch (const eunoe::core::InputError &e)
      {
        input_error = std::make_unique<eunoe::core::InputError>(e);
      }
      catch (const eunoe::fluid::FluidSolverFailure &e)
      {
        failure = std::make_unique<std::runtime_error>(e.what());
      }
      catch (const eunoe::coupling::CouplingRunFailure &e)
      {
        failure = std::make_unique<std::runtime_error>(e.what());
      }
    }
    if (input_error)
      throw *input_error;
    if (failure)
      throw *failure;
  };
  return eunoe::core::run_application(argc, argv, app);
}
