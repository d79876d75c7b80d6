#pragma once
// Building the triangulation from subsection mesh, and the description of its boundary
// that the DEM uses as walls: its flat faces grouped into planes, which bound the same
// column as the fluid's Q1 cells (the default), or, for subdivided_cylinder / cylinder,
// the exact cylinder that the mesh's polygon is inscribed in (R (1 - cos(pi / n)) further
// out at a face's middle: 1.5 mm for the octagon of R = 2 cm; doc/dem.md "Walls").

#include <eunoe/core/mesh_parameters.h>

#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <vector>

namespace eunoe::core
{
/// One smooth piece of the domain boundary, as seen from inside the domain.
struct BoundarySurface
{
  enum class Kind
  {
    plane,   ///< point + outward normal; extent given by its faces
    cylinder ///< axis point, unit axis, radius; the domain is inside
  } kind = Kind::plane;
  unsigned int boundary_id = 0;
  dealii::Point<3> point;              ///< on the plane / on the axis
  dealii::Tensor<1, 3> normal;         ///< plane: outward unit normal; cylinder: unit axis
  double radius = 0;                   ///< cylinder radius
  double axial_min = 0, axial_max = 0; ///< cylinder: extent along the axis from point
  /// plane: the boundary faces lying in it, each a convex polygon (its vertices in order).
  std::vector<std::vector<dealii::Point<3>>> faces;
};

/// Creates the (coarse, then globally refined) mesh on @p tria. @p file names the
/// parameter file in error messages.
template <int dim>
void create_triangulation(dealii::Triangulation<dim> &tria, const MeshParameters &mesh,
                          const std::string &file);

/// The boundary of a 3D triangulation as surfaces: its faces grouped into planes (faces
/// of the same outward normal and plane). With @p exact_cylinder, the hull faces of
/// subdivided_cylinder / cylinder become one cylinder of the mesh's radius instead.
/// Works on a distributed triangulation (gathers all ranks' faces).
std::vector<BoundarySurface> extract_boundary_surfaces(const dealii::Triangulation<3> &tria,
                                                       const MeshParameters &mesh,
                                                       bool exact_cylinder = false);
} // namespace eunoe::core
