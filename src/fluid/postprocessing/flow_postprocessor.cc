#include <eunoe/fluid/postprocessing/flow_postprocessor.h>

namespace eunoe::fluid
{
using namespace dealii;

template <int dim>
void FlowPostprocessor<dim>::evaluate_vector_field(
    const DataPostprocessorInputs::Vector<dim> &inputs,
    std::vector<Vector<double>> &outputs) const
{
  for (unsigned int q = 0; q < inputs.solution_values.size(); ++q)
  {
    const auto &v = inputs.solution_values[q];
    const auto &g = inputs.solution_gradients[q];
    for (unsigned int d = 0; d < dim; ++d)
      outputs[q](d) = v(d);
    outputs[q](dim) = density_ * v(dim);
    if constexpr (dim == 2)
      outputs[q](dim + 1) = g[1][0] - g[0][1];
    else
    {
      outputs[q](dim + 1) = g[2][1] - g[1][2];
      outputs[q](dim + 2) = g[0][2] - g[2][0];
      outputs[q](dim + 3) = g[1][0] - g[0][1];
    }
  }
}

template <int dim>
std::vector<std::string> FlowPostprocessor<dim>::get_names() const
{
  std::vector<std::string> names(dim, "velocity");
  names.emplace_back("pressure");
  for (unsigned int d = 0; d < (dim == 2 ? 1 : 3); ++d)
    names.emplace_back("vorticity");
  return names;
}

template <int dim>
std::vector<DataComponentInterpretation::DataComponentInterpretation>
FlowPostprocessor<dim>::get_data_component_interpretation() const
{
  using I = DataComponentInterpretation::DataComponentInterpretation;
  std::vector<I> out(dim, DataComponentInterpretation::component_is_part_of_vector);
  out.push_back(DataComponentInterpretation::component_is_scalar);
  const I w = dim == 2 ? DataComponentInterpretation::component_is_scalar
                       : DataComponentInterpretation::component_is_part_of_vector;
  for (unsigned int d = 0; d < (dim == 2 ? 1 : 3); ++d)
    out.push_back(w);
  return out;
}

template <int dim>
UpdateFlags FlowPostprocessor<dim>::get_needed_update_flags() const
{
  return update_values | update_gradients;
}

template class FlowPostprocessor<2>;
template class FlowPostprocessor<3>;
} // namespace eunoe::fluid
