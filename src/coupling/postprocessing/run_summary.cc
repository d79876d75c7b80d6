#include <eunoe/coupling/postprocessing/run_summary.h>

#include <eunoe/coupling/cfd_dem_solver.h>

#include <cmath>
#include <iomanip>
#include <limits>

namespace eunoe::coupling
{
void RunSummary::add(double time, const BedState &bed)
{
  const double eps_h = bed.height > 0 && area > 0
                           ? 1.0 - bed.solid_volume / (area * bed.height)
                           : std::numeric_limits<double>::quiet_NaN();
  rows.push_back({time, bed.pressure_drop, bed.analytic_drop, bed.height, bed.slope.voidage,
                  eps_h, bed.contacts_per_particle, bed.wall_contacts_per_particle});
}

RunSummary::Window RunSummary::last_quarter() const
{
  Window w;
  if (rows.empty())
    return w;
  // The run's own span: from the step before its first row (one step earlier) to its end.
  const double step = rows.size() > 1 ? rows[1].time - rows[0].time : 0.0;
  const double first = rows.front().time - step;
  w.end = rows.back().time;
  w.start = first + 0.75 * (w.end - first);
  double s[7] = {0, 0, 0, 0, 0, 0, 0}, ss[2] = {0, 0};
  unsigned int n_slope = 0;
  for (const Row &r : rows)
  {
    if (r.time < w.start - 1e-9 * std::max(step, 1e-300))
      continue;
    ++w.rows;
    s[0] += r.dp;
    ss[0] += r.dp * r.dp;
    s[1] += r.weight;
    s[2] += r.height;
    ss[1] += r.height * r.height;
    s[4] += r.voidage_height;
    s[5] += r.contacts;
    s[6] += r.wall_contacts;
    if (std::isfinite(r.voidage_slope))
    {
      s[3] += r.voidage_slope;
      ++n_slope;
    }
  }
  const double n = w.rows;
  auto stdev = [n](double sum, double sum2)
  { return n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : 0.0; };
  w.dp_mean = s[0] / n;
  w.dp_std = stdev(s[0], ss[0]);
  w.weight_per_area = s[1] / n;
  w.height_mean = s[2] / n;
  w.height_std = stdev(s[2], ss[1]);
  w.voidage_slope = n_slope ? s[3] / n_slope : std::numeric_limits<double>::quiet_NaN();
  w.voidage_height = s[4] / n;
  w.contacts_per_particle = s[5] / n;
  w.wall_contacts_per_particle = s[6] / n;
  return w;
}

void RunSummary::print(std::ostream &out, const std::vector<std::string> &outputs) const
{
  const Window w = last_quarter();
  if (w.rows == 0)
    return;
  const auto flags = out.flags();
  const auto precision = out.precision();
  out << std::setprecision(4)
      << "Summary: means over the last quarter of this run, t = " << w.start << " to "
      << w.end << " s (" << w.rows << " steps):\n"
      << "  pressure drop, inlet to outlet     " << std::setprecision(5) << w.dp_mean
      << " Pa (std " << std::setprecision(3) << w.dp_std << ")\n"
      << "  buoyant weight / section area      " << std::setprecision(5)
      << w.weight_per_area << " Pa (thesis Eq. 6.35 over the mesh's section, "
      << std::setprecision(4) << area << " m2)\n"
      << "  pressure drop / buoyant weight     " << std::setprecision(4)
      << w.dp_mean / w.weight_per_area << " (1 when the fluid carries the whole bed)\n"
      << "  bed height                         " << std::setprecision(4) << w.height_mean
      << " m (std " << std::setprecision(2) << w.height_std << "; 2 (<h_p> - bottom))\n"
      << "  bed voidage                        " << std::setprecision(4) << w.voidage_slope
      << " (pressure slope, Eq. 6.37), " << w.voidage_height
      << " (1 - V_particles / (A H))\n"
      << "  contacts per particle              " << std::setprecision(4)
      << w.contacts_per_particle << " particle-particle, " << w.wall_contacts_per_particle
      << " particle-wall (the last DEM step of each fluid step)\n";
  if (!outputs.empty())
  {
    out << "  output:";
    for (const auto &f : outputs)
      out << ' ' << f;
    out << '\n';
  }
  out.flags(flags);
  out.precision(precision);
}
} // namespace eunoe::coupling
