#include <eunoe/core/input_error.h>
#include <eunoe/dem/parameters/insertion_parameters.h>

#include <deal.II/base/utilities.h>

#include <fstream>

namespace eunoe::dem
{
void InsertionParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  using namespace dealii;
  prm.enter_subsection("insertion info");
  prm.declare_entry(
      "insertion method", "volume", Patterns::Selection("volume|uniform|list|file"),
      "volume (Lethe 2023: non_uniform): lattice in the box with random offsets; "
      "uniform: the lattice alone; list: the 'list x/y/z' positions; file: 'insertion "
      "file name'");
  prm.declare_entry("inserted number of particles at each time step", "1000",
                    Patterns::Integer(1), "particles inserted at each insertion step");
  prm.declare_entry("insertion frequency", "10000", Patterns::Integer(1),
                    "steps between insertion steps (the first is step 0)");
  prm.declare_entry(
      "insertion box points coordinates", "0, 0, 0 : 1, 1, 1",
      Patterns::List(Patterns::List(Patterns::Double(), 3, 3, ","), 2, 2, ":"),
      "two opposite corners of the insertion box, x0, y0, z0 : x1, y1, z1 "
      "(m); Lethe 2023: insertion box minimum/maximum x/y/z");
  prm.declare_entry("insertion distance threshold", "1.3", Patterns::Double(1.0),
                    "lattice spacing as a multiple of the largest diameter (>= 1)");
  prm.declare_entry("insertion maximum offset", "0.3", Patterns::Double(0),
                    "random offset range as a multiple of the largest diameter; "
                    "threshold - offset must be >= 1 so that no pair overlaps (Lethe "
                    "2023: insertion random number range)");
  prm.declare_entry("insertion prn seed", "1", Patterns::Integer(0),
                    "seed of the offsets (each insertion step draws from seed + step; "
                    "Lethe 2023: insertion random number seed)");
  const std::string list_doc = "list method: comma-separated values, one per particle";
  for (const std::string k : {"list x", "list y", "list z", "list velocity x",
                              "list velocity y", "list velocity z", "list omega x",
                              "list omega y", "list omega z", "list diameters"})
    prm.declare_entry(k, "",
                      Patterns::List(Patterns::Double(), 0, Patterns::List::max_int_value),
                      list_doc);
  prm.declare_entry("list type", "",
                    Patterns::List(Patterns::Integer(0), 0, Patterns::List::max_int_value),
                    "list method: the particle type of each listed particle (empty: all "
                    "type 0)");
  prm.declare_entry("insertion file name", "particles.csv", Patterns::Anything(),
                    "file method: CSV with a header naming columns x,y,z and optionally "
                    "diameter, vx,vy,vz, wx,wy,wz, type (other columns are ignored)");
  prm.leave_subsection();
}

void InsertionParameters::parse_parameters(dealii::ParameterHandler &prm,
                                           const std::string &file)
{
  prm.enter_subsection("insertion info");
  method = prm.get("insertion method");
  inserted_per_step = prm.get_integer("inserted number of particles at each time step");
  frequency = prm.get_integer("insertion frequency");
  const char axes[3] = {'x', 'y', 'z'};
  {
    const auto corners = dealii::Utilities::split_string_list(
        prm.get("insertion box points coordinates"), ':');
    const auto lo = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(corners[0], ','));
    const auto hi = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(corners[1], ','));
    for (unsigned int d = 0; d < 3; ++d)
    {
      box_min[d] = lo[d];
      box_max[d] = hi[d];
    }
  }
  distance_threshold = prm.get_double("insertion distance threshold");
  random_number_range = prm.get_double("insertion maximum offset");
  random_number_seed = prm.get_integer("insertion prn seed");
  auto list = [&](const std::string &k)
  {
    return dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get(k), ','));
  };
  list_x = list("list x");
  list_y = list("list y");
  list_z = list("list z");
  list_vx = list("list velocity x");
  list_vy = list("list velocity y");
  list_vz = list("list velocity z");
  list_wx = list("list omega x");
  list_wy = list("list omega y");
  list_wz = list("list omega z");
  list_d = list("list diameters");
  for (const double t : list("list type"))
    list_type.push_back(static_cast<unsigned int>(t));
  file_name = prm.get("insertion file name");
  prm.leave_subsection();

  const std::string sec = "insertion info/";
  if (method == "volume" || method == "uniform")
  {
    for (unsigned int d = 0; d < 3; ++d)
      if (!(box_max[d] > box_min[d]))
        core::throw_input_error(file, sec + "insertion box points coordinates",
                                std::string("the second corner's ") + axes[d] +
                                    " must exceed the first's",
                                "x0 < x1, y0 < y1, z0 < z1");
    if (method == "volume" && distance_threshold - random_number_range < 1.0)
      core::throw_input_error(file, sec + "insertion maximum offset",
                              "threshold - range < 1 lets inserted particles overlap",
                              "range <= distance threshold - 1");
  }
  if (method == "list")
  {
    const std::size_t n = list_x.size();
    if (n == 0 || list_y.size() != n || list_z.size() != n)
      core::throw_input_error(file, sec + "list x",
                              "list x, y and z must have the same, "
                              "non-zero number of values",
                              "equal-length lists");
    for (auto *l : {&list_vx, &list_vy, &list_vz, &list_wx, &list_wy, &list_wz, &list_d})
      if (!l->empty() && l->size() != n)
        core::throw_input_error(file, sec + "list velocity/omega/diameters",
                                "must be empty or have one value per particle",
                                std::to_string(n) + " values");
    if (!list_type.empty() && list_type.size() != n)
      core::throw_input_error(file, sec + "list type",
                              "must be empty or have one value per particle",
                              std::to_string(n) + " values");
  }
  if (method == "file")
  {
    std::ifstream in(file_name);
    if (!in)
      core::throw_input_error(file, sec + "insertion file name",
                              "cannot open '" + file_name + "'", "an existing CSV file");
  }
}
} // namespace eunoe::dem
