#pragma once
// Saffman-Mei shear-lift force, thesis Eq. 6.31-6.34 (MODELS.md: the factor is 1.61,
// Eq. 7.18's 1.161 is a misprint):
//   F_S   = 1.61 C d^2 sqrt(mu rho_f) |w_c|^(-1/2) [(u - v) x w_c],   w_c = curl u,
//   alpha = d |w_c| / (2 |u - v|),
//   C     = (1 - 0.3314 sqrt(alpha)) exp(-Re_p / 10) + 0.3314 sqrt(alpha),  Re_p <= 40,
//   C     = 0.0524 sqrt(alpha Re_p),                                          Re_p >  40,
// with Re_p = eps rho_f d |u - v| / mu (Eq. 6.23). For Re_p -> 0, C -> 1 and F_S is
// Saffman's (1965) 6.46 mu a^2 |u - v| sqrt(|w| / nu) with a = d/2; Mei's (1992) two
// branches meet at Re_p = 40 up to the small term (1 - 0.3314 sqrt(alpha)) e^-4.
//
// Per particle: saffman_mei_force() below (inline, allocation-free). Batch: the class
// SaffmanMeiLift (one virtual call per batch), created by create_lift_model("saffman").

#include <eunoe/closures/drag/particle_reynolds.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <cmath>
#include <memory>
#include <string>

namespace eunoe::closures
{
/// Mei's lift coefficient C(alpha, Re_p), Eq. 6.33.
inline double saffman_mei_coefficient(const double alpha, const double re) noexcept
{
  const double sa = std::sqrt(alpha);
  if (re <= 40.0)
    return (1.0 - 0.3314 * sa) * std::exp(-0.1 * re) + 0.3314 * sa;
  return 0.0524 * std::sqrt(alpha * re);
}

/// Saffman-Mei lift force on one particle from the slip u - v and the fluid vorticity
/// w_c = curl u at the particle. Zero when either vanishes.
inline dealii::Tensor<1, 3> saffman_mei_force(const dealii::Tensor<1, 3> &slip,
                                              const dealii::Tensor<1, 3> &vorticity,
                                              const double eps, const double d,
                                              const double rho_f, const double mu) noexcept
{
  const double s = slip.norm();
  const double w = vorticity.norm();
  if (s <= 0.0 || w <= 0.0)
    return dealii::Tensor<1, 3>();
  const double alpha = d * w / (2.0 * s);
  const double re = particle_reynolds(eps, s, d, rho_f, mu);
  const double c = saffman_mei_coefficient(alpha, re);
  return (1.61 * c * d * d * std::sqrt(mu * rho_f) / std::sqrt(w)) *
         dealii::cross_product_3d(slip, vorticity);
}

/// The lift interface: one virtual call per batch of particles on contiguous arrays.
class LiftModel
{
public:
  virtual ~LiftModel() = default;
  virtual std::string name() const = 0;
  /// force[i] on particle i from slip[i] = u - v, vorticity[i] = curl u, eps[i], d[i].
  virtual void
  compute_force(const dealii::ArrayView<const dealii::Tensor<1, 3>> &slip,
                const dealii::ArrayView<const dealii::Tensor<1, 3>> &vorticity,
                const dealii::ArrayView<const double> &eps,
                const dealii::ArrayView<const double> &d, double rho_f, double mu,
                const dealii::ArrayView<dealii::Tensor<1, 3>> &force) const = 0;
};

class SaffmanMeiLift final : public LiftModel
{
public:
  static constexpr const char *prm_name = "saffman";
  std::string name() const override { return prm_name; }
  void compute_force(const dealii::ArrayView<const dealii::Tensor<1, 3>> &slip,
                     const dealii::ArrayView<const dealii::Tensor<1, 3>> &vorticity,
                     const dealii::ArrayView<const double> &eps,
                     const dealii::ArrayView<const double> &d, double rho_f, double mu,
                     const dealii::ArrayView<dealii::Tensor<1, 3>> &force) const override;
};

/// "saffman" (Saffman-Mei); an unknown name throws an InputError naming @p file.
std::unique_ptr<LiftModel> create_lift_model(const std::string &name,
                                             const std::string &file = "<program>");

/// subsection cfd-dem, key `saffman lift force` (Lethe's name: true | false).
struct LiftParameters
{
  bool saffman_lift_force = false;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};
} // namespace eunoe::closures
