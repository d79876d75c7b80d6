#pragma once
// subsection lagrangian physical properties (Lethe names, thesis Appendix B.1): gravity,
// particle types (size distribution, material) and the wall material.

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>
#include <vector>

namespace eunoe::dem
{
/// The material of a particle type or of the walls.
struct Material
{
  double young_modulus = 1e7;
  double poisson_ratio = 0.3;
  double restitution = 0.9;
  double friction = 0.1;         ///< sliding (Coulomb) friction mu_s
  double rolling_friction = 0.1; ///< mu_r
};

struct ParticleType
{
  std::string size_distribution = "uniform"; ///< uniform | normal
  double diameter = 0.001;                   ///< uniform: the diameter
  double average_diameter = 0.001;           ///< normal: mean
  double standard_deviation = 0;             ///< normal: standard deviation
  unsigned long number = 0;                  ///< particles of this type to insert
  double density = 1000;
  Material material;

  /// Smallest and largest diameter the distribution can produce (normal: truncated at
  /// 2.5 standard deviations, so that the Rayleigh time step and search cut-off are safe).
  double min_diameter() const;
  double max_diameter() const;
};

struct LagrangianPhysicalProperties
{
  std::array<double, 3> gravity{{0, 0, -9.81}};
  std::vector<ParticleType> types;
  Material wall;

  static constexpr unsigned int max_types = 8;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);

  unsigned long total_number() const;
  double max_diameter() const;
};
} // namespace eunoe::dem
