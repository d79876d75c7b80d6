#pragma once
// A manufactured solution of the VANS equations on [0, 1]^2 (tests only):
//   u = f(t) (sin^2(pi x) sin(2 pi y), -sin(2 pi x) sin^2(pi y))   (div u = 0)
//   p = f(t) cos(pi x) cos(pi y)                                    (kinematic)
//   eps = 0.7 + 0.2 g(t) sin(pi x + 0.3) cos(pi y)   (or 1 for Navier-Stokes)
// or, with `polynomial` (time convergence test), a flow in the Q2 space, which Q2-Q2
// elements represent exactly, so that only the time discretisation errs:
//   u = f(t) (2 x^2 y + x/2, -2 x y^2 - y/2), p = f(t) (x y - 1/4),
//   eps = 0.7 + 0.2 g(t) (x + y) / 2.
// Time factors: f = g = 1 (steady); f = 1 + t, g = 1 + t/2 (linear in t: BDF1 and BDF2
// are exact in time, so the measured error is the spatial one); or, for the time
// convergence test, f = 1 + sin(2 t) / 2, g = 1 + sin(3 t) / 4 (nonlinear in t).
// The fields and the source terms (momentum per unit mass, mass source) come from
// manufactured_flow_generated.h, which generate_manufactured_flow.py derives with sympy
// from the model equations (MODELS.md), independently of the solver's code:
//   model A: eps (u_t + (u.grad) u) + eps grad p - eps nu lap u - s = 0
//   model B: eps (u_t + (u.grad) u) + grad p - nu lap u - s = 0
//   continuity: eps_t + div(eps u) - s_mass = 0.

#include "manufactured_flow_generated.h"

#include <deal.II/base/function.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <cmath>

namespace eunoe::fluid::test
{
struct ManufacturedFlow
{
  enum class Time
  {
    constant,
    linear,
    nonlinear
  };
  double nu = 0.1;
  bool model_a = true;
  bool vans = true;
  bool transient = false; ///< linear time factors (unless `time` is set to nonlinear)
  Time time = Time::constant;
  bool polynomial = false; ///< the flow in the Q2 space instead of the trigonometric one

  struct Fields
  {
    dealii::Tensor<1, 2> u;
    double p = 0, eps = 1;
  };

  /// f, df/dt, g, dg/dt at @p t.
  std::array<double, 4> time_factors(const double t) const
  {
    const Time shape = time == Time::constant && transient ? Time::linear : time;
    if (shape == Time::linear)
      return {{1 + t, 1., 1 + 0.5 * t, 0.5}};
    if (shape == Time::nonlinear)
      return {{1 + 0.5 * std::sin(2 * t), std::cos(2 * t), 1 + 0.25 * std::sin(3 * t),
               0.75 * std::cos(3 * t)}};
    return {{1., 0., 1., 0.}};
  }

  Fields at(const dealii::Point<2> &pt, const double t) const
  {
    const auto tf = time_factors(t);
    double v[4];
    const double e0 = vans ? 0.7 : 1., e1 = vans ? 0.2 : 0.;
    if (polynomial)
      generated::exact_fields_polynomial(pt[0], pt[1], tf[0], tf[2], e0, e1, v);
    else
      generated::exact_fields(pt[0], pt[1], tf[0], tf[2], e0, e1, v);
    Fields F;
    F.u[0] = v[0];
    F.u[1] = v[1];
    F.p = v[2];
    F.eps = v[3];
    return F;
  }

  /// Momentum source (components 0, 1) and mass source (component 2).
  dealii::Vector<double> source(const dealii::Point<2> &pt, const double t) const
  {
    const auto tf = time_factors(t);
    const double e0 = vans ? 0.7 : 1., e1 = vans ? 0.2 : 0.;
    double v[3];
    const auto source =
        polynomial ? (model_a ? generated::source_model_a_polynomial
                              : generated::source_model_b_polynomial)
                   : (model_a ? generated::source_model_a : generated::source_model_b);
    source(pt[0], pt[1], tf[0], tf[1], tf[2], tf[3], e0, e1, nu, v);
    dealii::Vector<double> s(3);
    s[0] = v[0];
    s[1] = v[1];
    s[2] = v[2];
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
