#include <eunoe/core/input_error.h>

namespace eunoe::core
{
void throw_input_error(const std::string &file, const std::string &key,
                       const std::string &problem, const std::string &allowed)
{
  std::string msg = file + ": '" + key + "': " + problem;
  if (!allowed.empty())
    msg += " (allowed: " + allowed + ")";
  throw InputError(msg);
}
} // namespace eunoe::core
