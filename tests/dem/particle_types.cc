// Several particle types and the normal size distribution: two types inserted together
// (type 0 uniform, 3 mm; type 1 normal, mean 4 mm, standard deviation 0.4 mm, truncated
// at 2.5 standard deviations): the count of each type, the sample mean of type 1 within
// four standard errors of 4 mm, its sample standard deviation within 15 % of the
// truncated normal's (0.9546 sigma for truncation at +-2.5 sigma), every diameter inside
// the truncation, each type's density giving its mass, and no overlap after insertion.

#include "packing_tools.h"

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::string text = packing_text(0, "./output-types/", "", 500, 5000);
  // Replace the single-type material block by two types.
  const auto a = text.find("subsection lagrangian physical properties");
  const auto b = text.find("subsection mesh");
  const std::string types =
      "subsection lagrangian physical properties\n  set gz = -9.81\n"
      "  set number of particle types = 2\n"
      "  subsection particle type 0\n    set diameter = 0.003\n    set number = 200\n"
      "    set density particles = 2500\n  end\n"
      "  subsection particle type 1\n    set size distribution type = normal\n"
      "    set average diameter = 0.004\n    set standard deviation = 0.0004\n"
      "    set number = 300\n    set density particles = 1100\n  end\nend\n";
  text = text.substr(0, a) + types + text.substr(b);
  DEMSolver s(MPI_COMM_SELF);
  s.set_parameters(parameters_from(text, "types.prm"));
  s.setup();
  // The box holds 200 lattice sites at 1.3 d_max: 200 particles per insertion step.
  check("first insertion: 200 particles, no overlap",
        s.n_global_particles() == 200 && max_pair_overlap(s.particles()) < 0);
  s.advance(10000); // insertions at steps 5000 and 10000
  const auto &p = s.particles();
  unsigned int n0 = 0, n1 = 0;
  double sum = 0, sum2 = 0, dmin = 1, dmax = 0;
  bool mass_ok = true;
  for (unsigned int k = 0; k < p.n_owned; ++k)
  {
    const double d = 2 * p.radius[k];
    const double rho = p.type[k] == 0 ? 2500 : 1100;
    mass_ok =
        mass_ok && std::abs(p.mass[k] - rho * M_PI / 6 * d * d * d) < 1e-12 * p.mass[k];
    if (p.type[k] == 0)
    {
      ++n0;
      continue;
    }
    ++n1;
    sum += d;
    sum2 += d * d;
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
  }
  const double mean = sum / n1, sd = std::sqrt(sum2 / n1 - mean * mean);
  std::cout << "type 1: mean " << mean << " m, standard deviation " << sd << " m, range ["
            << dmin << ", " << dmax << "] m\n";
  check("200 particles of type 0", n0 == 200);
  check("300 particles of type 1", n1 == 300);
  check("type 1 mean within 4 standard errors of 4 mm",
        std::abs(mean - 0.004) < 4 * 0.0004 / std::sqrt(300.0));
  check_close("type 1 standard deviation (truncated normal)", sd, 0.9546 * 0.0004, 0.15);
  check("all type 1 diameters within 2.5 standard deviations",
        dmin >= 0.004 - 2.5 * 0.0004 && dmax <= 0.004 + 2.5 * 0.0004);
  check("each particle's mass from its type's density", mass_ok);
  return report();
}
