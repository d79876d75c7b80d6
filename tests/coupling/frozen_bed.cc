// Test (c) of issue 11, first part: a frozen packed bed with through-flow. 4,096 spheres
// (d = 2 mm) on a lattice of spacing 2.5 mm fill the middle (2 < x < 6 cm) of an
// 8 x 4 x 4 cm channel of 5 mm cells (8 centres per cell, eps = 1 - 8 V_p / h^3 =
// 0.7319 uniform), water enters at x = 0 with U = 0.01 m/s, slip side walls, natural
// outlet. The particles are frozen by their inertia (density 1e7 kg/m^3, no gravity:
// they move less than 1e-5 m). Model A: eps grad p = -n beta (u - v) in the bed, so the
// pressure gradient must be -dp/dx = n beta(eps, U/eps) (U/eps) / eps, n = eps_s / V_p,
// U the superficial velocity (the clear water's velocity ahead of the bed),
// for the law (measured between the axial stations inside the bed, after the flow has
// become steady). The issue asks 2 %, asserted here. Before the exchange entered the
// SUPG/PSPG strong residual (doc/coupling.md) the gradient was 3.0-3.4 % low after 30
// steps and the error grew with dt (PSPG's tau ~ dt let a flux bypass the drag); with it,
// 1.9-2.1 % after 30 steps, 1.7-2.0 % after 60 and nearly independent of dt (rong
// 1.8 % at dt = 5 ms; what remains is not explained yet). It caught
// a 40 % error of the inlet set-up while it was written: it can fail.
#include "coupling_case.h"

#include <eunoe/closures/drag/particle_reynolds.h>

using namespace eunoe::coupling;

namespace
{
bool run_case(const std::string &law)
{
  test::BoxCase c;
  c.grid_type = "subdivided_hyper_rectangle";
  c.box = "2,1,1 : 0,0,0 : 0.08,0.04,0.04 : true";
  c.refinement = 3;
  c.gz = 0;
  c.number = 4096;
  c.particle_density = 1e7;
  c.boundary_conditions = test::inflow_along_x(0.01);
  c.cfd_dem = "  set vans model = modelA\n  set drag model = " + law +
              "\n  set coupling frequency = 1\n";
  c.void_fraction = "  set l2 smoothing factor = 1.6e-5\n";
  c.insertion =
      "  set insertion method = uniform\n"
      "  set inserted number of particles at each time step = 4096\n"
      "  set insertion frequency = 1\n"
      "  set insertion box minimum x = 0.02\n  set insertion box minimum y = 0\n"
      "  set insertion box minimum z = 0\n  set insertion box maximum x = 0.06\n"
      "  set insertion box maximum y = 0.04\n  set insertion box maximum z = 0.04\n"
      "  set insertion distance threshold = 1.25\n";
  c.extra = "subsection post-processing\n  set axial pressure stations = 16\nend\n";
  // B.2's fluid step.
  c.time_step = 1e-3;
  // Start from the steady velocity (U in clear water, U / eps in the bed), so that a few
  // steps reach the steady state.
  c.extra +=
      "subsection initial conditions\n  subsection uvwp\n"
      "    set Function expression = (x > 0.02 && x < 0.06) ? 0.01 / 0.73191 : 0.01; "
      "0; 0; 0\n  end\nend\n";
  c.output_path = "./output-frozen-" + law + "/";
  auto solver = test::make_solver(c, law);
  auto &s = *solver;
  s.setup();
  for (int n = 0; n < 60; ++n)
    s.step();
  // Stations are slab averages of width 5 mm; inside the bed away from its ends:
  // centres 32.5 .. 47.5 mm (10 mm = 2.5 L from the bed's ends).
  const auto profile = s.fluid_solver().axial_pressure();
  double sx = 0, sp = 0, sxx = 0, sxp = 0, m = 0;
  for (const auto &[x, p] : profile)
    if (x > 0.03 && x < 0.05)
    {
      sx += x;
      sp += p;
      sxx += x * x;
      sxp += x * p;
      ++m;
    }
  const double slope = (m * sxp - sx * sp) / (m * sxx - sx * sx);
  const double d = 0.002, Vp = eunoe::closures::sphere_volume(d), h = 0.005;
  const double eps = 1 - 8 * Vp / (h * h * h), U = 0.01;
  const auto drag = eunoe::closures::create_drag_model(law);
  const double beta = drag->beta(eps, U / eps, d, 1000, 1e-3);
  const double expected = (1 - eps) / Vp * beta * (U / eps) / eps;
  const double speed = s.mean_particle_velocity().norm(); // collective
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::printf("%s: -dp/dx = %.4f Pa/m (%g stations), law %.4f Pa/m, eps %.4f, mean "
                "particle speed %.2e m/s\n",
                law.c_str(), -slope, m, expected, eps, speed);
  return test::check(law + ": |-dp/dx - law| / law", std::abs(-slope - expected) / expected,
                     0.02);
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool ok = true;
  for (const std::string law : {"rong", "difelice", "beetstra", "gidaspow"})
    ok &= run_case(law);
  return ok ? 0 : 1;
}
