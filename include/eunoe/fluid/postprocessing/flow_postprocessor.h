#pragma once
// The point data of the .vtu output: velocity (m/s), pressure (Pa: rho_f times the
// solved kinematic pressure) and vorticity (curl u, 1/s; a scalar in 2D).

#include <deal.II/numerics/data_postprocessor.h>

namespace eunoe::fluid
{
template <int dim>
class FlowPostprocessor : public dealii::DataPostprocessor<dim>
{
public:
  explicit FlowPostprocessor(double density) : density_(density) {}
  void evaluate_vector_field(const dealii::DataPostprocessorInputs::Vector<dim> &inputs,
                             std::vector<dealii::Vector<double>> &outputs) const override;
  std::vector<std::string> get_names() const override;
  std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation>
  get_data_component_interpretation() const override;
  dealii::UpdateFlags get_needed_update_flags() const override;

private:
  double density_;
};
} // namespace eunoe::fluid
