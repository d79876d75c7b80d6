#include <eunoe/dem/walls/wall_set.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace eunoe::dem
{
namespace
{
Vec3 to_vec(const dealii::Point<3> &p)
{
  return {p[0], p[1], p[2]};
}
Vec3 to_vec(const dealii::Tensor<1, 3> &p)
{
  return {p[0], p[1], p[2]};
}
} // namespace

WallSet::WallSet(const std::vector<core::BoundarySurface> &surfaces,
                 const std::vector<FloatingWall> &fw)
    : floating(fw)
{
  const double inf = std::numeric_limits<double>::infinity();
  box_min = {inf, inf, inf};
  box_max = {-inf, -inf, -inf};
  auto grow = [&](const Vec3 &p)
  {
    for (unsigned int d = 0; d < 3; ++d)
    {
      box_min[d] = std::min(box_min[d], p[d]);
      box_max[d] = std::max(box_max[d], p[d]);
    }
  };
  for (const auto &s : surfaces)
  {
    WallGeometry g;
    g.point = to_vec(s.point);
    g.normal = to_vec(s.normal);
    std::vector<Polygon> polys;
    if (s.kind == core::BoundarySurface::Kind::cylinder)
    {
      g.kind = WallGeometry::mesh_cylinder;
      g.radius = s.radius;
      g.axial_min = s.axial_min;
      g.axial_max = s.axial_max;
      // Bounding box of the cylinder (axis along a coordinate direction or not).
      for (const double a : {s.axial_min, s.axial_max})
        for (unsigned int d = 0; d < 3; ++d)
        {
          const double ext =
              s.radius * std::sqrt(std::max(0.0, 1 - g.normal[d] * g.normal[d]));
          const double c = g.point[d] + a * g.normal[d];
          box_min[d] = std::min(box_min[d], c - ext);
          box_max[d] = std::max(box_max[d], c + ext);
        }
    }
    else
    {
      g.kind = WallGeometry::mesh_plane;
      for (const auto &f : s.faces)
      {
        Polygon poly;
        for (const auto &p : f)
        {
          poly.vertices.push_back(to_vec(p));
          grow(poly.vertices.back());
        }
        const std::size_t nv = poly.vertices.size();
        // Edge normals in the plane, oriented away from the polygon's centroid.
        Vec3 c;
        for (const auto &p : poly.vertices)
          c += (1.0 / nv) * p;
        for (std::size_t k = 0; k < nv; ++k)
        {
          const Vec3 e = poly.vertices[(k + 1) % nv] - poly.vertices[k];
          Vec3 m = cross(e, g.normal);
          const double l = norm(m);
          m = (1.0 / l) * m;
          if (dot(m, c - poly.vertices[k]) > 0)
            m = -m;
          poly.edge_normals.push_back(m);
        }
        polys.push_back(poly);
      }
    }
    walls.push_back(g);
    faces.push_back(polys);
  }
  first_floating = walls.size();
  for (const auto &f : floating)
  {
    WallGeometry g;
    g.kind = WallGeometry::floating_plane;
    g.point = {f.point[0], f.point[1], f.point[2]};
    g.normal = {f.normal[0], f.normal[1], f.normal[2]};
    walls.push_back(g);
    faces.emplace_back();
  }
  update_activity(0.0);
}

void WallSet::update_activity(double t)
{
  for (std::size_t k = first_floating; k < walls.size(); ++k)
  {
    const auto &f = floating[k - first_floating];
    walls[k].active = t >= f.start_time && t <= f.end_time;
  }
}

bool WallSet::inside_faces(unsigned int w, const Vec3 &x, double tolerance) const
{
  for (const auto &poly : faces[w])
  {
    bool inside = true;
    for (std::size_t k = 0; k < poly.vertices.size() && inside; ++k)
      inside = dot(x - poly.vertices[k], poly.edge_normals[k]) <= tolerance;
    if (inside)
      return true;
  }
  return false;
}

bool WallSet::is_candidate(unsigned int w, const Vec3 &x, double reach) const
{
  const auto &g = walls[w];
  switch (g.kind)
  {
  case WallGeometry::mesh_plane:
  {
    const double s = dot(x - g.point, g.normal);
    return s > -reach && inside_faces(w, x, reach);
  }
  case WallGeometry::mesh_cylinder:
  {
    const Vec3 d = x - g.point;
    const double a = dot(d, g.normal);
    const double rl = norm(d - a * g.normal);
    return g.radius - rl < reach && a > g.axial_min - reach && a < g.axial_max + reach;
  }
  default:
    return std::abs(dot(x - g.point, g.normal)) < reach;
  }
}

bool WallSet::is_outside(const Vec3 &x) const
{
  if (walls.empty())
    return false;
  for (unsigned int d = 0; d < 3; ++d)
    if (x[d] < box_min[d] || x[d] > box_max[d])
      return true;
  for (unsigned int w = 0; w < first_floating; ++w)
  {
    const auto &g = walls[w];
    if (g.kind == WallGeometry::mesh_cylinder)
    {
      const Vec3 d = x - g.point;
      const double a = dot(d, g.normal);
      if (a >= g.axial_min && a <= g.axial_max && norm(d - a * g.normal) > g.radius)
        return true;
    }
    else if (dot(x - g.point, g.normal) > 0 && inside_faces(w, x, 0.0))
      return true;
  }
  return false;
}

double WallSet::mesh_wall_overlap(const Vec3 &x, double r) const
{
  double deepest = -std::numeric_limits<double>::infinity();
  for (unsigned int w = 0; w < first_floating; ++w)
  {
    const auto &g = walls[w];
    if (!is_candidate(w, x, r))
      continue;
    if (g.kind == WallGeometry::mesh_cylinder)
    {
      const Vec3 d = x - g.point;
      const double a = dot(d, g.normal);
      deepest = std::max(deepest, r - (g.radius - norm(d - a * g.normal)));
    }
    else
      deepest = std::max(deepest, r + dot(x - g.point, g.normal));
  }
  return deepest;
}

bool WallSet::has_exact_cylinder() const
{
  for (unsigned int w = 0; w < first_floating; ++w)
    if (walls[w].kind == WallGeometry::mesh_cylinder)
      return true;
  return false;
}

double WallSet::domain_volume() const
{
  double cylinders = 0, polyhedron = 0;
  for (unsigned int w = 0; w < first_floating; ++w)
  {
    const auto &g = walls[w];
    if (g.kind == WallGeometry::mesh_cylinder)
    {
      cylinders += M_PI * g.radius * g.radius * (g.axial_max - g.axial_min);
      continue;
    }
    // Each face's area projected on the plane: half the sum of its edges' cross
    // products (a planar polygon's vector area), along the normal.
    double area = 0;
    for (const auto &poly : faces[w])
    {
      Vec3 twice;
      const std::size_t nv = poly.vertices.size();
      for (std::size_t k = 0; k < nv; ++k)
        twice += cross(poly.vertices[k], poly.vertices[(k + 1) % nv]);
      area += 0.5 * std::abs(dot(twice, g.normal));
    }
    polyhedron += dot(g.point, g.normal) * area / 3.0;
  }
  // The exact cylinder's end planes close it over the disc, not over the polygon of
  // their faces: the cylinder is the domain.
  return cylinders > 0 ? cylinders : polyhedron;
}

std::string WallSet::describe() const
{
  std::ostringstream os;
  for (std::size_t w = 0; w < walls.size(); ++w)
  {
    const auto &g = walls[w];
    os << "  wall " << w << ": ";
    if (g.kind == WallGeometry::mesh_cylinder)
      os << "cylinder (mesh), radius " << g.radius << ", axis (" << g.normal.x << ", "
         << g.normal.y << ", " << g.normal.z << "), axial range [" << g.axial_min << ", "
         << g.axial_max << "]";
    else if (g.kind == WallGeometry::mesh_plane)
      os << "plane (mesh), " << faces[w].size() << " faces, outward normal (" << g.normal.x
         << ", " << g.normal.y << ", " << g.normal.z << ")";
    else
    {
      const auto &f = floating[w - first_floating];
      os << "floating plane through (" << g.point.x << ", " << g.point.y << ", "
         << g.point.z << "), normal (" << g.normal.x << ", " << g.normal.y << ", "
         << g.normal.z << "), active " << f.start_time << " s to " << f.end_time << " s";
    }
    os << "\n";
  }
  return os.str();
}
} // namespace eunoe::dem
