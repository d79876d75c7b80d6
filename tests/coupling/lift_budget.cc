// Issue 18, the support budget of a fluidized bed: examples/lsfb-alumina's short variant
// (the repository's own files). examples/dem-packing/packing.prm packs 3,000 alumina
// particles (3.09 mm, 3586 kg/m^3) on a floating wall (the distributor) in a 4 cm
// column, then examples/lsfb-alumina/lift.prm lifts them with water at 0.157033 m/s
// (Appendix B.2's models: rong, all forces, Saffman lift, L = 5.328 mm, coupling
// frequency 100), 2 s, 1 rank, in model A and model B. Over the window 1.5-2 s:
//   - the budget closes: dp x section + the distributor + the other walls equal the
//     bed's buoyant weight within 1 % (the particles' momentum rate averages out);
//   - dp within 2 % of the buoyant weight over the section (the side walls of a 4 cm
//     column carry about 2 %; the matched-hull run of the issue gave -1.6 %);
//   - pseudo-steady: the means of dp over 1-1.5 s and 1.5-2 s within 2 % of each other;
//   - no packed annulus: the particles of the outer ring (centre within one diameter of
//     the hull) are carried by the fluid for at least half their buoyant weight (a
//     packed static annulus rests on the distributor: 0.13 in the model-B run).
// Model A's pressure force identity (filtered) holds at every step to 1e-10 relative.
// Measured with both fixes of issue 18 (2026-12-17): dp -1.25 % (A) / -1.70 % (B), the
// budget -0.8 % / -0.4 %, the halves within 0.07 % / 0.03 %, the outer ring carried by
// the fluid for 1.02 / 1.03 of its weight, the identity to 1.2e-13. Seen failing first:
// with the DEM's hull still the true cylinder (the fluid's the inscribed octagon) the
// budget closed (-0.14 % A, +0.26 % B) but dp was 18 % (A) / 27 % (B) low, drifting
// (9 % / 16 % between the halves), and model B's outer ring was carried by the fluid for
// 0.39 of its weight. With the centre-point pressure force (argument 3 = centre_point;
// the code of 4fab0a6) model A's budget misses by 2.2 %: the particles' excess pressure
// force.
// About 4 core-minutes (the packing 0.6 s of DEM, then 2 x 2 s coupled).
// Arguments: [time end (2)] [models (modelA,modelB)] [pressure force model (filtered)].
#include <eunoe/core/parameter_file.h>
#include <eunoe/coupling/cfd_dem_solver.h>
#include <eunoe/dem/dem_solver.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace eunoe;
using namespace eunoe::coupling;

