#pragma once
// What a user checks first at the end of a coupled run: the pressure drop against the
// bed's buoyant weight per unit area (thesis Eq. 6.35, the fluidized bed's pressure drop),
// the bed's height and voidage, and where the output is. Means and standard deviations
// over the last quarter of the run's simulated time: a fluidized bed's first moments are
// its start-up (thesis 6.6.2: pseudo-steady state after seconds), and the time series CSV
// holds every step for a proper analysis (eunoe-post bed, doc/postprocessing.md).

#include <ostream>
#include <string>
#include <vector>

namespace eunoe::coupling
{
struct BedState;

class RunSummary
{
public:
  /// @p section_area: the fluid mesh's cross-section (m^2) over which dp is the weight.
  explicit RunSummary(double section_area = 0) : area(section_area) {}

  /// One row per fluid step: time (s) and the bed's state then (its solid volume gives
  /// the voidage 1 - sum V_p / (A H) from the height).
  void add(double time, const BedState &bed);

  struct Window
  {
    double start = 0, end = 0;
    unsigned int rows = 0;
    double dp_mean = 0, dp_std = 0;         ///< Pa
    double weight_per_area = 0;             ///< Eq. 6.35 (Pa), its mean over the window
    double height_mean = 0, height_std = 0; ///< m
    double voidage_slope = 0;  ///< Eq. 6.37, mean of the finite fits (NaN: none)
    double voidage_height = 0; ///< 1 - sum V_p / (A H), mean
    /// Touching pairs and wall contacts per particle at the end of each fluid step, mean.
    double contacts_per_particle = 0, wall_contacts_per_particle = 0;
  };
  /// The rows with time >= start + 3/4 (end - start) of the rows added (rows == 0: none).
  Window last_quarter() const;

  /// The summary block; @p outputs: the files a user opens (ParaView .pvd, CSV).
  void print(std::ostream &out, const std::vector<std::string> &outputs) const;

private:
  double area;
  struct Row
  {
    double time, dp, weight, height, voidage_slope, voidage_height, contacts, wall_contacts;
  };
  std::vector<Row> rows;
};
} // namespace eunoe::coupling
