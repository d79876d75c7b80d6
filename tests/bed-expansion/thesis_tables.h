#pragma once
// Thesis Table 5.1 (particles: rho_p, d_p, measured U_0) and Table 5.2 (bed mass, number
// of flow rates, flow-rate range), as read in examples/bed-expansion/README.md. The
// flow rates are taken evenly spaced over each range. Water at 30 C (thesis 5.3.1),
// column diameter 0.10 m.
#include <vector>

namespace eunoe_test
{
struct ThesisParticle
{
  const char *name;
  double rho_p, d, u0; ///< kg/m3, m, m/s (Table 5.1)
  bool rigid;          ///< ABS, alumina, porcelain (the alginate beads are soft gels)
  double mass;         ///< kg (Table 5.2)
  int n_flow_rates;
  double q_min, q_max; ///< L/min
  std::vector<double> flow_rates() const
  {
    std::vector<double> q;
    for (int i = 0; i < n_flow_rates; ++i)
      q.push_back(q_min + (q_max - q_min) * i / (n_flow_rates - 1));
    return q;
  }
};

inline const std::vector<ThesisParticle> &table_5_1()
{
  static const std::vector<ThesisParticle> t = {
      {"ABS", 1823, 5.95e-3, 0.3945, true, 2.0, 11, 25, 75},
      {"Alumina (6.37 mm)", 3573, 6.37e-3, 0.7112, true, 4.0, 8, 40, 75},
      {"Alumina (3.09 mm)", 3586, 3.09e-3, 0.4802, true, 4.0, 8, 40, 75},
      {"Porcelain", 2407, 6.13e-3, 0.5113, true, 2.7, 11, 25, 75},
      {"Alginate (4.76 mm)", 1033, 4.76e-3, 0.0604, false, 1.0, 8, 2, 7},
      {"Alginate (3.48 mm)", 1023, 3.48e-3, 0.0336, false, 1.1, 7, 2, 5},
      {"Alginate (2.66 mm)", 1029, 2.66e-3, 0.0303, false, 1.0, 7, 2, 5}};
  return t;
}

inline constexpr double column_diameter = 0.10;
inline constexpr double water_temperature = 30.0;
} // namespace eunoe_test
