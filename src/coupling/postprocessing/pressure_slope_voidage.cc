#include <eunoe/coupling/postprocessing/pressure_slope_voidage.h>

#include <algorithm>
#include <cmath>

namespace eunoe::coupling
{
PressureSlopeFit PressureSlopeVoidage::fit(const std::vector<double> &heights,
                                           const std::vector<double> &drop,
                                           const double analytic_drop,
                                           const double buoyant_weight_density) const
{
  PressureSlopeFit out;
  const std::size_t n = std::min(heights.size(), drop.size());
  if (n == 0)
    return out;
  // Appendix C.2: the line ends below the first station at fraction * Eq. 6.35; a bed
  // partly at rest never gets there and is cut at fraction of its own largest drop.
  out.threshold = fraction_ * analytic_drop;
  out.reached = std::any_of(drop.begin(), drop.begin() + n,
                            [&](double d) { return d >= out.threshold; });
  if (!out.reached)
    out.threshold = fraction_ * *std::max_element(drop.begin(), drop.begin() + n);
  std::size_t end = 0;
  while (end < n && !(drop[end] >= out.threshold))
    ++end;
  if (end < 2)
    return out;
  double sh = 0, sd = 0, shh = 0, shd = 0;
  for (std::size_t k = 0; k < end; ++k)
  {
    sh += heights[k];
    sd += drop[k];
    shh += heights[k] * heights[k];
    shd += heights[k] * drop[k];
  }
  const double m = static_cast<double>(end);
  const double det = m * shh - sh * sh;
  if (!(det > 0))
    return out;
  out.n_points = static_cast<unsigned int>(end);
  out.slope = (m * shd - sh * sd) / det;
  out.intercept = (sd - out.slope * sh) / m;
  // Eq. 6.37.
  out.voidage = 1.0 - out.slope / buoyant_weight_density;
  return out;
}

PressureSlopeFit PressureSlopeVoidage::fit_profile(
    const std::vector<std::pair<double, double>> &profile, const double bottom,
    const int up, const double analytic_drop, const double buoyant_weight_density) const
{
  // Heights above the bottom, ascending.
  std::vector<std::pair<double, double>> s;
  s.reserve(profile.size());
  for (const auto &[x, p] : profile)
    s.emplace_back(up * (x - bottom), p);
  std::sort(s.begin(), s.end());
  if (s.size() < 2)
    return {};
  double spacing = std::numeric_limits<double>::max();
  for (std::size_t k = 1; k < s.size(); ++k)
    spacing = std::min(spacing, s[k].first - s[k - 1].first);
  // A slab average equals the centre's value only where the profile is linear across
  // the whole slab: the bed's line starts with the first slab entirely above the bottom.
  const double first = 0.5 * spacing * (1 - 1e-9);
  std::vector<double> heights, drop;
  for (const auto &[h, p] : s)
    if (h >= first)
    {
      heights.push_back(h);
      drop.push_back(s.front().second - p);
    }
  return fit(heights, drop, analytic_drop, buoyant_weight_density);
}
} // namespace eunoe::coupling
