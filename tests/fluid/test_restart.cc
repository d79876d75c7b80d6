// Checkpoint and restart (subsection restart) continue a run as if it had not stopped.
// A 2D VANS channel (64 Q1 cells, BDF2, parabolic inlet pulsing in time, void fraction
// varying in space and time) is run 10 steps straight through, and again as 7 steps with a
// checkpoint at step 5 (the last 2 steps play a run that crashed after its checkpoint),
// then a fresh solver restarting from it and running to the same end time. Checked:
// - the restarted solver starts at step 5 and t = 5 dt exactly, and ends at step 10;
// - the final velocity, pressure and void fraction equal the straight run's, cell by cell
//   (max difference <= 1e-12 of the largest value; bit-exact is expected), and differ
//   from the step-5 state (so that the comparison means something);
// - the .pvd and the axial pressure table equal the straight run's (the interrupted run's
//   output after the checkpoint is dropped);
// - the checkpoint of step 10 replaces that of step 5 (its files are removed) and a restart
//   from it reproduces the final state;
// - the coupling's use (advance() with set_void_fraction() at each step, write_checkpoint()
//   called by the driver) also restarts exactly: the void-fraction levels come back;
// - a truncated header, a truncated or corrupted mesh data file and a missing checkpoint
//   are InputErrors naming the file and restart/filename (and, through eunoe-fluid on one
//   rank, exit status 2).
// Run on 1 and 2 MPI ranks (the same number for writing and restarting).
#include "parse_case.h"

#include <eunoe/core/input_error.h>
#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/cell_id.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <sys/wait.h>

using namespace eunoe::fluid;
namespace fs = std::filesystem;

