// The tangential history of a contact whose normal turns (MODELS.md: the stored overlap
// is rotated into the current tangent plane, then advanced by v_t dt;
// include/eunoe/dem/contact/tangential_history.h). A contact frame turned rigidly about
// the y axis by 90 degrees, the history in the plane in which the normal turns:
// 1. in 1000 steps of 1.6e-3 rad (the rescaled branch) the history is the initial one
//    rotated by 90 degrees, to round-off (1e-12 of its length);
// 2. in 100,000 steps of 1e-6 rad (0.1 rad; the branch without rescaling, below 1e-5 rad
//    per step) the same to 1e-7 (the length shrinks by 1 - cos(1e-6) = 5e-13 per step);
// 3. a history with a component along the rotation axis keeps its length (1e-12); its
//    axial part grows by the first-order error of the projection-rescaling,
//    a^2 dtheta^2 / (2 |h|^2) per step (1e-3 after 90 degrees in 1000 steps, within 1 %);
// 4. with a fixed normal, the history grows by v_t dt; and it stays in the tangent plane.

#include "dem_test_tools.h"

#include <eunoe/dem/contact/tangential_history.h>

using namespace eunoe::dem;
using namespace eunoe::dem::testing;

namespace
{
/// Turns the normal (0, 0, 1) about y by @p steps steps of @p dtheta, advancing @p h
/// (with v_t = 0); returns the largest |h . n| / |h| seen.
double turn(Vec3 &h, unsigned long steps, double dtheta)
{
  double off_plane = 0;
  for (unsigned long s = 1; s <= steps; ++s)
  {
    const double th = s * dtheta;
    const Vec3 n = {std::sin(th), 0, std::cos(th)};
    advance_history(h, n, Vec3(), 1e-5);
    off_plane = std::max(off_plane, std::abs(dot(h, n)) / norm(h));
  }
  return off_plane;
}
} // namespace

int main()
{
  const double a = 1e-6; // m, a typical tangential overlap
  {
    Vec3 h = {a, 0, 0}; // tangent, in the x-z plane in which the normal turns
    const double off = turn(h, 1000, 0.5 * M_PI / 1000);
    const Vec3 expected = {0, 0, -a}; // (cos, 0, -sin) at 90 degrees
    std::cout << "90 degrees in 1000 steps: h = (" << h.x << ", " << h.y << ", " << h.z
              << ")\n";
    check_close("rotated history, 1000 steps: |h - R h0| / |h0| (vs 0, absolute 1e-12)",
                norm(h - expected) / a + 1.0, 1.0, 1e-12);
    check("history in the tangent plane at every step (|h.n| < 1e-14 |h|)", off < 1e-14);
  }
  {
    Vec3 h = {a, 0, 0};
    const unsigned long steps = 100000;
    const double dth = 1e-6;
    turn(h, steps, dth);
    const double th = steps * dth;
    const Vec3 expected = {a * std::cos(th), 0, -a * std::sin(th)};
    check_close("rotated history, 1e5 steps of 1e-6 rad: |h - R h0| / |h0| (vs 0, "
                "absolute 1e-7)",
                norm(h - expected) / a + 1.0, 1.0, 1e-7);
  }
  {
    Vec3 h = {a, 0.5 * a, 0}; // also a component along the rotation axis y
    turn(h, 1000, 0.5 * M_PI / 1000);
    // Projection then rescaling is not the exact rotation for such a history: each
    // step shortens the in-plane part by cos(dtheta) and the rescaling lengthens both,
    // so the axial part grows by the factor 1 + a^2 dtheta^2 / (2 |h|^2) per step.
    const double dth = 0.5 * M_PI / 1000;
    check_close("component along the rotation axis: relative growth (vs N a^2 dtheta^2 / "
                "(2 |h|^2))",
                h.y / (0.5 * a) - 1, 1000 * dth * dth / (2 * 1.25), 0.01);
    check_close("length kept", norm(h), std::sqrt(1.25) * a, 1e-12);
  }
  {
    Vec3 h;
    const Vec3 n = {0, 0, 1}, vt = {0.3, -0.2, 0};
    for (int s = 0; s < 100; ++s)
      advance_history(h, n, vt, 1e-6);
    check_close("fixed normal: h = v_t t (x)", h.x, 0.3 * 1e-4, 1e-12);
    check_close("fixed normal: h = v_t t (y)", h.y, -0.2 * 1e-4, 1e-12);
  }
  return report();
}
