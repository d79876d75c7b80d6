#pragma once
// Bed expansion from a force balance with a drag law (thesis 5.3.3.2 in the corrected
// form of MODELS.md), the terminal and minimum-fluidization velocities, and the bed
// pressure drop and height.
//
// Balance on one particle of a homogeneous fluidized bed at superficial velocity U, with
// the pressure-gradient force counted apart from drag (model A, as in the CFD-DEM):
//   F_D(eps, U) = eps V_p (rho_p - rho_f) g,   F_D = beta(eps, U / eps) U / eps,
// beta being the law's coefficient at the interstitial slip U / eps. For Di Felice and
// Rong this is F_D = 1/8 rho_f U^2 C_D0 pi d^2 eps^-chi with Re_p = rho_f U d / mu.
// (Eq. 5.6 of the thesis omits the eps on the right.)

#include <eunoe/closures/drag/drag_model.h>

namespace eunoe::closures
{
/// The fluid and one particle species.
struct FluidParticlePair
{
  double d = 0;     ///< particle diameter (m)
  double rho_p = 0; ///< particle density (kg/m3)
  double rho_f = 0; ///< fluid density (kg/m3)
  double mu = 0;    ///< fluid dynamic viscosity (Pa s)
  double g = 9.81;  ///< gravity (m/s2)

  /// Buoyant weight V_p (rho_p - rho_f) g of one particle (N).
  double buoyant_weight() const;
};

/// Outcome of the drag balance.
struct DragBalanceResult
{
  enum class Status
  {
    fluidized,  ///< root found in (eps_min, 1)
    washed_out, ///< U at or above the law's terminal velocity: no bed
    packed      ///< drag at eps_min below the weight: the law gives no bed above eps_min
  } status = Status::fluidized;
  double eps = 0; ///< the voidage (fluidized), 1 (washed_out) or eps_min (packed)
};

/// Solves the balance for eps in (eps_min, 1) by bisection to |delta eps| < 1e-13 (the
/// thesis solves to |F_D - F_D0| < 1e-10). A law with a jump (Gidaspow at eps = 0.8)
/// can give the jump's position as the answer.
DragBalanceResult drag_balance_voidage(const DragModel &drag, const FluidParticlePair &p,
                                       double superficial_velocity, double eps_min = 0.3);

/// Terminal settling velocity of a single particle: beta(1, U) U = V_p (rho_p - rho_f) g.
double terminal_velocity(const DragModel &drag, const FluidParticlePair &p);

/// Minimum fluidization velocity from Ergun (1952) at voidage @p eps_mf:
///   Ar = 150 (1 - eps) / eps^3 Re_mf + 1.75 / eps^3 Re_mf^2,  U_mf = Re_mf mu / (rho_f d).
double minimum_fluidization_velocity(const FluidParticlePair &p, double eps_mf = 0.415);

/// Fluidized-bed pressure drop -Delta p = M_p (rho_p - rho_f) g / (rho_p A), Eq. 6.35.
double fluidized_bed_pressure_drop(double bed_mass, double rho_p, double rho_f, double g,
                                   double column_diameter);

/// Bed height from the voidage, eps = 1 - M_p / (rho_p A H) (Eq. 5.5 with A = pi D^2/4).
double bed_height(double bed_mass, double rho_p, double column_diameter, double eps);

/// Superficial velocity of a flow rate in L/min through a column of diameter D (m).
double superficial_velocity_from_flow_rate(double litres_per_minute,
                                           double column_diameter);
} // namespace eunoe::closures
