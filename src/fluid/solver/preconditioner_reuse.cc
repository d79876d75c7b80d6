#include <eunoe/fluid/solver/preconditioner_reuse.h>

#include <algorithm>

namespace eunoe::fluid
{
PreconditionerReuse::PreconditionerReuse(const bool reuse, const double refresh_ratio)
    : reuse_(reuse), refresh_ratio_(refresh_ratio)
{
}

bool PreconditionerReuse::needs_setup(const bool have_preconditioner, const bool new_matrix)
{
  if (!have_preconditioner || (new_matrix && (!reuse_ || refresh_)))
    return true;
  if (new_matrix)
  {
    stale_ = true;
    ++reuses_;
  }
  return false;
}

void PreconditionerReuse::setup_done()
{
  stale_ = false;
  ++setups_;
}

void PreconditionerReuse::solved(const unsigned int iterations, const bool fresh)
{
  if (fresh)
    reference_iterations_ = iterations;
  refresh_ = iterations > refresh_ratio_ * std::max(5u, reference_iterations_);
}
} // namespace eunoe::fluid
