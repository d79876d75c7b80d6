#pragma once
// A manufactured solution of the VANS equations on [0, 1]^2 (tests only):
//   u = f(t) (sin^2(pi x) sin(2 pi y), -sin(2 pi x) sin^2(pi y))   (div u = 0)
//   p = f(t) cos(pi x) cos(pi y)                                    (kinematic)
//   eps = 0.7 + 0.2 g(t) sin(pi x + 0.3) cos(pi y)   (or 1 for Navier-Stokes)
// with f = 1 + t, g = 1 + t/2 when transient (linear in t: BDF1 and BDF2 are exact in
// time, so the measured error is the spatial one). The source is the strong residual of
// the exact fields in the form the solver discretises (doc/fluid.md):
//   model A: eps (u_t + (u.grad) u) + eps grad p - div(eps nu grad u) - s = 0
//   model B: eps (u_t + (u.grad) u) + grad p - nu lap u - s = 0
//   continuity: eps_t + div(eps u) - s_mass = 0.

#include <deal.II/base/function.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/vector.h>

#include <cmath>

namespace eunoe::fluid::test
{
struct ManufacturedFlow
{
  double nu = 0.1;
  bool model_a = true;
  bool vans = true;
  bool transient = false;

  struct Fields
  {
    dealii::Tensor<1, 2> u, lap_u, u_t, grad_p, grad_eps;
    dealii::Tensor<2, 2> grad_u;
    double p = 0, eps = 1, eps_t = 0;
  };

  Fields at(const dealii::Point<2> &pt, const double t) const
  {
    const double x = pt[0], y = pt[1], pi = M_PI;
    const double f = transient ? 1 + t : 1., df = transient ? 1. : 0.;
    const double g = transient ? 1 + 0.5 * t : 1., dg = transient ? 0.5 : 0.;
    const double sx = std::sin(pi * x), sy = std::sin(pi * y);
    const double s2x = std::sin(2 * pi * x), s2y = std::sin(2 * pi * y);
    const double c2x = std::cos(2 * pi * x), c2y = std::cos(2 * pi * y);
    Fields F;
    const double u1 = sx * sx * s2y, u2 = -s2x * sy * sy;
    F.u[0] = f * u1;
    F.u[1] = f * u2;
    F.u_t[0] = df * u1;
    F.u_t[1] = df * u2;
    F.grad_u[0][0] = f * pi * s2x * s2y;
    F.grad_u[0][1] = f * 2 * pi * sx * sx * c2y;
    F.grad_u[1][0] = -f * 2 * pi * c2x * sy * sy;
    F.grad_u[1][1] = -f * pi * s2x * s2y;
    F.lap_u[0] = f * (2 * pi * pi * c2x * s2y - 4 * pi * pi * sx * sx * s2y);
    F.lap_u[1] = f * (4 * pi * pi * s2x * sy * sy - 2 * pi * pi * s2x * c2y);
    F.p = f * std::cos(pi * x) * std::cos(pi * y);
    F.grad_p[0] = -f * pi * sx * std::cos(pi * y);
    F.grad_p[1] = -f * pi * std::cos(pi * x) * sy;
    if (vans)
    {
      const double a = std::sin(pi * x + 0.3), b = std::cos(pi * y);
      F.eps = 0.7 + 0.2 * g * a * b;
      F.eps_t = 0.2 * dg * a * b;
      F.grad_eps[0] = 0.2 * g * pi * std::cos(pi * x + 0.3) * b;
      F.grad_eps[1] = -0.2 * g * pi * a * sy;
    }
    return F;
  }

  /// Momentum source (components 0, 1) and mass source (component 2).
  dealii::Vector<double> source(const dealii::Point<2> &pt, const double t) const
  {
    const Fields F = at(pt, t);
    dealii::Tensor<1, 2> r = F.eps * (F.u_t + F.grad_u * F.u);
    if (model_a)
      r += F.eps * F.grad_p - F.eps * nu * F.lap_u - nu * (F.grad_u * F.grad_eps);
    else
      r += F.grad_p - nu * F.lap_u;
    dealii::Vector<double> s(3);
    s[0] = r[0];
    s[1] = r[1];
    s[2] = F.eps_t + F.eps * trace(F.grad_u) + F.u * F.grad_eps;
    return s;
  }
};

/// Selects one part of ManufacturedFlow as a deal.II function.
class ManufacturedFunction : public dealii::Function<2>
{
public:
  enum class Part
  {
    solution,
    source,
    void_fraction,
    velocity
  };
  ManufacturedFunction(const ManufacturedFlow &flow, Part part)
      : dealii::Function<2>(part == Part::void_fraction ? 1
                            : part == Part::velocity    ? 2
                                                        : 3),
        flow_(flow), part_(part)
  {
  }
  void vector_value(const dealii::Point<2> &p, dealii::Vector<double> &v) const override
  {
    if (part_ == Part::source)
    {
      v = flow_.source(p, this->get_time());
      return;
    }
    const auto F = flow_.at(p, this->get_time());
    if (part_ == Part::void_fraction)
    {
      v[0] = F.eps;
      return;
    }
    v[0] = F.u[0];
    v[1] = F.u[1];
    if (part_ == Part::solution)
      v[2] = F.p;
  }
  double value(const dealii::Point<2> &p, const unsigned int c) const override
  {
    dealii::Vector<double> v(this->n_components);
    vector_value(p, v);
    return v[c];
  }

private:
  ManufacturedFlow flow_;
  Part part_;
};
} // namespace eunoe::fluid::test
