// Bad input gives a clear error naming the file, the key and what is allowed, and
// eunoe-fluid exits with status 2: an unknown key, a negative viscosity, a boundary id
// the mesh lacks (checked in-process), and the same three through the program.
#include "parse_case.h"

#include <eunoe/core/input_error.h>
#include <eunoe/fluid/solver/fluid_dynamics_vans.h>

#include <deal.II/base/mpi.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sys/wait.h>

using namespace eunoe::fluid;

namespace
{
const std::string base = "set dimension = 2\n"
                         "subsection mesh\n set grid type = hyper_cube\n"
                         " set grid arguments = 0:1:true\nend\n";

struct BadCase
{
  std::string name, text;
  std::vector<std::string> must_contain;
};

std::string run_in_process(const BadCase &c)
{
  try
  {
    const auto parameters = test::parse_case(c.text, c.name);
    FluidDynamicsVANS<2> solver(MPI_COMM_SELF, parameters);
    solver.setup();
  }
  catch (const eunoe::core::InputError &e)
  {
    return e.what();
  }
  return "";
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::vector<BadCase> cases = {
      {"unknown_key.prm",
       base + "subsection physical properties\n subsection fluid 0\n  set viscosity = 1\n "
              "end\nend\n",
       {"unknown_key.prm", "viscosity"}},
      {"negative_viscosity.prm",
       base + "subsection physical properties\n subsection fluid 0\n"
              "  set kinematic viscosity = -1e-6\n end\nend\n",
       {"negative_viscosity.prm", "kinematic viscosity", "> 0"}},
      {"missing_boundary.prm",
       base + "subsection boundary conditions\n set number = 1\n subsection bc 0\n"
              "  set id = 7\n  set type = noslip\n end\nend\n",
       {"missing_boundary.prm", "bc 0/id", "7", "0, 1, 2, 3"}}};
  bool ok = true;
  for (const auto &c : cases)
  {
    const std::string message = run_in_process(c);
    bool good = !message.empty();
    for (const auto &s : c.must_contain)
      good = good && message.find(s) != std::string::npos;
    std::cout << c.name << ": '" << message << "' " << (good ? "PASS" : "FAIL")
              << std::endl;
    ok = ok && good;
  }
  // The program: exit status 2 and the message on stderr.
  const char *bin = std::getenv("EUNOE_BINARY_DIR");
  const std::string program = std::string(bin ? bin : ".") + "/bin/eunoe-fluid";
  if (!std::ifstream(program))
  {
    std::cout << "FAIL: " << program << " not built" << std::endl;
    return 1;
  }
  for (const auto &c : cases)
  {
    std::ofstream(c.name) << c.text;
    const std::string log = c.name + ".log";
    const int status =
        std::system((program + " " + c.name + " > " + log + " 2>&1").c_str());
    std::ifstream in(log);
    const std::string output((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
    const bool good = WIFEXITED(status) && WEXITSTATUS(status) == 2 &&
                      output.find(c.must_contain[1]) != std::string::npos;
    std::cout << "eunoe-fluid " << c.name << ": exit " << WEXITSTATUS(status) << ", '"
              << output.substr(0, output.find('\n')) << "' " << (good ? "PASS" : "FAIL")
              << std::endl;
    ok = ok && good;
  }
  return ok ? 0 : 1;
}
