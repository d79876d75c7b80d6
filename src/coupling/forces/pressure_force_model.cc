#include <eunoe/coupling/forces/pressure_force_model.h>

#include <stdexcept>

namespace eunoe::coupling
{
using dealii::Tensor;

namespace
{
class CentrePointPressureForce final : public PressureForceModel
{
public:
  const char *name() const override { return "centre_point"; }
  void update(const ReplicatedVector &) override {}
  Tensor<1, 3> force(int, const Tensor<1, 3> &grad_p, const double V) const override
  {
    return -V * grad_p;
  }
};

class FilteredPressureForce final : public PressureForceModel
{
public:
  FilteredPressureForce(VoidFractionProjection &p, const double rho)
      : projection(p), rho_f(rho)
  {
  }
  const char *name() const override { return "filtered"; }
  void update(const ReplicatedVector &solution) override
  {
    projection.filter_pressure_gradient(solution, rho_f, cell_mean);
  }
  Tensor<1, 3> force(const int cell, const Tensor<1, 3> &, const double V) const override
  {
    const double *g = &cell_mean[3 * cell];
    Tensor<1, 3> f;
    for (unsigned int a = 0; a < 3; ++a)
      f[a] = -V * g[a];
    return f;
  }

private:
  VoidFractionProjection &projection;
  double rho_f;
  std::vector<double> cell_mean; ///< [table cell][3] <G_h>_K (Pa/m)
};
} // namespace

std::string pressure_force_model_selection()
{
  return "filtered|centre_point";
}

std::unique_ptr<PressureForceModel>
create_pressure_force_model(const std::string &name, VoidFractionProjection &projection,
                            const double rho_f)
{
  if (name == "filtered")
    return std::make_unique<FilteredPressureForce>(projection, rho_f);
  if (name == "centre_point")
    return std::make_unique<CentrePointPressureForce>();
  throw std::invalid_argument("unknown pressure force model '" + name + "'");
}
} // namespace eunoe::coupling
