// Test (e) of issue 11: Newton's third law of the momentum exchange. A bed of 2 mm
// spheres (non-uniform lattice) in a 4 x 4 x 8 cm box with water entering at the bottom
// (0.05 m/s), slip side walls, natural top; three fluid steps of 40 DEM steps each.
// At every fluid step the total exchange force on the fluid, summed from the fluid's own
// solution on the ranks that own the cells (sum_K sum_i (B_K u - G_K)_i), must equal the
// total the particles received, summed on their DEM ranks, to round-off (1e-12
// relative): model B with every force, model A with drag + lift, semi-implicit and
// explicit drag, with Saffman-Mei lift on. On 2 ranks (slabs and p4est cells differ).
#include "falling_bed_case.h"

using namespace eunoe::coupling;

namespace
{
bool run_case(const std::string &model, const std::string &coupling)
{
  const std::string name = model + "-" + coupling;
  test::BoxCase c = test::falling_bed("  set vans model = " + model +
                                      "\n  set coupling frequency = 40\n"
                                      "  set drag coupling = " +
                                      coupling + "\n");
  c.time_step = 2e-3;
  c.output_path = "./output-momentum-" + name + "/";
  auto s = test::make_solver(c, name);
  s->setup();
  bool ok = true;
  for (int step = 0; step < 3; ++step)
  {
    s->step();
    const auto &b = s->momentum_balance();
    const double scale = b.on_particles.norm();
    ok &= test::check(name + ": step " + std::to_string(step + 1) +
                          ": |F_on_fluid - F_on_particles| / |F_on_particles|",
                      (b.on_fluid - b.on_particles).norm() / scale, 1e-12);
    // The exchange is not trivially zero: drag against the inflow carries a good part of
    // the bed's buoyant weight (1500 V_p 1500 kg/m^3 g = 9.2e-2 N).
    ok &= test::check(name + ": 1e-4 N / |F_on_particles| (a real exchange)",
                      1e-4 / std::max(scale, 1e-300), 1.0);
  }
  return ok;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool ok = true;
  ok &= run_case("modelB", "semi_implicit");
  ok &= run_case("modelA", "semi_implicit");
  ok &= run_case("modelB", "explicit");
  ok &= run_case("modelA", "explicit");
  return ok ? 0 : 1;
}
