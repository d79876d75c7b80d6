#include <eunoe/core/input_error.h>
#include <eunoe/fluid/parameters/nonlinear_solver_parameters.h>

namespace eunoe::fluid
{
void NonLinearSolverParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("non-linear solver");
  // Lethe's current form: one subsection per physics (Lethe 2023: the keys directly
  // in 'non-linear solver', doc/parameter-aliases.md).
  prm.enter_subsection("fluid dynamics");
  prm.declare_entry("solver", "newton", Patterns::Selection("newton|inexact_newton"),
                    "newton: new Jacobian each iteration; inexact_newton: reuse it while "
                    "the residual falls fast");
  prm.declare_entry("tolerance", "1e-8", Patterns::Double(0),
                    "stop when the l2 norm of the residual is below this");
  prm.declare_entry("max iterations", "10", Patterns::Integer(1), "Newton iterations");
  prm.declare_entry("verbosity", "quiet", Patterns::Selection("quiet|verbose"),
                    "verbose prints each iteration's residual");
  prm.declare_entry("matrix tolerance", "0.1", Patterns::Double(0, 1),
                    "inexact_newton: re-assemble the Jacobian when the residual falls by "
                    "less than this factor");
  prm.leave_subsection();
  prm.leave_subsection();
}

void NonLinearSolverParameters::parse_parameters(dealii::ParameterHandler &prm,
                                                 const std::string &)
{
  prm.enter_subsection("non-linear solver");
  prm.enter_subsection("fluid dynamics");
  inexact = prm.get("solver") == "inexact_newton";
  tolerance = prm.get_double("tolerance");
  max_iterations = prm.get_integer("max iterations");
  verbose = prm.get("verbosity") == "verbose";
  matrix_tolerance = prm.get_double("matrix tolerance");
  prm.leave_subsection();
  prm.leave_subsection();
}
} // namespace eunoe::fluid
