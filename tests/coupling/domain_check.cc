// One column for the DEM and the fluid (issue 18, section 1), on the octagon of
// subdivided_cylinder 2:0.02:0.02 at refinement 1 (R = 2 cm, length 4 cm):
//  (1) a coupled run whose DEM walls are the exact cylinder (mesh/particle walls =
//      exact_cylinder) refuses to start: exit 2, the key named, both volumes in the
//      message (DEM pi R^2 L = 5.02655e-05 m^3, fluid 2 sqrt(2) R^2 L = 4.52548e-05 m^3,
//      the octagon of the Q1 cells), nothing written;
//  (2) a DEM checkpoint packed in the exact cylinder, with one particle against the
//      cylinder at a face's middle (overlapping the face by 1.5 mm, half its diameter)
//      and one whose centre lies outside the octagon, is refused by the coupled run
//      (void fraction/dem file name) and by eunoe-particles' restart (restart/filename):
//      exit 2, the count and the ids of those two particles named, not the others (one
//      on the axis, one against the cylinder at a vertex of the octagon, where it
//      overlaps the faces by 3.8 % of its diameter, a contact), nothing written;
//  (3) a checkpoint packed in the faces (the other two particles) starts and runs.
#include <eunoe/core/mesh.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace
{
namespace fs = std::filesystem;
const double R = 0.02, L = 0.04, d = 3.09e-3, r = 0.5 * d;
bool ok = true;

void expect(const std::string &what, const bool good)
{
  std::cout << (good ? "ok   " : "FAIL ") << what << std::endl;
  ok = ok && good;
}

std::string number(const double v)
{
  char b[32];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

struct Particle
{
  double x, y, z;
};

/// Centre at axial x, radial distance rho, angle phi (radians) in the (y, z) plane.
Particle at(const double x, const double rho, const double phi)
{
  return {x, rho * std::cos(phi), rho * std::sin(phi)};
}

/// The sections the DEM and the coupling share: the mesh (with @p walls as its particle
/// walls, none: the default), the particles (inserted from a list, or with @p
/// from_checkpoint read from the checkpoint: no insertion, as
/// examples/lsfb-alumina/lift.prm), time step and output path.
std::string dem_sections(const std::string &output, const std::vector<Particle> &ps,
                         const std::string &walls, const double dt,
                         const bool from_checkpoint = false)
{
  std::string xs, ys, zs;
  for (const auto &p : ps)
  {
    xs += (xs.empty() ? "" : ", ") + number(p.x);
    ys += (ys.empty() ? "" : ", ") + number(p.y);
    zs += (zs.empty() ? "" : ", ") + number(p.z);
  }
  return "set dimension = 3\n"
         "subsection simulation control\n  set time step = " +
         number(dt) + "\n  set time end = " + number(dt) +
         "\n  set output frequency = 0\n  set output boundaries = false\n"
         "  set output path = " +
         output +
         "\nend\n"
         "subsection mesh\n  set type = dealii\n  set grid type = subdivided_cylinder\n"
         "  set grid arguments = 2:0.02:0.02\n  set initial refinement = 1\n" +
         (walls.empty() ? "" : "  set particle walls = " + walls + "\n") +
         "end\n"
         "subsection lagrangian physical properties\n  set gx = -9.81\n  set gy = 0\n"
         "  set gz = 0\n  set number of particle types = 1\n"
         "  subsection particle type 0\n    set diameter = " +
         number(d) + "\n    set number = " + std::to_string(ps.size()) +
         "\n    set density particles = 3586\n  end\nend\n" +
         (from_checkpoint
              ? std::string()
              : "subsection insertion info\n  set insertion method = list\n"
                "  set list x = " +
                    xs + "\n  set list y = " + ys + "\n  set list z = " + zs + "\nend\n");
}

/// The DEM checkpoint's prefix is relative to the working folder (as in Lethe): each case
/// keeps its checkpoint in its own output folder, <output>dem.
std::string restart_section(const std::string &output, const bool restart)
{
  return "subsection restart\n  set checkpoint = true\n  set frequency = 1\n"
         "  set filename = " +
         output + "dem\n  set restart = " + (restart ? "true" : "false") + "\nend\n";
}

/// A coupled case on the same mesh: water at rest (no-slip hull and floor, natural top),
/// one fluid step of 1 ms.
std::string coupled_text(const std::string &output, const std::vector<Particle> &ps,
                         const std::string &walls, const bool read_dem)
{
  return dem_sections(output, ps, walls, 1e-3, read_dem) +
         "subsection physical properties\n  subsection fluid 0\n"
         "    set kinematic viscosity = 1e-6\n    set density = 1000\n  end\nend\n"
         "subsection void fraction\n  set mode = pcm\n  set l2 smoothing length = 0.005\n" +
         std::string(read_dem ? "  set read dem = true\n  set dem file name = " + output +
                                    "dem\n"
                              : "") +
         "end\n"
         "subsection boundary conditions\n  set number = 3\n"
         "  subsection bc 0\n    set id = 0\n    set type = noslip\n  end\n"
         "  subsection bc 1\n    set id = 1\n    set type = noslip\n  end\n"
         "  subsection bc 2\n    set id = 2\n    set type = outlet\n  end\nend\n"
         "subsection cfd-dem\n  set coupling frequency = 100\nend\n"
         "subsection non-linear solver\n  set verbosity = quiet\nend\n";
}

struct Run
{
  int status = -1;
  std::string text;
};

Run run(const std::string &program, const std::string &name, const std::string &text)
{
  std::ofstream(name) << text;
  const std::string log = name + ".log";
  const int s = std::system((program + " " + name + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  Run out;
  out.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  out.text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::cout << "  " << name << ": exit " << out.status << ": "
            << out.text.substr(0, out.text.find('\n')) << std::endl;
  return out;
}

bool has(const std::string &text, const std::string &what)
{
  return text.find(what) != std::string::npos;
}

std::vector<std::string> listing(const std::string &dir)
{
  std::vector<std::string> names;
  if (fs::exists(dir))
    for (const auto &e : fs::directory_iterator(dir))
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const char *bin = std::getenv("EUNOE_BINARY_DIR");
  const std::string dir = std::string(bin ? bin : ".") + "/bin/";
  const std::string coupled = dir + "eunoe-fluid-particles", dem = dir + "eunoe-particles";
  if (!std::ifstream(coupled) || !std::ifstream(dem))
  {
    std::cout << "FAIL: " << coupled << " or " << dem << " not built" << std::endl;
    return 1;
  }
  // The octagon's vertices: deal.II's cylinder has its four coarse hull vertices at
  // 45 + k 90 degrees; refinement 1 adds the midpoints on the circle, so the vertices lie
  // at k 45 degrees and the faces' middles at 22.5 + k 45 degrees. Checked on the mesh.
  {
    dealii::Triangulation<3> tria;
    eunoe::core::MeshParameters mesh;
    mesh.grid_type = "subdivided_cylinder";
    mesh.grid_arguments = "2:0.02:0.02";
    mesh.initial_refinement = 1;
    eunoe::core::create_triangulation(tria, mesh, "domain_check");
    bool vertices_at_45 = true;
    for (const auto &v : tria.get_vertices())
    {
      const double rho = std::hypot(v[1], v[2]);
      if (std::abs(rho - R) < 1e-12)
      {
        const double k = std::atan2(v[2], v[1]) / (M_PI / 4);
        vertices_at_45 = vertices_at_45 && std::abs(k - std::round(k)) < 1e-9;
      }
    }
    expect("the octagon's vertices lie at multiples of 45 degrees", vertices_at_45);
  }
  const double pi8 = M_PI / 8, h = R * std::cos(pi8); // the faces' distance from the axis
  const std::vector<Particle> bed = {
      at(0, 0, 0),                  // 0: on the axis
      at(-0.01, R - r - 1e-5, pi8), // 1: against the cylinder at a face's middle
      at(0, R - r - 1e-5, 2 * pi8), // 2: against the cylinder at a vertex
      at(0.01, h + 1e-4, 5 * pi8)}; // 3: centre 0.1 mm outside the octagon
  expect("particle 1 overlaps its face by more than 10 % of d (the limit)",
         R - 1e-5 - h > 0.1 * d);
  expect("particle 2 overlaps the two faces by less than 10 % of d (a contact)",
         (R - r - 1e-5) * std::cos(pi8) + r - h < 0.1 * d);

  // (1) The exact cylinder as the DEM's walls of a coupled run.
  {
    const std::string out = "./output-domain-volume/";
    fs::remove_all(out);
    const Run c = run(coupled, "domain_volume.prm",
                      coupled_text(out, {bed[0]}, "exact_cylinder", false));
    const double v_dem = M_PI * R * R * L, v_fluid = 2 * std::sqrt(2.0) * R * R * L;
    char a[32], b[32];
    std::snprintf(a, sizeof a, "%g", v_dem);
    std::snprintf(b, sizeof b, "%g", v_fluid);
    expect("(1) exit status 2", c.status == 2);
    expect("(1) the message names the file and mesh/particle walls",
           has(c.text, "domain_volume.prm") && has(c.text, "mesh/particle walls"));
    expect(std::string("(1) the message gives the DEM's volume ") + a + " m^3 and the " +
               "fluid mesh's " + b + " m^3",
           has(c.text, a) && has(c.text, b));
    expect("(1) nothing written (no output path)", !fs::exists(out));
  }

  // (2) A checkpoint packed in the exact cylinder.
  const std::string out = "./output-domain-checkpoint/";
  fs::remove_all(out);
  const Run pack =
      run(dem, "pack_cylinder.prm",
          dem_sections(out, bed, "exact_cylinder", 1e-5) + restart_section(out, false));
  expect("(2) eunoe-particles packs the four particles in the exact cylinder",
         pack.status == 0 && fs::exists(out + "dem.checkpoint"));
  const auto before = listing(out);
  auto names_the_two = [&](const Run &c, const std::string &key)
  {
    return c.status == 2 && has(c.text, key) && has(c.text, "2 particle(s)") &&
           has(c.text, "id 1 ") && has(c.text, "id 3 ") && !has(c.text, "id 0 ") &&
           !has(c.text, "id 2 ");
  };
  {
    const Run c =
        run(coupled, "coupled_from_cylinder.prm", coupled_text(out, bed, "", true));
    expect("(2) the coupled run refuses it: exit 2, void fraction/dem file name, "
           "2 particle(s), ids 1 and 3 and not 0 or 2",
           names_the_two(c, "void fraction/dem file name"));
    expect("(2) nothing written by the coupled run", listing(out) == before);
  }
  {
    const Run c = run(dem, "restart_from_cylinder.prm",
                      dem_sections(out, bed, "", 1e-5, true) + restart_section(out, true));
    expect("(2) eunoe-particles refuses to restart it: exit 2, restart/filename, "
           "2 particle(s), ids 1 and 3 and not 0 or 2",
           names_the_two(c, "restart/filename"));
    expect("(2) nothing written by the restart", listing(out) == before);
  }

  // (3) Packed in the faces: the particles on the axis and at the vertex.
  {
    const std::string out3 = "./output-domain-faces/";
    fs::remove_all(out3);
    const std::vector<Particle> inside = {bed[0], bed[2]};
    const Run p3 = run(dem, "pack_faces.prm",
                       dem_sections(out3, inside, "", 1e-5) + restart_section(out3, false));
    const Run c =
        run(coupled, "coupled_from_faces.prm", coupled_text(out3, inside, "", true));
    expect("(3) packed in the faces, the coupled run starts and ends (exit 0)",
           p3.status == 0 && c.status == 0);
  }
  std::cout << (ok ? "all checks passed" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
