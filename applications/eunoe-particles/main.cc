// eunoe-particles: soft-sphere DEM (thesis 2.1.1.2, 2.2.1). The solver lives in libeunoe.
#include <eunoe/core/application.h>
#include <eunoe/dem/dem_solver.h>

int main(int argc, char **argv)
{
  eunoe::core::Application app;
  app.name = "eunoe-particles";
  app.description = "soft-sphere DEM: packs and runs particle beds";
  app.declare_parameters = &eunoe::dem::DEMSolver::declare_parameters;
  app.run = [](dealii::ParameterHandler &prm, const std::string &file)
  {
    eunoe::dem::DEMSolver solver(MPI_COMM_WORLD);
    solver.parse_parameters(prm, file);
    solver.run();
  };
  return eunoe::core::run_application(argc, argv, app);
}
