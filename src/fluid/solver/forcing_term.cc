#include <eunoe/fluid/solver/forcing_term.h>

#include <algorithm>
#include <cmath>

namespace eunoe::fluid
{
ForcingTerm::ForcingTerm(const Type type, const double relative_residual,
                         const double minimum_residual, const double newton_tolerance)
    : type_(type), eta_max_(relative_residual), minimum_residual_(minimum_residual),
      newton_tolerance_(newton_tolerance)
{
}

void ForcingTerm::start()
{
  first_ = true;
  eta_ = eta_max_;
  previous_residual_ = 0;
}

double ForcingTerm::linear_tolerance(const double residual)
{
  if (type_ == Type::constant)
    eta_ = eta_max_;
  else
  {
    // Eisenstat & Walker (1996), choice 2, gamma = 0.9, alpha = 2, with their safeguard.
    constexpr double gamma = 0.9, alpha = 2.;
    double eta = eta_max_;
    if (!first_ && previous_residual_ > 0)
    {
      eta = gamma * std::pow(residual / previous_residual_, alpha);
      const double previous = gamma * std::pow(eta_, alpha);
      if (previous > 0.1)
        eta = std::max(eta, previous);
      eta = std::min(eta, eta_max_);
    }
    // Kelley (1995), Eq. 6.20: no need to go below half the Newton tolerance.
    if (residual > 0)
      eta = std::max(eta, std::min(0.9, 0.5 * newton_tolerance_ / residual));
    eta_ = eta;
  }
  first_ = false;
  previous_residual_ = residual;
  return std::max(eta_ * residual, minimum_residual_);
}
} // namespace eunoe::fluid
