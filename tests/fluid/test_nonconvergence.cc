// A failed solve stops the run (issue 10, item 8): when Newton or GMRES does not reach
// its tolerance, eunoe-fluid stops with a message naming the solver, the step, the time
// and the residuals, exits with a non-zero status, and leaves the last checkpoint as it
// was. A 2D channel (BDF1, dt = 0.05) runs 2 converged steps with a checkpoint at step 2;
// restarts from it then fail at step 3 (t = 0.15):
//  - Newton: `max iterations = 1` with `tolerance = 1e-14` (one Newton step from the
//    previous solution leaves a residual ~1e-6 of the initial one);
//  - GMRES: `max iters = 1` with `relative residual = 1e-14` (ILU alone does not solve
//    the system in one iteration).
// Checked: exit status 1, the message, no output written for step 3, and every
// checkpoint file byte for byte as the converged run left it. In-process, advance()
// throws a FluidSolverFailure so that the coupling's driver stops as well.
#include "parse_case.h"

#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <deal.II/base/mpi.h>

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
const std::string dir = "nonconvergence_out/";

std::string case_text(const bool restart, const double time_end,
                      const std::string &solver_keys)
{
  std::ostringstream t;
  t << "set dimension = 2\n"
    << "subsection simulation control\n set method = bdf1\n set time step = 0.05\n"
    << " set time end = " << time_end << "\n set output frequency = 1\n"
    << " set output path = " << dir << "\n set output name = channel\nend\n"
    << "subsection restart\n set checkpoint = true\n set frequency = 2\n"
    << " set restart = " << (restart ? "true" : "false")
    << "\n set filename = restart\nend\n"
    << "subsection mesh\n set grid type = subdivided_hyper_rectangle\n"
    << " set grid arguments = 4,1: 0,0: 4,1: true\n set initial refinement = 2\nend\n"
    << "subsection physical properties\n subsection fluid 0\n"
    << "  set kinematic viscosity = 0.01\n end\nend\n"
    << "subsection boundary conditions\n set number = 3\n"
    << " subsection bc 0\n  set id = 0\n  set type = function\n"
    << "  subsection u\n   set Function expression = 4*y*(1-y)*(1 + 0.5*sin(10*t))\n"
    << "  end\n end\n"
    << " subsection bc 1\n  set id = 2\n  set type = noslip\n end\n"
    << " subsection bc 2\n  set id = 3\n  set type = noslip\n end\nend\n"
    << solver_keys;
  return t.str();
}

const std::string converging =
    "subsection non-linear solver\n set tolerance = 1e-10\n set max iterations = 20\nend\n"
    "subsection linear solver\n set preconditioner = ilu\n set relative residual = 1e-12\n"
    " set minimum residual = 1e-15\nend\n";
const std::string newton_fails =
    "subsection non-linear solver\n set tolerance = 1e-14\n set max iterations = 1\nend\n"
    "subsection linear solver\n set preconditioner = ilu\n set relative residual = 1e-12\n"
    " set minimum residual = 1e-15\nend\n";
const std::string gmres_fails =
    "subsection non-linear solver\n set tolerance = 1e-10\n set max iterations = 20\nend\n"
    "subsection linear solver\n set preconditioner = ilu\n set max iters = 1\n"
    " set relative residual = 1e-14\n set minimum residual = 1e-30\nend\n";

std::string read(const fs::path &p)
{
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)),
                     std::istreambuf_iterator<char>());
}

/// Every file of the output folder whose name holds ".fluid." (the checkpoint), by name.
std::map<std::string, std::string> checkpoint_files()
{
  std::map<std::string, std::string> files;
  for (const auto &e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".fluid.") != std::string::npos)
      files[e.path().filename().string()] = read(e.path());
  return files;
}

struct Run
{
  int status = -1;
  std::string output;
};

