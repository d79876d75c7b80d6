// The thesis's Appendix B.2 (examples/thesis-appendix-b/b2-cfd-dem-lsfb-alumina.prm: the
// printed file with the viscosity corrected to 8.379e-7 m^2/s), and the same file in
// today's Lethe syntax, are read by the coupling unchanged: every section parses, the
// coupling's keys have the printed values (coupling frequency 100, rong, Saffman lift,
// L^2 = 2.8387584e-5 m^2 = (5.328 mm)^2, given as the 2023 factor or today's length),
// and set-up stops only at the missing DEM checkpoint ('read dem', 'dem file name' =
// dem), an input error naming the file and the key.
#include <eunoe/core/input_error.h>
#include <eunoe/core/parameter_file.h>
#include <eunoe/coupling/cfd_dem_solver.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

using namespace eunoe::coupling;

namespace
{
bool check(const std::string &dir, const std::string &name)
{
  const std::string file = dir + "/examples/thesis-appendix-b/" + name;
  std::printf("%s\n", name.c_str());
  dealii::ParameterHandler prm;
  CFDDEMSolver::declare_parameters(prm);
  eunoe::core::parse_parameter_file(prm, file);
  CouplingParameters c;
  c.parse_parameters(prm, file);
  const bool ok = c.cfd_dem.coupling_frequency == 100 && c.cfd_dem.drag_model == "rong" &&
                  c.cfd_dem.saffman_lift_force && c.cfd_dem.buoyancy_force &&
                  c.cfd_dem.pressure_force && c.cfd_dem.shear_force &&
                  c.cfd_dem.drag_coupling == DragCoupling::semi_implicit &&
                  c.void_fraction.read_dem && c.void_fraction.dem_file_name == "dem" &&
                  std::abs(c.void_fraction.smoothing_factor - 2.8387584e-5) < 1e-15 &&
                  !c.void_fraction.bound_void_fraction;
  std::printf("  coupling keys as printed: %s\n", ok ? "ok" : "FAILED");
  // 'dem file name' is taken relative to the working folder (as in Lethe): an empty one,
  // so that no other test's ./dem.checkpoint is found.
  const auto here = std::filesystem::current_path();
  std::filesystem::create_directories("appendix-b2-empty");
  std::filesystem::current_path("appendix-b2-empty");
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
  std::filesystem::current_path(here);
  const bool stops = message.find(name) != std::string::npos &&
                     message.find("void fraction/dem file name") != std::string::npos &&
                     message.find("dem.checkpoint") != std::string::npos;
  std::printf("  set-up stops at the missing DEM checkpoint: '%s' %s\n", message.c_str(),
              stops ? "ok" : "FAILED");
  return ok && stops;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const char *src = std::getenv("EUNOE_SOURCE_DIR");
  if (!src)
  {
    std::printf("FAIL: EUNOE_SOURCE_DIR is not set (run through ctest)\n");
    return 1;
  }
  const bool printed = check(src, "b2-cfd-dem-lsfb-alumina.prm");
  const bool current = check(src, "b2-cfd-dem-lsfb-alumina-current-syntax.prm");
  return printed && current ? 0 : 1;
}
