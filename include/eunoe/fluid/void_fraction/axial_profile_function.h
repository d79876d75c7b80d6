#pragma once
// eps(x) read from a file of lines 'x eps' (comments start with '#'): linear
// interpolation along the first coordinate (the axis of subdivided_cylinder), constant
// beyond the ends. Lets the fluid run with a measured or post-processed bed profile.

#include <deal.II/base/function.h>

#include <string>
#include <vector>

namespace eunoe::fluid
{
template <int dim>
class AxialProfileFunction : public dealii::Function<dim>
{
public:
  /// Reads @p file_name; bad content is an InputError naming @p parameter_file and @p key.
  AxialProfileFunction(const std::string &file_name, const std::string &parameter_file,
                       const std::string &key);
  double value(const dealii::Point<dim> &p,
               const unsigned int component = 0) const override;

private:
  std::vector<double> x_, eps_;
};
} // namespace eunoe::fluid
