// Run guards of eunoe-fluid-particles (issue 11), through the program on one rank.
// A good run of 64 settling spheres writes the coupled checkpoint `coupled` after its
// one fluid step. Then, in the same output path:
//  - packed: eight 8 mm spheres (10 mm apart, not overlapping) at the centres of 2.5 mm
//    cells, smoothing 0: each such cell holds 17 times its volume in solid (PCM: eps_K =
//    -16), so the projected void fraction at the particles is negative. The run must
//    stop at its first step with exit status 1 and a message naming the void fraction,
//    the time, a position and the fluid cell;
//  - newton: the good case restarted from `coupled` with Newton limited to one
//    iteration at tolerance 1e-14: FluidSolverFailure, exit status 1, the solver's
//    message, no uncaught-exception warning of deal.II's timer.
// After each, every file of the output path but the time-series CSV is byte for byte
// what the good run left (the last good checkpoint is intact).
#include "coupling_case.h"

#include <eunoe/core/file_checksum.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sys/wait.h>

using namespace eunoe;

namespace
{
const std::string out = "./output-coupling-guards/";

coupling::test::BoxCase good_case()
{
  coupling::test::BoxCase c;
  c.number = 64;
  c.insertion =
      "  set insertion method = uniform\n"
      "  set inserted number of particles at each time step = 64\n"
      "  set insertion frequency = 1\n"
      "  set insertion box minimum x = 0.01\n  set insertion box minimum y = 0.01\n"
      "  set insertion box minimum z = 0.01\n  set insertion box maximum x = 0.03\n"
      "  set insertion box maximum y = 0.03\n  set insertion box maximum z = 0.03\n"
      "  set insertion distance threshold = 2\n";
  c.cfd_dem = "  set coupling frequency = 20\n";
  c.output_path = out;
  c.extra = "subsection restart\n  set checkpoint = true\n  set frequency = 1\n"
            "  set filename = coupled\nend\n";
  return c;
}

std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> listing()
{
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> m;
  for (const auto &e : std::filesystem::directory_iterator(out))
  {
    const std::string name = e.path().filename().string();
    if (name.find("time_series") != std::string::npos)
      continue;
    std::uint64_t size = 0, hash = 0;
    core::file_checksum(e.path().string(), size, hash);
    m[name] = {size, hash};
  }
  return m;
}

/// Runs the program on @p text; its exit status and its output.
std::pair<int, std::string> run(const std::string &name, const std::string &text)
{
  const char *bin = std::getenv("EUNOE_BINARY_DIR");
  const std::string program = std::string(bin ? bin : ".") + "/bin/eunoe-fluid-particles";
  std::ofstream(name) << text;
  const int status =
      std::system((program + " " + name + " > " + name + ".log 2>&1").c_str());
  std::ifstream in(name + ".log");
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          std::string(std::istreambuf_iterator<char>(in), {})};
}

bool expect_stop(const std::string &name, const std::string &text,
                 const std::vector<std::string> &named,
                 const std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> &good)
{
  const auto [status, log] = run(name, text);
  bool ok = status == 1 && listing() == good &&
            log.find("uncaught exception") == std::string::npos;
  for (const auto &n : named)
    ok = ok && log.find(n) != std::string::npos;
  const std::size_t at = log.find("error: ");
  std::printf(
      "%s: exit %d, '%s', checkpoint files unchanged: %s; %s\n", name.c_str(), status,
      at == std::string::npos ? "" : log.substr(at, log.find('\n', at) - at).c_str(),
      listing() == good ? "yes" : "NO", ok ? "ok" : "FAILED");
  if (!ok)
    std::printf("%s\n", log.c_str());
  return ok;
}
} // namespace

int main()
{
  std::filesystem::remove_all(out);
  const auto [status, log] = run("good.prm", coupling::test::case_text(good_case()));
  const bool written =
      status == 0 && std::filesystem::exists(out + "coupled.cfd-dem.checkpoint");
  std::printf("good run: exit %d, coupled checkpoint written: %s\n", status,
              written ? "ok" : "FAILED");
  if (!written)
  {
    std::printf("%s\n", log.c_str());
    return 1;
  }
  const auto good = listing();
  bool ok = true;

  coupling::test::BoxCase packed = good_case();
  packed.refinement = 4; // 2.5 mm cells
  packed.diameter = 8e-3;
  packed.number = 8;
  packed.gz = 0;
  packed.insertion = "  set insertion method = list\n"
                     "  set list x = 0.01125, 0.02125, 0.01125, 0.02125, 0.01125, 0.02125, "
                     "0.01125, 0.02125\n"
                     "  set list y = 0.01125, 0.01125, 0.02125, 0.02125, 0.01125, 0.01125, "
                     "0.02125, 0.02125\n"
                     "  set list z = 0.01125, 0.01125, 0.01125, 0.01125, 0.02125, 0.02125, "
                     "0.02125, 0.02125\n";
  ok &= expect_stop("packed.prm", coupling::test::case_text(packed),
                    {"void fraction at particle", "outside (0, 1]", "t = 0 s", "position (",
                     "fluid cell", "last checkpoint"},
                    good);

  coupling::test::BoxCase newton = good_case();
  newton.time_end = 2e-3;
  newton.extra = "subsection restart\n  set restart = true\n  set checkpoint = true\n"
                 "  set frequency = 1\n  set filename = coupled\nend\n"
                 "subsection non-linear solver\n  set max iterations = 1\n"
                 "  set tolerance = 1e-14\nend\n";
  ok &= expect_stop("newton.prm", coupling::test::case_text(newton),
                    {"Newton", "last checkpoint"}, good);
  return ok ? 0 : 1;
}
