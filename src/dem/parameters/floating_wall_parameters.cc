#include <eunoe/core/input_error.h>
#include <eunoe/dem/parameters/floating_wall_parameters.h>

#include <deal.II/base/utilities.h>

#include <cmath>

namespace eunoe::dem
{
void FloatingWallParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("floating walls");
  prm.declare_entry("number of floating walls", "0", Patterns::Integer(0, max_walls),
                    "number of 'wall N' subsections used");
  for (unsigned int w = 0; w < max_walls; ++w)
  {
    prm.enter_subsection("wall " + std::to_string(w));
    prm.declare_entry("point on wall", "0, 0, 0", Patterns::List(Patterns::Double(), 3, 3),
                      "a point of the plane x, y, z (m); Lethe 2023: subsection point "
                      "on wall with x, y, z");
    prm.declare_entry("normal vector", "0, 0, 1", Patterns::List(Patterns::Double(), 3, 3),
                      "normal of the plane nx, ny, nz; Lethe "
                      "2023: subsection normal vector with nx, ny, nz");
    prm.declare_entry("start time", "0", Patterns::Double(0), "active from (s)");
    prm.declare_entry("end time", "1e30", Patterns::Double(0), "active until (s)");
    prm.leave_subsection();
  }
  prm.leave_subsection();
}

void FloatingWallParameters::parse_parameters(dealii::ParameterHandler &prm,
                                              const std::string &file)
{
  prm.enter_subsection("floating walls");
  const unsigned int n = prm.get_integer("number of floating walls");
  walls.assign(n, FloatingWall());
  for (unsigned int w = 0; w < n; ++w)
  {
    auto &fw = walls[w];
    prm.enter_subsection("wall " + std::to_string(w));
    const auto vec = [&](const std::string &key)
    {
      const auto v = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get(key), ','));
      return std::array<double, 3>{{v[0], v[1], v[2]}};
    };
    fw.point = vec("point on wall");
    fw.normal = vec("normal vector");
    fw.start_time = prm.get_double("start time");
    fw.end_time = prm.get_double("end time");
    prm.leave_subsection();
    const double len = std::sqrt(fw.normal[0] * fw.normal[0] + fw.normal[1] * fw.normal[1] +
                                 fw.normal[2] * fw.normal[2]);
    if (!(len > 0))
      core::throw_input_error(file,
                              "floating walls/wall " + std::to_string(w) + "/normal vector",
                              "the normal is zero", "a non-zero vector");
    for (auto &c : fw.normal)
      c /= len;
  }
  prm.leave_subsection();
}
} // namespace eunoe::dem
