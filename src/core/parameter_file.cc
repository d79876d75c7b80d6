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
  std::string s = os.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    s.pop_back();
  std::size_t b = s.find_first_not_of(" \n");
  return b == std::string::npos ? std::string() : s.substr(b);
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
    throw InputError(name + ": " + user_message(e));
  }
}

const std::string &current_parameter_file()
{
  return last_file;
}
} // namespace eunoe::core
