// The thesis's Appendix B.2 (tests/coupling/appendix_b2.prm: the printed file with the
// viscosity corrected to 8.38e-7 m^2/s) is read by the coupling unchanged: every section
// parses, the coupling's keys have the printed values (coupling frequency 100, rong,
// Saffman lift, L^2 = 2.8387584e-5 m^2 = (5.328 mm)^2),
// and set-up stops only at the missing DEM checkpoint ('read dem', 'dem file name' =
// dem), an input error naming the file and the key.
#include <eunoe/core/input_error.h>
#include <eunoe/core/parameter_file.h>
#include <eunoe/coupling/cfd_dem_solver.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace eunoe::coupling;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const char *src = std::getenv("EUNOE_SOURCE_DIR");
  const std::string file =
      std::string(src ? src : "../../..") + "/tests/coupling/appendix_b2.prm";
  dealii::ParameterHandler prm;
  CFDDEMSolver::declare_parameters(prm);
  eunoe::core::parse_parameter_file(prm, file);
  CouplingParameters c;
  c.parse_parameters(prm, file);
  bool ok = c.cfd_dem.coupling_frequency == 100 && c.cfd_dem.drag_model == "rong" &&
            c.cfd_dem.saffman_lift_force && c.cfd_dem.buoyancy_force &&
            c.cfd_dem.pressure_force && c.cfd_dem.shear_force &&
            c.cfd_dem.drag_coupling == DragCoupling::semi_implicit &&
            c.void_fraction.read_dem && c.void_fraction.dem_file_name == "dem" &&
            std::abs(c.void_fraction.smoothing_factor - 2.8387584e-5) < 1e-15 &&
            !c.void_fraction.bound_void_fraction;
  std::printf("coupling keys as printed: %s\n", ok ? "ok" : "FAILED");
  std::string message;
  try
  {
    CFDDEMSolver s(MPI_COMM_WORLD);
    s.parse_parameters(prm, file);
  }
  catch (const eunoe::core::InputError &e)
  {
    message = e.what();
  }
  const bool stops = message.find("appendix_b2.prm") != std::string::npos &&
                     message.find("void fraction/dem file name") != std::string::npos &&
                     message.find("dem.checkpoint") != std::string::npos;
  std::printf("set-up stops at the missing DEM checkpoint: '%s' %s\n", message.c_str(),
              stops ? "ok" : "FAILED");
  return ok && stops ? 0 : 1;
}
