// Tests (d) and (f) of issue 11: a small liquid-fluidized bed of the thesis's alumina
// particles (2,048 of d = 3.087 mm, rho_p = 3585.9 kg/m^3, the DEM properties of Appendix
// B.1) in water at 30 C (rho_f = 996.78 kg/m^3, nu = 8.38e-7 m^2/s), Rong drag, buoyancy
// and pressure force, in a 3 x 3 x 18 cm column (slip walls; cells 6 mm along the axis,
// 2 x 2 across) on a floating wall (the distributor of Appendix B.1-B.2) 1.8 cm above the
// inlet. The particles start at rest on a loose lattice (eps = 0.68, no packing run); the
// water enters at U = 0.15 m/s, for which the drag balance gives eps = 0.674.
// (d) Averaged over the pseudo-steady window: the pressure drop inlet-outlet equals the
//     particles' buoyant weight per unit area (Eq. 6.35) within 2 %, and the voidage by
//     the pressure-slope estimator (Eq. 6.37, Appendix C.2; BedState::slope) lies within
//     0.03 of eunoe-bed-expansion's drag balance (closures::drag_balance_voidage, called
//     here) for Rong, U and these particles. The drag balance F_D = eps V_p (rho_p - rho_f)
//     g holds for model A and model B alike.
// (f) The same case on 1 rank (rank 0 alone, MPI_COMM_SELF) and on 2: the runs diverge (the
//     bed is chaotic), but their window means of the pressure drop and the voidage agree
//     within 3 combined standard errors, each from the series' own fluctuation and its
//     integrated autocorrelation time.
// The window: 0.5 s to the end (2.5 s). The transient (the fluid accelerating, the bed
// contracting from the lattice) is over by 0.2-0.3 s (doc/coupling.md); that the bed is
// pseudo-steady in the window is asserted: the means of its two halves differ by less
// than the tolerance of (d).
// Why model B and L = d_p (measured, doc/coupling.md): in model A the pressure force on
// the particles (-V_p grad p at their centres) is not what the fluid's -eps grad p gives
// back where the smoothed void fraction puts their volume, and the pressure drop was
// 3-6 % below the buoyant weight; with L = 2 d_p the smoothing spreads the bed's edges
// over a cell of this short bed and the voidage was 0.030-0.034 below the balance.
#include <eunoe/closures/bed_expansion/drag_balance.h>
#include <eunoe/closures/drag/particle_reynolds.h>

#include "coupling_case.h"

#include <deal.II/base/timer.h>

#include <chrono>
#include <cstdlib>
#include <thread>

using namespace eunoe::coupling;

