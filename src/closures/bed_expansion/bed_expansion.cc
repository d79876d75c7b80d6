#include <eunoe/closures/bed_expansion/bed_expansion.h>
#include <eunoe/closures/bed_expansion/drag_balance.h>
#include <eunoe/closures/bed_expansion/richardson_zaki.h>
#include <eunoe/closures/drag/drag_model.h>
#include <eunoe/core/input_error.h>
#include <eunoe/core/parameter_file.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

namespace eunoe::closures
{
namespace
{
std::string fixed(const double v, const int digits)
{
  if (std::isnan(v))
    return "nan";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string sci(const double v, const int digits)
{
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}
} // namespace

BedExpansionResult compute_bed_expansion(const BedExpansionParameters &par,
                                         const std::string &file)
{
  BedExpansionResult result;
  const auto dallavalle = create_drag_model("dallavalle", file);
  std::vector<std::unique_ptr<DragModel>> laws;
  for (const char *name : bed_expansion_drag_laws())
    laws.push_back(create_drag_model(name, file));

  for (unsigned int i = 0; i < par.particles.size(); ++i)
  {
    const ParticleSpecies &sp = par.particles[i];
    FluidParticlePair pair;
    pair.d = sp.diameter;
    pair.rho_p = sp.density;
    pair.rho_f = par.fluid_density;
    pair.mu = par.fluid_viscosity;
    pair.g = par.gravity;

    ParticleSummary s;
    s.name = sp.name;
    s.d = sp.diameter;
    s.rho_p = sp.density;
    s.bed_mass = sp.bed_mass;
    s.predicted_terminal_velocity = terminal_velocity(*dallavalle, pair);
    s.measured_terminal_velocity = sp.terminal_velocity > 0.0;
    s.terminal_velocity =
        s.measured_terminal_velocity ? sp.terminal_velocity : s.predicted_terminal_velocity;
    s.archimedes = archimedes_number(pair.d, pair.rho_p, pair.rho_f, pair.mu, pair.g);
    s.reynolds_0 = pair.rho_f * s.terminal_velocity * pair.d / pair.mu;
    s.n = khan_richardson_exponent(s.archimedes);
    s.k = khan_richardson_wall_factor(pair.d, par.column_diameter);
    s.minimum_fluidization_velocity = minimum_fluidization_velocity(pair, par.eps_mf);
    s.pressure_drop = fluidized_bed_pressure_drop(sp.bed_mass, sp.density, pair.rho_f,
                                                  pair.g, par.column_diameter);
    result.particles.push_back(s);

    const bool by_flow = !sp.flow_rates.empty();
    const std::vector<double> &values = by_flow ? sp.flow_rates : sp.superficial_velocities;
    const std::string key = "lagrangian physical properties/particle type " +
                            std::to_string(i) +
                            (by_flow ? "/flow rates" : "/superficial velocities");
    for (const double v : values)
    {
      BedExpansionRow row;
      row.particle = i;
      row.velocity =
          by_flow ? superficial_velocity_from_flow_rate(v, par.column_diameter) : v;
      const double area = 0.25 * M_PI * par.column_diameter * par.column_diameter;
      row.flow_rate = by_flow ? v : v * area * 60.0e3;
      // The bed washes out at the terminal velocity U_0 (measured, or Dalla Valle's).
      const double limit = s.terminal_velocity;
      if (row.velocity >= limit)
      {
        std::ostringstream msg;
        msg << "flow " << sci(row.flow_rate, 4)
            << " L/min gives U = " << sci(row.velocity, 4)
            << " m/s, at or above the terminal velocity U_0 = " << sci(limit, 4) << " m/s ("
            << (s.measured_terminal_velocity ? "measured" : "predicted by Dalla Valle")
            << "): the bed of '" << sp.name << "' washes out";
        std::ostringstream allowed;
        allowed << "U < " << sci(limit, 4) << " m/s, i.e. flow rates below "
                << sci(limit * area * 60.0e3, 4) << " L/min";
        core::throw_input_error(file, key, msg.str(), allowed.str());
      }
      // With k < 1 Richardson-Zaki reaches eps = 1 already at U = k U_0 (Eq. 5.1).
      row.eps_rz =
          row.velocity < s.k * s.terminal_velocity
              ? richardson_zaki_voidage(row.velocity, s.terminal_velocity, s.n, s.k)
              : std::numeric_limits<double>::quiet_NaN();
      row.eps_rz_k1 = richardson_zaki_voidage(row.velocity, s.terminal_velocity, s.n, 1.0);
      for (unsigned int l = 0; l < laws.size(); ++l)
      {
        const DragBalanceResult r = drag_balance_voidage(*laws[l], pair, row.velocity);
        row.eps_drag[l] = r.status == DragBalanceResult::Status::fluidized
                              ? r.eps
                              : std::numeric_limits<double>::quiet_NaN();
      }
      row.below_minimum_fluidization = row.velocity < s.minimum_fluidization_velocity;
      result.rows.push_back(row);
    }
  }
  return result;
}

void write_bed_expansion_table(std::ostream &os, const BedExpansionParameters &par,
                               const BedExpansionResult &result)
{
  os << "Liquid: rho_f = " << fixed(par.fluid_density, 2)
     << " kg/m3, mu = " << sci(par.fluid_viscosity, 5) << " Pa s"
     << (par.water ? " (water at " + fixed(par.temperature, 1) + " C, thesis Eq. D.8-D.9)"
                   : std::string())
     << "; column D = " << par.column_diameter << " m; g = " << par.gravity << " m/s2\n";
  for (unsigned int i = 0; i < result.particles.size(); ++i)
  {
    const ParticleSummary &s = result.particles[i];
    os << "\n== " << s.name << ": d = " << fixed(s.d * 1e3, 3) << " mm, rho_p = " << s.rho_p
       << " kg/m3, M_p = " << s.bed_mass << " kg\n"
       << "   U_0 = " << fixed(s.terminal_velocity, 4) << " m/s ("
       << (s.measured_terminal_velocity ? "measured" : "predicted")
       << "), Dalla Valle U_0 = " << fixed(s.predicted_terminal_velocity, 4) << " m/s";
    if (s.measured_terminal_velocity)
      os << " ("
         << fixed(100.0 * (s.predicted_terminal_velocity - s.terminal_velocity) /
                      s.terminal_velocity,
                  1)
         << " %)";
    os << "\n   Ar = " << sci(s.archimedes, 5) << ", Re_0 = " << fixed(s.reynolds_0, 1)
       << ", n = " << fixed(s.n, 4) << ", k = " << fixed(s.k, 4)
       << ", U_mf = " << fixed(s.minimum_fluidization_velocity, 5)
       << " m/s (Ergun, eps_mf = " << par.eps_mf << "), -dp = " << fixed(s.pressure_drop, 2)
       << " Pa\n";
    os << "   " << std::setw(8) << "Q L/min" << std::setw(9) << "U m/s" << std::setw(7)
       << "U/U0" << std::setw(7) << "RZ" << std::setw(7) << "RZ k=1";
    // Each law's column is at least 9 wide and one wider than its name.
    const auto width = [](const char *l)
    { return std::max<int>(9, static_cast<int>(std::string(l).size()) + 1); };
    for (const char *l : bed_expansion_drag_laws())
      os << std::setw(width(l)) << l;
    os << std::setw(9) << "H_RZ m" << std::setw(9) << "H_rong m"
       << "\n";
    for (const BedExpansionRow &r : result.rows)
    {
      if (r.particle != i)
        continue;
      os << "   " << std::setw(8) << fixed(r.flow_rate, 2) << std::setw(9)
         << fixed(r.velocity, 5) << std::setw(7)
         << fixed(r.velocity / s.terminal_velocity, 3) << std::setw(7) << fixed(r.eps_rz, 3)
         << std::setw(7) << fixed(r.eps_rz_k1, 3);
      for (unsigned int l = 0; l < r.eps_drag.size(); ++l)
        os << std::setw(width(bed_expansion_drag_laws()[l])) << fixed(r.eps_drag[l], 3);
      os << std::setw(9)
         << fixed(bed_height(s.bed_mass, s.rho_p, par.column_diameter, r.eps_rz), 3)
         << std::setw(9)
         << fixed(bed_height(s.bed_mass, s.rho_p, par.column_diameter, r.eps_drag[0]), 3)
         << (r.below_minimum_fluidization ? "  below Ergun U_mf" : "") << "\n";
    }
  }
  os << "\n(nan: the drag balance of that law has no bed at this U: washed out or "
        "packed)\n";
}

void write_bed_expansion_csv(std::ostream &os, const BedExpansionParameters &par,
                             const BedExpansionResult &result)
{
  os << "particle,d_m,rho_p_kg_m3,M_p_kg,Q_L_min,U_m_s,U_over_U0,eps_rz,eps_rz_k1";
  for (const char *l : bed_expansion_drag_laws())
    os << ",eps_" << l;
  os << ",H_rz_m,H_rz_k1_m";
  for (const char *l : bed_expansion_drag_laws())
    os << ",H_" << l << "_m";
  os << ",n,k,Ar,Re0,U0_m_s,U0_measured,U0_dallavalle_m_s,Umf_m_s,dp_Pa,fluidized\n";
  os << std::setprecision(8);
  for (const BedExpansionRow &r : result.rows)
  {
    const ParticleSummary &s = result.particles[r.particle];
    auto h = [&](const double e)
    { return std::isnan(e) ? e : bed_height(s.bed_mass, s.rho_p, par.column_diameter, e); };
    os << s.name << ',' << s.d << ',' << s.rho_p << ',' << s.bed_mass << ',' << r.flow_rate
       << ',' << r.velocity << ',' << r.velocity / s.terminal_velocity << ',' << r.eps_rz
       << ',' << r.eps_rz_k1;
    for (const double e : r.eps_drag)
      os << ',' << e;
    os << ',' << h(r.eps_rz) << ',' << h(r.eps_rz_k1);
    for (const double e : r.eps_drag)
      os << ',' << h(e);
    os << ',' << s.n << ',' << s.k << ',' << s.archimedes << ',' << s.reynolds_0 << ','
       << s.terminal_velocity << ',' << (s.measured_terminal_velocity ? 1 : 0) << ','
       << s.predicted_terminal_velocity << ',' << s.minimum_fluidization_velocity << ','
       << s.pressure_drop << ',' << (r.below_minimum_fluidization ? 0 : 1) << '\n';
  }
}

void run_bed_expansion(dealii::ParameterHandler &prm, const std::string &file)
{
  BedExpansionParameters par;
  par.parse_parameters(prm, file);
  const BedExpansionResult result = compute_bed_expansion(par, file);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return;
  write_bed_expansion_table(std::cout, par, result);
  std::ofstream out(par.output_file);
  if (!out)
    core::throw_input_error(file, "bed expansion/output file",
                            "cannot write '" + par.output_file + "'",
                            "a path in a writable folder");
  write_bed_expansion_csv(out, par, result);
  std::cout << "CSV written to " << par.output_file << "\n";
}
} // namespace eunoe::closures
