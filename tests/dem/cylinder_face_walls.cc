// The walls of subdivided_cylinder are the mesh's flat boundary faces, the column the
// fluid's Q1 cells fill (issue 18, section 1). A sphere pushed by gravity against the
// octagon of refinement 1 (R = 2 cm) comes to rest
//   (a) at the middle of a face, where the exact cylinder lies R (1 - cos(pi/8)) =
//       1.52 mm further out: overlap = the Hertz static overlap (within 1 %), one contact;
//   (b) off the middle, three quarters of the way to the face's edge: the same;
//   (c) in the edge between two faces, pushed along the bisector: two contacts, each
//       carrying m g / (2 cos(pi/8)) (no friction), so each overlap is the static overlap
//       times (1 / (2 cos(pi/8)))^(2/3) (within 1 %).
// In each case the mesh's walls carry the sphere's weight (DEMSolver::keep_wall_forces,
// the diagnostic of the support budget) within 1e-6.
// The faces are taken from the triangulation itself (core::create_triangulation of the
// same mesh section), so the test does not assume where deal.II puts the vertices.

#include "sphere_on_plane_tools.h"

#include <eunoe/core/mesh.h>

#include <deal.II/grid/tria.h>

using namespace eunoe;
using namespace eunoe::dem;
using namespace eunoe::dem::testing;

