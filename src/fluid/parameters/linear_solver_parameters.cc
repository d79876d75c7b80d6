#include <eunoe/core/input_error.h>
#include <eunoe/fluid/parameters/linear_solver_parameters.h>

namespace eunoe::fluid
{
void LinearSolverParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("linear solver");
  // Lethe's current form: one subsection per physics (Lethe 2023: the keys directly
  // in 'linear solver', doc/parameter-aliases.md).
  prm.enter_subsection("fluid dynamics");
  prm.declare_entry("method", "gmres", Patterns::Selection("gmres|direct"),
                    "gmres (Trilinos) or direct (Amesos KLU, small problems)");
  prm.declare_entry("preconditioner", "schur", Patterns::Selection("ilu|amg|schur"),
                    "preconditioner of gmres: ilu or amg of the whole system, or schur "
                    "(block upper-triangular: AMG on a pressure-Poisson approximation "
                    "of the Schur complement, then ILU of the whole system; doc/fluid.md)");
  prm.declare_entry("max iters", "1000", Patterns::Integer(1), "GMRES iterations");
  prm.declare_entry("max krylov vectors", "200", Patterns::Integer(1), "GMRES restart");
  prm.declare_entry("relative residual", "1e-3", Patterns::Double(0),
                    "stop when the residual fell by this factor...");
  prm.declare_entry("minimum residual", "1e-12", Patterns::Double(0),
                    "...or is below this");
  // Eunoe's own key (Lethe has none of this name; doc/fluid.md, "Forcing term").
  prm.declare_entry("forcing term", "constant",
                    Patterns::Selection("eisenstat_walker|constant"),
                    "tolerance of each GMRES inside Newton: constant (relative residual "
                    "each time) or eisenstat_walker (Eisenstat & Walker 1996, choice 2, "
                    "at most relative residual, and not below half the non-linear "
                    "tolerance)");
  prm.declare_entry("ilu preconditioner fill", "0", Patterns::Integer(0),
                    "ILU(k) fill of preconditioner = ilu (Lethe's key; schur has its own)");
  // Eunoe's own key. Inside schur the ILU only has to invert the velocity block, which the
  // mass term dominates: on the coupled benchmark ILU(1) took as many GMRES iterations as
  // ILU(0) at 1.6 times the cost per iteration (doc/fluid.md).
  prm.declare_entry("schur ilu fill", "0", Patterns::Integer(0),
                    "ILU(k) fill of the schur preconditioner's velocity-block ILU");
  prm.declare_entry("ilu preconditioner absolute tolerance", "1e-12", Patterns::Double(0),
                    "added to the diagonal before factorising");
  prm.declare_entry("ilu preconditioner relative tolerance", "1.00", Patterns::Double(0),
                    "diagonal scaling before factorising");
  prm.declare_entry("amg aggregation threshold", "1e-14", Patterns::Double(0),
                    "ML aggregation threshold");
  prm.declare_entry("amg n cycles", "1", Patterns::Integer(1),
                    "AMG cycles per application");
  prm.declare_entry("amg w cycles", "false", Patterns::Bool(), "W instead of V cycles");
  prm.declare_entry("amg smoother sweeps", "2", Patterns::Integer(1),
                    "ILU smoother sweeps");
  prm.declare_entry("amg smoother overlap", "1", Patterns::Integer(0),
                    "overlap of the smoother between ranks");
  // Eunoe's own keys (Lethe has none of this name): the set-up of ILU(k) + AMG costs
  // as much as 15-20 GMRES iterations, and a coupled run assembles a new Jacobian at
  // every coupling step (doc/fluid.md, "Preconditioner reuse").
  prm.declare_entry("reuse preconditioner", "true", Patterns::Bool(),
                    "a new Jacobian keeps the preconditioner of an older one while GMRES "
                    "converges fast with it; false: a new preconditioner per Jacobian");
  prm.declare_entry("preconditioner refresh ratio", "2", Patterns::Double(1),
                    "with reuse preconditioner: the next Jacobian gets a new "
                    "preconditioner once a solve needed more than this times the "
                    "iterations of the first solve after the last set-up (at least 5)");
  prm.declare_entry("verbosity", "quiet", Patterns::Selection("quiet|verbose"),
                    "verbose prints the GMRES iterations of each solve");
  prm.leave_subsection();
  prm.leave_subsection();
}

void LinearSolverParameters::parse_parameters(dealii::ParameterHandler &prm,
                                              const std::string &)
{
  prm.enter_subsection("linear solver");
  prm.enter_subsection("fluid dynamics");
  method = prm.get("method");
  preconditioner = prm.get("preconditioner");
  max_iterations = prm.get_integer("max iters");
  max_krylov_vectors = prm.get_integer("max krylov vectors");
  relative_residual = prm.get_double("relative residual");
  minimum_residual = prm.get_double("minimum residual");
  forcing_term = prm.get("forcing term");
  ilu_fill = prm.get_integer("ilu preconditioner fill");
  schur_ilu_fill = prm.get_integer("schur ilu fill");
  ilu_absolute_tolerance = prm.get_double("ilu preconditioner absolute tolerance");
  ilu_relative_tolerance = prm.get_double("ilu preconditioner relative tolerance");
  amg_aggregation_threshold = prm.get_double("amg aggregation threshold");
  amg_n_cycles = prm.get_integer("amg n cycles");
  amg_w_cycles = prm.get_bool("amg w cycles");
  amg_smoother_sweeps = prm.get_integer("amg smoother sweeps");
  amg_smoother_overlap = prm.get_integer("amg smoother overlap");
  verbose = prm.get("verbosity") == "verbose";
  reuse_preconditioner = prm.get_bool("reuse preconditioner");
  preconditioner_refresh_ratio = prm.get_double("preconditioner refresh ratio");
  prm.leave_subsection();
  prm.leave_subsection();
}
} // namespace eunoe::fluid
