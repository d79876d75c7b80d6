#pragma once
// When a new Jacobian gets a new preconditioner (linear solver/reuse preconditioner,
// preconditioner refresh ratio; doc/fluid.md, "Preconditioner reuse"): a new Jacobian
// keeps the preconditioner of an older one while GMRES needs no more than `refresh ratio`
// times the iterations of the first solve after that preconditioner was built (at least
// 5: a few iterations are set by the minimum residual floor, not the preconditioner).
// A solve with a kept preconditioner that does not converge is repeated with a new one
// (FluidDynamicsVANS::solve_linear).

namespace eunoe::fluid
{
class PreconditionerReuse
{
public:
  PreconditionerReuse(bool reuse, double refresh_ratio);

  /// Whether the next solve needs a new preconditioner: none yet, or a new Jacobian
  /// (@p new_matrix) when reuse is off or the last solve asked for a refresh. A new
  /// Jacobian that keeps the old one marks it stale and counts a reuse.
  bool needs_setup(bool have_preconditioner, bool new_matrix);
  /// A preconditioner was built for the present Jacobian.
  void setup_done();
  /// Whether the present preconditioner was built for an older Jacobian.
  bool stale() const { return stale_; }
  /// The GMRES iterations of the solve just done; @p fresh: its preconditioner was
  /// built for it (it becomes the reference).
  void solved(unsigned int iterations, bool fresh);

  unsigned long setups() const { return setups_; }
  unsigned long reuses() const { return reuses_; }

private:
  bool reuse_;
  double refresh_ratio_;
  unsigned int reference_iterations_ = 0;
  bool refresh_ = false, stale_ = false;
  unsigned long setups_ = 0, reuses_ = 0;
};
} // namespace eunoe::fluid
