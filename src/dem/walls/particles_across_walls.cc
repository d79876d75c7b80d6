#include <eunoe/dem/walls/particles_across_walls.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace eunoe::dem
{
bool lies_across_walls(const WallSet &walls, const Vec3 &x, const double r, double &overlap)
{
  overlap = walls.mesh_wall_overlap(x, r);
  return walls.is_outside(x) || overlap > max_contact_overlap_fraction * 2 * r;
}

ParticlesAcrossWalls find_particles_across_walls(const ParticleStorage &p,
                                                 const WallSet &walls, MPI_Comm comm,
                                                 const unsigned int n_named)
{
  // [id, x, y, z, overlap, outside] of each particle across the walls, gathered.
  std::vector<double> local;
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    double overlap = 0;
    if (lies_across_walls(walls, p.x[k], p.radius[k], overlap))
      local.insert(local.end(), {static_cast<double>(p.id[k]), p.x[k].x, p.x[k].y, p.x[k].z,
                                 overlap, walls.is_outside(p.x[k]) ? 1.0 : 0.0});
  }
  std::vector<std::vector<double>> rows;
  for (const auto &from : dealii::Utilities::MPI::all_gather(comm, local))
    for (std::size_t q = 0; q + 6 <= from.size(); q += 6)
      rows.emplace_back(from.begin() + q, from.begin() + q + 6);
  std::sort(rows.begin(), rows.end());
  ParticlesAcrossWalls out;
  out.count = rows.size();
  std::ostringstream os;
  os << std::setprecision(6);
  for (std::size_t k = 0; k < rows.size() && k < n_named; ++k)
  {
    const auto &r = rows[k];
    os << (k ? "; " : "") << "id " << static_cast<std::int64_t>(r[0]) << " at (" << r[1]
       << ", " << r[2] << ", " << r[3] << ") m "
       << (r[5] > 0 ? "has its centre outside the walls"
                    : "overlaps a wall by " + std::to_string(r[4]) + " m");
  }
  if (rows.size() > n_named)
    os << "; and " << rows.size() - n_named << " more";
  out.named = os.str();
  return out;
}
} // namespace eunoe::dem
