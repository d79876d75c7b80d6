#include <eunoe/core/input_error.h>
#include <eunoe/dem/parameters/model_parameters.h>

namespace eunoe::dem
{
void ModelParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("model parameters");
  prm.enter_subsection("contact detection");
  prm.declare_entry("contact detection method", "dynamic",
                    Patterns::Selection("dynamic|constant"),
                    "dynamic: rebuild the neighbour lists when a particle has moved half "
                    "the skin; constant: every 'frequency' steps");
  prm.declare_entry("frequency", "20", Patterns::Integer(1),
                    "constant method: steps between neighbour-list rebuilds");
  prm.declare_entry("neighborhood threshold", "1.3", Patterns::Double(1.0, 10.0),
                    "search radius / largest diameter (> 1); the skin is (threshold - 1) "
                    "* d_max");
  prm.leave_subsection();
  prm.enter_subsection("load balancing");
  prm.declare_entry("load balance method", "none",
                    Patterns::Selection("none|once|frequent|dynamic"),
                    "repartition the ranks' slabs by particle count");
  prm.declare_entry("step", "0", Patterns::Integer(0), "once: at this step");
  prm.declare_entry("frequency", "100000", Patterns::Integer(1), "frequent: every N steps");
  prm.declare_entry("threshold", "0.5", Patterns::Double(0),
                    "dynamic: rebalance when max/mean particles per rank - 1 exceeds it");
  prm.declare_entry("dynamic check frequency", "10000", Patterns::Integer(1),
                    "dynamic: steps between imbalance checks");
  prm.leave_subsection();
  prm.declare_entry(
      "particle particle contact force method", "hertz_mindlin_limit_overlap",
      Patterns::Selection("hertz_mindlin_limit_overlap|hertz_mindlin_limit_force|linear"),
      "particle-particle contact law (MODELS.md, thesis 2.1.1.2)");
  prm.declare_entry(
      "particle wall contact force method", "nonlinear",
      Patterns::Selection("nonlinear|linear|hertz_mindlin_limit_overlap|"
                          "hertz_mindlin_limit_force"),
      "particle-wall law: nonlinear (Hertz-Mindlin, always limits the overlap; also "
      "named hertz_mindlin_limit_overlap) or linear (spring-dashpot); "
      "hertz_mindlin_limit_force is refused: the wall law has no force-limited form");
  prm.declare_entry("integration method", "velocity_verlet",
                    Patterns::Selection("velocity_verlet|explicit_euler"),
                    "thesis Eq. 2.66 (velocity Verlet) or 2.65 (explicit Euler)");
  prm.declare_entry("rolling resistance torque method", "constant_resistance",
                    Patterns::Selection("constant_resistance|viscous_resistance|"
                                        "no_resistance|constant|viscous|none"),
                    "rolling resistance (MODELS.md): constant, viscous or none");
  prm.leave_subsection();
}

void ModelParameters::parse_parameters(dealii::ParameterHandler &prm,
                                       const std::string &file)
{
  prm.enter_subsection("model parameters");
  prm.enter_subsection("contact detection");
  contact_detection.method = prm.get("contact detection method");
  contact_detection.frequency = prm.get_integer("frequency");
  contact_detection.neighborhood_threshold = prm.get_double("neighborhood threshold");
  prm.leave_subsection();
  prm.enter_subsection("load balancing");
  load_balancing.method = prm.get("load balance method");
  load_balancing.step = prm.get_integer("step");
  load_balancing.frequency = prm.get_integer("frequency");
  load_balancing.threshold = prm.get_double("threshold");
  load_balancing.dynamic_check_frequency = prm.get_integer("dynamic check frequency");
  prm.leave_subsection();
  particle_particle_method = prm.get("particle particle contact force method");
  particle_wall_method = prm.get("particle wall contact force method");
  // The particle-particle names, where they mean a wall law Eunoe has.
  if (particle_wall_method == "hertz_mindlin_limit_overlap")
    particle_wall_method = "nonlinear";
  if (particle_wall_method == "hertz_mindlin_limit_force")
    core::throw_input_error(file, "model parameters/particle wall contact force method",
                            "the particle-wall law always limits the overlap; a "
                            "force-limited wall law (hertz_mindlin_limit_force) is not "
                            "implemented",
                            "nonlinear (= hertz_mindlin_limit_overlap), linear");
  integration_method = prm.get("integration method");
  std::string r = prm.get("rolling resistance torque method");
  if (r == "constant_resistance")
    r = "constant";
  else if (r == "viscous_resistance")
    r = "viscous";
  else if (r == "no_resistance")
    r = "none";
  rolling_resistance_method = r;
  prm.leave_subsection();
}
} // namespace eunoe::dem
