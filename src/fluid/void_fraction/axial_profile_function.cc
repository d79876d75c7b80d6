#include <eunoe/core/input_error.h>
#include <eunoe/fluid/void_fraction/axial_profile_function.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace eunoe::fluid
{
template <int dim>
AxialProfileFunction<dim>::AxialProfileFunction(const std::string &file_name,
                                                const std::string &parameter_file,
                                                const std::string &key)
{
  std::ifstream in(file_name);
  if (!in)
    core::throw_input_error(parameter_file, key, "cannot open '" + file_name + "'",
                            "a readable file of lines 'x eps'");
  std::string line;
  unsigned int n = 0;
  while (std::getline(in, line))
  {
    ++n;
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#')
      continue;
    std::istringstream ss(line);
    double x, e;
    if (!(ss >> x >> e) || !(e > 0 && e <= 1) || (!x_.empty() && !(x > x_.back())))
      core::throw_input_error(parameter_file, key,
                              "'" + file_name + "' line " + std::to_string(n) + ": '" +
                                  line + "'",
                              "lines 'x eps' with x increasing and 0 < eps <= 1");
    x_.push_back(x);
    eps_.push_back(e);
  }
  if (x_.empty())
    core::throw_input_error(parameter_file, key, "'" + file_name + "' has no data",
                            "lines 'x eps'");
}

template <int dim>
double AxialProfileFunction<dim>::value(const dealii::Point<dim> &p,
                                        const unsigned int) const
{
  const double x = p[0];
  if (x <= x_.front())
    return eps_.front();
  if (x >= x_.back())
    return eps_.back();
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t i = it - x_.begin();
  const double w = (x - x_[i - 1]) / (x_[i] - x_[i - 1]);
  return (1 - w) * eps_[i - 1] + w * eps_[i];
}

template class AxialProfileFunction<2>;
template class AxialProfileFunction<3>;
} // namespace eunoe::fluid
