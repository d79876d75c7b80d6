#include <eunoe/core/input_error.h>
#include <eunoe/fluid/parameters/void_fraction_parameters.h>

#include <fstream>

namespace eunoe::fluid
{
void VoidFractionParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("void fraction");
  prm.declare_entry("mode", "function",
                    Patterns::Selection("function|file|pcm|qcm|satellite|spm"),
                    "function or file (eunoe-fluid); pcm, qcm, satellite, spm come from "
                    "particles (coupling)");
  prm.declare_entry("file name", "", Patterns::Anything(),
                    "mode file: an axial profile, lines 'x eps' ('#' comments), linearly "
                    "interpolated along x and constant beyond its ends");
  prm.enter_subsection("function");
  FunctionEntry::declare_parameters(prm, "1");
  prm.leave_subsection();
  prm.leave_subsection();
}

void VoidFractionParameters::parse_parameters(dealii::ParameterHandler &prm,
                                              const std::string &file)
{
  prm.enter_subsection("void fraction");
  mode = prm.get("mode");
  file_name = prm.get("file name");
  prm.enter_subsection("function");
  function.parse_parameters(prm);
  prm.leave_subsection();
  prm.leave_subsection();
  if (mode == "file" && !std::ifstream(file_name))
    core::throw_input_error(file, "void fraction/file name",
                            "cannot open '" + file_name + "'",
                            "a readable file of lines 'x eps'");
}
} // namespace eunoe::fluid
