// e = 1 Hertz collision (no damping): the contact lasts t_c = 2.94328 delta_max / v0 with
// delta_max = (15 m* v0^2 / (16 Y* sqrt(R*)))^(2/5) (Hertz; Johnson, Contact Mechanics,
// 1985, Sec. 11.1), within 2 %, and kinetic energy is conserved within 0.1 %.

#include "collision_tools.h"

using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double d = 3.09e-3, R = 0.5 * d, rho = 3586, Y = 1e7, nu = 0.3, v0 = 1.0;
  const double m = rho * M_PI / 6 * d * d * d;
  const double y_eff = 1.0 / (2 * (1 - nu * nu) / Y);
  for (const bool wall : {false, true})
  {
    // Two equal spheres: m* = m/2, R* = R/2 (wall: m* = m, R* = R, same material).
    const double m_eff = wall ? m : 0.5 * m, r_eff = wall ? R : 0.5 * R;
    const double delta_max =
        std::pow(15 * m_eff * v0 * v0 / (16 * y_eff * std::sqrt(r_eff)), 0.4);
    const double t_c = 2.94328 * delta_max / v0;
    const auto res = run_collision(wall, 1.0, 1e-7);
    const std::string label = wall ? "particle-wall" : "particle-particle";
    check_close(label + ": contact duration (s)", res.contact_duration, t_c, 0.02);
    check_close(label + ": maximum overlap (m)", res.max_overlap, delta_max, 0.01);
    check_close(label + ": kinetic energy after / before",
                res.energy_after / res.energy_before, 1.0, 0.001);
  }
  return report();
}
