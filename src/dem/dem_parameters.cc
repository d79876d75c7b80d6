#include <eunoe/core/input_error.h>
#include <eunoe/dem/dem_parameters.h>
#include <eunoe/dem/insertion/insertion.h>

namespace eunoe::dem
{
void DEMParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  prm.declare_entry("dimension", "3", dealii::Patterns::Integer(2, 3),
                    "space dimension; the DEM is three-dimensional (3)");
  core::SimulationControlParameters::declare_parameters(prm);
  core::RestartParameters::declare_parameters(prm);
  core::TimerParameters::declare_parameters(prm);
  core::MeshParameters::declare_parameters(prm);
  ModelParameters::declare_parameters(prm);
  LagrangianPhysicalProperties::declare_parameters(prm);
  InsertionParameters::declare_parameters(prm);
  FloatingWallParameters::declare_parameters(prm);
  prm.enter_subsection("mesh");
  prm.declare_entry(
      "particle walls", "mesh_faces",
      dealii::Patterns::Selection("mesh_faces|exact_cylinder"),
      "the DEM's walls: mesh_faces, the mesh's flat boundary faces (the column the fluid's "
      "Q1 cells fill; a coupled run needs it); exact_cylinder, the true cylinder of "
      "subdivided_cylinder / cylinder, which their polygon is inscribed in (a DEM-alone "
      "run compared with a code that uses an analytic cylinder)");
  prm.leave_subsection();
}

void DEMParameters::parse_parameters(dealii::ParameterHandler &prm, const std::string &file)
{
  parameter_file = file;
  if (prm.get_integer("dimension") != 3)
    core::throw_input_error(file, "dimension", "the DEM solver is three-dimensional", "3");
  simulation_control.parse_parameters(prm, file);
  restart.parse_parameters(prm, file);
  timer.parse_parameters(prm);
  mesh.parse_parameters(prm, file);
  model.parse_parameters(prm, file);
  physical_properties.parse_parameters(prm, file);
  insertion.parse_parameters(prm, file);
  count_fixed_particle_set(insertion, physical_properties, file);
  floating_walls.parse_parameters(prm, file);
  prm.enter_subsection("mesh");
  exact_cylinder_walls = prm.get("particle walls") == "exact_cylinder";
  prm.leave_subsection();
  if (exact_cylinder_walls &&
      !(mesh.type == "dealii" &&
        (mesh.grid_type == "subdivided_cylinder" || mesh.grid_type == "cylinder")))
    core::throw_input_error(file, "mesh/particle walls",
                            "exact_cylinder needs a cylinder mesh (grid type "
                            "subdivided_cylinder or cylinder)",
                            "mesh_faces");

  // Keys Lethe's files set that mean nothing here: accepted, and named in the summary.
  keys_without_effect.clear();
  if (mesh.expand_particle_wall_contact_search)
    keys_without_effect.push_back("mesh/expand particle-wall contact search (always on: "
                                  "a particle finds every face within its reach)");
  prm.enter_subsection("simulation control");
  if (prm.get_integer("subdivision") != 1)
    keys_without_effect.push_back("simulation control/subdivision (the output is one "
                                  "point per particle)");
  prm.leave_subsection();
}

std::string DEMParameters::summary_notes() const
{
  std::string out = "  particle-wall law    " +
                    std::string(model.particle_wall_method == "linear"
                                    ? "linear (spring-dashpot)"
                                    : "nonlinear: Hertz-Mindlin that always limits the "
                                      "overlap (hertz_mindlin_limit_overlap)") +
                    "\n";
  for (const auto &k : keys_without_effect)
    out += "  no effect here       " + k + "\n";
  return out;
}
} // namespace eunoe::dem