namespace
{
using Solver = FluidDynamicsVANS<2>;
using CellValues = std::map<dealii::CellId, std::vector<double>>;
const double dt = 0.05;
MPI_Comm comm = MPI_COMM_WORLD;
bool root = false;

struct Case
{
  std::string dir;
  double time_end = 10 * dt;
  bool checkpoint = false, restart = false;
  unsigned int output_frequency = 2;
  std::string filename = "restart";
  bool eps_function = true; // false: eps = 1 in the file (the coupling sets it)
};

std::string case_text(const Case &c)
{
  std::ostringstream t;
  t << "set dimension = 2\n"
    << "subsection simulation control\n set method = bdf2\n set time step = " << dt
    << "\n set time end = " << c.time_end
    << "\n set output frequency = " << c.output_frequency
    << "\n set output path = " << c.dir << "\n set output name = channel\nend\n"
    << "subsection restart\n set checkpoint = " << (c.checkpoint ? "true" : "false")
    << "\n set frequency = 5\n set restart = " << (c.restart ? "true" : "false")
    << "\n set filename = " << c.filename << "\nend\n"
    << "subsection mesh\n set grid type = subdivided_hyper_rectangle\n"
    << " set grid arguments = 4,1: 0,0: 4,1: true\n set initial refinement = 2\nend\n"
    << "subsection physical properties\n subsection fluid 0\n"
    << "  set kinematic viscosity = 0.01\n  set density = 1000\n end\nend\n"
    << "subsection cfd-dem\n set vans model = modelA\nend\n"
    << "subsection void fraction\n set mode = function\n subsection function\n"
    << "  set Function expression = "
    << (c.eps_function ? "0.8 + 0.1*sin(x + 3*t)*cos(y)" : "1") << "\n end\nend\n"
    << "subsection boundary conditions\n set number = 3\n"
    << " subsection bc 0\n  set id = 0\n  set type = function\n"
    << "  subsection u\n   set Function expression = 4*y*(1-y)*(1 + 0.5*sin(10*t))\n"
    << "  end\n end\n"
    << " subsection bc 1\n  set id = 2\n  set type = noslip\n end\n"
    << " subsection bc 2\n  set id = 3\n  set type = noslip\n end\nend\n"
    << "subsection non-linear solver\n set solver = newton\n set tolerance = 1e-10\n"
    << " set max iterations = 20\nend\n"
    << "subsection linear solver\n set relative residual = 1e-12\n"
    << " set minimum residual = 1e-15\nend\n"
    << "subsection post-processing\n set axial pressure stations = 4\nend\n";
  return t.str();
}

FluidParameters parameters(const Case &c)
{
  return test::parse_case(case_text(c), "restart.prm");
}

/// The dof values of every locally owned cell of the solution and of the void fraction.
CellValues cell_values(const Solver &s)
{
  CellValues out;
  dealii::Vector<double> v;
  for (const auto &cell : s.dof_handler().active_cell_iterators())
    if (cell->is_locally_owned())
    {
      v.reinit(cell->get_fe().n_dofs_per_cell());
      cell->get_dof_values(s.solution(), v);
      out[cell->id()].assign(v.begin(), v.end());
    }
  for (const auto &cell : s.void_fraction_dof_handler().active_cell_iterators())
    if (cell->is_locally_owned())
    {
      v.reinit(cell->get_fe().n_dofs_per_cell());
      cell->get_dof_values(s.void_fraction(), v);
      auto &o = out[cell->id()];
      o.insert(o.end(), v.begin(), v.end());
    }
  return out;
}

/// max |a - b| / max |a| over all ranks (1e300 when the cells do not match).
double relative_difference(const CellValues &a, const CellValues &b)
{
  double diff = 0, scale = 0;
  bool same_cells = a.size() == b.size();
  for (const auto &[id, va] : a)
  {
    const auto it = b.find(id);
    if (it == b.end() || it->second.size() != va.size())
    {
      same_cells = false;
      continue;
    }
    for (unsigned int i = 0; i < va.size(); ++i)
    {
      diff = std::max(diff, std::abs(va[i] - it->second[i]));
      scale = std::max(scale, std::abs(va[i]));
    }
  }
  diff = dealii::Utilities::MPI::max(diff, comm);
  scale = dealii::Utilities::MPI::max(scale, comm);
  if (dealii::Utilities::MPI::min(same_cells ? 1 : 0, comm) == 0)
    return 1e300;
  return diff / scale;
}

std::string read(const std::string &file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The .pvd without deal.II's line with the date and time of writing.
std::string read_pvd(const std::string &file)
{
  std::istringstream in(read(file));
  std::string out, line;
  while (std::getline(in, line))
    if (line.find("generated by the deal.II library") == std::string::npos)
      out += line + '\n';
  return out;
}

bool check(const bool good, const std::string &what)
{
  if (root)
    std::cout << what << ": " << (good ? "PASS" : "FAIL") << std::endl;
  return good;
}

/// eps of the coupling case at time t, on the solver's void fraction space.
Solver::VectorType coupling_eps(const Solver &s, const double t)
{
  dealii::FunctionParser<2> f(1);
  f.initialize("x,y", "0.7 + 0.2*sin(x + 5*t)*cos(y)", {{"t", t}});
  Solver::VectorType v(s.void_fraction_dof_handler().locally_owned_dofs(), comm);
  dealii::VectorTools::interpolate(s.mapping(), s.void_fraction_dof_handler(), f, v);
  return v;
}

/// The coupling's loop: eps of the next time level, then one step, up to step n.
void coupling_steps(Solver &s, const unsigned int n)
{
  while (s.step_number() < n)
  {
    s.set_void_fraction(coupling_eps(s, s.time() + dt));
    s.advance();
  }
}

/// The message of the InputError that setup() throws on every rank ("" if none).
std::string restart_error(const Case &c)
{
  std::string message;
  try
  {
    Solver s(comm, parameters(c));
    s.setup();
  }
  catch (const eunoe::core::InputError &e)
  {
    message = e.what();
  }
  // Every rank must have thrown the same error (no rank left waiting).
  const int thrown = message.empty() ? 0 : 1;
  if (dealii::Utilities::MPI::min(thrown, comm) !=
      dealii::Utilities::MPI::max(thrown, comm))
    return "(not thrown on every rank)";
  return message;
}

bool contains_all(const std::string &s, const std::vector<std::string> &parts)
{
  bool ok = !s.empty();
  for (const auto &p : parts)
    ok = ok && s.find(p) != std::string::npos;
  return ok;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
  const std::string work = "restart_" + std::to_string(ranks) + "ranks/";
  if (root)
  {
    fs::remove_all(work);
    fs::create_directories(work);
  }
  MPI_Barrier(comm);
  bool ok = true;

  // --- eunoe-fluid's use: run() --------------------------------------------------------
  Case straight;
  straight.dir = work + "straight/";
  Solver a(comm, parameters(straight));
  a.setup();
  a.run();
  const CellValues final_a = cell_values(a);

  Case first = straight;
  first.dir = work + "restarted/";
  first.time_end = 7 * dt;
  first.checkpoint = true;
  {
    Solver b(comm, parameters(first));
    b.setup();
    b.run();
  }
  const std::string header = first.dir + "restart.fluid.checkpoint";
  const std::string mesh1 = first.dir + "restart.fluid.1.triangulation";
  ok =
      check(fs::exists(header) && fs::exists(mesh1) && fs::exists(mesh1 + ".info") &&
                fs::exists(mesh1 + "_fixed.data") &&
                !fs::exists(first.dir + "restart.fluid.tmp.triangulation"),
            "checkpoint at step 5: " + header + " and " + mesh1 + "{,.info,_fixed.data}") &&
      ok;

  Case second = first;
  second.time_end = 10 * dt;
  second.restart = true;
  {
    Solver c(comm, parameters(second));
    c.setup();
    double t5 = 0;
    for (int i = 0; i < 5; ++i)
      t5 += dt;
    ok = check(c.restarted() && c.step_number() == 5 && c.time() == t5,
               "restarted at step " + std::to_string(c.step_number()) + ", t = " +
                   std::to_string(c.time()) + " (need step 5, t = 5 dt exactly)") &&
         ok;
    const double moved = relative_difference(final_a, cell_values(c));
    ok = check(moved > 1e-3, "the state changes between steps 5 and 10 (relative " +
                                 std::to_string(moved) + ", need > 1e-3)") &&
         ok;
    c.run();
    const double d = relative_difference(final_a, cell_values(c));
    std::ostringstream os;
    os << "run(): straight vs checkpoint + restart at step " << c.step_number()
       << ", t = " << c.time() << ": max difference " << d
       << " of the largest value (need <= 1e-12)";
    ok = check(c.step_number() == 10 && c.time() == a.time() && d <= 1e-12, os.str()) && ok;
  }
  if (root)
  {
    const std::string pvd_a = read_pvd(straight.dir + "channel.pvd");
    const bool pvd = pvd_a == read_pvd(first.dir + "channel.pvd") &&
                     pvd_a.find("channel_00005.pvtu") != std::string::npos;
    const bool table = read(straight.dir + "channel_axial_pressure.dat") ==
                           read(first.dir + "channel_axial_pressure.dat") &&
                       !read(first.dir + "channel_axial_pressure.dat").empty();
    ok = check(pvd, ".pvd of the restarted run equals the straight run's") && ok;
    ok = check(table,
               "axial pressure table of the restarted run equals the straight run's") &&
         ok;
  }
  const std::string mesh2 = first.dir + "restart.fluid.2.triangulation";
  ok = check(fs::exists(mesh2 + "_fixed.data") && !fs::exists(mesh1) &&
                 !fs::exists(mesh1 + ".info") && !fs::exists(mesh1 + "_fixed.data") &&
                 read(header).find("generation 2\n") != std::string::npos,
             "the checkpoint of step 10 replaced that of step 5") &&
       ok;
  {
    Solver c(comm, parameters(second)); // time end reached: setup() only
    c.setup();
    const double d = relative_difference(final_a, cell_values(c));
    ok = check(c.step_number() == 10 && c.time() == a.time() && d <= 1e-12,
               "restart from the step-10 checkpoint: step " +
                   std::to_string(c.step_number()) + ", difference " + std::to_string(d)) &&
         ok;
  }

  // --- the coupling's use: advance() with set_void_fraction(), write_checkpoint() -------
  {
    Case k;
    k.dir = work + "coupling/";
    k.output_frequency = 0;
    k.eps_function = false;
    Solver s(comm, parameters(k));
    s.setup();
    s.set_void_fraction(coupling_eps(s, 0.), true);
    coupling_steps(s, 10);
    Solver p(comm, parameters(k));
    p.setup();
    p.set_void_fraction(coupling_eps(p, 0.), true);
    coupling_steps(p, 5);
    p.write_checkpoint();
    k.restart = true;
    Solver r(comm, parameters(k));
    r.setup();
    const unsigned int start = r.step_number();
    coupling_steps(r, 10);
    const double d = relative_difference(cell_values(s), cell_values(r));
    std::ostringstream os;
    os << "coupling loop: straight vs write_checkpoint() at step " << start
       << " + restart: max difference " << d << " (need <= 1e-12)";
    ok = check(start == 5 && r.time() == s.time() && d <= 1e-12, os.str()) && ok;
  }

  // --- damaged and missing checkpoints ----------------------------------------------
  const auto damaged = [&](const std::string &file, const std::string &what, auto damage,
                           const std::vector<std::string> &expect)
  {
    std::string saved;
    if (root)
    {
      saved = read(file);
      std::string d = damage(saved);
      std::ofstream(file, std::ios::binary | std::ios::trunc) << d;
    }
    MPI_Barrier(comm);
    const std::string message = restart_error(second);
    MPI_Barrier(comm);
    if (root)
      std::ofstream(file, std::ios::binary | std::ios::trunc) << saved;
    MPI_Barrier(comm);
    std::vector<std::string> parts = {"restart.prm", "restart/filename", file};
    parts.insert(parts.end(), expect.begin(), expect.end());
    return check(contains_all(message, parts), what + ": '" + message + "'");
  };
  const auto half = [](const std::string &s) { return s.substr(0, s.size() / 2); };
  const auto flip = [](std::string s)
  {
    s[s.size() / 2] ^= 0x10;
    return s;
  };
  ok = damaged(header, "truncated header", half, {"truncated"}) && ok;
  ok = damaged(mesh2 + "_fixed.data", "truncated mesh data", half, {"truncated"}) && ok;
  ok = damaged(mesh2, "corrupted p4est file", flip, {"corrupt"}) && ok;
  {
    Case missing = second;
    missing.filename = "nothere";
    const std::string message = restart_error(missing);
    ok = check(contains_all(message, {"restart.prm", "restart/filename",
                                      first.dir + "nothere.fluid.checkpoint"}),
               "missing checkpoint: '" + message + "'") &&
         ok;
  }
  // After the damage was undone the checkpoint is good again (the checks above did not
  // fail for another reason).
  ok = check(restart_error(second).empty(), "the repaired checkpoint restarts") && ok;

  // Through the program (one rank): exit status 2, the message on stderr.
  if (ranks == 1)
  {
    const char *bin = std::getenv("EUNOE_BINARY_DIR");
    const std::string program = std::string(bin ? bin : ".") + "/bin/eunoe-fluid";
    Case missing = second;
    missing.filename = "nothere";
    const std::string prm = work + "missing.prm", log = work + "missing.log";
    std::ofstream(prm) << case_text(missing);
    const int status = std::system((program + " " + prm + " > " + log + " 2>&1").c_str());
    const std::string output = read(log);
    const bool good =
        WIFEXITED(status) && WEXITSTATUS(status) == 2 &&
        contains_all(output, {prm, "restart/filename", "nothere.fluid.checkpoint"});
    ok = check(good, "eunoe-fluid with a missing checkpoint: exit " +
                         std::to_string(WEXITSTATUS(status)) + ", '" +
                         output.substr(0, output.find('\n')) + "'") &&
         ok;
  }
  if (root)
    std::cout << (ok ? "all PASS" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
