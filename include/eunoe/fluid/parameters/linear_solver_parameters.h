#pragma once
// subsection linear solver (Lethe names, thesis Appendix B.2): GMRES preconditioned by the
// block Schur preconditioner (default; block_schur_preconditioner.h), by ILU or by AMG of
// the whole Jacobian (Trilinos), or a direct solve (Amesos KLU) for small problems.

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::fluid
{
struct LinearSolverParameters
{
  std::string method = "gmres";         ///< gmres | direct
  std::string preconditioner = "schur"; ///< schur | ilu | amg
  unsigned int max_iterations = 1000;
  unsigned int max_krylov_vectors = 200;
  double relative_residual = 1e-3;
  double minimum_residual = 1e-12;
  /// The tolerance of each GMRES solve inside Newton (solver/forcing_term.h):
  /// constant (relative residual at every Newton iteration) | eisenstat_walker.
  std::string forcing_term = "constant";
  unsigned int ilu_fill = 0;
  /// ILU(k) fill of the schur preconditioner's velocity-block factorisation (its own key:
  /// `ilu_fill` is Lethe's, for the ILU of the whole Jacobian).
  unsigned int schur_ilu_fill = 0;
  double ilu_absolute_tolerance = 1e-12;
  double ilu_relative_tolerance = 1.0;
  double amg_aggregation_threshold = 1e-14;
  unsigned int amg_n_cycles = 1;
  bool amg_w_cycles = false;
  unsigned int amg_smoother_sweeps = 2;
  unsigned int amg_smoother_overlap = 1;
  bool verbose = false;
  /// A new Jacobian keeps the preconditioner of an older one until GMRES needs more than
  /// preconditioner_refresh_ratio times the iterations of the first solve after its set-up.
  bool reuse_preconditioner = true;
  double preconditioner_refresh_ratio = 2.0;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::fluid
