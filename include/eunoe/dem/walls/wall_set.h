#pragma once
// The walls a particle can touch: the mesh boundary as analytic surfaces (planes bounded
// by their faces, and cylinders: core::extract_boundary_surfaces) and the floating walls
// (infinite planes, active between their start and end times).
//
// Contact with a mesh plane counts only where the particle's centre projects inside the
// plane's faces. For a convex domain (the thesis's column) every contact is then counted
// exactly once; concave edges (floor meets hull) give one contact per surface, as they
// should. Convex edges of a non-convex gmsh mesh are not treated as edges.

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
