#pragma once
// Building the triangulation from subsection mesh, and the analytic description of its
// boundary that the DEM uses as walls (planes and cylinders: a piecewise-flat mesh face
// of a 16-sided cylinder would sit up to 1 mm inside the true wall, a third of a particle).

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

/// The boundary of a 3D triangulation as analytic surfaces. Faces on a cylinder created
/// by subdivided_cylinder / cylinder become one cylinder; flat faces are grouped into
/// planes. Works on a distributed triangulation (gathers all ranks' faces).
std::vector<BoundarySurface> extract_boundary_surfaces(const dealii::Triangulation<3> &tria,
                                                       const MeshParameters &mesh);
} // namespace eunoe::core
