#pragma once
// The thesis's column (Appendix B.2 mesh at refinement 1) with a packed bed, eps = 0.4
// over 0.25 m above the floating wall, model A, grad-div, slip walls, the B.2 inlet
// velocity, BDF1 with dt = 1e-3 up to @p time_end: the parameter text shared by the tests
// of the linear solver (fluid_schur_preconditioner, fluid_forcing_term), which add their
// solver subsections.
#include <sstream>
#include <string>

namespace eunoe::fluid::test
{
inline std::string packed_column_case(const std::string &time_end)
{
  std::ostringstream t;
  t << "set dimension = 3\n"
    << "subsection simulation control\n set method = bdf1\n set time step = 0.001\n"
    << " set time end = " << time_end << "\n set output frequency = 0\nend\n"
    << "subsection physical properties\n subsection fluid 0\n"
    << "  set kinematic viscosity = 0.000000838\n  set density = 996.7775\n end\nend\n"
    << "subsection mesh\n set type = dealii\n set grid type = subdivided_cylinder\n"
    << " set grid arguments = 33:0.05:0.55\n set initial refinement = 1\nend\n"
    << "subsection cfd-dem\n set vans model = modelA\n set grad div = true\n"
    << " set void fraction time derivative = false\nend\n"
    << "subsection void fraction\n set mode = function\n subsection function\n"
    << "  set Function expression = if(x > -0.45 && x < -0.2, 0.4, 1)\n end\nend\n"
    << "subsection boundary conditions\n set number = 2\n"
    << " subsection bc 0\n  set id = 0\n  set type = slip\n end\n"
    << " subsection bc 1\n  set id = 1\n  set type = function\n"
    << "  subsection u\n   set Function expression = 0.157033\n  end\n end\nend\n";
  return t.str();
}
} // namespace eunoe::fluid::test
