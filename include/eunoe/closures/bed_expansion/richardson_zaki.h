#pragma once
// Richardson-Zaki bed expansion (thesis Chapter 5, Eq. 5.1-5.4; MODELS.md):
//   U / U_0 = k eps^n                                    (Eq. 5.1)
//   (4.8 - n) / (n - 2.4) = 0.043 Ar^0.57                (Khan and Richardson 1989,
//   Eq. 5.2) Ar = g d^3 rho_f (rho_p - rho_f) / mu^2              (Eq. 5.3) k  = 1 - 1.15
//   (d / D)^0.6                            (wall effect, Eq. 5.4)

namespace eunoe::closures
{
/// Archimedes number, Eq. 5.3.
double archimedes_number(double d, double rho_p, double rho_f, double mu, double g);

/// Richardson-Zaki exponent n from Khan-Richardson, Eq. 5.2 solved for n:
/// n = (4.8 + 2.4 c) / (1 + c), c = 0.043 Ar^0.57.
double khan_richardson_exponent(double archimedes);

/// Khan-Richardson wall-effect factor k for particle diameter @p d in a column of
/// diameter @p column_diameter, Eq. 5.4.
double khan_richardson_wall_factor(double d, double column_diameter);

/// Bed voidage eps = (U / (k U_0))^(1/n), Eq. 5.1.
double richardson_zaki_voidage(double superficial_velocity, double terminal_velocity,
                               double n, double k);
} // namespace eunoe::closures
