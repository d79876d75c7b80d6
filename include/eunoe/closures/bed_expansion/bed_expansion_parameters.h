#pragma once
// The input of eunoe-bed-expansion (Lethe section and key names where Lethe has them):
//
//   subsection physical properties
//     subsection fluid 0
//       set liquid              = water | custom
//       set temperature         = 30        # C, water by thesis Eq. D.8-D.9
//       set density             = 996.78    # kg/m3 (custom)
//       set kinematic viscosity = 8.38e-7   # m2/s  (custom)
//     end
//   end
//   subsection lagrangian physical properties
//     set gx = 0 / gy = 0 / gz = -9.81      # |g| is used
//     set number of particle types = 1
//     subsection particle type 0
//       set name, diameter (m), density particles (kg/m3),
//       set terminal velocity (m/s; 0: predicted with Dalla Valle),
//       set bed mass (kg), flow rates (L/min, list) or superficial velocities (m/s, list)
//     end
//   end
//   subsection bed expansion
//     set column diameter (m), minimum fluidization voidage (Ergun), output file (CSV)
//   end

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace eunoe::closures
{
struct ParticleSpecies
{
  std::string name;
  double diameter = 0;            ///< m
  double density = 0;             ///< kg/m3
  double terminal_velocity = 0;   ///< measured U_0 (m/s); 0: predict with Dalla Valle
  double bed_mass = 0;            ///< kg
  std::vector<double> flow_rates; ///< L/min
  std::vector<double> superficial_velocities; ///< m/s (used when no flow rates)
};

struct BedExpansionParameters
{
  static constexpr unsigned int max_particle_types = 10;

  bool water = true;          ///< liquid = water: properties from the temperature
  double temperature = 30;    ///< C
  double fluid_density = 0;   ///< kg/m3 (set from the temperature for water)
  double fluid_viscosity = 0; ///< dynamic, Pa s (idem)
  double gravity = 9.81;      ///< |g|
  double column_diameter = 0.1;
  double eps_mf = 0.415;
  std::string output_file = "bed-expansion.csv";
  std::vector<ParticleSpecies> particles;

  static void declare_parameters(dealii::ParameterHandler &prm);
  /// Reads and checks the input; bad values throw an InputError naming @p file, the key
  /// and what is allowed.
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::closures
