#pragma once
// One alumina-like sphere (d = 3.09 mm, rho = 3586 kg/m3, Y = 1e7 Pa, nu = 0.3) on the
// bottom face z = 0 of a box, gravity -9.81 along z.

#include "dem_test_tools.h"

namespace eunoe::dem::testing
{
constexpr double sphere_d = 3.09e-3, sphere_rho = 3586, sphere_Y = 1e7, sphere_nu = 0.3,
                 g = 9.81;

inline double sphere_mass()
{
  return sphere_rho * M_PI / 6 * std::pow(sphere_d, 3);
}

/// Hertz static overlap of a sphere of radius R resting on a wall of the same material:
/// m g = 4/3 Y* sqrt(R) delta^(3/2), 1/Y* = 2 (1 - nu^2) / Y.
inline double static_overlap()
{
  const double y_eff = sphere_Y / (2 * (1 - sphere_nu * sphere_nu));
  return std::pow(3 * sphere_mass() * g / (4 * y_eff * std::sqrt(0.5 * sphere_d)),
                  2.0 / 3.0);
}

/// The parameter text of one sphere at @p z, velocity (vx, 0, 0), angular velocity
/// (0, wy, 0); @p control: the lines of subsection simulation control besides the time
/// step.
inline std::string
sphere_on_plane_text(double z, double vx, double wy, double e, double mu, double mur,
                     const std::string &rolling, const std::string &extra, double dt,
                     const std::string &control = "  set time end = 10\n"
                                                  "  set log frequency = 100000000\n"
                                                  "  set output frequency = 0\n"
                                                  "  set output path = ./output-sphere/\n")
{
  std::string text = "subsection simulation control\n  set time step = " + num(dt) + "\n" +
                     control + "  set output boundaries = false\nend\n";
  text +=
      "subsection model parameters\n  set rolling resistance torque method = " + rolling +
      "\nend\n";
  text += material_block(sphere_d, sphere_rho, sphere_Y, e, mu, mur, 1, 0, 0, -g);
  text += "subsection mesh\n  set grid type = hyper_rectangle\n"
          "  set grid arguments = -0.02,-0.02,0 : 0.5,0.02,0.1 : false\nend\n";
  text += "subsection insertion info\n  set insertion method = list\n  set list x = 0\n"
          "  set list y = 0\n  set list z = " +
          num(z) + "\n  set list velocity x = " + num(vx) +
          "\n  set list omega y = " + num(wy) + "\nend\n" + extra;
  return text;
}

/// A solver (set up) with one sphere at @p z, velocity (vx, 0, 0), angular velocity
/// (0, wy, 0).
inline std::unique_ptr<DEMSolver>
sphere_on_plane(double z, double vx, double wy, double e, double mu, double mur,
                const std::string &rolling, const std::string &extra = "", double dt = 1e-5)
{
  const std::string text = sphere_on_plane_text(z, vx, wy, e, mu, mur, rolling, extra, dt);
  auto solver = std::make_unique<DEMSolver>(MPI_COMM_SELF);
  solver->set_parameters(parameters_from(text, "sphere.prm"));
  solver->setup();
  return solver;
}
} // namespace eunoe::dem::testing
