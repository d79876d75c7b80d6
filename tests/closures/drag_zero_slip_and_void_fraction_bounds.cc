// Drag at zero slip and outside 0 < eps <= 1 (issue 10, items 11 and 12; MODELS.md,
// "Coupling": Re_p floored, the laws use min(eps, 1)).
//  - Zero slip: the laws built on Dalla Valle (dallavalle, rong, difelice) and
//    Gidaspow's Wen-Yu branch are beta = 1/2 C_D rho_f (pi d^2/4) |u - v| G(eps) with
//    C_D ~ 1/Re_p, so beta has a finite Stokes-like limit as |u - v| -> 0+:
//      Dalla Valle family: 1/2 * 4.8^2 * pi mu d / (4 eps) * eps^(2 - chi(eps, 0)),
//      Gidaspow (eps >= 0.8): 3 pi mu d eps^-2.65.
//    beta(eps, 0) must equal that limit up to the floor Re_p >= 1e-3: C_D0 Re_p =
//    (4.8 + 0.63 sqrt(Re_p))^2 is 0.83 % above 4.8^2 at the floor (Schiller-Naumann:
//    0.15 Re^0.687 = 0.13 %), and beta is continuous at zero slip: beta(0) = beta(slip)
//    for every slip below the floor's, and above it beta follows the law unchanged.
//  - eps > 1 (a smoothed projection near the bed surface): every law gives its value at
//    eps = 1 (finite; beetstra had sqrt(1 - eps)).
//  - eps <= 0 (or NaN): every law refuses it with an error naming the law and the value.
#include <eunoe/closures/drag/drag_model.h>

#include "check.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

using eunoe_test::check_relative;
using eunoe_test::check_true;

int main()
{
  using namespace eunoe::closures;
  const double d = 3e-3, rho = 998.0, mu = 1.0e-3, pi = M_PI;
  const double floor_excess = std::pow(1.0 + 0.63 * std::sqrt(1e-3) / 4.8, 2) - 1.0;

  struct Limit
  {
    const char *law;
    double eps;
    double chi0; // exponent at Re_p -> 0 (Dalla Valle family), or < 0: Gidaspow
  };
  const Limit limits[] = {{"dallavalle", 0.6, 2.0},  {"dallavalle", 1.0, 2.0},
                          {"difelice", 0.5, 3.7},    {"difelice", 0.9, 3.7},
                          {"rong", 0.5, 2.65 * 1.5}, {"rong", 0.9, 2.65 * 1.9},
                          {"gidaspow", 0.85, -1.0},  {"gidaspow", 1.0, -1.0}};
  for (const auto &l : limits)
  {
    const auto law = create_drag_model(l.law);
    const double e = l.eps;
    double limit, tol;
    if (l.chi0 > 0)
    {
      limit = 0.5 * 4.8 * 4.8 * pi * mu * d / (4.0 * e) * std::pow(e, 2.0 - l.chi0);
      tol = floor_excess + 1e-4; // + the exponent's exp(-(1.5 + 3)^2 / 2) ~ 4e-5 term
    }
    else
    {
      limit = 3.0 * pi * mu * d * std::pow(e, -2.65);
      tol = 1.001 * 0.15 * std::pow(1e-3, 0.687);
    }
    const std::string at = std::string(l.law) + " eps=" + std::to_string(e);
    const double b0 = law->beta(e, 0.0, d, rho, mu);
    check_relative(at + " slip=0: Stokes-like limit", b0, limit, tol);
    // Continuity at zero slip: below the floor's slip beta is constant, and the law's
    // value approaches it from above the floor.
    const double slip_floor = 1e-3 * mu / (e * rho * d);
    for (const double s : {1e-12, 1e-3 * slip_floor, 0.5 * slip_floor})
      check_relative(at + " slip=" + std::to_string(s / slip_floor) +
                         " slip_floor = slip 0",
                     law->beta(e, s, d, rho, mu), b0, 1e-12);
    check_relative(at + " slip=1.001 slip_floor -> beta(0)",
                   law->beta(e, 1.001 * slip_floor, d, rho, mu), b0, 1e-4);
  }

  // eps > 1: the value at eps = 1, finite.
  for (const auto &name : drag_model_names())
  {
    const auto law = create_drag_model(name);
    for (const double slip : {0.0, 0.01, 0.2})
    {
      const double b = law->beta(1.05, slip, d, rho, mu);
      const double b1 = law->beta(1.0, slip, d, rho, mu);
      check_true(name + " eps=1.05 slip=" + std::to_string(slip) + ": beta " +
                     std::to_string(b) + " = beta(eps=1) " + std::to_string(b1),
                 std::isfinite(b) && b == b1);
    }
  }

  // eps <= 0 or NaN: refused with the law's name and the value.
  for (const auto &name : drag_model_names())
  {
    const auto law = create_drag_model(name);
    for (const double e : {0.0, -0.1, std::numeric_limits<double>::quiet_NaN()})
    {
      std::string message;
      try
      {
        law->beta(e, 0.1, d, rho, mu);
      }
      catch (const std::domain_error &x)
      {
        message = x.what();
      }
      const bool ok = message.find(name) != std::string::npos &&
                      message.find("eps") != std::string::npos;
      check_true(name + " eps=" + std::to_string(e) + " refused: '" + message + "'", ok);
    }
  }

  std::printf("%d failure(s)\n", eunoe_test::failures);
  return eunoe_test::failures;
}
