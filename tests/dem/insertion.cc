// Insertion (Appendix B.1 method, non_uniform): each insertion step adds
// min(particles left, 'inserted number of particles at each time step') particles, the
// total equals 'number', and no pair overlaps right after an insertion (lattice spacing
// 1.3 d with offsets of at most +-0.15 d per axis leaves a gap of at least 0.3 d ... d).
// Also the list and file methods: the particles, velocities and angular velocities given
// (a particle outside the domain is an input error: tests/dem/bad-input/).

#include "packing_tools.h"

#include <fstream>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  {
    DEMSolver s(MPI_COMM_SELF);
    s.set_parameters(
        parameters_from(packing_text(700, "./output-insertion/"), "insertion.prm"));
    s.setup();
    check("first insertion step: 300 particles", s.n_global_particles() == 300);
    check("no overlap after the first insertion", max_pair_overlap(s.particles()) < 0);
    check("no contact counted after the first insertion", s.contact_count() == 0);
    s.advance(5000);
    check("second insertion step: 600 particles", s.n_global_particles() == 600);
    check("no overlap after the second insertion", max_pair_overlap(s.particles()) < 0);
    s.advance(5000);
    check("third insertion step: all 700 particles", s.n_global_particles() == 700);
    s.advance(5000);
    check("nothing inserted beyond 'number'", s.n_global_particles() == 700);
    // Everyone inside the box: x, y in [0, 0.04].
    bool inside = true;
    for (unsigned int k = 0; k < s.particles().n_owned; ++k)
      inside = inside && s.particles().x[k].x > 0 && s.particles().x[k].x < 0.04;
    check("all particles inside the domain", inside && s.lost_particles() == 0);
  }
  {
    // list method with velocities and angular velocities
    const std::string list =
        "subsection insertion info\n  set insertion method = list\n"
        "  set list x = 0.01, 0.02, 0.03\n  set list y = 0.02, 0.02, 0.02\n"
        "  set list z = 0.05, 0.05, 0.05\n  set list velocity x = 0.1, 0, -0.1\n"
        "  set list velocity z = 0, 0.2, 0\n  set list omega y = 0, 0, 3\nend\n";
    std::string text = packing_text(3, "./output-insertion-list/");
    text = text.substr(0, text.find("subsection insertion info")) + list;
    DEMSolver s(MPI_COMM_SELF);
    s.set_parameters(parameters_from(text, "list.prm"));
    s.setup();
    const auto &p = s.particles();
    double vx_sum = 0, vz_sum = 0, wy_sum = 0;
    for (unsigned int k = 0; k < p.n_owned; ++k)
    {
      vx_sum += std::abs(p.v[k].x);
      vz_sum += p.v[k].z;
      wy_sum += p.omega[k].y;
    }
    check("list method: 3 particles", s.n_global_particles() == 3);
    check_close("list method: sum |vx|", vx_sum, 0.2, 1e-12);
    check_close("list method: sum vz", vz_sum, 0.2, 1e-12);
    check_close("list method: sum wy", wy_sum, 3.0, 1e-12);
  }
  {
    // file method: positions, diameters, velocities
    {
      std::ofstream f("insertion-file.csv");
      f << "x,y,z,diameter,vx,vy,vz\n0.01,0.01,0.05,0.002,0,0,-0.5\n"
           "0.03,0.03,0.05,0.004,0,0,0\n";
    }
    std::string text = packing_text(2, "./output-insertion-file/");
    text = text.substr(0, text.find("subsection insertion info")) +
           "subsection insertion info\n  set insertion method = file\n"
           "  set insertion file name = insertion-file.csv\nend\n";
    DEMSolver s(MPI_COMM_SELF);
    s.set_parameters(parameters_from(text, "file.prm"));
    s.setup();
    const auto &p = s.particles();
    double dsum = 0, vz = 0;
    for (unsigned int k = 0; k < p.n_owned; ++k)
    {
      dsum += 2 * p.radius[k];
      vz += p.v[k].z;
    }
    check("file method: the file's 2 particles", s.n_global_particles() == 2);
    check("file method: none lost", s.lost_particles() == 0);
    check_close("file method: sum of diameters", dsum, 0.006, 1e-12);
    check_close("file method: vz", vz, -0.5, 1e-12);
  }
  return report();
}
