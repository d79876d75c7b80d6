// Test (b) of issue 11: one sphere (d = 2 mm, 2500 kg/m^3) settling from rest in still
// water in a box 30 diameters wide (open top) (6 x 6 x 24 cm, 7.5 mm cells), model A with
// buoyancy and pressure force, coupling frequency 100, 0.4 s (fluid step 4 ms). At the end
// the particle has reached its terminal state: its slip speed |u(x_p) - v_p| (the fluid
// velocity interpolated at the particle, as the drag law sees it) equals the law's own
// terminal velocity at the void fraction the particle sees, beta(eps_p, U) U = V_p (rho_p -
// rho_f) g, within 2 %, for dallavalle and rong; and its acceleration has died out
// (velocity change over the last 0.05 s below 1 %). The particle's speed against the still
// water far away is within 2 % of the same prediction too (it exceeds the slip by the fluid
// the particle drags along).
#include <eunoe/closures/drag/particle_reynolds.h>

#include "coupling_case.h"

using namespace eunoe::coupling;

namespace
{
double law_terminal_velocity(const eunoe::closures::DragModel &drag, double eps, double d,
                             double rho_p, double rho_f, double mu, double g)
{
  const double weight = eunoe::closures::sphere_volume(d) * (rho_p - rho_f) * g;
  double lo = 1e-6, hi = 10;
  for (int it = 0; it < 200; ++it)
  {
    const double U = 0.5 * (lo + hi);
    (drag.beta(eps, U, d, rho_f, mu) * U > weight ? hi : lo) = U;
  }
  return 0.5 * (lo + hi);
}

bool run_case(const std::string &law)
{
  test::BoxCase c;
  c.grid_type = "subdivided_hyper_rectangle";
  c.box = "4,4,16 : -0.03,-0.03,0 : 0.03,0.03,0.24 : true";
  // Walls and floor no-slip, the top (id 5) natural: it sets the pressure level.
  c.boundary_conditions = "  set number = 5\n";
  for (int id = 0; id < 5; ++id)
    c.boundary_conditions += "  subsection bc " + std::to_string(id) +
                             "\n    set id = " + std::to_string(id) +
                             "\n    set type = noslip\n  end\n";
  c.extra = "";
  c.refinement = 1;
  c.number = 1;
  c.diameter = 2e-3;
  c.particle_density = 2500;
  c.insertion = "  set insertion method = list\n  set list x = 0.0011\n"
                "  set list y = 0.0023\n  set list z = 0.2\n";
  c.cfd_dem = "  set vans model = modelA\n  set drag model = " + law +
              "\n  set coupling frequency = 100\n";
  c.void_fraction = "  set l2 smoothing factor = 1.6e-5\n";
  c.time_step = 4e-3;
  c.output_path = "./output-settling-" + law + "/";
  auto solver = test::make_solver(c, law);
  auto &s = *solver;
  s.setup();
  const unsigned int steps = 100;
  double v_before = 0;
  unsigned int newton = 0;
  for (unsigned int n = 0; n < steps; ++n)
  {
    s.step();
    newton += s.fluid_solver().last_newton_iterations();
    if (n + 1 == steps - 12)
      v_before = s.mean_particle_velocity().norm();
  }
  const double v = s.mean_particle_velocity().norm();
  const double slip = s.mean_slip();
  const double eps = s.mean_particle_void_fraction();
  const auto drag = eunoe::closures::create_drag_model(law);
  const double ut = law_terminal_velocity(*drag, eps, 2e-3, 2500, 1000, 1e-3, 9.81);
  const double ut1 = law_terminal_velocity(*drag, 1.0, 2e-3, 2500, 1000, 1e-3, 9.81);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::printf("%s: t = %.3f s, v_p = %.5f m/s, slip = %.5f m/s, eps_p = %.5f, law "
                "U_t(eps_p) = %.5f m/s, U_t(1) = %.5f m/s\n",
                law.c_str(), s.time(), v, slip, eps, ut, ut1);
  const auto &tm = s.times();
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::printf(
        "  time (s): DEM %.2f, locate %.2f, void fraction %.2f, exchange %.2f, fluid "
        "%.2f, forces %.2f; %u Newton iterations\n",
        tm.dem, tm.locate, tm.void_fraction, tm.exchange, tm.fluid, tm.forces, newton);
  bool ok = true;
  ok &= test::check(law + ": |slip - U_t(eps_p)| / U_t(eps_p)", std::abs(slip - ut) / ut,
                    0.02);
  // Against still water: the fluid the particle drags along in its 7.5 mm cell adds
  // less than 1 % here (measured 0.8 %).
  ok &= test::check(law + ": |v_p - U_t(eps_p)| / U_t(eps_p)", std::abs(v - ut) / ut, 0.02);
  ok &= test::check(law + ": |v(t) - v(t - 0.048 s)| / v(t)", std::abs(v - v_before) / v,
                    0.01);
  return ok;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool ok = true;
  ok &= run_case("dallavalle");
  ok &= run_case("rong");
  return ok ? 0 : 1;
}
