// void fraction / mode = file: an axial profile 'x eps' is interpolated linearly along x
// (constant beyond its ends) onto the solver's void-fraction space; a Q1 field reproduces
// the piecewise-linear profile exactly at its nodes. A profile with eps outside (0, 1] is
// an input error naming the file's line.
#include "parse_case.h"

#include <eunoe/core/input_error.h>
#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>

using namespace eunoe::fluid;

namespace
{
double
profile(const double x) // the file below: 0.4 up to x = 1, 1 from x = 2, linear between
{
  return x <= 1 ? 0.4 : x >= 2 ? 1.0 : 0.4 + 0.6 * (x - 1);
}
std::string case_text(const std::string &file)
{
  return "set dimension = 2\n"
         "subsection mesh\n set grid type = subdivided_hyper_rectangle\n"
         " set grid arguments = 4,1: 0,0: 4,1: true\n set initial refinement = 2\nend\n"
         "subsection void fraction\n set mode = file\n set file name = " +
         file + "\nend\n";
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream("bed_profile.dat") << "# x eps\n0 0.4\n1 0.4\n2 1.0\n";
  std::ofstream("bad_profile.dat") << "0 0.4\n1 1.5\n";
  const auto parameters = test::parse_case(case_text("bed_profile.dat"), "file.prm");
  FluidDynamicsVANS<2> solver(MPI_COMM_WORLD, parameters);
  solver.setup();
  std::map<dealii::types::global_dof_index, dealii::Point<2>> points;
  dealii::DoFTools::map_dofs_to_support_points(solver.mapping(),
                                               solver.void_fraction_dof_handler(), points);
  double err = 0;
  for (const auto &[i, p] : points)
    if (solver.void_fraction().in_local_range(i))
      err = std::max(err, std::abs(solver.void_fraction()[i] - profile(p[0])));
  err = dealii::Utilities::MPI::max(err, MPI_COMM_WORLD);
  bool ok = err < 1e-14;
  std::cout << "axial profile file: max nodal difference " << err << " (need < 1e-14)"
            << std::endl;
  std::string message;
  try
  {
    const auto bad = test::parse_case(case_text("bad_profile.dat"), "bad.prm");
    FluidDynamicsVANS<2> s(MPI_COMM_WORLD, bad);
  }
  catch (const eunoe::core::InputError &e)
  {
    message = e.what();
  }
  const bool bad_ok = message.find("bad_profile.dat' line 2") != std::string::npos &&
                      message.find("void fraction/file name") != std::string::npos;
  std::cout << "bad profile: '" << message << "' " << (bad_ok ? "PASS" : "FAIL")
            << std::endl;
  ok = ok && bad_ok;
  std::cout << (ok ? "PASS" : "FAIL") << std::endl;
  return ok ? 0 : 1;
}
