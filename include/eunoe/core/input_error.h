#pragma once
// Bad input is reported as an InputError: the message names the file, the key and what is
// allowed. Applications catch it in run_application(), print it and exit with status 2,
// before any output has been written (doc/ARCHITECTURE.md, "Parameters").

#include <stdexcept>
#include <string>

namespace eunoe::core
{
class InputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Throws an InputError of the form "<file>: <key>: <problem> (allowed: <allowed>)".
[[noreturn]] void throw_input_error(const std::string &file, const std::string &key,
                                    const std::string &problem,
                                    const std::string &allowed = "");
} // namespace eunoe::core
