#pragma once
// Effective contact properties of every pair of materials (particle types and the wall),
// computed once at start-up (MODELS.md, "DEM contact"; thesis Table 2.1):
//   1/Y* = (1-nu_i^2)/Y_i + (1-nu_j^2)/Y_j,  1/G* = 2(2-nu_i)(1+nu_i)/Y_i + (same for j),
//   beta = ln(e) / sqrt(ln(e)^2 + pi^2)  (Table 2.1 prints ln^2(e + pi^2): misprint).
// e, mu_s and mu_r of two different materials are combined by the harmonic mean
// 2 a b / (a + b) (Lethe's rule); the start-up log shows every pair's values.

#include <eunoe/dem/parameters/lagrangian_physical_properties.h>

#include <string>
#include <vector>

namespace eunoe::dem
{
struct PairProperties
{
  double young_eff = 0;        ///< Y*
  double shear_eff = 0;        ///< G*
  double beta = 0;             ///< damping ratio from e (negative for e < 1)
  double restitution = 1;      ///< the combined e
  double friction = 0;         ///< mu_s
  double rolling_friction = 0; ///< mu_r
  // Precomputed factors of the Hertz-Mindlin law (MODELS.md):
  //   gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*), S_n = 2 Y* sqrt(R* dn), so
  //   gamma_n = damp_n * sqrt(m*) * (R* dn)^(1/4) with damp_n = -2 sqrt(5/6) beta sqrt(2
  //   Y*); gamma_t likewise with S_t = 8 G* sqrt(R* dn).
  double damp_n = 0, damp_t = 0;
};

class ContactPropertyTable
{
public:
  ContactPropertyTable() = default;
  explicit ContactPropertyTable(const LagrangianPhysicalProperties &props);
  /// Particle-particle pair of types (a, b).
  const PairProperties &pair(int a, int b) const { return table[a * stride + b]; }
  /// Particle of type a against the walls.
  const PairProperties &wall(int a) const { return table[a * stride + n_types]; }
  /// Human-readable table for the start-up log.
  std::string describe() const;
  unsigned int size() const { return n_types; }
  /// Pointer to the row-major table (n_types+1)^2, the wall as the last "type".
  const PairProperties *data() const { return table.data(); }
  unsigned int row_stride() const { return stride; }

  static PairProperties combine(const Material &a, const Material &b);

private:
  unsigned int n_types = 0, stride = 0;
  std::vector<PairProperties> table;
};
} // namespace eunoe::dem
