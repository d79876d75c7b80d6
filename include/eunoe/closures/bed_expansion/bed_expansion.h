#pragma once
// eunoe-bed-expansion: the expansion of a liquid-fluidized bed at given flow rates
// (thesis Chapter 5), by Richardson-Zaki (n of Khan-Richardson, k of Eq. 5.4 and k = 1)
// and by the drag balance of drag_balance.h with the Rong, Di Felice, Beetstra and
// Gidaspow laws (and Gidaspow as Lethe codes it, gidaspow_lethe); with the terminal and
// minimum-fluidization velocities, Ar, Re_0 and the bed pressure drop.

#include <eunoe/closures/bed_expansion/bed_expansion_parameters.h>

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <ostream>
#include <string>
#include <vector>

namespace eunoe::closures
{
/// The drag laws of the balance columns (eps_<name>, H_<name>_m).
inline const std::array<const char *, 5> &bed_expansion_drag_laws()
{
  static const std::array<const char *, 5> laws = {
      {"rong", "difelice", "beetstra", "gidaspow", "gidaspow_lethe"}};
  return laws;
}

/// What a particle species gives independently of the flow rate.
struct ParticleSummary
{
  std::string name;
  double d = 0, rho_p = 0, bed_mass = 0;
  double terminal_velocity = 0;           ///< U_0 used (measured if given, else predicted)
  double predicted_terminal_velocity = 0; ///< Dalla Valle
  bool measured_terminal_velocity = false;
  double archimedes = 0, reynolds_0 = 0; ///< Ar (Eq. 5.3), Re_0 = rho_f U_0 d / mu
  double n = 0, k = 0;                   ///< Khan-Richardson
  double minimum_fluidization_velocity = 0;
  double pressure_drop = 0; ///< Eq. 6.35 (Pa)
};

struct BedExpansionRow
{
  unsigned int particle = 0; ///< index into the summaries
  double flow_rate = 0;      ///< L/min
  double velocity = 0;       ///< m/s
  double eps_rz = 0, eps_rz_k1 = 0;
  std::array<double, 5> eps_drag{}; ///< NaN where the law washes the bed out or packs it
  bool below_minimum_fluidization = false;
};

struct BedExpansionResult
{
  std::vector<ParticleSummary> particles;
  std::vector<BedExpansionRow> rows;
};

/// Computes every particle and flow rate. A flow rate at or above the terminal velocity
/// (the bed washes out) throws an InputError naming @p file and the key.
BedExpansionResult compute_bed_expansion(const BedExpansionParameters &par,
                                         const std::string &file);

/// The screen table.
void write_bed_expansion_table(std::ostream &os, const BedExpansionParameters &par,
                               const BedExpansionResult &result);
/// The CSV: a header row and one row per particle and flow rate.
void write_bed_expansion_csv(std::ostream &os, const BedExpansionParameters &par,
                             const BedExpansionResult &result);

/// The program: parse, compute, print the table, write the CSV.
void run_bed_expansion(dealii::ParameterHandler &prm, const std::string &file);

/// The command-line form (one particle): --diameter, --density, --terminal-velocity,
/// --temperature | --fluid-density and --viscosity, --column-diameter, --mass,
/// --flow-rates a,b,.. | --velocities a,b,.., --name, --gravity, --output. Returns the
/// equivalent parameter text; bad options throw an InputError.
std::string command_line_to_parameters(const std::vector<std::string> &args);

/// Runs eunoe-bed-expansion from options (see above); exit status 0, or 2 on bad input.
int run_bed_expansion_command_line(int argc, char **argv);

/// The options' help text.
std::string bed_expansion_options_help();
} // namespace eunoe::closures
