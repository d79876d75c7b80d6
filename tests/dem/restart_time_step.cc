// Simulated time across a restart with another time step, and a time end that is not a
// multiple of the time step (issue 10, item 3; issue 9 section 3).
// 1. A sphere rests on a floating wall (z = 2 cm) that is active until 0.15 s. The run
//    with dt = 1e-5 s writes a checkpoint at step 10000 (t = 0.1 s); the restart uses
//    dt = 2e-5 s. The restarted run is at t = 0.1 s (not 10000 x 2e-5 = 0.2 s), the wall
//    still holds the sphere at 0.148 s (2400 steps later), and after 0.15 s the sphere
//    falls through onto the floor (2 cm in 0.064 s), resting there at 0.5 s (the bounces
//    with e = 0.5 last about 2 v / g = 0.13 s).
// 2. time end = 0.01234 s with dt = 1e-4 s, a free fall without contact: the run ends at
//    t = 0.01234 s exactly, after 123 full steps and one shortened to 4e-5 s (Lethe's
//    transient time control does the same), logs the end time and the step count, writes
//    the last step's output although the output frequency (50) does not divide 124, and
//    velocity Verlet gives v = -g t_end (exact for a constant force) at the shortened end.

#include "sphere_on_plane_tools.h"

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;
namespace fs = std::filesystem;

namespace
{
std::string control(const std::string &time_end, unsigned int output_frequency,
                    const std::string &path)
{
  return "  set time end = " + time_end +
         "\n  set log frequency = 100000000\n  set output frequency = " +
         std::to_string(output_frequency) + "\n  set output path = " + path + "\n";
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double r = 0.5 * sphere_d, wall_z = 0.02;
  {
    const std::string path = "./output-restart-dt/";
    fs::remove_all(path);
    const std::string wall =
        "subsection floating walls\n  set number of floating walls = 1\n"
        "  subsection wall 0\n    subsection point on wall\n      set z = " +
        num(wall_z) +
        "\n    end\n    subsection normal vector\n      set nz = 1\n    end\n"
        "    set start time = 0\n    set end time = 0.15\n  end\nend\n";
    const double z0 = wall_z + r - static_overlap();
    {
      const std::string restart = "subsection restart\n  set checkpoint = true\n"
                                  "  set frequency = 10000\n  set filename = " +
                                  path + "dt\nend\n";
      DEMSolver a(MPI_COMM_SELF);
      a.set_parameters(parameters_from(sphere_on_plane_text(z0, 0, 0, 0.5, 0.1, 0.0,
                                                            "no_resistance", wall + restart,
                                                            1e-5, control("10", 0, path)),
                                       "a.prm"));
      a.setup();
      a.advance(10000);
    }
    const std::string restart = "subsection restart\n  set restart = true\n"
                                "  set filename = " +
                                path + "dt\nend\n";
    DEMSolver b(MPI_COMM_SELF);
    b.set_parameters(
        parameters_from(sphere_on_plane_text(z0, 0, 0, 0.5, 0.1, 0.0, "no_resistance",
                                             wall + restart, 2e-5, control("10", 0, path)),
                        "b.prm"));
    b.setup();
    std::cout << "restarted at step " << b.step() << ", t = " << b.time() << " s\n";
    check_close("time after the restart with dt = 2e-5 s (s)", b.time(), 0.1, 1e-14);
    b.advance(2400);
    check_close("time 2400 steps of 2e-5 s later (s)", b.time(), 0.148, 1e-12);
    const auto &p = b.particles();
    check_close("at 0.148 s the floating wall still holds the sphere: height (m)", p.x[0].z,
                z0, 1e-4);
    b.advance(17600);
    check_close("time at the end (s)", b.time(), 0.5, 1e-12);
    check_close("after the wall's end time (0.15 s) the sphere rests on the floor: "
                "height (m)",
                p.x[0].z, r - static_overlap(), 1e-4);
  }
  {
    const std::string path = "./output-time-end/";
    fs::remove_all(path);
    DEMSolver s(MPI_COMM_SELF);
    s.set_parameters(
        parameters_from(sphere_on_plane_text(0.05, 0, 0, 0.5, 0.1, 0.0, "no_resistance", "",
                                             1e-4, control("0.01234", 50, path)),
                        "end.prm"));
    std::ostringstream log;
    auto *old = std::cout.rdbuf(log.rdbuf());
    s.run();
    std::cout.rdbuf(old);
    std::cout << log.str();
    std::cout.precision(17);
    std::cout << "ended at t = " << s.time() << " s, step " << s.step() << "\n";
    check_close("end time (s)", s.time(), 0.01234, 1e-14);
    check("124 steps (123 of 1e-4 s, one of 4e-5 s)", s.step() == 124);
    check_close("velocity at the end = -g t_end (m/s)", s.particles().v[0].z, -g * 0.01234,
                1e-12);
    check("the log states the exact end time and the step count",
          log.str().find("t = 0.01234 s") != std::string::npos &&
              log.str().find("124 steps") != std::string::npos);
    check("the log says that the last step was shortened",
          log.str().find("shortened") != std::string::npos);
    std::ifstream pvd(path + "out_particles.pvd");
    std::stringstream pvd_text;
    pvd_text << pvd.rdbuf();
    check("the last step's output is written (out_particles.pvd has t = 0.01234)",
          pvd_text.str().find("timestep=\"0.01234\"") != std::string::npos);
  }
  return report();
}
