#include <eunoe/core/atomic_file.h>
#include <eunoe/dem/io/particle_output.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace eunoe::dem
{
namespace
{
/// Collects the appended-data blocks of a VTK XML file and their offsets.
struct Appended
{
  std::string data;
  std::uint64_t add(const void *src, std::uint64_t bytes)
  {
    const std::uint64_t at = data.size();
    data.append(reinterpret_cast<const char *>(&bytes), sizeof(bytes));
    data.append(reinterpret_cast<const char *>(src), bytes);
    return at;
  }
};

std::string array_tag(const char *type, const char *name, int comps, std::uint64_t offset)
{
  std::ostringstream os;
  os << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
     << comps << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
  return os.str();
}

/// One point-data array of the particle .vtu (and its .pvtu declaration).
struct PointArray
{
  const char *type, *name;
  int components;
  const void *data;
  std::uint64_t bytes_per_particle;
};

/// The point data of @p p's first @p n particles (@p diameter: 2 r, computed by the
/// caller). With the fluid force's parts (the coupling): the total fluid force and its
/// parts, named as Lethe's cfd-dem keys name the forces.
std::vector<PointArray> point_arrays(const ParticleStorage &p, const double *diameter)
{
  std::vector<PointArray> a = {{"Int64", "id", 1, p.id.data(), 8},
                               {"Int32", "type", 1, p.type.data(), 4},
                               {"Float64", "diameter", 1, diameter, 8},
                               {"Float64", "velocity", 3, p.v.data(), 24},
                               {"Float64", "angular_velocity", 3, p.omega.data(), 24},
                               {"Float64", "force", 3, p.force.data(), 24}};
  if (p.with_fluid_force_parts)
  {
    const char *names[5] = {"drag_force", "lift_force", "pressure_force", "shear_force",
                            "buoyancy_force"};
    a.push_back({"Float64", "fluid_force", 3, p.fluid_force.data(), 24});
    const auto parts = p.fluid_force_parts();
    for (unsigned int i = 0; i < 5; ++i)
      a.push_back({"Float64", names[i], 3, parts[i]->data(), 24});
  }
  return a;
}

std::string pad(unsigned int k)
{
  std::ostringstream os;
  os << std::setw(5) << std::setfill('0') << k;
  return os.str();
}
} // namespace

void write_particle_vtu(const std::string &file, const ParticleStorage &p, unsigned int n)
{
  Appended app;
  std::vector<double> diam(n);
  for (unsigned int k = 0; k < n; ++k)
    diam[k] = 2 * p.radius[k];
  std::vector<std::int64_t> conn(n), offs(n);
  std::vector<std::uint8_t> types(n, 1); // VTK_VERTEX
  for (unsigned int k = 0; k < n; ++k)
  {
    conn[k] = k;
    offs[k] = k + 1;
  }
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
         "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n"
      << "<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n
      << "\">\n<PointData>\n";
  for (const auto &a : point_arrays(p, diam.data()))
    xml << array_tag(a.type, a.name, a.components,
                     app.add(a.data, a.bytes_per_particle * n));
  xml << "</PointData>\n<Points>\n"
      << array_tag("Float64", "Points", 3, app.add(p.x.data(), 24ull * n))
      << "</Points>\n<Cells>\n"
      << array_tag("Int64", "connectivity", 1, app.add(conn.data(), 8ull * n))
      << array_tag("Int64", "offsets", 1, app.add(offs.data(), 8ull * n))
      << array_tag("UInt8", "types", 1, app.add(types.data(), n))
      << "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  std::ofstream out(file, std::ios::binary);
  if (!out)
    throw std::runtime_error("cannot write '" + file + "'");
  out << xml.str();
  out.write(app.data.data(), app.data.size());
  out << "\n</AppendedData>\n</VTKFile>\n";
}

ParticleOutput::ParticleOutput(MPI_Comm c, std::string p, std::string n)
    : comm(c), path(std::move(p)), name(std::move(n))
{
}

void ParticleOutput::write(const ParticleStorage &p, double t)
{
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const unsigned int index = collection.size();
  const std::string base = name + "_particles." + pad(index);
  if (rank == 0)
    core::create_directories(path + "particles");
  MPI_Barrier(comm);
  std::string entry;
  if (size == 1)
  {
    write_particle_vtu(path + "particles/" + base + ".vtu", p, p.n_owned);
    entry = "particles/" + base + ".vtu";
  }
  else
  {
    write_particle_vtu(path + "particles/" + base + "." + std::to_string(rank) + ".vtu", p,
                       p.n_owned);
    MPI_Barrier(comm);
    if (rank == 0)
    {
      std::ostringstream x;
      x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" "
           "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
           "<PUnstructuredGrid GhostLevel=\"0\">\n<PPointData>\n";
      for (const auto &a : point_arrays(p, nullptr))
        x << "<PDataArray type=\"" << a.type << "\" Name=\"" << a.name
          << "\" NumberOfComponents=\"" << a.components << "\"/>\n";
      x << "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" "
           "NumberOfComponents=\"3\"/>\n"
           "</PPoints>\n";
      for (int r = 0; r < size; ++r)
        x << "<Piece Source=\"" << base << "." << r << ".vtu\"/>\n";
      x << "</PUnstructuredGrid>\n</VTKFile>\n";
      core::write_file_atomically(path + "particles/" + base + ".pvtu", x.str());
    }
    entry = "particles/" + base + ".pvtu";
  }
  collection.emplace_back(t, entry);
  if (rank == 0)
    write_pvd();
}

void ParticleOutput::write_pvd() const
{
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const auto &e : collection)
    x << "<DataSet timestep=\"" << std::setprecision(12) << e.first
      << "\" group=\"\" part=\"0\" file=\"" << e.second << "\"/>\n";
  x << "</Collection>\n</VTKFile>\n";
  core::write_file_atomically(path + name + "_particles.pvd", x.str());
}

