// Binary head-on collisions, particle-particle and particle-wall, e = 0.2, 0.5, 0.9:
// the rebound velocity agrees with LIGGGHTS 3.8 (pair_style gran model hertz tangential
// history) within 1 %. The LIGGGHTS numbers are in reference/liggghts/ (inputs, script
// and liggghts-collisions.csv), so this test does not need LIGGGHTS.

#include "collision_tools.h"

#include <fstream>
#include <sstream>

using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string csv =
      env_dir("EUNOE_SOURCE_DIR") + "/tests/dem/reference/liggghts/liggghts-collisions.csv";
  std::ifstream in(csv);
  check("reference file " + csv + " is readable", static_cast<bool>(in));
  std::string line;
  std::getline(in, line); // header
  int compared = 0;
  while (std::getline(in, line))
  {
    std::stringstream ss(line);
    std::string kase, e_s, v_s, reb_s, eff_s, dur_s, ov_s;
    std::getline(ss, kase, ',');
    std::getline(ss, e_s, ',');
    std::getline(ss, v_s, ',');
    std::getline(ss, reb_s, ',');
    std::getline(ss, eff_s, ',');
    std::getline(ss, dur_s, ',');
    std::getline(ss, ov_s, ',');
    const double e = std::stod(e_s);
    if (e >= 1.0)
      continue; // the elastic case is checked against the analytic Hertz solution
    const bool wall = kase == "particle_wall";
    const auto r = run_collision(wall, e, 1e-7);
    const std::string label = kase + ", e = " + e_s;
    check_close(label + ": rebound speed (m/s)", r.rebound_speed, std::stod(reb_s), 0.01);
    check_close(label + ": contact duration (s)", r.contact_duration, std::stod(dur_s),
                0.01);
    check_close(label + ": maximum overlap (m)", r.max_overlap, std::stod(ov_s), 0.01);
    ++compared;
  }
  check("six LIGGGHTS cases compared", compared == 6);
  return report();
}
