#include <eunoe/closures/bed_expansion/bed_expansion_parameters.h>
#include <eunoe/closures/fluid_properties/water.h>
#include <eunoe/core/input_error.h>

#include <deal.II/base/utilities.h>

#include <cmath>
#include <sstream>

namespace eunoe::closures
{
namespace
{
std::string num(const double v)
{
  std::ostringstream os;
  os << v;
  return os.str();
}

std::vector<double> double_list(const std::string &text)
{
  std::vector<double> v;
  for (const auto &s : dealii::Utilities::split_string_list(text, ','))
    if (!s.empty())
      v.push_back(dealii::Utilities::string_to_double(s));
  return v;
}
} // namespace

void BedExpansionParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("physical properties");
  prm.enter_subsection("fluid 0");
  prm.declare_entry("liquid", "water", dealii::Patterns::Selection("water|custom"),
                    "water: density and viscosity from the temperature (thesis Eq. D.8, "
                    "D.9); custom: from density and kinematic viscosity");
  prm.declare_entry("temperature", "30", dealii::Patterns::Double(),
                    "Water temperature (C), used when liquid = water");
  prm.declare_entry("density", "996.78", dealii::Patterns::Double(),
                    "Fluid density (kg/m3), used when liquid = custom");
  prm.declare_entry("kinematic viscosity", "8.38e-7", dealii::Patterns::Double(),
                    "Fluid kinematic viscosity (m2/s), used when liquid = custom");
  prm.leave_subsection();
  prm.leave_subsection();

  prm.enter_subsection("lagrangian physical properties");
  prm.declare_entry("gx", "0", dealii::Patterns::Double(), "Gravity x (m/s2)");
  prm.declare_entry("gy", "0", dealii::Patterns::Double(), "Gravity y (m/s2)");
  prm.declare_entry("gz", "-9.81", dealii::Patterns::Double(), "Gravity z (m/s2)");
  prm.declare_entry("number of particle types", "1",
                    dealii::Patterns::Integer(1, max_particle_types),
                    "Number of particle species, each computed on its own");
  for (unsigned int i = 0; i < max_particle_types; ++i)
  {
    prm.enter_subsection("particle type " + std::to_string(i));
    prm.declare_entry("name", "particle " + std::to_string(i), dealii::Patterns::Anything(),
                      "Label of the species in the table and the CSV");
    prm.declare_entry("diameter", "0.003", dealii::Patterns::Double(),
                      "Particle diameter (m)");
    prm.declare_entry("density particles", "2500", dealii::Patterns::Double(),
                      "Particle density (kg/m3)");
    prm.declare_entry("terminal velocity", "0", dealii::Patterns::Double(),
                      "Measured terminal settling velocity U_0 (m/s); 0: predicted by "
                      "the Dalla Valle law");
    prm.declare_entry("bed mass", "1", dealii::Patterns::Double(),
                      "Mass of particles in the column (kg)");
    prm.declare_entry("flow rates", "", dealii::Patterns::List(dealii::Patterns::Double()),
                      "Liquid flow rates (L/min), comma separated");
    prm.declare_entry("superficial velocities", "",
                      dealii::Patterns::List(dealii::Patterns::Double()),
                      "Superficial velocities (m/s), used when no flow rates are given");
    prm.leave_subsection();
  }
  prm.leave_subsection();

  prm.enter_subsection("bed expansion");
  prm.declare_entry("column diameter", "0.1", dealii::Patterns::Double(),
                    "Inner diameter of the column (m)");
  prm.declare_entry("minimum fluidization voidage", "0.415", dealii::Patterns::Double(),
                    "eps_mf of the Ergun minimum-fluidization velocity");
  prm.declare_entry("output file", "bed-expansion.csv", dealii::Patterns::Anything(),
                    "CSV file of the results (one row per particle and flow rate)");
  prm.leave_subsection();
}

