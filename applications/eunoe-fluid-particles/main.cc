// eunoe-fluid-particles: unresolved CFD-DEM of liquid-solid fluidized beds (thesis 6.3;
// doc/coupling.md). The coupling lives in libeunoe_coupling.
#include <eunoe/core/application.h>
#include <eunoe/coupling/cfd_dem_solver.h>

int main(int argc, char **argv)
{
  eunoe::core::Application app;
  app.name = "eunoe-fluid-particles";
  app.description = "unresolved CFD-DEM: VANS fluid coupled with the soft-sphere DEM";
  app.declare_parameters = &eunoe::coupling::CFDDEMSolver::declare_parameters;
  app.run = [](dealii::ParameterHandler &prm, const std::string &file)
  {
    eunoe::coupling::CFDDEMSolver solver(MPI_COMM_WORLD);
    solver.parse_parameters(prm, file);
    solver.run();
  };
  return eunoe::core::run_application(argc, argv, app);
}
