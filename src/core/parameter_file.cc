#include <eunoe/core/input_error.h>
#include <eunoe/core/parameter_file.h>

#include <deal.II/base/exceptions.h>

#include <fstream>
#include <sstream>

namespace eunoe::core
{
namespace
{
std::string last_file = "<none>";

// deal.II exceptions carry a long header (source line, function); a user needs only the
// "additional information" part, which names the line, the entry and its pattern.
std::string user_message(const dealii::ExceptionBase &e)
{
  std::ostringstream os;
  e.print_info(os);
  // One line: deal.II spreads the entry, its value and the pattern over several.
  std::string out;
  for (const char c : os.str())
  {
    const bool space = c == ' ' || c == '\n' || c == '\t';
    if (space && (out.empty() || out.back() == ' '))
      continue;
    out += space ? ' ' : c;
  }
  while (!out.empty() && out.back() == ' ')
    out.pop_back();
  return out;
}
} // namespace

void parse_parameter_file(dealii::ParameterHandler &prm, const std::string &filename)
{
  last_file = filename;
  std::ifstream in(filename);
  if (!in)
    throw InputError(filename + ": cannot open the parameter file (does it exist?)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  parse_parameter_string(prm, buffer.str(), filename);
}

void parse_parameter_string(dealii::ParameterHandler &prm, const std::string &text,
                            const std::string &name)
{
  try
  {
    std::istringstream is(text);
    prm.parse_input(is, name, "", false);
  }
  catch (const dealii::ExceptionBase &e)
  {
    std::string msg = user_message(e);
    // deal.II names the unknown key but not what is allowed instead.
    if (msg.find("No entry with name") != std::string::npos ||
        msg.find("no subsection") != std::string::npos ||
        msg.find("There is no subsection") != std::string::npos)
      msg += " (allowed: the sections and keys that --print-parameters lists)";
    throw InputError(name + ": " + msg);
  }
}

const std::string &current_parameter_file()
{
  return last_file;
}
} // namespace eunoe::core
