// The command-line form of eunoe-bed-expansion: options become the same parameter text
// that a .prm file holds, so that both go through one parser and one set of checks.
#include <eunoe/closures/bed_expansion/bed_expansion.h>
#include <eunoe/closures/bed_expansion/bed_expansion_parameters.h>
#include <eunoe/core/input_error.h>
#include <eunoe/core/parameter_file.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <iostream>
#include <map>
#include <sstream>

namespace eunoe::closures
{
namespace
{
const char *const source = "<command line>";

double option_number(const std::string &option, const std::string &value)
{
  try
  {
    std::size_t used = 0;
    const double v = std::stod(value, &used);
    if (used == value.size())
      return v;
  }
  catch (const std::exception &)
  {
  }
  core::throw_input_error(source, option, "'" + value + "' is not a number", "a number");
}
} // namespace

std::string bed_expansion_options_help()
{
  return "options (one particle; a .prm file can hold several):\n"
         "  --name TEXT                label of the particle\n"
         "  --diameter D               particle diameter (m)\n"
         "  --density RHO              particle density (kg/m3)\n"
         "  --terminal-velocity U0     measured terminal velocity (m/s); default: "
         "predicted\n"
         "  --temperature T            water at T C (thesis Eq. D.8-D.9; default 30)\n"
         "  --fluid-density RHO --viscosity MU   another liquid (kg/m3, Pa s)\n"
         "  --column-diameter D        column diameter (m, default 0.1)\n"
         "  --mass M                   bed mass (kg)\n"
         "  --flow-rates Q1,Q2,...     flow rates (L/min)\n"
         "  --velocities U1,U2,...     superficial velocities (m/s)\n"
         "  --gravity G                |g| (m/s2, default 9.81)\n"
         "  --output FILE              CSV file (default bed-expansion.csv)\n";
}

std::string command_line_to_parameters(const std::vector<std::string> &args)
{
  static const std::vector<std::string> known = {
      "--name",        "--diameter",      "--density",    "--terminal-velocity",
      "--temperature", "--fluid-density", "--viscosity",  "--column-diameter",
      "--mass",        "--flow-rates",    "--velocities", "--gravity",
      "--output"};
  std::map<std::string, std::string> opt;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    std::string a = args[i], v;
    const auto eq = a.find('=');
    if (eq != std::string::npos)
    {
      v = a.substr(eq + 1);
      a = a.substr(0, eq);
    }
    else
    {
      if (i + 1 >= args.size())
        core::throw_input_error(source, a, "the option has no value", "--option VALUE");
      v = args[++i];
    }
    bool ok = false;
    for (const auto &k : known)
      ok = ok || k == a;
    if (!ok)
      core::throw_input_error(source, a, "unknown option",
                              "--name --diameter --density --terminal-velocity "
                              "--temperature --fluid-density --viscosity --column-diameter "
                              "--mass --flow-rates --velocities --gravity --output");
    opt[a] = v;
  }
  for (const char *required : {"--diameter", "--density", "--mass"})
    if (!opt.count(required))
      core::throw_input_error(source, required, "missing", "see --help");
  if (!opt.count("--flow-rates") && !opt.count("--velocities"))
    core::throw_input_error(source, "--flow-rates", "give flow rates or velocities",
                            "--flow-rates Q1,Q2,... (L/min) or --velocities U1,... (m/s)");
  std::ostringstream prm;
  prm << "subsection physical properties\n  subsection fluid 0\n";
  if (opt.count("--fluid-density") || opt.count("--viscosity"))
  {
    if (!opt.count("--fluid-density") || !opt.count("--viscosity"))
      core::throw_input_error(source,
                              opt.count("--viscosity") ? "--fluid-density" : "--viscosity",
                              "a custom liquid needs both its density and its viscosity",
                              "--fluid-density RHO --viscosity MU");
    if (opt.count("--temperature"))
      core::throw_input_error(source, "--temperature",
                              "a temperature sets water; it cannot go with a custom liquid",
                              "--temperature, or --fluid-density with --viscosity");
    const double rho = option_number("--fluid-density", opt["--fluid-density"]);
    const double mu = option_number("--viscosity", opt["--viscosity"]);
    if (!(rho > 0.0))
      core::throw_input_error(source, "--fluid-density", "must be positive", "> 0");
    std::ostringstream nu;
    nu.precision(17);
    nu << mu / rho;
    prm << "    set liquid = custom\n    set density = " << opt["--fluid-density"]
        << "\n    set kinematic viscosity = " << nu.str() << "\n";
  }
  else
    prm << "    set liquid = water\n    set temperature = "
        << (opt.count("--temperature") ? opt["--temperature"] : "30") << "\n";
  prm << "  end\nend\nsubsection lagrangian physical properties\n";
  if (opt.count("--gravity"))
    prm << "  set gz = -" << opt["--gravity"] << "\n";
  prm << "  set number of particle types = 1\n  subsection particle type 0\n";
  if (opt.count("--name"))
    prm << "    set name = " << opt["--name"] << "\n";
  prm << "    set diameter = " << opt["--diameter"] << "\n"
      << "    set density particles = " << opt["--density"] << "\n"
      << "    set bed mass = " << opt["--mass"] << "\n";
  if (opt.count("--terminal-velocity"))
    prm << "    set terminal velocity = " << opt["--terminal-velocity"] << "\n";
  if (opt.count("--flow-rates"))
    prm << "    set flow rates = " << opt["--flow-rates"] << "\n";
  if (opt.count("--velocities"))
    prm << "    set superficial velocities = " << opt["--velocities"] << "\n";
  prm << "  end\nend\nsubsection bed expansion\n";
  if (opt.count("--column-diameter"))
    prm << "  set column diameter = " << opt["--column-diameter"] << "\n";
  if (opt.count("--output"))
    prm << "  set output file = " << opt["--output"] << "\n";
  prm << "end\n";
  return prm.str();
}

