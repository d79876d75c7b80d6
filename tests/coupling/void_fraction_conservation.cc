// Test (a) of issue 11: the void fraction conserves the solid volume.
// 1. A lattice of 2 mm spheres with spacing 2.5 mm filling a 4 cm box of 5 mm cells
//    (8 centres per cell): PCM gives 1 - 8 V_p / h^3 in every cell, the sum over cells of
//    (1 - eps_PCM) |K| equals the particles' volume to round-off, and the smoothed L2
//    projection (L = 2 d_p) of this constant field is that constant everywhere (the
//    natural boundaries leave constants unchanged: there is no lattice edge inside).
// 2. The same lattice in the lower half of the box only (a bed with a sharp top): the
//    smoothed field keeps int (1 - eps) = sum V_p to the CG tolerance (1e-12 relative
//    residual), for L = 0 and L = 2 d_p, while the field is no longer uniform.
// Runs on 2 ranks: every particle is counted once although its DEM rank (slabs) and its
// cell's fluid rank (p4est) differ.
#include "coupling_case.h"

#include <algorithm>

using namespace eunoe::coupling;

namespace
{
bool run_case(const std::string &name, double z_max, unsigned long number, double L2,
              bool uniform)
{
  test::BoxCase c;
  c.number = number;
  c.void_fraction = "  set l2 smoothing factor = " + std::to_string(L2) + "\n";
  c.insertion = "  set insertion method = uniform\n"
                "  set inserted number of particles at each time step = " +
                std::to_string(number) +
                "\n  set insertion frequency = 1\n"
                "  set insertion box minimum x = 0\n  set insertion box minimum y = 0\n"
                "  set insertion box minimum z = 0\n  set insertion box maximum x = 0.04\n"
                "  set insertion box maximum y = 0.04\n  set insertion box maximum z = " +
                std::to_string(z_max) + "\n  set insertion distance threshold = 1.25\n";
  c.output_path = "./output-vf-" + name + "/";
  auto s = test::make_solver(c, name);
  s->setup();
  bool ok = true;
  const auto &table = s->cell_table();
  const auto &vf = s->projection();
  const double vp = s->particle_volume();
  double pcm_sum = 0, pcm_min = 1, pcm_max = 0;
  for (unsigned int k = 0; k < table.n_cells(); ++k)
    pcm_sum += (1.0 - vf.pcm(k)) * table.volume(k);
  const auto n = s->dem_solver().n_global_particles();
  ok &= test::check(name + ": particles inserted - expected", std::abs(double(n) - number),
                    0.5);
  ok &= test::check(name + ": |sum (1 - eps_PCM)|K| - sum V_p| / sum V_p",
                    std::abs(pcm_sum - vp) / vp, 1e-13);
  const double projected = vf.solid_volume(s->fluid_solver().void_fraction());
  ok &= test::check(name + ": |int (1 - eps_h) - sum V_p| / sum V_p",
                    std::abs(projected - vp) / vp, 1e-10);
  if (uniform)
  {
    const double h = 0.005, V = M_PI / 6 * std::pow(0.002, 3);
    const double expected = 1 - 8 * V / (h * h * h);
    for (unsigned int k = 0; k < table.n_cells(); ++k)
    {
      pcm_min = std::min(pcm_min, vf.pcm(k));
      pcm_max = std::max(pcm_max, vf.pcm(k));
    }
    ok &= test::check(name + ": max |eps_PCM - (1 - 8 V_p / h^3)|",
                      std::max(std::abs(pcm_min - expected), std::abs(pcm_max - expected)),
                      1e-13);
    const auto &eps = s->fluid_solver().void_fraction();
    double worst = 0;
    for (const auto i : s->fluid_solver().void_fraction_dof_handler().locally_owned_dofs())
      worst = std::max(worst, std::abs(eps[i] - expected));
    worst = dealii::Utilities::MPI::max(worst, MPI_COMM_WORLD);
    ok &=
        test::check(name + ": max |eps_h - (1 - 8 V_p / h^3)| over all nodes", worst, 1e-9);
  }
  else
  {
    const auto &eps = s->fluid_solver().void_fraction();
    double lo = 1, hi = 0;
    for (const auto i : s->fluid_solver().void_fraction_dof_handler().locally_owned_dofs())
    {
      lo = std::min(lo, double(eps[i]));
      hi = std::max(hi, double(eps[i]));
    }
    lo = dealii::Utilities::MPI::min(lo, MPI_COMM_WORLD);
    hi = dealii::Utilities::MPI::max(hi, MPI_COMM_WORLD);
    // Not a trivial field: clearly packed below, clear water at the top.
    ok &= test::check(name + ": 1 - (max eps_h - min eps_h) (a bed with a top)",
                      1 - (hi - lo), 0.9);
  }
  return ok;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool ok = true;
  const double L2 = std::pow(2 * 0.002, 2); // L = 2 d_p (thesis)
  ok &= run_case("full-lattice-L0", 0.04, 4096, 0.0, true);
  ok &= run_case("full-lattice-L2dp", 0.04, 4096, L2, true);
  ok &= run_case("half-lattice-L0", 0.02, 2048, 0.0, false);
  ok &= run_case("half-lattice-L2dp", 0.02, 2048, L2, false);
  return ok ? 0 : 1;
}
