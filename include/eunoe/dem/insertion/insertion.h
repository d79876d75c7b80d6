#pragma once
// Insertion of particles (subsection insertion info, thesis Appendix B.1). Every rank
// generates the same candidate list (deterministically: the offsets of insertion step s
// are drawn from seed + s) and keeps the particles whose position it owns, so that the
// result does not depend on the number of ranks.

#include <eunoe/dem/parameters/insertion_parameters.h>
#include <eunoe/dem/parameters/lagrangian_physical_properties.h>
#include <eunoe/dem/particles/vec3.h>
#include <eunoe/dem/walls/wall_set.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace eunoe::dem
{
struct NewParticle
{
  Vec3 x, v, omega;
  double diameter = 0;
  int type = 0;
};

class Insertion
{
public:
  virtual ~Insertion() = default;
  /// Whether particles are to be inserted at this step.
  virtual bool is_insertion_step(unsigned long step) const = 0;
  /// The particles inserted at @p step, given how many of each type are already in.
  virtual std::vector<NewParticle> generate(unsigned long step,
                                            std::vector<unsigned long> &inserted) const = 0;
  /// Whether everything that will ever be inserted is in.
  virtual bool finished(const std::vector<unsigned long> &inserted) const = 0;
  virtual std::string describe() const = 0;
};

/// non_uniform / uniform: a lattice of spacing threshold * d_max filling the box, layer
/// by layer from its minimum corner, with random offsets of up to +-range/2 * d_max.
/// list: the listed particles at step 0. file: the particles of a CSV file at step 0.
/// A listed or file particle outside the mesh (@p walls) or overlapping another is an
/// InputError naming it (index and position).
std::unique_ptr<Insertion> create_insertion(const InsertionParameters &ins,
                                            const LagrangianPhysicalProperties &props,
                                            const WallSet &walls,
                                            const std::string &prm_file);

/// The particles of the list or file method (empty for the box methods); a particle
/// without a diameter gets its type's.
std::vector<NewParticle> fixed_particle_set(const InsertionParameters &ins,
                                            const LagrangianPhysicalProperties &props,
                                            const std::string &prm_file);

/// list and file methods: sets each type's 'number of particles' to the count the list
/// or file holds, so that the start-up summary and the insertion agree; a non-zero
/// number that contradicts it is an InputError.
void count_fixed_particle_set(const InsertionParameters &ins,
                              LagrangianPhysicalProperties &props,
                              const std::string &prm_file);

/// Reads a particle CSV (header naming the columns x, y, z and optionally diameter, vx,
/// vy, vz, wx, wy, wz, type). @p default_diameter is used where there is no diameter.
/// (Its rows' indices, from 0, are the particle indices that input errors name.)
std::vector<NewParticle> read_particle_csv(const std::string &file, double default_diameter,
                                           const std::string &prm_file);
} // namespace eunoe::dem
