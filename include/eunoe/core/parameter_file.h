#pragma once
// Reading a parameter file (Lethe's section and key names, deal.II ParameterHandler
// syntax) into a ParameterHandler whose entries have been declared by the models.

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace eunoe::core
{
/// Parses @p filename into @p prm. Any problem (missing file, unknown section or key,
/// value outside its pattern) becomes an InputError naming the file, line and key and
/// what the pattern allows.
void parse_parameter_file(dealii::ParameterHandler &prm, const std::string &filename);

/// Parses a parameter text given in memory (tests, --print-parameters round trips).
void parse_parameter_string(dealii::ParameterHandler &prm, const std::string &text,
                            const std::string &name = "<string>");

/// The file name the last parse_parameter_file() call read (for error messages of
/// checks made after parsing, e.g. a mesh file that does not exist).
const std::string &current_parameter_file();
} // namespace eunoe::core
