#include <eunoe/core/input_error.h>
#include <eunoe/core/mesh.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria_base.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace eunoe::core
{
namespace
{
std::vector<double> split_numbers(const std::string &args)
{
  std::vector<double> out;
  std::stringstream ss(args);
  std::string item;
  while (std::getline(ss, item, ':'))
  {
    try
    {
      out.push_back(std::stod(item));
    }
    catch (...)
    {
      out.push_back(std::nan(""));
    }
  }
  return out;
}

bool is_cylinder_type(const std::string &t)
{
  return t == "subdivided_cylinder" || t == "cylinder";
}
} // namespace

template <int dim>
void create_triangulation(dealii::Triangulation<dim> &tria, const MeshParameters &mesh,
                          const std::string &file)
{
  try
  {
    if (mesh.type == "gmsh")
    {
      dealii::GridIn<dim> grid_in;
      grid_in.attach_triangulation(tria);
      std::ifstream in(mesh.file_name);
      if (!in)
        throw_input_error(file, "mesh/file name", "cannot open '" + mesh.file_name + "'");
      grid_in.read_msh(in);
    }
    else
    {
      dealii::GridGenerator::generate_from_name_and_arguments(tria, mesh.grid_type,
                                                              mesh.grid_arguments);
    }
  }
  catch (const dealii::ExceptionBase &e)
  {
    std::ostringstream os;
    e.print_info(os);
    throw_input_error(file, mesh.type == "gmsh" ? "mesh/file name" : "mesh/grid type",
                      "cannot create the mesh '" +
                          (mesh.type == "gmsh" ? mesh.file_name
                                               : mesh.grid_type + "' with arguments '" +
                                                     mesh.grid_arguments) +
                          "': " + os.str(),
                      "a deal.II GridGenerator name and its ':'-separated arguments");
  }
  if (mesh.initial_refinement > 0)
    tria.refine_global(mesh.initial_refinement);
}

std::vector<BoundarySurface> extract_boundary_surfaces(const dealii::Triangulation<3> &tria,
                                                       const MeshParameters &mesh,
                                                       const bool exact_cylinder)
{
  using dealii::Point;
  using dealii::Tensor;
  // Flatten this rank's boundary faces: [bid, on_cylinder, 4 vertices (x,y,z), outward
  // normal (x,y,z)] so that they can be gathered from all ranks.
  std::vector<double> local;
  const bool cylinder =
      exact_cylinder && mesh.type == "dealii" && is_cylinder_type(mesh.grid_type);
  for (const auto &cell : tria.active_cell_iterators())
  {
    if (!cell->is_locally_owned())
      continue;
    for (const unsigned int f : cell->face_indices())
    {
      if (!cell->face(f)->at_boundary())
        continue;
      const auto face = cell->face(f);
      local.push_back(face->boundary_id());
      local.push_back(cylinder && face->manifold_id() == 0 ? 1.0 : 0.0);
      // deal.II's quad vertex numbering 0,1,3,2 goes round the face.
      const unsigned int order[4] = {0, 1, 3, 2};
      for (unsigned int v : order)
        for (unsigned int d = 0; d < 3; ++d)
          local.push_back(face->vertex(v)[d]);
      Tensor<1, 3> n = cross_product_3d(face->vertex(3) - face->vertex(0),
                                        face->vertex(2) - face->vertex(1));
      n /= n.norm();
      if ((face->center() - cell->center()) * n < 0)
        n = -n;
      for (unsigned int d = 0; d < 3; ++d)
        local.push_back(n[d]);
    }
  }
  std::vector<double> all = local;
  if (const auto *ptria =
          dynamic_cast<const dealii::parallel::TriangulationBase<3> *>(&tria))
  {
    const auto gathered =
        dealii::Utilities::MPI::all_gather(ptria->get_communicator(), local);
    all.clear();
    for (const auto &g : gathered)
      all.insert(all.end(), g.begin(), g.end());
  }

  std::vector<BoundarySurface> surfaces;
  const std::size_t stride = 2 + 12 + 3;
  const double diameter = dealii::GridTools::diameter(tria);
  const double tol = 1e-8 * diameter;
  for (std::size_t k = 0; k + stride <= all.size(); k += stride)
  {
    const auto bid = static_cast<unsigned int>(all[k]);
    const bool on_cyl = all[k + 1] > 0.5;
    std::vector<Point<3>> verts(4);
    for (unsigned int v = 0; v < 4; ++v)
      verts[v] = Point<3>(all[k + 2 + 3 * v], all[k + 3 + 3 * v], all[k + 4 + 3 * v]);
    const Tensor<1, 3> n({all[k + 14], all[k + 15], all[k + 16]});
    if (on_cyl)
    {
      // subdivided_cylinder / cylinder: axis x through the origin (deal.II convention).
      const auto args = split_numbers(mesh.grid_arguments);
      const double radius = mesh.grid_type == "cylinder" ? args.at(0) : args.at(1);
      BoundarySurface *s = nullptr;
      for (auto &c : surfaces)
        if (c.kind == BoundarySurface::Kind::cylinder && c.boundary_id == bid)
          s = &c;
      if (!s)
      {
        surfaces.emplace_back();
        s = &surfaces.back();
        s->kind = BoundarySurface::Kind::cylinder;
        s->boundary_id = bid;
        s->point = Point<3>();
        s->normal = Tensor<1, 3>({1., 0., 0.});
        s->radius = radius;
        s->axial_min = verts[0][0];
        s->axial_max = verts[0][0];
      }
      for (const auto &p : verts)
      {
        s->axial_min = std::min(s->axial_min, p[0]);
        s->axial_max = std::max(s->axial_max, p[0]);
      }
      continue;
    }
    const Point<3> c = 0.25 * (verts[0] + verts[1] + verts[2] + verts[3]);
    BoundarySurface *s = nullptr;
    for (auto &p : surfaces)
      if (p.kind == BoundarySurface::Kind::plane && p.boundary_id == bid &&
          (p.normal - n).norm() < 1e-6 && std::abs((c - p.point) * p.normal) < tol)
        s = &p;
    if (!s)
    {
      surfaces.emplace_back();
      s = &surfaces.back();
      s->kind = BoundarySurface::Kind::plane;
      s->boundary_id = bid;
      s->point = c;
      s->normal = n;
    }
    s->faces.push_back(verts);
  }
  return surfaces;
}

template void create_triangulation<2>(dealii::Triangulation<2> &, const MeshParameters &,
                                      const std::string &);
template void create_triangulation<3>(dealii::Triangulation<3> &, const MeshParameters &,
                                      const std::string &);
} // namespace eunoe::core
