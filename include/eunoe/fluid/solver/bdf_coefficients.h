#pragma once
// Backward differentiation coefficients: du/dt(t_{n+1}) ~ sum_i alpha_i u_{n+1-i}.

#include <array>

namespace eunoe::fluid
{
/// @p order 1 or 2; @p dt = t_{n+1} - t_n, @p dt_old = t_n - t_{n-1} (variable BDF2).
/// Order 0 (steady) gives zeros.
inline std::array<double, 3> bdf_coefficients(const unsigned int order, const double dt,
                                              const double dt_old)
{
  if (order == 0)
    return {{0., 0., 0.}};
  if (order == 1)
    return {{1. / dt, -1. / dt, 0.}};
  return {{1. / dt + 1. / (dt + dt_old), -(dt + dt_old) / (dt * dt_old),
           dt / (dt_old * (dt + dt_old))}};
}
} // namespace eunoe::fluid
