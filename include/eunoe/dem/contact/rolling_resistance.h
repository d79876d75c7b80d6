#pragma once
// Rolling resistance torques (MODELS.md; Lethe's two laws), on particle i of a pair:
//   constant: M_r = -mu_r R* |f_n| w_hat,            w_hat = (w_i - w_j)/|w_i - w_j|
//   viscous:  M_r = -mu_r R* |f_n| |v_w| w_hat,      v_w = w_i x R_i n - w_j x R_j n
// Particle j receives -M_r. For a wall, w_j = 0 and R_j = infinity (R* = R_i).

#include <eunoe/dem/contact/contact_properties.h>
#include <eunoe/dem/particles/vec3.h>

namespace eunoe::dem
{
struct NoRollingResistance
{
  static constexpr const char *name = "none";
  static inline Vec3 torque(const PairProperties &, double, double, const Vec3 &,
                            const Vec3 &, const Vec3 &, double, double)
  {
    return Vec3();
  }
};

struct ConstantRollingResistance
{
  static constexpr const char *name = "constant";
  static inline Vec3 torque(const PairProperties &p, double r_eff, double fn,
                            const Vec3 &wi, const Vec3 &wj, const Vec3 &, double, double)
  {
    const Vec3 w = wi - wj;
    const double wn2 = norm2(w);
    // Branch-free (zero when the particles do not roll), for the vectorised pair loop.
    const double c =
        wn2 > 0.0 ? -p.rolling_friction * r_eff * std::abs(fn) / std::sqrt(wn2) : 0.0;
    return c * w;
  }
};

struct ViscousRollingResistance
{
  static constexpr const char *name = "viscous";
  static inline Vec3 torque(const PairProperties &p, double r_eff, double fn,
                            const Vec3 &wi, const Vec3 &wj, const Vec3 &n, double ri,
                            double rj)
  {
    const Vec3 w = wi - wj;
    const double wn2 = norm2(w);
    const Vec3 vw = cross(wi, ri * n) - cross(wj, rj * n);
    // Branch-free (zero when the particles do not roll), for the vectorised pair loop.
    const double c =
        wn2 > 0.0 ? -p.rolling_friction * r_eff * std::abs(fn) * norm(vw) / std::sqrt(wn2)
                  : 0.0;
    return c * w;
  }
};
} // namespace eunoe::dem
