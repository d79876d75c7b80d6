#pragma once
// The drag interface of the CFD-DEM coupling (thesis 2.1.3.3, 6.3.3; MODELS.md).
//
// Every law gives the momentum-exchange coefficient beta of ONE particle, so that the
// drag on it is F_d = beta (u - v), from
//   eps   fluid volume fraction at the particle (-),
//   slip  |u - v|, the interstitial slip speed (m/s),
//   d     particle diameter (m),
//   rho_f fluid density (kg/m3), mu fluid dynamic viscosity (Pa s).
// Re_p = eps rho_f d |u - v| / mu for every law (Eq. 6.23). Every law uses min(eps, 1)
// and throws std::domain_error (naming the law and the value) for eps <= 0; at zero slip
// beta is finite and continuous (Re_p floored where the law needs it;
// particle_reynolds.h).
//
// Two ways to call a law:
//  - inline, per particle: eunoe::closures::RongDrag::beta(eps, slip, d, rho_f, mu) (and
//    DiFeliceDrag, BeetstraDrag, GidaspowDrag, DallaValleDrag), pure and allocation-free,
//    for code that knows the law at compile time;
//  - through DragModel, chosen at run time by its prm name with create_drag_model(): ONE
//    virtual call per batch of particles (compute_beta on contiguous arrays), the loop
//    over particles inside being the inlined law. The coupling gathers eps and |u - v|
//    of the particles of a cell (or of a rank) into arrays and calls compute_beta once.
//
// A new law is one struct with `static constexpr const char *name` and
// `static double beta(eps, slip, d, rho_f, mu)` (eps through drag_void_fraction()), plus
// one line in
// src/closures/drag/drag_model_factory.cc.

#include <deal.II/base/array_view.h>
#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>
#include <vector>

namespace eunoe::closures
{
class DragModel
{
public:
  virtual ~DragModel() = default;

  /// The prm name of the law (rong, difelice, beetstra, gidaspow, gidaspow_lethe,
  /// dallavalle).
  virtual std::string name() const = 0;

  /// beta[i] for particle i from eps[i], slip[i] = |u_i - v_i| and diameter d[i]; all
  /// arrays have the same length. Nothing is allocated.
  virtual void compute_beta(const dealii::ArrayView<const double> &eps,
                            const dealii::ArrayView<const double> &slip,
                            const dealii::ArrayView<const double> &d, double rho_f,
                            double mu, const dealii::ArrayView<double> &beta) const = 0;

  /// The same for particles of one diameter.
  virtual void compute_beta(const dealii::ArrayView<const double> &eps,
                            const dealii::ArrayView<const double> &slip, double d,
                            double rho_f, double mu,
                            const dealii::ArrayView<double> &beta) const = 0;

  /// beta of one particle (a virtual call: for set-up code and tools, not hot loops).
  virtual double beta(double eps, double slip, double d, double rho_f, double mu) const = 0;

  /// Drag force magnitude beta |u - v| of one particle.
  double force(double eps, double slip, double d, double rho_f, double mu) const
  {
    return beta(eps, slip, d, rho_f, mu) * slip;
  }
};

/// Adapts a law struct (see above) to DragModel; the batch loops call Law::beta inline.
template <typename Law>
class DragModelFor final : public DragModel
{
public:
  std::string name() const override { return Law::name; }

  void compute_beta(const dealii::ArrayView<const double> &eps,
                    const dealii::ArrayView<const double> &slip,
                    const dealii::ArrayView<const double> &d, const double rho_f,
                    const double mu, const dealii::ArrayView<double> &beta) const override
  {
    const std::size_t n = beta.size();
    const double *e = eps.data(), *s = slip.data(), *dp = d.data();
    double *b = beta.data();
    for (std::size_t i = 0; i < n; ++i)
      b[i] = Law::beta(e[i], s[i], dp[i], rho_f, mu);
  }

  void compute_beta(const dealii::ArrayView<const double> &eps,
                    const dealii::ArrayView<const double> &slip, const double d,
                    const double rho_f, const double mu,
                    const dealii::ArrayView<double> &beta) const override
  {
    const std::size_t n = beta.size();
    const double *e = eps.data(), *s = slip.data();
    double *b = beta.data();
    for (std::size_t i = 0; i < n; ++i)
      b[i] = Law::beta(e[i], s[i], d, rho_f, mu);
  }

  double beta(const double eps, const double slip, const double d, const double rho_f,
              const double mu) const override
  {
    return Law::beta(eps, slip, d, rho_f, mu);
  }
};

/// The prm names of the registered drag laws, in registration order.
const std::vector<std::string> &drag_model_names();

/// "rong|difelice|beetstra|gidaspow|gidaspow_lethe|dallavalle" (a deal.II Selection
/// pattern).
std::string drag_model_selection();

/// Creates the law registered as @p name; an unknown name throws an InputError naming
/// @p file, the key 'drag model' and the allowed names.
std::unique_ptr<DragModel> create_drag_model(const std::string &name,
                                             const std::string &file = "<program>");

/// subsection cfd-dem, key `drag model` (Lethe's name and values).
struct DragParameters
{
  std::string drag_model = "rong";

  /// Declares `drag model` in the current subsection (the caller enters cfd-dem).
  static void declare_parameters(dealii::ParameterHandler &prm);
  /// Reads `drag model` from the current subsection.
  void parse_parameters(dealii::ParameterHandler &prm, const std::string &file);
};
} // namespace eunoe::closures
