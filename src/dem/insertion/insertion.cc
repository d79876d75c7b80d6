#include <eunoe/core/input_error.h>
#include <eunoe/dem/insertion/insertion.h>
#include <eunoe/dem/walls/particles_across_walls.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>
#include <sstream>

namespace eunoe::dem
{
namespace
{
/// Diameter of the next particle of type @p t: uniform, or normal truncated at 2.5 sigma.
double draw_diameter(const ParticleType &t, std::mt19937_64 &rng)
{
  if (t.size_distribution != "normal" || t.standard_deviation == 0)
    return t.size_distribution == "normal" ? t.average_diameter : t.diameter;
  std::normal_distribution<double> nd(t.average_diameter, t.standard_deviation);
  for (;;)
  {
    const double d = nd(rng);
    if (d >= t.min_diameter() && d <= t.max_diameter())
      return d;
  }
}

class VolumeInsertion : public Insertion
{
public:
  VolumeInsertion(const InsertionParameters &p, const LagrangianPhysicalProperties &pr)
      : ins(p), props(pr)
  {
    spacing = ins.distance_threshold * props.max_diameter();
    for (unsigned int d = 0; d < 3; ++d)
      n_axis[d] = static_cast<unsigned long>(
          std::floor((ins.box_max[d] - ins.box_min[d]) / spacing + 1e-9));
  }
  unsigned long capacity() const { return n_axis[0] * n_axis[1] * n_axis[2]; }
  bool is_insertion_step(unsigned long step) const override
  {
    return step % ins.frequency == 0;
  }
  bool finished(const std::vector<unsigned long> &inserted) const override
  {
    for (std::size_t t = 0; t < props.types.size(); ++t)
      if (inserted[t] < props.types[t].number)
        return false;
    return true;
  }
  std::vector<NewParticle> generate(unsigned long step,
                                    std::vector<unsigned long> &inserted) const override
  {
    std::vector<NewParticle> out;
    // Types are inserted in order: type 0 until all are in, then type 1, ...
    unsigned long budget = std::min<unsigned long>(ins.inserted_per_step, capacity());
    std::mt19937_64 rng(ins.random_number_seed + step);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    const double dmax = props.max_diameter();
    unsigned long slot = 0;
    for (std::size_t t = 0; t < props.types.size() && budget > 0; ++t)
      while (inserted[t] < props.types[t].number && budget > 0)
      {
        const unsigned long i = slot % n_axis[0];
        const unsigned long j = (slot / n_axis[0]) % n_axis[1];
        const unsigned long k = slot / (n_axis[0] * n_axis[1]);
        NewParticle np;
        np.type = t;
        np.diameter = draw_diameter(props.types[t], rng);
        const unsigned long ijk[3] = {i, j, k};
        for (unsigned int d = 0; d < 3; ++d)
        {
          const double off =
              ins.method == "volume" ? u(rng) * ins.random_number_range * dmax : 0.0;
          np.x[d] = ins.box_min[d] + (ijk[d] + 0.5) * spacing + off;
        }
        out.push_back(np);
        ++inserted[t];
        ++slot;
        --budget;
      }
    return out;
  }
  std::string describe() const override
  {
    std::ostringstream os;
    os << "Insertion: " << ins.method << " in the box, lattice " << n_axis[0] << " x "
       << n_axis[1] << " x " << n_axis[2] << " (" << capacity() << " sites, spacing "
       << spacing << " m), " << ins.inserted_per_step << " every " << ins.frequency
       << " steps";
    if (ins.inserted_per_step > capacity())
      os << " (WARNING: only " << capacity() << " fit in the box per insertion)";
    return os.str();
  }

private:
  InsertionParameters ins;
  LagrangianPhysicalProperties props;
  double spacing = 0;
  unsigned long n_axis[3] = {0, 0, 0};
};

/// list and file methods: a fixed set of particles, inserted at step 0.
class FixedSetInsertion : public Insertion
{
public:
  FixedSetInsertion(std::vector<NewParticle> ps, std::string what)
      : particles(std::move(ps)), label(std::move(what))
  {
  }
  bool is_insertion_step(unsigned long step) const override { return step == 0; }
  bool finished(const std::vector<unsigned long> &inserted) const override
  {
    unsigned long n = 0;
    for (auto i : inserted)
      n += i;
    return n >= particles.size();
  }
  std::vector<NewParticle> generate(unsigned long,
                                    std::vector<unsigned long> &inserted) const override
  {
    for (const auto &p : particles)
      ++inserted[p.type];
    return particles;
  }
  std::string describe() const override
  {
    return "Insertion: " + label + ", " + std::to_string(particles.size()) + " particles";
  }

private:
  std::vector<NewParticle> particles;
  std::string label;
};
} // namespace

std::vector<NewParticle> read_particle_csv(const std::string &file, double default_diameter,
                                           const std::string &prm_file)
{
  std::ifstream in(file);
  if (!in)
    core::throw_input_error(prm_file, "insertion info/insertion file name",
                            "cannot open '" + file + "'", "an existing CSV file");
  std::string line;
  std::getline(in, line);
  std::map<std::string, int> col;
  {
    std::stringstream ss(line);
    std::string name;
    int c = 0;
    while (std::getline(ss, name, ','))
    {
      name.erase(std::remove_if(name.begin(), name.end(), ::isspace), name.end());
      col[name] = c++;
    }
  }
  for (const char *k : {"x", "y", "z"})
    if (!col.count(k))
      core::throw_input_error(
          prm_file, "insertion info/insertion file name",
          "'" + file + "' has no column '" + k + "' in its header",
          "a header naming x, y, z [, diameter, vx, vy, vz, wx, wy, wz, type]");
  auto get = [&](const std::vector<double> &row, const char *k, double dflt)
  {
    const auto it = col.find(k);
    return it == col.end() ? dflt : row.at(it->second);
  };
  std::vector<NewParticle> out;
  unsigned long line_no = 1;
  std::vector<double> row;
  while (std::getline(in, line))
  {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    row.clear();
    std::stringstream ss(line);
    std::string v;
    while (std::getline(ss, v, ','))
    {
      try
      {
        row.push_back(std::stod(v));
      }
      catch (...)
      {
        core::throw_input_error(prm_file, "insertion info/insertion file name",
                                file + ", line " + std::to_string(line_no) +
                                    ": not a number: '" + v + "'");
      }
    }
    if (row.size() < col.size())
      core::throw_input_error(prm_file, "insertion info/insertion file name",
                              file + ", line " + std::to_string(line_no) + ": " +
                                  std::to_string(row.size()) + " values for " +
                                  std::to_string(col.size()) + " columns");
    NewParticle p;
    p.x = {get(row, "x", 0), get(row, "y", 0), get(row, "z", 0)};
    p.v = {get(row, "vx", 0), get(row, "vy", 0), get(row, "vz", 0)};
    p.omega = {get(row, "wx", 0), get(row, "wy", 0), get(row, "wz", 0)};
    p.diameter = get(row, "diameter", default_diameter);
    p.type = static_cast<int>(get(row, "type", 0));
    if (col.count("diameter") && !(p.diameter > 0))
      core::throw_input_error(prm_file, "insertion info/insertion file name",
                              file + ", line " + std::to_string(line_no) +
                                  ": diameter must be positive",
                              "> 0");
    out.push_back(p);
  }
  return out;
}

namespace
{
std::string position(const Vec3 &x)
{
  std::ostringstream os;
  os << std::setprecision(9) << "(" << x.x << ", " << x.y << ", " << x.z << ")";
  return os.str();
}

/// The diameter of a particle of type @p t where the list or file gives none.
double type_diameter(const LagrangianPhysicalProperties &props, int t)
{
  const auto &pt = props.types.at(t);
  return pt.size_distribution == "normal" ? pt.average_diameter : pt.diameter;
}

/// Contacts of a fixed particle set at t = 0 (a packed bed read from a file).
struct InitialContacts
{
  unsigned long pairs = 0; ///< pairs that overlap, within the limit
  double max_fraction = 0; ///< the largest overlap / smaller diameter among them
};

/// A listed or file-inserted particle outside the mesh would be removed at the first
/// rebuild, and one that overlaps a wall or another particle deeply would be blown away
/// at the first step (max_contact_overlap_fraction): input errors naming the particle.
/// Shallower overlaps are contacts, counted for the log.
InitialContacts check_initial_positions(const std::vector<NewParticle> &ps,
                                        const WallSet &walls, const std::string &key,
                                        const std::string &prm_file)
{
  const double max_initial_overlap_fraction = max_contact_overlap_fraction;
  const std::string limit =
      std::to_string(static_cast<int>(100 * max_initial_overlap_fraction)) + " %";
  for (std::size_t k = 0; k < ps.size(); ++k)
  {
    double overlap = 0;
    if (walls.is_outside(ps[k].x))
      core::throw_input_error(prm_file, key,
                              "particle " + std::to_string(k) + " (counting from 0) at " +
                                  position(ps[k].x) + " is outside the mesh",
                              "positions inside the mesh");
    if (lies_across_walls(walls, ps[k].x, 0.5 * ps[k].diameter, overlap))
      core::throw_input_error(
          prm_file, key,
          "particle " + std::to_string(k) + " (counting from 0) at " + position(ps[k].x) +
              " overlaps the mesh's walls by " + std::to_string(overlap) +
              " m, more than " + limit + " of its diameter (placed for other walls?)",
          "particles that overlap the walls by at most " + limit +
              " of their diameter (mesh/particle walls: the mesh's faces by default)");
  }
  InitialContacts contacts;
  // Pairs by cell binning: cells of the largest diameter, each particle against the
  // particles of its own and the 26 neighbouring cells.
  double dmax = 0;
  for (const auto &p : ps)
    dmax = std::max(dmax, p.diameter);
  using Cell = std::array<long, 3>;
  std::map<Cell, std::vector<std::size_t>> cells;
  auto cell_of = [&](const Vec3 &x)
  {
    return Cell{{static_cast<long>(std::floor(x.x / dmax)),
                 static_cast<long>(std::floor(x.y / dmax)),
                 static_cast<long>(std::floor(x.z / dmax))}};
  };
  for (std::size_t k = 0; k < ps.size(); ++k)
    cells[cell_of(ps[k].x)].push_back(k);
  for (std::size_t k = 0; k < ps.size(); ++k)
  {
    const Cell c = cell_of(ps[k].x);
    for (long i = -1; i <= 1; ++i)
      for (long j = -1; j <= 1; ++j)
        for (long l = -1; l <= 1; ++l)
        {
          const auto it = cells.find(Cell{{c[0] + i, c[1] + j, c[2] + l}});
          if (it == cells.end())
            continue;
          for (const std::size_t m : it->second)
          {
            if (m <= k)
              continue;
            const double gap =
                norm(ps[k].x - ps[m].x) - 0.5 * (ps[k].diameter + ps[m].diameter);
            if (gap >= 0)
              continue;
            const double fraction = -gap / std::min(ps[k].diameter, ps[m].diameter);
            if (fraction <= max_initial_overlap_fraction)
            {
              ++contacts.pairs;
              contacts.max_fraction = std::max(contacts.max_fraction, fraction);
              continue;
            }
            core::throw_input_error(
                prm_file, key,
                "particles " + std::to_string(k) + " at " + position(ps[k].x) + " and " +
                    std::to_string(m) + " at " + position(ps[m].x) +
                    " (counting from 0) overlap by " + std::to_string(-gap) +
                    " m at t = 0, more than " + limit + " of the smaller diameter",
                "particles that overlap by at most " + limit +
                    " of the smaller diameter (contacts)");
          }
        }
  }
  return contacts;
}
} // namespace

std::vector<NewParticle> fixed_particle_set(const InsertionParameters &ins,
                                            const LagrangianPhysicalProperties &props,
                                            const std::string &prm_file)
{
  std::vector<NewParticle> ps;
  const auto n_types = static_cast<int>(props.types.size());
  if (ins.method == "list")
  {
    for (std::size_t k = 0; k < ins.list_x.size(); ++k)
    {
      NewParticle p;
      p.x = {ins.list_x[k], ins.list_y[k], ins.list_z[k]};
      auto at = [&](const std::vector<double> &l) { return l.empty() ? 0.0 : l[k]; };
      p.v = {at(ins.list_vx), at(ins.list_vy), at(ins.list_vz)};
      p.omega = {at(ins.list_wx), at(ins.list_wy), at(ins.list_wz)};
      p.type = ins.list_type.empty() ? 0 : static_cast<int>(ins.list_type[k]);
      if (p.type >= n_types)
        core::throw_input_error(prm_file, "insertion info/list type",
                                "particle " + std::to_string(k) + " has type " +
                                    std::to_string(p.type) + ", which is not declared",
                                "0 .. number of particle types - 1");
      p.diameter = ins.list_d.empty() ? type_diameter(props, p.type) : ins.list_d[k];
      if (!(p.diameter > 0))
        core::throw_input_error(prm_file, "insertion info/list diameters",
                                "diameters must be positive", "> 0");
      ps.push_back(p);
    }
    return ps;
  }
  if (ins.method != "file")
    return ps;
  ps = read_particle_csv(ins.file_name, -1.0, prm_file);
  for (auto &p : ps)
  {
    if (p.type < 0 || p.type >= n_types)
      core::throw_input_error(prm_file, "insertion info/insertion file name",
                              "particle type " + std::to_string(p.type) + " in '" +
                                  ins.file_name + "' is not declared",
                              "0 .. number of particle types - 1");
    if (p.diameter < 0) // no diameter column: the type's diameter
      p.diameter = type_diameter(props, p.type);
  }
  return ps;
}

void count_fixed_particle_set(const InsertionParameters &ins,
                              LagrangianPhysicalProperties &props,
                              const std::string &prm_file)
{
  if (ins.method != "list" && ins.method != "file")
    return;
  std::vector<unsigned long> count(props.types.size(), 0);
  for (const auto &p : fixed_particle_set(ins, props, prm_file))
    ++count[p.type];
  const std::string source = ins.method == "list" ? "the list" : "'" + ins.file_name + "'";
  for (std::size_t t = 0; t < count.size(); ++t)
  {
    auto &n = props.types[t].number;
    if (n != 0 && n != count[t])
      core::throw_input_error(prm_file,
                              "lagrangian physical properties/particle type " +
                                  std::to_string(t) + "/number of particles",
                              std::to_string(n) + " contradicts " + source +
                                  ", which holds " + std::to_string(count[t]) +
                                  " particles of type " + std::to_string(t),
                              "0 or " + std::to_string(count[t]));
    n = count[t];
  }
}

std::unique_ptr<Insertion> create_insertion(const InsertionParameters &ins,
                                            const LagrangianPhysicalProperties &props,
                                            const WallSet &walls,
                                            const std::string &prm_file)
{
  if (ins.method == "volume" || ins.method == "uniform")
  {
    auto v = std::make_unique<VolumeInsertion>(ins, props);
    if (v->capacity() == 0)
      core::throw_input_error(
          prm_file, "insertion info/insertion box points coordinates",
          "the box holds no particle at the insertion distance threshold",
          "a box larger than threshold * d_max along each axis");
    return v;
  }
  const auto ps = fixed_particle_set(ins, props, prm_file);
  const bool list = ins.method == "list";
  const InitialContacts contacts = check_initial_positions(
      ps, walls,
      list ? "insertion info/list x, list y, list z"
           : "insertion info/insertion file name ('" + ins.file_name + "')",
      prm_file);
  std::string label = list ? "list" : "file " + ins.file_name;
  if (contacts.pairs > 0)
  {
    std::ostringstream os;
    os << std::setprecision(3) << " (" << contacts.pairs
       << " pairs in contact at t = 0, overlap at most " << 100 * contacts.max_fraction
       << " % of the smaller diameter)";
    label += os.str();
  }
  return std::make_unique<FixedSetInsertion>(ps, label);
}
} // namespace eunoe::dem
