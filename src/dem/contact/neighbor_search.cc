#include <eunoe/dem/contact/neighbor_search.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace eunoe::dem
{
namespace
{
struct Grid
{
  Vec3 lo;
  double inv_h = 1;
  int nx = 1, ny = 1, nz = 1;
  int coord(double v, double l, int n) const
  {
    const int c = static_cast<int>((v - l) * inv_h);
    return std::min(std::max(c, 0), n - 1);
  }
  std::size_t index(const Vec3 &x) const
  {
    return (static_cast<std::size_t>(coord(x.z, lo.z, nz)) * ny + coord(x.y, lo.y, ny)) *
               nx +
           coord(x.x, lo.x, nx);
  }
};

Grid make_grid(const ParticleStorage &p, std::size_t n, double cell)
{
  Grid g;
  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (std::size_t k = 0; k < n; ++k)
    for (unsigned int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(lo[d], p.x[k][d]);
      hi[d] = std::max(hi[d], p.x[k][d]);
    }
  if (n == 0)
    lo = hi = Vec3();
  // Cap the number of cells (a few particles spread far apart must not allocate a
  // huge grid): grow the cell until the grid has at most ~4 cells per particle + 1e5.
  const double max_cells = 4.0 * n + 1e5;
  double h = cell;
  for (;;)
  {
    const double cx = std::floor((hi.x - lo.x) / h) + 1,
                 cy = std::floor((hi.y - lo.y) / h) + 1,
                 cz = std::floor((hi.z - lo.z) / h) + 1;
    if (cx * cy * cz <= max_cells)
    {
      g.nx = static_cast<int>(cx);
      g.ny = static_cast<int>(cy);
      g.nz = static_cast<int>(cz);
      break;
    }
    h *= 1.25;
  }
  g.lo = lo;
  g.inv_h = 1.0 / h;
  return g;
}
} // namespace

std::vector<unsigned int> NeighborSearch::spatial_order(const ParticleStorage &p,
                                                        double cell_size) const
{
  const std::size_t n = p.n_owned;
  const Grid g = make_grid(p, n, cell_size);
  const std::size_t nc = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
  std::vector<std::uint32_t> count(nc + 1, 0), cell(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    cell[k] = g.index(p.x[k]);
    ++count[cell[k] + 1];
  }
  for (std::size_t c = 0; c < nc; ++c)
    count[c + 1] += count[c];
  std::vector<unsigned int> perm(n);
  for (std::size_t k = 0; k < n; ++k)
    perm[count[cell[k]]++] = k;
  return perm;
}

void NeighborSearch::build_pairs(const ParticleStorage &p, double skin,
                                 const RecordTable &records, PairList &pairs)
{
  pairs.clear();
  const std::size_t n = p.size(), n_owned = p.n_owned;
  double r_max = 0;
  for (std::size_t k = 0; k < n; ++k)
    r_max = std::max(r_max, p.radius[k]);
  const double reach = 2 * r_max + skin;
  const Grid g = make_grid(p, n, reach);
  const std::size_t nc = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
  cell_start.assign(nc + 1, 0);
  cell_items.resize(n);
  std::vector<std::uint32_t> cell(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    cell[k] = g.index(p.x[k]);
    ++cell_start[cell[k] + 1];
  }
  for (std::size_t c = 0; c < nc; ++c)
    cell_start[c + 1] += cell_start[c];
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t k = 0; k < n; ++k)
      cell_items[fill[cell[k]]++] = k;
  }
  pairs.a.reserve(8 * n_owned);
  pairs.b.reserve(8 * n_owned);
  pairs.hist.reserve(8 * n_owned);
  for (std::size_t i = 0; i < n_owned; ++i)
  {
    const Vec3 xi = p.x[i];
    const int cx = g.coord(xi.x, g.lo.x, g.nx), cy = g.coord(xi.y, g.lo.y, g.ny),
              cz = g.coord(xi.z, g.lo.z, g.nz);
    for (int kz = std::max(cz - 1, 0); kz <= std::min(cz + 1, g.nz - 1); ++kz)
      for (int ky = std::max(cy - 1, 0); ky <= std::min(cy + 1, g.ny - 1); ++ky)
        for (int kx = std::max(cx - 1, 0); kx <= std::min(cx + 1, g.nx - 1); ++kx)
        {
          const std::size_t c = (static_cast<std::size_t>(kz) * g.ny + ky) * g.nx + kx;
          for (std::uint32_t s = cell_start[c]; s < cell_start[c + 1]; ++s)
          {
            const std::uint32_t j = cell_items[s];
            if (j < n_owned && j <= i)
              continue;
            const double cut = p.radius[i] + p.radius[j] + skin;
            if (norm2(p.x[j] - xi) >= cut * cut)
              continue;
            // Orient by global id (see contact_lists.h).
            const bool i_first = p.id[i] < p.id[j];
            const std::uint32_t a = i_first ? i : j, b = i_first ? j : i;
            pairs.a.push_back(a);
            pairs.b.push_back(b);
            pairs.hist.push_back(records.find(i, p.id[j]));
          }
        }
  }
}

void NeighborSearch::build_walls(const ParticleStorage &p, double skin,
                                 const WallSet &walls, const RecordTable &records,
                                 WallContactList &contacts) const
{
  contacts.clear();
  for (std::uint32_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t w = 0; w < walls.size(); ++w)
      if (walls.is_candidate(w, p.x[i], p.radius[i] + skin))
      {
        contacts.particle.push_back(i);
        contacts.wall.push_back(w);
        contacts.hist.push_back(records.find(i, -1 - static_cast<std::int64_t>(w)));
      }
}

RecordTable NeighborSearch::collect_records(const ParticleStorage &p, const PairList &pairs,
                                            const WallContactList &contacts)
{
  const std::size_t n = p.n_owned;
  RecordTable t;
  t.offset.assign(n + 1, 0);
  auto nonzero = [](const Vec3 &h) { return h.x != 0.0 || h.y != 0.0 || h.z != 0.0; };
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (nonzero(pairs.hist[k]))
    {
      if (pairs.a[k] < n)
        ++t.offset[pairs.a[k] + 1];
      if (pairs.b[k] < n)
        ++t.offset[pairs.b[k] + 1];
    }
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (nonzero(contacts.hist[k]))
      ++t.offset[contacts.particle[k] + 1];
  for (std::size_t k = 0; k < n; ++k)
    t.offset[k + 1] += t.offset[k];
  t.rec.resize(t.offset[n]);
  std::vector<std::uint32_t> fill(t.offset.begin(), t.offset.end() - 1);
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (nonzero(pairs.hist[k]))
    {
      const std::uint32_t a = pairs.a[k], b = pairs.b[k];
      if (a < n)
        t.rec[fill[a]++] = {p.id[b], pairs.hist[k]};
      if (b < n)
        t.rec[fill[b]++] = {p.id[a], pairs.hist[k]};
    }
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (nonzero(contacts.hist[k]))
      t.rec[fill[contacts.particle[k]]++] = {
          -1 - static_cast<std::int64_t>(contacts.wall[k]), contacts.hist[k]};
  return t;
}
} // namespace eunoe::dem
