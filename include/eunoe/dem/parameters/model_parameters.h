#pragma once
// subsection model parameters (Lethe names): contact laws, integrator, contact search and
// load balancing. Each law is chosen here once, by name, for the whole run.

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::dem
{
struct ContactDetectionParameters
{
  std::string method = "dynamic"; ///< dynamic: rebuild on displacement; constant: every N
  unsigned int frequency = 20;    ///< constant: steps between rebuilds
  /// Search radius as a multiple of the largest diameter; the Verlet skin is
  /// (threshold - 1) * d_max and a 'dynamic' rebuild happens once a particle has moved
  /// half the skin.
  double neighborhood_threshold = 1.3;
};

struct LoadBalancingParameters
{
  std::string method = "none"; ///< none | once | frequent | dynamic
  unsigned int step = 0;       ///< once: the step
  unsigned int frequency = 100000;
  double threshold = 0.5; ///< dynamic: rebalance above this imbalance (max/mean - 1)
  unsigned int dynamic_check_frequency = 10000;
};

struct ModelParameters
{
  ContactDetectionParameters contact_detection;
  LoadBalancingParameters load_balancing;
  std::string particle_particle_method = "hertz_mindlin_limit_overlap";
  std::string particle_wall_method = "nonlinear";
  std::string integration_method = "velocity_verlet";
  std::string rolling_resistance_method = "constant"; ///< constant | viscous | none

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::dem
