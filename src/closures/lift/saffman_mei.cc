#include <eunoe/closures/lift/saffman_mei.h>
#include <eunoe/core/input_error.h>

namespace eunoe::closures
{
void SaffmanMeiLift::compute_force(
    const dealii::ArrayView<const dealii::Tensor<1, 3>> &slip,
    const dealii::ArrayView<const dealii::Tensor<1, 3>> &vorticity,
    const dealii::ArrayView<const double> &eps, const dealii::ArrayView<const double> &d,
    const double rho_f, const double mu,
    const dealii::ArrayView<dealii::Tensor<1, 3>> &force) const
{
  const std::size_t n = force.size();
  for (std::size_t i = 0; i < n; ++i)
    force[i] = saffman_mei_force(slip[i], vorticity[i], eps[i], d[i], rho_f, mu);
}

std::unique_ptr<LiftModel> create_lift_model(const std::string &name,
                                             const std::string &file)
{
  if (name == SaffmanMeiLift::prm_name)
    return std::make_unique<SaffmanMeiLift>();
  core::throw_input_error(file, "lift model", "unknown lift model '" + name + "'",
                          SaffmanMeiLift::prm_name);
}

void LiftParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  prm.declare_entry("saffman lift force", "false", dealii::Patterns::Bool(),
                    "Saffman-Mei shear-lift force on the particles (thesis Eq. 6.31-6.34)");
}

void LiftParameters::parse_parameters(dealii::ParameterHandler &prm)
{
  saffman_lift_force = prm.get_bool("saffman lift force");
}
} // namespace eunoe::closures
