#include <eunoe/core/input_error.h>
#include <eunoe/dem/insertion/insertion.h>

#include <algorithm>
#include <cmath>
#include <fstream>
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
              ins.method == "non_uniform" ? u(rng) * ins.random_number_range * dmax : 0.0;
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
    if (!(p.diameter > 0))
      core::throw_input_error(prm_file, "insertion info/insertion file name",
                              file + ", line " + std::to_string(line_no) +
                                  ": diameter must be positive",
                              "> 0");
    out.push_back(p);
  }
  return out;
}

std::unique_ptr<Insertion> create_insertion(const InsertionParameters &ins,
                                            const LagrangianPhysicalProperties &props,
                                            const std::string &prm_file)
{
  if (ins.method == "non_uniform" || ins.method == "uniform")
  {
    auto v = std::make_unique<VolumeInsertion>(ins, props);
    if (v->capacity() == 0)
      core::throw_input_error(
          prm_file, "insertion info/insertion box",
          "the box holds no particle at the insertion distance threshold",
          "a box larger than threshold * d_max along each axis");
    return v;
  }
  const double d0 = props.types.at(0).size_distribution == "normal"
                        ? props.types[0].average_diameter
                        : props.types[0].diameter;
  std::vector<NewParticle> ps;
  if (ins.method == "list")
  {
    for (std::size_t k = 0; k < ins.list_x.size(); ++k)
    {
      NewParticle p;
      p.x = {ins.list_x[k], ins.list_y[k], ins.list_z[k]};
      auto at = [&](const std::vector<double> &l) { return l.empty() ? 0.0 : l[k]; };
      p.v = {at(ins.list_vx), at(ins.list_vy), at(ins.list_vz)};
      p.omega = {at(ins.list_wx), at(ins.list_wy), at(ins.list_wz)};
      p.diameter = ins.list_d.empty() ? d0 : ins.list_d[k];
      if (!(p.diameter > 0))
        core::throw_input_error(prm_file, "insertion info/list diameters",
                                "diameters must be positive", "> 0");
      ps.push_back(p);
    }
    return std::make_unique<FixedSetInsertion>(ps, "list");
  }
  ps = read_particle_csv(ins.file_name, d0, prm_file);
  for (const auto &p : ps)
    if (p.type < 0 || p.type >= static_cast<int>(props.types.size()))
      core::throw_input_error(prm_file, "insertion info/insertion file name",
                              "particle type " + std::to_string(p.type) + " in '" +
                                  ins.file_name + "' is not declared",
                              "0 .. number of particle types - 1");
  return std::make_unique<FixedSetInsertion>(ps, "file " + ins.file_name);
}
} // namespace eunoe::dem