void ParticleOutput::write_boundary(
    const std::vector<core::BoundarySurface> &surfaces) const
{
  int rank;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0)
    return;
  // Planes: their faces. Cylinders: 64 x 16 quads of the analytic surface.
  std::vector<Vec3> pts;
  std::vector<std::int64_t> conn, offs;
  std::vector<std::int32_t> bid;
  auto quad = [&](const std::vector<Vec3> &q, int id)
  {
    for (const auto &v : q)
    {
      conn.push_back(pts.size());
      pts.push_back(v);
    }
    offs.push_back(conn.size());
    bid.push_back(id);
  };
  for (const auto &s : surfaces)
  {
    if (s.kind == core::BoundarySurface::Kind::plane)
      for (const auto &f : s.faces)
      {
        std::vector<Vec3> q;
        for (const auto &v : f)
          q.push_back({v[0], v[1], v[2]});
        quad(q, s.boundary_id);
      }
    else
    {
      // An orthonormal frame (e1, e2) normal to the axis.
      const Vec3 a = {s.normal[0], s.normal[1], s.normal[2]};
      Vec3 e1 = std::abs(a.x) < 0.9 ? cross(a, Vec3{1, 0, 0}) : cross(a, Vec3{0, 1, 0});
      e1 = (1.0 / norm(e1)) * e1;
      const Vec3 e2 = cross(a, e1);
      const Vec3 c = {s.point[0], s.point[1], s.point[2]};
      const int na = 64, nz = 16;
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < na; ++j)
        {
          std::vector<Vec3> q;
          for (const auto &[dj, dk] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}})
          {
            const double th = 2 * M_PI * (j + dj) / na;
            const double z = s.axial_min + (s.axial_max - s.axial_min) * (k + dk) / nz;
            q.push_back(c + z * a + s.radius * std::cos(th) * e1 +
                        s.radius * std::sin(th) * e2);
          }
          quad(q, s.boundary_id);
        }
    }
  }
  Appended app;
  std::vector<std::uint8_t> types(offs.size(), 7); // VTK_POLYGON
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
         "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n"
      << "<Piece NumberOfPoints=\"" << pts.size() << "\" NumberOfCells=\"" << offs.size()
      << "\">\n<CellData>\n"
      << array_tag("Int32", "boundary_id", 1, app.add(bid.data(), 4ull * bid.size()))
      << "</CellData>\n<Points>\n"
      << array_tag("Float64", "Points", 3, app.add(pts.data(), 24ull * pts.size()))
      << "</Points>\n<Cells>\n"
      << array_tag("Int64", "connectivity", 1, app.add(conn.data(), 8ull * conn.size()))
      << array_tag("Int64", "offsets", 1, app.add(offs.data(), 8ull * offs.size()))
      << array_tag("UInt8", "types", 1, app.add(types.data(), types.size()))
      << "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  std::string content = xml.str() + app.data + "\n</AppendedData>\n</VTKFile>\n";
  core::write_file_atomically(path + name + "_boundary.vtu", content);
}
} // namespace eunoe::dem