namespace
{
// Errors found after the options became parameters name the parameter; say the option.
std::string with_option_names(std::string msg)
{
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"particle type 0/diameter", "--diameter"},
      {"particle type 0/density particles", "--density"},
      {"particle type 0/terminal velocity", "--terminal-velocity"},
      {"particle type 0/bed mass", "--mass"},
      {"particle type 0/flow rates", "--flow-rates"},
      {"particle type 0/superficial velocities", "--velocities"},
      {"particle type 0/name", "--name"},
      {"fluid 0/temperature", "--temperature"},
      {"fluid 0/density", "--fluid-density"},
      {"fluid 0/kinematic viscosity", "--viscosity"},
      {"bed expansion/column diameter", "--column-diameter"},
      {"bed expansion/output file", "--output"},
      {"lagrangian physical properties/gz", "--gravity"}};
  for (const auto &k : keys)
  {
    const auto pos = msg.find(k.first + "'");
    if (pos != std::string::npos)
    {
      const auto start = msg.rfind('\'', pos);
      const auto end = pos + k.first.size() + 1;
      return msg.substr(0, start) + "'" + k.second + "'" + msg.substr(end);
    }
  }
  return msg;
}
} // namespace

int run_bed_expansion_command_line(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
  {
    const std::vector<std::string> args(argv + 1, argv + argc);
    dealii::ParameterHandler prm;
    BedExpansionParameters::declare_parameters(prm);
    core::parse_parameter_string(prm, command_line_to_parameters(args), source);
    run_bed_expansion(prm, source);
  }
  catch (const core::InputError &e)
  {
    std::cerr << "eunoe-bed-expansion: error: " << with_option_names(e.what()) << std::endl;
    return 2;
  }
  catch (const std::exception &e)
  {
    std::cerr << "eunoe-bed-expansion: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
} // namespace eunoe::closures