namespace
{
// The thesis's alumina and water at 30 C (Appendix B.1-B.2, thesis Table 6.x, MODELS.md).
constexpr double d_p = 3.087e-3, rho_p = 3585.9, rho_f = 996.78, nu = 8.38e-7, g = 9.81;
constexpr double wall_x = 0.018;            // the floating wall (distributor)
constexpr unsigned long n_particles = 2048; // a lattice of 32 x 8 x 8

struct Settings
{
  double U = 0.15;       // superficial velocity (m/s): the drag balance gives eps = 0.674
  double dt = 4e-3;      // fluid step (s)
  unsigned int cf = 200; // DEM steps per fluid step: dt_DEM = 2e-5 s, 1/8 of Rayleigh's
  double time_end = 2.5; // s
  double t_window = 0.5; // start of the averaging window (s)
  std::string ranks = "1,2";
  std::string model = "modelB";
  double smoothing = 1;    // L / d_p
  unsigned int across = 2; // cells across the column (15 mm)
};

test::BoxCase bed_case(const Settings &s, const std::string &out)
{
  test::BoxCase c;
  c.grid_type = "subdivided_hyper_rectangle";
  // x along the column (the axis of the axial pressure stations), 6 mm cells.
  c.box = "30," + std::to_string(s.across) + "," + std::to_string(s.across) +
          " : 0,0,0 : 0.18,0.03,0.03 : true";
  c.refinement = 0;
  c.gx = -g;
  c.gz = 0;
  c.fluid_density = rho_f;
  c.kinematic_viscosity = nu;
  c.diameter = d_p;
  c.particle_density = rho_p;
  c.number = n_particles;
  c.particle_properties = "    set young modulus particles = 1e7\n"
                          "    set poisson ratio particles = 0.3\n"
                          "    set restitution coefficient particles = 0.9\n"
                          "    set friction coefficient particles = 0.1\n"
                          "    set rolling friction particles = 0.2\n";
  c.wall_properties = "  set young modulus wall = 1e7\n  set poisson ratio wall = 0.3\n"
                      "  set restitution coefficient wall = 0.2\n"
                      "  set friction coefficient wall = 0.1\n"
                      "  set rolling friction wall = 0.3\n";
  // Inlet x = 0 (id 0), natural outlet x = 0.18 (id 1), slip side walls (ids 2-5).
  c.boundary_conditions = test::inflow_along_x(s.U);
  c.cfd_dem = "  set vans model = " + s.model +
              "\n  set drag model = rong\n"
              "  set buoyancy force = true\n  set pressure force = true\n"
              "  set coupling frequency = " +
              std::to_string(s.cf) + "\n";
  // L = 2 d_p (thesis Eq. 6.40).
  c.void_fraction = "  set l2 smoothing length = " + test::number(s.smoothing * d_p) + "\n";
  // A lattice of spacing 1.1 d_p (32 along x, 8 x 8 across, centred), offsets up to
  // +-0.05 d_p: no two particles overlap.
  const double spacing = 1.1 * d_p, y0 = 0.5 * (0.03 - 8 * spacing);
  const std::string lo =
      test::number(wall_x + 0.0005) + ", " + test::number(y0) + ", " + test::number(y0);
  const std::string hi = test::number(wall_x + 0.0005 + 32.01 * spacing) + ", " +
                         test::number(0.03 - y0) + ", " + test::number(0.03 - y0);
  c.insertion = "  set insertion method = volume\n"
                "  set inserted number of particles at each time step = " +
                std::to_string(n_particles) +
                "\n  set insertion frequency = 1\n"
                "  set insertion box points coordinates = " +
                lo + " : " + hi +
                "\n  set insertion distance threshold = 1.1\n"
                "  set insertion maximum offset = 0.1\n"
                "  set insertion prn seed = 19\n";
  c.extra =
      "subsection model parameters\n  subsection contact detection\n"
      "    set contact detection method = dynamic\n    set neighborhood threshold = 1.5\n"
      "  end\n  set particle particle contact force method = hertz_mindlin_limit_overlap\n"
      "  set particle wall contact force method = nonlinear\n"
      "  set integration method = velocity_verlet\nend\n"
      "subsection floating walls\n  set number of floating walls = 1\n"
      "  subsection wall 0\n    set point on wall = " +
      test::number(wall_x) +
      ", 0, 0\n    set normal vector = 1, 0, 0\n"
      "    set start time = 0\n    set end time = 1e3\n  end\nend\n"
      // 3 mm slabs: about 30 stations on the bed's line.
      "subsection post-processing\n  set axial pressure stations = 50\nend\n"
      "subsection initial conditions\n  subsection uvwp\n    set Function expression = " +
      test::number(s.U) + "; 0; 0; 0\n  end\nend\n";
  c.time_step = s.dt;
  c.time_end = s.time_end;
  c.output_path = out;
  return c;
}

struct Series
{
  std::vector<double> t, drop, eps, height, eps_height, force, eps_p, slip;
  double analytic = 0, wall_seconds = 0;
  unsigned long particles = 0;
};

Series run_bed(const Settings &s, MPI_Comm comm, const std::string &tag)
{
  const auto start = std::chrono::steady_clock::now();
  auto solver = test::make_solver(bed_case(s, "./output-fluidized-bed-" + tag + "/"),
                                  "fluidized-bed-" + tag, comm);
  auto &b = *solver;
  b.setup();
  Series out;
  unsigned int newton = 0;
  const double solid = b.particle_volume();
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  while (b.time() < s.time_end - 1e-9 * s.dt)
  {
    b.step();
    newton += b.fluid_solver().last_newton_iterations();
    const BedState bed = b.bed_state();
    out.t.push_back(b.time());
    out.drop.push_back(bed.pressure_drop);
    out.eps.push_back(bed.slope.voidage);
    out.height.push_back(bed.height);
    // Eq. 6.36 with the robust height, for the record.
    out.eps_height.push_back(1 - solid / (b.column_area() * bed.height));
    out.analytic = bed.analytic_drop;
    // The fluid's force on the particles along the axis, buoyancy apart: what the walls
    // and the distributor do not carry of the buoyant weight (model B: = dp A).
    double fx = 0;
    const auto &p = b.dem_solver().particles();
    for (unsigned int k = 0; k < p.n_owned; ++k)
      fx += p.fluid_force[k].x;
    fx = dealii::Utilities::MPI::sum(fx, comm);
    out.force.push_back((fx - solid * rho_f * g) / b.column_area());
    out.eps_p.push_back(b.mean_particle_void_fraction());
    out.slip.push_back(b.mean_slip());
    if (root && out.t.size() % 50 == 0)
      std::printf("%s t = %.3f s: dp = %.2f Pa (%.2f), eps_slope = %.4f (%u stations%s), "
                  "H = %.4f m, eps_H = %.4f\n",
                  tag.c_str(), b.time(), bed.pressure_drop, bed.analytic_drop,
                  bed.slope.voidage, bed.slope.n_points, bed.slope.reached ? "" : ", cut",
                  bed.height, out.eps_height.back());
  }
  out.particles = b.dem_solver().n_global_particles();
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (root)
  {
    const auto &tm = b.times();
    std::printf("%s: %.1f s wall; per fluid step: DEM %.4f, locate %.4f, void fraction "
                "%.4f, exchange %.4f, fluid %.4f, forces %.4f s; Newton %.2f; Rayleigh "
                "step %.3e s\n",
                tag.c_str(), out.wall_seconds, tm.dem / out.t.size(),
                tm.locate / out.t.size(), tm.void_fraction / out.t.size(),
                tm.exchange / out.t.size(), tm.fluid / out.t.size(),
                tm.forces / out.t.size(), double(newton) / out.t.size(),
                b.dem_solver().rayleigh_time_step());
  }
  return out;
}

struct WindowStats
{
  double mean = 0, std = 0, se = 0, first_half = 0, second_half = 0, tau = 0;
  unsigned int n = 0;
};

/// Statistics of @p v over t >= t0: the mean, the samples' standard deviation, the
/// standard error of the mean of a correlated series, se = std sqrt(2 tau / n) with tau
/// the integrated autocorrelation time in samples (1/2 + the sum of the autocorrelation
/// up to its first negative value), and the means of the two halves.
WindowStats window(const std::vector<double> &t, const std::vector<double> &v, double t0)
{
  std::vector<double> w;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 - 1e-12)
      w.push_back(v[k]);
  WindowStats s;
  s.n = w.size();
  if (w.size() < 4)
    return s;
  const double n = w.size();
  for (const double x : w)
    s.mean += x / n;
  double c0 = 0;
  for (const double x : w)
    c0 += (x - s.mean) * (x - s.mean) / n;
  s.std = std::sqrt(c0);
  s.tau = 0.5;
  for (std::size_t lag = 1; lag < w.size() / 2; ++lag)
  {
    double c = 0;
    for (std::size_t k = 0; k + lag < w.size(); ++k)
      c += (w[k] - s.mean) * (w[k + lag] - s.mean) / n;
    if (c < 0)
      break;
    s.tau += c / c0;
  }
  s.se = s.std * std::sqrt(2 * s.tau / n);
  const std::size_t h = w.size() / 2;
  for (std::size_t k = 0; k < h; ++k)
    s.first_half += w[k] / h;
  for (std::size_t k = h; k < w.size(); ++k)
    s.second_half += w[k] / (w.size() - h);
  return s;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  Settings s;
  // key=value arguments, for exploring the case by hand; ctest passes none.
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    const std::string k = a.substr(0, eq), v = a.substr(eq + 1);
    if (k == "U")
      s.U = std::stod(v);
    else if (k == "dt")
      s.dt = std::stod(v);
    else if (k == "cf")
      s.cf = std::stoul(v);
    else if (k == "time_end")
      s.time_end = std::stod(v);
    else if (k == "t_window")
      s.t_window = std::stod(v);
    else if (k == "L")
      s.smoothing = std::stod(v);
    else if (k == "model")
      s.model = v;
    else if (k == "across")
      s.across = std::stoul(v);
    else if (k == "ranks")
      s.ranks = v;
  }
  const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int size = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);

  std::vector<std::pair<std::string, Series>> runs;
  if (s.ranks.find(std::to_string(size)) != std::string::npos)
    runs.emplace_back("np" + std::to_string(size),
                      run_bed(s, MPI_COMM_WORLD, "np" + std::to_string(size)));
  if (size > 1 && s.ranks.find('1') != std::string::npos)
  {
    // The 1-rank run on rank 0 alone; the other ranks wait without spinning a core.
    MPI_Request done;
    if (rank == 0)
      runs.emplace_back("np1", run_bed(s, MPI_COMM_SELF, "np1"));
    MPI_Ibarrier(MPI_COMM_WORLD, &done);
    int finished = 0;
    while (!finished)
    {
      MPI_Test(&done, &finished, MPI_STATUS_IGNORE);
      if (!finished)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  int ok = 1;
  if (rank == 0)
  {
    const auto drag = eunoe::closures::create_drag_model("rong");
    eunoe::closures::FluidParticlePair pair;
    pair.d = d_p;
    pair.rho_p = rho_p;
    pair.rho_f = rho_f;
    pair.mu = nu * rho_f;
    pair.g = g;
    const auto balance = eunoe::closures::drag_balance_voidage(*drag, pair, s.U);
    std::printf("drag balance (rong, U = %.4f m/s): eps = %.4f (status %d)\n", s.U,
                balance.eps, static_cast<int>(balance.status));
    std::vector<WindowStats> dps, epss;
    for (const auto &[tag, r] : runs)
    {
      const WindowStats dp = window(r.t, r.drop, s.t_window);
      const WindowStats e = window(r.t, r.eps, s.t_window);
      const WindowStats h = window(r.t, r.eps_height, s.t_window);
      const WindowStats fo = window(r.t, r.force, s.t_window);
      const WindowStats ep = window(r.t, r.eps_p, s.t_window);
      const WindowStats sl = window(r.t, r.slip, s.t_window);
      std::printf(
          "%s: %lu particles, %.1f s wall; window %.2f-%.2f s (%u fluid steps):\n"
          "  dp = %.2f Pa (std %.2f, standard error %.2f, tau %.1f steps), buoyant weight "
          "/ area %.2f Pa, fluid force on the particles / area %.2f Pa\n"
          "  eps_slope = %.4f (std %.4f, standard error %.4f), eps_H = %.4f, mean eps "
          "at the particles %.4f, mean slip %.4f m/s (U / eps_p = %.4f m/s)\n",
          tag.c_str(), r.particles, r.wall_seconds, s.t_window, s.time_end, dp.n, dp.mean,
          dp.std, dp.se, dp.tau, r.analytic, fo.mean, e.mean, e.std, e.se, h.mean, ep.mean,
          sl.mean, s.U / ep.mean);
      const double tol_dp = 0.02, tol_eps = 0.03;
      ok &= test::check(tag + " (d): |dp - weight/A| / (weight/A)",
                        std::abs(dp.mean - r.analytic) / r.analytic, tol_dp);
      ok &= test::check(tag + " (d): |eps_slope - eps_drag_balance|",
                        std::abs(e.mean - balance.eps), tol_eps);
      // Pseudo-steady: no drift in the window beyond the tolerance being tested.
      ok &= test::check(tag + " steady: |dp(1st half) - dp(2nd half)| / (weight/A)",
                        std::abs(dp.first_half - dp.second_half) / r.analytic, tol_dp);
      ok &= test::check(tag + " steady: |eps(1st half) - eps(2nd half)|",
                        std::abs(e.first_half - e.second_half), tol_eps);
      ok &= test::check(tag + ": particles lost", double(n_particles - r.particles), 0);
      dps.push_back(dp);
      epss.push_back(e);
    }
    if (runs.size() == 2)
    {
      const double se_dp = std::hypot(dps[0].se, dps[1].se);
      const double se_eps = std::hypot(epss[0].se, epss[1].se);
      std::printf("(f) %s - %s: dp %.2f Pa (combined standard error %.2f Pa), eps %.4f "
                  "(%.4f)\n",
                  runs[0].first.c_str(), runs[1].first.c_str(), dps[0].mean - dps[1].mean,
                  se_dp, epss[0].mean - epss[1].mean, se_eps);
      ok &= test::check("(f): |dp(2 ranks) - dp(1 rank)| / combined standard error",
                        std::abs(dps[0].mean - dps[1].mean) / se_dp, 3);
      ok &= test::check("(f): |eps(2 ranks) - eps(1 rank)| / combined standard error",
                        std::abs(epss[0].mean - epss[1].mean) / se_eps, 3);
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return ok ? 0 : 1;
}
