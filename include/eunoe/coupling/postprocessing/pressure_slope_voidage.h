#pragma once
// The bed voidage from the slope of the axial pressure profile (thesis Eq. 6.37, fitted
// as in Appendix C.2). In a fluidized bed the fluid carries the particles' buoyant
// weight, so the (hydrostatic-free) pressure falls along the bed as
//   -dp/dh = (1 - eps) (rho_p - rho_f) g,   i.e.   eps = 1 - (-dp/dh) / ((rho_p - rho_f)
//   g).
// -Delta p(h) is linear in the bed and flat in the freeboard above it; Appendix C.2 fits
// a least-squares line to the profile from the bed's bottom up to the first station
// where the drop reaches 0.9 of the analytic drop (Eq. 6.35, the buoyant weight per
// unit area): above it the profile bends towards the freeboard. A profile that never
// reaches it (part of the bed rests on the bottom) is cut at 0.9 of its own largest
// drop, and the fit says so (`reached` false). The Python twin is
// contrib/postprocessing/src/eunoe_post/fluidized_bed/voidage.py `voidage_from_slope`.

#include <limits>
#include <utility>
#include <vector>

namespace eunoe::coupling
{
struct PressureSlopeFit
{
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double voidage = nan;      ///< eps of Eq. 6.37; NaN with fewer than 2 stations to fit
  double slope = nan;        ///< -d(p)/dh of the fitted part (Pa/m)
  double intercept = nan;    ///< of the line -Delta p = slope h + intercept (Pa)
  unsigned int n_points = 0; ///< stations in the fit
  double threshold = 0;      ///< the drop (Pa) at which the fit stops
  bool reached = false;      ///< whether the profile reached fraction * analytic drop
};

class PressureSlopeVoidage
{
public:
  /// @p fraction: the share of the analytic drop that ends the fit (0.9 in Appendix C.2).
  explicit PressureSlopeVoidage(double fraction = 0.9) : fraction_(fraction) {}

  /// The fit of stations at heights @p heights (m above the bed's bottom, ascending) with
  /// drops @p drop = p(reference) - p(h) (Pa). @p analytic_drop: Eq. 6.35 (Pa);
  /// @p buoyant_weight_density: (rho_p - rho_f) g (N/m^3).
  PressureSlopeFit fit(const std::vector<double> &heights, const std::vector<double> &drop,
                       double analytic_drop, double buoyant_weight_density) const;

  /// The same from an axial profile (position along the column axis, pressure in Pa),
  /// as `FluidDynamicsVANS::axial_pressure()` gives it: stations are slab averages of
  /// equal thickness, so only those whose whole slab lies above @p bottom (the bed's
  /// bottom, m along the axis) are on the bed's line; @p up = +1 when height grows with
  /// the axial position, -1 when against it. The drop is taken from the lowest station
  /// (below a floating wall, the clear water's pressure at the bed's bottom).
  PressureSlopeFit fit_profile(const std::vector<std::pair<double, double>> &profile,
                               double bottom, int up, double analytic_drop,
                               double buoyant_weight_density) const;

private:
  double fraction_;
};
} // namespace eunoe::coupling
