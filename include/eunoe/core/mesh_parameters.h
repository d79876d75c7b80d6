#pragma once
// subsection mesh (Lethe names): the domain of the fluid and the walls of the DEM.

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::core
{
struct MeshParameters
{
  std::string type = "dealii"; ///< dealii | gmsh
  std::string grid_type;       ///< a deal.II GridGenerator name, e.g. subdivided_cylinder
  std::string grid_arguments;  ///< its arguments, ':' separated (deal.II syntax)
  std::string file_name;       ///< gmsh .msh file (type = gmsh)
  unsigned int initial_refinement = 0;
  bool expand_particle_wall_contact_search = false;

  static void declare_parameters(dealii::ParameterHandler &prm);
  /// Reads the section and checks it (the gmsh file must exist). @p file names the
  /// parameter file in error messages.
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::core
