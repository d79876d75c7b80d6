// A gmsh mesh as the DEM's container: a box written as a .msh file (deal.II GridOut) and
// read back through 'type = gmsh'. A sphere dropped into it comes to rest on its floor at
// the Hertz static overlap (within 1 %), and the box has its six walls.

#include "sphere_on_plane_tools.h"

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_out.h>
#include <deal.II/grid/tria.h>

#include <fstream>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  {
    dealii::Triangulation<3> box;
    dealii::GridGenerator::hyper_rectangle(box, dealii::Point<3>(-0.02, -0.02, 0),
                                           dealii::Point<3>(0.02, 0.02, 0.04), true);
    box.refine_global(1);
    std::ofstream out("box.msh");
    dealii::GridOut().write_msh(box, out);
  }
  const double r = 0.5 * sphere_d;
  std::string text = "subsection simulation control\n  set time step = 1e-5\n"
                     "  set time end = 1\n  set log frequency = 100000000\n"
                     "  set output frequency = 0\n  set output boundaries = false\n"
                     "  set output path = ./output-gmsh/\nend\n";
  text += material_block(sphere_d, sphere_rho, sphere_Y, 0.5, 0.1, 0.0, 1, 0, 0, -g);
  text += "subsection mesh\n  set type = gmsh\n  set file name = box.msh\nend\n";
  text += "subsection insertion info\n  set insertion method = list\n  set list x = 0.003\n"
          "  set list y = -0.004\n  set list z = 0.01\nend\n";
  DEMSolver s(MPI_COMM_SELF);
  s.set_parameters(parameters_from(text, "gmsh.prm"));
  s.setup();
  s.advance(50000);
  const auto &p = s.particles();
  check_close("static overlap on the gmsh floor (m)", r - p.x[0].z, static_overlap(), 0.01);
  check("the sphere stayed in the box", s.n_global_particles() == 1);
  return report();
}
