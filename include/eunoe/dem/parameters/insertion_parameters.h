#pragma once
// subsection insertion info (Lethe names, thesis Appendix B.1).

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>
#include <vector>

namespace eunoe::dem
{
struct InsertionParameters
{
  /// volume (Lethe 2023: non_uniform): a lattice in the box with random offsets;
  /// uniform: the lattice alone; list: the positions given in the list keys; file: a CSV.
  std::string method = "volume";
  unsigned long inserted_per_step = 1000;
  unsigned int frequency = 10000; ///< steps between insertions
  std::array<double, 3> box_min{{0, 0, 0}}, box_max{{1, 1, 1}};
  double distance_threshold = 1.3;  ///< lattice spacing / largest diameter
  double random_number_range = 0.3; ///< offsets up to +-range/2 diameters per axis
  unsigned int random_number_seed = 1;
  // list method
  std::vector<double> list_x, list_y, list_z, list_vx, list_vy, list_vz, list_wx, list_wy,
      list_wz, list_d;
  std::vector<unsigned int> list_type; ///< empty: every listed particle is type 0
  // file method: columns x,y,z[,diameter][,vx,vy,vz][,wx,wy,wz][,type] with a header
  std::string file_name;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::dem
