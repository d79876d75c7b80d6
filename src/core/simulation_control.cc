#include <eunoe/core/input_error.h>
#include <eunoe/core/simulation_control.h>

namespace eunoe::core
{
void SimulationControlParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("simulation control");
  prm.declare_entry("method", "bdf1", Patterns::Selection("steady|bdf1|bdf2"),
                    "time integration of the fluid");
  prm.declare_entry("time step", "1e-5",
                    Patterns::Double(0, Patterns::Double::max_double_value),
                    "time step (s); must be > 0");
  prm.declare_entry("time end", "1",
                    Patterns::Double(0, Patterns::Double::max_double_value),
                    "end time (s)");
  prm.declare_entry("log frequency", "1000", Patterns::Integer(1),
                    "time steps between progress lines");
  prm.declare_entry("output frequency", "1000", Patterns::Integer(0),
                    "time steps between outputs; 0 writes none");
  prm.declare_entry("output path", "./output/", Patterns::Anything(), "output folder");
  prm.declare_entry("output name", "out", Patterns::Anything(), "prefix of output files");
  prm.declare_entry("output boundaries", "true", Patterns::Bool(),
                    "write the mesh boundary once (a .vtu) with the output");
  prm.declare_entry("number mesh adapt", "0", Patterns::Integer(0),
                    "mesh adaptations (only 0 is supported)");
  prm.declare_entry("subdivision", "1", Patterns::Integer(1), "output subdivision");
  prm.leave_subsection();
}

void SimulationControlParameters::parse_parameters(dealii::ParameterHandler &prm,
                                                   const std::string &file)
{
  prm.enter_subsection("simulation control");
  method = prm.get("method");
  time_step = prm.get_double("time step");
  time_end = prm.get_double("time end");
  log_frequency = prm.get_integer("log frequency");
  output_frequency = prm.get_integer("output frequency");
  output_path = prm.get("output path");
  output_name = prm.get("output name");
  output_boundaries = prm.get_bool("output boundaries");
  number_mesh_adapt = prm.get_integer("number mesh adapt");
  prm.leave_subsection();
  if (!(time_step > 0))
    throw_input_error(file, "simulation control/time step", "must be positive", "> 0");
  if (number_mesh_adapt != 0)
    throw_input_error(file, "simulation control/number mesh adapt",
                      "mesh adaptation is not supported", "0");
  if (!output_path.empty() && output_path.back() != '/')
    output_path += '/';
}

void RestartParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("restart");
  prm.declare_entry("checkpoint", "false", Patterns::Bool(), "write checkpoints");
  prm.declare_entry("frequency", "1000", Patterns::Integer(1),
                    "time steps between checkpoints");
  prm.declare_entry("restart", "false", Patterns::Bool(),
                    "start from the checkpoint named by 'filename'");
  prm.declare_entry("filename", "restart", Patterns::Anything(),
                    "checkpoint prefix, in the output path");
  prm.leave_subsection();
}

void RestartParameters::parse_parameters(dealii::ParameterHandler &prm, const std::string &)
{
  prm.enter_subsection("restart");
  checkpoint = prm.get_bool("checkpoint");
  frequency = prm.get_integer("frequency");
  restart = prm.get_bool("restart");
  filename = prm.get("filename");
  prm.leave_subsection();
}

void TimerParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("timer");
  prm.declare_entry("type", "none", dealii::Patterns::Selection("none|iteration|end"),
                    "when to print the timing table");
  prm.leave_subsection();
}

void TimerParameters::parse_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("timer");
  type = prm.get("type");
  prm.leave_subsection();
}
} // namespace eunoe::core