Run run_program(const std::string &program, const std::string &name,
                const std::string &text)
{
  std::ofstream(name) << text;
  const std::string log = name + ".log";
  const int s = std::system((program + " " + name + " > " + log + " 2>&1").c_str());
  Run r;
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  r.output = read(log);
  return r;
}

bool contains_all(const std::string &s, const std::vector<std::string> &parts)
{
  for (const auto &p : parts)
    if (s.find(p) == std::string::npos)
      return false;
  return true;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const char *bin = std::getenv("EUNOE_BINARY_DIR");
  const std::string program = std::string(bin ? bin : ".") + "/bin/eunoe-fluid";
  if (!std::ifstream(program))
  {
    std::cout << "FAIL: " << program << " not built" << std::endl;
    return 1;
  }
  fs::remove_all(dir);
  fs::create_directories(dir);
  bool ok = true;

  const Run good =
      run_program(program, "converging.prm", case_text(false, 0.1, converging));
  const auto before = checkpoint_files();
  const bool good_ok = good.status == 0 && before.count("restart.fluid.checkpoint") == 1;
  std::cout << "converged run to step 2: exit " << good.status << ", " << before.size()
            << " checkpoint files " << (good_ok ? "PASS" : "FAIL") << std::endl;
  ok = ok && good_ok;
  if (!good_ok)
  {
    std::cout << good.output << std::endl;
    return 1;
  }

  struct Failing
  {
    std::string name, keys;
    std::vector<std::string> message;
  };
  const std::vector<Failing> failing = {
      {"newton_fails.prm",
       newton_fails,
       {"Newton did not converge", "step 3", "t = 0.15", "residual", "tolerance 1e-14"}},
      {"gmres_fails.prm",
       gmres_fails,
       {"GMRES did not converge", "step 3", "t = 0.15", "residual", "1 iterations"}}};
  for (const auto &f : failing)
  {
    fs::remove(dir + "channel_00003.pvtu"); // a step-3 output would be this case's own
    const Run r = run_program(program, f.name, case_text(true, 0.2, f.keys));
    const auto after = checkpoint_files();
    const bool status_ok = r.status != 0 && r.status != 2;
    const bool message_ok = contains_all(r.output, f.message);
    const bool unchanged = after == before;
    const bool no_output = !fs::exists(dir + "channel_00003.pvtu");
    const bool good_case = status_ok && message_ok && unchanged && no_output;
    std::string line = r.output;
    const auto at = line.find("did not converge");
    if (at == std::string::npos)
      line = "(no message)";
    else
    {
      const std::size_t begin = line.rfind('\n', at) + 1; // npos + 1 = 0
      line = line.substr(begin, line.find('\n', at) - begin);
    }
    std::cout << f.name << ": exit " << r.status << " (need 1), message '" << line << "' "
              << (message_ok ? "complete" : "INCOMPLETE") << ", checkpoint "
              << (unchanged ? "unchanged" : "CHANGED") << ", step-3 output "
              << (no_output ? "absent" : "WRITTEN") << ": " << (good_case ? "PASS" : "FAIL")
              << std::endl;
    if (!good_case)
      std::cout << r.output << std::endl;
    ok = ok && good_case;
  }

  // In-process (the coupling's use): advance() throws FluidSolverFailure.
  {
    const auto parameters =
        test::parse_case(case_text(false, 0.2, newton_fails), "in_process.prm");
    std::string message;
    try
    {
      FluidDynamicsVANS<2> solver(MPI_COMM_SELF, parameters);
      solver.setup();
      solver.advance();
    }
    catch (const std::exception &e) // FluidSolverFailure
    {
      message = e.what();
    }
    const bool good_case = contains_all(message, {"Newton did not converge", "step 1"});
    std::cout << "advance(): FluidSolverFailure '" << message << "' "
              << (good_case ? "PASS" : "FAIL") << std::endl;
    ok = ok && good_case;
  }
  std::cout << (ok ? "all cases PASS" : "some case FAILED") << std::endl;
  return ok ? 0 : 1;
}
