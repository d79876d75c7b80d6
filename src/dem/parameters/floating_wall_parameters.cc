#include <eunoe/core/input_error.h>
#include <eunoe/dem/parameters/floating_wall_parameters.h>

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
    prm.enter_subsection("point on wall");
    for (const char *c : {"x", "y", "z"})
      prm.declare_entry(c, "0", Patterns::Double(), "a point of the plane (m)");
    prm.leave_subsection();
    prm.enter_subsection("normal vector");
    prm.declare_entry("nx", "0", Patterns::Double(), "normal, x");
    prm.declare_entry("ny", "0", Patterns::Double(), "normal, y");
    prm.declare_entry("nz", "1", Patterns::Double(), "normal, z");
    prm.leave_subsection();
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
    prm.enter_subsection("point on wall");
    fw.point = {{prm.get_double("x"), prm.get_double("y"), prm.get_double("z")}};
    prm.leave_subsection();
    prm.enter_subsection("normal vector");
    fw.normal = {{prm.get_double("nx"), prm.get_double("ny"), prm.get_double("nz")}};
    prm.leave_subsection();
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
