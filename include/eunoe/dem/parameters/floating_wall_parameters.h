#pragma once
// subsection floating walls (Lethe names): planes that act on particles between a start
// and an end time (thesis Appendix B.1 holds the bed on one until the fluid takes over).

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>
#include <vector>

namespace eunoe::dem
{
struct FloatingWall
{
  std::array<double, 3> point{{0, 0, 0}};
  std::array<double, 3> normal{{0, 0, 1}}; ///< unit (normalised at parsing)
  double start_time = 0, end_time = 1e300;
};

struct FloatingWallParameters
{
  std::vector<FloatingWall> walls;
  static constexpr unsigned int max_walls = 8;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::dem
