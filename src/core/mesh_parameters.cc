#include <eunoe/core/input_error.h>
#include <eunoe/core/mesh_parameters.h>

#include <fstream>

namespace eunoe::core
{
void MeshParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("mesh");
  prm.declare_entry("type", "dealii", Patterns::Selection("dealii|gmsh"),
                    "dealii: a GridGenerator function (grid type, grid arguments); "
                    "gmsh: read the .msh file given by 'file name'");
  prm.declare_entry("file name", "none", Patterns::Anything(), "gmsh mesh file");
  prm.declare_entry(
      "grid type", "hyper_cube", Patterns::Anything(),
      "deal.II GridGenerator name: hyper_cube, hyper_rectangle, "
      "subdivided_hyper_rectangle, subdivided_cylinder, cylinder, hyper_ball");
  prm.declare_entry("grid arguments", "-1 : 1 : false", Patterns::Anything(),
                    "arguments of the GridGenerator function, separated by ':' "
                    "(e.g. 33:0.05:0.55 for subdivided_cylinder: subdivisions, radius, "
                    "half length)");
  prm.declare_entry("initial refinement", "0", Patterns::Integer(0, 12),
                    "number of global refinements of the coarse mesh");
  prm.declare_entry("expand particle-wall contact search", "false", Patterns::Bool(),
                    "Lethe's switch for convex walls made of flat faces (a cylinder's "
                    "faces): a particle near the edge between two faces also finds the "
                    "neighbouring one. Always on in Eunoe's DEM; kept for compatibility");
  prm.declare_entry("simplex", "false", Patterns::Bool(),
                    "simplex meshes are not supported; must be false");
  prm.leave_subsection();
}

void MeshParameters::parse_parameters(dealii::ParameterHandler &prm,
                                      const std::string &file)
{
  prm.enter_subsection("mesh");
  type = prm.get("type");
  file_name = prm.get("file name");
  grid_type = prm.get("grid type");
  grid_arguments = prm.get("grid arguments");
  initial_refinement = prm.get_integer("initial refinement");
  expand_particle_wall_contact_search = prm.get_bool("expand particle-wall contact search");
  const bool simplex = prm.get_bool("simplex");
  prm.leave_subsection();
  if (simplex)
    throw_input_error(file, "mesh/simplex", "simplex meshes are not supported", "false");
  if (type == "gmsh")
  {
    std::ifstream in(file_name);
    if (!in)
      throw_input_error(file, "mesh/file name",
                        "cannot open the gmsh file '" + file_name + "'",
                        "an existing .msh file");
  }
}
} // namespace eunoe::core
