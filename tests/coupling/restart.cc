// Test (f, restart part) of issue 11: the coupled checkpoint. 400 spheres in water
// entering from below (the momentum-exchange case, smaller), 2 ranks, 4 fluid steps of
// 40 DEM steps: run A goes through uninterrupted (writing checkpoints of its own at every
// step, see below); run B writes a checkpoint after every
// fluid step up to step 2 (generation 2 replaces generation 1), then a fresh solver
// restarts from it and runs to step 4. With the same ranks the restart must continue to
// round-off: particle positions and velocities (matched by id) and the fluid solution
// equal to 1e-12 relative, and the time-series CSV the same text. Before the restart the
// files of an interrupted write of generation 3 (a lone truncated fluid part, a DEM part)
// are left beside it: the header names generation 2, so they must not matter.
// Then the input errors: a missing coupled checkpoint, a truncated header, a truncated
// DEM part: each an InputError naming the file and restart/filename, and no file of the
// output path changes (size and checksum of every file before and after).
#include "coupling_case.h"

#include <eunoe/core/file_checksum.h>
#include <eunoe/core/input_error.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

using namespace eunoe;
using namespace eunoe::coupling;

namespace
{
const std::string out = "./output-coupling-restart/";

test::BoxCase bed(const double time_end, const std::string &restart)
{
  test::BoxCase c;
  c.box = "0,0,0 : 0.04,0.04,0.08 : true";
  c.refinement = 3;
  c.number = 400;
  c.boundary_conditions = test::inflow_from_below(0.05);
  c.cfd_dem = "  set vans model = modelB\n  set drag model = rong\n"
              "  set saffman lift force = true\n  set coupling frequency = 40\n";
  c.void_fraction = "  set l2 smoothing factor = 1.6e-5\n";
  c.insertion =
      "  set insertion method = non_uniform\n"
      "  set inserted number of particles at each time step = 400\n"
      "  set insertion frequency = 1\n"
      "  set insertion box minimum x = 0.002\n  set insertion box minimum y = 0.002\n"
      "  set insertion box minimum z = 0.005\n  set insertion box maximum x = 0.038\n"
      "  set insertion box maximum y = 0.038\n  set insertion box maximum z = 0.03\n"
      "  set insertion distance threshold = 1.4\n"
      "  set insertion random number range = 0.3\n";
  c.time_step = 2e-3;
  c.time_end = time_end;
  c.output_path = out;
  c.extra = "subsection restart\n" + restart + "end\n";
  return c;
}

struct ParticleState
{
  std::vector<std::int64_t> id;
  std::vector<double> xv; // [p][6]
};

ParticleState gather(const CFDDEMSolver &s)
{
  const auto &p = s.dem_solver().particles();
  std::vector<std::pair<std::int64_t, std::array<double, 6>>> local;
  for (unsigned int k = 0; k < p.n_owned; ++k)
    local.push_back(
        {p.id[k], {p.x[k].x, p.x[k].y, p.x[k].z, p.v[k].x, p.v[k].y, p.v[k].z}});
  auto all = dealii::Utilities::MPI::all_gather(MPI_COMM_WORLD, local);
  std::vector<std::pair<std::int64_t, std::array<double, 6>>> flat;
  for (const auto &a : all)
    flat.insert(flat.end(), a.begin(), a.end());
  std::sort(flat.begin(), flat.end(),
            [](const auto &a, const auto &b) { return a.first < b.first; });
  ParticleState st;
  for (const auto &f : flat)
  {
    st.id.push_back(f.first);
    st.xv.insert(st.xv.end(), f.second.begin(), f.second.end());
  }
  return st;
}

/// The time-series CSV of the output path (<output name>_time_series.csv).
std::string series_file()
{
  for (const auto &e : std::filesystem::directory_iterator(out))
    if (e.path().string().find("_time_series.csv") != std::string::npos)
      return e.path().string();
  return out + "no_time_series.csv";
}

std::string read(const std::string &f)
{
  std::ifstream in(f, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Size and checksum of every file of the output path (rank 0's view).
std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> listing()
{
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> m;
  for (const auto &e : std::filesystem::directory_iterator(out))
  {
    std::uint64_t size = 0, hash = 0;
    core::file_checksum(e.path().string(), size, hash);
    m[e.path().filename().string()] = {size, hash};
  }
  return m;
}

bool expect_input_error(const std::string &what, const std::string &restart,
                        const std::string &file_named)
{
  MPI_Barrier(MPI_COMM_WORLD);
  const auto before = listing();
  std::string message;
  try
  {
    auto s = test::make_solver(bed(8e-3, restart), what + ".prm");
    s->setup();
  }
  catch (const core::InputError &e)
  {
    message = e.what();
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const bool ok = message.find(file_named) != std::string::npos &&
                  message.find("restart/filename") != std::string::npos &&
                  message.find(what + ".prm") != std::string::npos && listing() == before;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::printf("%s: '%s' %s\n", what.c_str(), message.c_str(), ok ? "ok" : "FAILED");
  return ok;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (root)
    std::filesystem::remove_all(out);
  MPI_Barrier(MPI_COMM_WORLD);
  bool ok = true;
  const std::string write = "  set checkpoint = true\n  set frequency = 1\n"
                            "  set filename = coupled\n";
  const std::string restart = "  set restart = true\n  set filename = coupled\n";

  // Run A writes checkpoints as run B does (another file name): a checkpoint rebuilds
  // the Jacobian and the preconditioner at the next step (the restarted run has neither),
  // so the restart continues the run that wrote it, which is the run A stands for.
  auto a = test::make_solver(
      bed(8e-3, "  set checkpoint = true\n  set frequency = 1\n  set filename = a\n"),
      "uninterrupted.prm");
  a->run();
  const std::string series_a = read(series_file());
  {
    auto b = test::make_solver(bed(4e-3, write), "first.prm");
    b->run();
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (root)
  {
    const auto files = listing();
    bool gen1 = false, gen2 = false;
    for (const auto &f : files)
    {
      gen1 = gen1 || f.first.rfind("coupled.cfd-dem.1.", 0) == 0;
      gen2 = gen2 || f.first.rfind("coupled.cfd-dem.2.", 0) == 0;
    }
    std::printf("generation 2 written, generation 1 removed after its commit: %s\n",
                gen2 && !gen1 ? "ok" : "FAILED");
    ok &= gen2 && !gen1;
    // An interrupted write of generation 3: the fluid part cut short, the DEM part whole.
    std::ofstream(out + "coupled.cfd-dem.3.fluid.checkpoint") << "# eunoe-fluid chec";
    std::filesystem::copy_file(out + "coupled.cfd-dem.2.checkpoint",
                               out + "coupled.cfd-dem.3.checkpoint");
  }
  MPI_Barrier(MPI_COMM_WORLD);
  // The restarted run keeps the checkpoint schedule of the run it continues (a checkpoint
  // rebuilds the Jacobian and the preconditioner at the next step, doc/coupling.md); it
  // writes generations 3 and 4 over the interrupted generation 3.
  auto b = test::make_solver(
      bed(8e-3, restart + "  set checkpoint = true\n  set frequency = 1\n"),
      "restarted.prm");
  b->run();
  ok &= test::check("restarted run: |t_B - t_A| / t_A",
                    std::abs(b->time() - a->time()) / a->time(), 1e-14);
  const ParticleState pa = gather(*a), pb = gather(*b);
  double dx = 0, dv = 0, xs = 0, vs = 0;
  const bool same_ids = pa.id == pb.id && pa.id.size() == 400;
  for (std::size_t i = 0; same_ids && i < pa.xv.size(); ++i)
  {
    const double d = std::abs(pa.xv[i] - pb.xv[i]);
    if (i % 6 < 3)
      dx = std::max(dx, d), xs = std::max(xs, std::abs(pa.xv[i]));
    else
      dv = std::max(dv, d), vs = std::max(vs, std::abs(pa.xv[i]));
  }
  if (root)
    std::printf("400 particles with the same ids: %s\n", same_ids ? "ok" : "FAILED");
  ok &= same_ids;
  ok &= test::check("particles: max |x_B - x_A| / max |x_A|", dx / xs, 1e-12);
  ok &= test::check("particles: max |v_B - v_A| / max |v_A|", dv / vs, 1e-12);
  const auto &ua = a->fluid_solver().solution(), &ub = b->fluid_solver().solution();
  double du = 0;
  for (const auto i : a->fluid_solver().dof_handler().locally_owned_dofs())
    du = std::max(du, std::abs(ua[i] - ub[i]));
  du = dealii::Utilities::MPI::max(du, MPI_COMM_WORLD);
  ok &= test::check("fluid: max |u_B - u_A| / max |u_A| (velocity and pressure)",
                    du / ua.linfty_norm(), 1e-12);
  const std::string series_b = read(series_file());
  if (root)
    std::printf("time series: %zu rows, restarted file the same text: %s\n",
                std::count(series_a.begin(), series_a.end(), '\n') - 1,
                series_a == series_b ? "ok" : "FAILED");
  ok &= series_a == series_b && std::count(series_a.begin(), series_a.end(), '\n') == 5;
  b.reset();
  a.reset();

  ok &= expect_input_error("missing", "  set restart = true\n  set filename = nothere\n",
                           out + "nothere.cfd-dem.checkpoint");
  MPI_Barrier(MPI_COMM_WORLD);
  if (root)
  {
    const std::string dem = read(out + "coupled.cfd-dem.4.checkpoint");
    std::ofstream(out + "coupled.cfd-dem.4.checkpoint", std::ios::binary)
        << dem.substr(0, dem.size() / 2);
  }
  ok &= expect_input_error("truncated_dem_part", restart,
                           out + "coupled.cfd-dem.4.checkpoint");
  MPI_Barrier(MPI_COMM_WORLD);
  if (root)
  {
    const std::string h = read(out + "coupled.cfd-dem.checkpoint");
    std::ofstream(out + "coupled.cfd-dem.checkpoint", std::ios::binary)
        << h.substr(0, h.size() - 20);
  }
  ok &= expect_input_error("truncated_header", restart, out + "coupled.cfd-dem.checkpoint");
  return ok ? 0 : 1;
}
