#pragma once
// The walls a particle can touch: the mesh boundary (its flat faces grouped into planes,
// or, as an option, the exact cylinder of subdivided_cylinder:
// core::extract_boundary_surfaces) and the floating walls (infinite planes, active
// between their start and end times).
//
// A mesh plane is a candidate for a particle whose centre projects within the contact
// reach of one of the plane's faces, so that a particle near the edge between two faces
// finds both (what Lethe calls "expand particle-wall contact search", always on here);
// its contact is with the plane. In a convex domain (the column: its Q1 faces, whose
// convex edges turn by 22.5 or 45 degrees) the plane beyond a face's edge lies outside
// the domain, so an overlap with it is real; concave edges (floor meets hull) give one
// contact per surface, as they should. Convex edges of a non-convex gmsh mesh are not
// treated as edges.

#include <eunoe/core/mesh.h>
#include <eunoe/dem/parameters/floating_wall_parameters.h>
#include <eunoe/dem/particles/vec3.h>

#include <vector>

namespace eunoe::dem
{
struct WallGeometry
{
  enum Kind : int
  {
    mesh_plane = 0,    ///< normal points out of the domain
    mesh_cylinder = 1, ///< the domain is inside; normal = unit axis
    floating_plane = 2 ///< two-sided
  };
  int kind = mesh_plane;
  Vec3 point, normal;
  double radius = 0;
  double axial_min = 0, axial_max = 0;
  bool active = true;
};

class WallSet
{
public:
  WallSet() = default;
  WallSet(const std::vector<core::BoundarySurface> &surfaces,
          const std::vector<FloatingWall> &floating);

  /// Switches floating walls on and off at time @p t.
  void update_activity(double t);
  /// Whether a particle at @p x may touch wall @p w before it moves by the skin: its
  /// surface is within @p reach (radius + skin) and @p x is within the wall's extent.
  bool is_candidate(unsigned int w, const Vec3 &x, double reach) const;
  /// Whether the centre @p x lies outside the mesh domain (the particle is lost).
  bool is_outside(const Vec3 &x) const;
  /// The deepest overlap (m) of a sphere of radius @p r at @p x with the mesh's walls
  /// (the planes it is a candidate of at reach @p r, the cylinder); <= 0 where it
  /// touches none. The floating walls are not counted.
  double mesh_wall_overlap(const Vec3 &x, double r) const;
  /// The volume (m^3) of the region the mesh's walls enclose: with flat faces, the
  /// polyhedron of the planes' faces (divergence theorem, V = 1/3 sum_f (x_f . n_f) A_f);
  /// with the exact cylinder of subdivided_cylinder, pi R^2 times its length (its end
  /// planes close it).
  double domain_volume() const;
  /// Whether the mesh's hull is the exact cylinder (mesh/particle walls).
  bool has_exact_cylinder() const;

  const std::vector<WallGeometry> &geometry() const { return walls; }
  std::size_t size() const { return walls.size(); }
  std::string describe() const;

private:
  std::vector<WallGeometry> walls;
  /// For each mesh plane: its faces as polygons, with in-plane edge normals.
  struct Polygon
  {
    std::vector<Vec3> vertices;
    std::vector<Vec3> edge_normals; ///< in-plane, pointing out of the polygon
  };
  std::vector<std::vector<Polygon>> faces;
  std::vector<FloatingWall> floating;
  std::size_t first_floating = 0;
  Vec3 box_min, box_max; ///< bounding box of the mesh
  bool inside_faces(unsigned int w, const Vec3 &x, double tolerance) const;
};
} // namespace eunoe::dem
