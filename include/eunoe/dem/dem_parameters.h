#pragma once
// Every parameter section eunoe-particles reads, declared and parsed together.

#include <eunoe/core/mesh_parameters.h>
#include <eunoe/core/simulation_control.h>
#include <eunoe/dem/parameters/floating_wall_parameters.h>
#include <eunoe/dem/parameters/insertion_parameters.h>
#include <eunoe/dem/parameters/lagrangian_physical_properties.h>
#include <eunoe/dem/parameters/model_parameters.h>

#include <string>
#include <vector>

namespace eunoe::dem
{
struct DEMParameters
{
  std::string parameter_file;
  core::SimulationControlParameters simulation_control;
  core::RestartParameters restart;
  core::TimerParameters timer;
  core::MeshParameters mesh;
  ModelParameters model;
  LagrangianPhysicalProperties physical_properties;
  InsertionParameters insertion;
  FloatingWallParameters floating_walls;
  /// mesh/particle walls = exact_cylinder: the hull of subdivided_cylinder / cylinder is
  /// the exact cylinder, not the mesh's flat faces (the default, the fluid's column).
  bool exact_cylinder_walls = false;
  /// The key under which a checkpoint whose particles lie across the walls is refused
  /// (the coupling reads the DEM's checkpoint through void fraction/dem file name).
  std::string checkpoint_key = "restart/filename";
  /// Keys set in the file that Eunoe accepts for Lethe's sake but that change nothing.
  std::vector<std::string> keys_without_effect;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
  /// Lines of the start-up summary: what the particle-wall law does, keys without effect.
  std::string summary_notes() const;
};
} // namespace eunoe::dem
