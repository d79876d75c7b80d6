#pragma once
// The forcing term of the inexact Newton method: how far each GMRES solve inside Newton
// goes (linear solver/forcing term; doc/fluid.md, "Forcing term"). Newton's own criterion
// (non-linear solver/tolerance on the l2 norm of the residual) does not depend on it;
// only the work per Newton iteration does.
//
// - constant: |F + J s| <= max(relative residual |F|, minimum residual) at every
//   iteration.
// - eisenstat_walker: eta_k of Eisenstat & Walker (1996, SIAM J. Sci. Comput. 17(1),
//   16-32), their choice 2 with gamma = 0.9, alpha = 2:
//     eta_0 = eta_max,  eta_k = gamma (|F_k| / |F_{k-1}|)^alpha,
//   kept at least gamma eta_{k-1}^alpha when that exceeds 0.1 (their safeguard against
//   a sudden decrease), and at most eta_max = relative residual: the user's relative
//   residual stays the loosest a solve is allowed to be away from convergence. The
//   linear tolerance is then not taken below 0.5 tolerance / |F_k| (Kelley 1995,
//   "Iterative Methods for Linear and Nonlinear Equations", SIAM, Eq. 6.20): a linear
//   residual of half the Newton tolerance leaves the other half to the non-linear
//   remainder, so the solve that can end the Newton iteration does not go further than
//   the Newton criterion can see. That floor may exceed eta_max (it is capped at 0.9);
//   where the non-linear remainder is larger than half the tolerance, Newton takes one
//   more iteration, and its criterion is unchanged.

namespace eunoe::fluid
{
class ForcingTerm
{
public:
  enum class Type
  {
    constant,
    eisenstat_walker
  };

  /// @p relative_residual and @p minimum_residual: linear solver; @p newton_tolerance:
  /// non-linear solver/tolerance (absolute, on |F|).
  ForcingTerm(Type type, double relative_residual, double minimum_residual,
              double newton_tolerance);

  /// Starts the Newton iteration of a new step.
  void start();
  /// The absolute GMRES tolerance for the update of the Newton iterate whose residual
  /// (the right-hand side of the linear system) has the l2 norm @p residual. Call once
  /// per Newton iteration, in order.
  double linear_tolerance(double residual);
  /// The relative tolerance eta of the last linear_tolerance() (before the minimum
  /// residual floor), for the log.
  double last_eta() const { return eta_; }

private:
  Type type_;
  double eta_max_, minimum_residual_, newton_tolerance_;
  double eta_ = 0, previous_residual_ = 0;
  bool first_ = true;
};
} // namespace eunoe::fluid
