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

const char *point_arrays[][3] = {{"Int64", "id", "1"},
                                 {"Int32", "type", "1"},
                                 {"Float64", "diameter", "1"},
                                 {"Float64", "velocity", "3"},
                                 {"Float64", "angular_velocity", "3"},
                                 {"Float64", "force", "3"}};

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
  xml << array_tag("Int64", "id", 1, app.add(p.id.data(), 8ull * n));
  xml << array_tag("Int32", "type", 1, app.add(p.type.data(), 4ull * n));
  xml << array_tag("Float64", "diameter", 1, app.add(diam.data(), 8ull * n));
  xml << array_tag("Float64", "velocity", 3, app.add(p.v.data(), 24ull * n));
  xml << array_tag("Float64", "angular_velocity", 3, app.add(p.omega.data(), 24ull * n));
  xml << array_tag("Float64", "force", 3, app.add(p.force.data(), 24ull * n));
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
      for (const auto &a : point_arrays)
        x << "<PDataArray type=\"" << a[0] << "\" Name=\"" << a[1]
          << "\" NumberOfComponents=\"" << a[2] << "\"/>\n";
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