namespace
{
const std::string mesh_text = "subsection mesh\n  set type = dealii\n"
                              "  set grid type = subdivided_cylinder\n"
                              "  set grid arguments = 2:0.02:0.02\n"
                              "  set initial refinement = 1\nend\n";

/// A hull face of the mesh: centre, outward unit normal, one of its edges along the axis
/// (the two vertices of that edge at the face's x range).
struct HullFace
{
  Vec3 centre, normal, edge_point;
};

Vec3 vec(const dealii::Point<3> &p)
{
  return {p[0], p[1], p[2]};
}

/// Two hull faces that share an edge along the axis, both with centre x = 0.005 m.
std::pair<HullFace, HullFace> adjacent_hull_faces()
{
  dealii::Triangulation<3> tria;
  core::MeshParameters mesh;
  mesh.type = "dealii";
  mesh.grid_type = "subdivided_cylinder";
  mesh.grid_arguments = "2:0.02:0.02";
  mesh.initial_refinement = 1;
  core::create_triangulation(tria, mesh, "faces.prm");
  std::vector<HullFace> faces;
  std::vector<std::vector<Vec3>> vertices;
  for (const auto &cell : tria.active_cell_iterators())
    for (const unsigned int f : cell->face_indices())
    {
      const auto face = cell->face(f);
      if (!face->at_boundary() || std::abs(face->center()[0] - 0.005) > 1e-9)
        continue;
      const Vec3 c = vec(face->center());
      if (std::hypot(c.y, c.z) < 0.01) // an end face, not the hull
        continue;
      const auto n = dealii::cross_product_3d(face->vertex(3) - face->vertex(0),
                                              face->vertex(2) - face->vertex(1));
      Vec3 nv = (1.0 / n.norm()) * vec(dealii::Point<3>(n));
      if (dot(nv, c) < 0)
        nv = -nv;
      faces.push_back({c, nv, Vec3()});
      vertices.push_back({});
      for (unsigned int v = 0; v < 4; ++v)
        vertices.back().push_back(vec(face->vertex(v)));
    }
  check("the octagon has 8 hull faces at x = 0.005 m", faces.size() == 8);
  // The neighbour of face 0: the face that shares two vertices with it.
  for (std::size_t k = 1; k < faces.size(); ++k)
  {
    std::vector<Vec3> shared;
    for (const auto &a : vertices[0])
      for (const auto &b : vertices[k])
        if (norm(a - b) < 1e-12)
          shared.push_back(a);
    if (shared.size() == 2)
    {
      faces[0].edge_point = faces[k].edge_point = shared[0];
      return {faces[0], faces[k]};
    }
  }
  check("two hull faces share an edge", false);
  return {};
}

/// A sphere at @p x pushed by gravity @p g (m/s^2, a vector), no friction, e = 0.5,
/// after 0.5 s.
std::unique_ptr<DEMSolver> rest(const Vec3 &x, const Vec3 &g)
{
  std::string text = "subsection simulation control\n  set time step = 1e-5\n"
                     "  set time end = 1\n  set log frequency = 100000000\n"
                     "  set output frequency = 0\n  set output boundaries = false\n"
                     "  set output path = ./output-faces/\nend\n"
                     "subsection model parameters\n"
                     "  set rolling resistance torque method = no_resistance\nend\n";
  text += material_block(sphere_d, sphere_rho, sphere_Y, 0.5, 0.0, 0.0, 1, g.x, g.y, g.z);
  text += mesh_text;
  text += "subsection insertion info\n  set insertion method = list\n  set list x = " +
          num(x.x) + "\n  set list y = " + num(x.y) + "\n  set list z = " + num(x.z) +
          "\nend\n";
  auto s = std::make_unique<DEMSolver>(MPI_COMM_SELF);
  s->set_parameters(parameters_from(text, "faces.prm"));
  s->keep_wall_forces();
  s->setup();
  s->advance(50000);
  s->reset_wall_forces(); // the walls' force at rest: the mean over 1000 more steps
  s->advance(1000);
  return s;
}

/// The mesh walls' contact force on the sphere at rest against gravity along @p down.
void check_weight_carried(const DEMSolver &s, const Vec3 &down, const std::string &where)
{
  // No floating walls here: every wall of the set is a face of the mesh.
  Vec3 mesh_walls;
  for (const Vec3 &f : s.wall_force_sums())
    mesh_walls += (1.0 / s.wall_force_steps()) * f;
  check_close("the walls carry the weight " + where + " (N)", -dot(mesh_walls, down),
              sphere_mass() * g, 1e-6);
}

/// Overlap of the sphere at @p x with the plane of @p f.
double face_overlap(const Vec3 &x, const HullFace &f)
{
  return 0.5 * sphere_d + dot(x - f.centre, f.normal);
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double r = 0.5 * sphere_d;
  const auto [a, b] = adjacent_hull_faces();
  if (failures > 0)
    return report();
  const Vec3 axial = {1, 0, 0};
  // In-plane unit vector of face a from its centre towards the shared edge.
  Vec3 across = a.edge_point - a.centre;
  across = across - dot(across, a.normal) * a.normal - dot(across, axial) * axial;
  const double half_width = norm(across);
  across = (1.0 / half_width) * across;

  // (a) the face's middle, (b) three quarters of the way to its edge.
  for (const double along : {0.0, 0.75})
  {
    const Vec3 start = a.centre + along * half_width * across - (r + 2e-4) * a.normal;
    const auto s = rest(start, g * a.normal);
    const auto &p = s->particles();
    const std::string where =
        along == 0 ? "at the face's middle" : "three quarters to the face's edge";
    check("one particle in the column (" + where + ")", s->n_global_particles() == 1);
    if (s->n_global_particles() != 1)
      continue;
    check_close("overlap with the face " + where + " (m)", face_overlap(p.x[0], a),
                static_overlap(), 0.01);
    check("one wall contact " + where, s->wall_contact_count() == 1);
    check_weight_carried(*s, a.normal, where);
  }

  // (c) the edge between a and b, pushed along the bisector of their normals.
  {
    const Vec3 bisector = (1.0 / norm(a.normal + b.normal)) * (a.normal + b.normal);
    const double cos_half = dot(bisector, a.normal);
    const Vec3 edge = {a.centre.x, a.edge_point.y, a.edge_point.z};
    const Vec3 start = edge - (r / cos_half + 2e-4) * bisector;
    const auto s = rest(start, g * bisector);
    const auto &p = s->particles();
    check("one particle in the column (at the edge)", s->n_global_particles() == 1);
    if (s->n_global_particles() == 1)
    {
      const double expected = static_overlap() * std::pow(0.5 / cos_half, 2.0 / 3.0);
      check_close("overlap with the first face at the edge (m)", face_overlap(p.x[0], a),
                  expected, 0.01);
      check_close("overlap with the second face at the edge (m)", face_overlap(p.x[0], b),
                  expected, 0.01);
      check("two wall contacts at the edge", s->wall_contact_count() == 2);
      check_weight_carried(*s, bisector, "at the edge");
    }
  }
  return report();
}
