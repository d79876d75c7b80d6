#pragma once
// A small packing: particles of 3 mm inserted by the Appendix B.1 method (lattice with
// random offsets) at the top of a 4 cm x 4 cm x 12 cm box (or between @p box_z_min and
// @p box_z_max), falling under gravity (-z).

#include "dem_test_tools.h"

namespace eunoe::dem::testing
{
inline std::string packing_text(unsigned long n, const std::string &output_path,
                                const std::string &extra = "", unsigned long per_step = 300,
                                unsigned int frequency = 5000, double box_z_min = 0.06,
                                double box_z_max = 0.118)
{
  std::string text = "subsection simulation control\n  set time step = 2e-5\n"
                     "  set time end = 10\n  set log frequency = 100000000\n"
                     "  set output frequency = 0\n  set output boundaries = false\n"
                     "  set output path = " +
                     output_path + "\nend\n";
  text += "subsection model parameters\n"
          "  subsection load balancing\n    set load balance method = dynamic\n"
          "    set threshold = 0.2\n    set dynamic check frequency = 2000\n  end\nend\n";
  text += material_block(3e-3, 2500, 1e7, 0.5, 0.3, 0.1, n, 0, 0, -9.81);
  text += "subsection mesh\n  set grid type = hyper_rectangle\n"
          "  set grid arguments = 0,0,0 : 0.04,0.04,0.12 : false\nend\n";
  text += "subsection insertion info\n  set insertion method = non_uniform\n"
          "  set inserted number of particles at each time step = " +
          std::to_string(per_step) +
          "\n  set insertion frequency = " + std::to_string(frequency) +
          "\n  set insertion box minimum x = 0.002\n  set insertion box minimum y = 0.002\n"
          "  set insertion box minimum z = " +
          num(box_z_min) +
          "\n  set insertion box maximum x = 0.038\n"
          "  set insertion box maximum y = 0.038\n  set insertion box maximum z = " +
          num(box_z_max) +
          "\n"
          "  set insertion distance threshold = 1.3\n  set insertion random number range = "
          "0.3\n"
          "  set insertion random number seed = 19\nend\n";
  return text + extra;
}

/// The smallest gap r_i + r_j - |x_i - x_j| over all pairs (negative: no overlap).
inline double max_pair_overlap(const ParticleStorage &p)
{
  double worst = -1e300;
  for (unsigned int i = 0; i < p.n_owned; ++i)
    for (unsigned int j = i + 1; j < p.n_owned; ++j)
      worst = std::max(worst, p.radius[i] + p.radius[j] - norm(p.x[i] - p.x[j]));
  return worst;
}
} // namespace eunoe::dem::testing