void BedExpansionParameters::parse_parameters(dealii::ParameterHandler &prm,
                                              const std::string &file)
{
  prm.enter_subsection("physical properties");
  prm.enter_subsection("fluid 0");
  water = prm.get("liquid") == "water";
  temperature = prm.get_double("temperature");
  if (water)
  {
    if (!(temperature > 0.0 && temperature < 100.0))
      core::throw_input_error(file, "physical properties/fluid 0/temperature",
                              "liquid water needs a temperature between 0 and 100 C, got " +
                                  prm.get("temperature"),
                              "0 < T < 100");
    fluid_density = water_density(temperature);
    fluid_viscosity = water_viscosity(temperature);
  }
  else
  {
    fluid_density = prm.get_double("density");
    const double nu = prm.get_double("kinematic viscosity");
    if (!(fluid_density > 0.0))
      core::throw_input_error(file, "physical properties/fluid 0/density",
                              "must be positive, got " + prm.get("density"), "> 0");
    if (!(nu > 0.0))
      core::throw_input_error(file, "physical properties/fluid 0/kinematic viscosity",
                              "must be positive, got " + prm.get("kinematic viscosity"),
                              "> 0");
    fluid_viscosity = nu * fluid_density;
  }
  prm.leave_subsection();
  prm.leave_subsection();

  prm.enter_subsection("lagrangian physical properties");
  const double gx = prm.get_double("gx"), gy = prm.get_double("gy"),
               gz = prm.get_double("gz");
  gravity = std::sqrt(gx * gx + gy * gy + gz * gz);
  if (!(gravity > 0.0))
    core::throw_input_error(file, "lagrangian physical properties/gz",
                            "gravity is zero: a fluidized bed needs |g| > 0", "|g| > 0");
  const unsigned int n_types = prm.get_integer("number of particle types");
  particles.clear();
  for (unsigned int i = 0; i < n_types; ++i)
  {
    const std::string sec = "particle type " + std::to_string(i);
    const std::string key = "lagrangian physical properties/" + sec + "/";
    prm.enter_subsection(sec);
    ParticleSpecies p;
    p.name = prm.get("name");
    p.diameter = prm.get_double("diameter");
    p.density = prm.get_double("density particles");
    p.terminal_velocity = prm.get_double("terminal velocity");
    p.bed_mass = prm.get_double("bed mass");
    p.flow_rates = double_list(prm.get("flow rates"));
    p.superficial_velocities = double_list(prm.get("superficial velocities"));
    prm.leave_subsection();
    if (p.name.find(',') != std::string::npos || p.name.find('"') != std::string::npos)
      core::throw_input_error(file, key + "name", "the name goes into a CSV column",
                              "no commas or quotes");
    if (!(p.diameter > 0.0))
      core::throw_input_error(
          file, key + "diameter",
          "a particle diameter must be positive, got " + num(p.diameter) + " m", "> 0 (m)");
    if (!(p.density > fluid_density))
      core::throw_input_error(file, key + "density particles",
                              "particle density " + num(p.density) +
                                  " kg/m3 is not above the liquid's " + num(fluid_density) +
                                  " kg/m3: the particle floats and no fluidized bed forms",
                              "> " + num(fluid_density) + " kg/m3");
    if (p.terminal_velocity < 0.0)
      core::throw_input_error(file, key + "terminal velocity",
                              "must not be negative, got " + num(p.terminal_velocity),
                              "> 0 (measured U_0, m/s) or 0 (predict)");
    if (!(p.bed_mass > 0.0))
      core::throw_input_error(file, key + "bed mass",
                              "must be positive, got " + num(p.bed_mass), "> 0 (kg)");
    if (p.flow_rates.empty() && p.superficial_velocities.empty())
      core::throw_input_error(file, key + "flow rates",
                              "no flow rates and no superficial velocities given",
                              "a comma-separated list of flow rates (L/min) or of "
                              "superficial velocities (m/s)");
    if (!p.flow_rates.empty() && !p.superficial_velocities.empty())
      core::throw_input_error(file, key + "superficial velocities",
                              "give either flow rates or superficial velocities, not both",
                              "one of the two lists");
    for (const double q : p.flow_rates)
      if (!(q > 0.0))
        core::throw_input_error(file, key + "flow rates",
                                "flow rates must be positive, got " + num(q),
                                "> 0 (L/min)");
    for (const double u : p.superficial_velocities)
      if (!(u > 0.0))
        core::throw_input_error(file, key + "superficial velocities",
                                "velocities must be positive, got " + num(u), "> 0 (m/s)");
    particles.push_back(p);
  }
  prm.leave_subsection();

  prm.enter_subsection("bed expansion");
  column_diameter = prm.get_double("column diameter");
  eps_mf = prm.get_double("minimum fluidization voidage");
  output_file = prm.get("output file");
  prm.leave_subsection();
  if (!(column_diameter > 0.0))
    core::throw_input_error(file, "bed expansion/column diameter",
                            "must be positive, got " + num(column_diameter), "> 0 (m)");
  if (!(eps_mf > 0.0 && eps_mf < 1.0))
    core::throw_input_error(file, "bed expansion/minimum fluidization voidage",
                            "must lie between 0 and 1, got " + num(eps_mf),
                            "0 < eps_mf < 1");
  for (unsigned int i = 0; i < particles.size(); ++i)
    if (!(particles[i].diameter < column_diameter))
      core::throw_input_error(
          file,
          "lagrangian physical properties/particle type " + std::to_string(i) + "/diameter",
          "the particle is not smaller than the column", "< column diameter");
}
} // namespace eunoe::closures
