#pragma once
// A head-on collision at 1 m/s of the spheres of tests/dem/reference/liggghts/ (d = 3.09
// mm, rho = 3586 kg/m3, Y = 1e7 Pa, nu = 0.3, mu = 0.1), particle-particle (two spheres at
// +-0.5 m/s) or particle-wall (one sphere at 1 m/s onto the mesh plane x = 0), no gravity.

#include "dem_test_tools.h"

namespace eunoe::dem::testing
{
struct CollisionResult
{
  double approach_speed = 1.0;
  double rebound_speed = 0;    ///< relative separation speed after the contact
  double contact_duration = 0; ///< time with positive overlap
  double max_overlap = 0;
  double energy_before = 0, energy_after = 0; ///< kinetic energy (J)
};

inline CollisionResult run_collision(bool with_wall, double e, double dt,
                                     const std::string &law = "hertz_mindlin_limit_overlap")
{
  const double d = 3.09e-3, r = 0.5 * d, gap = 1e-4;
  std::string text = "subsection simulation control\n  set time step = " + num(dt) +
                     "\n  set time end = 2e-3\n  set log frequency = 1000000\n"
                     "  set output frequency = 0\n  set output boundaries = false\n"
                     "  set output path = ./output-collision/\nend\n";
  text +=
      "subsection model parameters\n  set particle particle contact force method = " + law +
      "\n  set rolling resistance torque method = no_resistance\nend\n";
  text += material_block(d, 3586, 1e7, e, 0.1, 0, with_wall ? 1 : 2);
  text += "subsection mesh\n  set grid type = hyper_rectangle\n  set grid arguments = " +
          std::string(with_wall ? "0,-0.01,-0.01 : 0.02,0.01,0.01 : false"
                                : "-0.01,-0.01,-0.01 : 0.01,0.01,0.01 : false") +
          "\nend\n";
  text += "subsection insertion info\n  set insertion method = list\n";
  if (with_wall)
    text += "  set list x = " + num(r + gap) +
            "\n  set list y = 0\n  set list z = 0\n  set list velocity x = -1\n";
  else
    text +=
        "  set list x = " + num(-(r + gap)) + ", " + num(r + gap) +
        "\n  set list y = 0, 0\n  set list z = 0, 0\n  set list velocity x = 0.5, -0.5\n";
  text += "end\n";
  DEMSolver solver(MPI_COMM_SELF);
  solver.set_parameters(parameters_from(text, "collision.prm"));
  solver.setup();
  CollisionResult res;
  res.energy_before = solver.kinetic_energy();
  const auto steps = static_cast<unsigned long>(std::llround(2e-3 / dt));
  unsigned long in_contact = 0;
  for (unsigned long s = 0; s < steps; ++s)
  {
    solver.advance(1);
    const auto &p = solver.particles();
    double overlap;
    if (with_wall)
      overlap = p.radius[0] - p.x[0].x;
    else
      overlap = p.radius[0] + p.radius[1] - norm(p.x[1] - p.x[0]);
    if (overlap > 0)
      ++in_contact;
    res.max_overlap = std::max(res.max_overlap, overlap);
  }
  const auto &p = solver.particles();
  if (with_wall)
    res.rebound_speed = p.v[0].x;
  else
  {
    // Velocity of the particle with the larger x minus the other's.
    const unsigned int hi = p.x[0].x > p.x[1].x ? 0 : 1;
    res.rebound_speed = p.v[hi].x - p.v[1 - hi].x;
  }
  res.contact_duration = in_contact * dt;
  res.energy_after = solver.kinetic_energy();
  return res;
}
} // namespace eunoe::dem::testing
