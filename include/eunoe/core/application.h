#pragma once
// The common command line of every eunoe-* program:
//   eunoe-X case.prm             run the case
//   eunoe-X --print-parameters   write a complete, commented parameter file of defaults
//   eunoe-X --help
// run_application() owns MPI initialisation and turns errors into messages and exit codes:
// 0 success, 1 runtime failure, 2 bad input or usage (nothing written).

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <string>

namespace eunoe::core
{
struct Application
{
  std::string name;        ///< e.g. "eunoe-particles"
  std::string description; ///< one line for --help
  /// Declares every section and key the program reads.
  std::function<void(dealii::ParameterHandler &)> declare_parameters;
  /// Runs the case; @p prm has been parsed from @p parameter_file.
  std::function<void(dealii::ParameterHandler &prm, const std::string &parameter_file)> run;
};

int run_application(int argc, char **argv, const Application &app);
} // namespace eunoe::core
