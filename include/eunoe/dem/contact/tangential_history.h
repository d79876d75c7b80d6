#pragma once
// The tangential overlap (history) of a contact, carried from step to step (MODELS.md):
// rotated into the current tangent plane, then advanced by v_t dt.

#include <eunoe/dem/particles/vec3.h>

#include <cmath>

namespace eunoe::dem
{
/// Rotates the stored tangential overlap @p h into the tangent plane of the unit normal
/// @p n and advances it by @p vt @p dt. The rotation is the projection onto the tangent
/// plane followed by a rescaling to the old length (for an overlap in the plane in which
/// the normal turns, this is the exact rotation by the angle the normal turned); the
/// rescaling (a square root and a division) is skipped when the normal turned by less
/// than 1e-5 rad in the step, where it would change the length by less than 5e-11 (a
/// settled bed: nearly every contact, every step).
inline void advance_history(Vec3 &h, const Vec3 &n, const Vec3 &vt, double dt)
{
  const double hn = dot(h, n);
  const double h2 = norm2(h);
  h.x -= hn * n.x;
  h.y -= hn * n.y;
  h.z -= hn * n.z;
  // Branch-free (a factor of exactly 1 when the rescaling is skipped), so that the pair
  // kernel's loop vectorises.
  const double hp2 = h2 - hn * hn;
  const double s = hn * hn > 1e-10 * h2 ? (hp2 > 0.0 ? std::sqrt(h2 / hp2) : 0.0) : 1.0;
  h.x *= s;
  h.y *= s;
  h.z *= s;
  h.x += vt.x * dt;
  h.y += vt.y * dt;
  h.z += vt.z * dt;
}
} // namespace eunoe::dem