namespace
{
std::string source_dir()
{
  const char *s = std::getenv("EUNOE_SOURCE_DIR");
  return s ? s : "../..";
}

bool check(const std::string &what, const double value, const double limit)
{
  const bool ok = std::isfinite(value) && value <= limit;
  std::printf("%-74s %.3e (limit %.1e) %s\n", what.c_str(), value, limit,
              ok ? "ok" : "FAILED");
  return ok;
}

void set(dealii::ParameterHandler &prm, const std::string &section, const std::string &key,
         const std::string &value)
{
  prm.enter_subsection(section);
  prm.set(key, value);
  prm.leave_subsection();
}

/// The packing of examples/dem-packing into @p out, its checkpoint at <out>dem.checkpoint
/// (the DEM's prefix is relative to the working folder, as in Lethe).
void pack(const std::string &out)
{
  const std::string file = source_dir() + "/examples/dem-packing/packing.prm";
  dealii::ParameterHandler prm;
  dem::DEMSolver::declare_parameters(prm);
  core::parse_parameter_file(prm, file);
  set(prm, "simulation control", "output path", out);
  set(prm, "simulation control", "output frequency", "0");
  set(prm, "restart", "filename", out + "dem");
  dem::DEMSolver solver(MPI_COMM_SELF);
  solver.parse_parameters(prm, file);
  solver.run();
}

struct Means
{
  double n = 0, dp = 0, weight = 0, dp_area = 0, distributor = 0, walls = 0, fluid = 0,
         momentum = 0, constrained = 0, mismatch = 0, viscous = 0, ring_fluid = 0,
         ring_weight = 0, area = 0;
  void add(const SupportBudget &b, double p, double a, double rf, double rw)
  {
    ++n;
    dp += p;
    weight += b.weight;
    dp_area += b.dp_area;
    distributor += b.distributor;
    walls += b.walls;
    fluid += b.fluid;
    momentum += b.momentum_rate;
    constrained += b.constrained;
    mismatch += b.pressure_mismatch;
    viscous += b.viscous_solid;
    ring_fluid += rf;
    ring_weight += rw;
    area = a;
  }
  double mean(double v) const { return v / std::max(n, 1.0); }
};

bool run_model(const std::string &out, const std::string &model, const double time_end,
               const std::string &pressure_model)
{
  const std::string file = source_dir() + "/examples/lsfb-alumina/lift.prm";
  dealii::ParameterHandler prm;
  CFDDEMSolver::declare_parameters(prm);
  core::parse_parameter_file(prm, file);
  set(prm, "simulation control", "output path", out);
  set(prm, "simulation control", "output frequency", "0");
  set(prm, "simulation control", "time end", std::to_string(time_end));
  set(prm, "cfd-dem", "vans model", model);
  set(prm, "cfd-dem", "pressure force model", pressure_model);
  set(prm, "void fraction", "dem file name", out + "dem");
  CFDDEMSolver s(MPI_COMM_SELF);
  s.parse_parameters(prm, file);
  s.setup();
  const double R = 0.02; // the hull's radius (grid arguments 12:0.02:0.1)
  Means early, late;     // 1-1.5 s and 1.5-2 s (scaled with time end)
  double worst_identity = 0;
  bool ok = true;
  while (s.time() < time_end - 1e-9)
  {
    s.step();
    const auto &b = s.momentum_balance();
    if (model == "modelA" && pressure_model == "filtered")
      worst_identity =
          std::max(worst_identity, (b.pressure_on_particles - b.solid.pressure).norm() /
                                       std::max(b.solid.pressure.norm(), 1e-300));
    const double t = s.time();
    if (t < 0.5 * time_end - 1e-9)
      continue;
    const BedState bed = s.bed_state();
    const SupportBudget budget = s.support_budget(bed.pressure_drop);
    // The outer ring: centres within one diameter of the hull.
    const auto &p = s.dem_solver().particles();
    double ring_fluid = 0, ring_weight = 0;
    for (unsigned int k = 0; k < p.n_owned; ++k)
    {
      const double r = std::hypot(p.x[k].y, p.x[k].z);
      if (r < R - 2 * p.radius[k])
        continue;
      const double V = 4.0 / 3.0 * M_PI * p.radius[k] * p.radius[k] * p.radius[k];
      ring_weight += (p.mass[k] - 996.7775 * V) * 9.81;
      ring_fluid += p.fluid_force[k].x - p.fluid_buoyancy[k].x;
    }
    (t < 0.75 * time_end - 1e-9 ? early : late)
        .add(budget, bed.pressure_drop, s.column_area(), ring_fluid, ring_weight);
  }
  const auto &m = late;
  const double W = m.mean(m.weight);
  std::printf(
      "%s (%s pressure force), means over %.2f-%.2f s (N):\n"
      "  weight %.5g, fluid %.5g, distributor %.5g, walls %.5g, momentum rate %.3g\n"
      "  dp x A %.5g (dp %.2f Pa, weight / A %.2f Pa), constrained rows %.3g, "
      "pressure mismatch %.3g, viscous on solid %.3g\n"
      "  dp over %.2f-%.2f s %.2f Pa; outer ring: fluid carries %.3f of its "
      "weight\n",
      model.c_str(),
      (model == "modelB" ? "centre_point (model B)" : pressure_model.c_str()),
      0.75 * time_end, time_end, W, m.mean(m.fluid), m.mean(m.distributor), m.mean(m.walls),
      m.mean(m.momentum), m.mean(m.dp_area), m.mean(m.dp), W / m.area,
      m.mean(m.constrained), m.mean(m.mismatch), m.mean(m.viscous), 0.5 * time_end,
      0.75 * time_end, early.mean(early.dp),
      m.ring_fluid / std::max(m.ring_weight, 1e-300));
  if (model == "modelA" && pressure_model == "filtered")
    ok &= check(model + ": max over steps |sum_p f_p + int (1-eps) grad p| / |.|",
                worst_identity, 1e-10);
  ok &= check(model + ": |dp A + distributor + walls - weight| / weight",
              std::abs(m.mean(m.dp_area + m.distributor + m.walls) - W) / W, 0.01);
  ok &= check(model + ": |dp - weight / A| / (weight / A)",
              std::abs(m.mean(m.dp) - W / m.area) / (W / m.area), 0.02);
  ok &= check(model + ": |dp(late half) - dp(early half)| / dp(late half)",
              std::abs(m.mean(m.dp) - early.mean(early.dp)) / m.mean(m.dp), 0.02);
  ok &= check(model + ": 0.5 / (outer ring's fluid-carried share of its weight)",
              0.5 / std::max(m.ring_fluid / std::max(m.ring_weight, 1e-300), 1e-300), 1.0);
  return ok;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double time_end = argc > 1 ? std::atof(argv[1]) : 2.0;
  const std::string models = argc > 2 ? argv[2] : "modelA,modelB";
  const std::string pressure_model = argc > 3 ? argv[3] : "filtered";
  const std::string out = "./output-lift-budget/";
  std::filesystem::create_directories(out);
  pack(out);
  bool ok = true;
  std::stringstream list(models);
  std::string model;
  while (std::getline(list, model, ','))
    ok &= run_model(out, model, time_end, pressure_model);
  return ok ? 0 : 1;
}
