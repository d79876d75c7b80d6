// Sliding oblique impacts against the rigid-body Coulomb limit (issue 9 section 3,
// issue 10 item 5). When the contact slides throughout the impact, the tangential
// impulse is mu times the normal impulse m* (1 + e) v_n, and the spin it gives follows:
//   sphere on a plane:   w = R mu m (1 + e) v_n / I = 5 mu (1 + e) v_n / (2 R),
//   two equal spheres:   dw = 5 mu (1 + e) v_n / (4 R) each (m* = m / 2),
// with v_n the normal approach speed. Sliding throughout needs a contact-point slip
// v_t > 7/2 mu (1 + e) v_n; here mu = 0.1 and e = 0.98: v_t / v_n > 0.69, i.e.
// theta > 35 degrees from the normal; theta = 60 and 75 degrees are tested (the sphere
// on the plane: velocity at theta; the two spheres: head-on, spinning so that their
// contact points slip at theta; a sideways velocity would turn their normal during the
// impact). The
// spin is within 1 % of the limit with the nominal e = 0.98 (the measured restitution
// is printed), for the wall law (hertz_mindlin_limit_overlap) and, between two
// spheres, for both Coulomb laws: hertz_mindlin_limit_overlap and
// hertz_mindlin_limit_force. Eunoe uses R as the lever arm of the tangential force (see
// doc/dem.md for how this differs from LIGGGHTS).

#include "dem_test_tools.h"

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

namespace
{
constexpr double d = 3.09e-3, r = 0.5 * d, e = 0.98, mu = 0.1, gap = 1e-4;

std::string common_text(const std::string &law, unsigned long n, const std::string &mesh)
{
  return "subsection simulation control\n  set time step = 1e-6\n  set time end = 1\n"
         "  set log frequency = 100000000\n  set output frequency = 0\n"
         "  set output boundaries = false\n  set output path = ./output-oblique/\nend\n"
         "subsection model parameters\n  set particle particle contact force method = " +
         law + "\n  set rolling resistance torque method = no_resistance\nend\n" +
         material_block(d, 3586, 1e7, e, mu, 0, n) +
         "subsection mesh\n  set grid type = hyper_rectangle\n  set grid arguments = " +
         mesh + "\nend\n";
}

/// Sphere onto the floor z = 0 at @p theta from the normal, 1 m/s; returns |w| R / v_n
/// divided by the limit 5 mu (1 + e) / 2, and the measured restitution.
std::pair<double, double> wall_impact(double theta)
{
  const double vn = std::cos(theta), vt = std::sin(theta);
  const std::string text =
      common_text("hertz_mindlin_limit_overlap", 1,
                  "-0.02,-0.02,0 : 0.5,0.02,0.1 : false") +
      "subsection insertion info\n  set insertion method = list\n  set list x = 0\n"
      "  set list y = 0\n  set list z = " +
      num(r + gap) + "\n  set list velocity x = " + num(vt) +
      "\n  set list velocity z = " + num(-vn) + "\nend\n";
  DEMSolver s(MPI_COMM_SELF);
  s.set_parameters(parameters_from(text, "wall.prm"));
  s.setup();
  s.advance(2000); // gap 0.2 ms, contact about 0.5 ms
  const auto &p = s.particles();
  check("wall impact: the sphere has left the wall", p.x[0].z > r);
  const double slip = p.v[0].x - r * p.omega[0].y; // contact-point speed at the end
  check("wall impact: still sliding at the end (contact-point speed > 0)", slip > 0);
  return {std::abs(p.omega[0].y) * r / vn / (2.5 * mu * (1 + e)), p.v[0].z / vn};
}

/// Two spheres along x, approach speed v_n = cos(theta), both spinning about z at
/// w0 = sin(theta) / (2R), so that the contact points slip at sin(theta) (the centres
/// move along the normal: the normal stays put but for the small sideways velocity
/// that friction gives them). Returns the spin change |w0 - w_z| R / v_n divided by
/// 5 mu (1 + e) / 4 (the smaller ratio of the two), and the measured restitution.
std::pair<double, double> pair_impact(double theta, const std::string &law)
{
  const double vn = std::cos(theta), w0 = std::sin(theta) / (2 * r);
  const std::string text =
      common_text(law, 2, "-0.01,-0.01,-0.01 : 0.01,0.01,0.01 : false") +
      "subsection insertion info\n  set insertion method = list\n  set list x = " +
      num(-(r + gap)) + ", " + num(r + gap) +
      "\n  set list y = 0, 0\n  set list z = 0, 0\n  set list velocity x = " +
      num(0.5 * vn) + ", " + num(-0.5 * vn) + "\n  set list omega z = " + num(w0) + ", " +
      num(w0) + "\nend\n";
  DEMSolver s(MPI_COMM_SELF);
  s.set_parameters(parameters_from(text, "pair.prm"));
  s.setup();
  s.advance(2000);
  const auto &p = s.particles();
  const unsigned int a = p.x[0].x < p.x[1].x ? 0 : 1, b = 1 - a;
  check("pair impact: the spheres have separated", norm(p.x[b] - p.x[a]) > d);
  check("pair impact: still slipping at the end (both spins > 0)",
        p.omega[a].z > 0 && p.omega[b].z > 0);
  const double ratio =
      std::min(w0 - p.omega[a].z, w0 - p.omega[b].z) * r / vn / (1.25 * mu * (1 + e));
  return {ratio, (p.v[b].x - p.v[a].x) / vn};
}
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const double deg : {60.0, 75.0})
  {
    const double th = deg * M_PI / 180;
    const auto [w, e_wall] = wall_impact(th);
    std::cout << "sphere on a plane, theta = " << deg << " deg: measured e = " << e_wall
              << "\n";
    check_close("spin / rigid-body Coulomb limit, plane, theta = " + num(deg) + " deg", w,
                1.0, 0.01);
    for (const std::string law :
         {"hertz_mindlin_limit_overlap", "hertz_mindlin_limit_force"})
    {
      const auto [wp, e_pair] = pair_impact(th, law);
      std::cout << "two spheres, " << law << ", theta = " << deg
                << " deg: measured e = " << e_pair << "\n";
      check_close("spin / rigid-body Coulomb limit, two spheres, " + law +
                      ", theta = " + num(deg) + " deg",
                  wp, 1.0, 0.01);
    }
  }
  return report();
}
