#pragma once
// subsection simulation control (Lethe names): the time loop's parameters, shared by the
// DEM (eunoe-particles), the fluid (eunoe-fluid) and the coupling.

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::core
{
struct SimulationControlParameters
{
  std::string method = "bdf1"; ///< fluid time integration: steady | bdf1 | bdf2
  double time_step = 1e-5;
  double time_end = 1.0;
  unsigned int log_frequency = 1000;    ///< time steps between progress lines
  unsigned int output_frequency = 1000; ///< time steps between outputs (0: none)
  std::string output_path = "./output/";
  std::string output_name = "out";
  bool output_boundaries = true;
  unsigned int number_mesh_adapt = 0;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};

/// subsection restart (Lethe names).
struct RestartParameters
{
  bool checkpoint = false;       ///< write checkpoints
  unsigned int frequency = 1000; ///< time steps between checkpoints
  bool restart = false;          ///< start from the checkpoint 'filename'
  std::string filename = "restart";

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};

/// subsection timer: none | iteration | end (when to print the timing table).
struct TimerParameters
{
  std::string type = "none";
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};
} // namespace eunoe::core
