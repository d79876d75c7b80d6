#include <eunoe/core/input_error.h>
#include <eunoe/dem/parameters/lagrangian_physical_properties.h>

#include <deal.II/base/utilities.h>

#include <algorithm>

namespace eunoe::dem
{
using dealii::Patterns::Double;
const double big = Double::max_double_value;

double ParticleType::min_diameter() const
{
  return size_distribution == "normal"
             ? std::max(average_diameter - 2.5 * standard_deviation, 0.2 * average_diameter)
             : diameter;
}
double ParticleType::max_diameter() const
{
  return size_distribution == "normal" ? average_diameter + 2.5 * standard_deviation
                                       : diameter;
}

void LagrangianPhysicalProperties::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("lagrangian physical properties");
  prm.declare_entry("g", "0, 0, -9.81", Patterns::List(Patterns::Double(), 3, 3),
                    "gravity gx, gy, gz (m/s2); Lethe 2023: the keys gx, gy, gz");
  prm.declare_entry("number of particle types", "1", Patterns::Integer(1, max_types),
                    "number of 'particle type N' subsections used");
  for (unsigned int t = 0; t < max_types; ++t)
  {
    prm.enter_subsection("particle type " + std::to_string(t));
    prm.declare_entry("size distribution type", "uniform",
                      Patterns::Selection("uniform|normal"),
                      "uniform: all of 'diameter'; normal: 'average diameter' and "
                      "'standard deviation', truncated at 2.5 standard deviations");
    prm.declare_entry("diameter", "0.001", Patterns::Double(0, big), "diameter (m), > 0");
    prm.declare_entry("average diameter", "0.001", Patterns::Double(0, big),
                      "mean diameter of the normal distribution (m)");
    prm.declare_entry("standard deviation", "0", Patterns::Double(0, big),
                      "standard deviation of the normal distribution (m)");
    prm.declare_entry("number of particles", "0", Patterns::Integer(0),
                      "particles to insert (Lethe 2023: number); list and file "
                      "insertion: 0 or the count the list or file holds");
    prm.declare_entry("density particles", "1000", Patterns::Double(0, big),
                      "particle density (kg/m3), > 0");
    prm.declare_entry("young modulus particles", "1e7", Patterns::Double(0, big),
                      "Young's modulus (Pa), > 0");
    prm.declare_entry("poisson ratio particles", "0.3", Patterns::Double(0, 0.5),
                      "Poisson ratio in [0, 0.5]");
    prm.declare_entry("restitution coefficient particles", "0.9", Patterns::Double(0, 1),
                      "coefficient of restitution in (0, 1]");
    prm.declare_entry("friction coefficient particles", "0.1", Patterns::Double(0, big),
                      "sliding friction coefficient, >= 0");
    prm.declare_entry("rolling friction particles", "0.1", Patterns::Double(0, big),
                      "rolling friction coefficient, >= 0");
    prm.leave_subsection();
  }
  prm.declare_entry("young modulus wall", "1e7", Patterns::Double(0, big), "wall Y (Pa)");
  prm.declare_entry("poisson ratio wall", "0.3", Patterns::Double(0, 0.5),
                    "wall Poisson ratio");
  prm.declare_entry("restitution coefficient wall", "0.9", Patterns::Double(0, 1),
                    "wall coefficient of restitution in (0, 1]");
  prm.declare_entry("friction coefficient wall", "0.1", Patterns::Double(0, big),
                    "wall sliding friction");
  prm.declare_entry("rolling friction wall", "0.1", Patterns::Double(0, big),
                    "wall rolling friction");
  prm.leave_subsection();
}

namespace
{
void check_positive(double v, const std::string &file, const std::string &key)
{
  if (!(v > 0))
    core::throw_input_error(file, key, "must be positive, got " + std::to_string(v), "> 0");
}
} // namespace

void LagrangianPhysicalProperties::parse_parameters(dealii::ParameterHandler &prm,
                                                    const std::string &file)
{
  const std::string sec = "lagrangian physical properties/";
  prm.enter_subsection("lagrangian physical properties");
  const auto g = dealii::Utilities::string_to_double(
      dealii::Utilities::split_string_list(prm.get("g"), ','));
  gravity = {{g[0], g[1], g[2]}};
  const unsigned int n = prm.get_integer("number of particle types");
  types.assign(n, ParticleType());
  for (unsigned int t = 0; t < n; ++t)
  {
    const std::string name = "particle type " + std::to_string(t);
    prm.enter_subsection(name);
    auto &p = types[t];
    p.size_distribution = prm.get("size distribution type");
    p.diameter = prm.get_double("diameter");
    p.average_diameter = prm.get_double("average diameter");
    p.standard_deviation = prm.get_double("standard deviation");
    p.number = prm.get_integer("number of particles");
    p.density = prm.get_double("density particles");
    p.material.young_modulus = prm.get_double("young modulus particles");
    p.material.poisson_ratio = prm.get_double("poisson ratio particles");
    p.material.restitution = prm.get_double("restitution coefficient particles");
    p.material.friction = prm.get_double("friction coefficient particles");
    p.material.rolling_friction = prm.get_double("rolling friction particles");
    prm.leave_subsection();
    const std::string k = sec + name + "/";
    if (p.size_distribution == "uniform")
      check_positive(p.diameter, file, k + "diameter");
    else
      check_positive(p.average_diameter, file, k + "average diameter");
    check_positive(p.density, file, k + "density particles");
    check_positive(p.material.young_modulus, file, k + "young modulus particles");
    check_positive(p.material.restitution, file, k + "restitution coefficient particles");
  }
  wall.young_modulus = prm.get_double("young modulus wall");
  wall.poisson_ratio = prm.get_double("poisson ratio wall");
  wall.restitution = prm.get_double("restitution coefficient wall");
  wall.friction = prm.get_double("friction coefficient wall");
  wall.rolling_friction = prm.get_double("rolling friction wall");
  prm.leave_subsection();
  check_positive(wall.young_modulus, file, sec + "young modulus wall");
  check_positive(wall.restitution, file, sec + "restitution coefficient wall");
}

unsigned long LagrangianPhysicalProperties::total_number() const
{
  unsigned long n = 0;
  for (const auto &t : types)
    n += t.number;
  return n;
}

double LagrangianPhysicalProperties::max_diameter() const
{
  double d = 0;
  for (const auto &t : types)
    d = std::max(d, t.max_diameter());
  return d;
}
} // namespace eunoe::dem
